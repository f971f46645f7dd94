//! The JSON solution document (schema `mdof.solution/2`): every key always present, null
//! where a value is not available for the problem, with a note in `notes` for each null a
//! reader would expect filled. Exact values are strings in the problem-file syntax. The
//! document is assembled here from every step's fragment (`steps::Fragments`), in the
//! schema's order of the keys, and its JSON Schema generated from the same types.

mod nulls;

use super::document::Document;
use super::steps::{self, large, Context, Fragments};
use super::steps::{beam, checks, damping, element_energies, energies, equilibrium};
use super::steps::{dunkerley, rayleigh, whirling};
use super::steps::{free_response, frequencies, frequency_equation, given, influence, iteration};
use super::steps::{lagrange, matrix_form, modal, mode_shapes, newton, one_degree, response};
use super::steps::{routes, sketch, speed, statement};
use mdof_analysis::Analysis;
use mdof_input::dimensions::WarningKind;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

// The document's types, public and `Deserialize`, so that a Rust program reads
// `mdof.solution/2` typed: `serde_json::from_str::<mdof_report::json::Solution>(text)`.
pub use super::note::{Note, NoteCode};
pub use super::steps::beam::BeamJson;
pub use super::steps::beam::CoefficientJson;
pub use super::steps::beam::StationJson;
pub use super::steps::checks::SelfCheckJson;
pub use super::steps::damping::ComplexJson;
pub use super::steps::damping::DampedModeJson;
pub use super::steps::damping::DampingJson;
pub use super::steps::energies::EnergiesJson;
pub use super::steps::equilibrium::EquilibriumJson;
pub use super::steps::equilibrium::QuadraticJson;
pub use super::steps::estimates::dunkerley::DunkerleyJson;
pub use super::steps::estimates::rayleigh::RayleighJson;
pub use super::steps::estimates::whirling::WhirlingJson;
pub use super::steps::free_response::FreeModalExactJson;
pub use super::steps::free_response::FreeModeJson;
pub use super::steps::free_response::FreeResponseJson;
pub use super::steps::frequencies::EigenvalueJson;
pub use super::steps::frequencies::FrequencyJson;
pub use super::steps::frequencies::StabilityJson;
pub use super::steps::frequency_equation::CharacteristicJson;
pub use super::steps::frequency_equation::FactorJson;
pub use super::steps::frequency_equation::PolynomialJson;
pub use super::steps::influence::InfluenceJson;
pub use super::steps::iteration::IterateJson;
pub use super::steps::iteration::IterationJson;
pub use super::steps::iteration::RunJson;
pub use super::steps::lagrange::LagrangeJson;
pub use super::steps::large::CheckJson;
pub use super::steps::large::SparseJson;
pub use super::steps::large::SparseResponseJson;
pub use super::steps::modal::ModalForcesJson;
pub use super::steps::modal::ResidualJson;
pub use super::steps::modal::ValueJson;
pub use super::steps::mode_shapes::ModeRowJson;
pub use super::steps::mode_shapes::ModeShapesJson;
pub use super::steps::newton::NewtonForceJson;
pub use super::steps::newton::NewtonJson;
pub use super::steps::nodes::NodeJson;
pub use super::steps::response::json::AmplitudeJson;
pub use super::steps::response::json::AntiResonanceJson;
pub use super::steps::response::json::ExcitationJson;
pub use super::steps::response::json::FrequenciesJson;
pub use super::steps::response::json::FrfJson;
pub use super::steps::response::json::ImpedanceJson;
pub use super::steps::response::json::InputJson;
pub use super::steps::response::json::ModalJson;
pub use super::steps::response::json::ParticipationJson;
pub use super::steps::response::json::PeakJson;
pub use super::steps::response::json::PointJson;
pub use super::steps::response::json::ResponseJson;
pub use super::steps::response::json::TimeResponseJson;
pub use super::steps::sketch::ConnectorJson;
pub use super::steps::sketch::ElementsJson;
pub use super::steps::sketch::ForceJson;
pub use super::steps::sketch::FormulaInputJson;
pub use super::steps::sketch::FormulaJson;
pub use super::steps::sketch::MassJson;
pub use super::steps::speed::SpeedJson;
pub use super::steps::statement::ParameterJson;
/// Each step's part of the document (flattened into [`Solution`]): its keys, as fields.
pub mod fragments {
    pub use crate::steps::beam::Fragment as Beam;
    pub use crate::steps::checks::Fragment as Checks;
    pub use crate::steps::damping::Fragment as Damping;
    pub use crate::steps::element_energies::Fragment as ElementEnergies;
    pub use crate::steps::energies::Fragment as Energies;
    pub use crate::steps::equilibrium::Fragment as Equilibrium;
    pub use crate::steps::estimates::dunkerley::Fragment as Dunkerley;
    pub use crate::steps::estimates::rayleigh::Fragment as Rayleigh;
    pub use crate::steps::estimates::whirling::Fragment as Whirling;
    pub use crate::steps::free_response::Fragment as FreeResponse;
    pub use crate::steps::frequencies::Fragment as Frequencies;
    pub use crate::steps::frequency_equation::Fragment as FrequencyEquation;
    pub use crate::steps::given::Fragment as Given;
    pub use crate::steps::influence::Fragment as Influence;
    pub use crate::steps::iteration::Fragment as Iteration;
    pub use crate::steps::lagrange::Fragment as Lagrange;
    pub use crate::steps::matrix_form::Fragment as MatrixForm;
    pub use crate::steps::modal::Fragment as Modal;
    pub use crate::steps::mode_shapes::Fragment as ModeShapes;
    pub use crate::steps::newton::Fragment as Newton;
    pub use crate::steps::one_degree::Fragment as OneDegree;
    pub use crate::steps::response::json::Fragment as Json;
    pub use crate::steps::routes::Fragment as Routes;
    pub use crate::steps::sketch::Fragment as Sketch;
    pub use crate::steps::speed::Fragment as Speed;
    pub use crate::steps::statement::Fragment as Statement;
}

