//! Dunkerley's estimate of the fundamental frequency: the trace of the dynamic matrix
//! a M, a lower bound, checked against the determinant method.

use super::{compared_blocks, sum, Compared};
use crate::block::{m, para, t, Block, Line};
use crate::math::{exact, frac, indexed, named_matrix, op, row, sup, text, Math, Op};
use crate::steps::{list, s, Context};
use mdof_analysis::Lumped;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `dunkerley`: Dunkerley's lower bound on omega_1.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct DunkerleyJson {
    /// D_ii = a_ii m_ii: the inverse squared frequency of each mass alone.
    pub terms: Vec<String>,
    /// trace(D) = sum of the terms, the estimate of 1/omega_1^2.
    pub trace: String,
    /// The estimate of omega_1^2, exactly (a lower bound).
    pub omega_squared: String,
    /// The estimate of omega_1^2 in (rad/s)^2 (a square, unlike `relative_error`, which is
    /// on omega); null without values.
    pub value: Option<f64>,
    /// omega_1^2 by the determinant method.
    pub determinant_method: Option<f64>,
    /// (omega_estimate - omega_1) / omega_1, signed.
    pub relative_error: Option<f64>,
    /// Always `lower`.
    pub bound: String,
    /// The estimate is below the determinant method's omega_1, as a lower bound must be;
    /// null without values.
    pub bound_holds: Option<bool>,
}

/// Dunkerley's estimate and its comparison (for the whirling speed too).
pub(crate) fn part(d: &mdof_model::methods::estimates::Dunkerley, c: &Compared) -> DunkerleyJson {
    DunkerleyJson {
        terms: list(&d.terms),
        trace: s(&d.trace),
        omega_squared: s(&d.omega_squared),
        value: c.estimate,
        determinant_method: c.exact,
        relative_error: c.error(),
        bound: "lower".to_string(),
        bound_holds: c.bound_holds(true),
    }
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(d) = &a.methods.dunkerley else {
        return Vec::new();
    };
    let mut out = vec![
        Block::Heading(cx.sub(), "Dunkerley's estimate".into()),
        para(vec![
            t("The trace of the dynamic matrix "),
            m(row(vec![
                named_matrix("D"),
                op(Op::Eq),
                named_matrix("a"),
                named_matrix("M"),
            ])),
            t(" sums the inverse squared frequencies of each mass alone, so"),
        ]),
        Block::Display(vec![
            Line {
                lhs: frac(Math::Int(1), sup(indexed("omega", 1), Math::Int(2))),
                chain: vec![
                    (Op::Approx, row(vec![text("tr"), named_matrix("D")])),
                    (Op::Eq, sum(&d.terms)),
                ],
            },
            Line {
                lhs: Math::Text(String::new()),
                chain: vec![(Op::Eq, exact(&d.trace))],
            },
        ]),
    ];
    out.extend(compared_blocks(
        sup(indexed("omega", 1), Math::Int(2)),
        &d.omega_squared,
        &Compared::new(a, &d.omega_squared),
        true,
    ));
    out
}

/// Dunkerley's estimate in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// Dunkerley's lower bound on omega_1 (`[solve] methods`); null unless asked for.
    pub dunkerley: Option<DunkerleyJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    Fragment {
        dunkerley: a
            .methods
            .dunkerley
            .as_ref()
            .map(|d| part(d, &Compared::new(a, &d.omega_squared))),
    }
}
