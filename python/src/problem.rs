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

/// The library's builder (`mdof::Problem::builder`): coordinates, parameters, the system by
/// its energies, its matrices, a beam or elements, the methods, the free and forced
/// responses; `build` checks it as a problem file is checked.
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

    /// A parameter with its value and what it stands for (shown in the parameter table).
    fn parameter_described(
        &mut self,
        name: String,
        value: String,
        description: String,
    ) -> PyResult<()> {
        self.step(|b| b.parameter_described(name, value, description))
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

    /// A mass at a coordinate (or a point) of an element network.
    fn mass(&mut self, at: String, mass: String) -> PyResult<()> {
        self.step(|b| b.mass(at, mass))
    }

    /// A moment of inertia at an angle of an element network.
    fn inertia(&mut self, at: String, inertia: String) -> PyResult<()> {
        self.step(|b| b.inertia(at, inertia))
    }

    /// A spring of stiffness `k` between two ends (a coordinate, "ground", a point).
    fn spring(&mut self, from: String, to: String, k: String) -> PyResult<()> {
        self.step(|b| b.spring(from, to, k))
    }

    /// A viscous damper of rate `c` between two ends.
    fn damper(&mut self, from: String, to: String, c: String) -> PyResult<()> {
        self.step(|b| b.damper(from, to, c))
    }

    /// A force on an element network at a coordinate or a point.
    fn element_force(&mut self, at: String, force: String) -> PyResult<()> {
        self.step(|b| b.element_force(at, force))
    }

    /// A beam with lumped masses: its support ("cantilever", "simply-supported",
    /// "clamped-clamped"), span and EI, point masses `(at, mass)` and, if given, its own
    /// mass lumped at `stations`.
    #[pyo3(signature = (support, length, ei, masses, distributed=None))]
    fn beam(
        &mut self,
        support: String,
        length: String,
        ei: String,
        masses: Vec<(String, String)>,
        distributed: Option<(String, usize)>,
    ) -> PyResult<()> {
        let supports = [
            builder::Support::Cantilever,
            builder::Support::SimplySupported,
            builder::Support::ClampedClamped,
        ];
        let Some(support) = supports.into_iter().find(|s| s.key() == support) else {
            return Err(PyValueError::new_err(format!(
                "unknown support `{support}`: \"cantilever\", \"simply-supported\" or \"clamped-clamped\""
            )));
        };
        let mut beam = builder::Beam::new(support, length, ei);
        for (at, mass) in masses {
            beam = beam.mass(at, mass);
        }
        if let Some((mass, stations)) = distributed {
            beam = beam.distributed_mass(mass, stations);
        }
        self.step(|b| b.beam(beam))
    }

    /// An initial displacement x(0) of a coordinate ("10 mm").
    fn initial_displacement(&mut self, coordinate: String, value: String) -> PyResult<()> {
        self.step(|b| b.initial_displacement(coordinate, value))
    }

    /// An initial velocity x'(0) of a coordinate ("0.1 m/s").
    fn initial_velocity(&mut self, coordinate: String, value: String) -> PyResult<()> {
        self.step(|b| b.initial_velocity(coordinate, value))
    }

    /// The forced response: its inputs and the outputs asked (empty: every coordinate).
    fn response(&mut self, inputs: Vec<String>, outputs: Vec<String>) -> PyResult<()> {
        self.step(|b| b.response(inputs, outputs))
    }

    /// Dunkerley's estimate of the lowest natural frequency.
    fn dunkerley(&mut self) -> PyResult<()> {
        self.step(|b| b.dunkerley())
    }

    /// Rayleigh's quotient from the static deflection.
    fn rayleigh(&mut self) -> PyResult<()> {
        self.step(|b| b.rayleigh())
    }

    /// The whirling speed of a shaft with point loads.
    fn whirling(&mut self) -> PyResult<()> {
        self.step(|b| b.whirling())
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
