//! The order of the modes of a symbolic problem: without values they are ordered at
//! parameter values of 1, and a pair of neighbours is proven in order for every positive
//! value when the difference of their eigenvalues has terms of one sign, or every pair at
//! once when M and K are each one positive scalar times a matrix of numbers (the
//! eigenvalues are then numbers times one ratio: their order is that of the numbers).

use crate::lumped::Polynomial;
use crate::modes::Mode;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};

/// Pairs of neighbouring modes (1-based) whose order is not proven for every positive value
/// of the parameters; none when the modes have numbers. Two modes without closed forms
/// that are roots of one polynomial (the frequency equation has at most one factor without
/// closed-form roots) are numbered by size, which M positive definite and K symmetric make
/// a proof: the roots are real, so their order is their size for every value.
pub(crate) fn unproven(
    modes: &[Mode],
    numbers: bool,
    equation: Option<&Polynomial>,
    lambda: Var,
    (mass, stiffness): (&Matrix, &Matrix),
) -> Vec<(usize, usize)> {
    if numbers || scaled_numbers(mass, stiffness) {
        return Vec::new();
    }
    let one_open_factor = match equation.and_then(|p| p.factored.as_ref()) {
        Some(f) => {
            f.factors
                .iter()
                .filter(|x| x.poly.degree(lambda) >= 3)
                .map(|x| x.multiplicity)
                .sum::<u32>()
                <= 1
        }
        // not factored: every root is a root of the one expanded polynomial
        None => equation.is_some(),
    };
    (1..modes.len())
        .filter(|&r| {
            match (
                &modes[r - 1].eigenvalue.symbolic,
                &modes[r].eigenvalue.symbolic,
            ) {
                (Some(a), Some(b)) => !provably_ordered(a, b),
                (None, None) => !one_open_factor,
                _ => true,
            }
        })
        .map(|r| (r, r + 1))
        .collect()
}

/// Whether M = a M0 and K = b K0 with M0 and K0 matrices of numbers and b / a positive for
/// every positive value of the parameters: each eigenvalue is then b / a times an eigenvalue
/// of (M0, K0), a number, so the modes keep the order they have at any one set of values.
fn scaled_numbers(mass: &Matrix, stiffness: &Matrix) -> bool {
    let scalar = |a: &Matrix| -> Option<RatFunc> {
        let entries = a.to_rows_ref();
        let first = entries.iter().find(|x| !x.is_zero())?;
        entries
            .iter()
            .filter(|x| !x.is_zero())
            .all(|x| x.div(first).is_some_and(|r| r.symbols().is_empty()))
            .then(|| (*first).clone())
    };
    match (scalar(mass), scalar(stiffness)) {
        (Some(a), Some(b)) => b
            .div(&a)
            .is_some_and(|r| provably_ordered(&RatFunc::zero(), &r)),
        _ => false,
    }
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
