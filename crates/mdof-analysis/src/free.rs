//! The free response from the initial conditions of `[initial]`: the modal initial
//! values q_r(0) = phi_r^T M x(0) / m_r and q_r'(0) = phi_r^T M x'(0) / m_r, each modal
//! coordinate's motion (a_r cos omega_r t + b_r sin omega_r t; a_r + b_r t for a rigid-body
//! mode; a_r cosh s_r t + b_r sinh s_r t for a diverging one; decaying for proportional
//! damping), and x(t) = sum_r phi_r q_r(t): exactly where the modes are exact, in numbers
//! where there are values, with the initial conditions reproduced as its self-check.

use super::{Damping, Mode, Values};
use mdof_algebra::calculus::try_substitute;
use mdof_algebra::elementary::{cos, sin, sqrt};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use mdof_input::initial::InitialSpec;
use mdof_model::mechanics::system::LinearSystem;
use mdof_model::modal::eigen::ModalSolution;

/// How a modal coordinate moves.
#[derive(Clone, Debug, PartialEq)]
pub enum Motion {
    /// a cos(omega t) + b sin(omega t).
    Oscillating {
        /// The natural frequency, rad/s.
        omega: f64,
    },
    /// a + b t.
    Rigid,
    /// a cosh(s t) + b sinh(s t): an unstable mode.
    Diverging {
        /// The growth rate s = sqrt(-lambda), 1/s.
        rate: f64,
    },
    /// e^(-zeta omega t) (a cos(omega_d t) + b sin(omega_d t)), proportional damping below
    /// critical.
    Damped {
        /// The undamped natural frequency, rad/s.
        omega: f64,
        /// The modal damping ratio, below 1.
        zeta: f64,
        /// The damped frequency omega_d = omega sqrt(1 - zeta^2), rad/s.
        damped: f64,
    },
}

impl Motion {
    /// q(t) for the coefficients a and b.
    pub(crate) fn at(&self, a: f64, b: f64, t: f64) -> f64 {
        match *self {
            Motion::Oscillating { omega } => a * (omega * t).cos() + b * (omega * t).sin(),
            Motion::Rigid => a + b * t,
            Motion::Diverging { rate } => a * (rate * t).cosh() + b * (rate * t).sinh(),
            Motion::Damped {
                omega,
                zeta,
                damped,
            } => (-zeta * omega * t).exp() * (a * (damped * t).cos() + b * (damped * t).sin()),
        }
    }
    /// q'(t) for the coefficients a and b.
    fn rate_at(&self, a: f64, b: f64, t: f64) -> f64 {
        match *self {
            Motion::Oscillating { omega } => {
                omega * (-a * (omega * t).sin() + b * (omega * t).cos())
            }
            Motion::Rigid => b,
            Motion::Diverging { rate } => rate * (a * (rate * t).sinh() + b * (rate * t).cosh()),
            Motion::Damped {
                omega,
                zeta,
                damped,
            } => {
                let decay = zeta * omega;
                let (c, s) = ((damped * t).cos(), (damped * t).sin());
                (-decay * t).exp() * (-decay * (a * c + b * s) + damped * (-a * s + b * c))
            }
        }
    }
    /// b from q(0) and q'(0).
    fn b(&self, q0: f64, v0: f64) -> f64 {
        match *self {
            Motion::Oscillating { omega } => v0 / omega,
            Motion::Rigid => v0,
            Motion::Diverging { rate } => v0 / rate,
            Motion::Damped {
                omega,
                zeta,
                damped,
            } => (v0 + zeta * omega * q0) / damped,
        }
    }
}

/// One mode's part of the free response.
#[derive(Clone, Debug)]
pub struct ModalStart {
    /// How its modal coordinate moves.
    pub motion: Motion,
    /// q_r(0) = phi_r^T M x(0) / m_r.
    pub(crate) q0: f64,
    /// q_r'(0).
    pub(crate) v0: f64,
    /// The coefficient a of `motion`: q_r(0).
    pub a: f64,
    /// The coefficient b of `motion`, from q_r(0) and q_r'(0).
    pub b: f64,
    /// a exactly, where every mode is exact.
    pub a_exact: Option<RatFunc>,
    /// b exactly, where every mode is exact and this one is undamped and does not diverge.
    pub b_exact: Option<RatFunc>,
}

