//! The frame of a forced response, before any receptance: the damping model the routes
//! use, the undamped natural frequencies, the frequencies to evaluate at, and each input's
//! excitation b(omega), exactly.

use super::{DampingModel, Request, Setup};
use crate::mechanics::lagrange::Linear;
use crate::modal::eigen::ModalSolution;
use mdof_algebra::calculus::{partial, substitute};
use mdof_algebra::complex::Complex;
use mdof_algebra::{RatFunc, Var};
use mdof_input::response::{Frequencies, FrequencySpec, Input, InputKind, Spacing};
use std::collections::HashMap;

/// The damping model of the routes: modal ratios when given, else what C is.
pub(super) fn damping_model(setup: &Setup, request: &Request) -> DampingModel {
    if request.modal_damping.is_some() {
        DampingModel::Modal
    } else if setup.linear.damping.is_zero() {
        DampingModel::None
    } else if setup.proportional == Some(true) {
        DampingModel::Proportional
    } else {
        DampingModel::General
    }
}

/// The undamped natural frequencies (rad/s) of the numeric modes, none without them.
pub(super) fn natural_frequencies(solution: Option<&ModalSolution>) -> Vec<f64> {
    solution
        .map(|s| s.eigenvalues.iter().map(|l| l.max(0.0).sqrt()).collect())
        .unwrap_or_default()
}

/// The frequencies a response is evaluated at.
pub(crate) struct Grid {
    /// In rad/s (empty without numbers).
    pub(crate) omegas: Vec<f64>,
    /// Exactly, for a list.
    pub(crate) exact: Option<Vec<RatFunc>>,
    /// How a sweep's frequencies are spaced (None for a list).
    pub(crate) spacing: Option<Spacing>,
}

impl Grid {
    /// A sweep with enough points to find peaks and minima on.
    pub(super) fn swept(&self) -> bool {
        self.spacing.is_some() && self.omegas.len() >= 3
    }
}

/// The frequencies in rad/s.
pub(crate) fn frequencies(
    spec: &FrequencySpec,
    natural: &[f64],
    values: &HashMap<Var, RatFunc>,
) -> Grid {
    let f = |x: &RatFunc| x.eval_f64(&|_| None);
    let sweep = |omegas: Vec<f64>, spacing: Spacing| Grid {
        omegas,
        exact: None,
        spacing: Some(spacing),
    };
    match &spec.values {
        Frequencies::List(v) => {
            let v: Vec<RatFunc> = v.iter().map(|x| substitute(x, values)).collect();
            let nums: Option<Vec<f64>> = v.iter().map(f).collect();
            Grid {
                omegas: nums.unwrap_or_default(),
                exact: Some(v),
                spacing: None,
            }
        }
        Frequencies::Sweep {
            from,
            to,
            points,
            spacing,
        } => {
            let (Some(a), Some(b)) = (f(from), f(to)) else {
                return sweep(Vec::new(), *spacing);
            };
            sweep(sweep_points(a, b, *points, *spacing), *spacing)
        }
        Frequencies::Default => {
            let elastic: Vec<f64> = natural.iter().copied().filter(|w| *w > 0.0).collect();
            let lo = elastic.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = elastic.iter().copied().fold(0.0, f64::max);
            if !(lo.is_finite() && hi > 0.0) {
                return sweep(Vec::new(), Spacing::Log);
            }
            sweep(
                sweep_points(lo / 4.0, hi * 2.0, DEFAULT_POINTS, Spacing::Log),
                Spacing::Log,
            )
        }
    }
}

/// Points of a sweep without a `frequencies` key.
pub(crate) const DEFAULT_POINTS: usize = 400;

/// `points` frequencies from `a` to `b`, both ends included.
pub fn sweep_points(a: f64, b: f64, points: usize, spacing: Spacing) -> Vec<f64> {
    let last = (points - 1).max(1) as f64;
    (0..points)
        .map(|i| {
            let t = i as f64 / last;
            match spacing {
                Spacing::Log => {
                    if i + 1 == points {
                        b
                    } else {
                        a * (b / a).powf(t)
                    }
                }
                Spacing::Linear => {
                    if i + 1 == points {
                        b
                    } else {
                        a + (b - a) * t
                    }
                }
            }
        })
        .collect()
}

/// What drives the system: each input's excitation b(omega) = b0 + j omega b1 - omega^2 b2.
pub(super) struct Drive {
    /// b0, b1 and b2 of each input, exactly.
    pub(super) parts: Vec<[Vec<RatFunc>; 3]>,
    /// b(omega) of each input, exactly in omega.
    pub(super) exact: Vec<Vec<Complex>>,
}

/// Each input's excitation, exactly: a unit vector for a force, the force vector's
/// couplings to h, h' and h'' for a base motion.
pub(super) fn excitations(linear: &Linear, inputs: &[Input]) -> Drive {
    let parts = excitation_parts(linear, inputs);
    let exact = parts.iter().map(exact_excitation).collect();
    Drive { parts, exact }
}

fn excitation_parts(linear: &Linear, inputs: &[Input]) -> Vec<[Vec<RatFunc>; 3]> {
    let n = linear.mass.rows();
    inputs
        .iter()
        .map(|i| match i.kind {
            InputKind::Force(c) => [
                (0..n)
                    .map(|a| {
                        if a == c {
                            RatFunc::one()
                        } else {
                            RatFunc::zero()
                        }
                    })
                    .collect(),
                vec![RatFunc::zero(); n],
                vec![RatFunc::zero(); n],
            ],
            InputKind::Base {
                var,
                velocity,
                acceleration,
            } => [var, velocity, acceleration]
                .map(|v| linear.forces.iter().map(|f| partial(f, v)).collect()),
        })
        .collect()
}

fn exact_excitation(parts: &[Vec<RatFunc>; 3]) -> Vec<Complex> {
    let w = RatFunc::var(super::closed::omega());
    let w2 = w.mul(&w);
    (0..parts[0].len())
        .map(|a| Complex::new(parts[0][a].sub(&w2.mul(&parts[2][a])), w.mul(&parts[1][a])))
        .collect()
}
