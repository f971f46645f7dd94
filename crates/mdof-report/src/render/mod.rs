//! Renderers of the blocks: plain text, Markdown, LaTeX (formulas through `tex`), and HTML
//! (formulas through `mathml`).

pub mod html;
pub mod latex;
pub mod markdown;
pub mod mathml;
pub mod speech;
pub mod tex;
pub mod text;
