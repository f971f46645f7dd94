//! A beam with lumped masses: the beam as given (for the question), then the lumped masses
//! by load sharing and each flexibility influence coefficient from its deflection formula.

use super::{matrix, s, Context};
use crate::block::{b, m, para, prose, t, table, Block, Line};
use crate::math::{exact, named_matrix, sub, sym, text, Math};
use mdof_algebra::parse;
use mdof_analysis::Lumped;
use mdof_model::mechanics::beam::BeamModel;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An entry of `beam.stations`: a station where mass is lumped.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct StationJson {
    /// Distance from x = 0 (the clamp of a cantilever, the left support otherwise).
    pub at: String,
    /// The lumped mass: the point mass plus the beam's share.
    pub mass: String,
    /// The point mass at the station, exactly (0 without one).
    pub point_mass: String,
    /// The beam's own mass lumped there, exactly.
    pub beam_share: String,
}

/// An entry of `beam.coefficients`: one influence coefficient a_ij and its formula.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct CoefficientJson {
    /// The row i of a_ij (1-based): the station where the deflection is read.
    pub row: usize,
    /// The column j (1-based): the station where the unit load acts.
    pub col: usize,
    /// The deflection at x under a unit load at a, in the problem-file syntax.
    pub formula: String,
    /// Definitions the formula uses (`"b = L - a"`).
    pub definitions: Vec<String>,
    /// a_ij exactly, in m/N (or the unit of the parameters).
    pub value: String,
}

/// `beam`: the beam model of `[beam]` input.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct BeamJson {
    /// As in the problem file: `cantilever`, `simply-supported`, `clamped-clamped`.
    pub support: String,
    /// The span L, as in the problem file.
    pub length: String,
    /// The flexural rigidity EI, as in the problem file.
    pub ei: String,
    /// The number of load-sharing segments; null without a distributed mass.
    pub segments: Option<usize>,
    /// The stations where the mass is lumped, in order along the beam.
    pub stations: Vec<StationJson>,
    /// Mass shares dropped at the supports: `[position, mass]`.
    pub dropped_at_supports: Vec<[String; 2]>,
    /// The influence coefficients a_ij of the flexibility matrix, each from its beam
    /// formula.
    pub coefficients: Vec<CoefficientJson>,
}

fn model(a: &Lumped) -> Option<&BeamModel> {
    a.system.beam.as_ref()
}

/// The beam as the question states it.
pub(crate) fn question_blocks(a: &Lumped) -> Vec<Block> {
    let Some(beam) = model(a) else {
        return Vec::new();
    };
    let mut items = vec![
        b("Given."),
        t(format!(" A {} beam of length ", beam.support.name())),
        m(exact(&beam.length)),
        t(" and bending stiffness "),
        m(exact(&beam.ei)),
    ];
    match beam.segments {
        Some(n) => {
            let own = beam
                .stations
                .iter()
                .map(|st| st.share.clone())
                .chain(beam.dropped.iter().map(|d| d.1.clone()))
                .fold(mdof_algebra::RatFunc::zero(), |acc, x| acc.add(&x));
            items.push(t(", whose own mass "));
            items.push(m(exact(&own)));
            items.push(t(format!(
                " is lumped at {} stations by load sharing over {n} equal segments.",
                beam.stations.len()
            )));
        }
        None => items.push(t(", carrying point masses.")),
    }
    let mut out = vec![para(items)];
    let header = vec![vec![t("Station")], vec![m(sym("x"))], vec![t("point mass")]];
    let rows = beam
        .stations
        .iter()
        .enumerate()
        .filter(|(_, st)| !st.point.is_zero())
        .map(|(i, st)| {
            vec![
                vec![t((i + 1).to_string())],
                vec![m(exact(&st.at))],
                vec![m(exact(&st.point))],
            ]
        })
        .collect();
    out.extend(table(header, rows));
    out
}

/// A beam formula as written in the library (`x^2*(3*a - x)/(6*EI), b = L - a`): the
/// formula and its definitions.
fn split_formula(formula: &str) -> (&str, Vec<&str>) {
    let mut parts = formula.split(", ");
    let head = parts.next().unwrap_or(formula);
    (head, parts.collect())
}

