//! The static equilibrium, how it was found, and the energies to second order about it.

use super::{s, Context};
use crate::block::{m, para, prose, t, Block, Line};
use crate::math::{du_dq, exact, frac, number, op, row, sub, sup, sym, Math, Op};
use mdof_analysis::Lumped;
use mdof_model::mechanics::lagrange::EquilibriumSource;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An entry of `equilibrium`: a coordinate's value at the static equilibrium.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct EquilibriumJson {
    /// The coordinate.
    pub coordinate: String,
    /// The exact position in the parameters.
    pub value: String,
    /// The position at the parameter values, null when some have none.
    pub numeric: Option<f64>,
    /// `origin` (q = 0 makes every dU/dq vanish), `solved` (from dU/dq = 0) or `given`.
    pub method: String,
}

/// `second_order_energies`: T, U and D to second order about the equilibrium.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct QuadraticJson {
    /// T, U and D to second order about the equilibrium (their Hessians are M, K, C).
    pub kinetic: String,
    /// U to second order about the equilibrium, exactly.
    pub potential: String,
    /// D to second order, exactly; null without a dissipation function.
    pub dissipation: String,
}

fn method(source: &EquilibriumSource) -> &'static str {
    match source {
        EquilibriumSource::Origin => "origin",
        EquilibriumSource::Solved => "solved",
        EquilibriumSource::Given => "given",
    }
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(d) = &a.system.derivation else {
        return Vec::new();
    };
    let mut out = vec![Block::Heading(
        cx.sub(),
        "Equilibrium and linearisation".into(),
    )];
    let q0 = row(vec![sym("q"), op(Op::Eq), Math::Int(0)]);
    out.push(para(match d.equilibrium_source {
        EquilibriumSource::Origin => vec![
            m(q0),
            t(" makes every "),
            m(du_dq()),
            t(" vanish, so the static equilibrium is"),
        ],
        EquilibriumSource::Solved => vec![
            t("Solving "),
            m(row(vec![du_dq(), op(Op::Eq), Math::Int(0)])),
            t(" gives the static equilibrium"),
        ],
        EquilibriumSource::Given => vec![
            t("The given static equilibrium, where every "),
            m(du_dq()),
            t(" vanishes, is"),
        ],
    }));
    let mut items = Vec::new();
    // above 12 coordinates the first six and the last two, like every list
    for (k, shown) in crate::math::abridged(d.equilibrium.len())
        .into_iter()
        .enumerate()
    {
        if k > 0 {
            items.push(op(Op::Sep));
        }
        let Some(i) = shown else {
            items.push(Math::Notation(crate::math::Notation::HDots));
            continue;
        };
        let (c, v) = (&a.problem.coordinates[i], &d.equilibrium[i]);
        items.push(sym(&c.name));
        items.push(op(Op::Eq));
        items.push(exact(v));
        if !v.is_constant() {
            if let Some(x) = a.eval(v) {
                items.push(op(Op::Approx));
                items.push(number(x));
            }
        }
    }
    out.push(Block::Display(vec![Line::just(row(items))]));
    if d.equilibrium.len() > super::LARGE {
        out.push(super::abridged_note(&["equilibrium"]));
    }
    if let Some([t2, u2, d2]) = &d.quadratic {
        out.push(para(vec![
            t("The energies are not quadratic. For small motions about the equilibrium (small angles: "),
            m(row(vec![Math::Text("sin".into()), sym("u"), op(Op::Approx), sym("u")])),
            t(", "),
            m(row(vec![
                Math::Text("cos".into()),
                sym("u"),
                op(Op::Approx),
                Math::Int(1),
                op(Op::Minus),
                Math::Frac(
                    Box::new(Math::Sup(Box::new(sym("u")), Box::new(Math::Int(2)))),
                    Box::new(Math::Int(2)),
                ),
            ])),
            t(") they are, to second order,"),
        ]));
        let mut lines = vec![Line::eq(sym("T"), exact(t2)), Line::eq(sym("U"), exact(u2))];
        if !d2.is_zero() {
            lines.push(Line::eq(sym("D"), exact(d2)));
        }
        out.push(Block::Display(lines));
        let second = |name: &str, of: &str, i: &str, j: &str| {
            row(vec![
                sub(sym(name), crate::math::ix("ij")),
                op(Op::Eq),
                frac(
                    row(vec![sup(op(Op::Partial), Math::Int(2)), sym(of)]),
                    row(vec![op(Op::Partial), sym(i), op(Op::Partial), sym(j)]),
                ),
            ])
        };
        out.push(para(vec![
            t("and the linearised matrices are "),
            m(second("M", "T", "q_i'", "q_j'")),
            t(", "),
            m(second("K", "U", "q_i", "q_j")),
            t(" and "),
            m(second("C", "D", "q_i'", "q_j'")),
            t(" there."),
        ]));
    }
    if d.equilibrium.iter().any(|v| !v.is_zero()) {
        out.push(prose(
            "Below, the coordinates are measured from the equilibrium.",
        ));
    }
    out
}

/// The equilibrium in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The static equilibrium, in coordinate order; null for matrix and beam input.
    pub equilibrium: Option<Vec<EquilibriumJson>>,
    /// For energies that are not quadratic: their second-order forms; null otherwise.
    pub second_order_energies: Option<QuadraticJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let Some(d) = &a.system.derivation else {
        return Fragment::default();
    };
    let equilibrium = Some(
        a.problem
            .coordinates
            .iter()
            .zip(&d.equilibrium)
            .map(|(c, v)| EquilibriumJson {
                coordinate: c.name.clone(),
                value: s(v),
                numeric: a.eval(v),
                method: method(&d.equilibrium_source).to_string(),
            })
            .collect(),
    );
    let second_order_energies = d.quadratic.as_ref().map(|[t2, u2, d2]| QuadraticJson {
        kinetic: s(t2),
        potential: s(u2),
        dissipation: s(d2),
    });
    Fragment {
        equilibrium,
        second_order_energies,
    }
}
