//! What a problem file describes, once read: coordinates, parameters, the system (energies,
//! matrices or a beam), the options and the methods asked for, with every value exact and
//! located in the file for error messages. The types only; `problem` and `sections` read them.

use crate::diagnostic::Source;
use crate::dimensions::{Dimension, Warning};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::parse::Expr;
use mdof_algebra::poly::Q;
use mdof_algebra::{RatFunc, Var};
use std::ops::Range;

/// Where a value sits in the file.
#[derive(Clone, Debug)]
pub struct Loc {
    /// The key path of the value, as an error message names it (`parameters.m`,
    /// `beam.masses[0].at`).
    pub key: String,
    /// The whole TOML value.
    pub span: Range<usize>,
    /// Where the string's characters start, when they map one to one onto the file.
    pub content_start: Option<usize>,
}

impl Loc {
    /// The file range of a range inside the string value.
    pub(crate) fn inner(&self, r: &Range<usize>) -> Range<usize> {
        match self.content_start {
            Some(s) => s + r.start..s + r.end.max(r.start + 1),
            None => self.span.clone(),
        }
    }
}

/// An expression as typed, its tree, and its exact canonical value.
#[derive(Clone, Debug)]
pub struct Expression {
    /// The expression as written in the file.
    pub text: String,
    /// Its parse tree, kept for printing the derivation as written.
    pub tree: Expr,
    /// Its exact canonical value, parameters left as symbols.
    pub value: RatFunc,
    /// Where it is written.
    pub loc: Loc,
}

/// A generalised coordinate of the problem (`coordinates = ["x1", "x2"]`).
#[derive(Clone, Debug)]
pub struct Coordinate {
    /// Its name as written (`x1`, `theta`).
    pub name: String,
    /// The symbol of the coordinate in expressions. A model given by Matrix Market files
    /// has no expressions in its coordinates, so its coordinates share one placeholder
    /// (`input::matrix_market::coordinates`), which no expression can name.
    pub var: Var,
    /// The symbol of its velocity, the name with a prime (`x1'`).
    pub velocity: Var,
    /// The symbol of its acceleration, the name with two primes (`x1''`).
    pub acceleration: Var,
    /// Where the coordinate is named.
    pub loc: Loc,
}

/// A physical parameter (`[parameters]`), or a symbol used without being declared.
#[derive(Clone, Debug)]
pub struct Parameter {
    /// Its name as written (`m`, `k1`).
    pub name: String,
    /// Its symbol in expressions.
    pub var: Var,
    /// The exact SI value, possibly in terms of other parameters.
    pub value: Option<Expression>,
    /// The unit as written, if any.
    pub unit: Option<String>,
    /// What it is, in words, if the file says.
    pub description: Option<String>,
    /// Where it is declared; None for an implicit parameter.
    pub(crate) loc: Option<Loc>,
    /// Used in a value or force without being declared: symbolic.
    pub implicit: bool,
    /// The dimension, from its unit, its expression or its use, where it is known.
    pub dimension: Option<Dimension>,
}

/// A system given by its energies (`[energies]`), for Lagrange's equation.
#[derive(Clone, Debug)]
pub struct Energies {
    /// The kinetic energy T, in the coordinates and their velocities.
    pub kinetic: Expression,
    /// The potential energy U (springs and gravity).
    pub potential: Expression,
    /// Rayleigh's dissipation function D (1/2 c v^2 per damper), if there is damping.
    pub dissipation: Option<Expression>,
    /// The generalised force on each coordinate, if given.
    pub forces: Vec<Option<Expression>>,
}

/// A matrix as given in a problem file: its entries, times a common factor if any
/// (`{ factor = "k", entries = [...] }`).
#[derive(Clone, Debug)]
pub struct MatrixInput {
    /// The exact matrix, the factor multiplied in.
    pub value: Matrix,
    /// The common factor of the entries, if given.
    pub(crate) factor: Option<Expression>,
    /// The entries as typed (without the factor).
    pub entries: Vec<Vec<String>>,
    /// The entries as read (without the factor), located in the file.
    pub(crate) cells: Vec<Vec<Expression>>,
    /// Where the matrix is given.
    pub loc: Loc,
}

/// Whether the elastic matrix was given as stiffness K or as flexibility a = K^-1.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum StiffnessKind {
    /// `stiffness = ...`: K itself.
    Stiffness,
    /// `flexibility = ...`: the influence coefficients a_ij, inverted to K.
    Flexibility,
}

