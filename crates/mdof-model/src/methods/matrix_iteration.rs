//! Matrix iteration as a problem asks for it, in stages: the matrices it works on (in the
//! parameters, or at the values when that keeps them small), the operator (D, D^-1 or the
//! shifted form) and the start, the checks that the start can converge, then one run per
//! mode, each sweeping out the modes found before it and compared with the determinant
//! method. The arithmetic of a run is `iteration`'s.

use super::error::Error;
use super::iteration::{self, ExactStep, NumericStep, Operator, Orthogonality, Stall};
use super::{IterationResult, IterationRun, ITERATION_CAP};
use crate::mechanics::lagrange::Linear;
use crate::mechanics::system::LinearSystem;
use crate::modal::eigen::{Dense, ModalSolution};
use mdof_algebra::calculus::{substitute, try_substitute};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use mdof_input::schema::{IterationSpec, Problem};
use std::borrow::Cow;
use std::collections::HashMap;

/// A matrix in numbers, None when an entry has no numeric value.
fn numeric(m: &Matrix, value: &dyn Fn(Var) -> Option<f64>) -> Option<Dense> {
    (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| m.get(i, j).eval_f64(value)).collect())
        .collect()
}

/// Matrix iteration as the problem asks: the operator (D, D^-1 or the shifted form),
/// every iterate, the sweeping of the modes found and of the rigid-body modes, and the
/// comparison with the determinant method.
pub(super) fn iterate(
    problem: &Problem,
    system: &LinearSystem,
    solution: Option<&ModalSolution>,
    value: &dyn Fn(Var) -> Option<f64>,
    spec: &IterationSpec,
) -> Result<IterationResult, Error> {
    let n = system.linear.mass.rows();
    let singular = system.linear.stiffness.det().is_zero();
    let values = problem.exact_values();
    let working = working_matrices(system, &values);
    let lin = &*working.linear;
    // a free system's rigid-body modes (the null space of K), M-orthogonal, swept out first
    let rigid: Vec<Vec<RatFunc>> = if singular && !spec.highest {
        lin.mass.orthogonalise(lin.stiffness.null_space())
    } else {
        Vec::new()
    };
    let formed = form_operator(&working, spec, singular, &values)?;
    let start = default_start(spec, n, !rigid.is_empty());
    let numbers = Numbers::of(&formed, &lin.mass, value, spec)?;
    let target = Target {
        operator: &formed.operator,
        rigid: rigid.len(),
        n,
    };
    check_start(&start, &target, solution, &numbers, spec)?;
    let runner = Runner {
        spec,
        target,
        dynamic: &formed.dynamic,
        mass: &lin.mass,
        numbers: &numbers,
        solution,
    };
    let mut swept = Swept::rigid(&rigid, value);
    let mut runs: Vec<IterationRun> = Vec::new();
    // the elastic modes only: a free system's rigid-body modes are not iterated for
    for r in 0..spec.modes.min(n - rigid.len()) {
        runs.push(runner.run(r, &start, &mut swept)?);
    }
    Ok(IterationResult {
        rigid,
        operator: formed.operator,
        formed_as: formed.formed_as,
        singular_stiffness: singular,
        dynamic: formed.dynamic,
        at_values: working.at_values,
        start,
        fixed: spec.iterations,
        tolerance: spec.tolerance,
        runs,
    })
}

/// The matrices the iteration works on.
struct Working<'a> {
    /// M, C, K and f: as derived, or at the values.
    linear: Cow<'a, Linear>,
    /// The flexibility matrix, where the problem has one (at the values with the rest).
    flexibility: Option<Matrix>,
    /// The values are substituted.
    at_values: bool,
}

/// Iterate in the parameters when M and K are common factors times numbers (as in an
/// exam: D = (I/k) [...]), else with the values substituted from the start, whose
/// matrices and iterates stay small.
fn working_matrices<'a>(system: &'a LinearSystem, values: &HashMap<Var, RatFunc>) -> Working<'a> {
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
    let lin = &system.linear;
    if !(valued(&lin.mass)
        && valued(&lin.stiffness)
        && !(compact(&lin.mass) && compact(&lin.stiffness)))
    {
        return Working {
            linear: Cow::Borrowed(lin),
            flexibility: system.flexibility.clone(),
            at_values: false,
        };
    }
    let at = |m: &Matrix| m.map(|x| substitute(x, values));
    Working {
        flexibility: system.flexibility.as_ref().map(at),
        linear: Cow::Owned(Linear {
            mass: at(&lin.mass),
            damping: at(&lin.damping),
            stiffness: at(&lin.stiffness),
            forces: lin.forces.clone(),
        }),
        at_values: true,
    }
}

