//! The response in numbers: the frequencies, the routes' agreement and the closed forms'
//! check, a table for a short list of frequencies, the Bode (and Nyquist) plots of a sweep.

use super::{complex_number, frf_name, in_unit, name, omega_unit, phase_deg};
use crate::block::{m, note, para, t, table, Block, Figure};
use crate::figures::scene::Label;
use crate::figures::{Bode, BodeSeries, Nyquist};
use crate::math::{bound, number, sym, Fence, Math};
use crate::note::NoteCode;
use crate::steps::{abridged_rows, Context};
use mdof_input::response::{Frequencies, InputKind};
use mdof_input::schema::Problem;
use mdof_model::response::{Frf, Origin, Response};

pub(crate) fn blocks(problem: &Problem, r: &Response, cx: &Context) -> Vec<Block> {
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
    let (_, unit) = omega_unit(r);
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
        r.frf.iter().any(|f| f.direct().is_some()),
        r.frf.iter().any(|f| f.modal().is_some()),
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
    if r.spacing.is_none() && n <= 12 {
        out.extend(values_table(problem, r));
    }
    if r.spacing.is_some() && n >= 3 {
        out.extend(plots(problem, r, cx));
    }
    out
}

/// A table of H at each of a short list of frequencies.
fn values_table(problem: &Problem, r: &Response) -> Option<Block> {
    let (hz, unit) = omega_unit(r);
    let header = vec![
        vec![t("FRF")],
        vec![
            m(sym(if hz { "f" } else { "omega" })),
            t(format!(" ({unit})")),
        ],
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
    table(header, abridged_rows(rows))
}

/// The plots of a sweep: a Bode plot per input, and the Nyquist plot of each driving
/// point when asked.
fn plots(problem: &Problem, r: &Response, cx: &Context) -> Vec<Block> {
    let mut out = Vec::new();
    let hz = omega_unit(r).0;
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
    for i in 0..r.request.inputs.len() {
        out.extend(bode(problem, r, cx, i, &x, &marks));
        if r.request.nyquist {
            out.extend(nyquist(r, cx, i));
        }
    }
    out
}

/// The Bode plot of every output to input `i`.
fn bode(
    problem: &Problem,
    r: &Response,
    cx: &Context,
    i: usize,
    x: &[f64],
    marks: &[(f64, Label)],
) -> Option<Block> {
    let hz = omega_unit(r).0;
    let input = &r.request.inputs[i];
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
        return None;
    }
    let base = input.is_base();
    let x_label = if hz {
        "frequency (Hz)"
    } else {
        "$omega$ (rad/s)"
    };
    let chart = Bode {
        x,
        series,
        marks: marks.to_vec(),
        log_x: r.spacing == Some(mdof_input::response::Spacing::Log),
        x_label,
        magnitude_label: if base {
            "|X/H| (dB)"
        } else {
            "|H| (dB re 1 SI unit)"
        },
    };
    Some(Block::Figure(Figure {
        name: format!("{}-bode-{}", cx.figure_prefix, input.name),
        caption: format!(
            "Bode plot: the {} of each output to {} {} (magnitude in dB, phase in degrees); the dashed lines are the natural frequencies.",
            if base { "transmissibility" } else { "receptance" },
            if base { "the base motion" } else { "a unit force at" },
            input.name
        ),
        scene: chart.scene(),
    }))
}

/// The Nyquist plot of the driving-point receptance at force input `i`.
fn nyquist(r: &Response, cx: &Context, i: usize) -> Option<Block> {
    let input = &r.request.inputs[i];
    let InputKind::Force(c) = input.kind else {
        return None;
    };
    let v = r
        .frf
        .iter()
        .find(|f| f.input == i && f.output == c)
        .and_then(Frf::values)?;
    let pts: Vec<(f64, f64)> = v.iter().flatten().map(|h| (h.re, h.im)).collect();
    let chart = Nyquist {
        points: &pts,
        label: Label::text("driving-point receptance at ").then_symbol(input.name.clone()),
    };
    Some(Block::Figure(Figure {
        name: format!("{}-nyquist-{}", cx.figure_prefix, input.name),
        caption: format!(
            "Nyquist plot of the driving-point receptance at {}: Im H against Re H over the sweep.",
            input.name
        ),
        scene: chart.scene(),
    }))
}
