//! mdof: exact and numeric vibration analysis of multi-degree-of-freedom systems.
//! See ARCHITECTURE.md for the layers and how they depend on each other.

pub mod algebra;
pub mod analysis;
pub mod approx;
pub mod convergence;
pub mod diagnostic;
pub mod mechanics;
pub mod methods;
pub mod modal;
pub mod model;
pub mod report;
