//! The pipeline of a lumped model, its matrices exact: the linear system, the parameter
//! values, the modes, damping and stability, the order of the modes, the operating speed,
//! the methods, the forced and free responses, and the self-checks; each exact stage under
//! its budget, `Cut` what a budget left out.

use crate::damping::{self, Damping, Stability};
use crate::error::{Error, Kind};
use crate::exact::Depth;
use crate::free::{self, FreeResponse};
use crate::modes::{self, Mode};
use crate::speed::{self, SpeedCheck};
use crate::{damping_loc, fail, forced, mass_loc, order};
use mdof_algebra::budget::{self, Budget};
use mdof_algebra::factor::Factorisation;
use mdof_algebra::{RatFunc, Var};
use mdof_input::schema::{Normalisation, Problem};
use mdof_model::mechanics::system::{linear_system, LinearSystem};
use mdof_model::methods::MethodResults;
use mdof_model::modal::eigen::ModalSolution;
use mdof_model::response::Response;
use mdof_model::Forms;
use std::collections::HashMap;

/// The self-checks of the numeric and exact modes; the numeric ones None without values.
#[derive(Clone, Debug, Default)]
pub struct SelfChecks {
    /// max |Phi^T M Phi - diag|, relative to the largest modal mass.
    pub orthogonality_mass: Option<f64>,
    /// max |Phi^T K Phi - diag|, relative to the largest modal stiffness.
    pub orthogonality_stiffness: Option<f64>,
    /// max over modes of |K u - lambda M u| / (|K| |u|).
    pub eigen_residual: Option<f64>,
    /// Largest relative difference between an exact eigenvalue's value and the numeric one.
    pub exact_vs_numeric: Option<f64>,
    /// Every exact mode shape satisfies (K - lambda M) X = 0 exactly.
    pub exact_modes_verified: bool,
    /// Phi^T M Phi and Phi^T K Phi of the exact shapes are exactly diagonal.
    pub exact_orthogonal: Option<bool>,
    /// Some symbolic mode shape was dropped because it degenerates at the given values.
    pub symbolic_shapes_degenerate: bool,
}

/// Phi^T M Phi and Phi^T K Phi from the exact mode shapes.
#[derive(Clone, Debug)]
pub struct ExactModal {
    /// The diagonal of Phi^T M Phi: the modal masses.
    pub modal_mass: Vec<RatFunc>,
    /// The diagonal of Phi^T K Phi: the modal stiffnesses.
    pub modal_stiffness: Vec<RatFunc>,
    /// Both products are exactly diagonal.
    pub orthogonal: bool,
}

/// The parameter values: exact (through the chains of definitions) and in floating point.
#[derive(Clone, Debug, Default)]
pub struct Values {
    /// Each parameter with a value: its exact SI value, definitions in terms of other
    /// parameters followed through.
    pub exact: HashMap<Var, RatFunc>,
    /// The same in floating point, for those that evaluate to a number.
    pub numeric: HashMap<Var, f64>,
}

impl Values {
    pub(crate) fn of(problem: &Problem) -> Values {
        let exact = problem.exact_values();
        let numeric = exact
            .iter()
            .filter_map(|(v, x)| x.eval_f64(&|_| None).map(|f| (*v, f)))
            .collect();
        Values { exact, numeric }
    }

    /// The numeric value of a parameter, None without one.
    pub fn get(&self, v: Var) -> Option<f64> {
        self.numeric.get(&v).copied()
    }

    /// A point to order symbolic roots at: the values, or 1 for a parameter without one.
    pub(crate) fn at_point(&self, v: Var) -> Option<f64> {
        Some(self.get(v).unwrap_or(1.0))
    }
}

/// An exact part of the solution left out because its work exceeded its budget: the
/// numeric results stand in for it, and the solution says so (note `budget_exceeded`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Cut {
    /// The frequency equation is expanded but not factored; no closed-form roots or modes.
    Factorisation,
    /// The frequency equation is not expanded either.
    Expansion,
    /// The exact solution with the values substituted.
    AtValues,
    /// Phi^T M Phi and Phi^T K Phi from the exact modes.
    ModalMatrices,
    /// The exact working of matrix iteration and the approximate methods.
    Methods,
}

