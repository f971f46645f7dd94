//! The forced response: the harmonic excitation, the receptances by the direct route
//! (Z(omega), det Z, each H_kl = cofactor / det Z) and by the modal route (the modal matrix,
//! Phi^T M Phi, Phi^T C Phi, Phi^T K Phi, the modal equations and each modal term; the
//! complex modes for non-proportional damping), the numbers at every frequency with their
//! checks, the Bode (and Nyquist) plots, the peaks with their half-power bandwidths, the
//! anti-resonances, the steady-state amplitudes, the time response and, for a base
//! motion, the participation of the modes.

use super::{abridged_rows, presentable, Context, PRESENTABLE_CHARS};
use crate::block::{m, note, para, prose, remark, t, table, Block, Figure, Inline, Line};
use crate::figures::scene::Label;
use crate::figures::{Bode, BodeSeries, Nyquist};
use crate::math::{
    bound, exact, frac, indexed, named_matrix, named_vector, number, op, paren, row, short, sub,
    sup, sym, text, Fence, Math, Op,
};
use crate::note::NoteCode;
use faer::c64;
use mdof_algebra::complex::Complex;
use mdof_algebra::RatFunc;
use mdof_analysis::Lumped;
use mdof_input::response::{Frequencies, InputKind};
use mdof_input::schema::Problem;
use mdof_model::response::closed::{self, ClosedForm, Direct};
use mdof_model::response::{DampingModel, ExactGap, Frf, Origin, Response};
use schemars::JsonSchema;
use serde::Serialize;

// ---------------------------------------------------------------- JSON

