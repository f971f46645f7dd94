//! The exact layer of the eigen-solution: the frequency equation and its factors, the
//! closed-form roots matched to the numeric eigenvalues, exact mode shapes (an M-orthogonal
//! basis for a repeated root) normalised as the problem asks, and Phi^T M Phi, Phi^T K Phi.

use crate::lumped::ExactModal;
use crate::modes::Mode;
use mdof_algebra::factor::{self, Factorisation};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{ratfunc, Poly, RatFunc, Var};
use mdof_input::schema::Normalisation;

/// How far the exact solution goes, by the size of the problem.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Depth {
    /// The frequency equation factored, its closed-form roots and exact modes.
    Full,
    /// The frequency equation expanded exactly, not factored (too large to factor).
    Expanded,
    /// No exact frequency equation: the solution is numeric.
    Numeric,
}

/// Up to this many coordinates the solution is exact in full.
pub(crate) const EXACT_DOF: usize = 12;
/// Up to this many coordinates, with banded matrices in numbers or in at most
/// [`EXPAND_SYMBOLS`] symbols, the frequency equation is expanded (within its budget).
pub(crate) const EXPAND_DOF: usize = 64;
/// The most symbols a banded pencil beyond [`EXACT_DOF`] may have for its frequency
/// equation to be expanded: with few, the three-term recurrence stays small (a uniform
/// chain in `m` and `k` has n + 1 terms), with many it grows about 2.6 times a mass.
pub(crate) const EXPAND_SYMBOLS: usize = 4;

pub(crate) struct ExactModes {
    pub(crate) characteristic: Option<RatFunc>,
    pub(crate) factored: Option<Factorisation>,
    /// Per mode, in the order of the numeric eigenvalues at the point.
    pub(crate) eigenvalues: Vec<Option<RatFunc>>,
    pub(crate) shapes: Vec<Option<Vec<RatFunc>>>,
    pub(crate) units: Vec<Option<Vec<RatFunc>>>,
    pub(crate) verified: bool,
}

/// What an exact solution is asked for.
#[derive(Clone, Copy)]
pub(crate) struct Request<'a> {
    pub(crate) lambda: Var,
    /// The numeric eigenvalues at a point, to match the exact roots to.
    pub(crate) point_eigs: Option<&'a [f64]>,
    pub(crate) normalisation: Normalisation,
    pub(crate) depth: Depth,
}