/// A system given by its matrices (`[matrices]` with `mass`, `stiffness` or
/// `flexibility`, `damping`, `forces`).
#[derive(Clone, Debug)]
pub struct Matrices {
    /// The mass matrix M.
    pub mass: MatrixInput,
    /// Whether `stiffness` holds K or the flexibility matrix.
    pub stiffness_kind: StiffnessKind,
    /// The stiffness matrix K, or the flexibility matrix as given (see `stiffness_kind`).
    pub stiffness: MatrixInput,
    /// The damping matrix C, if there is damping.
    pub damping: Option<MatrixInput>,
    /// The force on each coordinate, if given.
    pub forces: Vec<Option<Expression>>,
}

/// How the problem gives its system: one of the ways to M, C, K and f.
#[derive(Clone, Debug)]
pub enum System {
    /// Kinetic and potential energies and a dissipation function (`[energies]`).
    Energies(Box<Energies>),
    /// The matrices themselves (`[matrices]`).
    Matrices(Box<Matrices>),
    /// A beam with lumped masses (`[beam]`), by flexibility influence coefficients.
    Beam(Box<BeamSpec>),
    /// Masses, springs, dampers and forces (`[elements]`, see `input::elements`).
    Elements(Box<crate::elements::Elements>),
    /// Mass, stiffness and damping from Matrix Market files (`input::matrix_market`):
    /// numeric only, of any size.
    MatrixFiles(Box<crate::matrix_market::MatrixFiles>),
}

/// How mode shapes are scaled (`normalise` under `[solve]`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Normalisation {
    /// Largest magnitude = 1 (the lecture notes' convention).
    Max,
    /// First non-zero component = 1.
    First,
    /// u^T M u = 1.
    Mass,
}

impl Normalisation {
    /// As written in a problem file (`max`, `first`, `mass`).
    pub fn name(self) -> &'static str {
        match self {
            Normalisation::Max => "max",
            Normalisation::First => "first",
            Normalisation::Mass => "mass",
        }
    }
}

/// A rotational speed or frequency as given (`operating_speed = "1800 rev/min"`).
#[derive(Clone, Debug)]
pub struct Speed {
    /// The value as written, with its unit.
    pub text: String,
    /// In rad/s, exact.
    pub rad_per_s: RatFunc,
    /// Where it is given.
    pub loc: Loc,
}

/// The `[solve]` settings of a problem.
#[derive(Clone, Debug)]
pub struct Options {
    /// What the question states besides the data (`show = ["energies"]`).
    pub show: Vec<Shown>,
    /// How mode shapes are scaled (default: largest magnitude 1).
    pub normalise: Normalisation,
    /// The speed to compare the natural frequencies with, if given.
    pub operating_speed: Option<Speed>,
    /// A damping that is not positive semi-definite is intended (a self-excited system).
    pub allow_negative_damping: Option<Loc>,
    /// `modes = N`: the N lowest modes (or the N nearest `shift`), by the sparse solver.
    pub modes: Option<(usize, Loc)>,
    /// `shift`: the frequency the sparse solver looks around.
    pub shift: Option<Speed>,
}

/// A part of the model a question may state, where it is not to be derived.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Shown {
    /// T, U, D and the generalised forces.
    Energies,
}

impl Shown {
    /// What `show` may list, as written.
    pub(crate) const NAMES: &'static str = "\"energies\"";

    /// The part `show` names, None for a name it may not list.
    pub(crate) fn parse(s: &str) -> Option<Shown> {
        match s {
            "energies" => Some(Shown::Energies),
            _ => None,
        }
    }
}

/// A problem, once read: everything its file says, every value exact and located.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The file it was read from (name and text), for error messages.
    pub source: Source,
    /// Its title.
    pub title: String,
    /// The question in words (a Markdown subset), if given.
    pub description: Option<String>,
    /// The generalised coordinates, in order: the rows of M, C and K.
    pub coordinates: Vec<Coordinate>,
    /// The declared parameters, then those used without being declared.
    pub parameters: Vec<Parameter>,
    /// How the system is given.
    pub system: System,
    /// The static equilibrium to linearise about, by coordinate index.
    pub equilibrium: Vec<(usize, Expression)>,
    /// The `[solve]` settings.
    pub options: Options,
    /// Matrix iteration and the approximate methods asked for.
    pub methods: Methods,
    /// The forced response asked for (`[response]`).
    pub response: Option<crate::response::ResponseSpec>,
    /// The initial displacements and velocities of a free response (`[initial]`).
    pub initial: Option<crate::initial::InitialSpec>,
    /// The parameter values of the variants of the problem (`[variants]`).
    pub variants: Option<crate::variants::VariantsSpec>,
    /// How answers to it are marked (`[marking]`, read by `mdof check`).
    pub marking: crate::marking::Marking,
    /// What the dimensional analysis remarks (bare numbers read as SI); shown on standard
    /// error and in the JSON notes, never in the worked solution.
    pub warnings: Vec<Warning>,
}

