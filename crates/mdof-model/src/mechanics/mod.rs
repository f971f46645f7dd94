//! Mechanics: from what the user describes to linear equations of motion. Lagrange's
//! equation and linearisation for energies; influence coefficients for beams; matrices
//! taken as given (flexibility inverted); element networks by their implied energies, by
//! Newton's second law and by stiffness influence coefficients, the three checked to agree;
//! the equations of motion written out; and what each entry of M, C and K is made of
//! (`contributions`).

pub mod beam;
pub mod contributions;
pub mod elements;
pub mod equations;
pub mod error;
pub mod influence;
pub mod lagrange;
pub mod newton;
pub mod system;
