//! The generalised symmetric eigenproblem K u = lambda M u in floating point, by
//! Cholesky reduction (M = L L^T, A = L^-1 K L^-T) and faer's symmetric eigensolver,
//! with mode normalisation and the self-checks every numeric answer carries.

use faer::{Mat, Side};

/// How a numeric mode is scaled.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Scaling {
    /// Largest magnitude 1.
    LargestComponent,
    /// First non-zero component 1.
    FirstComponent,
    /// u^T M u = 1.
    UnitModalMass,
}

/// Why a numeric eigen-solution failed.
#[derive(Clone, Debug, PartialEq)]
pub enum ModalError {
    /// M is not positive definite.
    MassNotPositiveDefinite,
    /// A matrix entry is not finite.
    NotFinite,
    /// The entries are finite, but the solution overflows floating point: their sizes
    /// span too many orders of magnitude.
    Overflow,
    /// The eigensolver did not converge.
    NoConvergence,
    /// K - sigma M has a zero pivot: the shift is an eigenvalue.
    SingularShift,
    /// The sparse factorisation does not fit in memory.
    OutOfMemory,
}

impl std::fmt::Display for ModalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ModalError::MassNotPositiveDefinite => "the mass matrix is not positive definite",
            ModalError::NotFinite => {
                "a matrix entry is not a finite number (too large or too small for floating point)"
            }
            ModalError::Overflow => {
                "the numbers overflow floating point: the entries of M and K span too many orders of magnitude (their ratios pass 1e308)"
            }
            ModalError::NoConvergence => "the numeric eigensolver did not converge",
            ModalError::SingularShift => {
                "K - sigma M is singular: the shift is (very nearly) a natural frequency"
            }
            ModalError::OutOfMemory => {
                "the sparse solution (the factor of K - sigma M and the Lanczos basis) needs more memory than an analysis may hold"
            }
        })
    }
}

/// The numeric modes of K u = lambda M u, with their self-checks.
#[derive(Clone, Debug)]
pub struct ModalSolution {
    /// lambda = omega^2, ascending; rigid-body modes are exactly 0.
    pub eigenvalues: Vec<f64>,
    /// `modes[r]` is the r-th mode shape, scaled.
    pub modes: Vec<Vec<f64>>,
    /// u_r^T M u_r of each mode, as scaled.
    pub modal_mass: Vec<f64>,
    /// u_r^T K u_r of each mode, as scaled.
    pub modal_stiffness: Vec<f64>,
    /// max |Phi^T M Phi - diag|, relative to the largest modal mass.
    pub orthogonality_mass: f64,
    /// max |Phi^T K Phi - diag|, relative to the largest modal stiffness (or mass scale).
    pub orthogonality_stiffness: f64,
    /// max over modes of |K u - lambda M u| / (|K| |u|).
    pub eigen_residual: f64,
}

/// A dense matrix, row by row.
pub type Dense = Vec<Vec<f64>>;

fn to_mat(a: &Dense) -> Mat<f64> {
    Mat::from_fn(a.len(), a.len(), |i, j| a[i][j])
}

/// A x.
pub fn mat_vec(a: &Dense, x: &[f64]) -> Vec<f64> {
    a.iter()
        .map(|row| row.iter().zip(x).map(|(a, b)| a * b).sum())
        .collect()
}

