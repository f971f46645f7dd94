#![warn(missing_docs)]
//! The analysis of one problem as a short pipeline of named stages: the linear system, the
//! parameter values, the numeric eigen-solution, the exact frequency equation and modes
//! (in the parameters and at the values), the modes assembled from both, the operating
//! speed, the methods the problem asks for, and the self-checks. A model given by Matrix
//! Market files takes its own numeric stage (`large`) instead.

pub(crate) mod damping;
pub(crate) mod definite;
pub(crate) mod error;
mod exact;
pub mod free;
pub mod large;
mod progress;
mod speed;

pub use damping::{Damping, Stability, StabilityBasis};
pub use definite::Definiteness;
pub(crate) use error::Error;
pub(crate) use error::Kind;
pub use speed::{SpeedCheck, RESONANCE_BAND};

pub use exact::Depth;
use exact::{exact_modal, exact_modes, ExactModes};
use mdof_algebra::budget::{self, Budget};
use mdof_algebra::calculus::try_substitute;
use mdof_algebra::factor::Factorisation;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use mdof_input::schema::{Loc, Normalisation, Problem, System};
use mdof_model::mechanics::system::{linear_system, LinearSystem};
use mdof_model::methods::MethodResults;
use mdof_model::modal::eigen::{self, Dense, ModalError, ModalSolution, Scaling};
use std::collections::HashMap;

/// One mode of free vibration, lowest first: its eigenvalue lambda = omega^2 and its
/// shape, exactly where there is a closed form and in numbers where there are values.
#[derive(Clone, Debug)]
pub struct Mode {
    /// In the parameters, where a closed form exists.
    pub exact_eigenvalue: Option<RatFunc>,
    /// With the parameter values substituted exactly (a number, possibly with pi and surds).
    pub exact_value: Option<RatFunc>,
    /// lambda = omega^2 in s^-2 (negative for an unstable mode); None without values.
    pub eigenvalue: Option<f64>,
    /// The exact mode shape in the parameters, normalised as the problem asks.
    pub exact_shape: Option<Vec<RatFunc>>,
    /// The exact mode shape at the parameter values.
    pub exact_shape_value: Option<Vec<RatFunc>>,
    /// The exact solution of (K - lambda M) X = 0 with its first non-zero component set
    /// to 1, before normalisation (in the parameters, or else at the values).
    pub unit_shape: Option<Vec<RatFunc>>,
    /// The numeric mode shape, normalised as the problem asks; None without values.
    pub shape: Option<Vec<f64>>,
    /// A rigid-body mode: lambda = 0 (exactly, where there is a closed form).
    pub rigid: bool,
    /// How many times the eigenvalue is a root (1 for a simple root).
    pub multiplicity: usize,
}

