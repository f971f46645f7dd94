//! Numeric eigen-solutions: the undamped generalised symmetric problem (`eigen`), the
//! damped state-space problem (`damped`), and the lowest modes of sparse models of any
//! size by shift-invert Lanczos (`sparse`).

pub mod damped;
pub mod eigen;
pub mod sparse;
