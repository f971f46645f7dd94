//! Beams with lumped masses: flexibility influence coefficients from the beam-deflection
//! formulas (cantilever, simply supported, clamped-clamped; load anywhere, deflection
//! anywhere on either side of it), exact in the parameters, with Maxwell's reciprocity
//! checked; and the load-sharing lumping of a beam's own mass.

use super::error::Error;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use mdof_input::schema::{BeamSpec, Support};
use mdof_input::schema::{Loc, Problem};
use std::collections::HashMap;

/// One influence coefficient and the formula it came from.
#[derive(Clone, Debug)]
pub struct Coefficient {
    /// The station deflected (0-based): i of a_ij.
    pub row: usize,
    /// The station loaded (0-based): j of a_ij.
    pub col: usize,
    /// The formula for the deflection at x under a unit load at a, in problem-file syntax.
    pub formula: &'static str,
    /// a_ij, exactly in the parameters.
    pub value: RatFunc,
}

/// A lumped mass: its position and where its mass came from.
#[derive(Clone, Debug)]
pub struct Station {
    /// Its distance from the left end.
    pub at: RatFunc,
    /// A point mass placed there.
    pub point: RatFunc,
    /// Its share of the beam's own mass.
    pub share: RatFunc,
}

impl Station {
    /// Its lumped mass: the point mass plus its share.
    pub fn mass(&self) -> RatFunc {
        self.point.add(&self.share)
    }
}

/// A beam lumped into stations: the masses and the flexibility influence coefficients.
#[derive(Clone, Debug)]
pub struct BeamModel {
    /// How it is supported.
    pub support: Support,
    /// Its span L.
    pub length: RatFunc,
    /// Its flexural rigidity EI.
    pub ei: RatFunc,
    /// The active stations, left to right: the coordinates.
    pub stations: Vec<Station>,
    /// Mass shares that fall on the supports (inactive stations), dropped.
    pub dropped: Vec<(RatFunc, RatFunc)>,
    /// The number of segments of the load-sharing, when the beam has its own mass.
    pub segments: Option<usize>,
    /// Each influence coefficient with its formula.
    pub coefficients: Vec<Coefficient>,
    /// The flexibility matrix `[a]`, symmetric (Maxwell).
    pub flexibility: Matrix,
    /// The diagonal mass matrix of the stations.
    pub mass: Matrix,
}

fn int(n: i64) -> RatFunc {
    RatFunc::int(n)
}

/// Deflection at x under a unit load at a; `left` when x <= a.
pub fn deflection(
    support: Support,
    l: &RatFunc,
    ei: &RatFunc,
    a: &RatFunc,
    x: &RatFunc,
    left: bool,
) -> (RatFunc, &'static str) {
    let div = |n: RatFunc, d: RatFunc| n.div(&d).expect("EI and L are not zero");
    let six_ei = ei.mul(&int(6));
    match (support, left) {
        (Support::Cantilever, true) => (
            div(x.mul(x).mul(&a.mul(&int(3)).sub(x)), six_ei),
            "x^2*(3*a - x)/(6*EI)",
        ),
        (Support::Cantilever, false) => (
            div(a.mul(a).mul(&x.mul(&int(3)).sub(a)), six_ei),
            "a^2*(3*x - a)/(6*EI)",
        ),
        (Support::SimplySupported, true) => {
            let b = l.sub(a);
            (
                div(
                    b.mul(x).mul(&l.mul(l).sub(&b.mul(&b)).sub(&x.mul(x))),
                    six_ei.mul(l),
                ),
                "b*x*(L^2 - b^2 - x^2)/(6*EI*L), b = L - a",
            )
        }
        (Support::SimplySupported, false) => {
            let xr = l.sub(x);
            (
                div(
                    a.mul(&xr).mul(&l.mul(l).sub(&a.mul(a)).sub(&xr.mul(&xr))),
                    six_ei.mul(l),
                ),
                "a*(L - x)*(L^2 - a^2 - (L - x)^2)/(6*EI*L)",
            )
        }
        (Support::ClampedClamped, true) => {
            let b = l.sub(a);
            let inner = a
                .mul(l)
                .mul(&int(3))
                .sub(&a.mul(x).mul(&int(3)))
                .sub(&b.mul(x));
            (
                div(
                    b.mul(&b).mul(x).mul(x).mul(&inner),
                    six_ei.mul(&l.pow(3).expect("power")),
                ),
                "b^2*x^2*(3*a*L - 3*a*x - b*x)/(6*EI*L^3), b = L - a",
            )
        }
        (Support::ClampedClamped, false) => {
            let (b, xr) = (l.sub(a), l.sub(x));
            let inner = b
                .mul(l)
                .mul(&int(3))
                .sub(&b.mul(&xr).mul(&int(3)))
                .sub(&a.mul(&xr));
            (
                div(
                    a.mul(a).mul(&xr).mul(&xr).mul(&inner),
                    six_ei.mul(&l.pow(3).expect("power")),
                ),
                "a^2*(L - x)^2*(3*b*L - 3*b*(L - x) - a*(L - x))/(6*EI*L^3), b = L - a",
            )
        }
    }
}

