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
pub(crate) fn unvalued<'a>(
    a: &Lumped,
    exprs: impl IntoIterator<Item = &'a RatFunc>,
) -> Vec<String> {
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
    let missing = unvalued(
        a,
        lin.mass
            .to_rows_ref()
            .into_iter()
            .chain(lin.stiffness.to_rows_ref())
            .chain(lin.damping.to_rows_ref())
            .chain(lin.forces.iter()),
    );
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
        out.extend([
            "modal_mass_exact",
            "modal_stiffness_exact",
            "modal_forces.exact",
        ]);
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

// ------------------------------------------------------------ the JSON's own notes

/// Why a null or an empty list of the JSON that no note of the worked solution explains is
/// so: the code, the path the note is for (the key or a parent of it) and the message; None
/// for a path this function does not know (the contract's test then fails).
pub(crate) fn explain(a: &Lumped, path: &str) -> Option<(NoteCode, String, String)> {
    let at = |code, message: String| Some((code, path.to_string(), message));
    let head = path.split('.').next().unwrap_or_default();
    match head {
        "parameters" => parameters(a, path),
        "characteristic_polynomial" if path == "characteristic_polynomial.at_values" => at(
            NoteCode::NotApplicable,
            "The frequency equation names no parameter: at the values it is `expanded` itself."
                .into(),
        ),
        "matrix_iteration" => iteration(a, path),
        "damping" => missing_values(a, path, "the damping's numbers"),
        "response" => super::gaps_response::explain(a, path),
        _ => None,
    }
}

/// The notes of the parameters: those without a value, and SI units not known.
fn parameters(a: &Lumped, path: &str) -> Option<(NoteCode, String, String)> {
    let p = &a.problem;
    match path {
        "parameters.exact" | "parameters.numeric" => {
            let none: Vec<String> = p
                .parameters
                .iter()
                .filter(|x| !a.values.numeric.contains_key(&x.var))
                .map(|x| x.name.clone())
                .collect();
            let (verb, what) = if none.len() == 1 {
                ("has", "it is a symbol")
            } else {
                ("have", "they are symbols")
            };
            Some((
                NoteCode::NoValues,
                "parameters".into(),
                format!("{} {verb} no value: {what} in the solution (an input such as a base motion or a force amplitude, or a parameter left symbolic).", names(&none)),
            ))
        }
        "parameters.si_unit" => {
            let message = if p.parameters.iter().any(|x| x.unit.is_some()) {
                let unknown: Vec<String> = p
                    .parameters
                    .iter()
                    .filter(|x| x.unit.is_none() && x.dimension.is_none())
                    .map(|x| x.name.clone())
                    .collect();
                format!(
                    "The problem does not fix the dimension of {}, so its SI unit is not known.",
                    names(&unknown)
                )
            } else {
                "No parameter has a unit, so the problem's dimensions are not checked and no SI unit is known: numbers are read in SI.".to_string()
            };
            Some((NoteCode::NotApplicable, path.into(), message))
        }
        _ => None,
    }
}

/// The notes of matrix iteration: what the first run and an iteration to a tolerance
/// leave out.
fn iteration(a: &Lumped, path: &str) -> Option<(NoteCode, String, String)> {
    let it = a.methods.iteration.as_ref()?;
    let tolerance = it.fixed.is_none();
    let message = match path {
        "matrix_iteration.runs.sweeping_matrix" => {
            if tolerance {
                "The first run has nothing to sweep out; an iteration to a tolerance sweeps in numbers (`sweeping_matrix_values`)."
            } else {
                "The first run (or the first past the rigid-body modes) has nothing to sweep out."
            }
        }
        "matrix_iteration.runs.sweeping_matrix_values" => {
            if a.numeric {
                "The first run (or the first past the rigid-body modes) has nothing to sweep out."
            } else {
                return missing_values(a, path, "the sweeping matrices in numbers");
            }
        }
        "matrix_iteration.runs.omega_squared_exact" if tolerance => {
            return Some((
                NoteCode::NotRequested,
                path.into(),
                "An iteration to a tolerance is worked in numbers: its estimates have no exact form (give `iterations` for an exact one).".into(),
            ))
        }
        _ => return None,
    };
    Some((NoteCode::NotApplicable, path.into(), message.into()))
}

/// A `no_values` note naming the parameters of M, C, K and f without a value, when some
/// have none.
pub(crate) fn missing_values(
    a: &Lumped,
    path: &str,
    what: &str,
) -> Option<(NoteCode, String, String)> {
    let lin = &a.system.linear;
    let rows = lin
        .mass
        .to_rows_ref()
        .into_iter()
        .chain(lin.stiffness.to_rows_ref())
        .chain(lin.damping.to_rows_ref())
        .chain(lin.forces.iter());
    let missing = unvalued(a, rows);
    if missing.is_empty() {
        return None;
    }
    let verb = if missing.len() == 1 { "has" } else { "have" };
    Some((
        NoteCode::NoValues,
        path.into(),
        format!(
            "{} {verb} no value, so {what} are not given.",
            names(&missing)
        ),
    ))
}