/// How a beam is supported.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Support {
    /// Clamped at x = 0, free at x = L.
    Cantilever,
    /// Pinned at both ends.
    SimplySupported,
    /// Clamped at both ends.
    ClampedClamped,
}

impl Support {
    /// In words, for the worked solution.
    pub fn name(self) -> &'static str {
        match self {
            Support::Cantilever => "cantilever",
            Support::SimplySupported => "simply supported",
            Support::ClampedClamped => "clamped-clamped",
        }
    }

    /// As written in a problem file.
    pub fn key(self) -> &'static str {
        match self {
            Support::Cantilever => "cantilever",
            Support::SimplySupported => "simply-supported",
            Support::ClampedClamped => "clamped-clamped",
        }
    }
}

/// A point mass on a beam.
#[derive(Clone, Debug)]
pub struct PointMass {
    /// Its distance x from the left end (the clamped end of a cantilever).
    pub at: Expression,
    /// Its mass.
    pub mass: Expression,
}

/// A beam's own mass, lumped by load sharing.
#[derive(Clone, Debug)]
pub struct Distributed {
    /// The beam's whole mass.
    pub mass: Expression,
    /// Active stations (supports excluded).
    pub stations: usize,
    /// Where it is given.
    pub loc: Loc,
}

/// A beam with lumped masses (`[beam]`).
#[derive(Clone, Debug)]
pub struct BeamSpec {
    /// How it is supported.
    pub support: Support,
    /// Its span L.
    pub length: Expression,
    /// Its flexural rigidity EI.
    pub ei: Expression,
    /// The point masses on it.
    pub masses: Vec<PointMass>,
    /// Its own mass, if it is not negligible.
    pub distributed: Option<Distributed>,
    /// The forces of `[forces]` on its coordinates (None where there is none).
    pub forces: Vec<Option<Expression>>,
    /// Where `[beam]` is.
    pub loc: Loc,
}

impl BeamSpec {
    /// The number of lumped masses, which is the number of coordinates.
    pub(crate) fn station_count(&self) -> usize {
        match &self.distributed {
            Some(d) => d.stations,
            None => self.masses.len(),
        }
    }
}

/// Matrix iteration as asked for (`[matrix_iteration]`).
#[derive(Clone, Debug)]
pub struct IterationSpec {
    /// The trial vector (default: all ones).
    pub start: Option<Vec<Q>>,
    /// A fixed number of iterations, as in an examination.
    pub iterations: Option<usize>,
    /// Otherwise iterate until the estimate changes by less than this (relative).
    pub tolerance: f64,
    /// How many modes, by sweeping.
    pub modes: usize,
    /// Iterate with D^-1 towards the highest mode.
    pub highest: bool,
    /// Iterate with (K + s M)^-1 M (needed when K is singular).
    pub shift: Option<Expression>,
    /// Where `[matrix_iteration]` is.
    pub loc: Loc,
}

/// The trial vector of Rayleigh's quotient.
#[derive(Clone, Debug)]
pub enum Trial {
    /// Given, one exact component per coordinate.
    Vector(Vec<Q>),
    /// The static deflection under the weights m_i g.
    Static,
}

/// Rayleigh's quotient as asked for (`[rayleigh]`).
#[derive(Clone, Debug)]
pub struct RayleighSpec {
    /// The trial vector (default: the static deflection).
    pub trial: Trial,
    /// Where `[rayleigh]` is.
    pub loc: Loc,
}

/// The methods a problem asks for; each None when not asked, the sections' places
/// otherwise.
#[derive(Clone, Debug, Default)]
pub struct Methods {
    /// Matrix iteration (`[matrix_iteration]`).
    pub iteration: Option<IterationSpec>,
    /// Dunkerley's estimate of w1 (`[dunkerley]`).
    pub dunkerley: Option<Loc>,
    /// Rayleigh's quotient (`[rayleigh]`).
    pub rayleigh: Option<RayleighSpec>,
    /// The whirling speed of a shaft with point loads (`[whirling]`).
    pub whirling: Option<Loc>,
}

/// The most iterations an exact (fixed-count) iteration may ask for.
pub(crate) const MAX_EXACT_ITERATIONS: usize = 30;