/// Why the free response has no numbers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Unavailable {
    /// Some parameter has no value and the modes are not all exact.
    NoValues,
    /// C is not proportional (or a mode is damped at or above critical): the modes do not
    /// uncouple the damped equations.
    Damping,
    /// The modal sums leave floating point (values near 1e308): no numbers are given, and
    /// no self-check is claimed.
    Overflow,
}

/// The free response from the initial conditions of `[initial]`.
#[derive(Clone, Debug)]
pub struct FreeResponse {
    /// x(0) and x'(0), exactly (SI) and in numbers where there are values.
    pub x0_exact: Vec<RatFunc>,
    /// x'(0), exactly (SI).
    pub v0_exact: Vec<RatFunc>,
    /// Per mode, in the order of the modes; empty when there are no numbers.
    pub modes: Vec<ModalStart>,
    /// a_r = q_r(0) and b_r exactly, per mode, where every mode is exact (b_r where the
    /// mode is undamped and does not diverge).
    pub modal_exact: Option<Vec<(RatFunc, Option<RatFunc>)>>,
    /// x_i(t) exactly, per coordinate, where every mode is exact and undamped.
    pub exact: Option<Vec<RatFunc>>,
    /// With `exact`: the exact modes (phi_r, lambda_r = omega_r^2).
    pub exact_modes: Vec<(Vec<RatFunc>, RatFunc)>,
    /// The exact forms are at the parameter values (otherwise in the parameters).
    pub exact_at_values: bool,
    /// The largest |x(0) - x0| and |x'(0) - v0| of the modal sum, relative to the largest
    /// initial value: the self-check.
    pub residual: Option<f64>,
    /// x(t) sampled over three periods of the slowest mode, or one period of the beat of
    /// two close excited frequencies when that is longer: (t, x_i(t) per coordinate).
    pub samples: Vec<(f64, Vec<f64>)>,
    /// The period of the beat the samples span, when they span one (s).
    pub beat: Option<f64>,
    /// Why `modes` and `samples` are empty, when they are.
    pub unavailable: Option<Unavailable>,
}

/// The time variable of x(t).
pub(crate) fn time() -> Var {
    Var::symbol("t")
}

/// Points of the plotted history.
const SAMPLES: usize = 241;
/// Periods of the slowest oscillating mode plotted.
const PERIODS: f64 = 3.0;
/// Two frequencies beat when they differ by at most this fraction of their mean; the
/// plot then lasts one period of the beat, unless that is more than `BEAT_PERIODS`
/// periods of their mean.
const BEAT: f64 = 0.3;
const BEAT_PERIODS: f64 = 40.0;
/// Samples per period of the fastest excited oscillation, and the most samples.
const POINTS_PER_PERIOD: f64 = 24.0;
const MOST_SAMPLES: usize = 1201;

