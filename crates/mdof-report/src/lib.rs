#![warn(missing_docs)]
//! The worked solution of an analysis, in every format. `steps` turns the analysis into
//! blocks, one module per step, each with its fragment of the JSON; `document` collects the
//! blocks of the question and the solution; `render` draws blocks as text, Markdown, LaTeX
//! and HTML, `json` assembles the steps' fragments into the `mdof.solution/2` document and
//! its schema. Below them: `math` (format-neutral formulas), `block` (what a document is
//! made of), `figures` (charts and sketches as scenes, drawn as SVG or TikZ), `note` (why
//! something is not given), `named` (long factors named), `network` (how elements are
//! named), `markup` (a description's Markdown), `number` (significant figures). Above
//! them: `formats` (every format of one analysis), `convergence` (the lumping study) and
//! `keys` (answer keys and sheets written to files).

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