/// The exact frequency equation, its closed-form roots matched to the numeric eigenvalues
/// at a point (or ordered by their value there), and the exact mode shapes.
pub(crate) fn exact_modes(
    mass: &Matrix,
    stiffness: &Matrix,
    at_point: &dyn Fn(Var) -> Option<f64>,
    request: Request,
) -> ExactModes {
    let Request {
        lambda,
        point_eigs,
        normalisation,
        depth,
    } = request;
    let n = mass.rows();
    if depth == Depth::Numeric {
        return ExactModes {
            characteristic: None,
            factored: None,
            eigenvalues: vec![None; n],
            shapes: vec![None; n],
            units: vec![None; n],
            verified: true,
        };
    }
    let characteristic = stiffness.sub(&mass.scale(&RatFunc::var(lambda))).det();
    if depth == Depth::Expanded {
        return ExactModes {
            characteristic: Some(characteristic),
            factored: None,
            eigenvalues: vec![None; n],
            shapes: vec![None; n],
            units: vec![None; n],
            verified: true,
        };
    }
    let factored = factor::factor(&characteristic, lambda);
    let mut roots: Vec<(RatFunc, f64)> = Vec::new();
    for (r, mult) in factored.exact_roots() {
        let v = r.eval_f64(at_point).unwrap_or(f64::NAN);
        for _ in 0..mult {
            roots.push((r.clone(), v));
        }
    }
    let eigenvalues: Vec<Option<RatFunc>> = match point_eigs {
        Some(eigs) => {
            let scale = eigs
                .iter()
                .fold(0.0f64, |m, x| m.max(x.abs()))
                .max(f64::MIN_POSITIVE);
            let mut used = vec![false; roots.len()];
            eigs.iter()
                .map(|&lam| {
                    let best = roots
                        .iter()
                        .enumerate()
                        .filter(|(i, _)| !used[*i])
                        .map(|(i, (_, v))| (i, (v - lam).abs() / scale))
                        .min_by(|a, b| a.1.total_cmp(&b.1));
                    match best {
                        Some((i, d)) if d < 1e-6 => {
                            used[i] = true;
                            Some(roots[i].0.clone())
                        }
                        _ => None,
                    }
                })
                .collect()
        }
        None => {
            roots.sort_by(|a, b| a.1.total_cmp(&b.1));
            roots.into_iter().map(|r| Some(r.0)).collect()
        }
    };
    let mut verified = true;
    let mut done: Vec<(RatFunc, Vec<Vec<RatFunc>>, usize)> = Vec::new();
    let mut units = Vec::new();
    let shapes = eigenvalues
        .iter()
        .map(|l| {
            let Some(l) = l.as_ref() else {
                units.push(None);
                return None;
            };
            let slot = match done.iter().position(|d| &d.0 == l) {
                Some(p) => p,
                None => {
                    let a = stiffness.sub(&mass.scale(l));
                    let basis = mass.orthogonalise(a.null_space());
                    for b in &basis {
                        verified &= a.mul_vec(b).iter().all(RatFunc::is_zero);
                    }
                    done.push((l.clone(), basis, 0));
                    done.len() - 1
                }
            };
            let (_, basis, used) = &mut done[slot];
            let shape = basis
                .get(*used)
                .map(|b| normalise_exact(b, mass, normalisation, at_point));
            units.push(
                basis
                    .get(*used)
                    .map(|b| normalise_exact(b, mass, Normalisation::First, at_point)),
            );
            *used += 1;
            shape
        })
        .collect();
    ExactModes {
        characteristic: Some(characteristic),
        factored: Some(factored),
        eigenvalues,
        shapes,
        units,
        verified,
    }
}

pub(crate) fn exact_modal(modes: &[Mode], mass: &Matrix, stiffness: &Matrix) -> Option<ExactModal> {
    let shapes: Vec<&Vec<RatFunc>> = modes
        .iter()
        .map(|m| m.shape.symbolic.as_ref())
        .collect::<Option<_>>()?;
    let n = shapes.len();
    if n == 0 {
        return None;
    }
    let phi = Matrix::from_fn(n, n, |i, j| shapes[j][i].clone());
    let mm = congruence(&phi, mass);
    let kk = congruence(&phi, stiffness);
    let orthogonal = (0..n)
        .all(|i| (0..n).all(|j| i == j || (mm.get(i, j).is_zero() && kk.get(i, j).is_zero())));
    Some(ExactModal {
        modal_mass: (0..n).map(|i| mm.get(i, i).clone()).collect(),
        modal_stiffness: (0..n).map(|i| kk.get(i, i).clone()).collect(),
        orthogonal,
    })
}

