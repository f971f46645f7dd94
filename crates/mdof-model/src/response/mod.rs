//! The forced (steady-state harmonic) response of M x'' + C x' + K x = b(omega) e^{j omega t}:
//! the receptances H(omega) in closed form (`closed`) and in numbers (`sweep`) by the direct
//! and the modal routes, their peaks, half-power bandwidths and anti-resonances (`peaks`),
//! steady-state amplitudes and the time response for given forces, harmonic forces read from
//! `[forces]` (`harmonic`), and the participation of the modes in a base motion.
//! The layer knows the linear system and the modes, not how they were derived.

pub mod closed;
pub(crate) mod harmonic;
pub(crate) mod peaks;
pub mod sparse;
pub mod sweep;

use crate::mechanics::lagrange::Linear;
use crate::modal::eigen::{self, Dense, ModalError, ModalSolution};
use closed::{ClosedForm, Direct, Modal, ModalDampingExact, EXACT_RESPONSE_DOF};
use faer::c64;
use mdof_algebra::calculus::{partial, substitute};
use mdof_algebra::complex::Complex;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use mdof_input::response::{
    Frequencies, FrequencySpec, Input, InputKind, Method, ModalDamping, ResponseSpec, Spacing,
};
use peaks::Peak;
use std::collections::HashMap;
use sweep::{ComplexModes, Excitation, RealModes, Sweep};

/// How the response came to be asked for.
#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    /// A `[response]` section.
    Section,
    /// Harmonic forces in `[forces]` at one frequency, without a `[response]` section.
    Forces,
}

/// The damping model of the response.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum DampingModel {
    /// No damping (C = 0).
    None,
    /// C M^-1 K = K M^-1 C: the real modes uncouple the damped equations.
    Proportional,
    /// Damping ratios given per mode (`modal_damping`).
    Modal,
    /// Not proportional: the modal route needs the complex modes.
    General,
}

impl DampingModel {
    /// Its name in the JSON (`none`, `proportional`, `modal`, `general`).
    pub fn name(self) -> &'static str {
        match self {
            DampingModel::None => "none",
            DampingModel::Proportional => "proportional",
            DampingModel::Modal => "modal",
            DampingModel::General => "general",
        }
    }
}

/// What the response stage is asked, from a `[response]` section or from harmonic forces.
#[derive(Clone, Debug)]
pub struct Request {
    /// Where it came from.
    pub origin: Origin,
    /// The forces and base motions driving the system, each one column of H.
    pub inputs: Vec<Input>,
    /// The coordinate indices whose response is asked, each one row of H.
    pub outputs: Vec<usize>,
    /// The frequencies to evaluate at: a sweep or a list.
    pub frequencies: FrequencySpec,
    /// The route or routes asked for (direct, modal, or both).
    pub method: Method,
    /// Damping ratios given per mode, in place of C, if given.
    pub modal_damping: Option<ModalDamping>,
    /// The amplitude on each input (by input index), complex: X = H F.
    pub load: Vec<(usize, Complex)>,
    /// The forcing frequency Omega (harmonic forces), exactly in the parameters.
    pub forcing: Option<RatFunc>,
    /// Force parts that are not harmonic at Omega.
    pub rest: Vec<(usize, RatFunc)>,
    /// Draw the Nyquist plot of each receptance as well as its Bode plot.
    pub nyquist: bool,
}

impl Request {
    /// The request of a `[response]` section.
    pub fn from_spec(spec: &ResponseSpec) -> Request {
        Request {
            origin: Origin::Section,
            inputs: spec.inputs.clone(),
            outputs: spec.outputs.clone(),
            frequencies: spec.frequencies.clone(),
            method: spec.method,
            modal_damping: spec.modal_damping.clone(),
            load: spec
                .force
                .iter()
                .map(|(i, e)| (*i, Complex::real(e.value.clone())))
                .collect(),
            forcing: None,
            rest: Vec::new(),
            nyquist: spec.nyquist,
        }
    }

    /// The response to the harmonic forces of `[forces]`, when there are some.
    pub fn from_forces(
        forces: &[RatFunc],
        names: &[String],
        locs: &[mdof_input::schema::Loc],
    ) -> Option<Request> {
        let h = harmonic::harmonic(forces)?;
        if h.amplitudes.is_empty() {
            return None;
        }
        let inputs: Vec<Input> = h
            .amplitudes
            .iter()
            .map(|(c, _)| Input {
                name: names[*c].clone(),
                kind: InputKind::Force(*c),
                loc: locs[*c].clone(),
            })
            .collect();
        Some(Request {
            origin: Origin::Forces,
            inputs,
            outputs: (0..names.len()).collect(),
            frequencies: FrequencySpec {
                values: Frequencies::List(vec![h.frequency.clone()]),
                in_hz: false,
                loc: None,
            },
            method: Method::Direct,
            modal_damping: None,
            load: h
                .amplitudes
                .iter()
                .enumerate()
                .map(|(i, (_, a))| (i, a.clone()))
                .collect(),
            forcing: Some(h.frequency),
            rest: h.rest,
            nyquist: false,
        })
    }
}