/// The operator iterated, how it was formed, and the matrix itself, exactly.
struct Formed {
    operator: Operator,
    formed_as: &'static str,
    dynamic: Matrix,
}

/// D^-1 = M^-1 K towards the highest mode; (K + s M)^-1 M for a singular K or a shift
/// asked for; else D = a M or K^-1 M.
fn form_operator(
    working: &Working,
    spec: &IterationSpec,
    singular: bool,
    values: &HashMap<Var, RatFunc>,
) -> Result<Formed, Error> {
    let lin = &*working.linear;
    let singular_shift = || Error::SingularShift {
        at: spec.loc.clone(),
    };
    let formed = |operator, formed_as, dynamic| Formed {
        operator,
        formed_as,
        dynamic,
    };
    if spec.highest {
        let inv = lin.mass.inverse().ok_or_else(singular_shift)?;
        return Ok(formed(Operator::Inverse, "M^-1 K", inv.mul(&lin.stiffness)));
    }
    if singular || spec.shift.is_some() {
        let s = shift(lin, spec, working.at_values, values);
        let shifted = lin.stiffness.add(&lin.mass.scale(&s));
        // singular at the values though not in the parameters: its iterates would be
        // infinite there
        let at_values = (!values.is_empty())
            .then(|| {
                let rows: Option<Vec<Vec<RatFunc>>> = shifted
                    .to_rows()
                    .iter()
                    .map(|r| r.iter().map(|x| try_substitute(x, values)).collect())
                    .collect();
                rows.map(Matrix::from_rows)
            })
            .flatten();
        if at_values.is_some_and(|m| m.det().is_zero()) {
            return Err(singular_shift());
        }
        let inv = shifted.inverse().ok_or_else(singular_shift)?;
        return Ok(formed(
            Operator::Shifted(s),
            "(K + s M)^-1 M",
            inv.mul(&lin.mass),
        ));
    }
    Ok(match &working.flexibility {
        Some(a) => formed(Operator::Dynamic, "a M", a.mul(&lin.mass)),
        None => {
            let inv = lin.stiffness.inverse().ok_or_else(singular_shift)?;
            formed(Operator::Dynamic, "K^-1 M", inv.mul(&lin.mass))
        }
    })
}

/// The shift s: as given (at the values with the matrices), else one of the order of the
/// system's frequencies, trace(K)/trace(M).
fn shift(
    lin: &Linear,
    spec: &IterationSpec,
    at_values: bool,
    values: &HashMap<Var, RatFunc>,
) -> RatFunc {
    match &spec.shift {
        Some(e) if at_values => substitute(&e.value, values),
        Some(e) => e.value.clone(),
        None => {
            let n = lin.mass.rows();
            let tk = (0..n).fold(RatFunc::zero(), |a, i| a.add(lin.stiffness.get(i, i)));
            let tm = (0..n).fold(RatFunc::zero(), |a, i| a.add(lin.mass.get(i, i)));
            tk.div(&tm).unwrap_or_else(RatFunc::one)
        }
    }
}

/// The trial vector: as given; else alternating signs towards the highest mode, a ramp
/// for a free system (all ones is its rigid-body mode), all ones otherwise.
fn default_start(spec: &IterationSpec, n: usize, free: bool) -> Vec<RatFunc> {
    match &spec.start {
        Some(v) => iteration::q_vector(v),
        None if spec.highest => (0..n)
            .map(|i| RatFunc::int(if i % 2 == 0 { 1 } else { -1 }))
            .collect(),
        None if free => (1..=n).map(|i| RatFunc::int(i as i64)).collect(),
        None => vec![RatFunc::one(); n],
    }
}

/// The iteration's matrices in numbers.
struct Numbers<'v> {
    /// The operator.
    dynamic: Option<Dense>,
    /// M.
    mass: Option<Dense>,
    /// The shift s of the shifted form (0 otherwise).
    shift: f64,
    /// A parameter's value.
    value: &'v dyn Fn(Var) -> Option<f64>,
}

