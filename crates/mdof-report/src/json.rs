//! The JSON solution document (schema `mdof.solution/2`): every key always present, null
//! where a value is not available for the problem, with a note in `notes` for each null a
//! reader would expect filled. Exact values are strings in the problem-file syntax.

use super::document::Document;
use super::note::{Note, NoteCode};
use super::steps::{self, beam, checks, damping, energies, equilibrium, estimates, frequencies};
use super::steps::{frequency_equation, iteration, lagrange, modal, mode_shapes, speed, statement};
use super::steps::{influence, newton, sketch};
use mdof_analysis::Analysis;
use mdof_input::dimensions::WarningKind;
use schemars::JsonSchema;
use serde::Serialize;

pub(crate) const SCHEMA: &str = "mdof.solution/2";

#[derive(Serialize, JsonSchema, Default)]
pub(crate) struct Solution {
    /// `mdof.solution/2`.
    pub(crate) schema: &'static str,
    pub(crate) title: String,
    pub(crate) description: Option<String>,
    pub(crate) coordinates: Vec<String>,
    pub(crate) parameters: Vec<statement::ParameterJson>,
    /// The energies and forces as typed (for `[elements]`: as the elements imply them, as
    /// Lagrange's equation takes them); null for matrix and beam input.
    pub(crate) energies: Option<energies::EnergiesJson>,
    /// The element network as given, for `[elements]` input; null otherwise.
    pub(crate) elements: Option<sketch::ElementsJson>,
    /// Newton's second law per coordinate, in the order of `coordinates`, for `[elements]`
    /// input; null otherwise.
    pub(crate) newton: Option<Vec<newton::NewtonJson>>,
    /// The stiffness influence coefficients, one entry per column of K, for `[elements]`
    /// input; null otherwise.
    pub(crate) stiffness_influence: Option<Vec<influence::InfluenceJson>>,
    /// The damping influence coefficients, one entry per column of C, for `[elements]`
    /// input with dampers; null otherwise.
    pub(crate) damping_influence: Option<Vec<influence::InfluenceJson>>,
    /// Newton's law and the influence coefficients agree with Lagrange's equation (checked
    /// exactly), for `[elements]` input; null otherwise.
    pub(crate) routes_agree: Option<bool>,
    /// Lagrange's equation term by term, per coordinate; null for matrix and beam input.
    pub(crate) lagrange: Option<Vec<lagrange::LagrangeJson>>,
    /// The static equilibrium, in coordinate order; null for matrix and beam input.
    pub(crate) equilibrium: Option<Vec<equilibrium::EquilibriumJson>>,
    /// For energies that are not quadratic: their second-order forms; null otherwise.
    pub(crate) second_order_energies: Option<equilibrium::QuadraticJson>,
    /// The beam model, for `[beam]` input; null otherwise.
    pub(crate) beam: Option<beam::BeamJson>,
    pub(crate) mass_matrix: Vec<Vec<String>>,
    pub(crate) stiffness_matrix: Vec<Vec<String>>,
    pub(crate) damping_matrix: Vec<Vec<String>>,
    /// The flexibility matrix, where the problem gives one or is a beam; null otherwise.
    pub(crate) flexibility_matrix: Option<Vec<Vec<String>>>,
    pub(crate) forces: Vec<String>,
    /// `lhs = rhs` per coordinate, in the problem-file syntax.
    pub(crate) equations_of_motion: Vec<String>,
    pub(crate) characteristic_polynomial: Option<frequency_equation::CharacteristicJson>,
    /// One per mode, in ascending order.
    pub(crate) eigenvalues: Vec<frequencies::EigenvalueJson>,
    pub(crate) natural_frequencies: Vec<frequencies::FrequencyJson>,
    /// Whether the equilibrium is stable, and which modes are not.
    pub(crate) stability: Option<frequencies::StabilityJson>,
    pub(crate) mode_shapes: Option<mode_shapes::ModeShapesJson>,
    /// The diagonal of Phi^T M Phi with the numeric modes; null without numbers.
    pub(crate) modal_mass: Option<Vec<f64>>,
    pub(crate) modal_stiffness: Option<Vec<f64>>,
    /// The diagonal of Phi^T M Phi with the exact modes; null unless every mode is exact.
    pub(crate) modal_mass_exact: Option<Vec<String>>,
    pub(crate) modal_stiffness_exact: Option<Vec<String>>,
    pub(crate) modal_forces: Option<modal::ModalForcesJson>,
    /// `M_r*p_r'' + K_r*p_r = F_r` per mode; null without exact or numeric modes.
    pub(crate) modal_equations: Option<Vec<String>>,
    pub(crate) orthogonality_residual: Option<modal::ResidualJson>,
    /// Damped free vibration, when the damping is not zero; null otherwise.
    pub(crate) damping: Option<damping::DampingJson>,
    /// The free response from the initial conditions of `[initial]`; null otherwise.
    pub(crate) free_response: Option<steps::free_response::FreeResponseJson>,
    /// The forced response (`[response]`, or harmonic forces in `[forces]`); null otherwise.
    pub(crate) response: Option<steps::response::ResponseJson>,
    pub(crate) operating_speed: Option<speed::SpeedJson>,
    pub(crate) matrix_iteration: Option<iteration::IterationJson>,
    pub(crate) dunkerley: Option<estimates::DunkerleyJson>,
    pub(crate) rayleigh: Option<estimates::RayleighJson>,
    pub(crate) whirling: Option<estimates::WhirlingJson>,
    pub(crate) self_check: Option<checks::SelfCheckJson>,
    /// The sparse solution of a model given by Matrix Market files; null otherwise.
    pub(crate) sparse: Option<steps::large::SparseJson>,
    /// Why values a reader would expect are null or qualified.
    pub(crate) notes: Vec<Note>,
}

/// The solution as a JSON value with every step's part and the document's notes.
pub(crate) fn solution(a: &Analysis, doc: &Document) -> Solution {
    let mut out = Solution {
        schema: SCHEMA,
        ..Default::default()
    };
    for step in steps::QUESTION.iter().chain(steps::SOLUTION) {
        steps::json(*step, a, &mut out);
    }
    out.notes = doc.notes();
    // the input's warnings: in the JSON and on standard error, not in the worked solution
    out.notes.extend(a.problem().warnings.iter().map(|w| {
        let code = match w.kind {
            WarningKind::NoUnit => NoteCode::NoUnit,
        };
        Note::new(code, "parameters", w.message.clone())
    }));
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
        *schema = serde_json::json!({ "const": SCHEMA });
    }
    let mut s = serde_json::to_string_pretty(&v).unwrap_or_default();
    s.push('\n');
    s
}
