//! Dunkerley's and Rayleigh's estimates of the fundamental frequency, and the whirling
//! speed of a shaft with point loads by the energy method and by Dunkerley.

use super::Swept;
use crate::mechanics::lagrange::Linear;
use crate::modal::eigen::{mat_vec, ModalSolution};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};

fn sum(v: impl IntoIterator<Item = RatFunc>) -> RatFunc {
    v.into_iter().fold(RatFunc::zero(), |a, b| a.add(&b))
}

fn quadratic(a: &Matrix, u: &[RatFunc]) -> RatFunc {
    sum(u.iter().zip(a.mul_vec(u)).map(|(x, y)| x.mul(&y)))
}

/// The eigenvalue an estimate bounds, by the determinant method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    /// The mode (0-based, lowest first).
    pub mode: usize,
    /// Its omega^2 by the determinant method, where every value is given.
    pub omega_squared: Option<f64>,
}

impl Bound {
    fn of(mode: usize, solution: Option<&ModalSolution>) -> Bound {
        Bound {
            mode,
            omega_squared: solution.and_then(|s| s.eigenvalues.get(mode).copied()),
        }
    }
}

/// Dunkerley: 1/omega_1^2 ~ trace(D) = sum of D_ii; each term is 1/omega_ii^2.
#[derive(Clone, Debug)]
pub struct Dunkerley {
    /// D_ii = (a M)_ii, the inverse square of each mass's frequency alone.
    pub terms: Vec<RatFunc>,
    /// trace(D) = sum of the terms: the estimate of 1/omega_1^2.
    pub trace: RatFunc,
    /// The estimate of omega_1^2 (a lower bound).
    pub omega_squared: RatFunc,
    /// The rigid-body modes swept out of D first (a free system), none when K is invertible.
    pub rigid_swept: usize,
    /// The eigenvalue it bounds: the lowest elastic one.
    pub bounds: Bound,
}

/// Dunkerley's estimate from the dynamic matrix D = a M (with a free system's rigid-body
/// modes swept out); None when its trace is zero.
pub(crate) fn dunkerley(swept: &Swept, solution: Option<&ModalSolution>) -> Option<Dunkerley> {
    let mut d = dunkerley_of(&swept.dynamic)?;
    d.rigid_swept = swept.rigid.len();
    d.bounds = Bound::of(swept.rigid.len(), solution);
    Some(d)
}

fn dunkerley_of(dynamic: &Matrix) -> Option<Dunkerley> {
    let terms: Vec<RatFunc> = (0..dynamic.rows())
        .map(|i| dynamic.get(i, i).clone())
        .collect();
    let trace = sum(terms.iter().cloned());
    let omega_squared = trace.recip()?;
    Some(Dunkerley {
        terms,
        trace,
        omega_squared,
        rigid_swept: 0,
        bounds: Bound {
            mode: 0,
            omega_squared: None,
        },
    })
}

/// Rayleigh's quotient u^T K u / u^T M u: an upper bound on the lowest eigenvalue whose
/// mode the trial is not M-orthogonal to.
#[derive(Clone, Debug)]
pub struct Rayleigh {
    /// The trial vector u.
    pub trial: Vec<RatFunc>,
    /// Whether the trial is the static deflection under the weights.
    pub static_shape: bool,
    /// The rigid-body modes swept out of the static deflection (a free system).
    pub rigid_swept: usize,
    /// The weights move the free system rigidly only, so the trial is D applied to the
    /// ramp (1, 2, ..., n) instead of to the weights.
    pub ramp: bool,
    /// u^T K u.
    pub stiffness_form: RatFunc,
    /// u^T M u.
    pub mass_form: RatFunc,
    /// u^T K u / u^T M u: the estimate of omega^2.
    pub omega_squared: RatFunc,
    /// The eigenvalue it bounds.
    pub bounds: Bound,
}

/// The static deflection under the weights m_i g, up to the factor g: D 1 = F (M 1) (a
/// free system's rigid-body modes swept out of D). When the weights only move a free
/// system rigidly (D 1 = 0), D applied to the ramp (1, 2, ..., n), matrix iteration's start
/// for a free system, and true for the ramp.
pub(crate) fn static_shape(dynamic: &Matrix) -> (Vec<RatFunc>, bool) {
    let n = dynamic.rows();
    let u = dynamic.mul_vec(&vec![RatFunc::one(); n]);
    if u.iter().any(|x| !x.is_zero()) {
        return (u, false);
    }
    let ramp: Vec<RatFunc> = (1..=n).map(|i| RatFunc::int(i as i64)).collect();
    (dynamic.mul_vec(&ramp), true)
}

