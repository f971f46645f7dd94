//! The energies an element network implies, element by element — T from the masses, U
//! from the springs, D from the dampers, Q from the applied forces and the moving grounds —
//! as Lagrange's equation takes them.

use super::Context;
use crate::block::{b, m, para, t, Block, Line};
use crate::math::{sub, sym, Math};
use crate::network;
use mdof_analysis::Lumped;
use mdof_input::schema::System;
use mdof_model::mechanics::elements::EnergyTerm;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A formula mdof writes, as typed.
fn formula(text: &str) -> Math {
    match mdof_algebra::parse::parse(text) {
        Ok(tree) => Math::Typed {
            tree: Box::new(tree),
            text: text.to_string(),
        },
        Err(_) => Math::Text(text.to_string()),
    }
}

/// The sum of energy terms as typed, re-read for its tree.
fn terms_math(terms: &[EnergyTerm]) -> Math {
    let text = if terms.is_empty() {
        "0".to_string()
    } else {
        terms
            .iter()
            .map(|t| t.text.as_str())
            .collect::<Vec<_>>()
            .join(" + ")
    };
    formula(&text)
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let (System::Elements(el), Some(net)) = (&a.problem.system, &a.system.network) else {
        return Vec::new();
    };
    let imp = &net.implied;
    let e = &imp.energies;
    let mut out = vec![
        Block::Heading(cx.sub(), "Energies of the elements".into()),
        para(vec![
            t("Each mass m moving with q adds "),
            m(formula("1/2*m*q'^2")),
            t(" to the kinetic energy, each spring k stretched by d adds "),
            m(formula("1/2*k*d^2")),
            t(" to the potential energy and each damper c adds "),
            m(formula("1/2*c*d'^2")),
            t(" to the dissipation function; a force at a point that a unit of q moves by a does the virtual work of a generalised force a F on q:"),
        ]),
    ];
    let mut lines = vec![
        Line::eq(sym("T"), terms_math(&imp.kinetic)),
        Line::eq(sym("U"), terms_math(&imp.potential)),
    ];
    if !el.dampers.is_empty() {
        lines.push(Line::eq(sym("D"), terms_math(&imp.dissipation)));
    }
    if !imp.driven {
        for (c, f) in a.problem.coordinates.iter().zip(&e.forces) {
            if let Some(f) = f {
                lines.push(Line::eq(sub(sym("Q"), sym(&c.name)), network::typed(f)));
            }
        }
    }
    out.push(Block::Display(lines));
    if imp.driven {
        let names: Vec<Math> = imp.base_motions.iter().map(sym).collect();
        let mut lead = vec![b("Moving ground."), t(" ")];
        for (k, n) in names.into_iter().enumerate() {
            if k > 0 {
                lead.push(t(", "));
            }
            lead.push(m(n));
        }
        lead.push(t(" is a known function of time, not a coordinate: the terms of U and D that hold it act as forces on the coordinates (k h from a spring, c h' from a damper) and go to the right-hand side. Lagrange's equation is applied to"));
        out.push(para(lead));
        let mut lines = vec![Line::eq(sym("U"), formula(&e.potential.text))];
        if let Some(d) = &e.dissipation {
            lines.push(Line::eq(sym("D"), formula(&d.text)));
        }
        for (c, f) in a.problem.coordinates.iter().zip(&e.forces) {
            if let Some(f) = f {
                lines.push(Line::eq(sub(sym("Q"), sym(&c.name)), network::typed(f)));
            }
        }
        out.push(Block::Display(lines));
    }
    out
}

/// The energies the elements imply are the JSON's `energies`, which the energies step
/// writes for both kinds of input: no keys of its own.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {}

pub(crate) fn json(_: &Lumped) -> Fragment {
    Fragment {}
}
