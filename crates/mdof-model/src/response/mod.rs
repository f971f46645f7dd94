//! The forced (steady-state harmonic) response of M x'' + C x' + K x = b(omega) e^{j omega t}:
//! the receptances H(omega) in closed form (`closed`) and in numbers (`sweep`) by the direct
//! and the modal routes, their peaks, half-power bandwidths and anti-resonances (`peaks`),
//! steady-state amplitudes and the time response for given forces, harmonic forces read from
//! `[forces]` (`harmonic`), and the participation of the modes in a base motion.
//! The layer knows the linear system and the modes, not how they were derived.
//!
//! This module owns the request and the result types; [`solve`] composes the stages, each
//! in its own module: `frame` (damping model, frequencies, excitations), `forms` (the
//! closed forms), `routes` (the numeric routes), `receptances` (every H and its checks),
//! `resonances` (peaks and anti-resonances), `loads` (amplitudes and time response) and
//! `participation` (the modes in a base motion). `sparse` is the response of a large model.

pub mod closed;
mod forms;
mod frame;
pub(crate) mod harmonic;
mod loads;
mod participation;
pub(crate) mod peaks;
mod receptances;
mod resonances;
mod routes;
pub mod sparse;
pub mod sweep;

use crate::mechanics::lagrange::Linear;
use crate::modal::eigen::{Dense, ModalError, ModalSolution};
use crate::Forms;
use closed::{ClosedForm, Direct, Modal};
use faer::c64;
use frame::frequencies;
pub use frame::sweep_points;
use mdof_algebra::complex::Complex;
use mdof_algebra::{RatFunc, Var};
use mdof_input::response::{
    Frequencies, FrequencySpec, Input, InputKind, Method, ModalDamping, ResponseSpec, Spacing,
};
use peaks::Peak;
use resonances::{nearest_mode, Evaluator};
use routes::{NumericSystem, Routes};
use std::collections::HashMap;
use sweep::{ComplexModes, RealModes};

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
    /// H: in closed form for the damping model used (in the parameters and at the
    /// values), and in numbers at each frequency of the sweep by the two routes.
    pub h: Forms<ClosedForm, ByRoute>,
}

/// A receptance at each frequency of the sweep, by each route computed.
#[derive(Clone, Debug, Default)]
pub struct ByRoute {
    /// By the direct route (Z^-1), None where Z is singular.
    pub direct: Option<Vec<Option<c64>>>,
    /// By the modal route (a sum over the modes).
    pub modal: Option<Vec<Option<c64>>>,
}

impl ByRoute {
    /// The sweep as the numeric form of a receptance: None when neither route ran.
    pub fn of(
        direct: Option<Vec<Option<c64>>>,
        modal: Option<Vec<Option<c64>>>,
    ) -> Option<ByRoute> {
        (direct.is_some() || modal.is_some()).then_some(ByRoute { direct, modal })
    }
}

impl Frf {
    /// The numbers to read: direct where computed, else modal.
    pub fn values(&self) -> Option<&Vec<Option<c64>>> {
        self.direct().or(self.modal())
    }
    /// H by the direct route at each frequency, where it was computed.
    pub fn direct(&self) -> Option<&Vec<Option<c64>>> {
        self.h.numeric.as_ref().and_then(|s| s.direct.as_ref())
    }
    /// H by the modal route at each frequency, where it was computed.
    pub fn modal(&self) -> Option<&Vec<Option<c64>>> {
        self.h.numeric.as_ref().and_then(|s| s.modal.as_ref())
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
    /// iota, one entry per coordinate: exactly, and in numbers.
    pub influence: Forms<Vec<RatFunc>, Vec<f64>>,
    /// Gamma_r of each mode: exactly where the modes have closed forms, and in numbers.
    pub factors: Forms<Vec<RatFunc>, Vec<f64>>,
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

/// The response asked for, from the system and its modes; an error only when a numeric
/// eigen-solution fails. The stages in turn: the frame (damping model, frequencies,
/// excitations), the closed forms, the numeric routes, the receptances and their checks,
/// the resonances, the amplitudes and time response under the loads, and the participation
/// of the modes in each base motion.
pub fn solve(setup: &Setup, request: Request) -> Result<Response, ModalError> {
    let damping = frame::damping_model(setup, &request);
    let natural = frame::natural_frequencies(setup.solution);
    let grid = frame::frequencies(&request.frequencies, &natural, setup.exact_values);
    let drive = frame::excitations(setup.linear, &request.inputs);
    let forms = forms::closed_forms(setup, &request, damping, &drive.exact);
    let system = NumericSystem::of(setup.linear, &drive.parts, setup.value);
    let routes = routes::numeric_routes(
        setup.solution,
        &request,
        damping,
        &natural,
        &grid.omegas,
        &system,
    )?;
    let frf = receptances::receptances(setup.exact_values, &request, damping, &forms, &routes);
    let checks = receptances::checks(&frf, &grid.omegas, &routes, setup.value);
    let eval = Evaluator {
        damping,
        outputs: &request.outputs,
        system: &system,
        routes: &routes,
    };
    let peaks = resonances::resonance_peaks(&frf, &grid, &natural, &eval);
    let antiresonances = resonances::antiresonances(setup, &request.inputs, &frf, &grid, &eval);
    let amplitudes = loads::amplitudes(
        setup,
        &request,
        damping,
        &drive.exact,
        &forms,
        &frf,
        grid.omegas.len(),
    );
    let time = loads::time_responses(setup, &request, &amplitudes);
    let participation = participation::participations(setup, &request, &drive.parts, &system);
    let Routes {
        real_modes,
        ratios,
        complex_modes,
        damping_matrix,
        ..
    } = routes;
    Ok(Response {
        request,
        damping,
        omegas: grid.omegas,
        omegas_exact: grid.exact,
        spacing: grid.spacing,
        excitations: drive.exact,
        direct: forms.direct,
        modal: forms.modal,
        modal_shapes: forms.modal_shapes,
        direct_gap: forms.direct_gap,
        modal_gap: forms.modal_gap,
        modal_verified: forms.modal_verified,
        frf,
        real_modes,
        ratios,
        complex_modes,
        damping_matrix,
        peaks,
        antiresonances,
        amplitudes,
        time,
        participation,
        agreement: checks.agreement,
        exact_check: checks.exact_check,
        singular: checks.singular,
        natural,
    })
}
