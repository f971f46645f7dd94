//! The JSON solution document (schema `mdof.solution/2`): every key always present, null
//! where a value is not available for the problem, with a note in `notes` for each null a
//! reader would expect filled. Exact values are strings in the problem-file syntax. The
//! document is assembled here from every step's fragment (`steps::Fragments`), in the
//! schema's order of the keys, and its JSON Schema generated from the same types.

use super::document::Document;
use super::note::{Note, NoteCode};
use super::steps::{self, large, Fragments};
use super::steps::{beam, checks, damping, element_energies, energies, equilibrium};
use super::steps::{dunkerley, rayleigh, whirling};
use super::steps::{free_response, frequencies, frequency_equation, given, influence, iteration};
use super::steps::{lagrange, matrix_form, modal, mode_shapes, newton, one_degree, response};
use super::steps::{routes, sketch, speed, statement};
use mdof_analysis::Analysis;
use mdof_input::dimensions::WarningKind;
use schemars::JsonSchema;
use serde::Serialize;

pub(crate) const SCHEMA: &str = "mdof.solution/2";

/// The document: every step's fragment (its keys, flattened) in the order of the keys,
/// which is the schema's; steps without keys of their own are placed where theirs would
/// be. The energies come before the elements, and the beam after the equilibrium, unlike
/// the order of the blocks.
#[derive(Serialize, JsonSchema)]
pub(crate) struct Solution {
    /// `mdof.solution/2`.
    schema: &'static str,
    #[serde(flatten)]
    statement: statement::Fragment,
    #[serde(flatten)]
    energies: energies::Fragment,
    #[serde(flatten)]
    element_energies: element_energies::Fragment,
    #[serde(flatten)]
    sketch: sketch::Fragment,
    #[serde(flatten)]
    given: given::Fragment,
    #[serde(flatten)]
    newton: newton::Fragment,
    #[serde(flatten)]
    influence: influence::Fragment,
    #[serde(flatten)]
    routes: routes::Fragment,
    #[serde(flatten)]
    lagrange: lagrange::Fragment,
    #[serde(flatten)]
    equilibrium: equilibrium::Fragment,
    #[serde(flatten)]
    beam: beam::Fragment,
    #[serde(flatten)]
    matrix_form: matrix_form::Fragment,
    #[serde(flatten)]
    one_degree: one_degree::Fragment,
    #[serde(flatten)]
    frequency_equation: frequency_equation::Fragment,
    #[serde(flatten)]
    frequencies: frequencies::Fragment,
    #[serde(flatten)]
    mode_shapes: mode_shapes::Fragment,
    #[serde(flatten)]
    modal: modal::Fragment,
    #[serde(flatten)]
    damping: damping::Fragment,
    #[serde(flatten)]
    free_response: free_response::Fragment,
    #[serde(flatten)]
    response: response::Fragment,
    #[serde(flatten)]
    speed: speed::Fragment,
    #[serde(flatten)]
    iteration: iteration::Fragment,
    #[serde(flatten)]
    dunkerley: dunkerley::Fragment,
    #[serde(flatten)]
    rayleigh: rayleigh::Fragment,
    #[serde(flatten)]
    whirling: whirling::Fragment,
    #[serde(flatten)]
    checks: checks::Fragment,
    /// The sparse solution of a model given by Matrix Market files; null otherwise.
    sparse: Option<large::SparseJson>,
    /// Why values a reader would expect are null or qualified.
    notes: Vec<Note>,
}

/// The solution as a JSON value with every step's part and the document's notes.
pub(crate) fn solution(a: &Analysis, doc: &Document) -> Solution {
    let (fragments, sparse) = steps::json(a);
    // every field named: a step left out of the document does not compile
    let Fragments {
        statement,
        sketch,
        energies,
        given,
        beam,
        newton,
        influence,
        element_energies,
        lagrange,
        routes,
        equilibrium,
        matrix_form,
        one_degree,
        frequency_equation,
        frequencies,
        mode_shapes,
        modal,
        damping,
        free_response,
        response,
        speed,
        iteration,
        dunkerley,
        rayleigh,
        whirling,
        checks,
    } = fragments;
    let mut notes = doc.notes();
    // the input's warnings: in the JSON and on standard error, not in the worked solution
    notes.extend(a.problem().warnings.iter().map(|w| {
        let code = match w.kind {
            WarningKind::NoUnit => NoteCode::NoUnit,
        };
        Note::json_only(code, "parameters", w.message.clone())
    }));
    let mut solution = Solution {
        schema: SCHEMA,
        statement,
        energies,
        element_energies,
        sketch,
        given,
        newton,
        influence,
        routes,
        lagrange,
        equilibrium,
        beam,
        matrix_form,
        one_degree,
        frequency_equation,
        frequencies,
        mode_shapes,
        modal,
        damping,
        free_response,
        response,
        speed,
        iteration,
        dunkerley,
        rayleigh,
        whirling,
        checks,
        sparse,
        notes,
    };
    if let Analysis::Lumped(l) = a {
        let notes = gap_notes(l, &solution);
        solution.notes.extend(notes);
    }
    solution
}

