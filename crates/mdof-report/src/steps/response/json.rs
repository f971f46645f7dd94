//! The forced response's part of the JSON: the request, the receptances by each route, the
//! modal quantities, the peaks, anti-resonances, amplitudes, time response and
//! participation, and the checks of the routes against each other.

use super::name;
use faer::c64;
use mdof_algebra::calculus::substitute;
use mdof_algebra::complex::Complex;
use mdof_algebra::{RatFunc, Var};
use mdof_analysis::Lumped;
use mdof_input::schema::Problem;
use mdof_model::response::closed;
use mdof_model::response::closed::ClosedForm;
use mdof_model::response::{Origin, Response};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// A receptance at one frequency.
#[derive(Deserialize, Serialize, JsonSchema, Clone)]
pub struct PointJson {
    /// Re H (m/N for a receptance, 1 for a transmissibility).
    pub re: f64,
    /// Im H.
    pub im: f64,
    /// |H|.
    pub magnitude: f64,
    /// The phase in degrees, in (-180, 180].
    pub phase_deg: f64,
}

/// An entry of `response.inputs`.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct InputJson {
    /// The coordinate a unit force acts on, or the base-motion parameter.
    pub name: String,
    /// `force` (a unit harmonic force on a coordinate) or `base_motion`.
    pub kind: String,
}

/// `response.frequencies`: where the receptances are evaluated.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct FrequenciesJson {
    /// The frequencies of the response, in rad/s; empty without values.
    pub rad_per_s: Vec<f64>,
    /// The same in Hz.
    pub hz: Vec<f64>,
    /// `log`, `linear` or `list`.
    pub spacing: String,
    /// The frequencies exactly in rad/s, for a list; null for a sweep.
    pub exact: Option<Vec<String>>,
}

/// An entry of `response.frf`: one receptance H_kl (or transmissibility).
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct FrfJson {
    /// The output coordinate (the row of H).
    pub output: String,
    /// The input: a force's coordinate or a base motion's parameter (the column of H).
    pub input: String,
    /// `receptance` (output over a force) or `transmissibility` (over a base motion).
    pub kind: String,
    /// The closed form in `omega` with `j` the imaginary unit, of the damping model used
    /// (with modal damping, the modal sum); null beyond the closed forms' size.
    pub exact: Option<String>,
    /// The same with the parameter values substituted exactly; null without values.
    pub exact_value: Option<String>,
    /// By the direct route, in the order of `frequencies` (null where Z is singular);
    /// null when not asked for or without values.
    pub direct: Option<Vec<Option<PointJson>>>,
    /// By the modal route; null when not asked for or without values.
    pub modal: Option<Vec<Option<PointJson>>>,
    /// The modal sum term by term, one per mode the pair sees; null when the modal closed
    /// forms are not formed (with a note).
    pub modal_terms: Option<Vec<ModalTermJson>>,
}

/// `response.modal`: the modal masses, stiffnesses and damping the modal route uses.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ModalJson {
    /// m_r = phi_r^T M phi_r (kg, or the unit of mass of the coordinates), with the modes of
    /// `mode_shapes.modes`; null without values.
    pub mass: Option<Vec<f64>>,
    /// k_r = phi_r^T K phi_r, with the modes of `mode_shapes.modes`; null without values.
    pub stiffness: Option<Vec<f64>>,
    /// c_r = phi_r^T C phi_r (or 2 zeta_r omega_r m_r for modal damping); null without
    /// values.
    pub damping: Option<Vec<f64>>,
    /// zeta_r = c_r / (2 m_r omega_r), an entry null for a rigid-body mode; null without
    /// values.
    pub damping_ratio: Option<Vec<Option<f64>>>,
    /// m_r exactly, with the exact modes (in the parameters, or at the values when
    /// `exact_at_values`); null unless every mode is exact.
    pub mass_exact: Option<Vec<String>>,
    /// k_r exactly, likewise.
    pub stiffness_exact: Option<Vec<String>>,
    /// c_r exactly, likewise.
    pub damping_exact: Option<Vec<String>>,
    /// The exact modal quantities (and `frf[].modal_terms`) are at the parameter values:
    /// the modes have closed forms only there.
    pub exact_at_values: bool,
}

