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
        Note::new(code, "parameters", w.message.clone())
    }));
    Solution {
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
    }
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
        *schema = serde_json::json!({ "const": SCHEMA });
    }
    let mut s = serde_json::to_string_pretty(&v).unwrap_or_default();
    s.push('\n');
    s
}
