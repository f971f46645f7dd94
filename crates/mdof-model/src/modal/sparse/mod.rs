//! The modes of K phi = lambda M phi nearest a shift sigma for sparse symmetric M and K of
//! any size: K - sigma M factorised once (sparse LDL^T after a fill-reducing ordering:
//! approximate minimum degree, or nested dissection where its factor is smaller), then shift-invert block Lanczos on (K - sigma M)^-1 M in the M inner product
//! with full reorthogonalisation and thick restarts; each mode's residual
//! ||K phi - lambda M phi|| / ||K phi|| and the modal masses as the self-checks. What the
//! method assumes is checked by the inertia of LDL^T factors (Sylvester's law): M positive
//! definite, and the number of eigenvalues below zero (K not semi-definite: unstable
//! modes), which moves the shift below them so that the lowest modes found include them.

mod blocked;
mod factor;
mod lanczos;
mod lower;
mod ordering;
mod tall;

use super::eigen::{ModalError, Scaling};
pub use factor::Factor;
use factor::{check_mass, factor_at};
#[cfg(test)]
use factor::{combine, Inertia};
use faer::linalg::matmul::matmul;
use faer::Par;
use faer::{Accum, Mat};
use lanczos::{dot, lanczos, Target};
pub use lower::Lower;

/// The shifts of a solution and their factors.
struct Shifts {
    /// The shift asked, or just below zero, and the factor of K - sigma M.
    sigma: f64,
    factor: Factor,
    /// How many eigenvalues lie below zero (by the inertia of K - sigma M just below it).
    below_zero: usize,
    /// Without a shift asked and with eigenvalues below zero: a shift below every
    /// eigenvalue (within a factor of about 1.3 of the lowest) and its factor, to find them.
    under: Option<(f64, Factor)>,
}

/// The shift and its factor, and how many eigenvalues lie below zero. Without a shift
/// asked, sigma is just below zero; when eigenvalues lie below it (K is not
/// semi-definite), a second shift below every eigenvalue is found too: ten times lower and
/// again until no pivot of K - sigma M is negative, then closer by bisection (in the
/// logarithm) of the last step.
fn shifts(
    mass: Lower<'_>,
    stiffness: Lower<'_>,
    asked: Option<f64>,
    scale: f64,
) -> Result<Shifts, ModalError> {
    let mut just_below = -1e-6 * scale;
    let at_zero = match factor_at(mass, stiffness, just_below) {
        Ok(f) => f,
        // K - sigma M singular just below zero: a little lower
        Err(ModalError::SingularShift) => {
            just_below *= 2.0;
            factor_at(mass, stiffness, just_below)?
        }
        Err(e) => return Err(e),
    };
    let below_zero = at_zero.inertia().negative;
    if let Some(sigma) = asked {
        let factor = factor_at(mass, stiffness, sigma)?;
        return Ok(Shifts {
            sigma,
            factor,
            below_zero,
            under: None,
        });
    }
    let under = (below_zero > 0)
        .then(|| under_every_eigenvalue(mass, stiffness, just_below))
        .transpose()?;
    Ok(Shifts {
        sigma: just_below,
        factor: at_zero,
        below_zero,
        under,
    })
}

/// A shift below every eigenvalue, from one with some below it, and its factor.
fn under_every_eigenvalue(
    mass: Lower<'_>,
    stiffness: Lower<'_>,
    above: f64,
) -> Result<(f64, Factor), ModalError> {
    // Ok(Some) below every eigenvalue, Ok(None) not
    let below_all = |sigma: f64| match factor_at(mass, stiffness, sigma) {
        Ok(f) if f.inertia().negative == 0 => Ok(Some(f)),
        Ok(_) | Err(ModalError::SingularShift) => Ok(None),
        Err(e) => Err(e),
    };
    let mut high = above;
    let mut low = 10.0 * above;
    let mut found = loop {
        mdof_algebra::budget::checkpoint();
        if !low.is_finite() {
            return Err(ModalError::NotFinite);
        }
        if let Some(f) = below_all(low)? {
            break f;
        }
        (high, low) = (low, 10.0 * low);
    };
    for _ in 0..3 {
        let mid = -((high * low).sqrt());
        match below_all(mid)? {
            Some(f) => (low, found) = (mid, f),
            None => high = mid,
        }
    }
    Ok((low, found))
}