pub(super) fn analyse(
    spec: &InitialSpec,
    system: &LinearSystem,
    values: &Values,
    modes: &[Mode],
    solution: Option<&ModalSolution>,
    damping: Option<&Damping>,
) -> FreeResponse {
    let n = system.linear.mass.rows();
    let vector = |list: &[(usize, mdof_input::schema::Expression)]| {
        let mut v = vec![RatFunc::zero(); n];
        for (i, e) in list {
            v[*i] = e.value.clone();
        }
        v
    };
    let x0_exact = vector(&spec.displacements);
    let v0_exact = vector(&spec.velocities);
    let damped = damping.is_some();
    let at_values = solution.is_some();
    let (modal_exact, exact, exact_modes) = exact_response(
        system, values, modes, &x0_exact, &v0_exact, at_values, damped,
    );
    let mut out = FreeResponse {
        x0_exact,
        v0_exact,
        modes: Vec::new(),
        modal_exact,
        exact,
        exact_modes,
        exact_at_values: at_values,
        residual: None,
        samples: Vec::new(),
        beat: None,
        unavailable: None,
    };
    let Some(solution) = solution else {
        out.unavailable = Some(Unavailable::NoValues);
        return out;
    };
    let numbers = |v: &[RatFunc]| -> Option<Vec<f64>> {
        v.iter().map(|x| x.eval_f64(&|s| values.get(s))).collect()
    };
    let (Some(x0), Some(v0)) = (numbers(&out.x0_exact), numbers(&out.v0_exact)) else {
        out.unavailable = Some(Unavailable::NoValues);
        return out;
    };
    let Some(mass) = super::numeric_matrix(&system.linear.mass, &|v| values.get(v)) else {
        out.unavailable = Some(Unavailable::NoValues);
        return out;
    };
    let motions: Option<Vec<Motion>> = modes
        .iter()
        .enumerate()
        .map(|(r, mode)| motion(mode, r, solution, damping))
        .collect();
    let Some(motions) = motions else {
        out.unavailable = Some(Unavailable::Damping);
        return out;
    };
    use mdof_model::modal::eigen::{dot, mat_vec};
    let mx0 = mat_vec(&mass, &x0);
    let mv0 = mat_vec(&mass, &v0);
    out.modes = motions
        .into_iter()
        .enumerate()
        .map(|(r, motion)| {
            let phi = &solution.modes[r];
            let m = solution.modal_mass[r];
            let (q0, qv0) = (dot(phi, &mx0) / m, dot(phi, &mv0) / m);
            let (a_exact, b_exact) = match &out.modal_exact {
                Some(e) => (Some(e[r].0.clone()), e[r].1.clone()),
                None => (None, None),
            };
            ModalStart {
                b: motion.b(q0, qv0),
                a: q0,
                q0,
                v0: qv0,
                motion,
                a_exact,
                b_exact,
            }
        })
        .collect();
    let state = |t: f64| -> (Vec<f64>, Vec<f64>) {
        let mut x = vec![0.0; n];
        let mut v = vec![0.0; n];
        for (r, s) in out.modes.iter().enumerate() {
            let (q, qd) = (s.motion.at(s.a, s.b, t), s.motion.rate_at(s.a, s.b, t));
            for i in 0..n {
                x[i] += solution.modes[r][i] * q;
                v[i] += solution.modes[r][i] * qd;
            }
        }
        (x, v)
    };
    let (x, v) = state(0.0);
    let (span, count, beat) = plotted_span(&out.modes);
    let samples: Vec<(f64, Vec<f64>)> = (0..count)
        .map(|k| {
            let t = span * k as f64 / (count - 1) as f64;
            (t, state(t).0)
        })
        .collect();
    let modal = out.modes.iter().flat_map(|m| [m.q0, m.v0, m.a, m.b]);
    let sampled = samples
        .iter()
        .flat_map(|(t, x)| std::iter::once(t).chain(x));
    let mut numbers = modal
        .chain(x.iter().chain(&v).chain(&x0).chain(&v0).copied())
        .chain(sampled.copied());
    if !numbers.all(f64::is_finite) {
        out.modes.clear();
        out.unavailable = Some(Unavailable::Overflow);
        return out;
    }
    let scale = x0
        .iter()
        .chain(&v0)
        .fold(0.0f64, |m, y| m.max(y.abs()))
        .max(f64::MIN_POSITIVE);
    let difference = x
        .iter()
        .zip(&x0)
        .chain(v.iter().zip(&v0))
        .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
    out.residual = Some(difference / scale);
    out.samples = samples;
    out.beat = beat;
    out
}

/// How the r-th modal coordinate moves; None when damping couples the modes or reaches
/// critical.
fn motion(
    mode: &Mode,
    r: usize,
    solution: &ModalSolution,
    damping: Option<&Damping>,
) -> Option<Motion> {
    if mode.rigid {
        return match damping {
            Some(d) if d.ratios.get(r).copied().flatten().is_some_and(|z| z != 0.0) => None,
            _ => Some(Motion::Rigid),
        };
    }
    let lambda = solution.eigenvalues[r];
    if mode.unstable() || lambda < 0.0 {
        return match damping {
            Some(_) => None,
            None => Some(Motion::Diverging {
                rate: (-lambda).sqrt(),
            }),
        };
    }
    let omega = lambda.sqrt();
    match damping {
        None => Some(Motion::Oscillating { omega }),
        Some(d) => {
            if d.proportional != Some(true) {
                return None;
            }
            let zeta = d.ratios.get(r).copied().flatten()?;
            if !(0.0..1.0).contains(&zeta) {
                return None;
            }
            Some(Motion::Damped {
                omega,
                zeta,
                damped: omega * (1.0 - zeta * zeta).sqrt(),
            })
        }
    }
}

