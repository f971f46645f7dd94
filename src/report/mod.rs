//! The solution document and its renderers.

pub mod blocks;
pub mod convergence;
pub mod document;
pub mod figures;
pub mod files;
pub mod json;
pub mod key;
pub mod latex;
pub mod markdown;
pub mod number;
pub mod text;
