//! The solution document and its renderers.

pub mod document;
pub mod json;
pub mod number;
pub mod text;
