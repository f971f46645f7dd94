//! Notes: why a quantity a reader would expect is not given, or what qualifies it. One
//! note is shown in every format (a remark in the keys and the text, an entry of the
//! JSON's `notes` naming the key it explains).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The documented reasons (README, "Notes").
#[derive(Copy, Clone, Debug, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum NoteCode {
    /// A parameter has no value, so there are no numbers.
    NoValues,
    /// A root of the frequency equation has no closed form.
    NoClosedForm,
    /// An exact computation was stopped by its budget; numbers are given instead.
    BudgetExceeded,
    /// A symbolic result does not hold at the given values (a zero denominator there).
    DegenerateAtValues,
    /// The equilibrium is unstable.
    Unstable,
    /// The problem gives its matrices, so there is no derivation from energies.
    MatrixInput,
    /// The problem is a beam, built from deflection formulas.
    BeamInput,
    /// Part of a long list is left out of the keys (the JSON has it whole).
    Abridged,
    /// A closed form too long to read is worked at the values in the keys (the JSON has it).
    LongForm,
    /// Repeated eigenvalues: the modes of the eigenspace are one choice among many.
    RepeatedEigenvalue,
    /// The damping is not proportional: the undamped modes do not uncouple the damped
    /// equations, so results written as a sum over them are not given.
    DampingCouples,
    /// Numbers that floating point cannot hold (sums near 1e308): they are not given.
    Overflow,
    /// A damped mode is over-damped: it has no damped frequency.
    Overdamped,
    /// The order of symbolic modes is not proven for every value of the parameters.
    OrderDependsOnValues,
    /// A normalisation that depends on the values (the largest component of a symbolic mode).
    NormalisationDependsOnValues,
    /// One degree of freedom: no modal transformation.
    OneDegree,
    /// Figures are not written to standard output.
    NoFigureFiles,
    /// An undamped system: the receptances are unbounded at the natural frequencies, so the
    /// resonances have no finite peak or bandwidth.
    Undamped,
    /// A frequency of the response is a natural frequency of the undamped system: the
    /// receptance is unbounded there (null).
    AtResonance,
    /// A model given by Matrix Market files is numeric only: no exact matrices, no
    /// frequency equation, no closed forms.
    NumericOnly,
    /// The modes of a large model are given only at the output coordinates.
    ModesAtOutputs,
    /// The modal route sums only the computed modes of a large model (truncation).
    Truncated,
    /// A parameter given as a number without a unit is used as a dimensioned quantity, so it
    /// is read in SI units (a warning of the input, not shown in the worked solution).
    NoUnit,
    /// The quantity is not defined for this problem (anti-resonances without a driving
    /// point, peaks of a single frequency, modal forces that depend on time), or a method
    /// the problem asks for does not apply to this system (Dunkerley's on an unstable one,
    /// the whirling speed of a free shaft): the reason is given, the rest of the solution is
    /// written.
    NotApplicable,
    /// A route or a form the problem did not ask for (the modal route of `method =
    /// "direct"`, the exact iterates of an iteration to a tolerance).
    NotRequested,
}

/// An entry of `notes`: why a key is null, empty or qualified.
#[derive(Clone, Debug, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
pub struct Note {
    /// Why (the codes of the README, "Notes").
    pub code: NoteCode,
    /// The JSON key it explains, dotted, list indices dropped (`natural_frequencies`,
    /// `mode_shapes.exact`); a note explains that key and every key under it, and the empty
    /// path the whole document.
    pub path: String,
    /// The same in words, as the worked solution says it.
    pub message: String,
    /// The worked solution (text, Markdown, LaTeX, HTML) says it too; false for a note of
    /// the JSON alone (why a key of the JSON is null that the worked solution has no place
    /// for, such as a route the problem did not ask for, and the input's warnings).
    pub shown: bool,
}

impl Note {
    pub(crate) fn new(code: NoteCode, path: impl Into<String>, message: impl Into<String>) -> Note {
        Note {
            code,
            path: path.into(),
            message: message.into(),
            shown: true,
        }
    }

    /// A note of the JSON alone, not in the worked solution.
    pub(crate) fn json_only(
        code: NoteCode,
        path: impl Into<String>,
        message: impl Into<String>,
    ) -> Note {
        Note {
            shown: false,
            ..Note::new(code, path, message)
        }
    }
}

/// One remark in the keys that explains several keys of the JSON: the JSON lists the
/// note once per key.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Remark {
    pub(crate) code: NoteCode,
    pub(crate) paths: Vec<String>,
    pub(crate) message: String,
}

impl Remark {
    pub(crate) fn notes(&self) -> impl Iterator<Item = Note> + '_ {
        self.paths
            .iter()
            .map(|p| Note::new(self.code, p.clone(), self.message.clone()))
    }
}

impl From<Note> for Remark {
    fn from(n: Note) -> Remark {
        Remark {
            code: n.code,
            paths: vec![n.path],
            message: n.message,
        }
    }
}
