//! The iterative and approximate methods a problem asks for, run on its linear system and
//! compared with the determinant method: matrix iteration (with sweeping), Dunkerley,
//! Rayleigh, and the whirling speed of a shaft.
//!
//! This module owns the results and [`run`], which runs each method asked for; matrix
//! iteration's stages are in `matrix_iteration`, its arithmetic in [`iteration`], the
//! estimates in [`estimates`] and the study of convergence in [`convergence`].

pub mod convergence;
pub mod error;
pub mod estimates;
pub mod iteration;
mod matrix_iteration;

use crate::mechanics::system::LinearSystem;
use crate::modal::eigen::{Dense, ModalSolution};
use error::{Error, NeedsFlexibility};
use estimates::{Dunkerley, Rayleigh, Whirling};
use iteration::{ExactStep, NumericStep, Operator};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::RatFunc;
use mdof_input::schema::Problem;
use mdof_input::schema::Trial;

/// Iterations allowed when iterating to a tolerance.
pub(crate) const ITERATION_CAP: usize = 2000;

/// One run of matrix iteration, converging to one mode.
#[derive(Clone, Debug)]
pub struct IterationRun {
    /// The mode it converges to, counted from the lowest (1-based).
    pub mode: usize,
    /// The trial vector this run starts from: the start with the swept modes removed,
    /// scaled so that its first non-zero component is 1.
    pub start: Vec<RatFunc>,
    /// The sweeping matrix applied (modes after the first), exactly.
    pub sweep: Option<Matrix>,
    /// The sweeping matrix of a numeric iteration.
    pub sweep_numeric: Option<Dense>,
    /// The steps in exact arithmetic, when a fixed number of iterations is asked for.
    pub exact: Option<Vec<ExactStep>>,
    /// The steps in floating point.
    pub numeric: Vec<NumericStep>,
    /// omega^2 of that mode by the determinant method.
    pub reference: Option<f64>,
    /// |omega_iteration - omega_determinant| / omega_determinant.
    pub error: Option<f64>,
    /// M-cosine between the last iterate and the mode (1 = the mode itself).
    pub cosine: Option<f64>,
}

/// Matrix iteration as run: the operator, the start, and a run per mode asked for.
#[derive(Clone, Debug)]
pub struct IterationResult {
    /// The rigid-body modes of a free system, swept out before the first run.
    pub rigid: Vec<Vec<RatFunc>>,
    /// The operator iterated.
    pub operator: Operator,
    /// How D was formed, for the document: "a M", "K^-1 M", "M^-1 K", "(K + s M)^-1 M".
    pub formed_as: &'static str,
    /// K is singular (rigid-body modes), so D = K^-1 M does not exist.
    pub singular_stiffness: bool,
    /// The matrix iterated, exactly (D, D^-1 or the shifted operator).
    pub dynamic: Matrix,
    /// D has the parameter values substituted (exact numbers).
    pub at_values: bool,
    /// The trial vector as given (default: all ones).
    pub start: Vec<RatFunc>,
    /// The number of iterations asked for; None to iterate to the tolerance.
    pub fixed: Option<usize>,
    /// The relative change of the estimate that ends an iteration to tolerance.
    pub tolerance: f64,
    /// One run per mode, lowest first.
    pub runs: Vec<IterationRun>,
}

/// The results of the methods a problem asks for; each None when not asked.
#[derive(Clone, Debug, Default)]
pub struct MethodResults {
    /// Matrix iteration.
    pub iteration: Option<IterationResult>,
    /// Dunkerley's lower bound on omega_1.
    pub dunkerley: Option<Dunkerley>,
    /// Rayleigh's quotient, an upper bound on omega_1.
    pub rayleigh: Option<Rayleigh>,
    /// The whirling speed of a shaft with point loads.
    pub whirling: Option<Whirling>,
    /// omega_1^2 by the determinant method, for the comparisons.
    pub exact_omega_squared: Option<f64>,
}

/// F, with D = F M: the flexibility matrix where the problem has one, else K^-1.
fn flexibility(system: &LinearSystem) -> Option<Matrix> {
    system
        .flexibility
        .clone()
        .or_else(|| system.linear.stiffness.inverse())
}

/// Runs every method the problem asks for on its linear system; `solution`, the numeric
/// modes, gives the determinant method's values they are compared with.
pub fn run(
    problem: &Problem,
    system: &LinearSystem,
    solution: Option<&ModalSolution>,
    value: &dyn Fn(mdof_algebra::Var) -> Option<f64>,
) -> Result<MethodResults, Error> {
    let methods = &problem.methods;
    let lin = &system.linear;
    let mut out = MethodResults {
        exact_omega_squared: solution
            .and_then(|s| s.eigenvalues.iter().copied().find(|&l| l > 0.0)),
        ..Default::default()
    };
    if let Some(spec) = &methods.iteration {
        out.iteration = Some(matrix_iteration::iterate(
            problem, system, solution, value, spec,
        )?);
    }
    let needs_flexibility = methods.dunkerley.is_some()
        || methods.whirling.is_some()
        || matches!(
            methods.rayleigh.as_ref().map(|r| &r.trial),
            Some(Trial::Static)
        );
    let flex = if needs_flexibility {
        flexibility(system)
    } else {
        None
    };
    if let Some(loc) = &methods.dunkerley {
        let Some(f) = &flex else {
            return Err(Error::SingularStiffness {
                needs: NeedsFlexibility::Dunkerley,
                at: loc.clone(),
            });
        };
        out.dunkerley = estimates::dunkerley(&f.mul(&lin.mass));
    }
    if let Some(spec) = &methods.rayleigh {
        let (trial, is_static) = match &spec.trial {
            Trial::Vector(v) => (iteration::q_vector(v), false),
            Trial::Static => match &flex {
                Some(f) => (estimates::static_shape(f, &lin.mass), true),
                None => {
                    return Err(Error::SingularStiffness {
                        needs: NeedsFlexibility::StaticDeflection,
                        at: spec.loc.clone(),
                    })
                }
            },
        };
        out.rayleigh = estimates::rayleigh(&lin.mass, &lin.stiffness, trial, is_static);
    }
    if let Some(loc) = &methods.whirling {
        let Some(f) = &flex else {
            return Err(Error::SingularStiffness {
                needs: NeedsFlexibility::Whirling,
                at: loc.clone(),
            });
        };
        let g = match problem.parameter("g") {
            Some(p) => RatFunc::var(p.var),
            None => RatFunc::symbol("g"),
        };
        out.whirling = estimates::whirling(f, &lin.mass, &g);
    }
    Ok(out)
}
