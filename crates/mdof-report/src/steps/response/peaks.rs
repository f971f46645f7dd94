//! The resonance peaks of a sweep, with their half-power points and the damping ratio
//! they imply against the mode's own.

use super::{frf_name, in_unit, omega_unit};
use crate::block::{m, note, para, prose, t, table, Block, Inline};
use crate::math::{frac, number, op, row, sub, sym, text, Fence, Math, Op};
use crate::note::NoteCode;
use crate::steps::abridged_rows;
use mdof_input::schema::Problem;
use mdof_model::response::{DampingModel, Response};

pub(crate) fn blocks(problem: &Problem, r: &Response) -> Vec<Block> {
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
    let (hz, unit) = omega_unit(r);
    // a frequency in Hz is f, in rad/s omega: a header never reads "omega (Hz)"
    let w = if hz { "f" } else { "omega" };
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
                row(vec![sub(sym(w), sym("b")), op(Op::Minus), sub(sym(w), sym("a"))]),
                row(vec![Math::Int(2), sub(sym(w), text("peak"))]),
            ),
        ])),
        t(", against the mode's own:"),
    ]));
    let header = vec![
        vec![t("FRF")],
        vec![m(sub(sym(w), text("peak"))), t(format!(" ({unit})"))],
        vec![m(sub(
            Math::Fenced(Fence::Bar, Box::new(sym("H"))),
            text("max"),
        ))],
        vec![
            m(sub(sym(w), sym("a"))),
            t(", "),
            m(sub(sym(w), sym("b"))),
            t(format!(" ({unit})")),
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
