//! The energies and generalised forces as typed, in mathematical notation.

use crate::block::{b, para, t, Block, Line};
use crate::math::{sym, Math};
use mdof_analysis::Lumped;
use mdof_input::schema::{Expression, System};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `energies`: T, U, D and the forces as typed.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct EnergiesJson {
    /// T as typed.
    pub kinetic: String,
    /// U as typed.
    pub potential: String,
    /// D as typed, null when there is none.
    pub dissipation: Option<String>,
    /// The generalised forces as typed, one per coordinate (null where none is given).
    pub forces: Vec<Option<String>>,
}

fn typed(e: &Expression) -> Math {
    Math::Typed {
        tree: Box::new(e.tree.clone()),
        text: e.text.clone(),
    }
}

pub(crate) fn blocks(a: &Lumped, _cx: &super::Context) -> Vec<Block> {
    let System::Energies(e) = &a.problem.system else {
        return Vec::new();
    };
    let mut lines = vec![
        Line::eq(sym("T"), typed(&e.kinetic)),
        Line::eq(sym("U"), typed(&e.potential)),
    ];
    if let Some(d) = &e.dissipation {
        lines.push(Line::eq(sym("D"), typed(d)));
    }
    let mut forces = 0;
    for (c, f) in a.problem.coordinates.iter().zip(&e.forces) {
        if let Some(f) = f {
            lines.push(Line::eq(
                Math::Sub(Box::new(sym("Q")), Box::new(sym(&c.name))),
                typed(f),
            ));
            forces += 1;
        }
    }
    let mut parts = vec!["the kinetic energy T", "the potential energy U"];
    if e.dissipation.is_some() {
        parts.push("the dissipation function D");
    }
    if forces > 0 {
        parts.push("the generalised forces Q");
    }
    let last = parts.pop().unwrap_or_default();
    let what = format!("{} and {last}", parts.join(", "));
    let what = format!("{}{}", what[..1].to_uppercase(), &what[1..]);
    vec![
        para(vec![b("Energies."), t(format!(" {what} are"))]),
        Block::Display(lines),
    ]
}

/// The energies in the JSON, for energies as typed and for an element network (whose
/// energies the element energies step shows) alike.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The energies and forces as typed (for `[elements]`: as the elements imply them, as
    /// Lagrange's equation takes them); null for matrix and beam input.
    pub energies: Option<EnergiesJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let typed = match &a.problem.system {
        System::Energies(e) => Some(&**e),
        _ => None,
    };
    let implied = a.system.network.as_ref().map(|net| &net.implied.energies);
    Fragment {
        energies: implied.or(typed).map(|e| EnergiesJson {
            kinetic: e.kinetic.text.clone(),
            potential: e.potential.text.clone(),
            dissipation: e.dissipation.as_ref().map(|d| d.text.clone()),
            forces: e
                .forces
                .iter()
                .map(|f| f.as_ref().map(|f| f.text.clone()))
                .collect(),
        }),
    }
}