impl<'v> Numbers<'v> {
    /// The operator and M at the values; an error when iterating to a tolerance without
    /// them.
    fn of(
        formed: &Formed,
        mass: &Matrix,
        value: &'v dyn Fn(Var) -> Option<f64>,
        spec: &IterationSpec,
    ) -> Result<Numbers<'v>, Error> {
        let dynamic = numeric(&formed.dynamic, value);
        let mass = numeric(mass, value);
        if spec.iterations.is_none() && dynamic.is_none() {
            return Err(Error::ToleranceNeedsValues {
                at: spec.loc.clone(),
            });
        }
        let shift = match &formed.operator {
            Operator::Shifted(s) => s.eval_f64(value).unwrap_or(0.0),
            _ => 0.0,
        };
        Ok(Numbers {
            dynamic,
            mass,
            shift,
            value,
        })
    }

    /// A vector in numbers, 0 for a component without a value.
    fn vector(&self, v: &[RatFunc]) -> Vec<f64> {
        v.iter()
            .map(|x| x.eval_f64(self.value).unwrap_or(0.0))
            .collect()
    }
}

/// The trial vector must not be M-orthogonal to the mode it should converge to.
fn check_start(
    start: &[RatFunc],
    target: &Target,
    solution: Option<&ModalSolution>,
    numbers: &Numbers,
    spec: &IterationSpec,
) -> Result<(), Error> {
    let (Some(sol), Some(m)) = (solution, &numbers.mass) else {
        return Ok(());
    };
    let target = target.mode(0, Some(sol));
    if iteration::mass_cosine(&numbers.vector(start), &sol.modes[target], m) < 1e-9 {
        return Err(Error::OrthogonalStart {
            mode: target + 1,
            at: spec.loc.clone(),
        });
    }
    Ok(())
}

/// The modes found so far (the rigid-body modes first), to sweep out of the next run.
struct Swept {
    exact: Vec<Vec<RatFunc>>,
    numeric: Vec<Vec<f64>>,
}

impl Swept {
    /// The rigid-body modes, exactly and (where every value is given) in numbers.
    fn rigid(rigid: &[Vec<RatFunc>], value: &dyn Fn(Var) -> Option<f64>) -> Swept {
        Swept {
            exact: rigid.to_vec(),
            numeric: rigid
                .iter()
                .filter_map(|u| u.iter().map(|x| x.eval_f64(value)).collect())
                .collect(),
        }
    }

    fn is_empty(&self) -> bool {
        self.exact.is_empty() && self.numeric.is_empty()
    }
}

/// What every run shares: the operator, M, their numbers and the determinant method's modes.
struct Runner<'a> {
    spec: &'a IterationSpec,
    /// The operator and which mode each run converges to.
    target: Target<'a>,
    dynamic: &'a Matrix,
    mass: &'a Matrix,
    numbers: &'a Numbers<'a>,
    solution: Option<&'a ModalSolution>,
}

impl Runner<'_> {
    /// Run `r` (0-based): the sweeping of the modes found, the iterates, and the
    /// comparison with the determinant method; the mode found joins `swept`.
    fn run(&self, r: usize, start: &[RatFunc], swept: &mut Swept) -> Result<IterationRun, Error> {
        let sweeping = !swept.is_empty();
        let sweep = (sweeping && self.spec.iterations.is_some())
            .then(|| iteration::sweeping_exact(&swept.exact, self.mass, Orthogonality::Mass));
        let sweep_numeric = match &self.numbers.mass {
            Some(m) if sweeping && self.spec.iterations.is_none() => Some(
                iteration::sweeping_numeric(&swept.numeric, m, Orthogonality::Mass),
            ),
            // an exact sweep (a fixed number of iterations) at the values, when they are given
            _ => sweep
                .as_ref()
                .and_then(|s| at_values(s, self.numbers.value)),
        };
        let run_start = swept_start(sweep.as_ref(), start);
        let exact = self.exact_steps(r, sweep.as_ref(), &run_start)?;
        let numeric_steps = match (&exact, &self.numbers.dynamic) {
            (Some(steps), _) => numeric_of_exact(steps, self.numbers.value),
            (None, Some(d)) => self.numeric_steps(r, d, sweep_numeric.as_ref(), &run_start)?,
            (None, None) => Vec::new(),
        };
        if let Some(steps) = &exact {
            swept
                .exact
                .push(steps.last().expect("at least one iteration").vector.clone());
        }
        if let Some(last) = numeric_steps.last() {
            swept.numeric.push(last.vector.clone());
        }
        let mode_index = self.target.mode(r, self.solution);
        let reference = self
            .solution
            .and_then(|s| s.eigenvalues.get(mode_index).copied());
        let last = numeric_steps.last();
        let error = match (last, reference) {
            (Some(l), Some(w2)) if w2 > 0.0 => {
                Some((l.estimate.max(0.0).sqrt() - w2.sqrt()).abs() / w2.sqrt())
            }
            _ => None,
        };
        let cosine = match (last, self.solution, &self.numbers.mass) {
            (Some(l), Some(sol), Some(m)) => sol
                .modes
                .get(mode_index)
                .map(|mode| iteration::mass_cosine(&l.vector, mode, m)),
            _ => None,
        };
        Ok(IterationRun {
            start: run_start,
            mode: mode_index + 1,
            sweep,
            sweep_numeric,
            exact,
            numeric: numeric_steps,
            reference,
            error,
            cosine,
        })
    }

    /// The exact iterates of a fixed number of iterations, None to iterate to a tolerance.
    fn exact_steps(
        &self,
        r: usize,
        sweep: Option<&Matrix>,
        start: &[RatFunc],
    ) -> Result<Option<Vec<ExactStep>>, Error> {
        let Some(k) = self.spec.iterations else {
            return Ok(None);
        };
        let d_r = match sweep {
            Some(s) => self.dynamic.mul(s),
            None => self.dynamic.clone(),
        };
        let steps =
            iteration::iterate_exact(&d_r, start, self.target.operator, k).map_err(|stall| {
                let at = self.spec.loc.clone();
                match stall {
                    iteration::ExactStall::Vanished => Error::Vanished { mode: r + 1, at },
                    iteration::ExactStall::TooLarge(done) => Error::TooLarge { done, at },
                }
            })?;
        Ok(Some(steps))
    }

    /// The numeric iterates to the tolerance, on the operator `d` swept by `sweep`.
    fn numeric_steps(
        &self,
        r: usize,
        d: &Dense,
        sweep: Option<&Dense>,
        start: &[RatFunc],
    ) -> Result<Vec<NumericStep>, Error> {
        let d_r = match sweep {
            Some(s) => iteration::dense_mul(d, s),
            None => d.clone(),
        };
        let at = self.spec.loc.clone();
        iteration::iterate_numeric(
            &d_r,
            &self.numbers.vector(start),
            self.target.operator,
            self.numbers.shift,
            None,
            self.spec.tolerance,
            ITERATION_CAP,
        )
        .map_err(|(stall, _)| match stall {
            Stall::Vanished => Error::Vanished { mode: r + 1, at },
            Stall::NotConverged { last, change } => Error::NotConverged {
                mode: r + 1,
                cap: ITERATION_CAP,
                last,
                change,
                at,
            },
        })
    }
}