/// What the stage needs from below.
pub struct Setup<'a> {
    /// M, C, K and f, exactly.
    pub linear: &'a Linear,
    /// The parameters' exact values.
    pub exact_values: &'a HashMap<Var, RatFunc>,
    /// A parameter's numeric value, None without one.
    pub value: &'a dyn Fn(Var) -> Option<f64>,
    /// The numeric (undamped) modes, when every value is given.
    pub solution: Option<&'a ModalSolution>,
    /// Every mode's exact shape in the parameters, when all have one.
    pub shapes: Option<Vec<Vec<RatFunc>>>,
    /// Every mode's exact shape at the values, when all have one.
    pub shapes_at_values: Option<Vec<Vec<RatFunc>>>,
    /// C M^-1 K = K M^-1 C (None: undecided).
    pub proportional: Option<bool>,
}

/// One receptance (or transmissibility): output coordinate, input, by each route.
#[derive(Clone, Debug)]
pub struct Frf {
    /// A coordinate index.
    pub output: usize,
    /// An index into the request's inputs.
    pub input: usize,
    /// The closed form of the damping model used, in the parameters.
    pub exact: Option<ClosedForm>,
    /// The same at the parameter values.
    pub exact_value: Option<ClosedForm>,
    /// H at each frequency of the sweep by the direct route (Z^-1), None where Z is
    /// singular.
    pub direct: Option<Vec<Option<c64>>>,
    /// The same by the modal route (a sum over the modes).
    pub modal: Option<Vec<Option<c64>>>,
}

impl Frf {
    /// The numbers to read: direct where computed, else modal.
    pub fn values(&self) -> Option<&Vec<Option<c64>>> {
        self.direct.as_ref().or(self.modal.as_ref())
    }
}

/// A resonance peak of one receptance's magnitude.
#[derive(Clone, Debug)]
pub struct PeakAt {
    /// A coordinate index.
    pub output: usize,
    /// An index into the request's inputs.
    pub input: usize,
    /// Where it is, how high, and its half-power points.
    pub peak: Peak,
    /// The (1-based) mode nearest the peak and its damping ratio.
    pub mode: Option<usize>,
    /// The damping ratio zeta of that mode, where it is known.
    pub mode_ratio: Option<f64>,
}

/// An anti-resonance of a driving-point receptance: a frequency where |H_cc| is zero
/// (undamped) or a minimum (damped).
#[derive(Clone, Debug)]
pub struct AntiResonance {
    /// The coordinate c both driven and observed.
    pub coordinate: usize,
    /// omega^2 exactly (undamped: a root of the cofactor), where a closed form exists.
    pub exact: Option<RatFunc>,
    /// The frequency in rad/s, where there are numbers.
    pub omega: Option<f64>,
    /// |H| there (damped; 0 undamped).
    pub magnitude: Option<f64>,
    /// It lies within the frequencies evaluated.
    pub in_range: bool,
}

/// The steady-state amplitude X = sum H F of one coordinate under the request's loads.
#[derive(Clone, Debug)]
pub struct Amplitude {
    /// A coordinate index.
    pub output: usize,
    /// X in closed form, in the parameters and omega.
    pub exact: Option<ClosedForm>,
    /// The same at the parameter values, where it differs.
    pub exact_value: Option<ClosedForm>,
    /// X at each frequency, None where Z is singular; absent without numeric loads.
    pub values: Option<Vec<Option<c64>>>,
}

/// The steady state for one forcing frequency: x(t) = a sin(w t) + b cos(w t).
#[derive(Clone, Debug)]
pub struct TimeResponse {
    /// A coordinate index.
    pub output: usize,
    /// The formula in t, exactly (the values substituted where every one is given).
    pub exact: Option<RatFunc>,
    /// |X| and the phase of x(t) = |X| sin(w t + phase) (sine forcing) or
    /// |X| cos(w t + phase) (e^{j w t} forcing), in radians.
    pub amplitude: Option<f64>,
    /// The phase of that form, in radians.
    pub phase: Option<f64>,
    /// X itself (re, im).
    pub phasor: Option<c64>,
}

/// A base motion's participation: the influence vector iota = K^-1 b0 (the static motion
/// for a unit base displacement), Gamma_r = phi_r^T M iota / m_r, m_eff = (phi_r^T M iota)^2 / m_r.
#[derive(Clone, Debug)]
pub struct Participation {
    /// An index into the request's inputs (a base motion).
    pub input: usize,
    /// iota exactly, one entry per coordinate.
    pub influence_exact: Option<Vec<RatFunc>>,
    /// iota in numbers.
    pub influence: Option<Vec<f64>>,
    /// Gamma_r of each mode.
    pub factors: Option<Vec<f64>>,
    /// Gamma_r of each mode exactly, where the modes have closed forms.
    pub factors_exact: Option<Vec<RatFunc>>,
    /// m_eff of each mode, in the unit of mass.
    pub effective_masses: Option<Vec<f64>>,
    /// iota^T M iota: the sum of the effective masses.
    pub total: Option<f64>,
}

/// Why the closed forms are absent.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ExactGap {
    /// More coordinates than the closed forms are formed for.
    TooLarge,
    /// The modal route needs the complex modes (non-proportional damping).
    NonProportional,
    /// Not every mode has a closed form.
    NoModes,
}

