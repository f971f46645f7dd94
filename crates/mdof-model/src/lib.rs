#![warn(missing_docs)]
//! The model of a vibrating system, knowing nothing of how it is reported: `mechanics`
//! (from a problem to the linear system M x'' + C x' + K x = f), `modal` (numeric
//! eigen-solutions), `methods` (matrix iteration and the approximate methods) and
//! `response` (the forced response); `forms`, a quantity in the parameters, at the values and
//! in numbers; `threads`, the cores numeric work may use.

pub mod forms;
pub mod mechanics;
pub mod methods;
pub mod modal;
pub mod response;
pub mod threads;

pub use forms::Forms;
