//! Damped free vibration: Phi^T C Phi (exact where the modes are), the test for
//! proportional damping C M^-1 K = K M^-1 C (exact where affordable), the modal damping
//! ratios, and the damped modes of the state-space form in numbers; and the stability of
//! the equilibrium, from the numbers or proven for every positive value of the parameters.

use super::definite::{classify, Definiteness};
use super::{Mode, Values};
use mdof_algebra::calculus::substitute;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use mdof_model::mechanics::lagrange::Linear;
use mdof_model::modal::damped::{self, DampedMode};
use mdof_model::modal::eigen::{dot, mat_vec, Dense, ModalError, ModalSolution};

/// Above this many coordinates the proportional-damping test is made in numbers only.
const EXACT_TEST_LIMIT: usize = 8;

/// Damped free vibration: the damping matrix C against the modes, the modal damping ratios and the damped modes.
#[derive(Clone, Debug)]
pub struct Damping {
    /// C for every positive value of the parameters.
    pub definiteness: Definiteness,
    /// C is not positive semi-definite (proven, or at the values).
    pub(crate) negative: bool,
    /// C M^-1 K = K M^-1 C; None when it cannot be decided (no values, no exact answer).
    pub proportional: Option<bool>,
    /// The test was exact (in the parameters, or with the values substituted exactly).
    pub proportional_exact: bool,
    /// Phi^T C Phi with the exact modes, when every mode is exact.
    pub modal_exact: Option<Matrix>,
    /// Phi^T C Phi with the numeric modes.
    pub modal: Option<Dense>,
    /// The largest |(Phi^T C Phi)_ij| / sqrt(c_ii c_jj) off the diagonal.
    pub coupling: Option<f64>,
    /// c_r / (2 m_r omega_r) per undamped mode (None for a rigid-body or unstable mode).
    pub ratios: Vec<Option<f64>>,
    /// The damped modes of the state-space form, ascending in |s|.
    pub modes: Vec<DampedMode>,
    /// max |(K + s C + s^2 M) x| relative over the damped modes.
    pub residual: Option<f64>,
}

/// On what grounds the stability of the equilibrium is decided.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum StabilityBasis {
    /// Decided from the numbers at the parameter values.
    Numbers,
    /// K is positive semi-definite for every positive value of the parameters.
    Proven,
    /// K is not semi-definite: some mode diverges.
    ProvenUnstable,
    /// Neither: it depends on the values.
    Undecided,
}

/// Whether the equilibrium is stable, and on what grounds.
#[derive(Clone, Debug)]
pub struct Stability {
    /// None when it depends on the values.
    pub stable: Option<bool>,
    /// 1-based modes with omega^2 < 0: they diverge.
    pub unstable_modes: Vec<usize>,
    /// 1-based damped modes that grow (negative damping).
    pub growing_damped_modes: Vec<usize>,
    /// How it was decided.
    pub basis: StabilityBasis,
    /// K is proven positive definite for every positive value of the parameters (not only
    /// semi-definite): no rigid-body mode either.
    pub definite: bool,
}

fn numeric(m: &Matrix, values: &Values) -> Option<Dense> {
    (0..m.rows())
        .map(|i| {
            (0..m.cols())
                .map(|j| m.get(i, j).eval_f64(&|v| values.get(v)))
                .collect()
        })
        .collect()
}

/// C M^-1 K - K M^-1 C, exactly.
fn commutator(lin: &Linear) -> Option<Matrix> {
    let inv = lin.mass.inverse()?;
    let a = lin.damping.mul(&inv).mul(&lin.stiffness);
    let b = lin.stiffness.mul(&inv).mul(&lin.damping);
    Some(a.sub(&b))
}

fn proportional(lin: &Linear, values: &Values, numeric_c: Option<&Dense>) -> (Option<bool>, bool) {
    let n = lin.mass.rows();
    if n <= EXACT_TEST_LIMIT {
        if let Some(x) = commutator(lin) {
            if x.is_zero() {
                return (Some(true), true);
            }
            // not in general; it may still hold at the values
            let at = x.map(|e| substitute(e, &values.exact));
            let numbers = at
                .to_rows_ref()
                .iter()
                .all(|e| e.vars().iter().all(|v: &Var| v.is_numeric()));
            return (Some(numbers && at.is_zero()), true);
        }
    }
    // in numbers, relative to the size of the products
    let (Some(m), Some(c), Some(k)) = (
        numeric(&lin.mass, values),
        numeric_c,
        numeric(&lin.stiffness, values),
    ) else {
        return (None, false);
    };
    let Some(inv) = invert(&m) else {
        return (None, false);
    };
    let prod = |a: &Dense, b: &Dense| -> Dense {
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| (0..n).map(|r| a[i][r] * b[r][j]).sum())
                    .collect()
            })
            .collect()
    };
    let ckm = prod(&prod(c, &inv), &k);
    let kmc = prod(&prod(&k, &inv), c);
    let size = ckm
        .iter()
        .flatten()
        .chain(kmc.iter().flatten())
        .fold(0.0f64, |a, x| a.max(x.abs()));
    let diff = ckm
        .iter()
        .flatten()
        .zip(kmc.iter().flatten())
        .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
    (Some(diff <= 1e-9 * size.max(f64::MIN_POSITIVE)), false)
}

