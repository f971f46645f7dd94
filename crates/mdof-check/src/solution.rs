//! The solutions an answer is checked against: the problem's own (from its analysis), and
//! for error carried forward the eigen-solution of the student's own matrices (analysed as a
//! problem built from them) or the roots of the student's own frequency equation. Each mode
//! also in numbers at a point (the values, 1 for a parameter without one), so that a value
//! verified exactly is told apart from the other modes.

use super::compare::{real_roots, Scale};
use mdof_algebra::calculus::try_substitute;
use mdof_algebra::factor::factor;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{print, RatFunc, Var};
use mdof_analysis::{analyse, Lumped};
use mdof_input::schema::Problem;
use mdof_model::modal::eigen::{self, Dense, Scaling};
use std::collections::HashMap;

/// One mode of a solution.
#[derive(Clone, Debug)]
pub(crate) struct ModeRef {
    /// The eigenvalue lambda = omega^2 in the parameters.
    pub(crate) lambda: Option<RatFunc>,
    /// At the parameter values, exactly.
    pub(crate) lambda_value: Option<RatFunc>,
    /// In numbers at the values.
    pub(crate) lambda_number: Option<f64>,
    /// In numbers at the point (the values, 1 for a parameter without one).
    pub(crate) point: Option<f64>,
    /// The mode shape in the parameters (or at the values), and as numbers.
    pub(crate) shape: Option<Vec<RatFunc>>,
    /// In numbers at the values.
    pub(crate) shape_number: Option<Vec<f64>>,
    /// In numbers at the point, largest component 1.
    pub(crate) shape_point: Option<Vec<f64>>,
    /// lambda = 0.
    pub(crate) rigid: bool,
}

impl ModeRef {
    /// The exact eigenvalue: in the parameters, else at the values.
    pub(crate) fn exact(&self) -> Option<&RatFunc> {
        self.lambda.as_ref().or(self.lambda_value.as_ref())
    }
}

/// M, C, K and f, and the modes, of one solution.
#[derive(Clone, Debug)]
pub(crate) struct Solution {
    pub(crate) mass: Matrix,
    pub(crate) stiffness: Matrix,
    pub(crate) damping: Matrix,
    pub(crate) forces: Vec<RatFunc>,
    /// det(K - lambda M) in the parameters, expanded.
    pub(crate) characteristic: Option<RatFunc>,
    /// The same at the values.
    pub(crate) valued_characteristic: Option<RatFunc>,
    pub(crate) modes: Vec<ModeRef>,
    /// The exact parameter values (for M and K at the values).
    values: HashMap<Var, RatFunc>,
}

impl Solution {
    pub(crate) fn of(a: &Lumped) -> Solution {
        let lin = &a.system.linear;
        let mut modes: Vec<ModeRef> = a
            .modes
            .iter()
            .map(|m| ModeRef {
                lambda: m.eigenvalue.symbolic.clone(),
                lambda_value: m.eigenvalue.at_values.clone().or_else(|| {
                    m.eigenvalue
                        .symbolic
                        .as_ref()
                        .filter(|l| super::compare::is_number(l))
                        .cloned()
                }),
                lambda_number: m.eigenvalue.numeric,
                point: None,
                shape: m
                    .shape
                    .symbolic
                    .clone()
                    .or_else(|| m.unit_shape.clone())
                    .or_else(|| m.shape.at_values.clone()),
                shape_number: m.shape.numeric.clone(),
                shape_point: None,
                rigid: m.rigid,
            })
            .collect();
        let numeric = &a.values.numeric;
        at_point(&mut modes, &lin.mass, &lin.stiffness, &|v| {
            Some(numeric.get(&v).copied().unwrap_or(1.0))
        });
        Solution {
            mass: lin.mass.clone(),
            stiffness: lin.stiffness.clone(),
            damping: lin.damping.clone(),
            forces: lin.forces.clone(),
            characteristic: a
                .frequency_equation
                .symbolic
                .as_ref()
                .map(|p| p.expanded.clone()),
            valued_characteristic: a
                .frequency_equation
                .at_values
                .as_ref()
                .map(|p| p.expanded.clone()),
            modes,
            values: a.values.exact.clone(),
        }
    }

    /// n, the number of coordinates.
    pub(crate) fn size(&self) -> usize {
        self.mass.rows()
    }

    /// A matrix at the parameter values, exactly (None when a value is missing).
    pub(crate) fn at_values(&self, m: &Matrix) -> Option<Matrix> {
        let rows: Option<Vec<Vec<RatFunc>>> = (0..m.rows())
            .map(|i| {
                (0..m.cols())
                    .map(|j| try_substitute(m.get(i, j), &self.values))
                    .collect()
            })
            .collect();
        rows.map(Matrix::from_rows)
    }

    /// An expression at the parameter values, exactly.
    pub(crate) fn valued(&self, f: &RatFunc) -> Option<RatFunc> {
        try_substitute(f, &self.values)
    }