#[derive(Serialize, JsonSchema, Clone)]
pub(crate) struct PointJson {
    pub(crate) re: f64,
    pub(crate) im: f64,
    pub(crate) magnitude: f64,
    /// The phase in degrees, in (-180, 180].
    pub(crate) phase_deg: f64,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct InputJson {
    pub(crate) name: String,
    /// `force` (a unit harmonic force on a coordinate) or `base_motion`.
    pub(crate) kind: &'static str,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct FrequenciesJson {
    pub(crate) rad_per_s: Vec<f64>,
    pub(crate) hz: Vec<f64>,
    /// `log`, `linear` or `list`.
    pub(crate) spacing: &'static str,
    /// The frequencies exactly in rad/s, for a list; null for a sweep.
    pub(crate) exact: Option<Vec<String>>,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct FrfJson {
    pub(crate) output: String,
    pub(crate) input: String,
    /// `receptance` (output over a force) or `transmissibility` (over a base motion).
    pub(crate) kind: &'static str,
    /// The closed form in `omega` with `j` the imaginary unit, of the damping model used
    /// (with modal damping, the modal sum); null beyond the closed forms' size.
    pub(crate) exact: Option<String>,
    /// The same with the parameter values substituted exactly; null without values.
    pub(crate) exact_value: Option<String>,
    /// By the direct route, in the order of `frequencies` (null where Z is singular);
    /// null when not asked for or without values.
    pub(crate) direct: Option<Vec<Option<PointJson>>>,
    /// By the modal route; null when not asked for or without values.
    pub(crate) modal: Option<Vec<Option<PointJson>>>,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct ModalJson {
    /// m_r = phi_r^T M phi_r, with the modes of `mode_shapes.modes`.
    pub(crate) mass: Vec<f64>,
    pub(crate) stiffness: Vec<f64>,
    /// c_r = phi_r^T C phi_r (or 2 zeta_r omega_r m_r for modal damping).
    pub(crate) damping: Vec<f64>,
    /// zeta_r = c_r / (2 m_r omega_r); null for a rigid-body mode.
    pub(crate) damping_ratio: Vec<Option<f64>>,
    /// The same exactly, with the exact modes; null unless every mode is exact.
    pub(crate) mass_exact: Option<Vec<String>>,
    pub(crate) stiffness_exact: Option<Vec<String>>,
    pub(crate) damping_exact: Option<Vec<String>>,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct PeakJson {
    pub(crate) output: String,
    pub(crate) input: String,
    pub(crate) rad_per_s: f64,
    pub(crate) hz: f64,
    pub(crate) magnitude: f64,
    /// The half-power points (|H| = |H|max/sqrt 2); null where the curve does not fall so far.
    pub(crate) lower_rad_per_s: Option<f64>,
    pub(crate) upper_rad_per_s: Option<f64>,
    pub(crate) bandwidth_rad_per_s: Option<f64>,
    /// (upper - lower) / (2 omega_peak).
    pub(crate) damping_ratio_estimate: Option<f64>,
    /// The nearest mode (1-based) and its damping ratio.
    pub(crate) mode: Option<usize>,
    pub(crate) mode_damping_ratio: Option<f64>,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct AntiResonanceJson {
    pub(crate) coordinate: String,
    /// omega^2 exactly (a root of the cofactor of Z, undamped); null otherwise.
    pub(crate) omega_squared_exact: Option<String>,
    pub(crate) rad_per_s: Option<f64>,
    pub(crate) hz: Option<f64>,
    /// |H| there (0 undamped).
    pub(crate) magnitude: Option<f64>,
    /// Inside the frequencies of the response.
    pub(crate) in_range: bool,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct AmplitudeJson {
    pub(crate) output: String,
    /// X = H F exactly in `omega`; null beyond the closed forms' size.
    pub(crate) exact: Option<String>,
    pub(crate) exact_value: Option<String>,
    /// At each frequency; null without values.
    pub(crate) values: Option<Vec<Option<PointJson>>>,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct TimeResponseJson {
    pub(crate) output: String,
    /// x(t) in the problem-file syntax (t the time); null without a closed form.
    pub(crate) exact: Option<String>,
    /// x(t) = amplitude sin(w t + phase) for forces written with sin and cos (`sin`), or
    /// amplitude cos(w t + phase) for the F e^{j w t} of `[response] force` (`cos`).
    pub(crate) form: &'static str,
    pub(crate) amplitude: Option<f64>,
    pub(crate) phase_deg: Option<f64>,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct ParticipationJson {
    pub(crate) input: String,
    /// iota = K^-1 b0: the static motion for a unit base displacement.
    pub(crate) influence: Option<Vec<f64>>,
    pub(crate) influence_exact: Option<Vec<String>>,
    /// Gamma_r = phi_r^T M iota / m_r, with the modes of `mode_shapes.modes`.
    pub(crate) participation_factors: Option<Vec<f64>>,
    pub(crate) participation_factors_exact: Option<Vec<String>>,
    /// (phi_r^T M iota)^2 / m_r.
    pub(crate) effective_masses: Option<Vec<f64>>,
    /// iota^T M iota, which the effective masses sum to.
    pub(crate) total_mass: Option<f64>,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct ResponseJson {
    /// `section` (a `[response]` section) or `forces` (harmonic forces in `[forces]`).
    pub(crate) origin: &'static str,
    /// `direct`, `modal` or `both`.
    pub(crate) method: &'static str,
    /// `none`, `proportional`, `modal` or `general`.
    pub(crate) damping: &'static str,
    pub(crate) inputs: Vec<InputJson>,
    pub(crate) outputs: Vec<String>,
    pub(crate) frequencies: FrequenciesJson,
    /// The forcing frequency of harmonic forces, exactly; null for a `[response]` section.
    pub(crate) forcing_frequency_exact: Option<String>,
    /// One per output and input, outputs first.
    pub(crate) frf: Vec<FrfJson>,
    /// The modal masses, stiffnesses and damping; null without numeric modes.
    pub(crate) modal: Option<ModalJson>,
    pub(crate) peaks: Vec<PeakJson>,
    pub(crate) antiresonances: Vec<AntiResonanceJson>,
    /// X = H F for the given amplitudes (`[response] force`, or the harmonic forces).
    pub(crate) amplitudes: Vec<AmplitudeJson>,
    /// The steady state in time at a single forcing frequency; empty otherwise.
    pub(crate) time_response: Vec<TimeResponseJson>,
    /// Per base-motion input.
    pub(crate) base_excitation: Vec<ParticipationJson>,
    /// max |H_direct - H_modal| / |H| over every receptance and frequency; null unless both.
    pub(crate) agreement: Option<f64>,
    /// max |H_exact - H_numeric| / |H| at sampled frequencies; null without both.
    pub(crate) exact_check: Option<f64>,
    /// The modal sum equals the direct closed form exactly; null unless both are formed.
    pub(crate) modal_closed_form_verified: Option<bool>,
}

pub(super) fn point(h: &Option<c64>) -> Option<PointJson> {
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

fn points(v: &Option<Vec<Option<c64>>>) -> Option<Vec<Option<PointJson>>> {
    v.as_ref().map(|v| v.iter().map(point).collect())
}

fn name(problem: &Problem, c: usize) -> String {
    problem.coordinates[c].name.clone()
}

fn strings(v: &[RatFunc]) -> Vec<String> {
    v.iter().map(mdof_algebra::print::text).collect()
}

/// The forced response in the JSON.
#[derive(Serialize, JsonSchema, Default)]
pub(crate) struct Fragment {
    /// The forced response (`[response]`, or harmonic forces in `[forces]`); null otherwise.
    pub(crate) response: Option<ResponseJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    response_json(&a.problem, a.response.as_ref())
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
        .map(|f| FrfJson {
            output: name(problem, f.output),
            input: inputs[f.input].name.clone(),
            kind: if inputs[f.input].is_base() {
                "transmissibility"
            } else {
                "receptance"
            },
            exact: f.exact.as_ref().map(ClosedForm::text),
            exact_value: f.exact_value.as_ref().map(ClosedForm::text),
            direct: points(&f.direct),
            modal: points(&f.modal),
        })
        .collect();
    let modal = r.real_modes.as_ref().map(|rm| {
        let md = r
            .modal
            .as_ref()
            .filter(|_| r.modal_shapes.as_ref().is_some_and(|s| !s.1));
        ModalJson {
            mass: rm.mass.clone(),
            stiffness: rm.stiffness.clone(),
            damping: rm.damping.clone(),
            damping_ratio: r.ratios.clone(),
            mass_exact: md.map(|m| strings(&m.mass)),
            stiffness_exact: md.map(|m| strings(&m.stiffness)),
            damping_exact: md.map(|m| strings(&m.damping)),
        }
    });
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
            values: points(&x.values),
        })
        .collect();
    let sine = req.origin == Origin::Forces;
    let time_response = r
        .time
        .iter()
        .map(|x| TimeResponseJson {
            output: name(problem, x.output),
            exact: x.exact.as_ref().map(mdof_algebra::print::text),
            form: if sine { "sin" } else { "cos" },
            amplitude: x.amplitude,
            phase_deg: x.phase.map(f64::to_degrees),
        })
        .collect();
    let base_excitation = r
        .participation
        .iter()
        .map(|p| ParticipationJson {
            input: inputs[p.input].name.clone(),
            influence: p.influence.clone(),
            influence_exact: p.influence_exact.as_ref().map(|v| strings(v)),
            participation_factors: p.factors.clone(),
            participation_factors_exact: p.factors_exact.as_ref().map(|v| strings(v)),
            effective_masses: p.effective_masses.clone(),
            total_mass: p.total,
        })
        .collect();
    let response = Some(ResponseJson {
        origin: match req.origin {
            Origin::Section => "section",
            Origin::Forces => "forces",
        },
        method: req.method.name(),
        damping: r.damping.name(),
        inputs: inputs
            .iter()
            .map(|i| InputJson {
                name: i.name.clone(),
                kind: if i.is_base() { "base_motion" } else { "force" },
            })
            .collect(),
        outputs: req.outputs.iter().map(|&o| name(problem, o)).collect(),
        frequencies: FrequenciesJson {
            rad_per_s: r.omegas.clone(),
            hz: r.omegas.iter().map(|w| w / two_pi).collect(),
            spacing: r.spacing.map_or("list", |s| s.name()),
            exact: r.omegas_exact.as_ref().map(|v| strings(v)),
        },
        forcing_frequency_exact: req.forcing.as_ref().map(mdof_algebra::print::text),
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

// ---------------------------------------------------------------- formulas

/// A formula from a closed form's text: shown as that text, typeset from its tree.
fn typed(s: &str) -> Math {
    match mdof_algebra::parse::parse(s) {
        Ok(tree) => Math::Typed {
            tree: Box::new(tree),
            text: s.to_string(),
        },
        Err(_) => Math::Literal(s.to_string()),
    }
}

fn complex_math(c: &Complex) -> Math {
    typed(&closed::complex_text(c))
}

/// `H_{x1,x1}(omega)` (or T for a base motion).
pub(super) fn frf_name(problem: &Problem, r: &Response, f_output: usize, input: usize) -> Math {
    let i = &r.request.inputs[input];
    let letter = if i.is_base() { "T" } else { "H" };
    row(vec![
        sub(
            sym(letter),
            row(vec![
                sym(name(problem, f_output)),
                text(","),
                sym(i.name.clone()),
            ]),
        ),
        paren(sym("omega")),
    ])
}

fn input_name(r: &Response, i: usize) -> Math {
    sym(r.request.inputs[i].name.clone())
}

pub(super) fn omega_unit(r: &Response) -> (bool, &'static str) {
    let hz = r.request.frequencies.in_hz;
    (hz, if hz { "Hz" } else { "rad/s" })
}

pub(super) fn in_unit(r: &Response, w: f64) -> f64 {
    if omega_unit(r).0 {
        w / (2.0 * std::f64::consts::PI)
    } else {
        w
    }
}

/// `a + j b` in numbers.
pub(super) fn complex_number(h: c64) -> Math {
    if h.im == 0.0 {
        return number(h.re);
    }
    if h.re == 0.0 {
        return row(vec![number(h.im), sym("j")]);
    }
    let sign = if h.im < 0.0 { Op::Minus } else { Op::Plus };
    row(vec![number(h.re), op(sign), number(h.im.abs()), sym("j")])
}

fn phase_deg(h: c64) -> f64 {
    let p = h.im.atan2(h.re).to_degrees();
    if p <= -180.0 {
        p + 360.0
    } else {
        p
    }
}

// ---------------------------------------------------------------- blocks

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(r) = &a.response else {
        return Vec::new();
    };
    let mut out = vec![Block::Heading(cx.sub(), "Forced response".into())];
    out.extend(excitation(a, r));
    let p = &a.problem;
    out.extend(direct_route(p, r));
    out.extend(modal_route(p, r));
    out.extend(numbers(p, r, cx));
    out.extend(peaks(p, r));
    out.extend(antiresonances(p, r));
    out.extend(amplitudes(p, r));
    out.extend(time_response(p, r));
    out.extend(participation(r));
    out
}

fn excitation(a: &Lumped, r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    let req = &r.request;
    let forces: Vec<Math> = req
        .inputs
        .iter()
        .filter(|i| !i.is_base())
        .map(|i| sym(i.name.clone()))
        .collect();
    let bases: Vec<usize> = (0..req.inputs.len())
        .filter(|&i| req.inputs[i].is_base())
        .collect();
    if req.origin == Origin::Forces {
        let mut w = vec![sym("Omega")];
        if let Some(f) = &req.forcing {
            if f != &RatFunc::symbol("Omega") {
                w.extend([op(Op::Eq), exact(f)]);
            }
            let at_values = r.omegas_exact.as_ref().and_then(|v| v.first());
            if let Some(v) = at_values.filter(|v| *v != f) {
                w.extend([op(Op::Eq), exact(v)]);
            }
            if let Some(x) = r.omegas.first() {
                if !at_values.is_some_and(RatFunc::is_constant) {
                    w.extend([op(Op::Approx), number(*x)]);
                }
                w.push(Math::Unit("rad/s".into()));
            }
        }
        out.push(para(vec![
            t("The forces are harmonic at "),
            m(row(w)),
            t(": each is "),
            m(row(vec![
                sym("f"),
                op(Op::Eq),
                sym("A"),
                text("sin"),
                paren(row(vec![sym("Omega"), sym("t")])),
                op(Op::Plus),
                sym("B"),
                text("cos"),
                paren(row(vec![sym("Omega"), sym("t")])),
                op(Op::Eq),
                text("Im"),
                paren(row(vec![
                    sym("F"),
                    sup(sym("e"), row(vec![sym("j"), sym("Omega"), sym("t")])),
                ])),
            ])),
            t(" with "),
            m(row(vec![
                sym("F"),
                op(Op::Eq),
                sym("A"),
                op(Op::Plus),
                sym("j"),
                sym("B"),
            ])),
            t(". The steady state is "),
            m(row(vec![
                named_vector("x"),
                op(Op::Eq),
                text("Im"),
                paren(row(vec![
                    named_vector("X"),
                    sup(sym("e"), row(vec![sym("j"), sym("Omega"), sym("t")])),
                ])),
            ])),
            t(" with "),
            m(row(vec![
                paren(row(vec![
                    named_matrix("K"),
                    op(Op::Minus),
                    sup(sym("Omega"), Math::Int(2)),
                    named_matrix("M"),
                    op(Op::Plus),
                    sym("j"),
                    sym("Omega"),
                    named_matrix("C"),
                ])),
                named_vector("X"),
                op(Op::Eq),
                named_vector("F"),
            ])),
            t(":"),
        ]));
        let lines: Vec<Line> = req
            .load
            .iter()
            .map(|(i, f)| {
                Line::eq(
                    sub(sym("F"), sym(req.inputs[*i].name.clone())),
                    complex_math(f),
                )
            })
            .collect();
        out.push(Block::Display(lines));
        if !req.rest.is_empty() {
            let mut items = vec![
                t("Not harmonic at "),
                m(sym("Omega")),
                t(", and left out of the steady state: "),
            ];
            for (k, (c, f)) in req.rest.iter().enumerate() {
                if k > 0 {
                    items.push(t(", "));
                }
                items.push(m(row(vec![
                    sub(sym("f"), sym(name(&a.problem, *c))),
                    op(Op::Eq),
                    exact(f),
                ])));
            }
            items.push(t(" (a constant load deflects the equilibrium; a force at another frequency has its own steady state, added to this one)."));
            out.push(para(items));
        }
        // the forcing frequency against the natural frequencies
        if let Some(w) = r.omegas.first() {
            let ratios: Vec<(usize, f64)> = r
                .natural
                .iter()
                .enumerate()
                .filter(|(_, x)| **x > 0.0)
                .map(|(i, x)| (i + 1, w / x))
                .collect();
            if !ratios.is_empty() {
                let mut items = vec![t("Against the natural frequencies: ")];
                for (k, (i, ratio)) in ratios.iter().enumerate() {
                    if k > 0 {
                        items.push(t(", "));
                    }
                    items.push(m(row(vec![
                        frac(sym("Omega"), indexed("omega", *i)),
                        op(Op::Eq),
                        number(*ratio),
                    ])));
                }
                let near = ratios
                    .iter()
                    .any(|(_, x)| (x - 1.0).abs() < mdof_analysis::RESONANCE_BAND);
                items.push(t(if near {
                    " — the forcing frequency is within the resonance band of a natural frequency."
                } else {
                    " — the forcing frequency is clear of resonance."
                }));
                out.push(para(items));
            }
        }
        return out;
    }
    let mut items = Vec::new();
    let no_forces = forces.is_empty();
    if !no_forces {
        items.push(t("A harmonic force "));
        items.push(m(row(vec![
            sym("F"),
            sup(sym("e"), row(vec![sym("j"), sym("omega"), sym("t")])),
        ])));
        items.push(t(" acts at "));
        items.push(m(names_row(forces)));
        items.push(t(if bases.is_empty() { "" } else { "; " }));
    }
    if !bases.is_empty() {
        items.push(t(if no_forces {
            "The base motion "
        } else {
            "the base motion "
        }));
        let names: Vec<Math> = bases.iter().map(|&i| input_name(r, i)).collect();
        items.push(m(names_row(names)));
        items.push(t(" is harmonic, "));
        items.push(m(row(vec![
            sym("h"),
            op(Op::Eq),
            sym("H"),
            sup(sym("e"), row(vec![sym("j"), sym("omega"), sym("t")])),
        ])));
    }
    items.push(t(". The steady state "));
    items.push(m(row(vec![
        named_vector("x"),
        op(Op::Eq),
        named_vector("X"),
        sup(sym("e"), row(vec![sym("j"), sym("omega"), sym("t")])),
    ])));
    items.push(t(" solves "));
    items.push(m(row(vec![
        sym("Z"),
        paren(sym("omega")),
        named_vector("X"),
        op(Op::Eq),
        named_vector("b"),
    ])));
    items.push(t(" with the impedance "));
    items.push(m(row(vec![
        sym("Z"),
        paren(sym("omega")),
        op(Op::Eq),
        named_matrix("K"),
        op(Op::Minus),
        sup(sym("omega"), Math::Int(2)),
        named_matrix("M"),
        op(Op::Plus),
        sym("j"),
        sym("omega"),
        named_matrix("C"),
    ])));
    items.push(t(", so "));
    items.push(m(row(vec![
        named_vector("X"),
        op(Op::Eq),
        sym("H"),
        paren(sym("omega")),
        named_vector("b"),
    ])));
    items.push(t(" with the receptance matrix "));
    items.push(m(row(vec![
        sym("H"),
        op(Op::Eq),
        sup(sym("Z"), Math::Int(-1)),
    ])));
    items.push(t("."));
    out.push(para(items));
    if !bases.is_empty() {
        out.push(para(vec![
            t("A base motion moves the springs and dampers it is attached to: its terms in the equations of motion are the forces "),
            m(row(vec![named_vector("b"), paren(sym("omega")), sym("H")])),
            t(", with "),
            m(row(vec![
                named_vector("b"),
                op(Op::Eq),
                crate::math::partial("f", sym("h")),
                op(Op::Plus),
                sym("j"),
                sym("omega"),
                crate::math::partial("f", sym("h'")),
                op(Op::Minus),
                sup(sym("omega"), Math::Int(2)),
                crate::math::partial("f", sym("h''")),
            ])),
            t(". The ratio X/H is a transmissibility:"),
        ]));
        let lines: Vec<Line> = bases
            .iter()
            .map(|&i| {
                Line::eq(
                    sub(named_vector("b"), input_name(r, i)),
                    Math::Matrix(
                        Fence::Brace,
                        r.excitations[i]
                            .iter()
                            .map(|c| vec![complex_math(c)])
                            .collect(),
                    ),
                )
            })
            .collect();
        out.push(Block::Display(lines));
    }
    if let Some(d) = &req.modal_damping {
        let ratios: Vec<Math> = d
            .ratios
            .iter()
            .map(|q| exact(&RatFunc::constant(q.clone())))
            .collect();
        let mut items = vec![t("The damping is modal: each mode has the damping ratio ")];
        if d.uniform {
            items.push(m(row(vec![
                sub(sym("zeta"), sym("r")),
                op(Op::Eq),
                ratios[0].clone(),
            ])));
        } else {
            items.push(m(row(vec![
                sub(sym("zeta"), sym("r")),
                op(Op::Eq),
                Math::List(Fence::Paren, ratios),
            ])));
        }
        items.push(t(", so "));
        items.push(m(row(vec![
            sub(sym("c"), sym("r")),
            op(Op::Eq),
            Math::Int(2),
            sub(sym("zeta"), sym("r")),
            sub(sym("omega"), sym("r")),
            sub(sym("m"), sym("r")),
        ])));
        if !a.system.linear.damping.is_zero() {
            items.push(t(
                "; these ratios replace the damping matrix of the problem in the response",
            ));
        }
        items.push(t(". The direct route uses the damping matrix they imply, "));
        items.push(m(row(vec![
            named_matrix("C"),
            op(Op::Eq),
            named_matrix("M"),
            named_matrix("Phi"),
            text("diag"),
            paren(frac(
                sub(sym("c"), sym("r")),
                sup(sub(sym("m"), sym("r")), Math::Int(2)),
            )),
            sup(
                named_matrix("Phi"),
                Math::Notation(crate::math::Notation::Transpose),
            ),
            named_matrix("M"),
        ])));
        items.push(t("."));
        out.push(para(items));
    }
    out
}

/// Names in a row, separated by commas.
fn names_row(items: Vec<Math>) -> Math {
    let mut out = Vec::new();
    for (i, x) in items.into_iter().enumerate() {
        if i > 0 {
            out.push(text(", "));
        }
        out.push(x);
    }
    row(out)
}

/// The closed forms shown: in the parameters when short enough, else at the values.
fn shown(f: &Frf) -> Option<&ClosedForm> {
    [f.exact.as_ref(), f.exact_value.as_ref()]
        .into_iter()
        .flatten()
        .find(|e| e.chars() <= PRESENTABLE_CHARS)
}

fn long(paths: &[&str], what: &str) -> Block {
    remark(
        NoteCode::LongForm,
        paths,
        format!("The closed form of {what} is too long to print here; it is given in full in the JSON output."),
    )
}

fn direct_route(problem: &Problem, r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    let asked = r.request.method.direct() && r.damping != DampingModel::Modal;
    if let Some(ExactGap::TooLarge) = r.direct_gap {
        out.push(note(
            NoteCode::BudgetExceeded,
            "response.frf.exact",
            format!("The closed forms of the receptances are formed up to {} coordinates; with more they are given in numbers.", closed::EXACT_RESPONSE_DOF),
        ));
        return out;
    }
    let Some(d) = &r.direct else {
        return out;
    };
    if !asked && r.damping != DampingModel::General {
        return out;
    }
    out.push(para(vec![crate::block::b("Direct route.")]));
    out.extend(impedance_blocks(d));
    let mut lines = Vec::new();
    let mut too_long = false;
    for f in &r.frf {
        let Some(e) = shown(f) else {
            too_long |= f.exact.is_some();
            continue;
        };
        let at_values = f.exact.as_ref() != Some(e);
        let mut line = Line::eq(frf_name(problem, r, f.output, f.input), typed(&e.text()));
        if at_values {
            line = line.then(Op::Gap, text("(at the values)"));
        }
        lines.push(line);
    }
    if !lines.is_empty() {
        out.push(para(vec![
            t("By Cramer's rule each receptance is a cofactor of Z (with its sign) over det Z, "),
            m(row(vec![
                sub(sym("H"), sym("kl")),
                op(Op::Eq),
                frac(
                    row(vec![sup(paren(row(vec![Math::Int(-1)])), row(vec![sym("k"), op(Op::Plus), sym("l")])), sub(sym("Delta"), sym("lk"))]),
                    row(vec![text("det"), sym("Z")]),
                ),
            ])),
            t(", with the minor "),
            m(sub(sym("Delta"), sym("lk"))),
            t(" of Z without row l and column k (for a base motion, det Z with column k replaced by b), simplified:"),
        ]));
        out.push(Block::Display(super::abridged_lines(lines)));
    }
    if too_long {
        out.push(long(&["response.frf.exact"], "some receptances"));
    }
    out
}

fn impedance_blocks(d: &Direct) -> Vec<Block> {
    let mut out = Vec::new();
    let entries: Vec<String> = d
        .impedance
        .iter()
        .flatten()
        .map(closed::complex_text)
        .collect();
    let det = closed::complex_text(&d.det);
    if entries.iter().all(|e| e.len() <= PRESENTABLE_CHARS) {
        out.push(Block::Display(vec![Line::eq(
            row(vec![sym("Z"), paren(sym("omega"))]),
            Math::Matrix(
                Fence::Bracket,
                d.impedance
                    .iter()
                    .map(|r| r.iter().map(complex_math).collect())
                    .collect(),
            ),
        )]));
    }
    if det.len() <= PRESENTABLE_CHARS {
        let mut line = Line::eq(row(vec![text("det"), sym("Z")]), typed(&det));
        if let Some(f) = &d.factored {
            let s = mdof_algebra::print::Printer::with_main(
                mdof_algebra::print::Style::Text,
                closed::omega(),
            )
            .factorisation(f);
            if s.len() <= PRESENTABLE_CHARS {
                line = line.then(Op::Eq, Math::Factored(Box::new(f.clone())));
            }
        }
        out.push(Block::Display(vec![line]));
    } else {
        out.push(long(&["response.frf.exact"], "det Z"));
    }
    out
}

fn modal_route(problem: &Problem, r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    let asked = r.request.method.modal() || r.damping == DampingModel::Modal;
    if !asked {
        return out;
    }
    out.push(para(vec![crate::block::b("Modal route.")]));
    let p = |x: &str| sub(sym(x), sym("r"));
    if r.damping == DampingModel::General {
        out.push(para(vec![
            t("The damping is not proportional: "),
            m(crate::math::phi_t("C")),
            t(" has off-diagonal terms, so the modal coordinates "),
            m(row(vec![named_vector("p"), op(Op::Eq), sup(named_matrix("Phi"), Math::Int(-1)), named_vector("x")])),
            t(" of the undamped modes stay coupled through the damping, and the real modes do not give a sum of independent modal terms. The modal route takes the complex modes of the state-space form instead (the damped modes above): for each eigenvalue "),
            m(p("s")),
            t(" with displacement part "),
            m(sub(sym("psi"), sym("r"))),
            t(","),
        ]));
        out.push(Block::Display(vec![Line::eq(
            sym("H"),
            row(vec![
                sym("Sigma"),
                frac(
                    row(vec![
                        sub(sym("psi"), sym("r")),
                        sup(
                            sub(sym("psi"), sym("r")),
                            Math::Notation(crate::math::Notation::Transpose),
                        ),
                    ]),
                    row(vec![
                        p("a"),
                        paren(row(vec![sym("j"), sym("omega"), op(Op::Minus), p("s")])),
                    ]),
                ),
            ]),
        )
        .then(
            Op::Gap,
            row(vec![
                p("a"),
                op(Op::Eq),
                sup(
                    sub(sym("psi"), sym("r")),
                    Math::Notation(crate::math::Notation::Transpose),
                ),
                paren(row(vec![
                    Math::Int(2),
                    p("s"),
                    named_matrix("M"),
                    op(Op::Plus),
                    named_matrix("C"),
                ])),
                sub(sym("psi"), sym("r")),
            ]),
        )]));
        out.push(prose("summed over all 2n eigenvalues (each conjugate pair contributes a term and its conjugate); the rigid-body modes that the damping does not touch keep their real terms."));
        if let Some(cm) = &r.complex_modes {
            let header = vec![
                vec![m(sub(sym("s"), sym("r")))],
                vec![m(sub(sym("a"), sym("r")))],
            ];
            let rows: Vec<Vec<Vec<Inline>>> = cm
                .poles
                .iter()
                .zip(&cm.norms)
                .filter(|(s, _)| s.im >= 0.0)
                .map(|(s, n)| vec![vec![m(complex_number(*s))], vec![m(complex_number(*n))]])
                .collect();
            out.extend(table(header, abridged_rows(rows)));
        } else if r.real_modes.is_some() {
            out.push(note(
                NoteCode::NoClosedForm,
                "response.frf.modal",
                "The state-space eigenproblem is defective here (a repeated damped eigenvalue), so the modal sum over complex modes does not apply; the direct route gives the receptances.",
            ));
        }
        return out;
    }
    // the classical modal sum
    out.push(para(vec![
        t("With "),
        m(row(vec![
            named_vector("x"),
            op(Op::Eq),
            named_matrix("Phi"),
            named_vector("p"),
        ])),
        t(" the modal equations are "),
        m(row(vec![
            p("m"),
            sub(sym("p''"), sym("r")),
            op(Op::Plus),
            p("c"),
            sub(sym("p'"), sym("r")),
            op(Op::Plus),
            p("k"),
            p("p"),
            op(Op::Eq),
            sup(
                sub(sym("phi"), sym("r")),
                Math::Notation(crate::math::Notation::Transpose),
            ),
            named_vector("b"),
            sup(sym("e"), row(vec![sym("j"), sym("omega"), sym("t")])),
        ])),
        t(" with "),
        m(row(vec![
            p("m"),
            op(Op::Eq),
            crate::math::phi_t("M").diag_entry(),
        ])),
        t(", "),
        m(row(vec![
            p("c"),
            op(Op::Eq),
            crate::math::phi_t("C").diag_entry(),
        ])),
        t(", "),
        m(row(vec![
            p("k"),
            op(Op::Eq),
            crate::math::phi_t("K").diag_entry(),
        ])),
        t(", so each receptance is a sum of modal terms, "),
        m(row(vec![
            sub(sym("H"), sym("kl")),
            op(Op::Eq),
            sym("Sigma"),
            frac(
                row(vec![
                    sub(sup(sym("phi"), paren(sym("r"))), sym("k")),
                    sub(sup(sym("phi"), paren(sym("r"))), sym("l")),
                ]),
                row(vec![
                    p("k"),
                    op(Op::Minus),
                    sup(sym("omega"), Math::Int(2)),
                    p("m"),
                    op(Op::Plus),
                    sym("j"),
                    sym("omega"),
                    p("c"),
                ]),
            ),
            op(Op::Eq),
            sym("Sigma"),
            frac(
                row(vec![
                    sub(sup(sym("phi"), paren(sym("r"))), sym("k")),
                    sub(sup(sym("phi"), paren(sym("r"))), sym("l")),
                ]),
                row(vec![
                    p("m"),
                    paren(row(vec![
                        sup(p("omega"), Math::Int(2)),
                        op(Op::Minus),
                        sup(sym("omega"), Math::Int(2)),
                        op(Op::Plus),
                        Math::Int(2),
                        sym("j"),
                        p("zeta"),
                        p("omega"),
                        sym("omega"),
                    ])),
                ]),
            ),
        ])),
        t("."),
    ]));
    match (&r.modal, &r.modal_shapes) {
        (Some(md), Some((_, at_values))) => {
            let lines = vec![
                Line::eq(
                    crate::math::phi_t("M"),
                    crate::math::diag(md.mass.iter().map(exact).collect()),
                ),
                Line::eq(
                    crate::math::phi_t("C"),
                    crate::math::diag(md.damping.iter().map(exact).collect()),
                ),
                Line::eq(
                    crate::math::phi_t("K"),
                    crate::math::diag(md.stiffness.iter().map(exact).collect()),
                ),
            ];
            let fits = md
                .mass
                .iter()
                .chain(&md.damping)
                .chain(&md.stiffness)
                .all(presentable);
            if fits {
                if *at_values {
                    out.push(prose("With the exact modes at the parameter values:"));
                }
                out.push(Block::Display(lines));
            }
            let mut terms = Vec::new();
            let mut too_long = false;
            for (k, f) in r.frf.iter().enumerate() {
                let (oi, i) = (k / r.request.inputs.len(), k % r.request.inputs.len());
                let form = &md.frf[oi][i];
                let s = form.text();
                if s.len() > PRESENTABLE_CHARS {
                    too_long = true;
                    continue;
                }
                let mut line = Line::eq(frf_name(problem, r, f.output, f.input), typed(&s));
                if *at_values {
                    line = line.then(Op::Gap, text("(at the values)"));
                }
                terms.push(line);
            }
            if !terms.is_empty() {
                out.push(prose(
                    "Mode by mode (one term per mode that the pair sees):",
                ));
                out.push(Block::Display(super::abridged_lines(terms)));
            }
            if too_long {
                out.push(long(&["response.frf.exact"], "some modal sums"));
            }
            match r.modal_verified {
                Some(true) => out.push(prose("The modal sum is the direct closed form exactly (checked by cross-multiplying)." )),
                Some(false) => out.push(prose("The modal sum differs from the direct closed form: the modes are not exact here.")),
                None => {}
            }
        }
        _ => {
            match r.modal_gap {
                Some(ExactGap::TooLarge) => {}
                Some(ExactGap::NoModes) => out.push(note(
                    NoteCode::NoClosedForm,
                    if r.frf.iter().any(|f| f.exact.is_none()) {
                        "response.frf.exact"
                    } else {
                        "response.modal.mass_exact"
                    },
                    "Not every mode has a closed form, so the modal terms are given in numbers.",
                )),
                _ => {}
            }
            if let Some(rm) = &r.real_modes {
                let header = vec![
                    vec![t("Mode")],
                    vec![m(p("m"))],
                    vec![m(p("c"))],
                    vec![m(p("k"))],
                    vec![m(p("zeta"))],
                ];
                let rows: Vec<Vec<Vec<Inline>>> = (0..rm.mass.len())
                    .map(|k| {
                        vec![
                            vec![t((k + 1).to_string())],
                            vec![m(number(rm.mass[k]))],
                            vec![m(number(rm.damping[k]))],
                            vec![m(number(rm.stiffness[k]))],
                            r.ratios
                                .get(k)
                                .copied()
                                .flatten()
                                .map_or(vec![t("—")], |z| vec![m(number(z))]),
                        ]
                    })
                    .collect();
                out.extend(table(header, abridged_rows(rows)));
            }
        }
    }
    out
}

trait DiagEntry {
    fn diag_entry(self) -> Math;
}

impl DiagEntry for Math {
    /// `(Phi^T M Phi)_rr`.
    fn diag_entry(self) -> Math {
        sub(paren(self), sym("rr"))
    }
}

pub(super) fn numbers(problem: &Problem, r: &Response, cx: &Context) -> Vec<Block> {
    let mut out = Vec::new();
    if r.omegas.is_empty() || r.frf.iter().all(|f| f.values().is_none()) {
        if r.request.origin == Origin::Section || r.request.forcing.is_some() {
            out.push(note(
                NoteCode::NoValues,
                "response.frf.direct",
                "Some parameters have no value, so the response is not given in numbers.",
            ));
        }
        return out;
    }
    let (hz, unit) = omega_unit(r);
    let n = r.omegas.len();
    let lo = in_unit(r, r.omegas[0]);
    let hi = in_unit(r, r.omegas[n - 1]);
    let mut items = vec![];
    match (&r.request.frequencies.values, r.spacing) {
        (Frequencies::Default, Some(_)) => items.push(t(format!(
            "In numbers, at {n} frequencies from {} to {} {unit} (a quarter of the lowest natural frequency to twice the highest, spaced evenly on a log scale)",
            crate::number::sig(lo, 4),
            crate::number::sig(hi, 4)
        ))),
        (_, Some(s)) => items.push(t(format!(
            "In numbers, at {n} frequencies from {} to {} {unit} ({} spacing)",
            crate::number::sig(lo, 4),
            crate::number::sig(hi, 4),
            s.name()
        ))),
        (_, None) => items.push(t("In numbers")),
    }
    let routes = match (
        r.frf.iter().any(|f| f.direct.is_some()),
        r.frf.iter().any(|f| f.modal.is_some()),
    ) {
        (true, true) => ", by both routes",
        (true, false) => ", by the direct route",
        (false, true) => ", by the modal route",
        _ => "",
    };
    items.push(t(routes));
    items.push(t("."));
    if let Some(g) = r.agreement {
        items.push(t(" Check: the two routes agree to a relative difference "));
        items.push(m(bound(g)));
        items.push(t("."));
    }
    if let Some(c) = r.exact_check {
        items.push(t(" The closed forms agree with the numbers to "));
        items.push(m(bound(c)));
        items.push(t("."));
    }
    out.push(para(items));
    if r.singular {
        out.push(note(
            NoteCode::AtResonance,
            "response.frf.direct",
            "At some frequency the undamped system is exactly at resonance: the receptance is unbounded there and given as null.",
        ));
    }
    // a table for a short list of frequencies
    if r.spacing.is_none() && n <= 12 {
        let header = vec![
            vec![t("FRF")],
            vec![m(sym("omega")), t(format!(" ({unit})"))],
            vec![m(sym("H"))],
            vec![m(Math::Fenced(Fence::Bar, Box::new(sym("H"))))],
            vec![t("phase (deg)")],
        ];
        let mut rows = Vec::new();
        for f in &r.frf {
            let Some(v) = f.values() else { continue };
            for (k, h) in v.iter().enumerate() {
                let w = in_unit(r, r.omegas[k]);
                rows.push(match h {
                    Some(h) => vec![
                        vec![m(frf_name(problem, r, f.output, f.input))],
                        vec![m(number(w))],
                        vec![m(complex_number(*h))],
                        vec![m(number(h.norm()))],
                        vec![m(number(phase_deg(*h)))],
                    ],
                    None => vec![
                        vec![m(frf_name(problem, r, f.output, f.input))],
                        vec![m(number(w))],
                        vec![t("unbounded")],
                        vec![t("—")],
                        vec![t("—")],
                    ],
                });
            }
        }
        out.extend(table(header, abridged_rows(rows)));
    }
    // the plots
    if r.spacing.is_some() && n >= 3 {
        let x: Vec<f64> = r.omegas.iter().map(|w| in_unit(r, *w)).collect();
        let marks: Vec<(f64, Label)> = r
            .natural
            .iter()
            .enumerate()
            .filter(|(_, w)| **w > 0.0)
            .map(|(i, w)| {
                (
                    in_unit(r, *w),
                    Label::symbol(format!("{}{}", if hz { "f" } else { "omega" }, i + 1)),
                )
            })
            .collect();
        for (i, input) in r.request.inputs.iter().enumerate() {
            let series: Vec<BodeSeries> = r
                .frf
                .iter()
                .filter(|f| f.input == i)
                .filter_map(|f| {
                    let v = f.values()?;
                    Some(BodeSeries {
                        label: Label::symbol(name(problem, f.output)),
                        points: v
                            .iter()
                            .map(|h| h.map(|h| (h.norm(), phase_deg(h))))
                            .collect(),
                    })
                })
                .collect();
            if series.is_empty() {
                continue;
            }
            let base = input.is_base();
            let x_label = if hz {
                "frequency (Hz)"
            } else {
                "$omega$ (rad/s)"
            };
            let chart = Bode {
                x: &x,
                series,
                marks: marks.clone(),
                log_x: r.spacing == Some(mdof_input::response::Spacing::Log),
                x_label,
                magnitude_label: if base {
                    "|X/H| (dB)"
                } else {
                    "|H| (dB re 1 SI unit)"
                },
            };
            out.push(Block::Figure(Figure {
                name: format!("{}-bode-{}", cx.figure_prefix, input.name),
                caption: format!(
                    "Bode plot: the {} of each output to {} {} (magnitude in dB, phase in degrees); the dashed lines are the natural frequencies.",
                    if base { "transmissibility" } else { "receptance" },
                    if base { "the base motion" } else { "a unit force at" },
                    input.name
                ),
                svg: chart.svg(),
                tikz: chart.tikz(),
            }));
            if r.request.nyquist {
                if let InputKind::Force(c) = input.kind {
                    if let Some(v) = r
                        .frf
                        .iter()
                        .find(|f| f.input == i && f.output == c)
                        .and_then(Frf::values)
                    {
                        let pts: Vec<(f64, f64)> =
                            v.iter().flatten().map(|h| (h.re, h.im)).collect();
                        let chart = Nyquist {
                            points: &pts,
                            label: Label::text("driving-point receptance at ")
                                .then_symbol(input.name.clone()),
                        };
                        out.push(Block::Figure(Figure {
                            name: format!("{}-nyquist-{}", cx.figure_prefix, input.name),
                            caption: format!("Nyquist plot of the driving-point receptance at {}: Im H against Re H over the sweep.", input.name),
                            svg: chart.svg(),
                            tikz: chart.tikz(),
                        }));
                    }
                }
            }
        }
    }
    out
}

pub(super) fn peaks(problem: &Problem, r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    if r.omegas.len() < 3 || r.spacing.is_none() {
        return out;
    }
    if r.damping == DampingModel::None {
        out.push(note(
            NoteCode::Undamped,
            "response.peaks",
            "The system is undamped: each receptance is unbounded at a natural frequency, so the resonances have no finite peak and no bandwidth.",
        ));
        return out;
    }
    if r.peaks.is_empty() {
        out.push(prose(
            "No receptance has a peak inside the frequencies of the sweep.",
        ));
        return out;
    }
    let (_, unit) = omega_unit(r);
    out.push(para(vec![
        t("Resonance peaks (refined between the sweep's points), with the half-power points where "),
        m(row(vec![
            Math::Fenced(Fence::Bar, Box::new(sym("H"))),
            op(Op::Eq),
            frac(sub(Math::Fenced(Fence::Bar, Box::new(sym("H"))), text("max")), Math::Root(Box::new(Math::Int(2)))),
        ])),
        t(" and the damping ratio they imply, "),
        m(row(vec![
            sym("zeta"),
            op(Op::Approx),
            frac(
                row(vec![sub(sym("omega"), sym("b")), op(Op::Minus), sub(sym("omega"), sym("a"))]),
                row(vec![Math::Int(2), sub(sym("omega"), text("peak"))]),
            ),
        ])),
        t(", against the mode's own:"),
    ]));
    let header = vec![
        vec![t("FRF")],
        vec![m(sub(sym("omega"), text("peak"))), t(format!(" ({unit})"))],
        vec![m(sub(
            Math::Fenced(Fence::Bar, Box::new(sym("H"))),
            text("max"),
        ))],
        vec![
            m(sub(sym("omega"), sym("a"))),
            t(", "),
            m(sub(sym("omega"), sym("b"))),
        ],
        vec![m(sym("zeta")), t(" estimate")],
        vec![t("mode, "), m(sym("zeta"))],
    ];
    let rows = r
        .peaks
        .iter()
        .map(|p| {
            let band: Vec<Inline> = match (p.peak.lower, p.peak.upper) {
                (Some(l), Some(u)) => {
                    vec![m(number(in_unit(r, l))), t(", "), m(number(in_unit(r, u)))]
                }
                _ => vec![t("—")],
            };
            let est: Vec<Inline> = p
                .peak
                .damping_ratio()
                .map_or(vec![t("—")], |z| vec![m(number(z))]);
            let mode: Vec<Inline> = match (p.mode, p.mode_ratio) {
                (Some(k), Some(z)) => vec![t(format!("{k}, ")), m(number(z))],
                (Some(k), None) => vec![t(k.to_string())],
                _ => vec![t("—")],
            };
            vec![
                vec![m(frf_name(problem, r, p.output, p.input))],
                vec![m(number(in_unit(r, p.peak.omega)))],
                vec![m(number(p.peak.magnitude))],
                band,
                est,
                mode,
            ]
        })
        .collect();
    out.extend(table(header, abridged_rows(rows)));
    if r.peaks.iter().any(|p| p.peak.bandwidth().is_none()) {
        out.push(prose("A dash: the curve does not fall to the half-power level before the next peak or the end of the sweep (the modes are too close or too heavily damped for the half-power method)."));
    }
    out
}

fn antiresonances(problem: &Problem, r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    if r.antiresonances.is_empty() {
        return out;
    }
    let undamped = r.damping == DampingModel::None;
    let (_, unit) = omega_unit(r);
    out.push(prose(if undamped {
        "Anti-resonances of the driving-point receptances: where the cofactor of Z vanishes the receptance is zero — the natural frequencies of the system with that coordinate held fixed:"
    } else {
        "Anti-resonances of the driving-point receptances: the minima of |H_kk| in the sweep:"
    }));
    let mut lines = Vec::new();
    for x in &r.antiresonances {
        let lhs = row(vec![
            sub(sym("omega"), text("a")),
            paren(sym(name(problem, x.coordinate))),
        ]);
        let mut line = Line::just(lhs);
        if let Some(e) = x.exact.as_ref().filter(|e| presentable(e)) {
            line = line.then(Op::Eq, super::frequencies::omega_exact(e));
        }
        if let Some(w) = x.omega {
            let rel = if line.chain.is_empty() {
                Op::Eq
            } else {
                Op::Approx
            };
            let mut q = vec![number(in_unit(r, w)), Math::Unit(unit.into())];
            if let Some(mag) = x.magnitude.filter(|v| *v > 0.0) {
                q.push(op(Op::Sep));
                q.push(Math::Fenced(Fence::Bar, Box::new(sym("H"))));
                q.push(op(Op::Eq));
                q.push(number(mag));
            }
            if !x.in_range && !r.omegas.is_empty() {
                q.push(op(Op::Gap));
                q.push(text(if r.spacing.is_some() {
                    "(outside the sweep)"
                } else {
                    "(not among the frequencies)"
                }));
            }
            line = line.then(rel, row(q));
        }
        if !line.chain.is_empty() {
            lines.push(line);
        }
    }
    if lines.is_empty() {
        out.clear();
    } else {
        out.push(Block::Display(super::abridged_lines(lines)));
    }
    out
}

fn amplitudes(problem: &Problem, r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    if r.amplitudes.is_empty() {
        return out;
    }
    let req = &r.request;
    if req.origin == Origin::Section {
        let mut items = vec![t("For the amplitudes ")];
        for (k, (i, f)) in req.load.iter().enumerate() {
            if k > 0 {
                items.push(t(", "));
            }
            items.push(m(row(vec![
                sub(sym("F"), input_name(r, *i)),
                op(Op::Eq),
                complex_math(f),
            ])));
        }
        items.push(t(" the steady-state amplitudes are "));
        items.push(m(row(vec![
            named_vector("X"),
            op(Op::Eq),
            sym("H"),
            named_vector("F"),
        ])));
        items.push(t(":"));
        out.push(para(items));
    } else {
        out.push(para(vec![
            t("The steady-state amplitudes, "),
            m(row(vec![
                named_vector("X"),
                op(Op::Eq),
                sup(row(vec![sym("Z"), paren(sym("Omega"))]), Math::Int(-1)),
                named_vector("F"),
            ])),
            t(":"),
        ]));
    }
    let mut lines = Vec::new();
    let mut too_long = false;
    for x in &r.amplitudes {
        let form = [x.exact.as_ref(), x.exact_value.as_ref()]
            .into_iter()
            .flatten()
            .find(|e| e.chars() <= PRESENTABLE_CHARS);
        if x.exact.is_some() && form.is_none() {
            too_long = true;
        }
        let lhs = sub(sym("X"), sym(name(problem, x.output)));
        let mut line = Line::just(lhs.clone());
        if let Some(f) = form {
            line = line.then(Op::Eq, typed(&f.text()));
        }
        // one frequency: the value
        if let Some(v) = x.values.as_ref().filter(|v| v.len() == 1) {
            match v[0] {
                Some(h) => {
                    line = line.then(
                        if form.is_some() { Op::Approx } else { Op::Eq },
                        complex_number(h),
                    )
                }
                None => line = line.then(Op::Eq, text("unbounded (resonance)")),
            }
        }
        if !line.chain.is_empty() {
            lines.push(line);
        }
    }
    if !lines.is_empty() {
        out.push(Block::Display(super::abridged_lines(lines)));
    }
    if too_long {
        out.push(long(&["response.amplitudes.exact"], "some amplitudes"));
    }
    // a sweep: the largest amplitude of each output
    if r.spacing.is_some() && r.omegas.len() >= 3 {
        let (_, unit) = omega_unit(r);
        let header = vec![
            vec![t("Output")],
            vec![m(sub(
                Math::Fenced(Fence::Bar, Box::new(sym("X"))),
                text("max"),
            ))],
            vec![m(sym("omega")), t(format!(" ({unit})"))],
        ];
        let rows: Vec<Vec<Vec<Inline>>> = r
            .amplitudes
            .iter()
            .filter_map(|x| {
                let v = x.values.as_ref()?;
                let (k, h) = v
                    .iter()
                    .enumerate()
                    .filter_map(|(k, h)| h.map(|h| (k, h.norm())))
                    .max_by(|a, b| a.1.total_cmp(&b.1))?;
                Some(vec![
                    vec![m(sym(name(problem, x.output)))],
                    vec![m(number(h))],
                    vec![m(number(in_unit(r, r.omegas[k])))],
                ])
            })
            .collect();
        if let Some(tb) = table(header, abridged_rows(rows)) {
            out.push(prose(
                "The largest amplitude of each output over the sweep:",
            ));
            out.push(tb);
        }
    }
    if r.omegas.is_empty() && req.load.iter().any(|(_, f)| !f.is_number()) {
        out.push(note(
            NoteCode::NoValues,
            "response.amplitudes.values",
            "Some amplitudes or parameters have no value, so the amplitudes are not given in numbers.",
        ));
    }
    out
}

fn time_response(problem: &Problem, r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    if r.time.is_empty() {
        return out;
    }
    let sine = r.request.origin == Origin::Forces;
    let w = if sine { "Omega" } else { "omega" };
    let wt = || row(vec![sym(w), sym("t")]);
    let abs_x = || Math::Fenced(Fence::Bar, Box::new(sym("X")));
    let formula = if sine {
        row(vec![
            sym("x"),
            paren(sym("t")),
            op(Op::Eq),
            text("Im"),
            paren(row(vec![
                sym("X"),
                sup(sym("e"), row(vec![sym("j"), sym(w), sym("t")])),
            ])),
            op(Op::Eq),
            text("Re"),
            paren(sym("X")),
            text("sin"),
            paren(wt()),
            op(Op::Plus),
            text("Im"),
            paren(sym("X")),
            text("cos"),
            paren(wt()),
            op(Op::Eq),
            abs_x(),
            text("sin"),
            paren(row(vec![sym(w), sym("t"), op(Op::Plus), sym("phi")])),
        ])
    } else {
        row(vec![
            sym("x"),
            paren(sym("t")),
            op(Op::Eq),
            text("Re"),
            paren(row(vec![
                sym("X"),
                sup(sym("e"), row(vec![sym("j"), sym(w), sym("t")])),
            ])),
            op(Op::Eq),
            text("Re"),
            paren(sym("X")),
            text("cos"),
            paren(wt()),
            op(Op::Minus),
            text("Im"),
            paren(sym("X")),
            text("sin"),
            paren(wt()),
            op(Op::Eq),
            abs_x(),
            text("cos"),
            paren(row(vec![sym(w), sym("t"), op(Op::Plus), sym("phi")])),
        ])
    };
    out.push(para(vec![
        t("In time, "),
        m(formula),
        t(", with the phase "),
        m(row(vec![sym("phi"), op(Op::Eq), text("arg "), sym("X")])),
        t(" in radians:"),
    ]));
    let mut lines = Vec::new();
    for x in &r.time {
        let lhs = row(vec![sym(name(problem, x.output)), paren(sym("t"))]);
        let mut line = Line::just(lhs);
        if let Some(e) = x.exact.as_ref().filter(|e| presentable(e)) {
            line = line.then(Op::Eq, exact(e));
        }
        if let (Some(amp), Some(ph)) = (x.amplitude, x.phase) {
            let f = if sine { "sin" } else { "cos" };
            let rel = if line.chain.is_empty() {
                Op::Eq
            } else {
                Op::Approx
            };
            line = line.then(
                rel,
                row(vec![
                    number(amp),
                    text(f),
                    paren(row(vec![
                        short(r.omegas.first().copied().unwrap_or(0.0)),
                        sym("t"),
                        op(if ph < 0.0 { Op::Minus } else { Op::Plus }),
                        number(ph.abs()),
                    ])),
                ]),
            );
        }
        if !line.chain.is_empty() {
            lines.push(line);
        }
    }
    if !lines.is_empty() {
        out.push(Block::Display(super::abridged_lines(lines)));
    }
    // undamped and in phase: the signed amplitudes a lecturer writes
    let signed: Vec<(usize, f64)> = r
        .time
        .iter()
        .filter_map(|x| x.phasor.filter(|p| p.im == 0.0).map(|p| (x.output, p.re)))
        .collect();
    if sine && signed.len() == r.time.len() && !signed.is_empty() {
        let mut items = vec![t(
            "The motion is in phase with the force or in anti-phase (no damping): ",
        )];
        for (k, (o, v)) in signed.iter().enumerate() {
            if k > 0 {
                items.push(t(", "));
            }
            items.push(m(row(vec![
                sub(sym("X"), sym(name(problem, *o))),
                op(Op::Eq),
                number(*v),
            ])));
        }
        items.push(t(
            " (SI units; a negative amplitude moves against the force).",
        ));
        out.push(para(items));
    }
    out
}

fn participation(r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    for p in &r.participation {
        let h = input_name(r, p.input);
        out.push(para(vec![
            t("Participation of the modes in the base motion "),
            m(h.clone()),
            t(": the influence vector "),
            m(row(vec![
                sym("iota"),
                op(Op::Eq),
                sup(named_matrix("K"), Math::Int(-1)),
                sub(named_vector("b"), h.clone()),
            ])),
            t(" is the static motion for a unit base displacement, "),
            m(row(vec![
                sub(sym("Gamma"), sym("r")),
                op(Op::Eq),
                frac(
                    row(vec![
                        sup(
                            sub(sym("phi"), sym("r")),
                            Math::Notation(crate::math::Notation::Transpose),
                        ),
                        named_matrix("M"),
                        sym("iota"),
                    ]),
                    sub(sym("m"), sym("r")),
                ),
            ])),
            t(" and the effective modal mass "),
            m(row(vec![
                sub(sym("m"), text("eff,r")),
                op(Op::Eq),
                frac(
                    sup(
                        paren(row(vec![
                            sup(
                                sub(sym("phi"), sym("r")),
                                Math::Notation(crate::math::Notation::Transpose),
                            ),
                            named_matrix("M"),
                            sym("iota"),
                        ])),
                        Math::Int(2),
                    ),
                    sub(sym("m"), sym("r")),
                ),
            ])),
            t(":"),
        ]));
        if let Some(iota) = p
            .influence_exact
            .as_ref()
            .filter(|v| v.iter().all(presentable))
        {
            out.push(Block::Display(vec![Line::eq(
                sym("iota"),
                crate::math::tuple(iota),
            )]));
        } else if let Some(iota) = &p.influence {
            out.push(Block::Display(vec![Line::eq(
                sym("iota"),
                crate::math::number_tuple(iota),
            )]));
        }
        if let (Some(g), Some(me)) = (&p.factors, &p.effective_masses) {
            let header = vec![
                vec![t("Mode")],
                vec![m(sub(sym("Gamma"), sym("r")))],
                vec![m(sub(sym("m"), text("eff,r")))],
                vec![t("share")],
            ];
            let total = p.total.unwrap_or(0.0);
            let rows = g
                .iter()
                .zip(me)
                .enumerate()
                .map(|(k, (g, e))| {
                    vec![
                        vec![t((k + 1).to_string())],
                        vec![m(number(*g))],
                        vec![m(number(*e))],
                        if total > 0.0 {
                            vec![t(format!("{} %", crate::number::sig(100.0 * e / total, 3)))]
                        } else {
                            vec![t("—")]
                        },
                    ]
                })
                .collect();
            out.extend(table(header, abridged_rows(rows)));
            if let Some(tot) = p.total {
                let sum: f64 = me.iter().sum();
                out.push(para(vec![
                    t("Check: the effective masses sum to "),
                    m(number(sum)),
                    t(", which is "),
                    m(row(vec![
                        sup(
                            sym("iota"),
                            Math::Notation(crate::math::Notation::Transpose),
                        ),
                        named_matrix("M"),
                        sym("iota"),
                        op(Op::Eq),
                        number(tot),
                    ])),
                    t(" (to a relative difference "),
                    m(bound(
                        ((sum - tot) / tot.abs().max(f64::MIN_POSITIVE)).abs(),
                    )),
                    t(")."),
                ]));
            }
        } else {
            out.push(note(
                NoteCode::NoValues,
                "response.base_excitation.participation_factors",
                "Some parameters have no value, so the participation factors are not given in numbers.",
            ));
        }
    }
    out
}
