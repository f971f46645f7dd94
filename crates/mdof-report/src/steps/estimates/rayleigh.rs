//! Rayleigh's estimate of the fundamental frequency: the quotient of a trial vector, an
//! upper bound, checked against the determinant method.

use super::{compared_blocks, Compared, Shown};
use crate::block::{para, t, Block, Line};
use crate::math::{frac, named_matrix, named_vector, row, transpose, Op};
use crate::steps::{list, s, Context};
use mdof_analysis::Lumped;
use mdof_model::methods::estimates::Rayleigh;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `rayleigh`: Rayleigh's quotient, an upper bound on omega_k^2 (k = `mode`: 1, or the first
/// elastic mode of a free system).
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct RayleighJson {
    /// The trial vector u, exactly, one entry per coordinate.
    pub trial: Vec<String>,
    /// The mode (1-based) whose omega^2 the quotient bounds: the lowest the trial is not
    /// M-orthogonal to.
    pub mode: usize,
    /// The rigid-body modes swept out of the static deflection (a free system).
    pub rigid_swept: usize,
    /// The weights move the free system rigidly only: the trial is D (1, 2, ..., n).
    pub from_ramp: bool,
    /// The trial is the static deflection under the weights m_i g.
    pub static_deflection: bool,
    /// u^T K u.
    pub stiffness_form: String,
    /// u^T M u.
    pub mass_form: String,
    /// u^T K u / u^T M u: the estimate of omega_k^2 (k = `mode`), exactly (an upper bound).
    pub omega_squared: String,
    /// The estimate in (rad/s)^2 (a square, unlike `relative_error`, which is on omega);
    /// null without values.
    pub value: Option<f64>,
    /// omega^2 of the mode it bounds, by the determinant method, in (rad/s)^2; null without
    /// values.
    pub determinant_method: Option<f64>,
    /// (omega_estimate - omega_k) / omega_k, signed, on omega (not omega^2); null without
    /// values.
    pub relative_error: Option<f64>,
    /// Always `upper`.
    pub bound: String,
    /// The estimate is above the determinant method's omega_1, as an upper bound must be;
    /// null without values.
    pub bound_holds: Option<bool>,
}

/// Where the trial comes from.
fn trial_text(r: &Rayleigh) -> String {
    let k = r.rigid_swept;
    let swept = format!(
        "The system is free ({k} rigid-body mode{}), so the static deflection is taken with the rigid-body modes swept out, as matrix iteration does: D = (K + sum M u_r u_r^T M/(u_r^T M u_r))^-1 M S with the sweeping matrix S = I - sum u_r u_r^T M/(u_r^T M u_r)",
        if k == 1 { "" } else { "s" }
    );
    match (r.static_shape, k, r.ramp) {
        (false, _, _) => "With the trial vector".into(),
        (true, 0, _) => "With the static deflection under the weights as the trial shape,".into(),
        (true, _, false) => format!("{swept}, u = D 1. With this trial shape,"),
        (true, _, true) => format!("{swept}. The weights move this system rigidly only (D 1 = 0), so the trial is D applied to the ramp (1, 2, ..., n), one step of matrix iteration from its start for a free system: u = D (1, 2, ..., n). With this trial shape,"),
    }
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(r) = &a.methods.rayleigh else {
        return super::not_applicable(a, cx, "rayleigh", "Rayleigh's estimate");
    };
    let c = Compared::bounding(a, &r.omega_squared, &r.bounds);
    let mut parts: Vec<&mdof_algebra::RatFunc> = r.trial.iter().collect();
    parts.extend([&r.stiffness_form, &r.mass_form, &r.omega_squared]);
    let shown = Shown::of(a, &parts);
    let u = named_vector("u");
    let mut out = vec![
        Block::Heading(cx.sub(), "Rayleigh's estimate".into()),
        para(vec![t(trial_text(r))]),
        Block::Display(vec![Line::eq(u.clone(), shown.tuple(a, &r.trial))]),
        para(vec![t("Rayleigh's quotient gives")]),
        Block::Display(vec![Line {
            lhs: c.label(),
            chain: vec![
                (
                    Op::Approx,
                    frac(
                        row(vec![transpose(u.clone()), named_matrix("K"), u.clone()]),
                        row(vec![transpose(u.clone()), named_matrix("M"), u]),
                    ),
                ),
                (
                    Op::Eq,
                    frac(
                        shown.math(a, &r.stiffness_form),
                        shown.math(a, &r.mass_form),
                    ),
                ),
            ],
        }]),
    ];
    if r.bounds.mode > 0 {
        out.insert(3, para(vec![t(format!(
            "The trial is M-orthogonal to the mode{} below mode {}, so the quotient bounds omega_{}^2 from above.",
            if r.bounds.mode == 1 { "" } else { "s" },
            r.bounds.mode + 1,
            r.bounds.mode + 1
        ))]));
    }
    out.extend(shown.note(
        &[
            "rayleigh.trial",
            "rayleigh.stiffness_form",
            "rayleigh.mass_form",
            "rayleigh.omega_squared",
        ],
        "Rayleigh's quotient",
    ));
    out.extend(compared_blocks(
        c.label(),
        shown.math(a, &r.omega_squared),
        &c,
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
        let c = Compared::bounding(a, &r.omega_squared, &r.bounds);
        RayleighJson {
            mode: r.bounds.mode + 1,
            rigid_swept: r.rigid_swept,
            from_ramp: r.ramp,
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
