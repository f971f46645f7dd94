//! What can be wrong with a system the mechanics cannot derive: a beam that is not one, a
//! singular flexibility, energies that do not linearise, no static equilibrium.

use mdof_input::diagnostic::Cause;
use mdof_input::schema::Loc;
use std::fmt;

/// What the mechanics cannot derive, with where it is written.
#[derive(Clone, Debug)]
pub enum Error {
    /// A beam whose length is zero or negative.
    BeamLengthNotPositive {
        /// Where it is written.
        at: Loc,
    },
    /// A beam whose EI is zero.
    BeamStiffnessZero {
        /// Where it is written.
        at: Loc,
    },
    /// A beam's EI or mass that is zero or negative at the parameter values.
    BeamValueNotPositive {
        /// What it is (`the bending stiffness EI`, `a point mass`).
        what: &'static str,
        /// Its value at the parameter values.
        value: String,
        /// Where it is written.
        at: Loc,
    },
    /// A point mass on a support.
    MassOnSupport {
        /// Its position, as typed.
        x: String,
        /// Where it is written.
        at: Loc,
    },
    /// A point mass beyond the ends of the beam.
    MassOutsideBeam {
        /// Its position, as typed.
        x: String,
        /// The beam's length, as typed.
        length: String,
        /// Where it is written.
        at: Loc,
    },
    /// A point mass between the stations of a beam with its own mass lumped.
    MassBetweenStations {
        /// The stations, as typed.
        stations: String,
        /// Where it is written.
        at: Loc,
    },
    /// Two point masses at the same place.
    CoincidentMasses {
        /// Where it is written.
        at: Loc,
    },
    /// a_ij and a_ji differ: a defect of the beam formulas.
    Reciprocity {
        /// The row (0-based).
        i: usize,
        /// The column (0-based).
        j: usize,
        /// Where it is written.
        at: Loc,
    },
    /// A flexibility matrix with no inverse.
    SingularFlexibility {
        /// Where it is written.
        at: Loc,
    },
    /// A beam's flexibility matrix with no inverse.
    SingularBeamFlexibility {
        /// Where it is written.
        at: Loc,
    },
    /// The linearised equation disagrees with the Hessian of the energies.
    NotQuadratic {
        /// Which term disagrees, and how.
        detail: String,
        /// Where it is written.
        at: Loc,
    },
    /// The given position does not make every dU/dq vanish.
    NotEquilibrium {
        /// Which dU/dq does not vanish, and its value.
        detail: String,
        /// Where it is written.
        at: Loc,
    },
    /// dU/dq = 0 has no solution mdof can find.
    NoEquilibrium {
        /// Why, as a clause after the message.
        detail: String,
        /// Where it is written.
        at: Loc,
    },
    /// A mass, stiffness or damping coefficient of an element that is zero or negative.
    ElementNotPositive {
        /// Which element and which coefficient.
        what: String,
        /// The value, as typed.
        value: String,
        /// Where it is written.
        at: Loc,
    },
    /// An energy (or a force) that divides by zero at the equilibrium, where the
    /// linearisation takes its derivatives: a velocity or a vanishing coordinate in a
    /// denominator.
    UndefinedAtEquilibrium {
        /// Which energy or force.
        what: String,
        /// Where it is written.
        at: Loc,
    },
    /// Newton's law or the influence coefficients disagree with Lagrange's equation: a
    /// defect of mdof.
    RoutesDisagree {
        /// Which route disagrees, and in which term.
        detail: String,
    },
    /// A model given by Matrix Market files has numbers, not exact matrices.
    NumericOnly {
        /// Where it is written.
        at: Loc,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::BeamLengthNotPositive { .. } => write!(f, "the beam's length must be positive"),
            Error::BeamStiffnessZero { .. } => write!(f, "the bending stiffness EI is zero"),
            Error::BeamValueNotPositive { what, value, .. } => write!(f, "{what} is {value} at the parameter values; it must be positive"),
            Error::MassOnSupport { x, .. } => {
                write!(f, "this mass sits on a support (x = {x}), where it cannot move")
            }
            Error::MassOutsideBeam { x, length, .. } => write!(
                f,
                "this mass is outside the beam (x = {x}, the beam runs from 0 to {length})"
            ),
            Error::MassBetweenStations { .. } => write!(
                f,
                "with the beam's own mass lumped at stations, a point mass must sit at a station"
            ),
            Error::CoincidentMasses { .. } => write!(f, "two point masses are at the same place"),
            Error::Reciprocity { i, j, .. } => write!(
                f,
                "the influence coefficients a_{}{} and a_{}{} differ: Maxwell's reciprocal theorem fails",
                i + 1,
                j + 1,
                j + 1,
                i + 1
            ),
            Error::SingularFlexibility { .. } => write!(
                f,
                "the flexibility matrix is singular, so it has no stiffness matrix"
            ),
            Error::SingularBeamFlexibility { .. } => {
                write!(f, "the beam's flexibility matrix is singular")
            }
            Error::NotQuadratic { detail, .. } => write!(f, "{detail}"),
            Error::NotEquilibrium { detail, .. } => {
                write!(f, "the given position is not a static equilibrium: {detail}")
            }
            Error::NoEquilibrium { detail, .. } => {
                write!(f, "cannot find the static equilibrium{detail}")
            }
            Error::ElementNotPositive { what, value, .. } => {
                write!(f, "{what} must be positive, but this one is {value}")
            }
            Error::UndefinedAtEquilibrium { what, .. } => write!(
                f,
                "the {what} is not defined at the equilibrium: with q = q0 and q' = 0 a denominator of its derivatives is zero"
            ),
            Error::RoutesDisagree { detail } => write!(
                f,
                "the three routes to the equations of motion disagree: {detail}"
            ),
            Error::NumericOnly { .. } => write!(
                f,
                "a model given by Matrix Market files is numeric only: it has no exact matrices"
            ),
        }
    }
}

