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
use error::Error;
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

/// A method asked for that does not apply to this system (a note, `not_applicable`, in
/// the solution; the rest of the solution is written).
#[derive(Clone, Debug, PartialEq)]
pub struct NotApplicable {
    /// The method's key in the JSON: `dunkerley`, `rayleigh`, `whirling`.
    pub method: &'static str,
    /// Why it does not apply.
    pub reason: String,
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
    /// The methods asked for that do not apply, with the reason.
    pub not_applicable: Vec<NotApplicable>,
}

/// Why K, invertible in the parameters, is singular at their values (`k = 0 N/m makes K
/// singular at the values`); None when it is not, or when some entry has no value.
fn singular_at_values(problem: &Problem, system: &LinearSystem) -> Option<String> {
    let k = &system.linear.stiffness;
    if k.det().is_zero() {
        return None;
    }
    let values = problem.exact_values();
    let rows: Option<Vec<Vec<RatFunc>>> = k
        .to_rows()
        .iter()
        .map(|r| {
            r.iter()
                .map(|x| mdof_algebra::calculus::try_substitute(x, &values))
                .collect()
        })
        .collect();
    let at_values = Matrix::from_rows(rows?);
    if at_values
        .to_rows_ref()
        .iter()
        .any(|x| !x.symbols().is_empty())
        || !at_values.det().is_zero()
    {
        return None;
    }
    let symbols: std::collections::BTreeSet<_> =
        k.to_rows_ref().iter().flat_map(|x| x.symbols()).collect();
    let zeros: Vec<String> = problem
        .parameters
        .iter()
        .filter(|p| symbols.contains(&p.var) && values.get(&p.var).is_some_and(RatFunc::is_zero))
        .map(|p| match &p.value {
            Some(v) => format!("{} = {}", p.name, v.text),
            None => format!("{} = 0", p.name),
        })
        .collect();
    Some(if zeros.is_empty() {
        "K is singular at the parameter values (det K = 0 there)".to_string()
    } else {
        format!(
            "{} {} K singular at the values (det K = 0 there)",
            zeros.join(", "),
            if zeros.len() == 1 { "makes" } else { "make" }
        )
    })
}

/// F, with D = F M: the flexibility matrix where the problem has one, else K^-1.
fn flexibility(system: &LinearSystem) -> Option<Matrix> {
    system
        .flexibility
        .clone()
        .or_else(|| system.linear.stiffness.inverse())
}

/// The dynamic matrix D = F M of the estimates: the flexibility where the problem has
/// one, else K^-1 M; for a free system (K singular), that of the system with its rigid-body
/// modes swept out, D = (K + sum M u u^T M/(u^T M u))^-1 M S with the sweeping matrix
/// S = I - sum u u^T M/(u^T M u), so that D u = 0 for a rigid-body mode u and D X = X/lambda
/// for an elastic mode X.
#[derive(Clone, Debug)]
pub struct Swept {
    /// D, exactly.
    pub dynamic: Matrix,
    /// The rigid-body modes swept out (the null space of K, M-orthogonal); empty when K is
    /// invertible.
    pub rigid: Vec<Vec<RatFunc>>,
}

fn dynamic_matrix(system: &LinearSystem) -> Option<Swept> {
    let lin = &system.linear;
    if let Some(f) = flexibility(system) {
        return Some(Swept {
            dynamic: f.mul(&lin.mass),
            rigid: Vec::new(),
        });
    }
    let rigid = lin.mass.orthogonalise(lin.stiffness.null_space());
    if rigid.is_empty() {
        return None;
    }
    let n = lin.mass.rows();
    let (mut shifted, mut sweep) = (lin.stiffness.clone(), Matrix::identity(n));
    for u in &rigid {
        let mu = lin.mass.mul_vec(u);
        let norm = lin.mass.inner(u, u);
        let over = |x: RatFunc| x.div(&norm);
        let outer = Matrix::from_fn(n, n, |i, j| over(mu[i].mul(&mu[j])).unwrap_or_default());
        let projector = Matrix::from_fn(n, n, |i, j| over(u[i].mul(&mu[j])).unwrap_or_default());
        shifted = shifted.add(&outer);
        sweep = sweep.sub(&projector);
    }
    Some(Swept {
        dynamic: shifted.inverse()?.mul(&lin.mass).mul(&sweep),
        rigid,
    })
}

/// An unstable mode (a negative eigenvalue), which no bound of Dunkerley's holds for.
fn unstable(solution: Option<&ModalSolution>) -> Option<f64> {
    solution.and_then(|s| s.eigenvalues.iter().copied().find(|&l| l < 0.0))
}

