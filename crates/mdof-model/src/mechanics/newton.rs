//! Newton's second law for each coordinate of an element network: the free-body diagram
//! (each element's force on the mass, or moment on the body, with its sign), the law
//! `m q'' = sum F`, and the equation rearranged to `M x'' + C x' + K x = f`. The
//! rearranged equations are compared with Lagrange's, term by term, exactly.

use super::elements::{elongation, product_text, Combo};
use super::equations::LinearEquation;
use super::error::Error;
use super::lagrange::Linear;
use mdof_algebra::calculus::{partial, substitute};
use mdof_algebra::print;
use mdof_algebra::{RatFunc, Var};
use mdof_input::elements::{ConnectorKind, Elements};
use mdof_input::schema::Problem;
use std::collections::HashMap;

/// Which element a force comes from.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Source {
    /// The spring of this index.
    Spring(usize),
    /// The damper of this index.
    Damper(usize),
    /// The applied force of this index.
    Force(usize),
}

/// One element's force on a coordinate: `coefficient * deformation`, where the deformation
/// is the elongation (or its rate, for a damper), written with its leading term positive.
#[derive(Clone, Debug)]
pub struct ForceTerm {
    /// The element it comes from.
    pub source: Source,
    /// How far the element's end moves for a unit of the coordinate (1, -1, a lever arm,
    /// a gear ratio).
    pub lever: RatFunc,
    /// The elongation or its rate as it reads best (`x2 - x1`, `x2`); for an applied
    /// force, the force.
    pub deformation: Combo,
    /// The elongation reads better negated: the spring is compressed, the damper closes.
    pub compressed: bool,
    /// The signed coefficient of the deformation in the force on the coordinate.
    pub coefficient: RatFunc,
    /// The force on the coordinate, exactly.
    pub(crate) value: RatFunc,
    /// In the problem-file syntax: `k2*(x2 - x1)`, `-k1*x1`.
    pub text: String,
    /// For an applied force: the force (the deformation then holds its printed form).
    pub applied: Option<RatFunc>,
}

/// Newton's second law for one coordinate.
#[derive(Clone, Debug)]
pub struct NewtonEquation {
    /// The index of the coordinate.
    pub coordinate: usize,
    /// The masses at the coordinate (by index) with their share of its inertia (m r^2).
    pub inertia: Vec<(usize, RatFunc)>,
    /// Their sum: the inertia in `m q'' = sum F`.
    pub mass: RatFunc,
    /// Each element's force on the coordinate, in the order of the elements.
    pub forces: Vec<ForceTerm>,
    /// `m*x1'' = -k1*x1 + k2*(x2 - x1) + f1`.
    pub law: String,
    /// The law rearranged: `m1*x1'' + (k1 + k2)*x1 - k2*x2 = f1`.
    pub rearranged: LinearEquation,
}

/// The sum of the forces as text: `-k1*x1 + k2*(x2 - x1)`.
pub(crate) fn sum_text(forces: &[ForceTerm]) -> String {
    let mut out = String::new();
    for f in forces {
        let t = &f.text;
        match (out.is_empty(), t.strip_prefix('-')) {
            (true, _) => out.push_str(t),
            (false, Some(rest)) => {
                out.push_str(" - ");
                out.push_str(rest);
            }
            (false, None) => {
                out.push_str(" + ");
                out.push_str(t);
            }
        }
    }
    if out.is_empty() {
        out.push('0');
    }
    out
}

fn term(source: Source, lever: RatFunc, deformation: Combo, scale: RatFunc) -> ForceTerm {
    // the force on the coordinate: scale * deformation, read with a positive leading term
    let compressed = deformation.leads_negative();
    let (deformation, coefficient) = if compressed {
        (deformation.neg(), scale.neg())
    } else {
        (deformation, scale)
    };
    let value = coefficient.mul(&deformation.value());
    let text = product_text(&coefficient, &deformation.text(), deformation.is_single());
    ForceTerm {
        source,
        lever,
        deformation,
        compressed,
        coefficient,
        value,
        text,
        applied: None,
    }
}