    /// Whether an expression names a parameter that has a value.
    pub(crate) fn names_a_value(&self, f: &RatFunc) -> bool {
        f.symbols().iter().any(|v| self.values.contains_key(v))
    }

    /// The largest eigenvalue's magnitude (at the values, else at the point), for
    /// comparing a zero eigenvalue.
    pub(crate) fn lambda_size(&self) -> f64 {
        self.modes
            .iter()
            .filter_map(|m| m.lambda_number.or(m.point))
            .fold(0.0, |a: f64, l| a.max(l.abs()))
    }

    /// The eigen-solution of a student's own M and K (and C), for error carried forward:
    /// the problem rebuilt with the student's matrices and analysed. None when the
    /// student's matrices cannot be analysed (singular, not symmetric, ...).
    pub(crate) fn own(
        problem: &Problem,
        mass: &Matrix,
        stiffness: &Matrix,
        damping: &Matrix,
    ) -> Option<Solution> {
        let rows = |m: &Matrix| -> Vec<Vec<String>> {
            (0..m.rows())
                .map(|i| {
                    (0..m.cols())
                        .map(|j| print::text_led(m.get(i, j)))
                        .collect()
                })
                .collect()
        };
        let build = |with_values: bool| {
            let mut b = Problem::builder(problem.title.clone())
                .coordinates(problem.coordinates.iter().map(|c| c.name.clone()));
            for p in &problem.parameters {
                b = match (&p.value, with_values) {
                    (Some(v), true) => b.parameter(p.name.clone(), v.text.clone()),
                    _ => b.symbol(p.name.clone()),
                };
            }
            b = b.mass_matrix(rows(mass)).stiffness_matrix(rows(stiffness));
            if !damping.is_zero() {
                b = b.damping_matrix(rows(damping));
            }
            b.build()
                .ok()
                .and_then(|p| analyse(p).ok())
                .and_then(|a| a.into_lumped().ok())
        };
        let a = build(true).or_else(|| build(false))?;
        Some(Solution::of(&a))
    }

    /// The roots of a student's own frequency equation (a polynomial in lambda), as the
    /// eigenvalues of a solution with the problem's matrices.
    pub(crate) fn roots_of(&self, polynomial: &RatFunc, lambda: Var, scale: &Scale) -> Solution {
        let mut modes = Vec::new();
        let f = factor(polynomial, lambda);
        let mode = |lambda: Option<RatFunc>, number: Option<f64>, point: Option<f64>| ModeRef {
            rigid: lambda.as_ref().is_some_and(RatFunc::is_zero) || number == Some(0.0),
            lambda,
            lambda_value: None,
            lambda_number: number,
            point,
            shape: None,
            shape_number: None,
            shape_point: None,
        };
        for (root, multiplicity) in f.exact_roots() {
            for _ in 0..multiplicity {
                modes.push(mode(
                    Some(root.clone()),
                    scale.value(&root),
                    scale.at_point(&root),
                ));
            }
        }
        let degree = polynomial.num().degree(lambda) as usize;
        if modes.len() < degree {
            // numeric roots at the values, for the factors without closed-form roots
            let coeffs: Option<Vec<f64>> = polynomial
                .num()
                .coefficients_in(lambda)
                .iter()
                .map(|c| scale.value(&RatFunc::from(c.clone())))
                .collect();
            if let Some(c) = coeffs {
                let found: Vec<f64> = modes.iter().filter_map(|m| m.lambda_number).collect();
                for r in real_roots(&c) {
                    let size = r.abs().max(1e-12);
                    if found.iter().any(|x| (x - r).abs() <= 1e-9 * size) {
                        continue;
                    }
                    modes.push(mode(None, Some(r), Some(r)));
                }
            }
        }
        Solution {
            modes,
            characteristic: Some(polynomial.clone()),
            valued_characteristic: None,
            ..self.clone()
        }
    }
}

/// Each mode's eigenvalue and shape in numbers at a point, from the matrices there (the
/// modes are in the order of their eigenvalues at the point, as the analysis orders them).
fn at_point(
    modes: &mut [ModeRef],
    mass: &Matrix,
    stiffness: &Matrix,
    value: &dyn Fn(Var) -> Option<f64>,
) {
    let dense = |m: &Matrix| -> Option<Dense> {
        (0..m.rows())
            .map(|i| (0..m.cols()).map(|j| m.get(i, j).eval_f64(value)).collect())
            .collect()
    };
    let solved = match (dense(mass), dense(stiffness)) {
        (Some(m), Some(k)) => eigen::solve(&m, &k, Scaling::LargestComponent).ok(),
        _ => None,
    };
    let Some(s) = solved.filter(|s| s.eigenvalues.len() == modes.len()) else {
        return;
    };
    for (m, (l, u)) in modes.iter_mut().zip(s.eigenvalues.iter().zip(&s.modes)) {
        m.point = Some(*l);
        m.shape_point = Some(u.clone());
    }
}