/// The inverse of a small dense matrix by Gauss-Jordan elimination with partial pivoting.
fn invert(a: &Dense) -> Option<Dense> {
    let n = a.len();
    let mut m: Vec<Vec<f64>> = a
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let mut row = r.clone();
            row.extend((0..n).map(|j| f64::from(u8::from(i == j))));
            row
        })
        .collect();
    for col in 0..n {
        let p = (col..n).max_by(|&x, &y| m[x][col].abs().total_cmp(&m[y][col].abs()))?;
        if m[p][col] == 0.0 {
            return None;
        }
        m.swap(col, p);
        let d = m[col][col];
        for x in &mut m[col] {
            *x /= d;
        }
        let pivot = m[col].clone();
        for (r, row) in m.iter_mut().enumerate() {
            if r != col && row[col] != 0.0 {
                let f = row[col];
                for (x, y) in row.iter_mut().zip(&pivot) {
                    *x -= f * y;
                }
            }
        }
    }
    Some(m.into_iter().map(|r| r[n..].to_vec()).collect())
}

/// Phi^T C Phi with the numeric modes.
fn modal_matrix(modes: &[Vec<f64>], c: &Dense) -> Dense {
    modes
        .iter()
        .map(|a| modes.iter().map(|b| dot(a, &mat_vec(c, b))).collect())
        .collect()
}

/// Phi^T C Phi of proportional damping, whose off-diagonal terms are exactly 0: those
/// below 1e-12 of its largest entry (rounding) set to 0.
fn diagonal_to_rounding(mut pc: Dense) -> Dense {
    let largest = pc.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    for (i, row) in pc.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            if i != j && x.abs() < 1e-12 * largest {
                *x = 0.0;
            }
        }
    }
    pc
}

pub(super) fn analyse(
    lin: &Linear,
    values: &Values,
    modes: &[Mode],
    solution: Option<&ModalSolution>,
) -> Result<Option<Damping>, ModalError> {
    if lin.damping.is_zero() {
        return Ok(None);
    }
    let definiteness = classify(&lin.damping);
    let c = numeric(&lin.damping, values);
    let negative_at_values = match &c {
        Some(c) => damped::smallest_relative_eigenvalue(c)? < -1e-10,
        None => false,
    };
    let (proportional, proportional_exact) = proportional(lin, values, c.as_ref());
    let shapes: Option<Vec<&Vec<RatFunc>>> =
        modes.iter().map(|m| m.shape.symbolic.as_ref()).collect();
    let modal_exact = shapes.filter(|s| !s.is_empty()).map(|s| {
        let n = s.len();
        let phi = Matrix::from_fn(n, n, |i, j| s[j][i].clone());
        phi.transpose().mul(&lin.damping).mul(&phi)
    });
    let (mut modal, mut coupling, mut ratios, mut damped_modes, mut residual) =
        (None, None, vec![None; modes.len()], Vec::new(), None);
    if let (Some(c), Some(sol)) = (&c, solution) {
        let pc = modal_matrix(&sol.modes, c);
        let n = pc.len();
        let mut worst = 0.0f64;
        for i in 0..n {
            for j in 0..n {
                let scale = (pc[i][i].abs() * pc[j][j].abs()).sqrt();
                if i != j && scale > 0.0 {
                    worst = worst.max(pc[i][j].abs() / scale);
                } else if i != j && pc[i][j] != 0.0 {
                    worst = f64::INFINITY;
                }
            }
        }
        coupling = Some(worst);
        for (r, m) in modes.iter().enumerate() {
            ratios[r] = m
                .omega()
                .filter(|w| *w > 0.0)
                .map(|w| pc[r][r] / (2.0 * sol.modal_mass[r] * w));
        }
        modal = Some(if proportional == Some(true) {
            diagonal_to_rounding(pc)
        } else {
            pc
        });
        if let (Some(mm), Some(kk)) = (numeric(&lin.mass, values), numeric(&lin.stiffness, values))
        {
            let dm = damped::damped_modes(&mm, c, &kk)?;
            residual = Some(damped::residual(&mm, c, &kk, &dm));
            damped_modes = dm;
        }
    }
    Ok(Some(Damping {
        definiteness,
        negative: negative_at_values || definiteness == Definiteness::Indefinite,
        proportional,
        proportional_exact,
        modal_exact,
        modal,
        coupling,
        ratios,
        modes: damped_modes,
        residual,
    }))
}

pub(super) fn stability(lin: &Linear, modes: &[Mode], damping: Option<&Damping>) -> Stability {
    let growing: Vec<usize> = damping
        .map(|d| {
            d.modes
                .iter()
                .enumerate()
                .filter(|(_, m)| m.re > 1e-12 * m.undamped.max(1.0))
                .map(|(i, _)| i + 1)
                .collect()
        })
        .unwrap_or_default();
    let unstable: Vec<usize> = modes
        .iter()
        .enumerate()
        .filter(|(_, m)| m.unstable())
        .map(|(i, _)| i + 1)
        .collect();
    if modes.iter().all(|m| m.eigenvalue.numeric.is_some()) {
        return Stability {
            stable: Some(unstable.is_empty() && growing.is_empty()),
            unstable_modes: unstable,
            growing_damped_modes: growing,
            basis: StabilityBasis::Numbers,
            definite: false,
        };
    }
    let class = classify(&lin.stiffness);
    let (stable, basis) = match class {
        Definiteness::Definite | Definiteness::Semidefinite => (Some(true), StabilityBasis::Proven),
        Definiteness::Indefinite => (Some(false), StabilityBasis::ProvenUnstable),
        Definiteness::Unknown if !unstable.is_empty() => {
            (Some(false), StabilityBasis::ProvenUnstable)
        }
        Definiteness::Unknown => (None, StabilityBasis::Undecided),
    };
    Stability {
        stable,
        unstable_modes: unstable,
        growing_damped_modes: growing,
        basis,
        definite: class == Definiteness::Definite,
    }
}
