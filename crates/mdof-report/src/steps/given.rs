//! The matrices a problem gives (mass, stiffness or flexibility, damping), for the question.

use super::{matrix, Context};
use crate::block::{b, para, Block, Line};
use crate::math::named_matrix;
use mdof_analysis::Lumped;
use mdof_input::schema::{StiffnessKind, System};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub(crate) fn blocks(a: &Lumped, _cx: &Context) -> Vec<Block> {
    let System::Matrices(given) = &a.problem.system else {
        return super::beam::question_blocks(a);
    };
    let name = match given.stiffness_kind {
        StiffnessKind::Stiffness => "K",
        StiffnessKind::Flexibility => "a",
    };
    let mut lines = vec![
        Line::eq(named_matrix("M"), matrix(&given.mass.value)),
        Line::eq(named_matrix(name), matrix(&given.stiffness.value)),
    ];
    if let Some(c) = &given.damping {
        lines.push(Line::eq(named_matrix("C"), matrix(&c.value)));
    }
    vec![para(vec![b("Given.")]), Block::Display(lines)]
}

/// The given matrices are in the JSON as `mass_matrix`, `stiffness_matrix`,
/// The given matrices are in the JSON as `mass_matrix`, `stiffness_matrix`,
/// `damping_matrix` and `flexibility_matrix` (the equations step): no keys of its own.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {}

pub(crate) fn json(_: &Lumped) -> Fragment {
    Fragment {}
}