/// The forced response: every receptance asked for, by each route, with its peaks,
/// anti-resonances, amplitudes, time response and checks.
#[derive(Clone, Debug)]
pub struct Response {
    /// What was asked.
    pub request: Request,
    /// The damping model the routes used.
    pub damping: DampingModel,
    /// The frequencies in rad/s (empty without numbers).
    pub omegas: Vec<f64>,
    /// The frequencies exactly, for a list (or the forcing frequency).
    pub omegas_exact: Option<Vec<RatFunc>>,
    /// How a sweep's frequencies are spaced (None for a list).
    pub spacing: Option<Spacing>,
    /// Each input's excitation b(omega), exactly.
    pub excitations: Vec<Vec<Complex>>,
    /// The direct closed forms: Z(omega), det Z and Cramer's receptances.
    pub direct: Option<Direct>,
    /// The modal closed forms: the partial fractions over the modes.
    pub modal: Option<Modal>,
    /// The exact shapes the modal closed forms use, and whether they are at the values.
    pub modal_shapes: Option<(Vec<Vec<RatFunc>>, bool)>,
    /// Why the direct and the modal closed forms are absent.
    pub direct_gap: Option<ExactGap>,
    /// Why the modal closed forms are absent.
    pub modal_gap: Option<ExactGap>,
    /// The modal sum and the direct closed form are the same function (exactly).
    pub modal_verified: Option<bool>,
    /// Each receptance asked for: every output against every input.
    pub frf: Vec<Frf>,
    /// The real (undamped) modes the modal route sums over, in numbers.
    pub real_modes: Option<RealModes>,
    /// zeta_r of each real mode (None for a rigid-body mode).
    pub ratios: Vec<Option<f64>>,
    /// The complex modes of the state-space form (non-proportional damping).
    pub complex_modes: Option<ComplexModes>,
    /// The numeric damping matrix the direct route uses (C, or the one modal damping implies).
    pub damping_matrix: Option<Dense>,
    /// The resonance peaks of every swept receptance.
    pub peaks: Vec<PeakAt>,
    /// The anti-resonances of the driving-point receptances.
    pub antiresonances: Vec<AntiResonance>,
    /// The amplitude of each output under the loads given.
    pub amplitudes: Vec<Amplitude>,
    /// The steady state in time of each output, at a single forcing frequency.
    pub time: Vec<TimeResponse>,
    /// The modes' participation in each base motion.
    pub participation: Vec<Participation>,
    /// max |H_direct - H_modal| / |H| over every receptance and frequency.
    pub agreement: Option<f64>,
    /// max |H_closed form - H_numbers| / |H| at sampled frequencies.
    pub exact_check: Option<f64>,
    /// Some frequency makes Z singular (an undamped resonance): no value there.
    pub singular: bool,
    /// The undamped natural frequencies (rad/s), for the plots.
    pub natural: Vec<f64>,
}

fn numeric(m: &Matrix, value: &dyn Fn(Var) -> Option<f64>) -> Option<Dense> {
    (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| m.get(i, j).eval_f64(value)).collect())
        .collect()
}

/// Each input's excitation b(omega) = b0 + j omega b1 - omega^2 b2, exactly: a unit vector
/// for a force, the force vector's couplings to h, h' and h'' for a base motion.
fn excitations(linear: &Linear, inputs: &[Input]) -> Vec<[Vec<RatFunc>; 3]> {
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
    let w = RatFunc::var(closed::omega());
    let w2 = w.mul(&w);
    (0..parts[0].len())
        .map(|a| Complex::new(parts[0][a].sub(&w2.mul(&parts[2][a])), w.mul(&parts[1][a])))
        .collect()
}