impl Cause for Error {
    fn help(&self) -> String {
        match self {
            Error::BeamLengthNotPositive { .. } => "give the length as a parameter or a positive number".into(),
            Error::BeamStiffnessZero { .. } => "give EI as a parameter or a positive number".into(),
            Error::BeamValueNotPositive { .. } => "a beam's EI and its masses are positive: check the value and the parameters it uses (a mass that is not there is left out)".into(),
            Error::MassOnSupport { .. } => "a mass at a support adds nothing to the dynamics; remove it or move it onto the span".into(),
            Error::MassOutsideBeam { .. } => "give `at` as a distance from x = 0 between 0 and the length".into(),
            Error::MassBetweenStations { stations, .. } => {
                format!("the stations are at {stations}; move the mass there or change `stations`")
            }
            Error::CoincidentMasses { .. } => "add them into one mass".into(),
            Error::Reciprocity { .. } => "this is a bug in mdof's beam formulas; please report it with this file".into(),
            Error::SingularFlexibility { .. } => "check the influence coefficients: a flexibility matrix of a supported structure is invertible (a free body has no flexibility matrix; give its stiffness instead)".into(),
            Error::SingularBeamFlexibility { .. } => "two lumped masses may coincide; give distinct positions".into(),
            Error::NotQuadratic { .. } => "gyroscopic terms (linear in the velocities) and velocity-dependent potentials are not supported; check T, U and D".into(),
            Error::NotEquilibrium { .. } => "give the position where every dU/dq vanishes (q = 0 is tried when [equilibrium] is absent)".into(),
            Error::NoEquilibrium { .. } => "give it under [equilibrium], e.g. r = \"L0 + m*g/k\"".into(),
            Error::ElementNotPositive { .. } => "masses, inertias, stiffnesses and damping coefficients are positive: check the value and the parameters it uses (a spring that is not there is left out)".into(),
            Error::UndefinedAtEquilibrium { .. } => "small vibrations are linearised about the equilibrium, where the velocities are zero: an energy cannot divide by a velocity (1/x', x'^-1) or by a coordinate that is zero there".into(),
            Error::RoutesDisagree { .. } => "this is a bug in mdof's element networks; please report it with this file".into(),
            Error::NumericOnly { .. } => "give the matrices in the problem file for an exact solution".into(),
        }
    }

    fn loc(&self) -> Option<&Loc> {
        match self {
            Error::BeamLengthNotPositive { at }
            | Error::BeamStiffnessZero { at }
            | Error::BeamValueNotPositive { at, .. }
            | Error::MassOnSupport { at, .. }
            | Error::MassOutsideBeam { at, .. }
            | Error::MassBetweenStations { at, .. }
            | Error::CoincidentMasses { at }
            | Error::Reciprocity { at, .. }
            | Error::SingularFlexibility { at }
            | Error::SingularBeamFlexibility { at }
            | Error::NotQuadratic { at, .. }
            | Error::NotEquilibrium { at, .. }
            | Error::NoEquilibrium { at, .. }
            | Error::ElementNotPositive { at, .. }
            | Error::UndefinedAtEquilibrium { at, .. } => Some(at),
            Error::RoutesDisagree { .. } => None,
            Error::NumericOnly { at } => Some(at),
        }
    }
}
