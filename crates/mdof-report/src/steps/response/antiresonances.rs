//! The anti-resonances of the driving-point receptances: exactly (the roots of a cofactor
//! of Z, undamped) or as the minima of the sweep.

use super::{in_unit, name, omega_unit};
use crate::block::{prose, Block, Line};
use crate::math::{number, op, paren, row, sub, sym, text, Fence, Math, Op};
use crate::steps::{abridged_lines, presentable};
use mdof_input::schema::Problem;
use mdof_model::response::{DampingModel, Response};

pub(super) fn blocks(problem: &Problem, r: &Response) -> Vec<Block> {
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
            line = line.then(Op::Eq, crate::steps::frequencies::omega_exact(e));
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
        out.push(Block::Display(abridged_lines(lines)));
    }
    out
}
