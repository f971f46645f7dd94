//! A [`Diagnostic`] as the Python exception `mdof.Error` (defined in `mdof/_errors.py`):
//! its message, the file, line, column and key it points at, its help line, and the whole
//! screen the command line prints.

use mdof::Diagnostic;
use pyo3::prelude::*;

/// The Python exception `mdof.Error` for a diagnostic.
pub(crate) fn error(py: Python<'_>, d: &Diagnostic) -> PyErr {
    let screen = d.to_string();
    let (line, column) = d.location().unzip();
    let made = py
        .import("mdof._errors")
        .and_then(|m| m.getattr("Error"))
        .and_then(|class| {
            class.call1((
                d.message.clone(),
                d.path().map(str::to_string),
                line,
                column,
                d.key.clone(),
                d.help.clone(),
                screen.trim_end().to_string(),
            ))
        });
    match made {
        Ok(e) => PyErr::from_value(e),
        Err(e) => e,
    }
}

/// The Python exception `mdof.Error` for a message that names no place.
pub(crate) fn message(py: Python<'_>, text: String) -> PyErr {
    error(py, &Diagnostic::new(text))
}

/// A `Result` of the library into one of Python, its diagnostic as `mdof.Error`.
pub(crate) trait OrRaise<T> {
    /// The value, or `mdof.Error`.
    fn or_raise(self, py: Python<'_>) -> PyResult<T>;
}

impl<T> OrRaise<T> for Result<T, Diagnostic> {
    fn or_raise(self, py: Python<'_>) -> PyResult<T> {
        self.map_err(|d| error(py, &d))
    }
}
