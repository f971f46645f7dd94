//! The steady-state amplitudes X = H F for the given force amplitudes: exactly, at a
//! single frequency in numbers, and the largest of each output over a sweep.

use super::{complex_math, complex_number, in_unit, input_name, long, name, omega_unit, typed};
use crate::block::{m, note, para, prose, t, table, Block, Inline, Line};
use crate::math::{named_vector, number, op, paren, row, sub, sup, sym, text, Fence, Math, Op};
use crate::note::NoteCode;
use crate::steps::{abridged_lines, abridged_rows, PRESENTABLE_CHARS};
use mdof_input::schema::Problem;
use mdof_model::response::{Origin, Response};

pub(super) fn blocks(problem: &Problem, r: &Response) -> Vec<Block> {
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
            // a harmonic force's amplitude is a function of its own frequency, Omega
            let written = match req.origin {
                Origin::Section => f.text(),
                _ => renamed(&f.text(), "omega", "Omega"),
            };
            line = line.then(Op::Eq, typed(&written));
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
        out.push(Block::Display(abridged_lines(lines)));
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

/// `text` with every whole name `from` written `to` (`omega^2` to `Omega^2`, never
/// `omega_1`).
pub(super) fn renamed(text: &str, from: &str, to: &str) -> String {
    let part = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '\'';
    let mut out = String::with_capacity(text.len());
    let mut word = String::new();
    let flush = |word: &mut String, out: &mut String| {
        out.push_str(if word == from { to } else { word });
        word.clear();
    };
    for c in text.chars() {
        if part(c) {
            word.push(c);
        } else {
            flush(&mut word, &mut out);
            out.push(c);
        }
    }
    flush(&mut word, &mut out);
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn only_the_whole_name_is_renamed() {
        assert_eq!(
            super::renamed("F0*k2 - F0*m2*omega^2 + omega_1*omegas", "omega", "Omega"),
            "F0*k2 - F0*m2*Omega^2 + omega_1*omegas"
        );
    }
}