/// The frequencies in rad/s.
pub(crate) fn frequencies(
    spec: &FrequencySpec,
    natural: &[f64],
    values: &HashMap<Var, RatFunc>,
) -> (Vec<f64>, Option<Vec<RatFunc>>, Option<Spacing>) {
    let f = |x: &RatFunc| x.eval_f64(&|_| None);
    match &spec.values {
        Frequencies::List(v) => {
            let v: Vec<RatFunc> = v.iter().map(|x| substitute(x, values)).collect();
            let nums: Option<Vec<f64>> = v.iter().map(f).collect();
            (nums.unwrap_or_default(), Some(v), None)
        }
        Frequencies::Sweep {
            from,
            to,
            points,
            spacing,
        } => {
            let (Some(a), Some(b)) = (f(from), f(to)) else {
                return (Vec::new(), None, Some(*spacing));
            };
            (sweep_points(a, b, *points, *spacing), None, Some(*spacing))
        }
        Frequencies::Default => {
            let elastic: Vec<f64> = natural.iter().copied().filter(|w| *w > 0.0).collect();
            let lo = elastic.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = elastic.iter().copied().fold(0.0, f64::max);
            if !(lo.is_finite() && hi > 0.0) {
                return (Vec::new(), None, Some(Spacing::Log));
            }
            (
                sweep_points(lo / 4.0, hi * 2.0, DEFAULT_POINTS, Spacing::Log),
                None,
                Some(Spacing::Log),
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

fn is_zero_matrix(d: &Dense) -> bool {
    d.iter().flatten().all(|x| *x == 0.0)
}

/// The damping matrix that gives the modes the ratios zeta_r: C = M Phi diag(c_r/m_r^2) Phi^T M.
fn modal_damping_matrix(m: &Dense, modes: &RealModes) -> Dense {
    let n = m.len();
    let mphi: Vec<Vec<f64>> = modes.shapes.iter().map(|u| eigen::mat_vec(m, u)).collect();
    (0..n)
        .map(|a| {
            (0..n)
                .map(|b| {
                    (0..modes.shapes.len())
                        .map(|r| {
                            mphi[r][a] * mphi[r][b] * modes.damping[r]
                                / (modes.mass[r] * modes.mass[r])
                        })
                        .sum()
                })
                .collect()
        })
        .collect()
}

fn pairs_of(s: &Sweep, input: usize, output: usize) -> Vec<Option<c64>> {
    s.iter()
        .map(|x| x.as_ref().map(|v| v[input][output]))
        .collect()
}

/// The response asked for, from the system and its modes; an error only when a numeric
/// eigen-solution fails.
pub fn solve(setup: &Setup, request: Request) -> Result<Response, ModalError> {
    let lin = setup.linear;
    let n = lin.mass.rows();
    let value = setup.value;
    let damping = if request.modal_damping.is_some() {
        DampingModel::Modal
    } else if lin.damping.is_zero() {
        DampingModel::None
    } else if setup.proportional == Some(true) {
        DampingModel::Proportional
    } else {
        DampingModel::General
    };
    let natural: Vec<f64> = setup
        .solution
        .map(|s| s.eigenvalues.iter().map(|l| l.max(0.0).sqrt()).collect())
        .unwrap_or_default();
    let (omegas, omegas_exact, spacing) =
        frequencies(&request.frequencies, &natural, setup.exact_values);
    let parts = excitations(lin, &request.inputs);
    let exact_b: Vec<Vec<Complex>> = parts.iter().map(exact_excitation).collect();
    let ratios_exact: Option<Vec<RatFunc>> = request
        .modal_damping
        .as_ref()
        .map(|d| d.ratios.iter().cloned().map(RatFunc::constant).collect());

    // closed forms
    let small = n <= EXACT_RESPONSE_DOF;
    let (mut direct, mut direct_gap) = (None, None);
    if damping != DampingModel::Modal
        && (request.method.direct() || damping == DampingModel::General)
    {
        if small {
            direct = closed::direct(
                &lin.mass,
                &lin.damping,
                &lin.stiffness,
                &exact_b,
                &request.outputs,
            );
        } else {
            direct_gap = Some(ExactGap::TooLarge);
        }
    }
    let (mut modal, mut modal_shapes, mut modal_gap) = (None, None, None);
    if request.method.modal() || damping == DampingModel::Modal {
        if !small {
            modal_gap = Some(ExactGap::TooLarge);
        } else if damping == DampingModel::General {
            modal_gap = Some(ExactGap::NonProportional);
        } else {
            let chosen = match (&setup.shapes, &setup.shapes_at_values) {
                (Some(s), _) => Some((s.clone(), false)),
                (None, Some(s)) => Some((s.clone(), true)),
                _ => None,
            };
            match chosen {
                None => modal_gap = Some(ExactGap::NoModes),
                Some((shapes, at_values)) => {
                    let at = |m: &Matrix| {
                        if at_values {
                            m.map(|x| substitute(x, setup.exact_values))
                        } else {
                            m.clone()
                        }
                    };
                    let (mm, cc, kk) = (at(&lin.mass), at(&lin.damping), at(&lin.stiffness));
                    let b: Vec<Vec<Complex>> = if at_values {
                        exact_b
                            .iter()
                            .map(|v| {
                                v.iter()
                                    .map(|x| {
                                        Complex::new(
                                            substitute(&x.re, setup.exact_values),
                                            substitute(&x.im, setup.exact_values),
                                        )
                                    })
                                    .collect()
                            })
                            .collect()
                    } else {
                        exact_b.clone()
                    };
                    let how = match &ratios_exact {
                        Some(z) => ModalDampingExact::Ratios(z),
                        None => ModalDampingExact::Matrix(&cc),
                    };
                    modal = closed::modal(&shapes, &mm, &kk, how, &b, &request.outputs);
                    modal_shapes = Some((shapes, at_values));
                }
            }
        }
    }
    if direct.is_none()
        && direct_gap.is_none()
        && damping != DampingModel::Modal
        && request.method.direct()
        && small
    {
        direct_gap = Some(ExactGap::NoModes);
    }
    // the modal sum is the direct closed form
    let modal_verified = match (&direct, &modal, &modal_shapes) {
        (Some(d), Some(md), Some((_, at_values))) => {
            let mut ok = true;
            for (o, row) in md.frf.iter().enumerate() {
                for (i, form) in row.iter().enumerate() {
                    let mut target = d.frf[o][i].clone();
                    if *at_values {
                        match target.substitute(setup.exact_values) {
                            Some(t) => target = t,
                            None => ok = false,
                        }
                    }
                    ok &= form.same(&target) == Some(true);
                }
            }
            Some(ok)
        }
        _ => None,
    };

    // numbers
    let (mv, cv, kv) = (
        numeric(&lin.mass, value),
        numeric(&lin.damping, value),
        numeric(&lin.stiffness, value),
    );
    let excitation_numbers: Option<Vec<Excitation>> = parts
        .iter()
        .map(|p| {
            let ev = |v: &Vec<RatFunc>| {
                v.iter()
                    .map(|x| x.eval_f64(value))
                    .collect::<Option<Vec<f64>>>()
            };
            Some(Excitation {
                b0: ev(&p[0])?,
                b1: ev(&p[1])?,
                b2: ev(&p[2])?,
            })
        })
        .collect();
    let mut real_modes = None;
    let mut ratios = Vec::new();
    let mut complex_modes = None;
    let mut damping_matrix = None;
    let mut direct_sweep: Option<Sweep> = None;
    let mut modal_sweep: Option<Sweep> = None;
    if let (Some(m), Some(c), Some(k), Some(b), Some(sol)) =
        (&mv, &cv, &kv, &excitation_numbers, setup.solution)
    {
        let mass = sol.modal_mass.clone();
        let stiffness = sol.modal_stiffness.clone();
        let modal_c: Vec<f64> = match &request.modal_damping {
            Some(d) => d
                .ratios
                .iter()
                .zip(mass.iter().zip(&stiffness))
                .map(|(z, (mr, kr))| 2.0 * z.to_f64().unwrap_or(0.0) * (kr.max(0.0) * mr).sqrt())
                .collect(),
            None => sol
                .modes
                .iter()
                .map(|u| eigen::dot(u, &eigen::mat_vec(c, u)))
                .collect(),
        };
        let rm = RealModes {
            shapes: sol.modes.clone(),
            mass,
            stiffness,
            damping: modal_c,
        };
        ratios = (0..rm.shapes.len())
            .map(|r| {
                let w = natural.get(r).copied().unwrap_or(0.0);
                (w > 0.0).then(|| rm.damping[r] / (2.0 * rm.mass[r] * w))
            })
            .collect();
        let c_used = match damping {
            DampingModel::Modal => modal_damping_matrix(m, &rm),
            _ => c.clone(),
        };
        if !omegas.is_empty() {
            if request.method.direct() {
                direct_sweep = Some(sweep::direct(m, &c_used, k, b, &request.outputs, &omegas)?);
            }
            if request.method.modal() {
                modal_sweep = match damping {
                    DampingModel::General => {
                        complex_modes = sweep::complex_modes(m, &c_used, k, &rm.shapes)?;
                        complex_modes
                            .as_ref()
                            .map(|cm| sweep::state_space(cm, b, &request.outputs, &omegas))
                    }
                    _ => Some(sweep::modal(&rm, b, &request.outputs, &omegas)),
                };
                // never null when asked for: a defective state-space form falls back to
                // nothing only with a note (see the report)
            }
        }
        if damping == DampingModel::General && complex_modes.is_none() {
            complex_modes = sweep::complex_modes(m, &c_used, k, &rm.shapes)?;
        }
        damping_matrix = (!is_zero_matrix(&c_used)).then_some(c_used);
        real_modes = Some(rm);
    }
    let singular = [&direct_sweep, &modal_sweep]
        .iter()
        .any(|s| s.as_ref().is_some_and(|s| s.iter().any(Option::is_none)));

    // the receptances
    let mut frf = Vec::new();
    for (oi, &o) in request.outputs.iter().enumerate() {
        for i in 0..request.inputs.len() {
            let exact = match damping {
                DampingModel::Modal => modal.as_ref().map(|m| m.frf[oi][i].clone()),
                _ => direct.as_ref().map(|d| d.frf[oi][i].clone()).or_else(|| {
                    modal
                        .as_ref()
                        .filter(|_| modal_shapes.as_ref().is_some_and(|s| !s.1))
                        .map(|m| m.frf[oi][i].clone())
                }),
            };
            let exact_value = exact
                .as_ref()
                .and_then(|e| e.substitute(setup.exact_values))
                .filter(|e| e != exact.as_ref().expect("present"));
            frf.push(Frf {
                output: o,
                input: i,
                exact,
                exact_value,
                direct: direct_sweep.as_ref().map(|s| pairs_of(s, i, oi)),
                modal: modal_sweep.as_ref().map(|s| pairs_of(s, i, oi)),
            });
        }
    }
    let agreement = match (&direct_sweep, &modal_sweep) {
        (Some(a), Some(b)) => sweep::agreement(a, b),
        _ => None,
    };
    // the closed forms against the numbers, at up to 25 frequencies
    let exact_check = {
        let mut worst: Option<f64> = None;
        let step = (omegas.len() / 25).max(1);
        for f in &frf {
            let (Some(e), Some(v)) = (f.exact_value.as_ref().or(f.exact.as_ref()), f.values())
            else {
                continue;
            };
            for (idx, w) in omegas.iter().enumerate().step_by(step) {
                if let (Some(x), Some(y)) = (e.eval(*w, value), v[idx]) {
                    let s = x.norm().max(y.norm());
                    let d = if s == 0.0 { 0.0 } else { (x - y).norm() / s };
                    worst = Some(worst.unwrap_or(0.0).max(d));
                }
            }
        }
        worst
    };

    // an evaluator at any frequency, for the peaks: the cheap modal sum where it applies
    let evaluator = |i: usize, oi: usize| -> Box<dyn Fn(f64) -> Option<c64> + '_> {
        let b = excitation_numbers.as_ref().map(|b| vec![b[i].clone()]);
        let o = vec![request.outputs[oi]];
        match (&real_modes, &complex_modes, b) {
            (_, Some(cm), Some(b)) if damping == DampingModel::General => Box::new(move |w| {
                sweep::state_space(cm, &b, &o, &[w])[0]
                    .as_ref()
                    .map(|x| x[0][0])
            }),
            (Some(rm), _, Some(b)) if damping != DampingModel::General => {
                Box::new(move |w| sweep::modal(rm, &b, &o, &[w])[0].as_ref().map(|x| x[0][0]))
            }
            (_, _, Some(b)) => {
                let (m, c, k) = (mv.clone(), damping_matrix.clone(), kv.clone());
                Box::new(move |w| {
                    let (m, k) = (m.as_ref()?, k.as_ref()?);
                    let c = c
                        .clone()
                        .unwrap_or_else(|| vec![vec![0.0; m.len()]; m.len()]);
                    sweep::solve_at(m, &c, k, &b, w).map(|x| x[0][o[0]])
                })
            }
            _ => Box::new(|_| None),
        }
    };

    // peaks: on a sweep of a damped system
    let mut peaks_out = Vec::new();
    let swept = spacing.is_some() && omegas.len() >= 3;
    if swept && damping != DampingModel::None {
        for f in &frf {
            let Some(v) = f.values() else { continue };
            let oi = request
                .outputs
                .iter()
                .position(|&o| o == f.output)
                .unwrap_or(0);
            let eval = evaluator(f.input, oi);
            for p in peaks::peaks(&omegas, v, &*eval) {
                let (mode, mode_ratio) =
                    nearest_mode(p.omega, damping, &natural, &ratios, complex_modes.as_ref());
                peaks_out.push(PeakAt {
                    output: f.output,
                    input: f.input,
                    peak: p,
                    mode,
                    mode_ratio,
                });
            }
        }
    }

    // anti-resonances of the driving-point receptances
    let mut antiresonances = Vec::new();
    for (i, input) in request.inputs.iter().enumerate() {
        let InputKind::Force(c) = input.kind else {
            continue;
        };
        let Some(oi) = request.outputs.iter().position(|&o| o == c) else {
            continue;
        };
        if n < 2 {
            continue;
        }
        if damping == DampingModel::None {
            antiresonances.extend(undamped_antiresonances(lin, c, setup, &omegas));
        } else if swept {
            if let Some(v) = frf
                .iter()
                .find(|f| f.output == c && f.input == i)
                .and_then(Frf::values)
            {
                let eval = evaluator(i, oi);
                for (w, mag) in peaks::minima(&omegas, v, &*eval) {
                    antiresonances.push(AntiResonance {
                        coordinate: c,
                        exact: None,
                        omega: Some(w),
                        magnitude: Some(mag),
                        in_range: true,
                    });
                }
            }
        }
    }

    // steady-state amplitudes for the given forces
    let mut amplitudes = Vec::new();
    if !request.load.is_empty() {
        let load_vector: Vec<Complex> = (0..n)
            .map(|a| {
                request
                    .load
                    .iter()
                    .fold(Complex::zero(), |s, (i, f)| s.add(&exact_b[*i][a].mul(f)))
            })
            .collect();
        for (oi, &o) in request.outputs.iter().enumerate() {
            let exact = match damping {
                DampingModel::Modal => match (&modal, &modal_shapes) {
                    (Some(md), Some((shapes, _))) => {
                        closed::modal_amplitude(shapes, md, o, &request.load)
                    }
                    _ => None,
                },
                _ => direct
                    .as_ref()
                    .and_then(|d| closed::amplitude(d, o, &load_vector)),
            };
            let exact_value = exact
                .as_ref()
                .and_then(|e| e.substitute(setup.exact_values))
                .filter(|e| e != exact.as_ref().expect("present"));
            let loads: Option<Vec<(usize, c64)>> = request
                .load
                .iter()
                .map(|(i, f)| Some((*i, c64::new(f.re.eval_f64(value)?, f.im.eval_f64(value)?))))
                .collect();
            let values = loads.and_then(|loads| {
                let pairs: Vec<&Frf> = frf.iter().filter(|f| f.output == o).collect();
                (0..omegas.len())
                    .map(|k| {
                        let mut s = c64::new(0.0, 0.0);
                        for (i, f) in &loads {
                            let h = pairs.iter().find(|p| p.input == *i)?.values()?;
                            match h[k] {
                                Some(h) => s += h * f,
                                None => return Some(None),
                            }
                        }
                        Some(Some(s))
                    })
                    .collect::<Option<Vec<Option<c64>>>>()
            });
            let _ = oi;
            amplitudes.push(Amplitude {
                output: o,
                exact,
                exact_value,
                values,
            });
        }
    }

    // the time response at a single forcing frequency
    let mut time = Vec::new();
    let single = match (&request.forcing, &request.frequencies.values) {
        (Some(w), _) => Some(w.clone()),
        (None, Frequencies::List(v)) if v.len() == 1 => Some(v[0].clone()),
        _ => None,
    };
    if let Some(w) = single.filter(|_| !amplitudes.is_empty()) {
        let sine = request.origin == Origin::Forces;
        for a in &amplitudes {
            time.push(time_response(a, &w, sine, setup));
        }
    }

    // base motion: participation of the modes
    let mut participation = Vec::new();
    for (i, input) in request.inputs.iter().enumerate() {
        if input.is_base() && parts[i][0].iter().any(|x| !x.is_zero()) {
            participation.push(participate(
                i,
                &parts[i][0],
                lin,
                setup,
                mv.as_ref(),
                kv.as_ref(),
            ));
        }
    }

    Ok(Response {
        request,
        damping,
        omegas,
        omegas_exact,
        spacing,
        excitations: exact_b,
        direct,
        modal,
        modal_shapes,
        direct_gap,
        modal_gap,
        modal_verified,
        frf,
        real_modes,
        ratios,
        complex_modes,
        damping_matrix,
        peaks: peaks_out,
        antiresonances,
        amplitudes,
        time,
        participation,
        agreement,
        exact_check,
        singular,
        natural,
    })
}

pub(crate) fn nearest_mode(
    w: f64,
    damping: DampingModel,
    natural: &[f64],
    ratios: &[Option<f64>],
    complex: Option<&ComplexModes>,
) -> (Option<usize>, Option<f64>) {
    if damping == DampingModel::General {
        // the damped modes: |s| and -Re(s)/|s| of the poles with Im(s) > 0
        let best = complex.and_then(|cm| {
            cm.poles
                .iter()
                .filter(|s| s.im > 0.0)
                .map(|s| (s.norm(), -s.re / s.norm()))
                .min_by(|a, b| (a.0 - w).abs().total_cmp(&(b.0 - w).abs()))
        });
        let index = best.and_then(|(wn, _)| {
            natural
                .iter()
                .enumerate()
                .filter(|(_, x)| **x > 0.0)
                .min_by(|a, b| (a.1 - wn).abs().total_cmp(&(b.1 - wn).abs()))
                .map(|(r, _)| r + 1)
        });
        return (index, best.map(|b| b.1));
    }
    let r = natural
        .iter()
        .enumerate()
        .filter(|(_, x)| **x > 0.0)
        .min_by(|a, b| (a.1 - w).abs().total_cmp(&(b.1 - w).abs()))
        .map(|(r, _)| r);
    (
        r.map(|r| r + 1),
        r.and_then(|r| ratios.get(r).copied().flatten()),
    )
}

/// The anti-resonances of an undamped driving-point receptance H_cc: the natural
/// frequencies of the system held at coordinate c (the roots of the cofactor of Z).
fn undamped_antiresonances(
    lin: &Linear,
    c: usize,
    setup: &Setup,
    omegas: &[f64],
) -> Vec<AntiResonance> {
    let n = lin.mass.rows();
    let keep: Vec<usize> = (0..n).filter(|&a| a != c).collect();
    let sub = |m: &Matrix| {
        Matrix::from_fn(keep.len(), keep.len(), |i, j| {
            m.get(keep[i], keep[j]).clone()
        })
    };
    let (ms, ks) = (sub(&lin.mass), sub(&lin.stiffness));
    let lo = omegas.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = omegas.iter().copied().fold(0.0, f64::max);
    let numbers = |m: &Matrix| numeric(m, setup.value);
    let numeric_roots: Option<Vec<f64>> = match (numbers(&ms), numbers(&ks)) {
        (Some(m), Some(k)) => eigen::solve(&m, &k, eigen::Scaling::LargestComponent)
            .ok()
            .map(|s| s.eigenvalues),
        _ => None,
    };
    // exactly: the roots of det(K' - lambda M') when it factors into closed forms
    let lambda = Var::symbol("lambda");
    let exact_roots: Vec<RatFunc> = if keep.len() <= EXACT_RESPONSE_DOF {
        let pencil = ks.sub(&ms.scale(&RatFunc::var(lambda)));
        let f = mdof_algebra::factor::factor(&pencil.det(), lambda);
        let roots: Vec<RatFunc> = f.exact_roots().into_iter().map(|(r, _)| r).collect();
        if roots.len() == keep.len() {
            let mut r = roots;
            r.sort_by(|a, b| {
                let at = |x: &RatFunc| {
                    x.eval_f64(&|v| (setup.value)(v).or(Some(1.0)))
                        .unwrap_or(0.0)
                };
                at(a).total_cmp(&at(b))
            });
            r
        } else {
            Vec::new()
        }
    } else {
        Vec::new()
    };
    let count = numeric_roots.as_ref().map_or(exact_roots.len(), Vec::len);
    (0..count)
        .filter_map(|r| {
            let lam = numeric_roots.as_ref().map(|v| v[r]);
            if lam.is_some_and(|l| l <= 0.0) {
                return None;
            }
            let exact = exact_roots.get(r).cloned();
            if exact.as_ref().is_some_and(RatFunc::is_zero) {
                return None;
            }
            let omega = lam.map(f64::sqrt);
            Some(AntiResonance {
                coordinate: c,
                exact,
                omega,
                magnitude: omega.map(|_| 0.0),
                in_range: omega.is_some_and(|w| !omegas.is_empty() && w >= lo && w <= hi),
            })
        })
        .collect()
}

/// x(t) from the amplitude at the forcing frequency: Im(X e^{j w t}) for sine forcing,
/// Re(X e^{j w t}) for e^{j w t} forcing.
fn time_response(a: &Amplitude, w: &RatFunc, sine: bool, setup: &Setup) -> TimeResponse {
    let o = closed::omega();
    let chosen = match (&a.exact_value, &a.exact) {
        (Some(f), _) => Some((f, substitute(w, setup.exact_values))),
        (None, Some(f)) => Some((f, w.clone())),
        _ => None,
    };
    let exact = chosen.and_then(|(f, w)| {
        let at_w: HashMap<Var, RatFunc> = [(o, w.clone())].into_iter().collect();
        let f = f.substitute(&at_w)?;
        let x = f.combined()?;
        let z = x.num.div(&x.den)?;
        let t = RatFunc::var(Var::symbol("t"));
        let wt = w.mul(&t);
        let (s, c) = (
            mdof_algebra::elementary::sin(&wt),
            mdof_algebra::elementary::cos(&wt),
        );
        Some(if sine {
            z.re.mul(&s).add(&z.im.mul(&c))
        } else {
            z.re.mul(&c).sub(&z.im.mul(&s))
        })
    });
    let phasor = a.values.as_ref().and_then(|v| v.first().copied().flatten());
    TimeResponse {
        output: a.output,
        exact,
        amplitude: phasor.map(|x| x.norm()),
        phase: phasor.map(|x| x.arg()),
        phasor,
    }
}

fn participate(
    input: usize,
    b0: &[RatFunc],
    lin: &Linear,
    setup: &Setup,
    m: Option<&Dense>,
    k: Option<&Dense>,
) -> Participation {
    let n = lin.mass.rows();
    let influence_exact = (n <= EXACT_RESPONSE_DOF * 2)
        .then(|| lin.stiffness.inverse())
        .flatten()
        .map(|inv| inv.mul_vec(b0));
    let value = setup.value;
    let influence: Option<Vec<f64>> = match &influence_exact {
        Some(v) => v.iter().map(|x| x.eval_f64(value)).collect(),
        None => {
            let bv: Option<Vec<f64>> = b0.iter().map(|x| x.eval_f64(value)).collect();
            match (k, bv) {
                (Some(k), Some(b)) => solve_real(k, &b),
                _ => None,
            }
        }
    };
    let factors_exact = match (&influence_exact, &setup.shapes) {
        (Some(iota), Some(shapes)) => {
            let miota = lin.mass.mul_vec(iota);
            shapes
                .iter()
                .map(|u| {
                    let top = u
                        .iter()
                        .zip(&miota)
                        .fold(RatFunc::zero(), |s, (a, b)| s.add(&a.mul(b)));
                    top.div(&lin.mass.inner(u, u))
                })
                .collect::<Option<Vec<RatFunc>>>()
        }
        _ => None,
    };
    let (mut factors, mut effective, mut total) = (None, None, None);
    if let (Some(iota), Some(m), Some(sol)) = (&influence, m, setup.solution) {
        let miota = eigen::mat_vec(m, iota);
        let tops: Vec<f64> = sol.modes.iter().map(|u| eigen::dot(u, &miota)).collect();
        factors = Some(
            tops.iter()
                .zip(&sol.modal_mass)
                .map(|(t, mr)| t / mr)
                .collect(),
        );
        effective = Some(
            tops.iter()
                .zip(&sol.modal_mass)
                .map(|(t, mr)| t * t / mr)
                .collect(),
        );
        total = Some(eigen::dot(iota, &miota));
    }
    Participation {
        input,
        influence_exact,
        influence,
        factors,
        factors_exact,
        effective_masses: effective,
        total,
    }
}

/// K x = b by Gaussian elimination with partial pivoting; None when K is singular.
fn solve_real(k: &Dense, b: &[f64]) -> Option<Vec<f64>> {
    let n = k.len();
    let mut a: Vec<Vec<f64>> = k
        .iter()
        .zip(b)
        .map(|(r, x)| {
            let mut row = r.clone();
            row.push(*x);
            row
        })
        .collect();
    let scale = k.iter().flatten().fold(0.0f64, |s, x| s.max(x.abs()));
    for col in 0..n {
        let p = (col..n).max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))?;
        if a[p][col].abs() <= 1e-12 * scale {
            return None;
        }
        a.swap(col, p);
        let pivot = a[col].clone();
        for row in a.iter_mut().skip(col + 1) {
            let f = row[col] / pivot[col];
            for (x, p) in row.iter_mut().zip(&pivot).skip(col) {
                *x -= f * p;
            }
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|j| a[i][j] * x[j]).sum();
        x[i] = (a[i][n] - s) / a[i][i];
    }
    Some(x)
}
