//! Matrix iteration (the power method) on D = K^-1 M, D u = (1/omega^2) u; higher modes by
//! sweeping with S = I - sum u u^T M / (u^T M u); the highest mode from D^-1 = M^-1 K;
//! the shifted form (K + s M)^-1 M when K is singular.

use crate::modal::eigen::{dot, mat_vec, Dense};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::poly::Q;
use mdof_algebra::RatFunc;

/// Which operator is iterated.
#[derive(Clone, Debug, PartialEq)]
pub enum Operator {
    /// D = K^-1 M (or a M): converges to the lowest mode, omega^2 = 1/factor.
    Dynamic,
    /// D^-1 = M^-1 K: converges to the highest mode, omega^2 = factor.
    Inverse,
    /// (K + s M)^-1 M: for a singular K, omega^2 = 1/factor - s.
    Shifted(RatFunc),
}

/// How earlier modes are swept out.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Orthogonality {
    /// S = I - u u^T M / (u^T M u): correct for the generalised problem.
    Mass,
    /// S = I - u u^T / (u^T u): wrong unless M is a multiple of I (kept to show why).
    Plain,
}

/// One step: D u, the factor taken out, the normalised vector, the estimate of omega^2.
#[derive(Clone, Debug)]
pub struct ExactStep {
    /// D u for the current vector u.
    pub product: Vec<RatFunc>,
    /// The factor taken out (the first non-zero component of D u).
    pub factor: RatFunc,
    /// D u divided by the factor: the next vector.
    pub vector: Vec<RatFunc>,
    /// The estimate of omega^2 from the factor.
    pub estimate: RatFunc,
}

/// One step in floating point, as `ExactStep`.
#[derive(Clone, Debug)]
pub struct NumericStep {
    /// D u for the current vector u.
    pub product: Vec<f64>,
    /// The factor taken out.
    pub factor: f64,
    /// D u divided by the factor: the next vector.
    pub vector: Vec<f64>,
    /// The estimate of omega^2 from the factor.
    pub estimate: f64,
}

/// omega^2 from the normalising factor.
fn estimate_exact(op: &Operator, factor: &RatFunc) -> RatFunc {
    match op {
        Operator::Dynamic => factor.recip().expect("factor is not zero"),
        Operator::Inverse => factor.clone(),
        Operator::Shifted(s) => factor.recip().expect("factor is not zero").sub(s),
    }
}

fn estimate_numeric(op: &Operator, factor: f64, shift: f64) -> f64 {
    match op {
        Operator::Dynamic => 1.0 / factor,
        Operator::Inverse => factor,
        Operator::Shifted(_) => 1.0 / factor - shift,
    }
}

/// The sweeping matrix that removes the given modes (exact).
pub(crate) fn sweeping_exact(modes: &[Vec<RatFunc>], mass: &Matrix, kind: Orthogonality) -> Matrix {
    let n = mass.rows();
    let mut s = Matrix::identity(n);
    for u in modes {
        let w: Vec<RatFunc> = match kind {
            Orthogonality::Mass => mass.transpose().mul_vec(u),
            Orthogonality::Plain => u.clone(),
        };
        let norm = u
            .iter()
            .zip(&w)
            .fold(RatFunc::zero(), |acc, (a, b)| acc.add(&a.mul(b)));
        let outer = Matrix::from_fn(n, n, |i, j| {
            u[i].mul(&w[j]).div(&norm).expect("mode is not zero")
        });
        s = s.sub(&outer);
    }
    s
}

/// The sweeping matrix (numeric).
pub fn sweeping_numeric(modes: &[Vec<f64>], mass: &Dense, kind: Orthogonality) -> Dense {
    let n = mass.len();
    let mut s: Dense = (0..n)
        .map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect())
        .collect();
    for u in modes {
        let w: Vec<f64> = match kind {
            Orthogonality::Mass => (0..n)
                .map(|j| (0..n).map(|i| u[i] * mass[i][j]).sum())
                .collect(),
            Orthogonality::Plain => u.clone(),
        };
        let norm = dot(u, &w);
        for i in 0..n {
            for j in 0..n {
                s[i][j] -= u[i] * w[j] / norm;
            }
        }
    }
    s
}

/// The component that normalises: the first non-zero one.
fn pivot_exact(v: &[RatFunc]) -> Option<usize> {
    v.iter().position(|x| !x.is_zero())
}

/// A fixed number of exact iterations from `start`.
/// Why an exact iteration stopped.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum ExactStall {
    /// D u vanished: the trial vector lies in what has been swept out.
    Vanished,
    /// The iterates in the parameters outgrew `MAX_ITERATE_SIZE` (after this many steps).
    TooLarge(usize),
}

/// The largest size an exact iterate's entry may reach: its terms weighted by the bits of
/// their coefficients (beyond this, exact arithmetic in the parameters gets slow).
pub(crate) const MAX_ITERATE_SIZE: u64 = 2500;

fn size(f: &RatFunc) -> u64 {
    [f.num(), f.den()]
        .iter()
        .flat_map(|p| p.terms())
        .map(|(_, c)| 1 + c.numer().bits() + c.denom().bits())
        .sum()
}

