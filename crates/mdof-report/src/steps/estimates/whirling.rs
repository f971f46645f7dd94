//! The whirling speed of a shaft: the static deflections under the weights, the energy
//! method (an upper bound) and Dunkerley's method for the same shaft (a lower bound).

use super::dunkerley::{self, DunkerleyJson};
use super::{compared_blocks, sum_shown, Compared, Shown};
use crate::block::{m, para, t, Block, Line};
use crate::math::{frac, named_matrix, named_vector, op, row, sub, sup, sym, text, Math, Op};
use crate::steps::{list, s, Context};
use mdof_analysis::Lumped;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `whirling`: the whirling speed of a shaft with point loads.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct WhirlingJson {
    /// The static deflections `y = [a]{m g}`.
    pub deflections: Vec<String>,
    /// sum m_i y_i and sum m_i y_i^2.
    pub sum_my: String,
    /// sum m_i y_i^2, exactly.
    pub sum_my2: String,
    /// The energy method's omega^2 = g sum m y / sum m y^2 (an upper bound).
    pub omega_squared: String,
    /// The estimate of omega_1^2 in (rad/s)^2 (a square, unlike `relative_error`, which is
    /// on omega); null without values.
    pub value: Option<f64>,
    /// omega_1^2 by the determinant method, in (rad/s)^2; null without values.
    pub determinant_method: Option<f64>,
    /// (omega_estimate - omega_1) / omega_1, signed, on omega (not omega^2); null without
    /// values.
    pub relative_error: Option<f64>,
    /// Always `upper` (the energy method).
    pub bound: String,
    /// The estimate is above the determinant method's omega_1, as an upper bound must be;
    /// null without values.
    pub bound_holds: Option<bool>,
    /// Dunkerley's estimate for the same shaft.
    pub dunkerley: DunkerleyJson,
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(w) = &a.methods.whirling else {
        return super::not_applicable(a, cx, "whirling", "Whirling speed of the shaft");
    };
    let omega2 = sup(sym("omega"), Math::Int(2));
    let mut parts: Vec<&mdof_algebra::RatFunc> = w.deflections.iter().collect();
    parts.extend(w.dunkerley.terms.iter());
    parts.extend([
        &w.energy_omega_squared,
        &w.dunkerley.trace,
        &w.dunkerley.omega_squared,
    ]);
    let shown = Shown::of(a, &parts);
    let mut out = vec![
        Block::Heading(cx.sub(), "Whirling speed of the shaft".into()),
        para(vec![
            t("The static deflections under the weights "),
            m(row(vec![sub(sym("m"), sym("i")), sym("g")])),
            t(" are"),
        ]),
        Block::Display(vec![Line {
            lhs: named_vector("y"),
            chain: vec![
                (Op::Eq, row(vec![named_matrix("a"), named_vector("m g")])),
                (Op::Eq, shown.tuple(a, &w.deflections)),
            ],
        }]),
        para(vec![
            t("and the energy method ("),
            m(row(vec![
                sub(sym("T"), text("max")),
                op(Op::Eq),
                sub(sym("V"), text("max")),
            ])),
            t(") gives"),
        ]),
        Block::Display(vec![Line {
            lhs: omega2.clone(),
            chain: vec![
                (
                    Op::Approx,
                    frac(
                        row(vec![
                            sym("g"),
                            Math::Notation(crate::math::Notation::Sum),
                            sub(sym("m"), sym("i")),
                            sub(sym("y"), sym("i")),
                        ]),
                        row(vec![
                            Math::Notation(crate::math::Notation::Sum),
                            sub(sym("m"), sym("i")),
                            sup(sub(sym("y"), sym("i")), Math::Int(2)),
                        ]),
                    ),
                ),
                (Op::Eq, shown.math(a, &w.energy_omega_squared)),
            ],
        }]),
    ];
    out.extend(shown.note(
        &[
            "whirling.deflections",
            "whirling.omega_squared",
            "whirling.dunkerley",
        ],
        "the whirling speed",
    ));
    out.extend(compared_blocks(
        omega2.clone(),
        shown.math(a, &w.energy_omega_squared),
        &Compared::new(a, &w.energy_omega_squared),
        false,
    ));
    out.push(para(vec![
        t("Dunkerley's method for the same shaft, "),
        m(row(vec![
            frac(Math::Int(1), omega2.clone()),
            op(Op::Approx),
            Math::Notation(crate::math::Notation::Sum),
            frac(
                Math::Int(1),
                sup(sub(sym("omega"), crate::math::ix("ii")), Math::Int(2)),
            ),
        ])),
        t(" with "),
        m(row(vec![
            frac(
                Math::Int(1),
                sup(sub(sym("omega"), crate::math::ix("ii")), Math::Int(2)),
            ),
            op(Op::Eq),
            sub(sym("a"), crate::math::ix("ii")),
            sub(sym("m"), sym("i")),
        ])),
        t(":"),
    ]));
    out.push(Block::Display(vec![Line {
        lhs: frac(Math::Int(1), omega2.clone()),
        chain: vec![
            (Op::Approx, sum_shown(a, shown, &w.dunkerley.terms)),
            (Op::Eq, shown.math(a, &w.dunkerley.trace)),
        ],
    }]));
    out.extend(compared_blocks(
        omega2,
        shown.math(a, &w.dunkerley.omega_squared),
        &Compared::new(a, &w.dunkerley.omega_squared),
        true,
    ));
    out
}

/// The whirling speed in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The whirling speed of a shaft with point loads by the energy method (and Dunkerley);
    /// null unless asked for.
    pub whirling: Option<WhirlingJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let whirling = a.methods.whirling.as_ref().map(|w| {
        let c = Compared::new(a, &w.energy_omega_squared);
        WhirlingJson {
            deflections: list(&w.deflections),
            sum_my: s(&w.sum_my),
            sum_my2: s(&w.sum_my2),
            omega_squared: s(&w.energy_omega_squared),
            value: c.estimate,
            determinant_method: c.exact,
            relative_error: c.error(),
            bound: "upper".to_string(),
            bound_holds: c.bound_holds(false),
            dunkerley: dunkerley::part(&w.dunkerley, &Compared::new(a, &w.dunkerley.omega_squared)),
        }
    });
    Fragment { whirling }
}