/// The budgets of the exact stages, in work units of `mdof_algebra::budget` (about a term
/// product each: a million is about a second of polynomial arithmetic). Fixed counts, so that the same input
/// is cut at the same place on any machine; the deadline of the whole analysis is a
/// backstop only.
pub mod budgets {
    /// Lagrange's equation and the linearisation (or the beam's influence coefficients).
    pub(crate) const DERIVATION: u64 = 3_000_000;
    /// The frequency equation, its factors, closed-form roots and exact modes.
    pub(crate) const EXACT_MODES: u64 = 1_500_000;
    /// The frequency equation alone, when the full exact solution is over budget.
    pub(crate) const EXPANSION: u64 = 1_000_000;
    /// The exact solution at the values.
    pub(crate) const AT_VALUES: u64 = 1_000_000;
    /// Phi^T M Phi and Phi^T K Phi.
    pub(crate) const MODAL_MATRICES: u64 = 1_000_000;
    /// Matrix iteration, Dunkerley, Rayleigh and whirling.
    pub(crate) const METHODS: u64 = 2_000_000;
    /// The whole analysis (the report is not in it).
    pub(crate) const TOTAL: u64 = 10_000_000;
    /// The backstop deadline of the whole analysis, in seconds.
    pub(crate) const DEADLINE_SECONDS: u64 = 20;
    /// The memory the whole analysis may hold unless the program allows more
    /// ([`set_memory_bytes`]): 2 GiB, under the address space of a
    /// command (3 GiB) with room for the program, the problem and the report.
    pub const MEMORY_BYTES: u64 = 2 << 30;

    static MEMORY: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(MEMORY_BYTES);

