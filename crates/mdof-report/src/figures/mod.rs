//! Figures of a solution. Each chart — the mode shapes of the lumped masses, the natural
//! frequencies against the operating speed, a line chart of a convergence, the Bode and
//! Nyquist plots of a forced response, the sketch of a system — computes its geometry once
//! into a scene (`scene::Scene`) of primitives, which a figure block holds; the SVG (for
//! Markdown and HTML) and TikZ (for LaTeX) back ends serialise any scene when a format
//! shows it, so the two formats cannot disagree. The charts with axes are drawn in one plot
//! frame (`frame`: edges, grid, box, ticks, titles, legend) on round ticks (`axis`).
//!
//! Names are typeset the way the LaTeX does (`theta1` is θ₁ in SVG, `$\theta_{1}$` in
//! TikZ); numbers carry the tables' significant figures; axes tick at round values.
//! A figure is at most `WIDTH` units wide: 560 px in SVG, 16.4 cm in TikZ, inside an
//! A4 page's text width with 2.2 cm margins (16.6 cm), so it never needs scaling.

mod axis;
mod bode;
mod frame;
mod frequencies;
pub(crate) mod history;
mod line;
mod modes;
pub mod scene;
pub(crate) mod sketch;
pub mod svg;
pub(crate) mod tikz;

pub(crate) use bode::{Bode, BodeSeries, Nyquist};
pub use frequencies::Frequencies;
pub use line::{LineChart, Series};
pub use modes::{End, Ends, Kind, Leg, ModeShapes, ModeTrace};

/// The width of every figure, in scene units (SVG px; 10/12 pt in TikZ).
pub(crate) const WIDTH: f64 = 560.0;
/// The blank border around a figure's content.
const MARGIN: f64 = 8.0;
/// Significant figures of the numbers in a figure unless told: as in the tables.
pub(crate) const DIGITS: usize = 4;