/// The keys whose null or empty list is not a missing quantity, each with why: a section
/// or a key that exists only for some inputs (the schema says "null for ..."), or a list
/// whose emptiness is the answer. Every other null and empty list of a quantity has a note
/// at its bare dotted path (list indices dropped), a parent of it, or the empty path (the
/// whole document). The keys under `elements`, `beam` and `sparse` echo the input.
pub const NOT_A_GAP: &[(&str, &str)] = &[
    ("description", "as given: a problem without a description"),
    (
        "parameters",
        "as given: a problem in numbers has no parameters",
    ),
    (
        "parameters.value",
        "as given: a parameter declared without a value",
    ),
    ("parameters.unit", "as given: a value without a unit"),
    ("parameters.description", "as given"),
    ("parameters.expression", "only for a derived parameter"),
    ("energies", "only for energies or elements"),
    ("energies.dissipation", "as given: no dissipation function"),
    ("energies.forces", "as given: no forces"),
    ("second_order_energies", "only for energies"),
    ("equilibrium", "only for energies"),
    ("elements", "only for [elements]"),
    ("newton", "only for [elements]"),
    ("stiffness_influence", "only for [elements]"),
    ("damping_influence", "only for [elements] with dampers"),
    ("routes_agree", "only for [elements]"),
    ("beam", "only for [beam]"),
    ("flexibility_matrix", "only for flexibility or beam input"),
    ("sparse", "only for a model given by files"),
    ("mode_shapes.at_outputs", "only for a model given by files"),
    (
        "mode_shapes.nodes",
        "the answer: a rigid-body mode (null) or a mode without a node (empty)",
    ),
    (
        "mode_shapes.nodes.position",
        "a node of a chain is placed by `after` and `fraction`",
    ),
    (
        "mode_shapes.nodes.after",
        "a node on a rigid body's line is placed by `position`",
    ),
    (
        "mode_shapes.nodes.fraction",
        "a node on a rigid body's line is placed by `position`",
    ),
    ("damping", "only for a damped system"),
    ("free_response", "only for [initial]"),
    ("response", "only for [response] or harmonic forces"),
    (
        "response.forcing_frequency_exact",
        "only for harmonic forces",
    ),
    (
        "response.frequencies.exact",
        "only for a list of frequencies",
    ),
    (
        "response.base_excitation",
        "only for base motions: empty without one",
    ),
    (
        "response.time_response",
        "only at a single forcing frequency: empty otherwise",
    ),
    ("operating_speed", "only for [solve] operating_speed"),
    ("matrix_iteration", "only when asked for"),
    ("matrix_iteration.shift", "only for a shifted iteration"),
    (
        "matrix_iteration.tolerance",
        "null for a fixed number of iterations",
    ),
    (
        "matrix_iteration.fixed_iterations",
        "null for an iteration to a tolerance",
    ),
    ("dunkerley", "only when asked for"),
    ("rayleigh", "only when asked for"),
    ("whirling", "only when asked for"),
    (
        "stability.unstable_modes",
        "the answer: empty when none is unstable",
    ),
    (
        "stability.growing_damped_modes",
        "the answer: empty when none grows",
    ),
    (
        "natural_frequencies.growth_rate",
        "only for an unstable mode",
    ),
    (
        "natural_frequencies.group",
        "only for a repeated eigenvalue",
    ),
    (
        "natural_frequencies.group_coefficient",
        "only for a repeated eigenvalue",
    ),
    (
        "free_response.modes.damped_rad_per_s",
        "only for a damped oscillating mode",
    ),
    (
        "free_response.modes.rate",
        "only for a damped or diverging mode",
    ),
];

/// Whether a bare dotted path is one of `NOT_A_GAP` or echoes the input.
pub fn not_a_gap(path: &str) -> bool {
    NOT_A_GAP.iter().any(|(k, _)| *k == path)
        || ["elements.", "beam.", "sparse."]
            .iter()
            .any(|s| path.starts_with(s))
}