/// Which of the determinant method's modes the runs converge to.
struct Target<'a> {
    /// The operator iterated.
    operator: &'a Operator,
    /// How many rigid-body modes are swept out first.
    rigid: usize,
    /// Coordinates.
    n: usize,
}

impl Target<'_> {
    /// The (0-based) mode run `r` converges to: from the top for D^-1, after the rigid-body
    /// modes for the shifted form, else after the modes at zero frequency.
    fn mode(&self, r: usize, solution: Option<&ModalSolution>) -> usize {
        match (self.operator, solution) {
            (Operator::Inverse, _) => self.n - 1 - r,
            (Operator::Shifted(_), _) => self.rigid + r,
            (Operator::Dynamic, Some(sol)) => {
                sol.eigenvalues.iter().position(|&l| l > 0.0).unwrap_or(0) + r
            }
            (Operator::Dynamic, None) => r,
        }
    }
}

/// An exact run starts from the start with the modes already found swept out of it,
/// scaled so that its first non-zero component is 1.
fn swept_start(sweep: Option<&Matrix>, start: &[RatFunc]) -> Vec<RatFunc> {
    let Some(sw) = sweep else {
        return start.to_vec();
    };
    let swept = sw.mul_vec(start);
    match swept.iter().find(|x| !x.is_zero()) {
        Some(p) => swept
            .iter()
            .map(|x| x.div(p).unwrap_or_else(RatFunc::zero))
            .collect(),
        None => start.to_vec(),
    }
}

/// The exact iterates in numbers, those with every value.
/// An exact matrix in numbers, when every parameter it names has a value.
fn at_values(m: &Matrix, value: &dyn Fn(Var) -> Option<f64>) -> Option<Dense> {
    (0..m.rows())
        .map(|i| m.row(i).iter().map(|x| x.eval_f64(value)).collect())
        .collect()
}

fn numeric_of_exact(steps: &[ExactStep], value: &dyn Fn(Var) -> Option<f64>) -> Vec<NumericStep> {
    let vector = |v: &[RatFunc]| v.iter().map(|x| x.eval_f64(value)).collect::<Option<_>>();
    steps
        .iter()
        .filter_map(|s| {
            Some(NumericStep {
                product: vector(&s.product)?,
                factor: s.factor.eval_f64(value)?,
                vector: vector(&s.vector)?,
                estimate: s.estimate.eval_f64(value)?,
            })
        })
        .collect()
}