impl Mode {
    /// lambda < 0: the equilibrium is unstable in this mode (it diverges, it does not vibrate).
    pub fn unstable(&self) -> bool {
        let exact_negative = self
            .exact_value
            .as_ref()
            .or(self.exact_eigenvalue.as_ref())
            .and_then(|e| e.eval_f64(&|_| None))
            .is_some_and(|v| v < 0.0);
        exact_negative || (!self.rigid && self.eigenvalue.is_some_and(|l| l < 0.0))
    }
    /// The natural frequency in rad/s; None without values or for an unstable mode.
    pub fn omega(&self) -> Option<f64> {
        if self.unstable() {
            return None;
        }
        self.eigenvalue.map(|l| l.max(0.0).sqrt())
    }
    /// sqrt(-lambda) in 1/s for an unstable mode: the motion grows as e^(rate t).
    pub fn growth_rate(&self) -> Option<f64> {
        self.eigenvalue
            .filter(|_| self.unstable())
            .map(|l| (-l).sqrt())
    }
    /// The natural frequency in Hz.
    pub fn hz(&self) -> Option<f64> {
        self.omega().map(|w| w / (2.0 * std::f64::consts::PI))
    }
    /// The natural frequency in rev/min.
    pub fn rpm(&self) -> Option<f64> {
        self.hz().map(|f| f * 60.0)
    }
}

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
    fn of(problem: &Problem) -> Values {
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
    fn at_point(&self, v: Var) -> Option<f64> {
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
pub(crate) mod budgets {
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
}

/// Everything known about a problem once analysed: its linear system, the exact and
/// numeric modes, the methods asked for, the damping, the forced and free responses, and
/// the self-checks. What the worked solution and the JSON are written from.
#[derive(Clone, Debug)]
pub struct Analysis {
    /// The problem as read.
    pub problem: Problem,
    /// M, C, K and f, exactly, with how they were derived.
    pub system: LinearSystem,
    /// The symbol of the eigenvalue omega^2 in the frequency equation.
    pub lambda: Var,
    /// The parameter values, exact and numeric.
    pub values: Values,
    /// det(K - lambda M); None when the system is too large for the exact layer.
    pub characteristic: Option<RatFunc>,
    /// Its factors; None when it is too large to factor.
    pub factored: Option<Factorisation>,
    /// How far the exact solution goes.
    pub depth: Depth,
    /// det(K - lambda M) with the parameter values substituted exactly, and its factors.
    pub valued_characteristic: Option<RatFunc>,
    /// The factors of `valued_characteristic`.
    pub valued_factored: Option<Factorisation>,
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
    pub response: Option<mdof_model::response::Response>,
    /// The exact parts left out by their budgets.
    pub cuts: Vec<Cut>,
    /// For a model given by Matrix Market files: the sparse solution (and the fields above
    /// that need exact matrices are empty).
    pub large: Option<Box<large::Large>>,
    /// The free response from the initial conditions of `[initial]`.
    pub free: Option<free::FreeResponse>,
}

impl Analysis {
    /// How the problem asks its mode shapes to be scaled.
    pub fn normalisation(&self) -> Normalisation {
        self.problem.options.normalise
    }
    /// The value of an expression at the parameter values.
    pub fn eval(&self, f: &RatFunc) -> Option<f64> {
        f.eval_f64(&|v| self.values.get(v))
    }
}

/// The eigensolver's scaling for a normalisation of the problem file.
pub(crate) fn scaling(n: Normalisation) -> Scaling {
    match n {
        Normalisation::Max => Scaling::LargestComponent,
        Normalisation::First => Scaling::FirstComponent,
        Normalisation::Mass => Scaling::UnitModalMass,
    }
}

fn numeric_matrix(m: &Matrix, value: &dyn Fn(Var) -> Option<f64>) -> Option<Dense> {
    (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| m.get(i, j).eval_f64(value)).collect())
        .collect()
}

/// Where the damping of the problem is written.
fn damping_loc(problem: &Problem) -> Loc {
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
fn mass_loc(problem: &Problem) -> Loc {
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

fn fail(problem: &Problem, kind: Kind) -> Error {
    Error::new(kind, problem.source.clone())
}

/// Stage: the numeric eigen-solution at the values, and one at a point (the values, 1 for
/// a parameter without one) to order symbolic roots by.
fn numeric_stage(
    problem: &Problem,
    lin: &mdof_model::mechanics::lagrange::Linear,
    values: &Values,
) -> Result<(Option<ModalSolution>, Option<ModalSolution>), Error> {
    let scale = scaling(problem.options.normalise);
    let value = |v: Var| values.get(v);
    let solution = match (
        numeric_matrix(&lin.mass, &value),
        numeric_matrix(&lin.stiffness, &value),
    ) {
        (Some(m), Some(k)) => match eigen::solve(&m, &k, scale) {
            Ok(s) => Some(s),
            Err(ModalError::MassNotPositiveDefinite) => {
                return Err(fail(
                    problem,
                    Kind::MassNotPositiveDefinite {
                        at: mass_loc(problem),
                    },
                ))
            }
            Err(error) => {
                return Err(fail(
                    problem,
                    Kind::Numeric {
                        error,
                        at: mass_loc(problem),
                    },
                ))
            }
        },
        _ => None,
    };
    let point = match &solution {
        Some(s) => Some(s.clone()),
        None => {
            let at = |v: Var| values.at_point(v);
            match (
                numeric_matrix(&lin.mass, &at),
                numeric_matrix(&lin.stiffness, &at),
            ) {
                (Some(m), Some(k)) => eigen::solve(&m, &k, scale).ok(),
                _ => None,
            }
        }
    };
    Ok((solution, point))
}

/// Stage: drop a symbolic mode shape that degenerates at the values (it disagrees with
/// the numeric one there), unless the eigenvalue is repeated.
fn drop_degenerate(
    symbolic: &mut ExactModes,
    solution: Option<&ModalSolution>,
    values: &Values,
) -> bool {
    let Some(sol) = solution else {
        return false;
    };
    let mut degenerate = false;
    for (r, shape) in symbolic.shapes.iter_mut().enumerate() {
        let agrees = shape.as_ref().is_none_or(|x| {
            x.iter().zip(&sol.modes[r]).all(|(c, n)| {
                c.eval_f64(&|v| values.get(v))
                    .is_some_and(|v| v.is_finite() && (v - n).abs() <= 1e-6 * (1.0 + n.abs()))
            })
        });
        let repeated = sol
            .eigenvalues
            .iter()
            .filter(|&&l| (l - sol.eigenvalues[r]).abs() <= 1e-9 * (1.0 + l.abs()))
            .count()
            > 1;
        if !agrees && !repeated {
            *shape = None;
            degenerate = true;
        }
    }
    degenerate
}

/// Stage: the exact solution at the values — by substitution where the symbolic answer is
/// complete, else solved again with the values in M and K.
fn valued_stage(
    symbolic: &ExactModes,
    lin: &mdof_model::mechanics::lagrange::Linear,
    values: &Values,
    count: usize,
    request: exact::Request,
) -> ExactModes {
    let at = |x: &RatFunc| try_substitute(x, &values.exact).unwrap_or_else(|| x.clone());
    // a symbolic form whose denominator vanishes at the values is solved again there
    let defined = |x: &RatFunc| try_substitute(x, &values.exact).is_some();
    let complete = symbolic.eigenvalues.len() == count
        && symbolic
            .eigenvalues
            .iter()
            .all(|e| e.as_ref().is_some_and(defined))
        && symbolic
            .shapes
            .iter()
            .all(|s| s.as_ref().is_some_and(|x| x.iter().all(defined)))
        && symbolic.characteristic.as_ref().is_none_or(defined);
    if complete && request.depth == Depth::Full {
        let characteristic = symbolic.characteristic.as_ref().map(at);
        ExactModes {
            factored: characteristic
                .as_ref()
                .map(|c| mdof_algebra::factor::factor(c, request.lambda)),
            characteristic,
            eigenvalues: symbolic
                .eigenvalues
                .iter()
                .map(|e| e.as_ref().map(at))
                .collect(),
            shapes: symbolic
                .shapes
                .iter()
                .map(|x| x.as_ref().map(|v| v.iter().map(at).collect()))
                .collect(),
            units: Vec::new(),
            verified: true,
        }
    } else {
        let (mv, kv) = (lin.mass.map(at), lin.stiffness.map(at));
        exact_modes(&mv, &kv, &|v| values.at_point(v), request)
    }
}

/// How far the exact solution goes: in full for small systems, the frequency equation only
/// for larger ones with numbers (a chain of 30 masses keeps it), none beyond.
fn depth(lin: &mdof_model::mechanics::lagrange::Linear) -> Depth {
    let n = lin.mass.rows();
    let numbers = |m: &Matrix| {
        m.to_rows_ref()
            .iter()
            .all(|x| x.vars().iter().all(|v| v.is_numeric()))
    };
    // the determinant of a banded pencil is a cheap recurrence; a dense one is not
    let banded =
        |m: &Matrix| (0..n).all(|i| (0..n).all(|j| i.abs_diff(j) <= 1 || m.get(i, j).is_zero()));
    if n <= exact::EXACT_DOF {
        Depth::Full
    } else if n <= exact::EXPAND_DOF
        && numbers(&lin.mass)
        && numbers(&lin.stiffness)
        && banded(&lin.mass)
        && banded(&lin.stiffness)
    {
        Depth::Expanded
    } else {
        Depth::Numeric
    }
}

/// Stage: each mode from the exact and numeric solutions; the largest relative difference
/// between an exact eigenvalue's value and the numeric one.
fn assemble_modes(
    symbolic: &ExactModes,
    valued: Option<&ExactModes>,
    solution: Option<&ModalSolution>,
    point_eigs: Option<&[f64]>,
    count: usize,
    values: &Values,
) -> (Vec<Mode>, Option<f64>) {
    let mut worst: Option<f64> = None;
    let scale = point_eigs
        .map(|e| e.iter().fold(0.0f64, |m, x| m.max(x.abs())))
        .unwrap_or(1.0)
        .max(f64::MIN_POSITIVE);
    let modes = (0..count)
        .map(|r| {
            let exact_eigenvalue = symbolic.eigenvalues.get(r).cloned().flatten();
            let exact_value = valued.and_then(|v| v.eigenvalues.get(r).cloned().flatten());
            let eigenvalue = solution.map(|s| {
                let from_exact = exact_eigenvalue
                    .as_ref()
                    .or(exact_value.as_ref())
                    .and_then(|e| e.eval_f64(&|v| values.get(v)));
                match from_exact {
                    Some(v) => {
                        let rel = (v - s.eigenvalues[r]).abs() / scale;
                        worst = Some(worst.unwrap_or(0.0).max(rel));
                        v
                    }
                    None => s.eigenvalues[r],
                }
            });
            let rigid = match (&exact_eigenvalue, point_eigs) {
                (Some(e), _) => e.is_zero(),
                (None, Some(e)) => e[r] == 0.0,
                _ => false,
            };
            let symbolic_shape = symbolic.shapes.get(r).cloned().flatten();
            Mode {
                exact_eigenvalue,
                exact_value,
                eigenvalue,
                // the symbolic unit solution where its shape survived, else the one at the values
                unit_shape: symbolic_shape
                    .as_ref()
                    .and(symbolic.units.get(r).cloned().flatten())
                    .or_else(|| valued.and_then(|v| v.units.get(r).cloned().flatten())),
                exact_shape: symbolic_shape,
                exact_shape_value: valued.and_then(|v| v.shapes.get(r).cloned().flatten()),
                shape: solution.map(|s| s.modes[r].clone()),
                rigid,
                multiplicity: 1,
            }
        })
        .collect();
    (modes, worst)
}

/// Stage: the multiplicity of each eigenvalue, and for a repeated one the numeric modes
/// made the same vectors as the exact basis (any basis of the eigenspace is one; the key
/// shows one), with the checks redone.
fn repeated_stage(
    modes: &mut [Mode],
    solution: Option<ModalSolution>,
    lin: &mdof_model::mechanics::lagrange::Linear,
    values: &Values,
) -> Option<ModalSolution> {
    let n = modes.len();
    let key = |m: &Mode| -> Option<f64> {
        m.eigenvalue.or_else(|| {
            m.exact_eigenvalue
                .as_ref()
                .and_then(|e| e.eval_f64(&|v| values.at_point(v)))
        })
    };
    let scale = modes
        .iter()
        .filter_map(key)
        .fold(0.0f64, |a, x| a.max(x.abs()))
        .max(f64::MIN_POSITIVE);
    for r in 0..n {
        let same = |s: usize| -> bool {
            match (&modes[r].exact_eigenvalue, &modes[s].exact_eigenvalue) {
                (Some(a), Some(b)) => a == b,
                _ => match (key(&modes[r]), key(&modes[s])) {
                    (Some(a), Some(b)) => (a - b).abs() <= 1e-9 * scale,
                    _ => false,
                },
            }
        };
        modes[r].multiplicity = (0..n).filter(|&s| same(s)).count();
    }
    let mut solution = solution?;
    let mut changed = false;
    for (r, m) in modes.iter_mut().enumerate() {
        if m.multiplicity < 2 {
            continue;
        }
        let exact = m.exact_shape_value.as_ref().or(m.exact_shape.as_ref());
        let numbers: Option<Vec<f64>> =
            exact.and_then(|x| x.iter().map(|c| c.eval_f64(&|v| values.get(v))).collect());
        if let Some(v) = numbers {
            solution.modes[r] = v.clone();
            m.shape = Some(v);
            changed = true;
        }
    }
    if changed {
        let value = |v: Var| values.get(v);
        if let (Some(mm), Some(kk)) = (
            numeric_matrix(&lin.mass, &value),
            numeric_matrix(&lin.stiffness, &value),
        ) {
            solution = eigen::checks(&mm, &kk, solution.eigenvalues, solution.modes);
        }
    }
    Some(solution)
}

/// a <= b for every positive value of the parameters: b - a has a numerator and a
/// denominator whose terms are all of one sign, square roots counted positive.
fn provably_ordered(a: &RatFunc, b: &RatFunc) -> bool {
    let d = b.sub(a);
    if d.is_zero() {
        return true;
    }
    // the terms grouped by their monomial in the parameters: each group's coefficient is a
    // number (with surds and pi), whose sign is read off its value
    let sign = |p: &mdof_algebra::Poly| -> Option<bool> {
        let mut groups: Vec<(Vec<(Var, u32)>, f64)> = Vec::new();
        for (m, c) in p.terms() {
            let mut number = c.to_f64()?;
            let mut symbols = Vec::new();
            for &(v, e) in m.pairs() {
                if v.is_numeric() {
                    let x = RatFunc::var(v).eval_f64(&|_| None)?;
                    number *= x.powi(i32::try_from(e).ok()?);
                } else if v
                    .as_kernel()
                    .is_some_and(|k| k.func != mdof_algebra::var::Func::Sqrt)
                {
                    return None;
                } else {
                    symbols.push((v, e));
                }
            }
            match groups.iter_mut().find(|g| g.0 == symbols) {
                Some(g) => g.1 += number,
                None => groups.push((symbols, number)),
            }
        }
        let scale = groups.iter().fold(0.0f64, |s, g| s.max(g.1.abs()));
        let significant: Vec<f64> = groups
            .iter()
            .map(|g| g.1)
            .filter(|x| x.abs() > 1e-12 * scale)
            .collect();
        if significant.iter().all(|x| *x > 0.0) {
            Some(true)
        } else if significant.iter().all(|x| *x < 0.0) {
            Some(false)
        } else {
            None
        }
    };
    let num = sign_with_surds(d.num(), &sign, 3);
    matches!((num, sign(d.den())), (Some(x), Some(y)) if x == y)
}

/// The sign of p + q sqrt(D) for every positive value of the parameters, from the signs of
/// p and q and, where they differ, of p^2 - q^2 D; `sign` decides a polynomial free of
/// parametric surds.
fn sign_with_surds(
    p: &mdof_algebra::Poly,
    sign: &dyn Fn(&mdof_algebra::Poly) -> Option<bool>,
    depth: u32,
) -> Option<bool> {
    let surd = p.vars().into_iter().find(|v| {
        v.as_kernel().is_some_and(|k| {
            k.func == mdof_algebra::var::Func::Sqrt && !v.is_numeric() && k.arg.den().is_one()
        })
    });
    let Some(v) = surd.filter(|_| depth > 0) else {
        return sign(p);
    };
    let radicand = v.as_kernel()?.arg.num().clone();
    let c = p.coefficients_in(v);
    let (p0, p1) = match c.as_slice() {
        [p0] => return sign_with_surds(p0, sign, depth),
        [p0, p1] => (p0, p1),
        _ => return None,
    };
    let s1 = sign_with_surds(p1, sign, depth - 1)?;
    if p0.is_zero() {
        return Some(s1);
    }
    let s0 = sign_with_surds(p0, sign, depth - 1)?;
    if s0 == s1 {
        return Some(s0);
    }
    // p0 and p1 sqrt(D) of opposite signs: the larger in size wins
    let t = p0.mul(p0).sub(&p1.mul(p1).mul(&radicand));
    let st = sign_with_surds(&t, sign, depth - 1)?;
    Some(if s0 { st } else { !st })
}

/// The analysis of a problem: numeric only for a model given by files; else exact and
/// numeric, its exact work under the `budgets`: a part over its budget is left out (listed
/// in [`Analysis::cuts`]), and only work that cannot be left out (the derivation of M, C and
/// K) over budget is an error.
pub fn analyse(problem: Problem) -> Result<Analysis, Error> {
    if let System::MatrixFiles(_) = problem.system {
        return large::analyse(problem);
    }
    let total = Budget::work(budgets::TOTAL)
        .within(std::time::Duration::from_secs(budgets::DEADLINE_SECONDS));
    let at = mass_loc(&problem);
    let source = problem.source.clone();
    budget::run(total, move || analyse_within(problem)).unwrap_or_else(|_| {
        Err(Error::new(
            Kind::TooLarge {
                what: "the exact work of this analysis",
                at,
            },
            source,
        ))
    })
}

fn analyse_within(problem: Problem) -> Result<Analysis, Error> {
    let system = match budget::run(Budget::work(budgets::DERIVATION), || {
        linear_system(&problem)
    }) {
        Ok(s) => s.map_err(|e| fail(&problem, Kind::Mechanics(e)))?,
        Err(_) => {
            return Err(fail(
                &problem,
                Kind::TooLarge {
                    what: "deriving the equations of motion exactly",
                    at: mass_loc(&problem),
                },
            ))
        }
    };
    let mut cuts = Vec::new();
    let lin = &system.linear;
    if lin.mass.det().is_zero() {
        return Err(fail(
            &problem,
            Kind::SingularMass {
                at: mass_loc(&problem),
            },
        ));
    }
    let values = Values::of(&problem);
    let value = |v: Var| values.get(v);
    let numeric = numeric_matrix(&lin.mass, &value).is_some()
        && numeric_matrix(&lin.stiffness, &value).is_some();
    let (solution, point) = numeric_stage(&problem, lin, &values)?;
    let point_eigs = point.as_ref().map(|s| s.eigenvalues.as_slice());
    let lambda = Var::symbol("lambda");
    let mut request = exact::Request {
        lambda,
        point_eigs,
        normalisation: problem.options.normalise,
        depth: depth(lin),
    };
    let at_point = |v: Var| values.at_point(v);
    let solve_exact = |request: exact::Request, work: u64| {
        budget::run(Budget::work(work), || {
            exact_modes(&lin.mass, &lin.stiffness, &at_point, request)
        })
    };
    let mut symbolic = match solve_exact(request, budgets::EXACT_MODES) {
        Ok(s) => s,
        Err(_) => {
            cuts.push(Cut::Factorisation);
            request.depth = Depth::Expanded;
            match solve_exact(request, budgets::EXPANSION) {
                Ok(s) => s,
                Err(_) => {
                    cuts.push(Cut::Expansion);
                    request.depth = Depth::Numeric;
                    exact_modes(&lin.mass, &lin.stiffness, &at_point, request)
                }
            }
        }
    };
    let degenerate = drop_degenerate(&mut symbolic, solution.as_ref(), &values);
    let count = point_eigs.map_or(symbolic.eigenvalues.len(), <[f64]>::len);
    let valued = if numeric {
        let valued = budget::run(Budget::work(budgets::AT_VALUES), || {
            valued_stage(&symbolic, lin, &values, count, request)
        });
        if valued.is_err() {
            cuts.push(Cut::AtValues);
        }
        valued.ok()
    } else {
        None
    };
    let (mut modes, exact_vs_numeric) = assemble_modes(
        &symbolic,
        valued.as_ref(),
        solution.as_ref(),
        point_eigs,
        count,
        &values,
    );
    let solution = repeated_stage(&mut modes, solution, lin, &values);
    let verified = symbolic.verified && valued.as_ref().is_none_or(|v| v.verified);
    let exact_modal = budget::run(Budget::work(budgets::MODAL_MATRICES), || {
        exact_modal(&modes, &lin.mass, &lin.stiffness)
    })
    .unwrap_or_else(|_| {
        cuts.push(Cut::ModalMatrices);
        None
    });
    let damping = damping::analyse(lin, &values, &modes, solution.as_ref()).map_err(|error| {
        fail(
            &problem,
            Kind::Numeric {
                error,
                at: damping_loc(&problem),
            },
        )
    })?;
    if damping.as_ref().is_some_and(|d| d.negative)
        && problem.options.allow_negative_damping.is_none()
    {
        return Err(fail(
            &problem,
            Kind::NegativeDamping {
                at: damping_loc(&problem),
            },
        ));
    }
    let stability = damping::stability(lin, &modes, damping.as_ref());
    let unproven_order = if solution.is_some() {
        Vec::new()
    } else {
        (1..modes.len())
            .filter(
                |&r| match (&modes[r - 1].exact_eigenvalue, &modes[r].exact_eigenvalue) {
                    (Some(a), Some(b)) => !provably_ordered(a, b),
                    _ => true,
                },
            )
            .map(|r| (r, r + 1))
            .collect()
    };
    let speed = speed::check(&problem, &modes, &values);
    let methods = match budget::run(Budget::work(budgets::METHODS), || {
        mdof_model::methods::run(&problem, &system, solution.as_ref(), &value)
    }) {
        Ok(m) => m.map_err(|e| fail(&problem, Kind::Methods(e)))?,
        Err(_) => {
            cuts.push(Cut::Methods);
            MethodResults::default()
        }
    };
    let response = response_stage(
        &problem,
        &system,
        &values,
        &modes,
        solution.as_ref(),
        damping.as_ref(),
    )?;
    let free = problem.initial.as_ref().map(|spec| {
        free::analyse(
            spec,
            &system,
            &values,
            &modes,
            solution.as_ref(),
            damping.as_ref(),
        )
    });
    let checks = SelfChecks {
        orthogonality_mass: solution.as_ref().map(|s| s.orthogonality_mass),
        orthogonality_stiffness: solution.as_ref().map(|s| s.orthogonality_stiffness),
        eigen_residual: solution.as_ref().map(|s| s.eigen_residual),
        exact_vs_numeric,
        exact_modes_verified: verified,
        exact_orthogonal: exact_modal.as_ref().map(|m| m.orthogonal),
        symbolic_shapes_degenerate: degenerate,
    };
    let factored = symbolic.factored.take();
    let (valued_characteristic, valued_factored) = match valued {
        Some(v) => (v.characteristic, v.factored),
        None => (None, None),
    };
    Ok(Analysis {
        problem,
        system,
        lambda,
        values,
        characteristic: symbolic.characteristic,
        factored,
        depth: request.depth,
        valued_characteristic,
        valued_factored,
        exact_modal,
        numeric,
        modes,
        solution,
        checks,
        speed,
        methods,
        damping,
        stability,
        unproven_order,
        response,
        cuts,
        large: None,
        free,
    })
}

/// Stage: the forced response, for a `[response]` section or harmonic forces.
fn response_stage(
    problem: &Problem,
    system: &LinearSystem,
    values: &Values,
    modes: &[Mode],
    solution: Option<&ModalSolution>,
    damping: Option<&Damping>,
) -> Result<Option<mdof_model::response::Response>, Error> {
    use mdof_model::response::{self, Request};
    let lin = &system.linear;
    let request = match &problem.response {
        Some(spec) => Request::from_spec(spec),
        None => {
            let names: Vec<String> = problem.coordinates.iter().map(|c| c.name.clone()).collect();
            let locs: Vec<Loc> = problem
                .forces()
                .iter()
                .zip(&problem.coordinates)
                .map(|(f, c)| f.as_ref().map_or_else(|| c.loc.clone(), |f| f.loc.clone()))
                .collect();
            if locs.len() != names.len() {
                return Ok(None);
            }
            match Request::from_forces(&lin.forces, &names, &locs) {
                Some(r) => r,
                None => return Ok(None),
            }
        }
    };
    let at = request
        .inputs
        .first()
        .map_or_else(|| mass_loc(problem), |i| i.loc.clone());
    let value = |v: Var| values.get(v);
    let all = |f: fn(&Mode) -> Option<&Vec<RatFunc>>| -> Option<Vec<Vec<RatFunc>>> {
        modes
            .iter()
            .map(|m| f(m).cloned())
            .collect::<Option<Vec<_>>>()
            .filter(|s| !s.is_empty())
    };
    let setup = response::Setup {
        linear: lin,
        exact_values: &values.exact,
        value: &value,
        solution,
        shapes: all(|m| m.exact_shape.as_ref()),
        shapes_at_values: all(|m| m.exact_shape_value.as_ref()),
        proportional: damping.and_then(|d| d.proportional),
    };
    response::solve(&setup, request)
        .map(Some)
        .map_err(|error| fail(problem, Kind::Numeric { error, at }))
}
