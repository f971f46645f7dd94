//! Why a problem cannot be analysed: an error of the mechanics or of a method, a mass
//! matrix that is singular or not positive definite, or a numeric failure. Converted to a
//! `Diagnostic` (file, line, column, key, help) for the user.

use mdof_algebra::budget::Limit;
use mdof_input::diagnostic::{Cause, Diagnostic, Source};
use mdof_input::schema::Loc;
use mdof_model::modal::eigen::ModalError;
use std::fmt;

#[derive(Clone, Debug)]
pub(crate) enum Kind {
    Mechanics(mdof_model::mechanics::error::Error),
    Methods(mdof_model::methods::error::Error),
    SingularMass {
        at: Loc,
    },
    MassNotPositiveDefinite {
        at: Loc,
    },
    Numeric {
        error: ModalError,
        at: Loc,
    },
    /// C is not positive semi-definite and the problem does not say it is intended.
    NegativeDamping {
        at: Loc,
    },
    /// The exact work that cannot be skipped (the derivation of M, C and K, or the
    /// whole analysis) exceeds its budget.
    TooLarge {
        what: &'static str,
        at: Loc,
        /// Which limit it reached.
        limit: Limit,
    },
    /// A parameter's value makes a denominator of the system zero (EI = 0, L = 0).
    DegenerateValue {
        /// The parameter.
        name: String,
        /// Its value.
        value: String,
        /// The matrix entry it makes undefined (`K_11 = k/L`).
        entry: String,
        at: Loc,
    },
    /// An operating speed in symbols without values.
    SpeedWithoutValue {
        text: String,
        at: Loc,
    },
    /// The sparse solution of a model given by files failed.
    Sparse {
        error: ModalError,
        at: Loc,
    },
}

/// An analysis error and the file it concerns (boxed: it travels through every `Result`).
#[derive(Clone, Debug)]
pub struct Error(Box<Failure>);

#[derive(Clone, Debug)]
pub(crate) struct Failure {
    pub(crate) kind: Kind,
    pub(crate) source: Source,
}

impl Error {
    pub(crate) fn new(kind: Kind, source: Source) -> Error {
        Error(Box::new(Failure { kind, source }))
    }

    /// Work that cannot be left out (the derivation, or the analysis as a whole) exceeded
    /// its budget: the problem is too large, not wrong.
    pub fn over_budget(&self) -> bool {
        matches!(self.0.kind, Kind::TooLarge { .. })
    }
}

impl fmt::Display for Kind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Kind::Mechanics(e) => e.fmt(f),
            Kind::Methods(e) => e.fmt(f),
            Kind::SingularMass { .. } => {
                write!(f, "the mass matrix is singular (its determinant is 0)")
            }
            Kind::MassNotPositiveDefinite { .. } => write!(
                f,
                "the mass matrix is not positive definite with the given values"
            ),
            Kind::Numeric { error, .. } => write!(f, "the numeric eigen-solution failed: {error}"),
            Kind::Sparse { error, .. } => write!(f, "the sparse eigen-solution failed: {error}"),
            Kind::NegativeDamping { .. } => write!(f, "the damping is negative: the dissipation function (or damping matrix) is not positive semi-definite, so some motion would gain energy"),
            Kind::TooLarge {
                what,
                limit: Limit::Work,
                ..
            } => write!(f, "{what} exceeds the exact layer's work budget"),
            Kind::TooLarge {
                what,
                limit: Limit::Time,
                ..
            } => write!(f, "{what} takes longer than its time budget"),
            Kind::TooLarge {
                what,
                limit: Limit::Memory,
                ..
            } => write!(
                f,
                "{what} needs more memory than an analysis may hold ({} MiB)",
                crate::budgets::memory_bytes() >> 20
            ),
            Kind::SpeedWithoutValue { text, .. } => write!(f, "the operating speed `{text}` has no value, so it cannot be compared with the natural frequencies"),
            Kind::DegenerateValue { name, value, entry, .. } => write!(f, "the value {name} = {value} makes a denominator zero: {entry} is undefined there"),
        }
    }
}

impl Cause for Kind {
    fn help(&self) -> String {
        match self {
            Kind::Mechanics(e) => e.help(),
            Kind::Methods(e) => e.help(),
            Kind::SingularMass { .. } => "every coordinate needs its own inertia; check that the kinetic energy (or mass matrix) involves each coordinate independently".into(),
            Kind::MassNotPositiveDefinite { .. } => "kinetic energy must be positive for every motion: check the signs and values of the masses and inertias".into(),
            Kind::Numeric { error: ModalError::Overflow, .. } => "give the masses and stiffnesses in units that keep them within some orders of magnitude of each other (kg and N/m, or t and kN/m)".into(),
            Kind::Numeric { .. } => "check that every parameter value is a finite number of a sensible size".into(),
            Kind::NegativeDamping { .. } => "check the signs of the dampers; for a self-excited system with negative damping on purpose, write allow_negative_damping = true under [solve]".into(),
            Kind::TooLarge { limit: Limit::Memory, .. } => "the model is too large to hold in memory as exact matrices: give parameter values, fewer coordinates, or give a large model's matrices as Matrix Market files ({ file = \"K.mtx\" })".into(),
            Kind::SpeedWithoutValue { .. } => "give the parameters it uses values under [parameters], or write the speed as a number with its unit (operating_speed = \"1800 rpm\")".into(),
            Kind::DegenerateValue { name, .. } => format!("a stiffness, mass or length of zero has no meaning where it divides: give {name} a value other than zero, or leave its value out to work in the symbols"),
            Kind::TooLarge { .. } => "the expressions are too large to work exactly in seconds: give parameter values, fewer distinct symbols, lower powers, or the matrices in numbers".into(),
            Kind::Sparse { error, .. } => match error {
                ModalError::SingularShift => "move [solve] shift away from the natural frequency (or leave it out for the lowest modes)".into(),
                ModalError::OutOfMemory => "ask for fewer modes ([solve] modes = N), give a smaller model, or allow the analysis more memory (mdof solve --memory GIB)".into(),
                ModalError::MassNotPositiveDefinite => "every degree of freedom needs a positive mass on the diagonal of M".into(),
                ModalError::NotFinite => "check the matrices' entries".into(),
                ModalError::Overflow => "give the matrices in units that keep their entries within a few orders of magnitude of each other".into(),
                ModalError::NoConvergence => "ask for fewer modes, or give a shift near the modes wanted".into(),
            },
        }
    }

    fn loc(&self) -> Option<&Loc> {
        match self {
            Kind::Mechanics(e) => e.loc(),
            Kind::Methods(e) => e.loc(),
            Kind::SingularMass { at }
            | Kind::MassNotPositiveDefinite { at }
            | Kind::Numeric { at, .. }
            | Kind::Sparse { at, .. }
            | Kind::NegativeDamping { at }
            | Kind::TooLarge { at, .. }
            | Kind::DegenerateValue { at, .. }
            | Kind::SpeedWithoutValue { at, .. } => Some(at),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.kind.fmt(f)
    }
}

impl std::error::Error for Error {}

impl From<Error> for Diagnostic {
    fn from(e: Error) -> Diagnostic {
        Diagnostic::caused(&e.0.source, &e.0.kind)
    }
}
