#![warn(missing_docs)]
//! What the user describes: problem files (`schema` the types, `reader` the TOML values,
//! `problem` the top level, `sections` the beam and method sections, `elements` the
//! element networks, `response` the forced response, `initial` the initial conditions of a free response,
//! `marking` how answers are marked, `matrix_market` models given by Matrix Market files,
//! `variants` the parameter values of a problem's variants), units and the dimensional analysis
//! (`dimensions`), sheets, and the diagnostics every bad input gets.

pub mod builder;
pub mod diagnostic;
pub mod dimensions;
pub mod elements;
pub mod initial;
pub mod marking;
pub mod matrix_market;
pub(crate) mod placeholders;
pub(crate) mod problem;
pub mod reader;
pub mod response;
pub mod schema;
pub(crate) mod sections;
pub mod sheet;
pub mod units;
pub mod variants;

pub use schema::Problem;

use mdof_algebra::budget::Budget;

/// The exact work one input expression, or one parameter's chain of definitions, may
/// take to expand (work units of `mdof_algebra::budget`: a few seconds of work at most). Past it
/// the input is refused with its key named.
pub(crate) fn expression_budget() -> Budget {
    Budget::work(EXPRESSION_WORK).within(std::time::Duration::from_secs(4))
}

/// Work units of [`expression_budget`].
pub(crate) const EXPRESSION_WORK: u64 = 3_000_000;