/// A fixed number of iterations in exact arithmetic, each D u normalised by its first
/// non-zero component; stalls when D u vanishes or the iterates grow too large.
pub(crate) fn iterate_exact(
    d: &Matrix,
    start: &[RatFunc],
    op: &Operator,
    iterations: usize,
) -> Result<Vec<ExactStep>, ExactStall> {
    let mut u = start.to_vec();
    let mut steps = Vec::with_capacity(iterations);
    for done in 0..iterations {
        let product = d.mul_vec(&u);
        if product.iter().any(|x| size(x) > MAX_ITERATE_SIZE) {
            return Err(ExactStall::TooLarge(done));
        }
        let k = pivot_exact(&product).ok_or(ExactStall::Vanished)?;
        let factor = product[k].clone();
        let vector: Vec<RatFunc> = product
            .iter()
            .map(|x| x.div(&factor).expect("pivot is not zero"))
            .collect();
        let estimate = estimate_exact(op, &factor);
        u = vector.clone();
        steps.push(ExactStep {
            product,
            factor,
            vector,
            estimate,
        });
    }
    Ok(steps)
}

/// Why a numeric iteration stopped without an answer.
#[derive(Clone, Debug, PartialEq)]
pub enum Stall {
    /// D u vanished: the trial vector lies in what has been swept out.
    Vanished,
    /// The estimate still changed by more than the tolerance after the cap.
    NotConverged {
        /// The last estimate of omega^2.
        last: f64,
        /// Its relative change in the last iteration.
        change: f64,
    },
}

/// Iterate numerically: a fixed count, or until the relative change of the estimate is
/// below `tolerance` (at most `cap` iterations). Normalised by the largest component.
pub fn iterate_numeric(
    d: &Dense,
    start: &[f64],
    op: &Operator,
    shift: f64,
    fixed: Option<usize>,
    tolerance: f64,
    cap: usize,
) -> Result<Vec<NumericStep>, (Stall, Vec<NumericStep>)> {
    let mut u = start.to_vec();
    let mut steps: Vec<NumericStep> = Vec::new();
    let limit = fixed.unwrap_or(cap);
    for _ in 0..limit {
        let product = mat_vec(d, &u);
        let biggest = product.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let scale = u
            .iter()
            .fold(0.0f64, |m, x| m.max(x.abs()))
            .max(f64::MIN_POSITIVE);
        if biggest <= 1e-14 * scale * d.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs())) {
            return Err((Stall::Vanished, steps));
        }
        // the first component of largest magnitude, with its sign
        let k = product
            .iter()
            .position(|x| x.abs() >= biggest * (1.0 - 1e-12))
            .expect("a largest component");
        let factor = product[k];
        let vector: Vec<f64> = product.iter().map(|x| x / factor).collect();
        let estimate = estimate_numeric(op, factor, shift);
        // relative to omega^2 + s, which is not zero even for a rigid-body mode
        let scale = (estimate + shift)
            .abs()
            .max(estimate.abs())
            .max(f64::MIN_POSITIVE);
        let change = steps.last().map(|s| (estimate - s.estimate).abs() / scale);
        let moved = steps.last().map_or(f64::INFINITY, |s| {
            s.vector
                .iter()
                .zip(&vector)
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
        });
        u = vector.clone();
        steps.push(NumericStep {
            product,
            factor,
            vector,
            estimate,
        });
        if fixed.is_none() && change.is_some_and(|c| c < tolerance) && moved < tolerance.sqrt() {
            return Ok(steps);
        }
    }
    if fixed.is_none() {
        let n = steps.len();
        let change = if n >= 2 {
            let (a, b) = (&steps[n - 1], &steps[n - 2]);
            let scale = (a.estimate + shift)
                .abs()
                .max(a.estimate.abs())
                .max(f64::MIN_POSITIVE);
            let moved = a
                .vector
                .iter()
                .zip(&b.vector)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            ((a.estimate - b.estimate).abs() / scale).max(moved)
        } else {
            f64::INFINITY
        };
        return Err((
            Stall::NotConverged {
                last: steps.last().map_or(f64::NAN, |s| s.estimate),
                change,
            },
            steps,
        ));
    }
    Ok(steps)
}

/// |u^T M v| / (|u|_M |v|_M): 1 when u and v are the same mode.
pub fn mass_cosine(u: &[f64], v: &[f64], mass: &Dense) -> f64 {
    let (mu, mv) = (mat_vec(mass, u), mat_vec(mass, v));
    dot(u, &mv).abs() / (dot(u, &mu).sqrt() * dot(v, &mv).sqrt())
}

/// A vector of rationals as constant rational functions.
pub(crate) fn q_vector(v: &[Q]) -> Vec<RatFunc> {
    v.iter().map(|q| RatFunc::constant(q.clone())).collect()
}

/// The product of two square dense matrices.
pub(crate) fn dense_mul(a: &Dense, b: &Dense) -> Dense {
    let n = a.len();
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| (0..n).map(|k| a[i][k] * b[k][j]).sum())
                .collect()
        })
        .collect()
}