/// The `count` modes nearest sigma (K - sigma M factorised): each one's lambda and its
/// vector (a column), in no order.
fn nearest(
    pencil: (Lower<'_>, Lower<'_>),
    (sigma, factor): (f64, &Factor),
    count: usize,
    scale: f64,
    effort: &mut Effort,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(Vec<f64>, Mat<f64>), ModalError> {
    let (mass, stiffness) = pencil;
    let (block, basis) = sizes(count);
    (effort.block, effort.basis) = (block, basis);
    // the basis twice over (its restarts), the modes and a few blocks, asked of the budget
    // before any is allocated (dense: M, K, their reduction and the modes, n x n each)
    let n = mass.n as u64;
    let columns = if basis >= mass.n {
        6 * n
    } else {
        (2 * basis + count + 8 * block) as u64
    };
    mdof_algebra::budget::reserve(n.saturating_mul(columns).saturating_mul(8));
    let (thetas, vectors) = if basis >= mass.n {
        effort.dense = true;
        dense(mass, stiffness, sigma, count)?
    } else {
        let target = Target {
            stiffness,
            sigma,
            scale,
        };
        mdof_algebra::stopwatch::time("modes: lanczos", || {
            lanczos(
                mass,
                factor,
                &target,
                (count, block, basis),
                effort,
                progress,
            )
        })?
    };
    // lambda = sigma + 1/theta
    Ok((thetas.iter().map(|t| sigma + 1.0 / t).collect(), vectors))
}

/// What the solver is asked.
#[derive(Copy, Clone, Debug)]
pub struct Request {
    /// How many modes.
    pub count: usize,
    /// lambda = omega^2 to look around; None: just below zero (the lowest modes, rigid
    /// ones included).
    pub shift: Option<f64>,
    /// How the mode shapes are scaled.
    pub scaling: Scaling,
}

/// How the solution went.
#[derive(Clone, Debug, Default)]
pub struct Effort {
    /// Applications of (K - sigma M)^-1 M to a vector.
    pub solves: usize,
    /// Thick restarts of the Lanczos basis.
    pub restarts: usize,
    /// The block size of the Lanczos iteration.
    pub block: usize,
    /// The largest basis kept before a restart.
    pub basis: usize,
    /// Entries of the factor L of K - sigma M.
    pub factor_entries: usize,
    /// The problem was small enough to solve densely.
    pub dense: bool,
}

/// The modes found, ascending, with their checks.
#[derive(Clone, Debug)]
pub struct SparseModes {
    /// sigma, in (rad/s)^2.
    pub shift: f64,
    /// lambda = omega^2 of each mode found, in (rad/s)^2, ascending.
    pub eigenvalues: Vec<f64>,
    /// n x N, column r the r-th mode, scaled as asked.
    pub modes: Mat<f64>,
    /// phi_r^T M phi_r of each mode.
    pub modal_mass: Vec<f64>,
    /// phi_r^T K phi_r of each mode.
    pub modal_stiffness: Vec<f64>,
    /// ||K phi - lambda M phi|| / ||K phi|| (by ||lambda M phi|| for a rigid-body mode).
    pub residuals: Vec<f64>,
    /// max |Phi^T M Phi - diag| relative to the largest modal mass.
    pub orthogonality: f64,
    /// How the solution went.
    pub effort: Effort,
    /// How many eigenvalues lie below zero (K is not positive semi-definite: unstable
    /// modes), found or not.
    pub below_zero: usize,
    /// The shift below every eigenvalue the modes below zero were found from, when there
    /// are some and no shift was asked.
    pub under_shift: Option<f64>,
}

/// Sizes: the block, and the basis (a multiple of the block, at most n).
fn sizes(count: usize) -> (usize, usize) {
    let block = count.div_ceil(4).clamp(1, blocked::LANES);
    let basis = (4 * count).max(count + 10 * block).max(24);
    let basis = basis.div_ceil(block) * block;
    (block, basis)
}

/// The `count` modes nearest the shift. `progress` is told the converged count.
pub fn solve(
    mass: Lower<'_>,
    stiffness: Lower<'_>,
    request: Request,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(SparseModes, Factor), ModalError> {
    let n = mass.n;
    if !mass.finite() || !stiffness.finite() {
        return Err(ModalError::NotFinite);
    }
    let count = request.count.min(n);
    let scale = {
        let (tk, tm) = (stiffness.diagonal_sum(), mass.diagonal_sum());
        if tm <= 0.0 {
            return Err(ModalError::MassNotPositiveDefinite);
        }
        if tk > 0.0 {
            tk / tm
        } else {
            1.0
        }
    };
    mdof_algebra::stopwatch::time("check the mass matrix", || check_mass(mass))?;
    let Shifts {
        sigma: shift,
        factor,
        below_zero,
        under,
    } = mdof_algebra::stopwatch::time("modes: shifts and their factors", || {
        shifts(mass, stiffness, request.shift, scale)
    })?;
    let mut effort = Effort {
        factor_entries: factor.factor_entries,
        ..Effort::default()
    };
    // (lambda, which set, column)
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    let mut sets = Vec::new();
    if let Some((sigma, f)) = &under {
        // the modes below zero, from below them all
        let wanted = count.min(below_zero);
        let (l, v) = nearest(
            (mass, stiffness),
            (*sigma, f),
            wanted,
            scale,
            &mut effort,
            progress,
        )?;
        pairs.extend(l.into_iter().enumerate().map(|(c, l)| (l, 0, c)));
        sets.push(v);
    }
    if count > below_zero || under.is_none() {
        let (l, v) = nearest(
            (mass, stiffness),
            (shift, &factor),
            count,
            scale,
            &mut effort,
            progress,
        )?;
        let set = sets.len();
        // with the modes below zero found already, the others
        pairs.extend(
            l.into_iter()
                .enumerate()
                .filter(|(_, l)| under.is_none() || *l > shift)
                .map(|(c, l)| (l, set, c)),
        );
        sets.push(v);
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    pairs.truncate(count);
    let count = pairs.len();
    let mut modes = Mat::<f64>::zeros(n, count);
    for (c, &(_, set, r)) in pairs.iter().enumerate() {
        modes.col_mut(c).copy_from(sets[set].col(r));
    }
    let mut eigenvalues: Vec<f64> = pairs.iter().map(|p| p.0).collect();
    // rigid-body modes: lambda zero to the accuracy of the shifted solve
    let zero = 1e-9 * scale;
    for l in &mut eigenvalues {
        if l.abs() <= zero {
            *l = 0.0;
        }
    }
    scale_modes(&mut modes, mass, request.scaling);
    let checks = mdof_algebra::stopwatch::time("modes: self-checks", || {
        self_checks((mass, stiffness), &eigenvalues, &modes, scale)
    });
    Ok((
        SparseModes {
            shift,
            eigenvalues,
            modes,
            modal_mass: checks.modal_mass,
            modal_stiffness: checks.modal_stiffness,
            residuals: checks.residuals,
            orthogonality: checks.orthogonality,
            effort,
            below_zero,
            under_shift: under.as_ref().map(|u| u.0),
        },
        factor,
    ))
}

/// The self-checks of the modes found.
struct Checks {
    residuals: Vec<f64>,
    modal_mass: Vec<f64>,
    modal_stiffness: Vec<f64>,
    orthogonality: f64,
}

/// Each mode's residual ||K phi - lambda M phi|| / ||K phi|| (against ||lambda M phi|| when
/// larger, and the scale of M phi for a rigid-body mode), modal mass and stiffness, and the
/// largest |phi_r^T M phi_s| off the diagonal relative to the largest modal mass.
fn self_checks(
    (mass, stiffness): (Lower<'_>, Lower<'_>),
    eigenvalues: &[f64],
    modes: &Mat<f64>,
    scale: f64,
) -> Checks {
    let (n, count) = (modes.nrows(), modes.ncols());
    let mut km = Mat::<f64>::zeros(n, count);
    let mut mm = Mat::<f64>::zeros(n, count);
    stiffness.mul(modes.as_ref(), km.as_mut());
    mass.mul(modes.as_ref(), mm.as_mut());
    let mut checks = Checks {
        residuals: Vec::with_capacity(count),
        modal_mass: Vec::with_capacity(count),
        modal_stiffness: Vec::with_capacity(count),
        orthogonality: 0.0,
    };
    for (r, &l) in eigenvalues.iter().enumerate() {
        let (k, m, x) = (km.col(r), mm.col(r), modes.col(r));
        let res: f64 = (0..n)
            .map(|i| (k[i] - l * m[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        let kn: f64 = (0..n).map(|i| k[i] * k[i]).sum::<f64>().sqrt();
        let mn: f64 = (0..n).map(|i| m[i] * m[i]).sum::<f64>().sqrt();
        let lm = l.abs() * mn;
        // a rigid-body mode: K phi is zero, measured against the scale of M phi
        let denominator = if l == 0.0 { scale * mn } else { kn.max(lm) };
        checks
            .residuals
            .push(res / denominator.max(f64::MIN_POSITIVE));
        checks.modal_mass.push(dot(x, m));
        let ks = dot(x, k);
        checks.modal_stiffness.push(if l == 0.0 { 0.0 } else { ks });
    }
    let mut gram = Mat::<f64>::zeros(count, count);
    matmul(
        gram.as_mut(),
        Accum::Replace,
        modes.transpose(),
        mm.as_ref(),
        1.0,
        Par::Seq,
    );
    let largest = checks
        .modal_mass
        .iter()
        .fold(0.0f64, |a, &b| a.max(b))
        .max(f64::MIN_POSITIVE);
    for i in 0..count {
        for j in 0..count {
            if i != j {
                checks.orthogonality = checks.orthogonality.max(gram[(i, j)].abs() / largest);
            }
        }
    }
    checks
}

/// Scale each mode as asked; afterwards its first clearly non-zero component is positive.
fn scale_modes(modes: &mut Mat<f64>, mass: Lower<'_>, scaling: Scaling) {
    let n = modes.nrows();
    let mut mx = Mat::<f64>::zeros(n, 1);
    for c in 0..modes.ncols() {
        let x = modes.as_ref().col(c);
        let biggest = (0..n).map(|i| x[i].abs()).fold(0.0, f64::max);
        if biggest == 0.0 {
            continue;
        }
        let first = (0..n)
            .map(|i| x[i])
            .find(|v| v.abs() >= 1e-12 * biggest)
            .unwrap_or(1.0);
        let divisor = match scaling {
            Scaling::LargestComponent => {
                let at = (0..n)
                    .max_by(|&a, &b| x[a].abs().total_cmp(&x[b].abs()))
                    .unwrap_or(0);
                x[at].abs() * first.signum()
            }
            Scaling::FirstComponent => first,
            Scaling::UnitModalMass => {
                mass.mul(modes.as_ref().subcols(c, 1), mx.as_mut());
                dot(modes.as_ref().col(c), mx.as_ref().col(0)).sqrt() * first.signum()
            }
        };
        for i in 0..n {
            modes[(i, c)] /= divisor;
        }
    }
}

/// Small problems: every mode densely, the `count` with the largest |theta| kept.
fn dense(
    mass: Lower<'_>,
    stiffness: Lower<'_>,
    shift: f64,
    count: usize,
) -> Result<(Vec<f64>, Mat<f64>), ModalError> {
    let n = mass.n;
    let full = |a: Lower<'_>| -> Vec<Vec<f64>> {
        let mut d = vec![vec![0.0; n]; n];
        for (j, ends) in a.col_ptr.windows(2).enumerate() {
            for k in ends[0]..ends[1] {
                d[a.row_idx[k]][j] = a.values[k];
                d[j][a.row_idx[k]] = a.values[k];
            }
        }
        d
    };
    let s = super::eigen::solve(&full(mass), &full(stiffness), Scaling::UnitModalMass)?;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| {
        (s.eigenvalues[a] - shift)
            .abs()
            .total_cmp(&(s.eigenvalues[b] - shift).abs())
    });
    let kept = &order[..count];
    let thetas = kept
        .iter()
        .map(|&r| 1.0 / (s.eigenvalues[r] - shift))
        .collect();
    let vectors = Mat::from_fn(n, count, |i, c| s.modes[kept[c]][i]);
    Ok((thetas, vectors))
}

#[cfg(test)]
mod tests {
    use super::*;

    type Csc = (Vec<usize>, Vec<usize>, Vec<f64>);

    /// A chain of n unequal masses on unequal springs, fixed at the left end or free.
    fn chain(n: usize, fixed: bool) -> (Csc, Csc) {
        let spring = |s: usize| 1.0 + s as f64 * 0.01;
        let (mut kc, mut kr, mut kv) = (vec![0], Vec::new(), Vec::new());
        for j in 0..n {
            let left = if j == 0 && !fixed { 0.0 } else { spring(j) };
            let right = if j + 1 < n { spring(j + 1) } else { 0.0 };
            kr.push(j);
            kv.push(left + right);
            if j + 1 < n {
                kr.push(j + 1);
                kv.push(-spring(j + 1));
            }
            kc.push(kr.len());
        }
        let mass = (
            (0..=n).collect(),
            (0..n).collect(),
            (0..n).map(|j| 1.0 + (j % 3) as f64 * 0.5).collect(),
        );
        ((kc, kr, kv), mass)
    }

    fn dense_of(n: usize, c: &[usize], r: &[usize], v: &[f64]) -> Vec<Vec<f64>> {
        let mut d = vec![vec![0.0; n]; n];
        for j in 0..n {
            for k in c[j]..c[j + 1] {
                d[r[k]][j] = v[k];
                d[j][r[k]] = v[k];
            }
        }
        d
    }

    fn check_against_dense(n: usize, fixed: bool, count: usize) {
        let (stiffness, mass) = chain(n, fixed);
        let (k, m) = (lower(n, &stiffness), lower(n, &mass));
        let ((kc, kr, kv), (mc, mr, mv)) = (&stiffness, &mass);
        let request = Request {
            count,
            shift: None,
            scaling: Scaling::UnitModalMass,
        };
        let (sparse, _) = solve(m, k, request, &mut |_, _| {}).expect("solves");
        let dense = super::super::eigen::solve(
            &dense_of(n, mc, mr, mv),
            &dense_of(n, kc, kr, kv),
            Scaling::UnitModalMass,
        )
        .expect("solves");
        let top = dense.eigenvalues[count - 1];
        for r in 0..count {
            let (a, b) = (sparse.eigenvalues[r], dense.eigenvalues[r]);
            assert!((a - b).abs() <= 1e-9 * top, "mode {r}: {a} vs {b}");
            assert!(
                sparse.residuals[r] < lanczos::RESIDUAL,
                "residual {}",
                sparse.residuals[r]
            );
            assert!((sparse.modal_mass[r] - 1.0).abs() < 1e-9);
            // the same shape up to sign
            let dot: f64 = (0..n)
                .map(|i| sparse.modes[(i, r)] * dense.modes[r][i] * mv[i])
                .sum();
            assert!((dot.abs() - 1.0).abs() < 1e-6, "mode {r} shape: {dot}");
        }
        assert!(sparse.orthogonality < 1e-9);
        assert!(!sparse.effort.dense);
    }

    /// The lowest modes of a clamped nx x ny membrane (the five-point Laplacian, M = I), a
    /// model large enough to be ordered by nested dissection as well as by AMD, are the
    /// closed-form ones: 4 - 2 cos(i pi / (nx + 1)) - 2 cos(j pi / (ny + 1)).
    #[test]
    fn a_membrane_large_enough_to_be_dissected_has_its_closed_form_modes() {
        let (nx, ny) = (150, 140);
        let n = nx * ny;
        assert!(n >= factor::DISSECT_FROM);
        let (mut kc, mut kr, mut kv) = (vec![0], Vec::new(), Vec::new());
        for j in 0..n {
            let (x, y) = (j % nx, j / nx);
            kr.push(j);
            kv.push(4.0);
            if x + 1 < nx {
                kr.push(j + 1);
                kv.push(-1.0);
            }
            if y + 1 < ny {
                kr.push(j + nx);
                kv.push(-1.0);
            }
            kc.push(kr.len());
        }
        let (kk, mm): (Csc, Csc) = (
            (kc, kr, kv),
            ((0..=n).collect(), (0..n).collect(), vec![1.0; n]),
        );
        let (k, m) = (lower(n, &kk), lower(n, &mm));
        let count = 6;
        let request = Request {
            count,
            shift: None,
            scaling: Scaling::UnitModalMass,
        };
        let (sparse, factor) = solve(m, k, request, &mut |_, _| {}).expect("solves");
        let mut exact: Vec<f64> = (1..=8)
            .flat_map(|i| (1..=8).map(move |j| (i, j)))
            .map(|(i, j)| {
                let c =
                    |p: usize, q: usize| (p as f64 * std::f64::consts::PI / (q + 1) as f64).cos();
                4.0 - 2.0 * c(i, nx) - 2.0 * c(j, ny)
            })
            .collect();
        exact.sort_by(f64::total_cmp);
        for (r, &b) in exact.iter().enumerate().take(count) {
            let a = sparse.eigenvalues[r];
            assert!((a - b).abs() <= 1e-9 * b, "mode {r}: {a} vs {b}");
            assert!(sparse.residuals[r] < lanczos::RESIDUAL);
        }
        // the factor is the smaller of the two orderings'
        let smaller = [true, false]
            .map(|dissect| factor::symbolic_entries(m, k, dissect))
            .into_iter()
            .min()
            .expect("two orderings");
        assert_eq!(factor.factor_entries, smaller);
    }

    #[test]
    fn clamped_chain_matches_the_dense_solver() {
        check_against_dense(300, true, 8);
        check_against_dense(200, true, 1);
        check_against_dense(400, true, 30);
    }

    #[test]
    fn free_chain_finds_its_rigid_body_mode() {
        check_against_dense(250, false, 6);
        let ((kc, kr, kv), (mc, mr, mv)) = chain(250, false);
        let k = Lower {
            n: 250,
            col_ptr: &kc,
            row_idx: &kr,
            values: &kv,
        };
        let m = Lower {
            n: 250,
            col_ptr: &mc,
            row_idx: &mr,
            values: &mv,
        };
        let (s, _) = solve(
            m,
            k,
            Request {
                count: 3,
                shift: None,
                scaling: Scaling::LargestComponent,
            },
            &mut |_, _| {},
        )
        .unwrap();
        assert_eq!(s.eigenvalues[0], 0.0);
        assert!(s.eigenvalues[1] > 0.0);
        // the rigid-body mode is uniform, largest component 1
        assert!((0..250).all(|i| (s.modes[(i, 0)] - 1.0).abs() < 1e-8));
    }

    #[test]
    fn a_shift_finds_the_modes_around_it() {
        let n = 300;
        let (stiffness, mass) = chain(n, true);
        let (k, m) = (lower(n, &stiffness), lower(n, &mass));
        let ((kc, kr, kv), (mc, mr, mv)) = (&stiffness, &mass);
        let dense = super::super::eigen::solve(
            &dense_of(n, mc, mr, mv),
            &dense_of(n, kc, kr, kv),
            Scaling::UnitModalMass,
        )
        .unwrap();
        let shift = 0.5 * (dense.eigenvalues[40] + dense.eigenvalues[41]) + 1e-4;
        let (s, _) = solve(
            m,
            k,
            Request {
                count: 6,
                shift: Some(shift),
                scaling: Scaling::UnitModalMass,
            },
            &mut |_, _| {},
        )
        .unwrap();
        let mut nearest: Vec<f64> = dense.eigenvalues.clone();
        nearest.sort_by(|a, b| (a - shift).abs().total_cmp(&(b - shift).abs()));
        let mut nearest = nearest[..6].to_vec();
        nearest.sort_by(f64::total_cmp);
        for (a, b) in s.eigenvalues.iter().zip(&nearest) {
            assert!((a - b).abs() < 1e-9 * b, "{a} vs {b}");
        }
    }

    fn lower<'a>(n: usize, m: &'a Csc) -> Lower<'a> {
        Lower {
            n,
            col_ptr: &m.0,
            row_idx: &m.1,
            values: &m.2,
        }
    }

    #[test]
    fn the_inertia_counts_the_eigenvalues_below_the_shift() {
        use faer::sparse::linalg::SupernodalThreshold;
        let n = 300;
        let (k, m) = chain(n, true);
        let dense = super::super::eigen::solve(
            &dense_of(n, &m.0, &m.1, &m.2),
            &dense_of(n, &k.0, &k.1, &k.2),
            Scaling::UnitModalMass,
        )
        .unwrap();
        for threshold in [
            SupernodalThreshold::FORCE_SIMPLICIAL,
            SupernodalThreshold::FORCE_SUPERNODAL,
        ] {
            for r in [0, 7, 40, n / 2, n - 2] {
                let sigma = 0.5 * (dense.eigenvalues[r] + dense.eigenvalues[r + 1]);
                let (cp, ri, va) = combine(lower(n, &k), lower(n, &m), 1.0, -sigma);
                let f = Factor::with(lower(n, &(cp, ri, va)), threshold).unwrap();
                let supernodal = f.supernodal();
                assert_eq!(
                    supernodal,
                    threshold == SupernodalThreshold::FORCE_SUPERNODAL
                );
                let want = Inertia {
                    negative: r + 1,
                    zero: 0,
                };
                assert_eq!(
                    f.inertia(),
                    want,
                    "sigma = {sigma}, supernodal {supernodal}"
                );
            }
        }
    }

    #[test]
    fn an_indefinite_stiffness_gives_its_negative_eigenvalues_first() {
        let n = 300;
        let ((kc, kr, mut kv), (mc, mr, mv)) = chain(n, true);
        // K - c M with c between the third and fourth eigenvalue: three below zero
        let m_dense = dense_of(n, &mc, &mr, &mv);
        let before = super::super::eigen::solve(
            &m_dense,
            &dense_of(n, &kc, &kr, &kv),
            Scaling::UnitModalMass,
        )
        .unwrap();
        let c = 0.5 * (before.eigenvalues[2] + before.eigenvalues[3]);
        for j in 0..n {
            kv[kc[j]] -= c * mv[j];
        }
        let k = Lower {
            n,
            col_ptr: &kc,
            row_idx: &kr,
            values: &kv,
        };
        let request = Request {
            count: 5,
            shift: None,
            scaling: Scaling::UnitModalMass,
        };
        let (s, _) = solve(
            lower(n, &(mc.clone(), mr.clone(), mv.clone())),
            k,
            request,
            &mut |_, _| {},
        )
        .unwrap();
        assert_eq!(s.below_zero, 3);
        assert!(!s.effort.dense);
        for r in 0..5 {
            let want = before.eigenvalues[r] - c;
            let got = s.eigenvalues[r];
            assert!(
                (got - want).abs() < 1e-9 * before.eigenvalues[5],
                "{r}: {got} vs {want}"
            );
            assert!(s.residuals[r] < 1e-6, "{r}: {}", s.residuals[r]);
        }
        assert!(s.eigenvalues[..3].iter().all(|l| *l < 0.0));
    }

    #[test]
    fn a_mass_matrix_with_a_negative_pivot_is_refused() {
        let n = 300;
        let ((kc, kr, kv), (mc, mr, mut mv)) = chain(n, true);
        // the trace stays positive
        mv[100] = -1.0;
        let r = solve(
            lower(n, &(mc, mr, mv)),
            lower(n, &(kc, kr, kv)),
            Request {
                count: 4,
                shift: None,
                scaling: Scaling::UnitModalMass,
            },
            &mut |_, _| {},
        );
        assert!(matches!(r, Err(ModalError::MassNotPositiveDefinite)));
    }
}