/// Positions are compared at the parameter values, or with 1 for a parameter without one.
fn position(f: &RatFunc, values: &HashMap<Var, f64>) -> f64 {
    f.eval_f64(&|v| Some(values.get(&v).copied().unwrap_or(1.0)))
        .unwrap_or(f64::NAN)
}

/// An error when a value is zero or negative at the parameter values (where it has one).
fn positive(problem: &Problem, what: &'static str, f: &RatFunc, at: &Loc) -> Result<(), Error> {
    let values = problem.exact_values();
    let Some(v) = mdof_algebra::calculus::try_substitute(f, &values) else {
        return Ok(());
    };
    let negative =
        v.den().is_one() && v.num().is_monomial() && v.num().leading_coeff().is_negative();
    if v.is_zero() || negative || v.eval_f64(&|_| None).is_some_and(|x| x <= 0.0) {
        return Err(Error::BeamValueNotPositive {
            what,
            value: mdof_algebra::print::text(&v),
            at: at.clone(),
        });
    }
    Ok(())
}

/// The lumped model of a `[beam]`; an error for a length or EI that is not positive, or a
/// mass that coincides with another, falls off the beam or on a support.
pub(crate) fn build(problem: &Problem, spec: &BeamSpec) -> Result<BeamModel, Error> {
    let values = problem.numeric_values();
    let (l, ei) = (spec.length.value.clone(), spec.ei.value.clone());
    let l_num = position(&l, &values);
    if l_num.is_nan() || l_num <= 0.0 {
        return Err(Error::BeamLengthNotPositive {
            at: spec.length.loc.clone(),
        });
    }
    if ei.is_zero() {
        return Err(Error::BeamStiffnessZero {
            at: spec.ei.loc.clone(),
        });
    }
    positive(problem, "the bending stiffness EI", &ei, &spec.ei.loc)?;
    if let Some(d) = &spec.distributed {
        positive(
            problem,
            "the beam's distributed mass",
            &d.mass.value,
            &d.mass.loc,
        )?;
    }
    for pm in &spec.masses {
        positive(problem, "a point mass", &pm.mass.value, &pm.mass.loc)?;
    }
    let (mut stations, dropped, segments) = match &spec.distributed {
        Some(d) => load_sharing(spec.support, &l, &d.mass.value, d.stations),
        None => (Vec::new(), Vec::new(), None),
    };
    for pm in &spec.masses {
        let x = position(&pm.at.value, &values);
        let at_support = x.abs() <= 1e-12 * l_num
            || (spec.support != Support::Cantilever && (x - l_num).abs() <= 1e-12 * l_num);
        if at_support {
            return Err(Error::MassOnSupport {
                x: mdof_algebra::print::text(&pm.at.value),
                at: pm.at.loc.clone(),
            });
        }
        if !(x > 0.0 && x <= l_num * (1.0 + 1e-12)) {
            return Err(Error::MassOutsideBeam {
                x: mdof_algebra::print::text(&pm.at.value),
                length: mdof_algebra::print::text(&l),
                at: pm.at.loc.clone(),
            });
        }
        if spec.distributed.is_some() {
            match stations.iter_mut().find(|s| s.at == pm.at.value) {
                Some(s) => s.point = s.point.add(&pm.mass.value),
                None => {
                    let places: Vec<String> = stations
                        .iter()
                        .map(|s| mdof_algebra::print::text(&s.at))
                        .collect();
                    return Err(Error::MassBetweenStations {
                        stations: places.join(", "),
                        at: pm.at.loc.clone(),
                    });
                }
            }
        } else {
            if stations.iter().any(|s| s.at == pm.at.value) {
                return Err(Error::CoincidentMasses {
                    at: pm.at.loc.clone(),
                });
            }
            stations.push(Station {
                at: pm.at.value.clone(),
                point: pm.mass.value.clone(),
                share: RatFunc::zero(),
            });
        }
    }
    stations.sort_by(|a, b| position(&a.at, &values).total_cmp(&position(&b.at, &values)));
    let pos: Vec<f64> = stations.iter().map(|s| position(&s.at, &values)).collect();
    let (flexibility, coefficients) = influence(spec.support, &l, &ei, &stations, &pos);
    if let Some((i, j)) = flexibility.asymmetry() {
        return Err(Error::Reciprocity {
            i,
            j,
            at: spec.loc.clone(),
        });
    }
    let n = stations.len();
    let mass = Matrix::from_fn(n, n, |i, j| {
        if i == j {
            stations[i].mass()
        } else {
            RatFunc::zero()
        }
    });
    Ok(BeamModel {
        support: spec.support,
        length: l,
        ei,
        stations,
        dropped,
        segments,
        coefficients,
        flexibility,
        mass,
    })
}

