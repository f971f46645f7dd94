//! A [`Diagnostic`] as the Python exception `mdof.Error` (defined in `mdof/_errors.py`):
//! its message, the file, line, column and key it points at, its help line, and the whole
//! screen the command line prints.

use mdof::Diagnostic;
use pyo3::prelude::*;

/// Where a diagnostic points, as its rendered screen shows it.
#[derive(Debug, PartialEq, Eq)]
pub(crate) struct Place {
    /// The file's path as shown, if the diagnostic concerns a file.
    pub(crate) file: Option<String>,
    /// 1-based line and column, if it points into the file.
    pub(crate) location: Option<(usize, usize)>,
}

/// The file of a diagnostic, read back from its `  --> PATH[:LINE:COL][ (key `K`)]` line:
/// `Diagnostic` keeps its source private and shows its path only there.
pub(crate) fn place(d: &Diagnostic, screen: &str) -> Place {
    let location = d.location();
    let Some(arrow) = screen.lines().find_map(|l| l.strip_prefix("  --> ")) else {
        return Place {
            file: None,
            location,
        };
    };
    let file = match location {
        Some((line, col)) => {
            let tail = format!(":{line}:{col}");
            arrow.rfind(&tail).map(|i| &arrow[..i])
        }
        None => match d.key {
            Some(_) => arrow.rfind(" (key `").map(|i| &arrow[..i]),
            None => Some(arrow),
        },
    };
    Place {
        file: file.map(str::to_string),
        location,
    }
}

/// The Python exception `mdof.Error` for a diagnostic.
pub(crate) fn error(py: Python<'_>, d: &Diagnostic) -> PyErr {
    let screen = d.to_string();
    let at = place(d, &screen);
    let (line, column) = at.location.unzip();
    let made = py
        .import("mdof._errors")
        .and_then(|m| m.getattr("Error"))
        .and_then(|class| {
            class.call1((
                d.message.clone(),
                at.file,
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