pub(crate) const SCHEMA: &str = "mdof.solution/2";

/// The document: every step's fragment (its keys, flattened) in the order of the keys,
/// which is the schema's; steps without keys of their own are placed where theirs would
/// be. The energies come before the elements, and the beam after the equilibrium, unlike
/// the order of the blocks.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct Solution {
    /// `mdof.solution/2`.
    pub schema: String,
    /// The keys of the `statement` step, flattened into the document.
    #[serde(flatten)]
    pub statement: statement::Fragment,
    /// The keys of the `energies` step, flattened into the document.
    #[serde(flatten)]
    pub energies: energies::Fragment,
    /// The keys of the `element_energies` step, flattened into the document.
    #[serde(flatten)]
    pub element_energies: element_energies::Fragment,
    /// The keys of the `sketch` step, flattened into the document.
    #[serde(flatten)]
    pub sketch: sketch::Fragment,
    /// The keys of the `given` step, flattened into the document.
    #[serde(flatten)]
    pub given: given::Fragment,
    /// The keys of the `newton` step, flattened into the document.
    #[serde(flatten)]
    pub newton: newton::Fragment,
    /// The keys of the `influence` step, flattened into the document.
    #[serde(flatten)]
    pub influence: influence::Fragment,
    /// The keys of the `routes` step, flattened into the document.
    #[serde(flatten)]
    pub routes: routes::Fragment,
    /// The keys of the `lagrange` step, flattened into the document.
    #[serde(flatten)]
    pub lagrange: lagrange::Fragment,
    /// The keys of the `equilibrium` step, flattened into the document.
    #[serde(flatten)]
    pub equilibrium: equilibrium::Fragment,
    /// The keys of the `beam` step, flattened into the document.
    #[serde(flatten)]
    pub beam: beam::Fragment,
    /// The keys of the `matrix_form` step, flattened into the document.
    #[serde(flatten)]
    pub matrix_form: matrix_form::Fragment,
    /// The keys of the `one_degree` step, flattened into the document.
    #[serde(flatten)]
    pub one_degree: one_degree::Fragment,
    /// The keys of the `frequency_equation` step, flattened into the document.
    #[serde(flatten)]
    pub frequency_equation: frequency_equation::Fragment,
    /// The keys of the `frequencies` step, flattened into the document.
    #[serde(flatten)]
    pub frequencies: frequencies::Fragment,
    /// The keys of the `mode_shapes` step, flattened into the document.
    #[serde(flatten)]
    pub mode_shapes: mode_shapes::Fragment,
    /// The keys of the `modal` step, flattened into the document.
    #[serde(flatten)]
    pub modal: modal::Fragment,
    /// The keys of the `damping` step, flattened into the document.
    #[serde(flatten)]
    pub damping: damping::Fragment,
    /// The keys of the `free_response` step, flattened into the document.
    #[serde(flatten)]
    pub free_response: free_response::Fragment,
    /// The keys of the `response` step, flattened into the document.
    #[serde(flatten)]
    pub response: response::Fragment,
    /// The keys of the `speed` step, flattened into the document.
    #[serde(flatten)]
    pub speed: speed::Fragment,
    /// The keys of the `iteration` step, flattened into the document.
    #[serde(flatten)]
    pub iteration: iteration::Fragment,
    /// The keys of the `dunkerley` step, flattened into the document.
    #[serde(flatten)]
    pub dunkerley: dunkerley::Fragment,
    /// The keys of the `rayleigh` step, flattened into the document.
    #[serde(flatten)]
    pub rayleigh: rayleigh::Fragment,
    /// The keys of the `whirling` step, flattened into the document.
    #[serde(flatten)]
    pub whirling: whirling::Fragment,
    /// The keys of the `checks` step, flattened into the document.
    #[serde(flatten)]
    pub checks: checks::Fragment,
    /// The sparse solution of a model given by Matrix Market files; null otherwise.
    pub sparse: Option<large::SparseJson>,
    /// Why values a reader would expect are null or qualified.
    pub notes: Vec<Note>,
}

