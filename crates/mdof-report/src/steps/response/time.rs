//! The steady state in time at a single forcing frequency: x(t) from the phasor X, exactly
//! and as amplitude and phase, and the signed amplitudes when undamped.

use super::name;
use crate::block::{m, para, t, Block, Line};
use crate::math::{exact, number, op, paren, row, short, sub, sup, sym, text, Fence, Math, Op};
use crate::steps::{abridged_lines, presentable};
use mdof_input::schema::Problem;
use mdof_model::response::{Origin, Response};

pub(super) fn blocks(problem: &Problem, r: &Response) -> Vec<Block> {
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
        t(" in degrees:"),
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
                        crate::math::degrees(ph.abs().to_degrees()),
                    ])),
                ]),
            );
        }
        if !line.chain.is_empty() {
            lines.push(line);
        }
    }
    if !lines.is_empty() {
        out.push(Block::Display(abridged_lines(lines)));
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