    /// The memory an analysis may hold now.
    pub fn memory_bytes() -> u64 {
        MEMORY.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Allow every analysis of this process to hold `bytes` (a command asked for more, to
    /// solve a large model from Matrix Market files).
    pub fn set_memory_bytes(bytes: u64) {
        MEMORY.store(bytes, std::sync::atomic::Ordering::Relaxed);
    }
}

/// A polynomial in lambda, expanded, and its factors where it was factored.
#[derive(Clone, Debug, PartialEq)]
pub struct Polynomial {
    /// Expanded.
    pub expanded: RatFunc,
    /// Its factors over the rationals; None when its factorisation was cut by its budget.
    pub factored: Option<Factorisation>,
}

/// Everything known about a lumped model (its matrices exact) once analysed: its linear
/// system, the exact and numeric modes, the methods asked for, the damping, the forced and free responses, and
/// the self-checks. What the worked solution and the JSON are written from.
#[derive(Clone, Debug)]
pub struct Lumped {
    /// The problem as read.
    pub problem: Problem,
    /// M, C, K and f, exactly, with how they were derived.
    pub system: LinearSystem,
    /// The symbol of the eigenvalue omega^2 in the frequency equation.
    pub lambda: Var,
    /// The parameter values, exact and numeric.
    pub values: Values,
    /// The frequency equation det(K - lambda M) = 0: in the parameters (None when the
    /// system is too large for the exact layer), exactly at the values, and its coefficients
    /// in numbers.
    pub frequency_equation: Forms<Polynomial, Vec<f64>>,
    /// How far the exact solution goes.
    pub depth: Depth,
    /// Phi^T M Phi and Phi^T K Phi of the exact mode shapes, where every mode has one.
    pub exact_modal: Option<ExactModal>,
    /// Every symbol of M and K has a value.
    pub numeric: bool,
    /// The modes, lowest eigenvalue first.
    pub modes: Vec<Mode>,
    /// The numeric eigen-solution, where every value is given.
    pub solution: Option<ModalSolution>,
    /// The self-checks of the modes.
    pub checks: SelfChecks,
    /// The natural frequencies against the operating speed, where one is given.
    pub speed: Option<SpeedCheck>,
    /// Matrix iteration and the approximate methods, where the problem asks for them.
    pub methods: MethodResults,
    /// Damped free vibration, when C is not zero.
    pub damping: Option<Damping>,
    /// Without values the modes are ordered at parameter values of 1: pairs of neighbouring
    /// modes (1-based) whose order is not proven for every positive value.
    pub unproven_order: Vec<(usize, usize)>,
    /// Whether the equilibrium is stable, and on what grounds.
    pub stability: Stability,
    /// The forced response: asked for by `[response]`, or of harmonic forces in `[forces]`.
    pub response: Option<Response>,
    /// The exact parts left out by their budgets.
    pub cuts: Vec<Cut>,
    /// The free response from the initial conditions of `[initial]`.
    pub free: Option<FreeResponse>,
}

impl Lumped {
    /// How the problem asks its mode shapes to be scaled.
    pub fn normalisation(&self) -> Normalisation {
        self.problem.options.normalise
    }
    /// The value of an expression at the parameter values.
    pub fn eval(&self, f: &RatFunc) -> Option<f64> {
        f.eval_f64(&|v| self.values.get(v))
    }
}

/// The analysis of a lumped model, its exact work within the budget the caller set.
pub(crate) fn analyse(problem: Problem) -> Result<Lumped, Error> {
    let system = derive(&problem)?;
    let mut cuts = Vec::new();
    let lin = &system.linear;
    let values = Values::of(&problem);
    let found = modes::solve(&problem, lin, &values, &mut cuts)?;
    let damping = damping_stage(&problem, &system, &values, &found)?;
    let stability = damping::stability(lin, &found.modes, damping.as_ref());
    let unproven_order = order::unproven(
        &found.modes,
        found.solution.is_some(),
        found.frequency_equation.symbolic.as_ref(),
        found.lambda,
        (&lin.mass, &lin.stiffness),
    );
    let speed = speed::check(&problem, &found.modes, &values);
    let methods = methods_stage(&problem, &system, &found, &values, &mut cuts)?;
    let response = forced::response_stage(
        &problem,
        &system,
        &values,
        &found.modes,
        found.solution.as_ref(),
        damping.as_ref(),
    )?;
    let free = problem.initial.as_ref().map(|spec| {
        free::analyse(
            spec,
            &system,
            &values,
            &found.modes,
            found.solution.as_ref(),
            damping.as_ref(),
        )
    });
    let checks = found.self_checks();
    Ok(Lumped {
        problem,
        system,
        lambda: found.lambda,
        values,
        frequency_equation: found.frequency_equation,
        depth: found.depth,
        exact_modal: found.exact_modal,
        numeric: found.numeric,
        modes: found.modes,
        solution: found.solution,
        checks,
        speed,
        methods,
        damping,
        stability,
        unproven_order,
        response,
        cuts,
        free,
    })
}

/// Stage: M, C, K and f derived exactly (Lagrange's equation, a beam's influence
/// coefficients, given matrices, an element network), within its budget; M must be
/// invertible.
fn derive(problem: &Problem) -> Result<LinearSystem, Error> {
    let system = match budget::run(Budget::work(budgets::DERIVATION), || linear_system(problem)) {
        Ok(s) => s.map_err(|e| fail(problem, Kind::Mechanics(e)))?,
        Err(e) => {
            return Err(fail(
                problem,
                Kind::TooLarge {
                    what: "deriving the equations of motion exactly",
                    at: mass_loc(problem),
                    limit: e.limit,
                },
            ))
        }
    };
    if system.linear.mass.det().is_zero() {
        return Err(fail(
            problem,
            Kind::SingularMass {
                at: mass_loc(problem),
            },
        ));
    }
    defined_at_values(problem, &system)?;
    if let Some(s) = &problem.options.operating_speed {
        let values = Values::of(problem);
        if s.rad_per_s.eval_f64(&|v| values.get(v)).is_none() {
            return Err(fail(
                problem,
                Kind::SpeedWithoutValue {
                    text: s.text.clone(),
                    at: s.loc.clone(),
                },
            ));
        }
    }
    Ok(system)
}

/// Every entry of M, C, K, f and the flexibility is defined at the parameter values: a
/// value that makes a denominator zero (EI = 0 under L^3/(48*EI)) is refused at its key.
fn defined_at_values(problem: &Problem, system: &LinearSystem) -> Result<(), Error> {
    let values = problem.exact_values();
    if values.is_empty() {
        return Ok(());
    }
    let lin = &system.linear;
    let matrices = [
        ("M", Some(&lin.mass)),
        ("C", Some(&lin.damping)),
        ("K", Some(&lin.stiffness)),
        ("a", system.flexibility.as_ref()),
    ];
    let entries = matrices
        .into_iter()
        .filter_map(|(n, m)| m.map(|m| (n, m)))
        .flat_map(|(n, m)| {
            (0..m.rows()).flat_map(move |i| {
                (0..m.cols()).map(move |j| (format!("{n}_{}{}", i + 1, j + 1), m.get(i, j)))
            })
        });
    let forces = lin
        .forces
        .iter()
        .enumerate()
        .map(|(i, f)| (format!("f_{}", i + 1), f));
    for (name, entry) in entries.chain(forces) {
        if entry.den().is_one() || mdof_algebra::calculus::try_substitute(entry, &values).is_some()
        {
            continue;
        }
        let culprit = problem.parameters.iter().find(|p| {
            entry.den().contains_var(p.var) && values.get(&p.var).is_some_and(|v| v.is_zero())
        });
        let (pname, value, at) = match culprit {
            Some(p) => (
                p.name.clone(),
                "0".to_string(),
                p.value
                    .as_ref()
                    .map_or_else(|| mass_loc(problem), |v| v.loc.clone()),
            ),
            None => (
                "the parameters".into(),
                "as given".into(),
                mass_loc(problem),
            ),
        };
        return Err(fail(
            problem,
            Kind::DegenerateValue {
                name: pname,
                value,
                entry: match mdof_algebra::print::text(entry) {
                    t if t.len() <= 120 => format!("{name} = {t}"),
                    _ => name,
                },
                at,
            },
        ));
    }
    Ok(())
}

/// Stage: damped free vibration, when C is not zero; negative damping refused unless the
/// problem allows it.
fn damping_stage(
    problem: &Problem,
    system: &LinearSystem,
    values: &Values,
    found: &modes::Found,
) -> Result<Option<Damping>, Error> {
    let damping = damping::analyse(
        &system.linear,
        values,
        &found.modes,
        found.solution.as_ref(),
    )
    .map_err(|error| {
        fail(
            problem,
            Kind::Numeric {
                error,
                at: damping_loc(problem),
            },
        )
    })?;
    if damping.as_ref().is_some_and(|d| d.negative)
        && problem.options.allow_negative_damping.is_none()
    {
        return Err(fail(
            problem,
            Kind::NegativeDamping {
                at: damping_loc(problem),
            },
        ));
    }
    Ok(damping)
}

/// Stage: matrix iteration and the approximate methods the problem asks for, within their
/// budget (left out, `Cut::Methods`, past it).
fn methods_stage(
    problem: &Problem,
    system: &LinearSystem,
    found: &modes::Found,
    values: &Values,
    cuts: &mut Vec<Cut>,
) -> Result<MethodResults, Error> {
    let value = |v: Var| values.get(v);
    match budget::run(Budget::work(budgets::METHODS), || {
        mdof_model::methods::run(problem, system, found.solution.as_ref(), &value)
    }) {
        Ok(m) => m.map_err(|e| fail(problem, Kind::Methods(e))),
        Err(_) => {
            cuts.push(Cut::Methods);
            Ok(MethodResults::default())
        }
    }
}