/// a . b.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm_inf(a: &Dense) -> f64 {
    a.iter()
        .map(|r| r.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// Cholesky factor L of a symmetric positive definite M (lower triangular).
pub(crate) fn cholesky(m: &Dense) -> Result<Dense, ModalError> {
    if m.iter().flatten().any(|x| !x.is_finite()) {
        return Err(ModalError::NotFinite);
    }
    let llt = to_mat(m)
        .llt(Side::Lower)
        .map_err(|_| ModalError::MassNotPositiveDefinite)?;
    let l = llt.L();
    let n = m.len();
    Ok((0..n)
        .map(|i| {
            (0..n)
                .map(|j| if j <= i { l[(i, j)] } else { 0.0 })
                .collect()
        })
        .collect())
}

/// X = L^-1 B for lower-triangular L, column by column.
fn forward_solve(l: &Dense, b: &Dense) -> Dense {
    let n = l.len();
    let mut x = vec![vec![0.0; b[0].len()]; n];
    for c in 0..b[0].len() {
        mdof_algebra::budget::checkpoint();
        for i in 0..n {
            let mut s = b[i][c];
            for k in 0..i {
                s -= l[i][k] * x[k][c];
            }
            x[i][c] = s / l[i][i];
        }
    }
    x
}

fn transpose(a: &Dense) -> Dense {
    let (r, c) = (a.len(), a.first().map_or(0, Vec::len));
    (0..c).map(|j| (0..r).map(|i| a[i][j]).collect()).collect()
}

/// The modes of K u = lambda M u for symmetric M (positive definite) and K, lambda
/// ascending, each mode scaled as asked.
pub fn solve(
    mass: &Dense,
    stiffness: &Dense,
    scaling: Scaling,
) -> Result<ModalSolution, ModalError> {
    let n = mass.len();
    if stiffness.iter().flatten().any(|x| !x.is_finite()) {
        return Err(ModalError::NotFinite);
    }
    // L, Y, A and its copies, U, the modes, Phi^T M Phi and Phi^T K Phi
    super::charge_dense(n, 12, 8);
    let l = cholesky(mass)?;
    // A = L^-1 K L^-T
    let y = forward_solve(&l, stiffness);
    let a = transpose(&forward_solve(&l, &transpose(&y)));
    let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[i][j] + a[j][i]));
    // M's scale so far from K's that L^-1 K L^-T overflows: no eigenvalue is a number
    if (0..n).any(|i| (0..n).any(|j| !a[(i, j)].is_finite())) {
        return Err(ModalError::Overflow);
    }
    let evd = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| ModalError::NoConvergence)?;
    let s = evd.S().column_vector();
    let u = evd.U();
    let scale = (0..n)
        .map(|i| s[i].abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let mut pairs: Vec<(f64, Vec<f64>)> = (0..n)
        .map(|r| {
            mdof_algebra::budget::checkpoint();
            let z: Vec<f64> = (0..n).map(|i| u[(i, r)]).collect();
            // x = L^-T z
            let mut x = vec![0.0; n];
            for i in (0..n).rev() {
                let mut acc = z[i];
                for k in i + 1..n {
                    acc -= l[k][i] * x[k];
                }
                x[i] = acc / l[i][i];
            }
            let mut lambda = s[r];
            if lambda.abs() <= 1e-10 * scale {
                lambda = 0.0;
            }
            (lambda, x)
        })
        .collect();
    if pairs
        .iter()
        .any(|(l, x)| !l.is_finite() || x.iter().any(|v| !v.is_finite()))
    {
        return Err(ModalError::Overflow);
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let eigenvalues: Vec<f64> = pairs.iter().map(|p| p.0).collect();
    let modes: Vec<Vec<f64>> = pairs
        .into_iter()
        .map(|(_, mut x)| {
            normalise(&mut x, mass, scaling);
            x
        })
        .collect();
    let solution = checks(mass, stiffness, eigenvalues, modes);
    // a self-check that is not a number has checked nothing
    if ![
        solution.orthogonality_mass,
        solution.orthogonality_stiffness,
        solution.eigen_residual,
    ]
    .iter()
    .all(|x| x.is_finite())
        || solution
            .modal_mass
            .iter()
            .chain(&solution.modal_stiffness)
            .any(|x| !x.is_finite())
    {
        return Err(ModalError::Overflow);
    }
    Ok(solution)
}

/// Modal masses and stiffnesses and the residuals of a set of modes.
pub fn checks(
    mass: &Dense,
    stiffness: &Dense,
    eigenvalues: Vec<f64>,
    modes: Vec<Vec<f64>>,
) -> ModalSolution {
    let n = modes.len();
    // one pass of O(n^2) work per mode: the deadline is looked at before each
    let each = |f: &dyn Fn(&Vec<f64>) -> Vec<f64>| -> Vec<Vec<f64>> {
        modes
            .iter()
            .map(|b| {
                mdof_algebra::budget::checkpoint();
                f(b)
            })
            .collect()
    };
    let m_phi = each(&|b| mat_vec(mass, b));
    let k_phi = each(&|b| mat_vec(stiffness, b));
    let mm: Dense = each(&|a| m_phi.iter().map(|mb| dot(a, mb)).collect());
    let kk: Dense = each(&|a| k_phi.iter().map(|kb| dot(a, kb)).collect());
    let modal_mass: Vec<f64> = (0..n).map(|i| mm[i][i]).collect();
    let mut modal_stiffness: Vec<f64> = (0..n).map(|i| kk[i][i]).collect();
    let biggest = modal_stiffness.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (k, &lambda) in modal_stiffness.iter_mut().zip(&eigenvalues) {
        if lambda == 0.0 && k.abs() <= 1e-12 * biggest {
            *k = 0.0; // rigid-body mode
        }
    }
    let off = |a: &Dense| {
        a.iter()
            .enumerate()
            .flat_map(|(i, row)| {
                row.iter()
                    .enumerate()
                    .filter(move |(j, _)| *j != i)
                    .map(|(_, x)| x.abs())
            })
            .fold(0.0, f64::max)
    };
    let mass_scale = modal_mass
        .iter()
        .copied()
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let stiff_scale = modal_stiffness
        .iter()
        .copied()
        .fold(0.0, f64::max)
        .max(mass_scale * eigenvalues.iter().copied().fold(0.0, f64::max))
        .max(f64::MIN_POSITIVE);
    let k_norm = norm_inf(stiffness)
        .max(norm_inf(mass) * eigenvalues.iter().copied().fold(0.0, f64::max))
        .max(f64::MIN_POSITIVE);
    let eigen_residual = modes
        .iter()
        .zip(&eigenvalues)
        .enumerate()
        .map(|(r, (u, &lambda))| {
            let (ku, mu) = (&k_phi[r], &m_phi[r]);
            let r = ku
                .iter()
                .zip(mu.iter())
                .map(|(a, b)| (a - lambda * b).abs())
                .fold(0.0, f64::max);
            let un = u
                .iter()
                .map(|x| x.abs())
                .fold(0.0, f64::max)
                .max(f64::MIN_POSITIVE);
            r / (k_norm * un)
        })
        .fold(0.0, f64::max);
    ModalSolution {
        orthogonality_mass: off(&mm) / mass_scale,
        orthogonality_stiffness: off(&kk) / stiff_scale,
        eigenvalues,
        modes,
        modal_mass,
        modal_stiffness,
        eigen_residual,
    }
}

/// Scale a mode in place; afterwards its first non-zero component is positive.
pub(crate) fn normalise(x: &mut [f64], mass: &Dense, scaling: Scaling) {
    let biggest = x.iter().map(|v| v.abs()).fold(0.0, f64::max);
    if biggest == 0.0 {
        return;
    }
    let tiny = 1e-12 * biggest;
    for v in x.iter_mut() {
        if v.abs() < tiny {
            *v = 0.0;
        }
    }
    let first = x.iter().copied().find(|v| *v != 0.0).unwrap_or(1.0);
    let divisor = match scaling {
        Scaling::LargestComponent => biggest * first.signum(),
        Scaling::FirstComponent => first,
        Scaling::UnitModalMass => dot(x, &mat_vec(mass, x)).sqrt() * first.signum(),
    };
    for v in x.iter_mut() {
        *v /= divisor;
        if *v == 0.0 {
            *v = 0.0; // no negative zero
        }
    }
}
