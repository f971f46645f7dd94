//! The modes of a lumped model: the numeric eigen-solution at the values (and at a point,
//! to order symbolic roots by), the exact frequency equation and modes in the parameters and
//! at the values, each mode assembled from both, repeated eigenvalues, and Phi^T M Phi.

use crate::exact::{exact_modal, exact_modes, Depth, ExactModes, Request};
use crate::lumped::{budgets, Cut, ExactModal, Polynomial, SelfChecks, Values};
use crate::{fail, mass_loc, numeric_matrix, scaling, Error, Kind};
use mdof_algebra::budget::{self, Budget};
use mdof_algebra::calculus::try_substitute;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use mdof_input::schema::Problem;
use mdof_model::mechanics::lagrange::Linear;
use mdof_model::modal::eigen::{self, ModalError, ModalSolution};
use mdof_model::Forms;

/// One mode of free vibration, lowest first: its eigenvalue lambda = omega^2 and its
/// shape, exactly where there is a closed form and in numbers where there are values.
#[derive(Clone, Debug)]
pub struct Mode {
    /// lambda = omega^2: in the parameters where a closed form exists, exactly at the
    /// values, and in s^-2 (negative for an unstable mode) where every value is given.
    pub eigenvalue: Forms<RatFunc, f64>,
    /// The mode shape, normalised as the problem asks: in the parameters, exactly at the
    /// values, and in numbers.
    pub shape: Forms<Vec<RatFunc>, Vec<f64>>,
    /// The exact solution of (K - lambda M) X = 0 with its first non-zero component set
    /// to 1, before normalisation (in the parameters, or else at the values).
    pub unit_shape: Option<Vec<RatFunc>>,
    /// A rigid-body mode: lambda = 0 (exactly, where there is a closed form).
    pub rigid: bool,
    /// How many times the eigenvalue is a root (1 for a simple root).
    pub multiplicity: usize,
}

