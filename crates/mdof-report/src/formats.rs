//! Every format of a worked solution, from one analysis: the document, text, Markdown,
//! LaTeX, HTML and JSON.

pub use crate::document::{self, Document};
use crate::keys::key;
use crate::render::text::Text;
use crate::steps::Context;
use mdof_analysis::Analysis;

/// The document of a problem on its own (heading level 1).
pub fn document(a: &Analysis) -> Document {
    document::build(a, &Context::default())
}

/// The worked solution as plain text, numbers to `digits` significant figures.
pub fn text(a: &Analysis, digits: usize) -> String {
    Text { digits }.render(&document(a).blocks(true, &Context::default()))
}

/// The answer key in Markdown (figures are not written: see `keys::files`).
pub fn markdown(a: &Analysis, digits: usize) -> String {
    key::problem_markdown(&document(a), None, digits).text
}

/// The answer key as a standalone LaTeX document.
pub fn latex(a: &Analysis, digits: usize) -> String {
    key::problem_latex(&document(a), digits)
}

/// The answer key as one self-contained HTML page: formulas as MathML (with their
/// LaTeX for copying), figures as inline SVG, no script and nothing external.
pub fn html(a: &Analysis, digits: usize) -> String {
    key::problem_html(&document(a), digits)
}

/// The JSON solution (schema `mdof.solution/2`).
pub fn json(a: &Analysis) -> String {
    crate::json::render_alone(a)
}

/// The JSON document typed (`mdof.solution/2`), as [`json`] writes it: its fields are the
/// keys, and it reads back with `serde_json::from_str::<Solution>`.
pub fn solution(a: &Analysis) -> crate::json::Solution {
    crate::json::solution_alone(a)
}