/// The lowest mode a trial is not M-orthogonal to: by the numeric modes where every value
/// is given, else exactly against the rigid-body modes (the first elastic mode when the
/// trial is M-orthogonal to all of them).
fn bounded_mode(
    lin: &Linear,
    trial: &[RatFunc],
    solution: Option<&ModalSolution>,
    value: &dyn Fn(Var) -> Option<f64>,
) -> usize {
    let numeric = |v: &[RatFunc]| -> Option<Vec<f64>> {
        v.iter().map(|x| x.eval_f64(&|s| value(s))).collect()
    };
    let mass: Option<Vec<Vec<f64>>> = (0..lin.mass.rows())
        .map(|i| numeric(lin.mass.row(i)))
        .collect();
    if let (Some(s), Some(m), Some(u)) = (solution, mass, numeric(trial)) {
        let mu = mat_vec(&m, &u);
        let norm = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(a, b)| a * b).sum::<f64>();
        let uu = norm(&u, &mu).abs().sqrt();
        let found = s.modes.iter().position(|phi| {
            let pp = norm(phi, &mat_vec(&m, phi)).abs().sqrt();
            norm(phi, &mu).abs() > 1e-9 * pp * uu
        });
        return found.unwrap_or(0);
    }
    let rigid = lin.mass.orthogonalise(lin.stiffness.null_space());
    if rigid.iter().all(|r| lin.mass.inner(r, trial).is_zero()) {
        rigid.len()
    } else {
        0
    }
}

/// Rayleigh's quotient of a trial vector (`swept`: the static deflection, with so many
/// rigid-body modes swept out, and whether from the ramp); None when u^T M u is zero.
pub(crate) fn rayleigh(
    lin: &Linear,
    trial: Vec<RatFunc>,
    swept: Option<(usize, bool)>,
    solution: Option<&ModalSolution>,
    value: &dyn Fn(Var) -> Option<f64>,
) -> Option<Rayleigh> {
    let stiffness_form = quadratic(&lin.stiffness, &trial);
    let mass_form = quadratic(&lin.mass, &trial);
    let omega_squared = stiffness_form.div(&mass_form)?;
    let bounds = Bound::of(bounded_mode(lin, &trial, solution, value), solution);
    Some(Rayleigh {
        trial,
        static_shape: swept.is_some(),
        rigid_swept: swept.map_or(0, |s| s.0),
        ramp: swept.is_some_and(|s| s.1),
        stiffness_form,
        mass_form,
        omega_squared,
        bounds,
    })
}

/// A shaft with point loads: static deflections y = F (m g), the energy method
/// omega^2 = g sum m y / sum m y^2, and Dunkerley 1/omega^2 = sum 1/omega_ii^2.
#[derive(Clone, Debug)]
pub struct Whirling {
    /// The static deflections y = F (m g).
    pub deflections: Vec<RatFunc>,
    /// sum m_i y_i.
    pub sum_my: RatFunc,
    /// sum m_i y_i^2.
    pub sum_my2: RatFunc,
    /// g sum m y / sum m y^2: the energy method's omega^2.
    pub energy_omega_squared: RatFunc,
    /// Dunkerley's estimate of the same.
    pub dunkerley: Dunkerley,
}

/// The whirling speed of a shaft with point loads by the energy method and by Dunkerley's; None when a sum is zero.
pub(crate) fn whirling(flexibility: &Matrix, mass: &Matrix, g: &RatFunc) -> Option<Whirling> {
    let n = mass.rows();
    let weights: Vec<RatFunc> = (0..n).map(|i| mass.get(i, i).mul(g)).collect();
    let deflections = flexibility.mul_vec(&weights);
    let m = |i: usize| mass.get(i, i).clone();
    let sum_my = sum((0..n).map(|i| m(i).mul(&deflections[i])));
    let sum_my2 = sum((0..n).map(|i| m(i).mul(&deflections[i]).mul(&deflections[i])));
    let energy_omega_squared = g.mul(&sum_my).div(&sum_my2)?;
    let dunkerley = dunkerley_of(&flexibility.mul(mass))?;
    Some(Whirling {
        deflections,
        sum_my,
        sum_my2,
        energy_omega_squared,
        dunkerley,
    })
}
