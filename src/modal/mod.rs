//! Numerics: the eigen-solution, normalisation, modal matrix and self-checks.
//! Floating point lives here and above, never in `algebra`.

pub mod eigen;
