//! Lagrange's equation worked term by term for each coordinate.

use super::{coordinates, Context};
use crate::block::{m, para, t, Block, Line};
use crate::math::{exact, op, partial, row, sub, sym, time_derivative, Math, Op};
use crate::note::{Note, NoteCode};
use mdof_analysis::Lumped;
use mdof_input::schema::System;
use mdof_model::mechanics::equations::{
    written, written_equation, written_equation_text, written_text, WrittenTerm,
};
use mdof_model::mechanics::lagrange::LagrangeTerms;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An entry of `lagrange`: Lagrange's equation of one coordinate, term by term.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct LagrangeJson {
    /// The coordinate q_i whose equation this is.
    pub coordinate: String,
    /// dT/dq_i', exactly.
    #[serde(rename = "dT_dqdot")]
    pub momentum: String,
    /// d/dt (dT/dq_i'), exactly.
    #[serde(rename = "d_dt_dT_dqdot")]
    pub momentum_rate: String,
    /// dT/dq_i, exactly.
    #[serde(rename = "dT_dq")]
    pub kinetic_gradient: String,
    /// dU/dq_i, exactly.
    #[serde(rename = "dU_dq")]
    pub potential_gradient: String,
    /// dD/dq_i' of the dissipation function, exactly (0 without one).
    #[serde(rename = "dD_dqdot")]
    pub dissipation_gradient: String,
    /// The generalised force Q_i, exactly.
    #[serde(rename = "Q")]
    pub force: String,
    /// `lhs = Q` as a lecturer writes it: the terms in the coordinates on the left, the
    /// forces (with the terms of a moving ground or a constant taken across) on the right.
    pub equation: String,
}

/// Lagrange's equation in general.
pub(crate) fn equation() -> Math {
    row(vec![
        time_derivative(partial("T", sym("q_i'"))),
        op(Op::Minus),
        partial("T", sym("q_i")),
        op(Op::Plus),
        partial("U", sym("q_i")),
        op(Op::Plus),
        partial("D", sym("q_i'")),
        op(Op::Eq),
        sub(sym("Q"), sym("i")),
    ])
}

fn terms(a: &Lumped) -> Option<Vec<(&str, &LagrangeTerms)>> {
    let d = a.system.derivation.as_ref()?;
    Some(
        a.problem
            .coordinates
            .iter()
            .map(|c| c.name.as_str())
            .zip(&d.terms)
            .collect(),
    )
}

/// Why there is no derivation, for problems not given by energies.
fn no_derivation(a: &Lumped) -> Option<Note> {
    match &a.problem.system {
        System::Energies(_) | System::Elements(_) => None,
        System::Matrices(_) | System::MatrixFiles(_) => Some(Note::new(
            NoteCode::MatrixInput,
            "lagrange",
            "The problem gives its matrices, so there is no derivation from energies and no equilibrium to find.",
        )),
        System::Beam(_) => Some(Note::new(
            NoteCode::BeamInput,
            "lagrange",
            "The matrices come from the beam's deflection formulas, so there is no derivation from energies and no equilibrium to find.",
        )),
    }
}

/// The notes among `blocks(a, _)`: only why there is no derivation, so the JSON (which reads
/// the worked solution's notes, not its formulas) need not write the derivation twice.
pub(crate) fn notes(a: &Lumped) -> Vec<Block> {
    match terms(a) {
        Some(_) => Vec::new(),
        None => no_derivation(a)
            .map(|n| Block::Note(n.into()))
            .into_iter()
            .collect(),
    }
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(terms) = terms(a) else {
        return notes(a);
    };
    let has_dissipation = terms.iter().any(|(_, t)| !t.dissipation_gradient.is_zero())
        || matches!(&a.problem.system, mdof_input::schema::System::Energies(e) if e.dissipation.is_some())
        || matches!(&a.problem.system, System::Elements(e) if !e.dampers.is_empty());
    let mut out = vec![
        Block::Heading(cx.sub(), "Lagrange's equation".into()),
        para(vec![
            t("For each coordinate "),
            m(sym("q_i")),
            t(", "),
            m(equation()),
            t(":"),
        ]),
    ];
    let names = coordinates(&a.problem);
    let shown = |f: &mdof_algebra::RatFunc| shown(f, &names);
    for (q, x) in terms {
        let qd = format!("{q}'");
        out.push(para(vec![t("Coordinate "), m(sym(q)), t(":")]));
        let mut lines = vec![
            Line::eq(partial("T", sym(&qd)), shown(&x.momentum)),
            Line::eq(
                time_derivative(partial("T", sym(&qd))),
                shown(&x.momentum_rate),
            ),
            Line::eq(partial("T", sym(q)), shown(&x.kinetic_gradient)),
            Line::eq(partial("U", sym(q)), shown(&x.potential_gradient)),
        ];
        if has_dissipation {
            lines.push(Line::eq(
                partial("D", sym(&qd)),
                shown(&x.dissipation_gradient),
            ));
        }
        lines.push(Line::eq(sub(sym("Q"), sym(q)), shown(&x.force)));
        out.push(Block::Display(lines));
        out.push(para(vec![t("so the equation of motion is")]));
        let (left, right) = written_equation(&x.lhs, &x.force, &names);
        out.push(Block::Display(vec![Line::eq(
            combination(left),
            combination(right),
        )]));
    }
    out
}

/// A derivation term as shown: in the lecturer's order, each coordinate's terms
/// collected, products of sines and cosines of two angles contracted
/// (`cos(theta1 - theta2)`); the same form as the JSON's strings.
fn shown(f: &mdof_algebra::RatFunc, coordinates: &[String]) -> Math {
    combination(written(f, coordinates))
}

/// Written terms as a formula: each coefficient, then its factors side by side.
fn combination(terms: Vec<WrittenTerm>) -> Math {
    Math::Combination(
        terms
            .into_iter()
            .map(|t| {
                (
                    t.coefficient,
                    Math::product(t.factors.iter().map(exact).collect()),
                )
            })
            .collect(),
    )
}

/// Lagrange's equation in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// Lagrange's equation term by term, per coordinate; null for matrix and beam input.
    pub lagrange: Option<Vec<LagrangeJson>>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let names = coordinates(&a.problem);
    let s = |f: &mdof_algebra::RatFunc| written_text(f, &names);
    let lagrange = terms(a).map(|terms| {
        terms
            .into_iter()
            .map(|(q, x)| LagrangeJson {
                coordinate: q.to_string(),
                momentum: s(&x.momentum),
                momentum_rate: s(&x.momentum_rate),
                kinetic_gradient: s(&x.kinetic_gradient),
                potential_gradient: s(&x.potential_gradient),
                dissipation_gradient: s(&x.dissipation_gradient),
                force: s(&x.force),
                equation: written_equation_text(&x.lhs, &x.force, &names),
            })
            .collect()
    });
    Fragment { lagrange }
}
