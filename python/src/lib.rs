#![warn(missing_docs)]
//! `mdof._mdof`, the extension module behind the Python package `mdof` (`python/mdof/`):
//! the library front (`mdof::analyse`, `mdof::Problem` and its builder, `mdof::render`) and
//! the checker (`mdof_check`) as Python functions and classes. The Python package wraps
//! them in typed objects (`Solution`, `Marking`, `Problem`, `Error`); this crate only moves
//! text and numbers across, and releases the GIL while mdof works.
//!
//! - `errors`: a [`mdof::Diagnostic`] as the Python exception `mdof.Error`;
//! - `problem`: problems read from a file or a text, or built (`ProblemBuilder`);
//! - `solution`: `solve_*`, the analysed problem (`Analysed`: its JSON, every format, M, K
//!   and C at the values);
//! - `marking`: `check`, an answer file marked (`Marked`: JSON, text, Markdown, HTML);
//! - `latex`: an expression of the problem-file syntax as LaTeX, as written;
//! - `schema`: the JSON Schemas of the documents (`mdof schema`), from which the Python
//!   package makes its typed classes, so that they follow the JSON this module writes.

mod errors;
mod latex;
mod marking;
mod problem;
mod schema;
mod solution;

use pyo3::prelude::*;

/// The module `mdof._mdof`.
#[pymodule]
fn _mdof(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<problem::ParsedProblem>()?;
    m.add_class::<problem::ProblemBuilder>()?;
    m.add_class::<solution::Analysed>()?;
    m.add_class::<marking::Marked>()?;
    m.add_function(wrap_pyfunction!(problem::parse_path, m)?)?;
    m.add_function(wrap_pyfunction!(problem::parse_text, m)?)?;
    m.add_function(wrap_pyfunction!(solution::solve_path, m)?)?;
    m.add_function(wrap_pyfunction!(solution::solve_text, m)?)?;
    m.add_function(wrap_pyfunction!(solution::solve_problem, m)?)?;
    m.add_function(wrap_pyfunction!(marking::check, m)?)?;
    m.add_function(wrap_pyfunction!(latex::tex, m)?)?;
    m.add_function(wrap_pyfunction!(schema::schema, m)?)?;
    Ok(())
}
