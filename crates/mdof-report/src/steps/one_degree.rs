//! One degree of freedom, as the notes treat it: the equation of motion
//! m_eq q'' + c_eq q' + k_eq q = f with the equivalent mass and stiffness named,
//! omega_n^2 = k_eq/m_eq, and the energy-method check T_max = U_max. The matrix machinery
//! (frequency determinant, mode shapes, modal matrix) is left out for one coordinate.

use super::Context;
use crate::block::{m, note, para, t, Block, Line};
use crate::math::{exact, frac, op, row, sub, sup, sym, text, Math, Op};
use crate::note::NoteCode;
use mdof_analysis::Lumped;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Whether the problem has one coordinate.
pub(crate) fn applies(a: &Lumped) -> bool {
    a.problem.coordinates.len() == 1
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    if !applies(a) {
        return Vec::new();
    }
    let lin = &a.system.linear;
    let q = &a.problem.coordinates[0].name;
    let (me, ce, ke) = (
        lin.mass.get(0, 0),
        lin.damping.get(0, 0),
        lin.stiffness.get(0, 0),
    );
    let eq = |name: &str| sub(sym(name), text("eq"));
    let mut lhs = vec![row(vec![eq("m"), sym(format!("{q}''"))])];
    if !ce.is_zero() {
        lhs.push(op(Op::Plus));
        lhs.push(row(vec![eq("c"), sym(format!("{q}'"))]));
    }
    lhs.push(op(Op::Plus));
    lhs.push(row(vec![eq("k"), sym(q)]));
    let mut defs = vec![Line::eq(eq("m"), exact(me)), Line::eq(eq("k"), exact(ke))];
    if !ce.is_zero() {
        defs.insert(1, Line::eq(eq("c"), exact(ce)));
    }
    let omega2 = sup(sub(sym("omega"), sym("n")), Math::Int(2));
    let lambda = ke.div(me);
    let mut out = vec![
        Block::Heading(cx.sub(), "One degree of freedom".into()),
        para(vec![
            t("With one coordinate the equation of motion is "),
            m(row(vec![row(lhs), op(Op::Eq), exact(&lin.forces[0])])),
            t(if ce.is_zero() {
                " with the equivalent mass and stiffness"
            } else {
                " with the equivalent mass, damping and stiffness"
            }),
        ]),
        Block::Display(defs),
        para(vec![t("so the natural frequency is given by")]),
    ];
    let mut line = Line::eq(omega2.clone(), frac(eq("k"), eq("m")));
    if let Some(l) = &lambda {
        line = line.then(Op::Eq, exact(l));
    }
    out.push(Block::Display(vec![line]));
    let amplitude = sym("A");
    out.push(para(vec![
        t("Check by the energy method: with "),
        m(row(vec![
            sym(q),
            op(Op::Eq),
            amplitude.clone(),
            text("sin"),
            row(vec![sym("omega"), sym("t")]),
        ])),
        t(", "),
        m(row(vec![
            sub(sym("T"), text("max")),
            op(Op::Eq),
            frac(Math::Int(1), Math::Int(2)),
            eq("m"),
            sup(sym("omega"), Math::Int(2)),
            sup(amplitude.clone(), Math::Int(2)),
        ])),
        t(" and "),
        m(row(vec![
            sub(sym("U"), text("max")),
            op(Op::Eq),
            frac(Math::Int(1), Math::Int(2)),
            eq("k"),
            sup(amplitude, Math::Int(2)),
        ])),
        t("; "),
        m(row(vec![
            sub(sym("T"), text("max")),
            op(Op::Eq),
            sub(sym("U"), text("max")),
        ])),
        t(" gives the same "),
        m(row(vec![omega2, op(Op::Eq), frac(eq("k"), eq("m"))])),
        t("."),
    ]));
    out.push(note(
        NoteCode::OneDegree,
        "modal_equations",
        "With one coordinate the equation of motion is already the modal equation: there is no modal matrix to form.",
    ));
    out
}

/// The JSON keeps `mode_shapes` (`[[1]]`) and the modal mass (m_eq) for programs: no keys
/// of its own.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {}

pub(crate) fn json(_: &Lumped) -> Fragment {
    Fragment {}
}
