//! A problem solved: `mdof::analyse` and the JSON `mdof.solution/2`, as `mdof solve --format
//! json` writes it, worked with the GIL released; the other formats on demand; M, K and C
//! at the parameter values.

use crate::errors::OrRaise;
use crate::problem::ParsedProblem;
use mdof::algebra::matrix::Matrix;
use mdof::{Analysis, Diagnostic, Problem};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The analysis of a problem, with its JSON.
#[pyclass(frozen, module = "mdof._mdof")]
pub struct Analysed {
    pub(crate) analysis: Analysis,
    json: String,
    warnings: Vec<String>,
}

/// Analyse a problem and render its JSON, as `mdof solve --format json` does.
fn analysed(problem: Problem) -> Result<Analysed, Diagnostic> {
    let analysis = mdof::analyse(problem).map_err(Diagnostic::from)?;
    let json = mdof::render::json(&analysis);
    let p = analysis.problem();
    let warnings = p.warnings.iter().map(|w| w.render(&p.source)).collect();
    Ok(Analysed {
        analysis,
        json,
        warnings,
    })
}

/// Solve a problem file (the GIL released during the work).
#[pyfunction]
pub(crate) fn solve_path(py: Python<'_>, path: String) -> PyResult<Analysed> {
    py.detach(|| Problem::from_path(&path).and_then(analysed))
        .or_raise(py)
}

/// Solve the text of a problem file (named `problem.toml` in errors).
#[pyfunction]
pub(crate) fn solve_text(py: Python<'_>, text: String) -> PyResult<Analysed> {
    py.detach(|| text.parse::<Problem>().and_then(analysed))
        .or_raise(py)
}

/// Solve a problem already read or built.
#[pyfunction]
pub(crate) fn solve_problem(py: Python<'_>, problem: &ParsedProblem) -> PyResult<Analysed> {
    let problem = problem.problem.clone();
    py.detach(|| analysed(problem)).or_raise(py)
}

/// A matrix at the parameter values; None where an entry has no number.
fn at_values(analysis: &Analysis, m: &Matrix) -> Option<Vec<Vec<f64>>> {
    let lumped = analysis.lumped()?;
    (0..m.rows())
        .map(|i| {
            (0..m.cols())
                .map(|j| lumped.eval(m.get(i, j)))
                .collect::<Option<Vec<f64>>>()
        })
        .collect()
}

#[pymethods]
impl Analysed {
    /// The JSON `mdof.solution/2`, byte for byte what `mdof solve --format json` writes.
    #[getter]
    fn json(&self) -> &str {
        &self.json
    }

    /// The input's warnings, each as the command line prints it on standard error.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// The worked solution in a format, `text`, `markdown`, `latex` or `html`, numbers to
    /// `digits` significant figures (the GIL released while it is rendered).
    fn render(&self, py: Python<'_>, format: &str, digits: usize) -> PyResult<String> {
        if digits == 0 {
            return Err(PyValueError::new_err("digits must be at least 1"));
        }
        let a = &self.analysis;
        let render = match format {
            "text" => mdof::render::text,
            "markdown" => mdof::render::markdown,
            "latex" => mdof::render::latex,
            "html" => mdof::render::html,
            other => {
                return Err(PyValueError::new_err(format!(
                    "unknown format `{other}`: text, markdown, latex or html"
                )))
            }
        };
        Ok(py.detach(|| render(a, digits)))
    }

    /// M, K and C at the parameter values, row by row: None for a model given by Matrix
    /// Market files, and for a matrix with an entry in a parameter without a value.
    #[allow(clippy::type_complexity)]
    fn matrices(
        &self,
    ) -> (
        Option<Vec<Vec<f64>>>,
        Option<Vec<Vec<f64>>>,
        Option<Vec<Vec<f64>>>,
    ) {
        let Some(lumped) = self.analysis.lumped() else {
            return (None, None, None);
        };
        let linear = &lumped.system.linear;
        let a = &self.analysis;
        (
            at_values(a, &linear.mass),
            at_values(a, &linear.stiffness),
            at_values(a, &linear.damping),
        )
    }

    /// Every computed mode of a model given by Matrix Market files at every coordinate,
    /// row by row (n x N, column r the r-th mode); None for a lumped model, whose modes are
    /// in the JSON (`mode_shapes.modes`).
    fn sparse_modes(&self) -> Option<Vec<Vec<f64>>> {
        let m = &self.analysis.sparse()?.all_modes;
        Some(
            (0..m.nrows())
                .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
                .collect(),
        )
    }

    /// The problem analysed.
    fn problem(&self) -> ParsedProblem {
        ParsedProblem {
            problem: self.analysis.problem().clone(),
        }
    }

    /// Whether the model is given by Matrix Market files (numbers only).
    #[getter]
    fn sparse(&self) -> bool {
        self.analysis.sparse().is_some()
    }
}
