//! Stiffness (and damping) influence coefficients of an element network, column by column:
//! each coordinate given a unit displacement (velocity) with the others held at zero, the
//! forces each element then needs at each coordinate, summed into column j of `[K]` (`[C]`).

use super::{matrix, s, Context};
use crate::block::{m, para, t, Block, Inline, Line};
use crate::math::{exact, int, ix, named_matrix, op, row, sub, sym, Math, Op};
use crate::network;
use mdof_algebra::print::{signed_coefficient, Printer, Style};
use mdof_analysis::Lumped;
use mdof_input::elements::{ConnectorKind, Elements};
use mdof_input::schema::System;
use mdof_model::mechanics::elements::is_rotational;
use mdof_model::mechanics::influence::{self, Column};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An entry of `stiffness_influence` or `damping_influence`: one column of K or C.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct InfluenceJson {
    /// The coordinate given the unit displacement (velocity): column j.
    pub coordinate: String,
    /// The forces needed at each coordinate, in order: k_1j ... k_nj.
    pub forces: Vec<String>,
}

fn coefficient_name(letter: &str, i: usize, j: usize, n: usize) -> Math {
    let index = if n > 9 {
        format!("{},{}", i + 1, j + 1)
    } else {
        format!("{}{}", i + 1, j + 1)
    };
    sub(sym(letter), ix(&index))
}

fn contribution(
    a: &Lumped,
    el: &Elements,
    kind: ConnectorKind,
    c: &mdof_model::mechanics::influence::Contribution,
) -> Vec<Inline> {
    let p = &a.problem;
    let connector = match kind {
        ConnectorKind::Spring => &el.springs[c.element],
        ConnectorKind::Damper => &el.dampers[c.element],
    };
    let label = network::connector(&a.problem, el, kind, c.element);
    let negative = signed_coefficient(&Printer::new(Style::Text), &c.deformation).0;
    let turns = is_rotational(connector, &a.problem, el);
    let state = match (kind, turns, negative) {
        (ConnectorKind::Spring, true, _) => "is twisted by ",
        (ConnectorKind::Spring, false, false) => "is stretched by ",
        (ConnectorKind::Spring, false, true) => "is compressed by ",
        (ConnectorKind::Damper, true, _) => "twists at ",
        (ConnectorKind::Damper, false, false) => "extends at ",
        (ConnectorKind::Damper, false, true) => "closes at ",
    };
    let amount = if negative && !turns {
        c.deformation.neg()
    } else {
        c.deformation.clone()
    };
    let mut out = label.inline();
    out.push(t(format!(" {state}")));
    out.push(m(exact(&amount)));
    out.push(t(", so holding it takes "));
    for (k, (i, f)) in c.holding.iter().enumerate() {
        if k > 0 {
            out.push(t(if k + 1 == c.holding.len() {
                " and "
            } else {
                ", "
            }));
        }
        out.push(m(exact(f)));
        out.push(t(" at "));
        out.push(m(sym(&p.coordinates[*i].name)));
    }
    out.push(t(";"));
    out
}

fn columns_blocks(
    a: &Lumped,
    el: &Elements,
    kind: ConnectorKind,
    columns: &[Column],
) -> Vec<Block> {
    let p = &a.problem;
    let n = p.coordinates.len();
    let (letter, unit) = match kind {
        ConnectorKind::Spring => ("k", "displacement"),
        ConnectorKind::Damper => ("c", "velocity"),
    };
    let mut out = Vec::new();
    for k in crate::math::abridged(columns.len()).into_iter().flatten() {
        let col = &columns[k];
        let j = col.coordinate;
        let q = &p.coordinates[j].name;
        let mut lead = vec![t(format!("Column {}: a unit {unit} ", j + 1))];
        let value = match kind {
            ConnectorKind::Spring => sym(q),
            ConnectorKind::Damper => sym(format!("{q}'")),
        };
        lead.push(m(row(vec![value, op(Op::Eq), int(1)])));
        lead.push(t(", every other coordinate held at 0:"));
        out.push(para(lead));
        let mut bullets: Vec<Vec<Inline>> = col
            .contributions
            .iter()
            .map(|c| contribution(a, el, kind, c))
            .collect();
        if let Some(last) = bullets.last_mut() {
            if let Some(Inline::Text(s)) = last.last_mut() {
                *s = ".".into();
            }
        }
        if bullets.is_empty() {
            out.push(para(vec![t("No element is deformed: the column is zero.")]));
        } else {
            out.push(Block::Bullets(bullets));
        }
        let shown: Vec<Line> = (0..n)
            .filter(|&i| !col.entries[i].is_zero() || n <= super::LARGE)
            .map(|i| Line::eq(coefficient_name(letter, i, j, n), exact(&col.entries[i])))
            .collect();
        out.push(Block::Display(super::abridged_lines(shown)));
    }
    out
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let (System::Elements(el), Some(net)) = (&a.problem.system, &a.system.network) else {
        return Vec::new();
    };
    let n = a.problem.coordinates.len();
    let inf = &net.influence;
    let mut out = vec![
        Block::Heading(cx.sub(), "Stiffness influence coefficients".into()),
        para(vec![
            t("The stiffness influence coefficient "),
            m(sub(sym("k"), ix("ij"))),
            t(" is the force needed at coordinate i to hold coordinate j at a unit displacement, every other coordinate held at 0: the forces of column j of "),
            m(named_matrix("K")),
            t(". A spring deformed by d needs the force k d at each of its ends, times how far each coordinate moves that end."),
        ]),
    ];
    if super::large(&a.problem) {
        out.push(super::abridged_note(&[
            "stiffness_influence",
            "damping_influence",
        ]));
    }
    out.extend(columns_blocks(a, el, ConnectorKind::Spring, &inf.stiffness));
    let k = influence::matrix(&inf.stiffness, n);
    out.push(para(vec![t("Column by column:")]));
    out.push(Block::Display(vec![Line::eq(
        named_matrix("K"),
        matrix(&k),
    )]));
    if !inf.damping.is_empty() {
        out.push(para(vec![
            t("The damping influence coefficients "),
            m(sub(sym("c"), ix("ij"))),
            t(" are found the same way with unit velocities: a damper moving at v needs c v at its ends."),
        ]));
        out.extend(columns_blocks(a, el, ConnectorKind::Damper, &inf.damping));
        let c = influence::matrix(&inf.damping, n);
        out.push(Block::Display(vec![Line::eq(
            named_matrix("C"),
            matrix(&c),
        )]));
    }
    out
}

fn json_columns(a: &Lumped, columns: &[Column]) -> Vec<InfluenceJson> {
    columns
        .iter()
        .map(|c| InfluenceJson {
            coordinate: a.problem.coordinates[c.coordinate].name.clone(),
            forces: c.entries.iter().map(s).collect(),
        })
        .collect()
}

/// The influence coefficients in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The stiffness influence coefficients, one entry per column of K, for `[elements]`
    /// input; null otherwise.
    pub stiffness_influence: Option<Vec<InfluenceJson>>,
    /// The damping influence coefficients, one entry per column of C, for `[elements]`
    /// input with dampers; null otherwise.
    pub damping_influence: Option<Vec<InfluenceJson>>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let Some(net) = &a.system.network else {
        return Fragment::default();
    };
    let stiffness_influence = Some(json_columns(a, &net.influence.stiffness));
    let damping_influence =
        (!net.influence.damping.is_empty()).then(|| json_columns(a, &net.influence.damping));
    Fragment {
        stiffness_influence,
        damping_influence,
    }
}