/// Load sharing: `stations` active stations along the beam, each segment's mass split
/// between its end stations; returns the stations, the shares dropped at the supports and
/// the number of segments.
pub(crate) fn load_sharing(
    support: Support,
    l: &RatFunc,
    mass: &RatFunc,
    stations: usize,
) -> (Vec<Station>, Vec<(RatFunc, RatFunc)>, Option<usize>) {
    let n = stations;
    let s = match support {
        Support::Cantilever => n,
        _ => n + 1,
    };
    let share = mass.div(&int(s as i64)).expect("segments");
    let half = share.div(&int(2)).expect("two");
    let mut out = Vec::with_capacity(n);
    for i in 1..=n {
        let at = l.mul(&int(i as i64)).div(&int(s as i64)).expect("segments");
        let own = if support == Support::Cantilever && i == n {
            half.clone()
        } else {
            share.clone()
        };
        out.push(Station {
            at,
            point: RatFunc::zero(),
            share: own,
        });
    }
    let mut dropped = vec![(RatFunc::zero(), half.clone())];
    if support != Support::Cantilever {
        dropped.push((l.clone(), half));
    }
    (out, dropped, Some(s))
}

/// The flexibility matrix of stations at the given (numeric, for ordering) positions, and
/// the formula behind each coefficient.
pub(crate) fn influence(
    support: Support,
    l: &RatFunc,
    ei: &RatFunc,
    stations: &[Station],
    pos: &[f64],
) -> (Matrix, Vec<Coefficient>) {
    let n = stations.len();
    let mut coefficients = Vec::with_capacity(n * n);
    let mut flexibility = Matrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            let (value, formula) = deflection(
                support,
                l,
                ei,
                &stations[j].at,
                &stations[i].at,
                pos[i] <= pos[j],
            );
            flexibility.set(i, j, value.clone());
            coefficients.push(Coefficient {
                row: i,
                col: j,
                formula,
                value,
            });
        }
    }
    (flexibility, coefficients)
}