/// Every null and empty list of a document (outside `notes`) that is a quantity
/// (`not_a_gap` false) and that no note explains: a note explains a path when its `path`
/// is the path, a parent of it, or empty. In the order of the document, each path once.
pub fn unexplained(v: &serde_json::Value) -> Vec<String> {
    let notes: Vec<&str> = v["notes"]
        .as_array()
        .map(|n| n.iter().filter_map(|n| n["path"].as_str()).collect())
        .unwrap_or_default();
    let mut out = Vec::new();
    walk(v, &mut Vec::new(), &mut out);
    let mut seen = std::collections::HashSet::new();
    out.retain(|p| !not_a_gap(p) && !explains(&notes, p) && seen.insert(p.clone()));
    out
}

/// A note at `path`, a parent of it, or the whole document.
fn explains(notes: &[&str], path: &str) -> bool {
    notes.iter().any(|n| {
        n.is_empty() || *n == path || (path.starts_with(n) && path[n.len()..].starts_with('.'))
    })
}

/// The bare dotted paths of every null and empty list.
fn walk(v: &serde_json::Value, path: &mut Vec<String>, out: &mut Vec<String>) {
    use serde_json::Value;
    match v {
        Value::Null => out.push(path.join(".")),
        Value::Array(items) => {
            if items.is_empty() {
                out.push(path.join("."));
            }
            items.iter().for_each(|x| walk(x, path, out));
        }
        Value::Object(map) => {
            for (k, x) in map {
                if path.is_empty() && k == "notes" {
                    continue;
                }
                path.push(k.clone());
                walk(x, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

/// The JSON's own notes: for each null or empty list that the worked solution's notes do
/// not explain, the reason the analysis gives (`steps::gaps::explain`).
fn gap_notes(l: &mdof_analysis::Lumped, solution: &Solution) -> Vec<Note> {
    let Ok(v) = serde_json::to_value(solution) else {
        return Vec::new();
    };
    let mut paths: Vec<String> = Vec::new();
    let mut out = Vec::new();
    for p in unexplained(&v) {
        let covered: Vec<&str> = paths.iter().map(String::as_str).collect();
        if explains(&covered, &p) {
            continue;
        }
        if let Some((code, path, message)) = steps::gaps::explain(l, &p) {
            paths.push(path.clone());
            out.push(Note::json_only(code, path, message));
        }
    }
    out
}

/// The JSON text, pretty-printed, with a final newline.
pub fn render(a: &Analysis, doc: &Document) -> String {
    let mut s = serde_json::to_string_pretty(&solution(a, doc))
        .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
    s.push('\n');
    s
}

/// Every key of every object is always present (null where not available), and no other.
fn every_key_required(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(map) => {
            if let Some(serde_json::Value::Object(props)) = map.get("properties") {
                let keys: Vec<serde_json::Value> = props
                    .keys()
                    .map(|k| serde_json::Value::String(k.clone()))
                    .collect();
                map.insert("required".into(), serde_json::Value::Array(keys));
                map.insert(
                    "additionalProperties".into(),
                    serde_json::Value::Bool(false),
                );
            }
            for (_, x) in map.iter_mut() {
                every_key_required(x);
            }
        }
        serde_json::Value::Array(items) => items.iter_mut().for_each(every_key_required),
        _ => {}
    }
}

/// The JSON Schema (draft 2020-12) of the solution document.
pub fn schema() -> String {
    let mut v = serde_json::to_value(schemars::schema_for!(Solution)).unwrap_or_default();
    every_key_required(&mut v);
    if let Some(map) = v.as_object_mut() {
        map.insert(
            "$id".into(),
            "https://mdof.example/schema/solution-2.json".into(),
        );
        map.insert("title".into(), SCHEMA.into());
        map.insert(
            "description".into(),
            "The worked solution of a problem, as `mdof solve FILE --format json` writes it. Exact values are strings in the problem-file syntax; null means not available for this problem (see `notes`), never NaN.".into(),
        );
    }
    if let Some(schema) = v.pointer_mut("/properties/schema") {
        *schema = serde_json::json!({
            "const": SCHEMA,
            "description": "The schema's name and version: `mdof.solution/2`."
        });
    }
    let mut s = serde_json::to_string_pretty(&v).unwrap_or_default();
    s.push('\n');
    s
}
