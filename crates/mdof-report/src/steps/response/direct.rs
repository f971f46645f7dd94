//! The direct route: Z(omega) and det Z in closed form, and each receptance by Cramer's
//! rule, a cofactor of Z over det Z.

use super::{complex_math, frf_name, long, shown, typed};
use crate::block::{m, note, para, t, Block, Line};
use crate::math::{frac, op, paren, row, sub, sup, sym, text, Fence, Math, Op};
use crate::note::NoteCode;
use crate::steps::{abridged_lines, PRESENTABLE_CHARS};
use mdof_input::schema::Problem;
use mdof_model::response::closed::{self, Direct};
use mdof_model::response::{DampingModel, ExactGap, Response};

pub(super) fn blocks(problem: &Problem, r: &Response) -> Vec<Block> {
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
            too_long |= f.h.symbolic.is_some();
            continue;
        };
        let at_values = f.h.symbolic.as_ref() != Some(e);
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
        out.push(Block::Display(abridged_lines(lines)));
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