fn formula_math(formula: &str) -> Math {
    let (body, defs) = split_formula(formula);
    let typed = |s: &str| match parse::parse(s) {
        Ok(tree) => Math::Typed {
            tree: Box::new(tree),
            text: s.to_string(),
        },
        Err(_) => text(s),
    };
    let mut items = vec![typed(body)];
    for d in defs {
        if let Some((l, r)) = d.split_once(" = ") {
            items.push(crate::math::op(crate::math::Op::Sep));
            items.push(sym(l));
            items.push(crate::math::op(crate::math::Op::Eq));
            items.push(typed(r));
        }
    }
    Math::Row(items)
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(beam) = model(a) else {
        return Vec::new();
    };
    let mut out = vec![Block::Heading(
        cx.sub(),
        format!(
            "Lumped masses and influence coefficients ({} beam)",
            beam.support.name()
        ),
    )];
    if let Some(n) = beam.segments {
        out.push(prose(format!("Load sharing: the beam is divided into {n} equal segments; each segment's mass is split equally between its two end stations, and the shares that fall on a support are dropped (a support does not move).")));
    }
    let header = vec![
        vec![t("Station")],
        vec![m(sym("x"))],
        vec![t("point mass")],
        vec![t("beam share")],
        vec![t("lumped mass")],
    ];
    let rows = beam
        .stations
        .iter()
        .enumerate()
        .map(|(i, st)| {
            vec![
                vec![t((i + 1).to_string())],
                vec![m(exact(&st.at))],
                vec![m(exact(&st.point))],
                vec![m(exact(&st.share))],
                vec![m(exact(&st.mass()))],
            ]
        })
        .collect();
    out.extend(table(header, rows));
    if !beam.dropped.is_empty() {
        let mut items = vec![t("Dropped at the supports: ")];
        for (k, (x, w)) in beam.dropped.iter().enumerate() {
            if k > 0 {
                items.push(t(", "));
            }
            items.push(m(exact(w)));
            items.push(t(" at "));
            items.push(m(Math::Row(vec![
                sym("x"),
                crate::math::op(crate::math::Op::Eq),
                exact(x),
            ])));
        }
        items.push(t("."));
        out.push(para(items));
    }
    out.push(para(vec![
        t("The flexibility influence coefficient "),
        m(sub(sym("a"), crate::math::ix("ij"))),
        t(" is the deflection at station i under a unit load at station j; with the load at "),
        m(sym("a")),
        t(" and the deflection at "),
        m(sym("x")),
        t(":"),
    ]));
    let lines = beam
        .coefficients
        .iter()
        .filter(|c| c.row <= c.col)
        .map(|c| {
            Line::eq(
                sub(
                    sym("a"),
                    Math::Literal(format!("{}{}", c.row + 1, c.col + 1)),
                ),
                exact(&c.value),
            )
            .then(
                crate::math::Op::Sep,
                Math::Row(vec![
                    // a word in a formula keeps its space from what follows (`\text{at }`)
                    text("from "),
                    formula_math(c.formula),
                    // this coefficient's own load and deflection point, so the six
                    // lines are not one formula repeated
                    crate::math::op(crate::math::Op::Sep),
                    text("at "),
                    sym("a"),
                    crate::math::op(crate::math::Op::Eq),
                    exact(&beam.stations[c.col].at),
                    crate::math::op(crate::math::Op::Sep),
                    sym("x"),
                    crate::math::op(crate::math::Op::Eq),
                    exact(&beam.stations[c.row].at),
                ]),
            )
        })
        .collect();
    out.push(Block::Display(lines));
    out.push(para(vec![
        t("Each "),
        m(sub(sym("a"), crate::math::ix("ji"))),
        t(" was computed from the formula for the other side of the load and equals "),
        m(sub(sym("a"), crate::math::ix("ij"))),
        t(" (Maxwell's reciprocal theorem, checked)."),
    ]));
    out.push(Block::Display(vec![
        Line::eq(named_matrix("a"), matrix(&beam.flexibility)),
        Line::eq(named_matrix("M"), matrix(&beam.mass)),
    ]));
    out
}

/// The beam model in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The beam model, for `[beam]` input; null otherwise.
    pub beam: Option<BeamJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let Some(beam) = model(a) else {
        return Fragment::default();
    };
    let beam = Some(BeamJson {
        support: beam.support.key().into(),
        length: s(&beam.length),
        ei: s(&beam.ei),
        segments: beam.segments,
        stations: beam
            .stations
            .iter()
            .map(|st| StationJson {
                at: s(&st.at),
                mass: s(&st.mass()),
                point_mass: s(&st.point),
                beam_share: s(&st.share),
            })
            .collect(),
        dropped_at_supports: beam.dropped.iter().map(|(x, w)| [s(x), s(w)]).collect(),
        coefficients: beam
            .coefficients
            .iter()
            .map(|c| {
                let (formula, defs) = split_formula(c.formula);
                CoefficientJson {
                    row: c.row + 1,
                    col: c.col + 1,
                    formula: formula.to_string(),
                    definitions: defs.into_iter().map(str::to_string).collect(),
                    value: s(&c.value),
                }
            })
            .collect(),
    });
    Fragment { beam }
}
