//! The forced response: the harmonic excitation, the receptances by the direct route
//! (Z(omega), det Z, each H_kl = cofactor / det Z) and by the modal route (the modal matrix,
//! Phi^T M Phi, Phi^T C Phi, Phi^T K Phi, the modal equations and each modal term; the
//! complex modes for non-proportional damping), the numbers at every frequency with their
//! checks, the Bode (and Nyquist) plots, the peaks with their half-power bandwidths, the
//! anti-resonances, the steady-state amplitudes, the time response and, for a base
//! motion, the participation of the modes.
//!
//! One file per part: `excitation`, `direct` (the direct route), `modal` (the modal route),
//! `numbers` (with the plots), `peaks`, `antiresonances`, `amplitudes`, `time` (the time
//! response), `participation` and `json` (the step's part of the JSON); this module owns
//! the step's blocks in order and the formulas the parts share.

mod amplitudes;
mod antiresonances;
mod direct;
mod excitation;
pub(crate) mod json;
mod modal;
pub(crate) mod numbers;
mod participation;
pub(crate) mod peaks;
mod time;

pub(crate) use self::json::{json, point, response_json, Fragment, PointJson};

use crate::block::{remark, Block};
use crate::math::{number, op, paren, row, sub, sym, text, Math, Op};
use crate::note::NoteCode;
use crate::steps::{Context, PRESENTABLE_CHARS};
use faer::c64;
use mdof_algebra::complex::Complex;
use mdof_analysis::Lumped;
use mdof_input::schema::Problem;
use mdof_model::response::closed::{self, ClosedForm};
use mdof_model::response::{Frf, Response};

/// The step's blocks: the heading, then each part in order.
pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(r) = &a.response else {
        return Vec::new();
    };
    let mut out = vec![Block::Heading(cx.sub(), "Forced response".into())];
    out.extend(excitation::blocks(a, r));
    let p = &a.problem;
    out.extend(direct::blocks(p, r));
    out.extend(modal::blocks(p, r));
    out.extend(numbers::blocks(p, r, cx));
    out.extend(peaks::blocks(p, r));
    out.extend(antiresonances::blocks(p, r));
    out.extend(amplitudes::blocks(p, r));
    out.extend(time::blocks(p, r));
    out.extend(participation::blocks(r));
    out
}

/// A coordinate's name.
fn name(problem: &Problem, c: usize) -> String {
    problem.coordinates[c].name.clone()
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
    [f.h.symbolic.as_ref(), f.h.at_values.as_ref()]
        .into_iter()
        .flatten()
        .find(|e| e.chars() <= PRESENTABLE_CHARS)
}

fn long(paths: &[&str], what: &str) -> Block {
    remark(
        NoteCode::LongForm,
        paths,
        format!(
            "The closed form of {what} is too long to print here; it is given in full in {}.",
            crate::steps::IN_FULL
        ),
    )
}