/// Runs every method the problem asks for on its linear system; `solution`, the numeric
/// modes, gives the determinant method's values they are compared with. A method that does
/// not apply (Dunkerley's on an unstable system, the whirling speed of a free shaft) is
/// listed in `not_applicable`.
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
    // K invertible in the parameters but singular at their values (a stiffness of 0 N/m):
    // the methods that need K^-1 there do not apply
    let singular_at_values = singular_at_values(problem, system);
    if let Some(spec) = &methods.iteration {
        match &singular_at_values {
            Some(why) if !spec.highest && spec.shift.is_none() => {
                out.not_applicable.push(NotApplicable {
                    method: "matrix_iteration",
                    reason: format!("Matrix iteration iterates D = K^-1 M, and {why}; a shift (`shift` in [matrix_iteration]) iterates (K + s M)^-1 M instead"),
                });
            }
            _ => {
                out.iteration = Some(matrix_iteration::iterate(
                    problem, system, solution, value, spec,
                )?);
            }
        }
    }
    let needs_dynamic = methods.dunkerley.is_some()
        || matches!(
            methods.rayleigh.as_ref().map(|r| &r.trial),
            Some(Trial::Static)
        );
    let swept = if needs_dynamic {
        dynamic_matrix(system)
    } else {
        None
    };
    let mut not_applicable = |method: &'static str, reason: String| {
        out.not_applicable.push(NotApplicable { method, reason });
    };
    if methods.dunkerley.is_some() {
        match (&swept, unstable(solution)) {
            (_, None) if singular_at_values.is_some() && system.flexibility.is_none() => {
                not_applicable(
                    "dunkerley",
                    format!(
                        "Dunkerley's method needs the flexibility matrix K^-1, and {}",
                        singular_at_values.as_deref().unwrap_or_default()
                    ),
                );
            }
            (_, Some(l)) => not_applicable(
                "dunkerley",
                format!("Dunkerley's lower bound needs every eigenvalue positive, and the equilibrium is unstable (lambda = {} s^-2)", (l * 1e6).round() / 1e6),
            ),
            (None, None) => not_applicable(
                "dunkerley",
                "Dunkerley's method needs the flexibility matrix, and K is singular without a rigid-body mode to sweep out".into(),
            ),
            (Some(d), None) => out.dunkerley = estimates::dunkerley(d, solution),
        }
    }
    if let Some(spec) = &methods.rayleigh {
        let trial = match &spec.trial {
            Trial::Vector(v) => Ok((iteration::q_vector(v), None)),
            Trial::Static => match (&singular_at_values, &swept) {
                (Some(why), _) if system.flexibility.is_none() => {
                    Err(format!("the static deflection needs K^-1, and {why}"))
                }
                (_, Some(d)) => {
                    let (u, ramp) = estimates::static_shape(&d.dynamic);
                    Ok((u, Some((d.rigid.len(), ramp))))
                }
                (_, None) => Err("the static deflection needs K to be invertible or a rigid-body mode to sweep out, and neither holds".into()),
            },
        };
        match trial {
            Ok((trial, swept)) => {
                out.rayleigh = estimates::rayleigh(lin, trial, swept, solution, value);
            }
            Err(reason) => not_applicable("rayleigh", reason),
        }
    }
    if methods.whirling.is_some() {
        match flexibility(system) {
            // as for Dunkerley's estimate, which the whirling speed's working includes
            _ if unstable(solution).is_some() => not_applicable(
                "whirling",
                format!(
                    "the whirling speed is the shaft's lowest natural frequency, with Dunkerley's lower bound beside it, and the equilibrium is unstable (lambda = {} s^-2): its lowest mode has no frequency",
                    unstable(solution).map_or(0.0, |l| (l * 1e6).round() / 1e6)
                ),
            ),
            Some(_) if singular_at_values.is_some() && system.flexibility.is_none() => {
                not_applicable(
                    "whirling",
                    format!(
                        "the whirling speed needs the shaft's flexibility K^-1, and {}",
                        singular_at_values.as_deref().unwrap_or_default()
                    ),
                );
            }
            Some(f) => {
                let g = match problem.parameter("g") {
                    Some(p) => RatFunc::var(p.var),
                    None => RatFunc::symbol("g"),
                };
                out.whirling = estimates::whirling(&f, &lin.mass, &g);
            }
            None => not_applicable(
                "whirling",
                "the whirling speed needs the shaft's flexibility, and K is singular: a free shaft has a rigid-body mode and no static deflection under its weights".into(),
            ),
        }
    }
    Ok(out)
}
