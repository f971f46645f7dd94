//! Dunkerley's and Rayleigh's estimates of the fundamental frequency, and the whirling
//! speed of a shaft with point loads by the energy method and by Dunkerley.

use mdof_algebra::matrix::Matrix;
use mdof_algebra::RatFunc;

fn sum(v: impl IntoIterator<Item = RatFunc>) -> RatFunc {
    v.into_iter().fold(RatFunc::zero(), |a, b| a.add(&b))
}

fn quadratic(a: &Matrix, u: &[RatFunc]) -> RatFunc {
    sum(u.iter().zip(a.mul_vec(u)).map(|(x, y)| x.mul(&y)))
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
}

/// Dunkerley's estimate from the dynamic matrix D = a M; None when its trace is zero.
pub(crate) fn dunkerley(dynamic: &Matrix) -> Option<Dunkerley> {
    let terms: Vec<RatFunc> = (0..dynamic.rows())
        .map(|i| dynamic.get(i, i).clone())
        .collect();
    let trace = sum(terms.iter().cloned());
    let omega_squared = trace.recip()?;
    Some(Dunkerley {
        terms,
        trace,
        omega_squared,
    })
}

/// Rayleigh's quotient u^T K u / u^T M u (an upper bound on omega_1^2).
#[derive(Clone, Debug)]
pub struct Rayleigh {
    /// The trial vector u.
    pub trial: Vec<RatFunc>,
    /// Whether the trial is the static deflection under the weights.
    pub static_shape: bool,
    /// u^T K u.
    pub stiffness_form: RatFunc,
    /// u^T M u.
    pub mass_form: RatFunc,
    /// u^T K u / u^T M u: the estimate of omega^2.
    pub omega_squared: RatFunc,
}

/// The static deflection under the weights m_i g, up to the factor g: F (M 1).
pub(crate) fn static_shape(flexibility: &Matrix, mass: &Matrix) -> Vec<RatFunc> {
    let ones = vec![RatFunc::one(); mass.rows()];
    flexibility.mul_vec(&mass.mul_vec(&ones))
}

/// Rayleigh's quotient of a trial vector; None when u^T M u is zero.
pub(crate) fn rayleigh(
    mass: &Matrix,
    stiffness: &Matrix,
    trial: Vec<RatFunc>,
    static_shape: bool,
) -> Option<Rayleigh> {
    let stiffness_form = quadratic(stiffness, &trial);
    let mass_form = quadratic(mass, &trial);
    let omega_squared = stiffness_form.div(&mass_form)?;
    Some(Rayleigh {
        trial,
        static_shape,
        stiffness_form,
        mass_form,
        omega_squared,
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
    let dunkerley = dunkerley(&flexibility.mul(mass))?;
    Some(Whirling {
        deflections,
        sum_my,
        sum_my2,
        energy_omega_squared,
        dunkerley,
    })
}
