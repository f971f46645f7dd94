//! Mechanics: from what the user describes to linear equations of motion. Lagrange's
//! equation and linearisation for energies; matrices taken as given (flexibility inverted).

pub mod beam;
pub mod lagrange;
pub mod system;