/// A term of a receptance's modal sum: the part of one mode.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ModalTermJson {
    /// The mode (1-based, in the order of `mode_shapes.modes`).
    pub mode: usize,
    /// The term in `omega` with `j`, exactly (at the values when
    /// `response.modal.exact_at_values`).
    pub exact: String,
}

/// The modal quantities: in numbers where there are values, exactly where the modes are.
fn modal_json(r: &Response) -> Option<ModalJson> {
    let md = r.modal.as_ref();
    if r.real_modes.is_none() && md.is_none() {
        return None;
    }
    let rm = r.real_modes.as_ref();
    Some(ModalJson {
        mass: rm.map(|m| m.mass.clone()),
        stiffness: rm.map(|m| m.stiffness.clone()),
        damping: rm.map(|m| m.damping.clone()),
        damping_ratio: rm.map(|_| r.ratios.clone()),
        mass_exact: md.map(|m| strings(&m.mass)),
        stiffness_exact: md.map(|m| strings(&m.stiffness)),
        damping_exact: md.map(|m| strings(&m.damping)),
        exact_at_values: r.modal_shapes.as_ref().is_some_and(|s| s.1),
    })
}

/// The terms of the modal sum of the receptance of output `o` (index into the outputs)
/// and input `i`, when the modal closed forms are formed.
fn modal_terms(r: &Response, o: usize, i: usize) -> Option<Vec<ModalTermJson>> {
    let md = r.modal.as_ref()?;
    let form = md.frf.get(o)?.get(i)?;
    let modes = md.term_modes.get(o)?.get(i)?;
    Some(
        form.terms
            .iter()
            .zip(modes)
            .map(|(t, m)| ModalTermJson {
                mode: m + 1,
                exact: t.text(),
            })
            .collect(),
    )
}

/// An entry of `response.peaks`: a resonance peak and its half-power bandwidth.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct PeakJson {
    /// The output coordinate of the receptance.
    pub output: String,
    /// Its input.
    pub input: String,
    /// The frequency of the peak, in rad/s.
    pub rad_per_s: f64,
    /// The same in Hz.
    pub hz: f64,
    /// |H| at the peak (m/N for a receptance, 1 for a transmissibility).
    pub magnitude: f64,
    /// The half-power points (|H| = |H|max/sqrt 2); null where the curve does not fall so far.
    pub lower_rad_per_s: Option<f64>,
    /// The upper half-power point in rad/s; null where the curve does not fall so far.
    pub upper_rad_per_s: Option<f64>,
    /// upper - lower, in rad/s; null without both.
    pub bandwidth_rad_per_s: Option<f64>,
    /// (upper - lower) / (2 omega_peak).
    pub damping_ratio_estimate: Option<f64>,
    /// The nearest mode (1-based) and its damping ratio.
    pub mode: Option<usize>,
    /// The nearest mode's damping ratio zeta_r; null for an undamped or rigid-body mode.
    pub mode_damping_ratio: Option<f64>,
}

/// An entry of `response.antiresonances`.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct AntiResonanceJson {
    /// The driving-point coordinate (the force acts there and the response is read there).
    pub coordinate: String,
    /// omega^2 exactly (a root of the cofactor of Z, undamped); null otherwise.
    pub omega_squared_exact: Option<String>,
    /// The anti-resonance frequency in rad/s; null without values.
    pub rad_per_s: Option<f64>,
    /// The same in Hz.
    pub hz: Option<f64>,
    /// |H| there (0 undamped).
    pub magnitude: Option<f64>,
    /// Inside the frequencies of the response.
    pub in_range: bool,
}

/// An entry of `response.amplitudes`: X = H F of one output.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct AmplitudeJson {
    /// The output coordinate.
    pub output: String,
    /// X = H F exactly in `omega`; null beyond the closed forms' size.
    pub exact: Option<String>,
    /// X at the parameter values, exactly in `omega` (with `j`); null without values or
    /// beyond the closed forms.
    pub exact_value: Option<String>,
    /// At each frequency; null without values.
    pub values: Option<Vec<Option<PointJson>>>,
}

