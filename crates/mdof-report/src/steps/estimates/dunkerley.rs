//! Dunkerley's estimate of the fundamental frequency: the trace of the dynamic matrix
//! a M, a lower bound, checked against the determinant method.

use super::{compared_blocks, sum_shown, Compared, Shown};
use crate::block::{m, para, t, Block, Line};
use crate::math::{frac, named_matrix, op, row, sup, text, Math, Op};
use crate::steps::{list, s, Context};
use mdof_analysis::Lumped;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `dunkerley`: Dunkerley's lower bound on omega_k^2 (k = `mode`, the first elastic mode).
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct DunkerleyJson {
    /// The mode (1-based) whose omega^2 it bounds: the first elastic one.
    pub mode: usize,
    /// The rigid-body modes swept out of D first (a free system).
    pub rigid_swept: usize,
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
        mode: c.mode + 1,
        rigid_swept: d.rigid_swept,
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
        return super::not_applicable(a, cx, "dunkerley", "Dunkerley's estimate");
    };
    let c = Compared::bounding(a, &d.omega_squared, &d.bounds);
    let mut parts: Vec<&mdof_algebra::RatFunc> = d.terms.iter().collect();
    parts.extend([&d.trace, &d.omega_squared]);
    let shown = Shown::of(a, &parts);
    let mut out = vec![Block::Heading(cx.sub(), "Dunkerley's estimate".into())];
    if d.rigid_swept > 0 {
        out.push(para(vec![t(format!(
            "The system is free ({} rigid-body mode{}, K singular), so D is formed with the rigid-body modes swept out, as matrix iteration does: D = (K + sum M u_r u_r^T M/(u_r^T M u_r))^-1 M S with the sweeping matrix S = I - sum u_r u_r^T M/(u_r^T M u_r). Then D u_r = 0 and D X = X/omega^2 for each elastic mode, and the trace bounds the first elastic mode, omega_{}.",
            d.rigid_swept,
            if d.rigid_swept == 1 { "" } else { "s" },
            d.rigid_swept + 1
        ))]));
    }
    out.extend([
        para(vec![
            t("The trace of the dynamic matrix "),
            m(match (d.rigid_swept > 0, a.system.flexibility.is_some()) {
                (true, _) => named_matrix("D"),
                (false, true) => row(vec![
                    named_matrix("D"),
                    op(Op::Eq),
                    named_matrix("a"),
                    named_matrix("M"),
                ]),
                (false, false) => row(vec![
                    named_matrix("D"),
                    op(Op::Eq),
                    sup(named_matrix("K"), Math::Int(-1)),
                    named_matrix("M"),
                ]),
            }),
            t(" sums the inverse squared frequencies of each mass alone, so"),
        ]),
        Block::Display(vec![
            Line {
                lhs: frac(Math::Int(1), c.label()),
                chain: vec![
                    (Op::Approx, row(vec![text("tr"), named_matrix("D")])),
                    (Op::Eq, sum_shown(a, shown, &d.terms)),
                ],
            },
            Line {
                lhs: Math::Text(String::new()),
                chain: vec![(Op::Eq, shown.math(a, &d.trace))],
            },
        ]),
    ]);
    out.extend(shown.note(
        &[
            "dunkerley.terms",
            "dunkerley.trace",
            "dunkerley.omega_squared",
        ],
        "Dunkerley's estimate",
    ));
    out.extend(compared_blocks(
        c.label(),
        shown.math(a, &d.omega_squared),
        &c,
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
            .map(|d| part(d, &Compared::bounding(a, &d.omega_squared, &d.bounds))),
    }
}
