//! The iterative and approximate methods a problem asks for, run on its linear system and
//! compared with the determinant method: matrix iteration (with sweeping), Dunkerley,
//! Rayleigh, and the whirling speed of a shaft.

pub mod convergence;
pub mod error;
pub mod estimates;
pub mod iteration;

use crate::mechanics::system::LinearSystem;
use crate::modal::eigen::{Dense, ModalSolution};
use error::{Error, NeedsFlexibility};
use estimates::{Dunkerley, Rayleigh, Whirling};
use iteration::{ExactStep, NumericStep, Operator, Orthogonality, Stall};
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

fn numeric(m: &Matrix, value: &dyn Fn(mdof_algebra::Var) -> Option<f64>) -> Option<Dense> {
    (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| m.get(i, j).eval_f64(value)).collect())
        .collect()
}

/// F, with D = F M: the flexibility matrix where the problem has one, else K^-1.
fn flexibility(system: &LinearSystem) -> Option<Matrix> {
    system
        .flexibility
        .clone()
        .or_else(|| system.linear.stiffness.inverse())
}

/// Matrix iteration as the problem asks: the operator (D, D^-1 or the shifted form),
/// every iterate, the sweeping of the modes found and of the rigid-body modes, and the
/// comparison with the determinant method.
fn iterate(
    problem: &Problem,
    system: &LinearSystem,
    solution: Option<&ModalSolution>,
    value: &dyn Fn(mdof_algebra::Var) -> Option<f64>,
    spec: &mdof_input::schema::IterationSpec,
) -> Result<IterationResult, Error> {
    let n = system.linear.mass.rows();
    let singular = system.linear.stiffness.det().is_zero();
    // iterate in the parameters when M and K are common factors times numbers (as in an
    // exam: D = (I/k) [...]), else with the values substituted from the start, whose
    // matrices and iterates stay small
    let values = problem.exact_values();
    let valued = |m: &Matrix| {
        m.to_rows_ref().iter().all(|x| {
            x.symbols()
                .iter()
                .all(|v| v.is_numeric() || values.contains_key(v))
        })
    };
    let compact = |m: &Matrix| {
        m.common_factor().0.is_some() || m.to_rows_ref().iter().all(|x| x.is_constant())
    };
    let lin_values;
    let mut flexibility = system.flexibility.clone();
    let (lin, at_values) = if valued(&system.linear.mass)
        && valued(&system.linear.stiffness)
        && !(compact(&system.linear.mass) && compact(&system.linear.stiffness))
    {
        let at = |m: &Matrix| m.map(|x| mdof_algebra::calculus::substitute(x, &values));
        flexibility = flexibility.map(|f| at(&f));
        lin_values = crate::mechanics::lagrange::Linear {
            mass: at(&system.linear.mass),
            damping: at(&system.linear.damping),
            stiffness: at(&system.linear.stiffness),
            forces: system.linear.forces.clone(),
        };
        (&lin_values, true)
    } else {
        (&system.linear, false)
    };
    // a free system's rigid-body modes (the null space of K), M-orthogonal, swept out first
    let rigid: Vec<Vec<RatFunc>> = if singular && !spec.highest {
        lin.mass.orthogonalise(lin.stiffness.null_space())
    } else {
        Vec::new()
    };
    let (operator, formed_as, dynamic) = if spec.highest {
        let Some(inv) = lin.mass.inverse() else {
            return Err(Error::SingularShift {
                at: spec.loc.clone(),
            });
        };
        (Operator::Inverse, "M^-1 K", inv.mul(&lin.stiffness))
    } else if singular || spec.shift.is_some() {
        let s = match &spec.shift {
            Some(e) => {
                if at_values {
                    mdof_algebra::calculus::substitute(&e.value, &values)
                } else {
                    e.value.clone()
                }
            }
            // a shift of the order of the system's frequencies: trace(K)/trace(M)
            None => {
                let tk = (0..n).fold(RatFunc::zero(), |a, i| a.add(lin.stiffness.get(i, i)));
                let tm = (0..n).fold(RatFunc::zero(), |a, i| a.add(lin.mass.get(i, i)));
                tk.div(&tm).unwrap_or_else(RatFunc::one)
            }
        };
        let shifted = lin.stiffness.add(&lin.mass.scale(&s));
        let Some(inv) = shifted.inverse() else {
            return Err(Error::SingularShift {
                at: spec.loc.clone(),
            });
        };
        (Operator::Shifted(s), "(K + s M)^-1 M", inv.mul(&lin.mass))
    } else {
        match &flexibility {
            Some(a) => (Operator::Dynamic, "a M", a.mul(&lin.mass)),
            None => match lin.stiffness.inverse() {
                Some(inv) => (Operator::Dynamic, "K^-1 M", inv.mul(&lin.mass)),
                None => {
                    return Err(Error::SingularShift {
                        at: spec.loc.clone(),
                    })
                }
            },
        }
    };
    // the default trial vector: all ones; alternating signs towards the highest mode; a
    // ramp for a free system (all ones is its rigid-body mode)
    let start: Vec<RatFunc> = match &spec.start {
        Some(v) => iteration::q_vector(v),
        None if spec.highest => (0..n)
            .map(|i| RatFunc::int(if i % 2 == 0 { 1 } else { -1 }))
            .collect(),
        None if !rigid.is_empty() => (1..=n).map(|i| RatFunc::int(i as i64)).collect(),
        None => vec![RatFunc::one(); n],
    };
    let d_num = numeric(&dynamic, value);
    let m_num = numeric(&lin.mass, value);
    if spec.iterations.is_none() && d_num.is_none() {
        return Err(Error::ToleranceNeedsValues {
            at: spec.loc.clone(),
        });
    }
    let shift_num = match &operator {
        Operator::Shifted(s) => s.eval_f64(value).unwrap_or(0.0),
        _ => 0.0,
    };
    // the trial vector must not be M-orthogonal to the mode it should converge to
    if let (Some(sol), Some(m)) = (solution, &m_num) {
        let target = if spec.highest {
            n - 1
        } else {
            sol.eigenvalues.iter().position(|&l| l > 0.0).unwrap_or(0)
        };
        let target = if matches!(operator, Operator::Shifted(_)) {
            rigid.len()
        } else {
            target
        };
        let s: Vec<f64> = start
            .iter()
            .map(|x| x.eval_f64(value).unwrap_or(0.0))
            .collect();
        if iteration::mass_cosine(&s, &sol.modes[target], m) < 1e-9 {
            return Err(Error::OrthogonalStart {
                mode: target + 1,
                at: spec.loc.clone(),
            });
        }
    }
    let mut runs: Vec<IterationRun> = Vec::new();
    let mut swept_exact: Vec<Vec<RatFunc>> = rigid.clone();
    let mut swept_numeric: Vec<Vec<f64>> = rigid
        .iter()
        .filter_map(|u| u.iter().map(|x| x.eval_f64(value)).collect())
        .collect();
    // the elastic modes only: a free system's rigid-body modes are not iterated for
    for r in 0..spec.modes.min(n - rigid.len()) {
        let sweeping = !swept_exact.is_empty() || !swept_numeric.is_empty();
        let sweep = (sweeping && spec.iterations.is_some())
            .then(|| iteration::sweeping_exact(&swept_exact, &lin.mass, Orthogonality::Mass));
        let sweep_numeric =
            match &m_num {
                Some(m) if sweeping && spec.iterations.is_none() => Some(
                    iteration::sweeping_numeric(&swept_numeric, m, Orthogonality::Mass),
                ),
                _ => None,
            };
        let d_r = match &sweep {
            Some(s) => dynamic.mul(s),
            None => dynamic.clone(),
        };
        // an exact run starts from the start with the modes already found swept out of it
        let run_start = match &sweep {
            Some(sw) => {
                let swept = sw.mul_vec(&start);
                match swept.iter().find(|x| !x.is_zero()) {
                    Some(p) => swept
                        .iter()
                        .map(|x| x.div(p).unwrap_or_else(RatFunc::zero))
                        .collect(),
                    None => start.clone(),
                }
            }
            None => start.clone(),
        };
        let exact = match spec.iterations {
            Some(k) => Some(
                iteration::iterate_exact(&d_r, &run_start, &operator, k).map_err(|stall| {
                    match stall {
                        iteration::ExactStall::Vanished => Error::Vanished {
                            mode: r + 1,
                            at: spec.loc.clone(),
                        },
                        iteration::ExactStall::TooLarge(done) => Error::TooLarge {
                            done,
                            at: spec.loc.clone(),
                        },
                    }
                })?,
            ),
            None => None,
        };
        let numeric_steps = match (&exact, &d_num) {
            (Some(steps), _) => steps
                .iter()
                .filter_map(|s| {
                    Some(NumericStep {
                        product: s
                            .product
                            .iter()
                            .map(|x| x.eval_f64(value))
                            .collect::<Option<_>>()?,
                        factor: s.factor.eval_f64(value)?,
                        vector: s
                            .vector
                            .iter()
                            .map(|x| x.eval_f64(value))
                            .collect::<Option<_>>()?,
                        estimate: s.estimate.eval_f64(value)?,
                    })
                })
                .collect(),
            (None, Some(d)) => {
                let d_r = match &sweep_numeric {
                    Some(s) => iteration::dense_mul(d, s),
                    None => d.clone(),
                };
                let s: Vec<f64> = run_start
                    .iter()
                    .map(|x| x.eval_f64(value).unwrap_or(0.0))
                    .collect();
                match iteration::iterate_numeric(
                    &d_r,
                    &s,
                    &operator,
                    shift_num,
                    None,
                    spec.tolerance,
                    ITERATION_CAP,
                ) {
                    Ok(steps) => steps,
                    Err((Stall::Vanished, _)) => {
                        return Err(Error::Vanished {
                            mode: r + 1,
                            at: spec.loc.clone(),
                        })
                    }
                    Err((Stall::NotConverged { last, change }, _)) => {
                        return Err(Error::NotConverged {
                            mode: r + 1,
                            cap: ITERATION_CAP,
                            last,
                            change,
                            at: spec.loc.clone(),
                        })
                    }
                }
            }
            (None, None) => Vec::new(),
        };
        if let Some(steps) = &exact {
            swept_exact.push(steps.last().expect("at least one iteration").vector.clone());
        }
        if let Some(last) = numeric_steps.last() {
            swept_numeric.push(last.vector.clone());
        }
        let mode_index = match (&operator, solution) {
            (Operator::Inverse, _) => n - 1 - r,
            (Operator::Shifted(_), _) => rigid.len() + r,
            (Operator::Dynamic, Some(sol)) => {
                sol.eigenvalues.iter().position(|&l| l > 0.0).unwrap_or(0) + r
            }
            (Operator::Dynamic, None) => r,
        };
        let reference = solution.and_then(|s| s.eigenvalues.get(mode_index).copied());
        let last = numeric_steps.last();
        let error = match (last, reference) {
            (Some(l), Some(w2)) if w2 > 0.0 => {
                Some((l.estimate.max(0.0).sqrt() - w2.sqrt()).abs() / w2.sqrt())
            }
            _ => None,
        };
        let cosine = match (last, solution, &m_num) {
            (Some(l), Some(sol), Some(m)) => sol
                .modes
                .get(mode_index)
                .map(|mode| iteration::mass_cosine(&l.vector, mode, m)),
            _ => None,
        };
        runs.push(IterationRun {
            start: run_start,
            mode: mode_index + 1,
            sweep,
            sweep_numeric,
            exact,
            numeric: numeric_steps,
            reference,
            error,
            cosine,
        });
    }
    Ok(IterationResult {
        rigid,
        operator,
        formed_as,
        singular_stiffness: singular,
        dynamic,
        at_values,
        start,
        fixed: spec.iterations,
        tolerance: spec.tolerance,
        runs,
    })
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
        out.iteration = Some(iterate(problem, system, solution, value, spec)?);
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
