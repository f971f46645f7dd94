//! The reasons several steps share for what the JSON leaves null, so that every null a
//! reader would expect filled has a note at its path: the parameters without a value (one
//! note for the whole document), and the exact quantities built from modes that have no
//! closed form. A step that owns the reason emits the note; these functions say which keys
//! of the other steps it explains.

use crate::block::{remark, Block};
use crate::note::NoteCode;
use mdof_algebra::calculus::substitute;
use mdof_algebra::RatFunc;
use mdof_analysis::Lumped;

/// The parameters without a value that the expressions name once every value (through its
/// chain of definitions) is substituted, by name, in order.
pub(crate) fn unvalued<'a>(a: &Lumped, exprs: impl IntoIterator<Item = &'a RatFunc>) -> Vec<String> {
    let mut names: Vec<String> = exprs
        .into_iter()
        .flat_map(|x| substitute(x, &a.values.exact).symbols())
        .filter(|v| !v.is_numeric())
        .filter_map(|v| v.symbol_name().map(|s| s.to_string()))
        .filter(|n| a.problem.parameter(n).is_some())
        .collect();
    names.sort();
    names.dedup();
    names
}

/// Names as prose: `c`, `c and k`, `c, k and m`.
pub(crate) fn names(list: &[String]) -> String {
    let quoted: Vec<String> = list.iter().map(|n| n.to_string()).collect();
    match quoted.as_slice() {
        [] => String::new(),
        [one] => one.clone(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

/// The note for the whole document (`path` empty) when M or K names a parameter without a
/// value: nothing that depends on them has numbers.
pub(crate) fn no_values(a: &Lumped) -> Option<Block> {
    if a.numeric {
        return None;
    }
    let lin = &a.system.linear;
    let missing = unvalued(a, lin.mass.to_rows_ref().into_iter().chain(lin.stiffness.to_rows_ref()));
    let which = if missing.is_empty() {
        "Some parameters have no value".to_string()
    } else if missing.len() == 1 {
        format!("The parameter {} has no value", missing[0])
    } else {
        format!("The parameters {} have no value", names(&missing))
    };
    Some(remark(
        NoteCode::NoValues,
        &[""],
        format!("{which}, so the solution is exact in the parameters and nothing that depends on them is given in numbers."),
    ))
}

/// The exact quantities built from the exact mode shapes that are null: the modal masses,
/// stiffnesses and forces, the modal damping matrix, the exact checks of orthogonality and
/// the free response's modal amplitudes.
pub(crate) fn from_exact_shapes(a: &Lumped) -> Vec<&'static str> {
    let mut out = Vec::new();
    if a.exact_modal.is_none() && !super::one_degree::applies(a) {
        out.extend(["modal_mass_exact", "modal_stiffness_exact", "modal_forces.exact"]);
        if !a.modes.is_empty() && !a.modes.iter().all(|x| x.shape.numeric.is_some()) {
            out.push("modal_equations");
        }
    }
    if a.damping.as_ref().is_some_and(|d| d.modal_exact.is_none()) {
        out.push("damping.modal_damping_matrix_exact");
    }
    if a.checks.exact_orthogonal.is_none() {
        out.push("self_check.exact_orthogonal");
    }
    if a.free.as_ref().is_some_and(|f| f.modal_exact.is_none()) {
        out.push("free_response.modal_exact");
    }
    out
}

/// The exact quantities that a mode without a closed form leaves null: its eigenvalue,
/// frequency and shape (in the parameters, and at the values where those have none
/// either), and what is built from the exact shapes.
pub(crate) fn from_closed_forms(a: &Lumped) -> Vec<&'static str> {
    let mut out = Vec::new();
    let modes = &a.modes;
    if modes.iter().any(|x| x.eigenvalue.symbolic.is_none()) {
        out.extend(["eigenvalues.exact", "natural_frequencies.exact"]);
    }
    if modes.iter().any(|x| x.shape.symbolic.is_none()) {
        out.push("mode_shapes.exact");
    }
    if modes.iter().any(|x| x.unit_shape.is_none()) {
        out.push("mode_shapes.unit");
    }
    if a.numeric && modes.iter().any(|x| x.eigenvalue.at_values.is_none()) {
        out.push("eigenvalues.exact_value");
    }
    if a.numeric && modes.iter().any(|x| x.shape.at_values.is_none()) {
        out.push("mode_shapes.exact_value");
    }
    let any_exact = modes
        .iter()
        .any(|x| x.shape.symbolic.is_some() || x.shape.at_values.is_some());
    if !any_exact {
        out.push("self_check.exact_modes_verified");
    }
    if a.numeric && a.checks.exact_vs_numeric.is_none() {
        out.push("self_check.exact_vs_numeric");
    }
    out.extend(from_exact_shapes(a));
    out
}
