//! An expression of the problem-file syntax (such as
//! `(k - I*lambda)*(4*I^2*lambda^2 - 10*I*k*lambda + k^2)`) as LaTeX, as it is written:
//! parsed to its tree and printed without being expanded, so a factored frequency equation
//! stays factored.

use mdof::algebra::{parse, print};
use pyo3::prelude::*;

/// The LaTeX of an expression in the problem-file syntax; None when it does not parse.
#[pyfunction]
pub(crate) fn tex(expression: &str) -> Option<String> {
    parse::parse(expression)
        .ok()
        .map(|tree| print::tree_latex(&tree))
}