/// The solution as a JSON value with every step's part and the document's notes.
pub(crate) fn solution(a: &Analysis, doc: &Document) -> Solution {
    assemble(a, doc.notes())
}

/// The solution of an analysis whose document is not built: the notes are those the
/// document would hold (`document::notes`), so the value is the same as
/// `solution(a, &document::build(a, &Context::default()))`.
pub(crate) fn solution_alone(a: &Analysis) -> Solution {
    assemble(a, super::document::notes(a, &Context::default()))
}

/// Every step's part, the document's notes (`notes`) and the JSON's own.
fn assemble(a: &Analysis, mut notes: Vec<Note>) -> Solution {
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
    // the input's warnings: in the JSON and on standard error, not in the worked solution
    notes.extend(a.problem().warnings.iter().map(|w| {
        let code = match w.kind {
            WarningKind::NoUnit => NoteCode::NoUnit,
        };
        Note::json_only(code, "parameters", w.message.clone())
    }));
    let mut solution = Solution {
        schema: SCHEMA.to_string(),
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
        "a node of a chain of masses (or without values) is placed by `after` and `fraction`",
    ),
    (
        "mode_shapes.nodes.unit",
        "only with a position in a problem with units",
    ),
    ("mode_shapes.nodes.from", "only with a position"),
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
    (
        "matrix_iteration.rigid_modes",
        "the answer: empty when K is not singular",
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
    retain_unexplained(&notes, out)
}

/// The paths of `found` (in order, each once) that are gaps no note at `notes` explains.
fn retain_unexplained(notes: &[&str], mut found: Vec<String>) -> Vec<String> {
    let mut seen = std::collections::HashSet::new();
    found.retain(|p| !not_a_gap(p) && !explains(notes, p) && seen.insert(p.clone()));
    found
}

/// A note at `path`, a parent of it, or the whole document.
fn explains(notes: &[&str], path: &str) -> bool {
    notes.iter().any(|n| {
        n.is_empty() || *n == path || (path.starts_with(n) && path[n.len()..].starts_with('.'))
    })
}

/// The bare dotted paths of every null and empty list.
pub(super) fn walk(v: &serde_json::Value, path: &mut Vec<String>, out: &mut Vec<String>) {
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
    // the paths `unexplained` finds in `serde_json::to_value(solution)`, without the value
    let Some(found) = nulls::paths(solution, "notes") else {
        return Vec::new();
    };
    let notes: Vec<&str> = solution.notes.iter().map(|n| n.path.as_str()).collect();
    let mut paths: Vec<String> = Vec::new();
    let mut out = Vec::new();
    for p in retain_unexplained(&notes, found) {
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
    text(&solution(a, doc))
}

/// The JSON text of an analysis without its document built (the same text as `render`
/// with the document of `Context::default()`): for a caller that wants only the JSON.
pub fn render_alone(a: &Analysis) -> String {
    text(&solution_alone(a))
}

/// A solution pretty-printed, with a final newline.
fn text(solution: &Solution) -> String {
    let mut s = serde_json::to_string_pretty(solution)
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