impl Mode {
    /// lambda < 0: the equilibrium is unstable in this mode (it diverges, it does not vibrate).
    pub fn unstable(&self) -> bool {
        let exact_negative = self
            .eigenvalue
            .at_values
            .as_ref()
            .or(self.eigenvalue.symbolic.as_ref())
            .and_then(|e| e.eval_f64(&|_| None))
            .is_some_and(|v| v < 0.0);
        exact_negative || (!self.rigid && self.eigenvalue.numeric.is_some_and(|l| l < 0.0))
    }
    /// The natural frequency in rad/s; None without values or for an unstable mode.
    pub fn omega(&self) -> Option<f64> {
        if self.unstable() {
            return None;
        }
        self.eigenvalue.numeric.map(|l| l.max(0.0).sqrt())
    }
    /// sqrt(-lambda) in 1/s for an unstable mode: the motion grows as e^(rate t).
    pub fn growth_rate(&self) -> Option<f64> {
        self.eigenvalue
            .numeric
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

/// What the modes stage finds: the frequency equation (in the parameters and at the
/// values), the modes, the numeric eigen-solution and what the self-checks need.
pub(crate) struct Found {
    /// Every symbol of M and K has a value.
    pub(crate) numeric: bool,
    /// The symbol of the eigenvalue in the frequency equation.
    pub(crate) lambda: Var,
    /// How far the exact solution went.
    pub(crate) depth: Depth,
    /// det(K - lambda M) in the parameters, at the values, and in numbers.
    pub(crate) frequency_equation: Forms<Polynomial, Vec<f64>>,
    /// The modes, lowest first.
    pub(crate) modes: Vec<Mode>,
    /// The numeric eigen-solution, where every value is given.
    pub(crate) solution: Option<ModalSolution>,
    /// Phi^T M Phi and Phi^T K Phi of the exact shapes.
    pub(crate) exact_modal: Option<ExactModal>,
    /// The largest relative difference between an exact eigenvalue's value and the numeric one.
    exact_vs_numeric: Option<f64>,
    /// Every exact shape verified exactly.
    verified: bool,
    /// Some symbolic shape dropped because it degenerates at the values.
    degenerate: bool,
}

impl Found {
    /// The self-checks of the modes found.
    pub(crate) fn self_checks(&self) -> SelfChecks {
        let solution = self.solution.as_ref();
        SelfChecks {
            orthogonality_mass: solution.map(|s| s.orthogonality_mass),
            orthogonality_stiffness: solution.map(|s| s.orthogonality_stiffness),
            eigen_residual: solution.map(|s| s.eigen_residual),
            exact_vs_numeric: self.exact_vs_numeric,
            exact_modes_verified: self.verified,
            exact_orthogonal: self.exact_modal.as_ref().map(|m| m.orthogonal),
            symbolic_shapes_degenerate: self.degenerate,
        }
    }
}

/// Stage: the modes of a lumped model, numeric and exact, each exact part within its
/// budget (what a budget cuts is pushed to `cuts`).
pub(crate) fn solve(
    problem: &Problem,
    lin: &Linear,
    values: &Values,
    cuts: &mut Vec<Cut>,
) -> Result<Found, Error> {
    let value = |v: Var| values.get(v);
    let numeric = numeric_matrix(&lin.mass, &value).is_some()
        && numeric_matrix(&lin.stiffness, &value).is_some();
    let (solution, point) = numeric_stage(problem, lin, values)?;
    let point_eigs = point.as_ref().map(|s| s.eigenvalues.as_slice());
    let mut request = Request {
        lambda: Var::symbol("lambda"),
        point_eigs,
        normalisation: problem.options.normalise,
        depth: depth(lin),
    };
    let mut symbolic = symbolic_stage(lin, values, &mut request, cuts);
    let degenerate = drop_degenerate(&mut symbolic, solution.as_ref(), values);
    let count = point_eigs.map_or(symbolic.eigenvalues.len(), <[f64]>::len);
    let valued = if numeric {
        let valued = budget::run(Budget::work(budgets::AT_VALUES), || {
            valued_stage(&symbolic, lin, values, count, request)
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
        values,
    );
    let solution = repeated_stage(&mut modes, solution, lin, values);
    let verified = symbolic.verified && valued.as_ref().is_none_or(|v| v.verified);
    let exact_modal = budget::run(Budget::work(budgets::MODAL_MATRICES), || {
        exact_modal(&modes, &lin.mass, &lin.stiffness)
    })
    .unwrap_or_else(|_| {
        cuts.push(Cut::ModalMatrices);
        None
    });
    let polynomial = |expanded: Option<RatFunc>, factored| {
        expanded.map(|expanded| Polynomial { expanded, factored })
    };
    let at_values = valued.and_then(|v| polynomial(v.characteristic, v.factored));
    let frequency_equation = Forms {
        numeric: at_values
            .as_ref()
            .and_then(|p| coefficients(&p.expanded, request.lambda)),
        symbolic: polynomial(symbolic.characteristic, symbolic.factored),
        at_values,
    };
    Ok(Found {
        numeric,
        lambda: request.lambda,
        depth: request.depth,
        frequency_equation,
        modes,
        solution,
        exact_modal,
        exact_vs_numeric,
        verified,
        degenerate,
    })
}

/// The coefficients of a polynomial in `lambda` whose coefficients are numbers, lowest
/// power first, in floating point; None when one is not a number.
fn coefficients(p: &RatFunc, lambda: Var) -> Option<Vec<f64>> {
    let number =
        |c: mdof_algebra::Poly| RatFunc::new(c, mdof_algebra::Poly::one()).eval_f64(&|_| None);
    let den = number(p.den().clone())?;
    p.num()
        .coefficients_in(lambda)
        .into_iter()
        .map(|c| number(c).map(|x| x / den))
        .collect()
}

/// Stage: the exact frequency equation and modes in the parameters, in full within its
/// budget, else the expanded equation only, else neither (each cut recorded).
fn symbolic_stage(
    lin: &Linear,
    values: &Values,
    request: &mut Request,
    cuts: &mut Vec<Cut>,
) -> ExactModes {
    let at_point = |v: Var| values.at_point(v);
    let solve_exact = |request: Request, work: u64| {
        budget::run(Budget::work(work), || {
            exact_modes(&lin.mass, &lin.stiffness, &at_point, request)
        })
    };
    if let Ok(s) = solve_exact(*request, budgets::EXACT_MODES) {
        return s;
    }
    cuts.push(Cut::Factorisation);
    request.depth = Depth::Expanded;
    if let Ok(s) = solve_exact(*request, budgets::EXPANSION) {
        return s;
    }
    cuts.push(Cut::Expansion);
    request.depth = Depth::Numeric;
    exact_modes(&lin.mass, &lin.stiffness, &at_point, *request)
}
/// Stage: the numeric eigen-solution at the values, and one at a point (the values, 1 for
/// a parameter without one) to order symbolic roots by.
fn numeric_stage(
    problem: &Problem,
    lin: &Linear,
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
    lin: &Linear,
    values: &Values,
    count: usize,
    request: Request,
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
/// for larger banded ones in numbers or a few symbols (a chain of 30 masses keeps it, with
/// `m` and `k` as parameters too), none beyond.
fn depth(lin: &Linear) -> Depth {
    let n = lin.mass.rows();
    let mut symbols: Vec<Var> = [&lin.mass, &lin.stiffness]
        .iter()
        .flat_map(|m| m.to_rows_ref())
        .flat_map(|x| x.vars())
        .filter(|v| !v.is_numeric())
        .collect();
    symbols.sort_unstable();
    symbols.dedup();
    // the determinant of a banded pencil is a cheap three-term recurrence (`det_poly`),
    // its size set by the symbols; a dense one is not
    let banded =
        |m: &Matrix| (0..n).all(|i| (0..n).all(|j| i.abs_diff(j) <= 1 || m.get(i, j).is_zero()));
    if n <= crate::exact::EXACT_DOF {
        Depth::Full
    } else if n <= crate::exact::EXPAND_DOF
        && symbols.len() <= crate::exact::EXPAND_SYMBOLS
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
                // the symbolic unit solution where its shape survived, else the one at the values
                unit_shape: symbolic_shape
                    .as_ref()
                    .and(symbolic.units.get(r).cloned().flatten())
                    .or_else(|| valued.and_then(|v| v.units.get(r).cloned().flatten())),
                eigenvalue: Forms {
                    symbolic: exact_eigenvalue,
                    at_values: exact_value,
                    numeric: eigenvalue,
                },
                shape: Forms {
                    symbolic: symbolic_shape,
                    at_values: valued.and_then(|v| v.shapes.get(r).cloned().flatten()),
                    numeric: solution.map(|s| s.modes[r].clone()),
                },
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
    lin: &Linear,
    values: &Values,
) -> Option<ModalSolution> {
    let n = modes.len();
    let key = |m: &Mode| -> Option<f64> {
        m.eigenvalue.numeric.or_else(|| {
            m.eigenvalue
                .symbolic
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
            match (&modes[r].eigenvalue.symbolic, &modes[s].eigenvalue.symbolic) {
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
        let exact = m.shape.at_values.as_ref().or(m.shape.symbolic.as_ref());
        let numbers: Option<Vec<f64>> =
            exact.and_then(|x| x.iter().map(|c| c.eval_f64(&|v| values.get(v))).collect());
        if let Some(v) = numbers {
            solution.modes[r] = v.clone();
            m.shape.numeric = Some(v);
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