/// Newton's second law for every coordinate, in the order of the coordinates.
pub(crate) fn equations(problem: &Problem, el: &Elements) -> Vec<NewtonEquation> {
    let names: Vec<String> = problem.coordinates.iter().map(|c| c.name.clone()).collect();
    let n = names.len();
    (0..n)
        .map(|i| {
            let inertia: Vec<(usize, RatFunc)> = el
                .masses
                .iter()
                .enumerate()
                .filter(|(_, m)| m.coordinate == i)
                .map(|(k, m)| (k, m.value.value.mul(&m.ratio).mul(&m.ratio)))
                .collect();
            let mass = inertia.iter().fold(RatFunc::zero(), |s, (_, m)| s.add(m));
            let mut forces = Vec::new();
            for (list, kind) in [
                (&el.springs, ConnectorKind::Spring),
                (&el.dampers, ConnectorKind::Damper),
            ] {
                for (k, c) in list.iter().enumerate() {
                    let a = c.coefficient(i);
                    if a.is_zero() {
                        continue;
                    }
                    let delta = elongation(c, &names);
                    let (source, deformation) = match kind {
                        ConnectorKind::Spring => (Source::Spring(k), delta),
                        ConnectorKind::Damper => (Source::Damper(k), delta.rate()),
                    };
                    // the element pulls its ends together by value * deformation: on the
                    // coordinate, -value * deformation * (how far it moves the end)
                    let scale = c.value.mul(&a).neg();
                    forces.push(term(source, a, deformation, scale));
                }
            }
            for (k, load) in el.forces.iter().enumerate() {
                let a = load.at.coefficients[i].clone();
                if a.is_zero() {
                    continue;
                }
                let force = &load.force.value;
                let text = print::text(force);
                let single = force.num().is_monomial() && force.den().is_one();
                let value = force.mul(&a);
                forces.push(ForceTerm {
                    source: Source::Force(k),
                    lever: a.clone(),
                    deformation: Combo(vec![(RatFunc::one(), text.clone())]),
                    compressed: false,
                    coefficient: a.clone(),
                    text: product_text(&a, &text, single),
                    value,
                    applied: Some(force.clone()),
                });
            }
            let law = format!(
                "{} = {}",
                product_text(&mass, &format!("{}''", names[i]), true),
                sum_text(&forces)
            );
            let rearranged = rearrange(problem, &mass, i, &forces);
            NewtonEquation {
                coordinate: i,
                inertia,
                mass,
                forces,
                law,
                rearranged,
            }
        })
        .collect()
}

/// `m q_i'' - sum F = 0` as `sum_j M_ij q_j'' + C_ij q_j' + K_ij q_j = f_i`.
fn rearrange(problem: &Problem, mass: &RatFunc, i: usize, forces: &[ForceTerm]) -> LinearEquation {
    let coords = &problem.coordinates;
    let mut e = mass.mul(&RatFunc::var(coords[i].acceleration));
    for f in forces {
        e = e.sub(&f.value);
    }
    let mut terms = Vec::new();
    for suffix in ["''", "'", ""] {
        for c in coords {
            let v = match suffix {
                "''" => c.acceleration,
                "'" => c.velocity,
                _ => c.var,
            };
            terms.push((partial(&e, v), format!("{}{suffix}", c.name)));
        }
    }
    let zero: HashMap<Var, RatFunc> = coords
        .iter()
        .flat_map(|c| [c.var, c.velocity, c.acceleration])
        .map(|v| (v, RatFunc::zero()))
        .collect();
    LinearEquation {
        terms,
        rhs: substitute(&e, &zero).neg(),
    }
}

/// Newton's rearranged equations against Lagrange's linear system: M, C, K and f alike.
pub(crate) fn check(
    problem: &Problem,
    newton: &[NewtonEquation],
    linear: &Linear,
) -> Result<(), Error> {
    let n = problem.coordinates.len();
    for eq in newton {
        let i = eq.coordinate;
        for j in 0..n {
            let pairs = [
                (&linear.mass, &eq.rearranged.terms[j].0, "mass"),
                (&linear.damping, &eq.rearranged.terms[n + j].0, "damping"),
                (
                    &linear.stiffness,
                    &eq.rearranged.terms[2 * n + j].0,
                    "stiffness",
                ),
            ];
            for (matrix, newton, what) in pairs {
                if matrix.get(i, j) != newton {
                    return Err(Error::RoutesDisagree {
                        detail: format!(
                            "the {what} coefficient of {} in the equation for {}: Newton's law gives {}, Lagrange's equation {}",
                            problem.coordinates[j].name,
                            problem.coordinates[i].name,
                            print::text(newton),
                            print::text(matrix.get(i, j))
                        ),
                    });
                }
            }
        }
        if linear.forces[i] != eq.rearranged.rhs {
            return Err(Error::RoutesDisagree {
                detail: format!(
                    "the force in the equation for {}: Newton's law gives {}, Lagrange's equation {}",
                    problem.coordinates[i].name,
                    print::text(&eq.rearranged.rhs),
                    print::text(&linear.forces[i])
                ),
            });
        }
    }
    Ok(())
}
