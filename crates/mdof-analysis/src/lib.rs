#![warn(missing_docs)]
//! The analysis of one problem as a pipeline of named stages, by the kind of model it is.
//! A lumped model, its matrices exact (energies, matrices, flexibility, a beam, an element
//! network), goes through `lumped`: the linear system, the parameter values, the modes
//! (`modes`: the numeric eigen-solution, the exact frequency equation and modes in the
//! parameters and at the values, the two assembled), damping and stability, the order of
//! the modes (`order`), the operating speed, the methods, the forced response (`forced`)
//! and the free one (`free`), and the self-checks. A model given by Matrix Market files
//! takes its own numeric stage (`sparse`) instead.

mod damping;
mod definite;
mod error;
mod exact;
mod forced;
mod free;
mod lumped;
mod modes;
mod order;
mod progress;
mod sparse;
mod speed;

pub use damping::{Damping, Stability, StabilityBasis};
pub use definite::Definiteness;
pub use error::Error;
pub use exact::Depth;
pub use free::{FreeResponse, ModalStart, Motion, Unavailable};
pub use lumped::{budgets, Cut, ExactModal, Lumped, Polynomial, SelfChecks, Values};
pub use modes::Mode;
pub use sparse::{Sparse, MAX_MODE_NUMBERS};
pub use speed::{SpeedCheck, Verdict, RESONANCE_BAND};

use error::Kind;
use mdof_algebra::budget::{self, Budget};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::Var;
use mdof_input::schema::{Loc, Normalisation, Problem, System};
use mdof_model::modal::eigen::{Dense, Scaling};
use mdof_model::response::Response;

/// The analysis of a problem, by the kind of model it is.
#[derive(Clone, Debug)]
pub enum Analysis {
    /// A model whose matrices are exact (energies, matrices, flexibility, a beam, an element
    /// network): the exact and the numeric solution.
    Lumped(Box<Lumped>),
    /// A model given by Matrix Market files: numbers only, its lowest modes by shift-invert
    /// Lanczos and the forced response over them.
    Sparse(Box<Sparse>),
}

impl Analysis {
    /// The problem as read.
    pub fn problem(&self) -> &Problem {
        match self {
            Analysis::Lumped(l) => &l.problem,
            Analysis::Sparse(s) => &s.problem,
        }
    }
    /// The problem, to change what its keys show (a sheet's `show`).
    pub fn problem_mut(&mut self) -> &mut Problem {
        match self {
            Analysis::Lumped(l) => &mut l.problem,
            Analysis::Sparse(s) => &mut s.problem,
        }
    }
    /// The modes, lowest eigenvalue first.
    pub fn modes(&self) -> &[Mode] {
        match self {
            Analysis::Lumped(l) => &l.modes,
            Analysis::Sparse(s) => &s.modes,
        }
    }
    /// The forced response, where the problem asks for one.
    pub fn response(&self) -> Option<&Response> {
        match self {
            Analysis::Lumped(l) => l.response.as_ref(),
            Analysis::Sparse(s) => s.response.as_ref(),
        }
    }
    /// How the problem asks its mode shapes to be scaled.
    pub fn normalisation(&self) -> Normalisation {
        self.problem().options.normalise
    }
    /// The analysis of a lumped model; None for a model given by files.
    pub fn lumped(&self) -> Option<&Lumped> {
        match self {
            Analysis::Lumped(l) => Some(l),
            Analysis::Sparse(_) => None,
        }
    }
    /// The analysis of a lumped model, or the sparse one given back.
    pub fn into_lumped(self) -> Result<Box<Lumped>, Box<Sparse>> {
        match self {
            Analysis::Lumped(l) => Ok(l),
            Analysis::Sparse(s) => Err(s),
        }
    }
    /// The analysis of a model given by files; None for a lumped model.
    pub fn sparse(&self) -> Option<&Sparse> {
        match self {
            Analysis::Sparse(s) => Some(s),
            Analysis::Lumped(_) => None,
        }
    }
}

/// The analysis of a problem: numeric only for a model given by files; else exact and
/// numeric, its exact work under the `budgets`: a part over its budget is left out (listed
/// in [`Lumped::cuts`]), and only work that cannot be left out (the derivation of M, C and
/// K) over budget is an error.
pub fn analyse(problem: Problem) -> Result<Analysis, Error> {
    if let System::MatrixFiles(_) = problem.system {
        return sparse::analyse(problem).map(|s| Analysis::Sparse(Box::new(s)));
    }
    let total = Budget::work(budgets::TOTAL)
        .within(std::time::Duration::from_secs(budgets::DEADLINE_SECONDS))
        .memory(budgets::memory_bytes());
    let at = mass_loc(&problem);
    let source = problem.source.clone();
    budget::run(total, move || {
        lumped::analyse(problem).map(|l| Analysis::Lumped(Box::new(l)))
    })
    .unwrap_or_else(|e| {
        Err(Error::new(
            Kind::TooLarge {
                what: "the exact work of this analysis",
                at,
                limit: e.limit,
            },
            source,
        ))
    })
}

/// The eigensolver's scaling for a normalisation of the problem file.
pub(crate) fn scaling(n: Normalisation) -> Scaling {
    match n {
        Normalisation::Max => Scaling::LargestComponent,
        Normalisation::First => Scaling::FirstComponent,
        Normalisation::Mass => Scaling::UnitModalMass,
    }
}

pub(crate) fn numeric_matrix(m: &Matrix, value: &dyn Fn(Var) -> Option<f64>) -> Option<Dense> {
    (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| m.get(i, j).eval_f64(value)).collect())
        .collect()
}

/// Where the damping of the problem is written.
pub(crate) fn damping_loc(problem: &Problem) -> Loc {
    match &problem.system {
        System::Energies(e) => e
            .dissipation
            .as_ref()
            .map_or_else(|| e.kinetic.loc.clone(), |d| d.loc.clone()),
        System::Matrices(m) => m
            .damping
            .as_ref()
            .map_or_else(|| m.mass.loc.clone(), |d| d.loc.clone()),
        System::Beam(b) => b.loc.clone(),
        System::MatrixFiles(m) => m.loc.clone(),
        System::Elements(e) => e
            .dampers
            .first()
            .map_or_else(|| e.loc.clone(), |d| d.loc.clone()),
    }
}

/// Where the mass of the problem is written.
pub(crate) fn mass_loc(problem: &Problem) -> Loc {
    match &problem.system {
        System::Energies(e) => e.kinetic.loc.clone(),
        System::Matrices(m) => m.mass.loc.clone(),
        System::Beam(b) => b.loc.clone(),
        System::MatrixFiles(m) => m.loc.clone(),
        System::Elements(e) => e
            .masses
            .first()
            .map_or_else(|| e.loc.clone(), |m| m.loc.clone()),
    }
}

pub(crate) fn fail(problem: &Problem, kind: Kind) -> Error {
    Error::new(kind, problem.source.clone())
}
