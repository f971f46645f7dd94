//! Dunkerley's and Rayleigh's estimates of the fundamental frequency and the whirling speed
//! of a shaft, each with its working and the check against the determinant method.

use super::{list, s, Context};
use crate::block::{m, para, t, Block, Line};
use crate::json::Solution;
use crate::math::{
    exact, frac, indexed, named_matrix, named_vector, number, op, quantity, row, sub, sup, sym,
    text, transpose, Math, Op,
};
use mdof_algebra::RatFunc;
use mdof_analysis::Lumped;
use schemars::JsonSchema;
use serde::Serialize;

/// An estimate of omega_1^2 beside the determinant method's value.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Compared {
    pub(crate) estimate: Option<f64>,
    pub(crate) exact: Option<f64>,
}

impl Compared {
    fn new(a: &Lumped, f: &RatFunc) -> Compared {
        Compared {
            estimate: a.eval(f),
            exact: a.methods.exact_omega_squared,
        }
    }

    /// Whether the estimate is on the side of the exact value it should be (to rounding).
    pub(crate) fn bound_holds(&self, lower: bool) -> Option<bool> {
        let (e, x) = (self.estimate?, self.exact?);
        Some(if lower {
            e <= x * (1.0 + 1e-12)
        } else {
            e >= x * (1.0 - 1e-12)
        })
    }

