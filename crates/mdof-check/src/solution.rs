//! The solutions an answer is checked against: the problem's own (from its analysis), and
//! for error carried forward the eigen-solution of the student's own matrices (analysed as a
//! problem built from them) or the roots of the student's own frequency equation.

use super::compare::{real_roots, Scale};
use mdof_algebra::calculus::try_substitute;
use mdof_algebra::factor::factor;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{print, RatFunc, Var};
use mdof_analysis::{analyse, Lumped};
use mdof_input::schema::Problem;
use std::collections::HashMap;

/// One mode of a solution.
#[derive(Clone, Debug)]
pub(crate) struct ModeRef {
    /// The eigenvalue lambda = omega^2 in the parameters.
    pub(crate) lambda: Option<RatFunc>,
    /// At the parameter values, exactly.
    pub(crate) lambda_value: Option<RatFunc>,
    pub(crate) lambda_number: Option<f64>,
    /// The mode shape in the parameters (or at the values), and as numbers.
    pub(crate) shape: Option<Vec<RatFunc>>,
    pub(crate) shape_number: Option<Vec<f64>>,
    pub(crate) rigid: bool,
}

/// M, C, K and f, and the modes, of one solution.
#[derive(Clone, Debug)]
pub(crate) struct Solution {
    pub(crate) mass: Matrix,
    pub(crate) stiffness: Matrix,
    pub(crate) damping: Matrix,
    pub(crate) forces: Vec<RatFunc>,
    pub(crate) characteristic: Option<RatFunc>,
    pub(crate) valued_characteristic: Option<RatFunc>,
    pub(crate) modes: Vec<ModeRef>,
    /// The exact parameter values (for M and K at the values).
    values: HashMap<Var, RatFunc>,
}

impl Solution {
    pub(crate) fn of(a: &Lumped) -> Solution {
        let lin = &a.system.linear;
        let modes = a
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
                shape: m
                    .shape
                    .symbolic
                    .clone()
                    .or_else(|| m.unit_shape.clone())
                    .or_else(|| m.shape.at_values.clone()),
                shape_number: m.shape.numeric.clone(),
                rigid: m.rigid,
            })
            .collect();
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

    /// The largest eigenvalue's magnitude, for comparing a zero eigenvalue.
    pub(crate) fn lambda_size(&self) -> f64 {
        self.modes
            .iter()
            .filter_map(|m| m.lambda_number)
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
                .map(|i| (0..m.cols()).map(|j| print::text(m.get(i, j))).collect())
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
        for (root, multiplicity) in f.exact_roots() {
            for _ in 0..multiplicity {
                let number = scale.value(&root);
                modes.push(ModeRef {
                    lambda: Some(root.clone()),
                    lambda_value: None,
                    lambda_number: number,
                    shape: None,
                    shape_number: None,
                    rigid: root.is_zero(),
                });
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
                    modes.push(ModeRef {
                        lambda: None,
                        lambda_value: None,
                        lambda_number: Some(r),
                        shape: None,
                        shape_number: None,
                        rigid: r == 0.0,
                    });
                }
            }
        }
        Solution {
            modes,
            ..self.clone()
        }
    }
}
