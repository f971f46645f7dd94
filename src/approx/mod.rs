//! Iterative and approximate methods: matrix iteration with M-orthogonal sweeping (and
//! its highest-mode and shifted forms), Dunkerley's and Rayleigh's estimates, and the
//! whirling speed of a shaft by the energy method. Exact in the parameters where the
//! input is exact and the number of iterations is fixed; numeric otherwise.

pub mod estimates;
pub mod iteration;