/// An entry of `response.time_response`: the steady state of one output in time.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct TimeResponseJson {
    /// The output coordinate.
    pub output: String,
    /// x(t) in the problem-file syntax (t the time); null without a closed form.
    pub exact: Option<String>,
    /// x(t) = amplitude sin(w t + phase) for forces written with sin and cos (`sin`), or
    /// amplitude cos(w t + phase) for the F e^{j w t} of `[response] force` (`cos`).
    pub form: String,
    /// |X|, in the unit of the coordinate; null without values.
    pub amplitude: Option<f64>,
    /// The phase of `form`, in degrees; null without values.
    pub phase_deg: Option<f64>,
}

/// An entry of `response.base_excitation`: the modes' participation in one base motion.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ParticipationJson {
    /// The base-motion parameter.
    pub input: String,
    /// iota = K^-1 b0: the static motion for a unit base displacement.
    pub influence: Option<Vec<f64>>,
    /// iota exactly; null beyond the closed forms.
    pub influence_exact: Option<Vec<String>>,
    /// Gamma_r = phi_r^T M iota / m_r, with the modes of `mode_shapes.modes`.
    pub participation_factors: Option<Vec<f64>>,
    /// Gamma_r exactly, with the exact modes; null unless every mode is exact.
    pub participation_factors_exact: Option<Vec<String>>,
    /// (phi_r^T M iota)^2 / m_r.
    pub effective_masses: Option<Vec<f64>>,
    /// iota^T M iota, which the effective masses sum to.
    pub total_mass: Option<f64>,
}

/// The direct route's closed forms, in `omega` with `j` the imaginary unit.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ImpedanceJson {
    /// Z(omega) = K - omega^2 M + j omega C, exactly in the parameters, rows in the order of
    /// `coordinates`.
    pub exact: Vec<Vec<String>>,
    /// Z(omega) with every parameter value substituted exactly; null when a parameter has no
    /// value.
    pub exact_value: Option<Vec<Vec<String>>>,
    /// det Z, exactly in the parameters (the denominator of every receptance).
    pub determinant: String,
    /// det Z at the parameter values, exactly; null when a parameter has no value.
    pub determinant_value: Option<String>,
}

/// One input's excitation vector b(omega): the generalised forces of a unit input.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ExcitationJson {
    /// The input (a force's coordinate or a base motion).
    pub input: String,
    /// b(omega) exactly in `omega` with `j`, one entry per coordinate: a unit vector for a
    /// force, `df/dh + j omega df/dh' - omega^2 df/dh''` for a base motion h.
    pub exact: Vec<String>,
    /// The same at the parameter values, exactly; null when a parameter has no value.
    pub exact_value: Option<Vec<String>>,
}

/// A complex exact form at the values: None when a parameter it names has no value.
fn complex_at(
    c: &Complex,
    values: &HashMap<Var, RatFunc>,
    valued: &dyn Fn(Var) -> bool,
) -> Option<String> {
    let re = substitute(&c.re, values);
    let im = substitute(&c.im, values);
    let open = re
        .symbols()
        .into_iter()
        .chain(im.symbols())
        .any(|v| !valued(v));
    (!open).then(|| closed::complex_text(&Complex::new(re, im)))
}

/// `response`: the forced response.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ResponseJson {
    /// `section` (a `[response]` section) or `forces` (harmonic forces in `[forces]`).
    pub origin: String,
    /// `direct`, `modal` or `both`.
    pub method: String,
    /// `none`, `proportional`, `modal` or `general`.
    pub damping: String,
    /// The inputs, one column of H each.
    pub inputs: Vec<InputJson>,
    /// The output coordinates, one row of H each.
    pub outputs: Vec<String>,
    /// The frequencies the receptances are evaluated at.
    pub frequencies: FrequenciesJson,
    /// The forcing frequency of harmonic forces, exactly; null for a `[response]` section.
    pub forcing_frequency_exact: Option<String>,
    /// Z(omega) and det Z, exactly and at the values; null beyond the closed forms' size.
    pub impedance: Option<ImpedanceJson>,
    /// Each input's excitation vector b(omega), in the order of `inputs`; empty for a
    /// model given by files.
    pub excitations: Vec<ExcitationJson>,
    /// One per output and input, outputs first.
    pub frf: Vec<FrfJson>,
    /// The modal masses, stiffnesses and damping; null without numeric modes.
    pub modal: Option<ModalJson>,
    /// The resonance peaks of every swept receptance.
    pub peaks: Vec<PeakJson>,
    /// The anti-resonances of the driving-point receptances.
    pub antiresonances: Vec<AntiResonanceJson>,
    /// X = H F for the given amplitudes (`[response] force`, or the harmonic forces).
    pub amplitudes: Vec<AmplitudeJson>,
    /// The steady state in time at a single forcing frequency; empty otherwise.
    pub time_response: Vec<TimeResponseJson>,
    /// Per base-motion input.
    pub base_excitation: Vec<ParticipationJson>,
    /// max |H_direct - H_modal| / |H| over every receptance and frequency; null unless both.
    pub agreement: Option<f64>,
    /// max |H_exact - H_numeric| / |H| at sampled frequencies; null without both.
    pub exact_check: Option<f64>,
    /// The modal sum equals the direct closed form exactly; null unless both are formed.
    pub modal_closed_form_verified: Option<bool>,
}

