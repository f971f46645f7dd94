//! What the user describes: problem files, units, parameters.
pub mod units;
pub mod problem;
pub use problem::Problem;
