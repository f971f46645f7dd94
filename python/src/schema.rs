//! The JSON Schemas (draft 2020-12) of the documents this module writes, as `mdof schema`
//! prints them: the Python package makes its typed classes from them at import.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The schema of `solution` (`mdof.solution/2`) or `check` (`mdof.check/1`).
#[pyfunction]
pub(crate) fn schema(document: &str) -> PyResult<String> {
    match document {
        "solution" => Ok(mdof_report::json::schema()),
        "check" => Ok(mdof_check::render::schema()),
        other => Err(PyValueError::new_err(format!(
            "unknown document `{other}`: solution or check"
        ))),
    }
}
