//! The check that the three routes to the equations of motion of an element network
//! agree: Newton's second law rearranged, the influence coefficients and Lagrange's
//! equation give the same M, C, K and f (compared exactly when they were derived).

use super::Context;
use crate::block::{b, m, para, t, Block};
use crate::math::{named_matrix, named_vector};
use mdof_analysis::Lumped;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub(crate) fn blocks(a: &Lumped, _cx: &Context) -> Vec<Block> {
    let Some(net) = &a.system.network else {
        return Vec::new();
    };
    let mut items = vec![
        b("The three routes agree."),
        t(" Newton's second law, rearranged, gives the same equations as Lagrange's equation, coefficient by coefficient, and the influence coefficients give the same "),
        m(named_matrix("K")),
    ];
    if !net.influence.damping.is_empty() {
        items.push(t(" and "));
        items.push(m(named_matrix("C")));
    }
    items.push(t(": "));
    items.push(m(named_matrix("M")));
    if !a.system.linear.damping.is_zero() {
        items.push(t(", "));
        items.push(m(named_matrix("C")));
    }
    items.push(t(", "));
    items.push(m(named_matrix("K")));
    items.push(t(" and "));
    items.push(m(named_vector("f")));
    items.push(t(" were compared exactly, term by term."));
    vec![para(items)]
}

/// The routes' agreement in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// Newton's law and the influence coefficients agree with Lagrange's equation (checked
    /// exactly), for `[elements]` input; null otherwise.
    pub routes_agree: Option<bool>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    // reached only when the comparison held: a disagreement stops the analysis
    let routes_agree = a.system.network.as_ref().map(|_| true);
    Fragment { routes_agree }
}
