//! Rayleigh's estimate of the fundamental frequency: the quotient of a trial vector, an
//! upper bound, checked against the determinant method.

use super::{compared_blocks, Compared};
use crate::block::{para, t, Block, Line};
use crate::math::{
    exact, frac, indexed, named_matrix, named_vector, row, sup, transpose, Math, Op,
};
use crate::steps::{list, s, Context};
use mdof_analysis::Lumped;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `rayleigh`: Rayleigh's quotient, an upper bound on omega_1.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct RayleighJson {
    /// The trial vector u, exactly, one entry per coordinate.
    pub trial: Vec<String>,
    /// The trial is the static deflection under the weights m_i g.
    pub static_deflection: bool,
    /// u^T K u.
    pub stiffness_form: String,
    /// u^T M u.
    pub mass_form: String,
    /// u^T K u / u^T M u: the estimate of omega_1^2, exactly (an upper bound).
    pub omega_squared: String,
    /// The estimate of omega_1^2 in (rad/s)^2 (a square, unlike `relative_error`, which is
    /// on omega); null without values.
    pub value: Option<f64>,
    /// omega_1^2 by the determinant method, in (rad/s)^2; null without values.
    pub determinant_method: Option<f64>,
    /// (omega_estimate - omega_1) / omega_1, signed, on omega (not omega^2); null without
    /// values.
    pub relative_error: Option<f64>,
    /// Always `upper`.
    pub bound: String,
    /// The estimate is above the determinant method's omega_1, as an upper bound must be;
    /// null without values.
    pub bound_holds: Option<bool>,
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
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

/// Rayleigh's estimate in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// Rayleigh's quotient, an upper bound on omega_1 (`[solve] methods`); null unless
    /// asked for.
    pub rayleigh: Option<RayleighJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let rayleigh = a.methods.rayleigh.as_ref().map(|r| {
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
            bound: "upper".to_string(),
            bound_holds: c.bound_holds(false),
        }
    });
    Fragment { rayleigh }
}