/// Three periods of the slowest oscillation (or, without one, three time constants).
/// How long the plot lasts, how many samples it takes, and the period of the beat it
/// spans, when it spans one.
fn plotted_span(modes: &[ModalStart]) -> (f64, usize, Option<f64>) {
    let rate = |m: &ModalStart| match m.motion {
        Motion::Oscillating { omega } => Some(omega),
        Motion::Damped { damped, .. } => Some(damped),
        Motion::Diverging { rate } => Some(rate),
        Motion::Rigid => None,
    };
    let slowest = modes
        .iter()
        .filter_map(rate)
        .filter(|w| *w > 0.0)
        .fold(f64::INFINITY, f64::min);
    if !slowest.is_finite() {
        return (1.0, SAMPLES, None);
    }
    let tau = 2.0 * std::f64::consts::PI;
    let periods = PERIODS * tau / slowest;
    // the oscillations the initial conditions excite
    let biggest = modes
        .iter()
        .fold(0.0f64, |m, s| m.max(s.a.abs()).max(s.b.abs()));
    let excited: Vec<f64> = modes
        .iter()
        .filter(|s| matches!(s.motion, Motion::Oscillating { .. } | Motion::Damped { .. }))
        .filter(|s| s.a.abs().max(s.b.abs()) > 1e-6 * biggest)
        .filter_map(rate)
        .filter(|w| *w > 0.0)
        .collect();
    let beat = beat_period(&excited).filter(|&b| b > periods);
    let span = beat.unwrap_or(periods);
    let fastest = excited.iter().copied().fold(slowest, f64::max);
    let per_period = span * fastest / tau * POINTS_PER_PERIOD;
    let count = (per_period.ceil() as usize).clamp(SAMPLES, MOST_SAMPLES);
    (span, count, beat)
}

/// The longest period of the beat between two excited frequencies close enough to beat
/// (their difference at most `BEAT` of their mean) and slow enough to draw (at most
/// `BEAT_PERIODS` periods of their mean): 2 pi / |omega_i - omega_j|.
fn beat_period(omegas: &[f64]) -> Option<f64> {
    let tau = 2.0 * std::f64::consts::PI;
    let mut longest: Option<f64> = None;
    for (i, &a) in omegas.iter().enumerate() {
        for &b in &omegas[i + 1..] {
            let (d, mean) = ((a - b).abs(), (a + b) / 2.0);
            if d > 0.0 && d <= BEAT * mean && mean / d <= BEAT_PERIODS {
                let beat = tau / d;
                longest = Some(longest.map_or(beat, |l: f64| l.max(beat)));
            }
        }
    }
    longest
}

/// a_r and b_r per mode, x_i(t) per coordinate, and (phi_r, lambda_r) per mode.
type ExactParts = (
    Option<Vec<(RatFunc, Option<RatFunc>)>>,
    Option<Vec<RatFunc>>,
    Vec<(Vec<RatFunc>, RatFunc)>,
);

