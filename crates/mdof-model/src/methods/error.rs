//! Why a method the problem asks for cannot run: a singular shift, a trial vector that
//! misses its mode, iterates that vanish, outgrow exact arithmetic or do not converge.

use mdof_input::diagnostic::Cause;
use mdof_input::schema::Loc;
use std::fmt;

/// What stops matrix iteration or an estimate, with where it is asked for.
#[derive(Clone, Debug)]
pub enum Error {
    /// The shift makes the iteration matrix singular.
    SingularShift {
        /// Where it is written.
        at: Loc,
    },
    /// A tolerance needs numbers, and a parameter has no value.
    ToleranceNeedsValues {
        /// Where it is written.
        at: Loc,
    },
    /// The trial vector is M-orthogonal to the mode the iteration should find.
    OrthogonalStart {
        /// The mode (1-based).
        mode: usize,
        /// Where it is written.
        at: Loc,
    },
    /// The iterate became zero (the sweeping removed every component).
    Vanished {
        /// The mode (1-based).
        mode: usize,
        /// Where it is written.
        at: Loc,
    },
    /// The exact iterates outgrew the size exact arithmetic handles.
    TooLarge {
        /// How many iterations were done.
        done: usize,
        /// Where it is written.
        at: Loc,
    },
    /// The iteration did not reach its tolerance within its cap.
    NotConverged {
        /// The mode (1-based).
        mode: usize,
        /// The cap on the iterations.
        cap: usize,
        /// The last estimate of omega^2.
        last: f64,
        /// Its last relative change.
        change: f64,
        /// Where it is written.
        at: Loc,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::SingularShift { .. } => write!(f, "K + s M is singular for this shift"),
            Error::ToleranceNeedsValues { .. } => write!(f, "iterating to a tolerance needs numbers, and some parameters have no value"),
            Error::OrthogonalStart { mode, .. } => write!(f, "the trial vector is M-orthogonal to mode {mode}, so the iteration would converge to another mode"),
            Error::Vanished { mode, .. } => write!(f, "for mode {mode}, D u vanished: the trial vector lies in the modes already swept out"),
            Error::TooLarge { done, .. } => write!(f, "the exact iterates in the parameters grow too large after {done} iterations"),
            Error::NotConverged { mode, cap, last, change, .. } => write!(f, "matrix iteration for mode {mode} did not converge in {cap} iterations: the last estimate is omega^2 = {last:.6e}, still changing by {change:.1e}"),
        }
    }
}

impl Cause for Error {
    fn help(&self) -> String {
        match self {
            Error::SingularShift { .. } => "choose another shift (s = -omega^2 of a mode makes K + s M singular)",
            Error::ToleranceNeedsValues { .. } => "give every parameter a value, or a fixed number of iterations (iterations = 5) for an exact iteration in the parameters",
            Error::OrthogonalStart { .. } => "start from a vector with some of that mode in it; all ones usually works",
            Error::Vanished { .. } => "use another trial vector",
            Error::TooLarge { .. } => "give the parameters values (the iteration is then exact in numbers), or fewer iterations",
            Error::NotConverged { .. } => "two modes with (nearly) equal frequencies converge slowly; loosen the tolerance or give a fixed number of iterations",
        }
        .to_string()
    }

    fn loc(&self) -> Option<&Loc> {
        match self {
            Error::SingularShift { at }
            | Error::ToleranceNeedsValues { at }
            | Error::OrthogonalStart { at, .. }
            | Error::Vanished { at, .. }
            | Error::TooLarge { at, .. }
            | Error::NotConverged { at, .. } => Some(at),
        }
    }
}
