#![warn(missing_docs)]
//! mdof: exact and numeric vibration analysis of multi-degree-of-freedom systems, with the
//! worked solution a student should see.
//!
//! ```
//! let problem: mdof::Problem = r#"
//! title = "Two masses"
//! coordinates = ["x1", "x2"]
//! [parameters]
//! m = "1 kg"
//! k = "100 N/m"
//! [energies]
//! kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
//! potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2"
//! "#.parse()?;
//! let analysis = mdof::analyse(problem)?;
//! let exact: Vec<String> = analysis.modes().iter()
//!     .filter_map(|m| m.eigenvalue.symbolic.as_ref())
//!     .map(mdof::algebra::print::text)
//!     .collect();
//! assert_eq!(exact, ["k/m", "3*k/m"]);
//! assert_eq!(format!("{:.3}", analysis.modes()[0].omega().unwrap()), "10.000");
//! assert!(mdof::render::text(&analysis, 6).contains("Natural frequencies"));
//! # Ok::<(), mdof::Diagnostic>(())
//! ```
//!
//! A problem built in code, by its energies or its matrices:
//!
//! ```
//! let problem = mdof::Problem::builder("Two masses")
//!     .coordinates(["x1", "x2"])
//!     .parameter("m", "2 kg")
//!     .parameter("k", "1 kN/m")
//!     .energies(
//!         "1/2*m*x1'^2 + 1/2*m*x2'^2",
//!         "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2",
//!     )
//!     .build()?;
//! let analysis = mdof::analyse(problem)?;
//! assert_eq!(format!("{:.4}", analysis.modes()[0].omega().unwrap()), "22.3607");
//!
//! let matrices = mdof::Problem::builder("The same by its matrices")
//!     .parameter("m", "2 kg")
//!     .parameter("k", "1 kN/m")
//!     .mass_matrix([["m", "0"], ["0", "m"]])
//!     .stiffness_matrix([["2*k", "-k"], ["-k", "2*k"]])
//!     .build()?;
//! assert_eq!(mdof::analyse(matrices)?.modes()[1].eigenvalue.numeric, Some(1500.0));
//! # Ok::<(), mdof::Diagnostic>(())
//! ```
//!
//! Every section has typed calls (a beam, an element network, the methods, the response;
//! see [`builder`]), and an error names the builder call and the key, never a file:
//!
//! ```
//! use mdof::builder::{Beam, Support};
//! let shaft = mdof::Problem::builder("Shaft with two rotors")
//!     .parameter("EI", "50 kN m^2")
//!     .parameter("L", "1 m")
//!     .parameter("m", "10 kg")
//!     .beam(Beam::new(Support::SimplySupported, "L", "EI").mass("L/3", "m").mass("2*L/3", "m"))
//!     .dunkerley()
//!     .whirling()
//!     .build()?;
//! let analysis = mdof::analyse(shaft)?;
//! let methods = &analysis.lumped().expect("exact matrices").methods;
//! assert!(methods.dunkerley.is_some() && methods.whirling.is_some());
//!
//! let wrong = mdof::Problem::builder("t")
//!     .coordinates(["x"])
//!     .parameter("m", "1 kg")
//!     .energies("1/2*m*x'^2", "1/2*kk*x^2")
//!     .build()
//!     .unwrap_err();
//! assert_eq!(wrong.call(), Some("energies"));
//! assert_eq!(wrong.key.as_deref(), Some("energies.potential"));
//! assert!(wrong.to_string().contains("--> in the builder call .energies(...)"));
//! # Ok::<(), mdof::Diagnostic>(())
//! ```
//!
//! The crates behind this front, lowest first: [`algebra`] (`mdof-algebra`, the exact
//! layer), `mdof-input` (problem files, units, sheets), `mdof-model` (the linear system,
//! numeric modes, methods and the forced response), `mdof-analysis` (the pipeline),
//! `mdof-report` (the worked solution, its formats and answer keys), `mdof-check` (marking
//! students' answers, variants). ARCHITECTURE.md says what each owns and may import.

pub use mdof_algebra as algebra;
pub use mdof_analysis::{analyse, Analysis, Lumped, Mode, Sparse};
pub use mdof_analysis::{Damping, FreeResponse, SpeedCheck, Stability, StabilityBasis, Verdict};
pub use mdof_input::builder::ProblemBuilder;

/// Building a problem in code: [`Problem::builder`] and the typed parts its calls take.
pub mod builder {
    pub use mdof_input::builder::{
        Beam, BendingSupport, Element, MatrixKind, Normalisation, Part, ProblemBuilder, Stiffness,
        Support,
    };
}
pub use mdof_input::diagnostic::Diagnostic;
pub use mdof_input::marking::Marking;
pub use mdof_input::Problem;
pub use mdof_model::methods::estimates::{Dunkerley, Rayleigh, Whirling};
pub use mdof_model::methods::{IterationResult, MethodResults};
pub use mdof_model::response::Response;
pub use mdof_report::document::Document;

/// Marking students' answers (`mdof-check`): an answer file, the problem it answers, and
/// its marked report (see `examples/mark_folder.rs`).
pub mod check {
    pub use mdof_check::answers::AnswerFile;
    pub use mdof_check::batch::{answer_files, problem_of};
    pub use mdof_check::{check, markable, PartReport, Report, Verdict};
}

/// The JSON document `mdof.solution/2`, typed: every key a field, `Serialize` and
/// `Deserialize`, so that a Rust auto-grader reads `mdof solve --format json` output back.
///
/// ```
/// let problem: mdof::Problem = r#"
/// title = "Two masses"
/// coordinates = ["x1", "x2"]
/// [parameters]
/// m = "1 kg"
/// k = "100 N/m"
/// [energies]
/// kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
/// potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2"
/// "#.parse()?;
/// let text = mdof::render::json(&mdof::analyse(problem)?);
/// let solution: mdof::json::Solution = serde_json::from_str(&text).unwrap();
/// let f = &solution.frequencies.natural_frequencies;
/// assert_eq!(f[0].exact.as_deref(), Some("sqrt(k/m)"));
/// assert!((f[1].rad_per_s.unwrap() - 300f64.sqrt()).abs() < 1e-9);
/// assert!(solution.notes.iter().all(|n| !n.message.is_empty()));
/// # Ok::<(), mdof::Diagnostic>(())
/// ```
pub mod json {
    pub use mdof_report::json::*;
}

/// Every format of a worked solution, from one analysis.
///
/// ```
/// let problem: mdof::Problem = r#"
/// title = "Two masses"
/// coordinates = ["x1", "x2"]
/// [parameters]
/// m = "1 kg"
/// k = "100 N/m"
/// [energies]
/// kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
/// potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2"
/// "#.parse()?;
/// let page = mdof::render::html(&mdof::analyse(problem)?, 4);
/// assert!(page.starts_with("<!DOCTYPE html>"));
/// assert!(page.contains("<title>Two masses</title>"));
/// assert!(page.contains(r#"<math display="block""#));
/// assert!(!page.contains("<script"));
/// # Ok::<(), mdof::Diagnostic>(())
/// ```
pub mod render {
    pub use mdof_report::formats::{document, html, json, latex, markdown, solution, text};
}
