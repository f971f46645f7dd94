//! Dimensional analysis of a problem file. Every quantity has a dimension: exponents of
//! kilogram, metre and second (angles are recorded, but count as pure numbers, rad = 1).
//! A parameter with a unit has its unit's dimension, one defined by an expression its
//! expression's; symbolic parameters, bare numbers and the coordinates are unknowns. The
//! energies, forces, matrices and beam data give linear equations in the unknowns'
//! exponents (T and U are energies, D a power, Q_i an energy per unit of q_i, every term of
//! a sum alike, the argument of sin, cos, tan and exp a pure number), solved exactly over the
//! rationals. A system without a solution is an error naming the parameter or the energy at
//! fault; a bare number that the equations make a dimensioned quantity is a warning, as
//! numbers without units are SI. Numbers inside an expression are dimensionless coefficients.
//! A problem in which no parameter has a unit is not checked.
//!
//! This module owns the check and what it returns; the parts are `dimension` (a dimension
//! and its names), `linear` (linear forms in the unknown dimensions and their solver),
//! `equations` (the unknowns and constraints of a problem's expressions), `roles` (what each
//! part of a problem must be), `outcome` (the initial values, each parameter's dimension and
//! the warnings) and `diagnosis` (what is wrong, when the equations have no solution).

mod diagnosis;
mod dimension;
mod equations;
mod linear;
mod outcome;
mod roles;
#[cfg(test)]
mod tests;

use super::diagnostic::{printable, Diagnostic, Source};
use super::schema::*;
use diagnosis::diagnose;
pub use dimension::Dimension;
use equations::{kind, quantity_unit, Builder, Kind};
use outcome::{initial_values, outcome};
use std::fmt::Write as _;
use std::ops::Range;

/// What the user is told that is not an error: a bare number taken as SI.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// What kind of warning it is.
    pub kind: WarningKind,
    /// The message, as printed after `warning: `.
    pub message: String,
    /// The problem-file key it concerns (`parameters.d`).
    pub(crate) key: String,
    /// Where in the file.
    pub(crate) span: Option<Range<usize>>,
}

/// The kinds of warning.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum WarningKind {
    /// A number without a unit is used as a dimensioned quantity, so it is read in SI.
    NoUnit,
}

impl Warning {
    /// `warning: ...` and the `  --> file:line:col` line, as printed on standard error.
    pub fn render(&self, source: &Source) -> String {
        let mut out = format!("warning: {}\n", printable(&self.message));
        if let Some(span) = &self.span {
            let (line, col) = source.line_col(span.start);
            let _ = writeln!(out, "  --> {}:{line}:{col}", printable(&source.path));
        }
        out
    }
}

/// The outcome of a successful check.
#[derive(Debug, Default)]
pub(crate) struct Checked {
    /// The warnings to print, in the order of the file.
    pub(crate) warnings: Vec<Warning>,
    /// Each parameter's dimension where it is known (in the order of `Problem::parameters`).
    pub(crate) dimensions: Vec<Option<Dimension>>,
}

/// Check the dimensions of a problem: the dimension of each parameter where it is known,
/// and the warnings (bare numbers read as SI), or the diagnostic of what is inconsistent.
pub(crate) fn check(problem: &Problem) -> Result<Checked, Diagnostic> {
    let with_unit = |p: &Parameter| matches!(kind(p), Kind::Unit(_));
    let beam_units = match &problem.system {
        System::Beam(b) => {
            b.masses.iter().any(|m| quantity_unit(&m.mass).is_some())
                || b.distributed
                    .as_ref()
                    .is_some_and(|d| quantity_unit(&d.mass).is_some())
        }
        System::Elements(el) => el.values().any(|e| quantity_unit(e).is_some()),
        _ => false,
    };
    if !problem.parameters.iter().any(with_unit) && !beam_units {
        return Ok(Checked {
            warnings: Vec::new(),
            dimensions: vec![None; problem.parameters.len()],
        });
    }
    let mut b = Builder::new(problem, Vec::new()).build();
    match b.solve() {
        Ok(s) => {
            initial_values(problem, &mut b, &s)?;
            Ok(outcome(problem, &b, &s))
        }
        Err(_) => Err(diagnose(problem, &b)),
    }
}
