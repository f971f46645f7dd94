//! Problems: read from a problem file or its text (`Problem::from_path`, `from_str`), or
//! built in code by the library's builder (`Problem::builder`), each checked as a problem
//! file is. `mdof.Problem` (Python) holds one of these.

use crate::errors::OrRaise;
use mdof::Problem;
use mdof_input::builder;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// A problem read and validated: every symbol resolved, every unit and dimension checked.
#[pyclass(frozen, module = "mdof._mdof")]
pub struct ParsedProblem {
    pub(crate) problem: Problem,
}

#[pymethods]
impl ParsedProblem {
    /// The problem's title.
    #[getter]
    fn title(&self) -> String {
        self.problem.title.clone()
    }

    /// The generalised coordinates, in order.
    #[getter]
    fn coordinates(&self) -> Vec<String> {
        self.problem
            .coordinates
            .iter()
            .map(|c| c.name.clone())
            .collect()
    }

    /// The parameters' names, declared first.
    #[getter]
    fn parameters(&self) -> Vec<String> {
        self.problem
            .parameters
            .iter()
            .map(|p| p.name.clone())
            .collect()
    }

    /// The problem file's text (for a built problem, the problem file it amounts to).
    #[getter]
    fn toml(&self) -> String {
        self.problem.source.text.to_string()
    }

    /// The path the problem was read from (`problem.toml` for a text, `built problem` for
    /// a built one).
    #[getter]
    fn path(&self) -> String {
        self.problem.source.path.clone()
    }
}

/// Read and validate a problem file (the GIL released while it is read).
#[pyfunction]
pub(crate) fn parse_path(py: Python<'_>, path: String) -> PyResult<ParsedProblem> {
    let problem = py.detach(|| Problem::from_path(&path)).or_raise(py)?;
    Ok(ParsedProblem { problem })
}

/// Validate a problem file's text (named `problem.toml` in errors).
#[pyfunction]
pub(crate) fn parse_text(py: Python<'_>, text: String) -> PyResult<ParsedProblem> {
    let problem = py.detach(|| text.parse::<Problem>()).or_raise(py)?;
    Ok(ParsedProblem { problem })
}

/// The library's builder (`mdof::Problem::builder`): coordinates, parameters, and the system
/// by its energies or its matrices; `build` checks it as a problem file is checked.
#[pyclass(module = "mdof._mdof")]
pub struct ProblemBuilder {
    inner: Option<builder::ProblemBuilder>,
}

impl ProblemBuilder {
    /// The builder with one step applied.
    fn step(
        &mut self,
        f: impl FnOnce(builder::ProblemBuilder) -> builder::ProblemBuilder,
    ) -> PyResult<()> {
        let b = self
            .inner
            .take()
            .ok_or_else(|| PyValueError::new_err("this builder is in use"))?;
        self.inner = Some(f(b));
        Ok(())
    }
}

#[pymethods]
impl ProblemBuilder {
    /// A problem titled `title`.
    #[new]
    fn new(title: String) -> Self {
        ProblemBuilder {
            inner: Some(Problem::builder(title)),
        }
    }

    /// The question, in the description's Markdown subset.
    fn description(&mut self, text: String) -> PyResult<()> {
        self.step(|b| b.description(text))
    }

    /// The generalised coordinates, in order.
    fn coordinates(&mut self, names: Vec<String>) -> PyResult<()> {
        self.step(|b| b.coordinates(names))
    }

    /// A parameter with its value as a problem file writes it (`"2 kg"`, `"G*J/L"`).
    fn parameter(&mut self, name: String, value: String) -> PyResult<()> {
        self.step(|b| b.parameter(name, value))
    }

    /// A parameter without a value: results stay in it.
    fn symbol(&mut self, name: String) -> PyResult<()> {
        self.step(|b| b.symbol(name))
    }

    /// The kinetic and potential energies.
    fn energies(&mut self, kinetic: String, potential: String) -> PyResult<()> {
        self.step(|b| b.energies(kinetic, potential))
    }

    /// Rayleigh's dissipation function (after `energies`).
    fn dissipation(&mut self, d: String) -> PyResult<()> {
        self.step(|b| b.dissipation(d))
    }

    /// The generalised force on a coordinate.
    fn force(&mut self, coordinate: String, force: String) -> PyResult<()> {
        self.step(|b| b.force(coordinate, force))
    }

    /// The mass matrix, row by row, its entries expressions.
    fn mass_matrix(&mut self, rows: Vec<Vec<String>>) -> PyResult<()> {
        self.step(|b| b.mass_matrix(rows))
    }

    /// The stiffness matrix, row by row.
    fn stiffness_matrix(&mut self, rows: Vec<Vec<String>>) -> PyResult<()> {
        self.step(|b| b.stiffness_matrix(rows))
    }

    /// The damping matrix, row by row.
    fn damping_matrix(&mut self, rows: Vec<Vec<String>>) -> PyResult<()> {
        self.step(|b| b.damping_matrix(rows))
    }

    /// The problem, checked as a problem file is (errors name the builder call and the key
    /// at fault; their file is `built problem`).
    fn build(&self, py: Python<'_>) -> PyResult<ParsedProblem> {
        let b = self
            .inner
            .clone()
            .ok_or_else(|| PyValueError::new_err("this builder is in use"))?;
        let problem = py.detach(|| b.build()).or_raise(py)?;
        Ok(ParsedProblem { problem })
    }
}
