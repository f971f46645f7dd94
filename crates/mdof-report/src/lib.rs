#![warn(missing_docs)]
//! The worked solution: formulas (`math`), blocks (`block`), one module per step
//! (`steps`), the document, its renderers (`render`, `json`), figures and notes.

pub mod block;
pub mod convergence;
pub mod document;
pub mod figures;
pub mod formats;
pub mod json;
pub mod keys;
pub mod markup;
pub mod math;
pub(crate) mod named;
pub(crate) mod network;
pub(crate) mod note;
pub(crate) mod number;
pub mod render;
pub mod steps;