pub(crate) fn point(h: &Option<c64>) -> Option<PointJson> {
    let h = (*h)?;
    if !(h.re.is_finite() && h.im.is_finite()) {
        return None;
    }
    let mut phase = h.im.atan2(h.re).to_degrees();
    if phase <= -180.0 {
        phase += 360.0;
    }
    Some(PointJson {
        re: h.re,
        im: h.im,
        magnitude: h.norm(),
        phase_deg: phase,
    })
}

/// The points of a receptance or an amplitude in the order of the frequencies; null (never
/// an empty list) when there are none: one situation, one shape.
fn points(v: Option<&Vec<Option<c64>>>) -> Option<Vec<Option<PointJson>>> {
    v.filter(|v| !v.is_empty())
        .map(|v| v.iter().map(point).collect())
}

fn strings(v: &[RatFunc]) -> Vec<String> {
    v.iter().map(mdof_algebra::print::text).collect()
}

/// The forced response in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The forced response (`[response]`, or harmonic forces in `[forces]`); null otherwise.
    pub response: Option<ResponseJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    response_json(&a.problem, a.response.as_ref())
}

/// Z(omega), det Z and the excitation vectors, exactly and at the values.
fn direct_forms(problem: &Problem, r: &Response) -> (Option<ImpedanceJson>, Vec<ExcitationJson>) {
    let inputs = &r.request.inputs;
    let values = problem.exact_values();
    // the symbols a form may keep at the values: omega, j, t and the base motions' names
    let named: Vec<Var> = problem
        .parameters
        .iter()
        .filter(|p| !values.contains_key(&p.var))
        .map(|p| p.var)
        .collect();
    let valued = |v: Var| !named.contains(&v);
    let impedance = r.direct.as_ref().map(|d| {
        let rows = |f: &dyn Fn(&Complex) -> Option<String>| -> Option<Vec<Vec<String>>> {
            d.impedance
                .iter()
                .map(|row| row.iter().map(f).collect())
                .collect()
        };
        ImpedanceJson {
            exact: rows(&|c| Some(closed::complex_text(c))).unwrap_or_default(),
            exact_value: rows(&|c| complex_at(c, &values, &valued)),
            determinant: closed::complex_text(&d.det),
            determinant_value: complex_at(&d.det, &values, &valued),
        }
    });
    let excitations = r
        .excitations
        .iter()
        .zip(inputs)
        .map(|(b, i)| ExcitationJson {
            input: i.name.clone(),
            exact: b.iter().map(closed::complex_text).collect(),
            exact_value: b.iter().map(|c| complex_at(c, &values, &valued)).collect(),
        })
        .collect();
    (impedance, excitations)
}