    /// (estimate - exact) / exact for omega (not omega^2).
    pub(crate) fn error(&self) -> Option<f64> {
        let (e, x) = (self.estimate?, self.exact?);
        Some((e.sqrt() - x.sqrt()) / x.sqrt())
    }
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct DunkerleyJson {
    /// D_ii = a_ii m_ii: the inverse squared frequency of each mass alone.
    pub(crate) terms: Vec<String>,
    /// trace(D) = sum of the terms, the estimate of 1/omega_1^2.
    pub(crate) trace: String,
    /// The estimate of omega_1^2, exactly (a lower bound).
    pub(crate) omega_squared: String,
    pub(crate) value: Option<f64>,
    /// omega_1^2 by the determinant method.
    pub(crate) determinant_method: Option<f64>,
    /// (omega_estimate - omega_1) / omega_1, signed.
    pub(crate) relative_error: Option<f64>,
    /// Always `lower`.
    pub(crate) bound: &'static str,
    pub(crate) bound_holds: Option<bool>,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct RayleighJson {
    pub(crate) trial: Vec<String>,
    /// The trial is the static deflection under the weights m_i g.
    pub(crate) static_deflection: bool,
    /// u^T K u.
    pub(crate) stiffness_form: String,
    /// u^T M u.
    pub(crate) mass_form: String,
    pub(crate) omega_squared: String,
    pub(crate) value: Option<f64>,
    pub(crate) determinant_method: Option<f64>,
    pub(crate) relative_error: Option<f64>,
    /// Always `upper`.
    pub(crate) bound: &'static str,
    pub(crate) bound_holds: Option<bool>,
}

#[derive(Serialize, JsonSchema)]
pub(crate) struct WhirlingJson {
    /// The static deflections `y = [a]{m g}`.
    pub(crate) deflections: Vec<String>,
    /// sum m_i y_i and sum m_i y_i^2.
    pub(crate) sum_my: String,
    pub(crate) sum_my2: String,
    /// The energy method's omega^2 = g sum m y / sum m y^2 (an upper bound).
    pub(crate) omega_squared: String,
    pub(crate) value: Option<f64>,
    pub(crate) determinant_method: Option<f64>,
    pub(crate) relative_error: Option<f64>,
    /// Always `upper` (the energy method).
    pub(crate) bound: &'static str,
    pub(crate) bound_holds: Option<bool>,
    /// Dunkerley's estimate for the same shaft.
    pub(crate) dunkerley: DunkerleyJson,
}

fn compared_blocks(label: Math, f: &RatFunc, c: &Compared, lower: bool) -> Vec<Block> {
    let mut out = vec![Block::Display(vec![Line {
        lhs: label.clone(),
        chain: vec![(Op::Approx, exact(f))],
    }])];
    if let Some(e) = c.estimate {
        let mut items = vec![
            t("that is "),
            m(row(vec![
                label,
                op(Op::Approx),
                quantity(number(e), "s^-2"),
            ])),
            t(", "),
            m(row(vec![
                sym("omega"),
                op(Op::Approx),
                quantity(number(e.sqrt()), "rad/s"),
            ])),
        ];
        match (c.exact, c.error()) {
            (Some(x), Some(err)) => {
                let holds = c.bound_holds(lower).unwrap_or(false);
                let bound = if lower {
                    "a lower bound"
                } else {
                    "an upper bound"
                };
                items.push(t(", against "));
                items.push(m(quantity(number(x.sqrt()), "rad/s")));
                items.push(t(format!(
                    " by the determinant method: an error of {:+.2}%. As {bound} it {}.",
                    err * 100.0,
                    if holds { "holds" } else { "FAILS" }
                )));
            }
            _ => items.push(t(".")),
        }
        out.push(para(items));
    }
    out
}

fn sum(terms: &[RatFunc]) -> Math {
    let mut items = Vec::new();
    for (i, x) in terms.iter().enumerate() {
        if i > 0 {
            items.push(op(Op::Plus));
        }
        items.push(exact(x));
    }
    row(items)
}

fn dunkerley_part(d: &mdof_model::methods::estimates::Dunkerley, c: &Compared) -> DunkerleyJson {
    DunkerleyJson {
        terms: list(&d.terms),
        trace: s(&d.trace),
        omega_squared: s(&d.omega_squared),
        value: c.estimate,
        determinant_method: c.exact,
        relative_error: c.error(),
        bound: "lower",
        bound_holds: c.bound_holds(true),
    }
}

pub(crate) fn dunkerley_blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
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

pub(crate) fn dunkerley_json(a: &Lumped, out: &mut Solution) {
    out.dunkerley = a
        .methods
        .dunkerley
        .as_ref()
        .map(|d| dunkerley_part(d, &Compared::new(a, &d.omega_squared)));
}

pub(crate) fn rayleigh_blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(r) = &a.methods.rayleigh else {
        return Vec::new();
    };
    let u = named_vector("u");
    let mut out = vec![
        Block::Heading(cx.sub(), "Rayleigh's estimate".into()),
        para(vec![t(if r.static_shape {
            "With the static deflection under the weights as the trial shape,"
        } else {
            "With the trial vector"
        })]),
        Block::Display(vec![Line::eq(u.clone(), crate::math::tuple(&r.trial))]),
        para(vec![t("Rayleigh's quotient gives")]),
        Block::Display(vec![Line {
            lhs: sup(indexed("omega", 1), Math::Int(2)),
            chain: vec![
                (
                    Op::Approx,
                    frac(
                        row(vec![transpose(u.clone()), named_matrix("K"), u.clone()]),
                        row(vec![transpose(u.clone()), named_matrix("M"), u]),
                    ),
                ),
                (Op::Eq, frac(exact(&r.stiffness_form), exact(&r.mass_form))),
            ],
        }]),
    ];
    out.extend(compared_blocks(
        sup(indexed("omega", 1), Math::Int(2)),
        &r.omega_squared,
        &Compared::new(a, &r.omega_squared),
        false,
    ));
    out
}

pub(crate) fn rayleigh_json(a: &Lumped, out: &mut Solution) {
    out.rayleigh = a.methods.rayleigh.as_ref().map(|r| {
        let c = Compared::new(a, &r.omega_squared);
        RayleighJson {
            trial: list(&r.trial),
            static_deflection: r.static_shape,
            stiffness_form: s(&r.stiffness_form),
            mass_form: s(&r.mass_form),
            omega_squared: s(&r.omega_squared),
            value: c.estimate,
            determinant_method: c.exact,
            relative_error: c.error(),
            bound: "upper",
            bound_holds: c.bound_holds(false),
        }
    });
}

pub(crate) fn whirling_blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(w) = &a.methods.whirling else {
        return Vec::new();
    };
    let omega2 = sup(sym("omega"), Math::Int(2));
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
                (Op::Eq, crate::math::tuple(&w.deflections)),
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
                (Op::Eq, exact(&w.energy_omega_squared)),
            ],
        }]),
    ];
    out.extend(compared_blocks(
        omega2.clone(),
        &w.energy_omega_squared,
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
            (Op::Approx, sum(&w.dunkerley.terms)),
            (Op::Eq, exact(&w.dunkerley.trace)),
        ],
    }]));
    out.extend(compared_blocks(
        omega2,
        &w.dunkerley.omega_squared,
        &Compared::new(a, &w.dunkerley.omega_squared),
        true,
    ));
    out
}

pub(crate) fn whirling_json(a: &Lumped, out: &mut Solution) {
    out.whirling = a.methods.whirling.as_ref().map(|w| {
        let c = Compared::new(a, &w.energy_omega_squared);
        WhirlingJson {
            deflections: list(&w.deflections),
            sum_my: s(&w.sum_my),
            sum_my2: s(&w.sum_my2),
            omega_squared: s(&w.energy_omega_squared),
            value: c.estimate,
            determinant_method: c.exact,
            relative_error: c.error(),
            bound: "upper",
            bound_holds: c.bound_holds(false),
            dunkerley: dunkerley_part(&w.dunkerley, &Compared::new(a, &w.dunkerley.omega_squared)),
        }
    });
}