/// The modal initial values and x(t) exactly, from the exact modes (at the values when
/// there are values, else in the parameters): only when every mode is exact, their modal
/// masses are M-orthogonal exactly, and the system is undamped and stable.
fn exact_response(
    system: &LinearSystem,
    values: &Values,
    modes: &[Mode],
    x0: &[RatFunc],
    v0: &[RatFunc],
    at_values: bool,
    damped: bool,
) -> ExactParts {
    let lin = &system.linear;
    let at = |f: &RatFunc| {
        if at_values {
            try_substitute(f, &values.exact)
        } else {
            Some(f.clone())
        }
    };
    let mass = match (0..lin.mass.rows())
        .map(|i| {
            (0..lin.mass.cols())
                .map(|j| at(lin.mass.get(i, j)))
                .collect()
        })
        .collect::<Option<Vec<Vec<RatFunc>>>>()
    {
        Some(rows) => Matrix::from_rows(rows),
        None => return (None, None, Vec::new()),
    };
    let Some(x0) = x0.iter().map(at).collect::<Option<Vec<_>>>() else {
        return (None, None, Vec::new());
    };
    let Some(v0) = v0.iter().map(at).collect::<Option<Vec<_>>>() else {
        return (None, None, Vec::new());
    };
    let shapes: Option<Vec<(&Vec<RatFunc>, &RatFunc)>> = modes
        .iter()
        .map(|m| {
            if at_values {
                m.shape
                    .at_values
                    .as_ref()
                    .zip(m.eigenvalue.at_values.as_ref())
            } else {
                m.shape
                    .symbolic
                    .as_ref()
                    .zip(m.eigenvalue.symbolic.as_ref())
            }
        })
        .collect();
    let Some(shapes) = shapes else {
        return (None, None, Vec::new());
    };
    let mx0 = mass.mul_vec(&x0);
    let mv0 = mass.mul_vec(&v0);
    let dot = |a: &[RatFunc], b: &[RatFunc]| {
        a.iter()
            .zip(b)
            .fold(RatFunc::zero(), |s, (x, y)| s.add(&x.mul(y)))
    };
    let t = RatFunc::var(time());
    let mut modal = Vec::new();
    let mut motions = Vec::new();
    for (r, (phi, lambda)) in shapes.iter().enumerate() {
        let mphi = mass.mul_vec(phi);
        let orthogonal = shapes
            .iter()
            .enumerate()
            .all(|(s, (other, _))| s == r || dot(other, &mphi).is_zero());
        let Some(m) = Some(dot(phi, &mphi)).filter(|m| !m.is_zero() && orthogonal) else {
            return (None, None, Vec::new());
        };
        let (Some(q0), Some(qv0)) = (dot(phi, &mx0).div(&m), dot(phi, &mv0).div(&m)) else {
            return (None, None, Vec::new());
        };
        let negative = lambda
            .eval_f64(&|v| values.at_point(v))
            .is_some_and(|l| l < 0.0);
        let omega = sqrt(lambda);
        let motion = if damped || negative {
            None
        } else if lambda.is_zero() {
            Some((qv0.clone(), q0.add(&qv0.mul(&t))))
        } else {
            qv0.div(&omega).map(|b| {
                let wt = omega.mul(&t);
                let q = q0.mul(&cos(&wt)).add(&b.mul(&sin(&wt)));
                (b, q)
            })
        };
        modal.push((q0, motion.as_ref().map(|(b, _)| b.clone())));
        motions.push(motion.map(|(_, q)| (phi.to_vec(), (*lambda).clone(), q)));
    }
    let Some(motions) = motions.into_iter().collect::<Option<Vec<_>>>() else {
        return (Some(modal), None, Vec::new());
    };
    let mut x = vec![RatFunc::zero(); x0.len()];
    for (phi, _, q) in &motions {
        for (xi, p) in x.iter_mut().zip(phi.iter()) {
            *xi = xi.add(&p.mul(q));
        }
    }
    let modes = motions.into_iter().map(|(phi, w, _)| (phi, w)).collect();
    (Some(modal), Some(x), modes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn close_frequencies_beat_and_the_plot_spans_the_beat() {
        // 2.0 and 2.2923 rad/s: a beat of 2 pi / 0.2923 = 21.5 s
        let beat = beat_period(&[2.0, 2.2923]).unwrap();
        assert!((beat - 21.496).abs() < 1e-3, "{beat}");
        // far apart, or so close the beat would take more than 40 periods: none
        assert_eq!(beat_period(&[2.0, 5.0]), None);
        assert_eq!(beat_period(&[2.0, 2.01]), None);
        let start = |omega: f64| ModalStart {
            motion: Motion::Oscillating { omega },
            q0: 1.0,
            v0: 0.0,
            a: 1.0,
            b: 0.0,
            a_exact: None,
            b_exact: None,
        };
        let (span, count, beat) = plotted_span(&[start(2.0), start(2.2923)]);
        assert!((span - 21.496).abs() < 1e-3 && beat == Some(span));
        // 24 samples per period of the faster: 21.5 * 2.29 / 2 pi * 24 = 189, at least 241
        assert_eq!(count, 241);
        // a mode left at rest does not beat
        let mut quiet = start(2.2923);
        (quiet.a, quiet.q0) = (0.0, 0.0);
        let (span, _, beat) = plotted_span(&[start(2.0), quiet]);
        assert!((span - 3.0 * std::f64::consts::TAU / 2.0).abs() < 1e-9 && beat.is_none());
    }
}