/// The forced response's part of the JSON for any model.
pub(crate) fn response_json(problem: &Problem, r: Option<&Response>) -> Fragment {
    let Some(r) = r else {
        return Fragment::default();
    };
    let req = &r.request;
    let two_pi = 2.0 * std::f64::consts::PI;
    let inputs = &req.inputs;
    let frf = r
        .frf
        .iter()
        .enumerate()
        .map(|(k, f)| FrfJson {
            output: name(problem, f.output),
            input: inputs[f.input].name.clone(),
            kind: if inputs[f.input].is_base() {
                "transmissibility".to_string()
            } else {
                "receptance".to_string()
            },
            exact: f.h.symbolic.as_ref().map(ClosedForm::text),
            exact_value: f.h.at_values.as_ref().map(ClosedForm::text),
            direct: points(f.direct()),
            modal: points(f.modal()),
            // the receptances are every output against every input, outputs first
            modal_terms: modal_terms(r, k / inputs.len(), k % inputs.len()),
        })
        .collect();
    let modal = modal_json(r);
    let peaks = r
        .peaks
        .iter()
        .map(|p| PeakJson {
            output: name(problem, p.output),
            input: inputs[p.input].name.clone(),
            rad_per_s: p.peak.omega,
            hz: p.peak.omega / two_pi,
            magnitude: p.peak.magnitude,
            lower_rad_per_s: p.peak.lower,
            upper_rad_per_s: p.peak.upper,
            bandwidth_rad_per_s: p.peak.bandwidth(),
            damping_ratio_estimate: p.peak.damping_ratio(),
            mode: p.mode,
            mode_damping_ratio: p.mode_ratio,
        })
        .collect();
    let antiresonances = r
        .antiresonances
        .iter()
        .map(|x| AntiResonanceJson {
            coordinate: name(problem, x.coordinate),
            omega_squared_exact: x.exact.as_ref().map(mdof_algebra::print::text),
            rad_per_s: x.omega,
            hz: x.omega.map(|w| w / two_pi),
            magnitude: x.magnitude,
            in_range: x.in_range,
        })
        .collect();
    let amplitudes = r
        .amplitudes
        .iter()
        .map(|x| AmplitudeJson {
            output: name(problem, x.output),
            exact: x.exact.as_ref().map(ClosedForm::text),
            exact_value: x.exact_value.as_ref().map(ClosedForm::text),
            values: points(x.values.as_ref()),
        })
        .collect();
    let (impedance, excitations) = direct_forms(problem, r);
    let sine = req.origin == Origin::Forces;
    let time_response = r
        .time
        .iter()
        .map(|x| TimeResponseJson {
            output: name(problem, x.output),
            exact: x.exact.as_ref().map(mdof_algebra::print::text),
            form: if sine {
                "sin".to_string()
            } else {
                "cos".to_string()
            },
            amplitude: x.amplitude,
            phase_deg: x.phase.map(f64::to_degrees),
        })
        .collect();
    let base_excitation = r
        .participation
        .iter()
        .map(|p| ParticipationJson {
            input: inputs[p.input].name.clone(),
            influence: p.influence.numeric.clone(),
            influence_exact: p.influence.symbolic.as_ref().map(|v| strings(v)),
            participation_factors: p.factors.numeric.clone(),
            participation_factors_exact: p.factors.symbolic.as_ref().map(|v| strings(v)),
            effective_masses: p.effective_masses.clone(),
            total_mass: p.total,
        })
        .collect();
    let response = Some(ResponseJson {
        origin: match req.origin {
            Origin::Section => "section",
            Origin::Forces => "forces",
        }
        .to_string(),
        method: req.method.name().to_string(),
        damping: r.damping.name().to_string(),
        inputs: inputs
            .iter()
            .map(|i| InputJson {
                name: i.name.clone(),
                kind: if i.is_base() {
                    "base_motion".to_string()
                } else {
                    "force".to_string()
                },
            })
            .collect(),
        outputs: req.outputs.iter().map(|&o| name(problem, o)).collect(),
        frequencies: FrequenciesJson {
            rad_per_s: r.omegas.clone(),
            hz: r.omegas.iter().map(|w| w / two_pi).collect(),
            spacing: r.spacing.map_or("list", |s| s.name()).to_string(),
            exact: r.omegas_exact.as_ref().map(|v| strings(v)),
        },
        forcing_frequency_exact: req.forcing.as_ref().map(mdof_algebra::print::text),
        impedance,
        excitations,
        frf,
        modal,
        peaks,
        antiresonances,
        amplitudes,
        time_response,
        base_excitation,
        agreement: r.agreement,
        exact_check: r.exact_check,
        modal_closed_form_verified: r.modal_verified,
    });
    Fragment { response }
}