/// phi^T a phi. For a symmetric `a` (M and K from energies or elements always are) the
/// product is symmetric: entry (i, j) for j >= i is phi_i^T (a phi_j), mirrored below the
/// diagonal, a third fewer exact products and sums than two full matrix products. Each
/// column of phi and the matrix a are written over one denominator, so that the sum of an
/// entry is polynomial work, brought to its canonical form once (not a canonical form,
/// with its gcds, after every product and every partial sum).
fn congruence(phi: &Matrix, a: &Matrix) -> Matrix {
    let n = phi.cols();
    let rows = a.rows();
    let symmetric = (0..rows).all(|i| (0..i).all(|j| a.get(i, j) == a.get(j, i)));
    if !symmetric {
        return phi.transpose().mul(a).mul(phi);
    }
    let entries: Vec<RatFunc> = (0..rows)
        .flat_map(|i| (0..rows).map(move |j| (i, j)))
        .map(|(i, j)| a.get(i, j).clone())
        .collect();
    let (a_num, a_den) = over_one_denominator(&entries);
    let columns: Vec<(Vec<Poly>, Poly)> = (0..n)
        .map(|j| {
            over_one_denominator(
                &(0..phi.rows())
                    .map(|k| phi.get(k, j).clone())
                    .collect::<Vec<_>>(),
            )
        })
        .collect();
    // a's numerators times each column's numerators
    let a_psi: Vec<Vec<Poly>> = columns
        .iter()
        .map(|(psi, _)| {
            (0..rows)
                .map(|r| {
                    (0..rows).fold(Poly::zero(), |s, c| {
                        let (x, y) = (&a_num[r * rows + c], &psi[c]);
                        if x.is_zero() || y.is_zero() {
                            s
                        } else {
                            s.add(&x.mul(y))
                        }
                    })
                })
                .collect()
        })
        .collect();
    let upper: Vec<Vec<RatFunc>> = (0..n)
        .map(|i| {
            (i..n)
                .map(|j| {
                    let (psi, d_i) = &columns[i];
                    let sum = psi.iter().zip(&a_psi[j]).fold(Poly::zero(), |s, (x, y)| {
                        if x.is_zero() || y.is_zero() {
                            s
                        } else {
                            s.add(&x.mul(y))
                        }
                    });
                    RatFunc::new(sum, a_den.mul(d_i).mul(&columns[j].1))
                })
                .collect()
        })
        .collect();
    Matrix::from_fn(n, n, |i, j| {
        let (i, j) = (i.min(j), i.max(j));
        upper[i][j - i].clone()
    })
}

/// Rational functions as numerators over one denominator, the least common multiple of
/// theirs (up to a number): (numerators, denominator).
fn over_one_denominator(v: &[RatFunc]) -> (Vec<Poly>, Poly) {
    let mut den = Poly::one();
    for x in v {
        let d = x.den();
        if d.is_one() || *d == den {
            continue;
        }
        let g = if den.is_one() {
            Poly::one()
        } else {
            mdof_algebra::gcd::gcd(&den, d)
        };
        den = den.mul(&d.exact_div(&g).expect("a gcd divides"));
    }
    let nums = v
        .iter()
        .map(|x| {
            if *x.den() == den {
                x.num().clone()
            } else {
                x.num().mul(
                    &den.exact_div(x.den())
                        .expect("a multiple of every denominator"),
                )
            }
        })
        .collect();
    (nums, den)
}

fn normalise_exact(
    x: &[RatFunc],
    mass: &Matrix,
    normalisation: Normalisation,
    at: &dyn Fn(Var) -> Option<f64>,
) -> Vec<RatFunc> {
    let num: Vec<f64> = x.iter().map(|c| c.eval_f64(at).unwrap_or(0.0)).collect();
    let first = x.iter().position(|c| !c.is_zero()).unwrap_or(0);
    let first_sign = if num[first] < 0.0 { -1 } else { 1 };
    let divisor = match normalisation {
        Normalisation::First => x[first].clone(),
        Normalisation::Max => {
            let k = (0..x.len())
                .max_by(|&a, &b| num[a].abs().total_cmp(&num[b].abs()))
                .unwrap_or(0);
            let s = if (num[k] < 0.0) == (first_sign < 0) {
                1
            } else {
                -1
            };
            x[k].scale(&mdof_algebra::poly::q_int(s))
        }
        Normalisation::Mass => {
            let mx = mass.mul_vec(x);
            let q = x
                .iter()
                .zip(&mx)
                .fold(RatFunc::zero(), |s, (a, b)| s.add(&a.mul(b)));
            ratfunc::sqrt(&q).scale(&mdof_algebra::poly::q_int(first_sign))
        }
    };
    x.iter()
        .map(|c| c.div(&divisor).expect("normalising component is not zero"))
        .collect()
}
