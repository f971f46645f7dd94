//! An answer file marked against its problem (`mdof_check::check`), as `mdof check` does:
//! the problem the answer file names (relative to it, or a variant of a folder), a problem
//! file given, a problem read or built, or a problem already solved (its analysis reused).

use crate::errors::{self, OrRaise};
use crate::problem::ParsedProblem;
use crate::solution::Analysed;
use mdof::{Analysis, Diagnostic, Problem};
use mdof_check::answers::AnswerFile;
use mdof_check::{batch, Report};
use mdof_input::diagnostic::{printable, Source};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use std::path::PathBuf;

/// The problem to mark against, as the caller gave it.
enum Against {
    /// The answer file's own `problem` (and `variant`).
    Named,
    /// A problem file, or a folder of variants.
    Path(PathBuf),
    /// A problem read or built (boxed: it is far larger than a path).
    Problem(Box<Problem>),
    /// A problem already solved.
    Analysis(Analysis),
}

impl Against {
    fn of(problem: Option<&Bound<'_, PyAny>>) -> PyResult<Against> {
        let Some(p) = problem else {
            return Ok(Against::Named);
        };
        if let Ok(path) = p.extract::<PathBuf>() {
            return Ok(Against::Path(path));
        }
        if let Ok(parsed) = p.cast::<ParsedProblem>() {
            return Ok(Against::Problem(Box::new(parsed.get().problem.clone())));
        }
        if let Ok(solved) = p.cast::<Analysed>() {
            return Ok(Against::Analysis(solved.get().analysis.clone()));
        }
        Err(PyTypeError::new_err(
            "problem must be a path, an mdof.Problem or an mdof.Solution",
        ))
    }
}

/// Why a marking failed: a diagnostic, or a message without a place.
enum Failure {
    Diagnostic(Diagnostic),
    Message(String),
}

impl From<Diagnostic> for Failure {
    fn from(d: Diagnostic) -> Self {
        Failure::Diagnostic(d)
    }
}

/// The answer file marked against the problem.
fn mark(file: &AnswerFile, against: Against, tolerance: Option<f64>) -> Result<Report, Failure> {
    let analysis = match against {
        Against::Named => {
            mdof::analyse(batch::problem_of(file, None)?).map_err(Diagnostic::from)?
        }
        Against::Path(p) => {
            mdof::analyse(batch::problem_of(file, Some(&p))?).map_err(Diagnostic::from)?
        }
        Against::Problem(problem) => {
            if let Some((id, _)) = &file.variant {
                return Err(Failure::Message(format!(
                    "this answer file answers the variant `{}`: give the folder of variants (or a problem file beside it) as the problem",
                    printable(id)
                )));
            }
            mdof::analyse(*problem).map_err(Diagnostic::from)?
        }
        Against::Analysis(a) => a,
    };
    let lumped = mdof_check::markable(analysis).map_err(Failure::Message)?;
    Ok(mdof_check::check(&lumped, file, tolerance))
}

/// Mark an answer file (its path, or its text named `answers.toml` in errors) against a
/// problem: None (the answer file's `problem`), a path, a `ParsedProblem` or an `Analysed`.
/// The GIL is released during the work.
#[pyfunction]
#[pyo3(signature = (answers, is_path, problem=None, tolerance=None))]
pub(crate) fn check(
    py: Python<'_>,
    answers: String,
    is_path: bool,
    problem: Option<&Bound<'_, PyAny>>,
    tolerance: Option<f64>,
) -> PyResult<Marked> {
    if let Some(t) = tolerance {
        if !(t.is_finite() && t > 0.0 && t <= 0.5) {
            return Err(PyValueError::new_err(
                "tolerance is a relative tolerance from 0 to 0.5, e.g. 0.005",
            ));
        }
    }
    let against = Against::of(problem)?;
    let marked = py.detach(|| {
        let file = if is_path {
            AnswerFile::load(&answers)?
        } else {
            AnswerFile::parse(Source::new("answers.toml", answers))?
        };
        let report = mark(&file, against, tolerance)?;
        let json = mdof_check::render::json(&report);
        Ok::<_, Failure>(Marked { report, json })
    });
    match marked {
        Ok(m) => Ok(m),
        Err(Failure::Diagnostic(d)) => Err(d).or_raise(py),
        Err(Failure::Message(m)) => Err(errors::message(py, m)),
    }
}

/// A marked answer file.
#[pyclass(frozen, module = "mdof._mdof")]
pub struct Marked {
    report: Report,
    json: String,
}

#[pymethods]
impl Marked {
    /// The JSON `mdof.check/1`, byte for byte what `mdof check --format json` writes.
    #[getter]
    fn json(&self) -> &str {
        &self.json
    }

    /// Every part given is correct (the command's exit status 0).
    #[getter]
    fn all_correct(&self) -> bool {
        self.report.all_correct()
    }

    /// The marked script as text.
    fn text(&self) -> String {
        mdof_check::render::text(&self.report)
    }

    /// The feedback sheet in Markdown.
    fn markdown(&self) -> String {
        mdof_check::render::markdown(&self.report)
    }

    /// The feedback as an HTML fragment (`id="feedback"`, a `data-verdict` per part, the
    /// expressions in MathML), numbers to `digits` significant figures.
    fn html(&self, digits: usize) -> PyResult<String> {
        if digits == 0 {
            return Err(PyValueError::new_err("digits must be at least 1"));
        }
        Ok(mdof_check::html::html(&self.report, digits))
    }
}
