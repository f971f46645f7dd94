//! The search for every factor of degree 1 or 2 in x of a polynomial whose coefficients
//! are polynomials in the parameters: what closed-form roots need, after the driver in
//! `factor` has taken out what its cheaper rules find. In order:
//!
//! 1. [`screen`]: images modulo primes at pseudo-random points. When they allow no linear
//!    and no quadratic factor, that is proven and the search ends (most irreducible
//!    factors end here, for the cost of a few modular evaluations).
//! 2. A repeated factor: the square-free parts, by Yun's algorithm over Z[parameters][x].
//! 3. [`grading`]: the variables that homogeneity lets the search set to 1 (a frequency
//!    equation in masses, stiffnesses and lengths keeps few parameters, often one).
//! 4. [`kronecker`]: the remaining parameters replaced by integers large enough that
//!    polynomials of the degrees at hand are recovered from their values by digits.
//! 5. [`padic`]: every factor of degree 1 or 2 over Z of the integer polynomial q so made.
//! 6. Each such factor g is, when it is the image of a true factor f, `f(xi) / c` for an
//!    integer c that divides the content of q / g; g times that content is `c' f(xi)`
//!    for a small integer c', and its balanced digits are the coefficients of c' f. The
//!    pivots of step 3 are put back, and f is accepted only when it divides the
//!    polynomial exactly. Two linear images whose product is the image of a quadratic
//!    factor are tried as pairs.
//! 7. An image nothing lifts from is the image of a larger factor, or the integers were
//!    too small for some coefficient: the next attempt, on what is left, uses larger ones.
//!
//! Before all this, the driver asks [`irreducible`] for a certificate from the same
//! images: when every degree of a possible factor but 0 and deg p is ruled out, p is
//! irreducible and no search is needed.
//!
//! Deterministic: fixed primes, a fixed sequence of points, integers from the bounds.
//! Every factor returned divides exactly; the caller runs the search under a work budget.

mod grading;
mod kronecker;
pub(crate) mod padic;
mod screen;

use crate::factor::normalise_in;
use crate::gcd::gcd;
use crate::poly::Poly;
use crate::var::Var;
use grading::Gradings;
use kronecker::Point;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{Signed, Zero};
pub(crate) use screen::irreducible;
use screen::{may_divide, not_a_square, parameters, screen};

/// What the search finds in a polynomial.
pub(crate) struct Found {
    /// The factors of degree 1 or 2 found: primitive with a positive leading coefficient
    /// in x, their multiplicities, and whether each is proven irreducible.
    pub(crate) factors: Vec<(Poly, u32, bool)>,
    /// What is left, in square-free parts of degree 3 or more with their multiplicities,
    /// primitive with a positive leading coefficient in x.
    pub(crate) rest: Vec<(Poly, u32)>,
}

/// Every factor of degree 1 or 2 in x of p (primitive in x, not divisible by x), as far as
/// the attempts go; the product of `factors` and `rest` is p up to a number.
pub(crate) fn small_factors(p: &Poly, x: Var) -> Found {
    let p = p.primitive();
    let first = screen(&p, x);
    let mut found = Found {
        factors: Vec::new(),
        rest: Vec::new(),
    };
    if first.none() {
        found.rest.push((p, 1));
        return found;
    }
    let parts = if first.squarefree {
        vec![(p, 1)]
    } else {
        square_free_parts(&p, x)
    };
    for (part, mult) in parts {
        let (factors, mut rest) = squarefree_search(part, x, first.squarefree);
        found
            .factors
            .extend(factors.into_iter().map(|(f, irr)| (f, mult, irr)));
        normalise_in(&mut rest, x);
        match rest.degree(x) {
            0 => {}
            1 => found.factors.push((rest, mult, true)),
            2 => {
                let irreducible = irreducible_quadratic(&rest, x);
                found.factors.push((rest, mult, irreducible));
            }
            _ => found.rest.push((rest, mult)),
        }
    }
    found
}

/// Whether a quadratic in x is proven irreducible over Q(parameters): its discriminant
/// is proven not a square.
fn irreducible_quadratic(q: &Poly, x: Var) -> bool {
    let c = q.coefficients_in(x);
    let four = crate::poly::q_int(4);
    not_a_square(&c[1].mul(&c[1]).sub(&c[2].mul(&c[0]).scale(&four)))
}

/// How many attempts, each with larger integers, the search makes at most.
const ATTEMPTS: usize = 3;

/// The factors of degree 1 or 2 of a square-free p, and what is left of it.
fn squarefree_search(mut p: Poly, x: Var, screened: bool) -> (Vec<(Poly, bool)>, Poly) {
    let mut out = Vec::new();
    for attempt in 0..ATTEMPTS {
        if p.degree(x) <= 2 || ((attempt > 0 || !screened) && screen(&p, x).none()) {
            break;
        }
        let (found, rest, complete) = attempt_once(&p, x, attempt);
        out.extend(found);
        p = rest;
        if complete {
            break;
        }
    }
    (out, p)
}

/// The largest absolute value of a coefficient (integers).
fn max_norm(p: &Poly) -> BigInt {
    p.terms()
        .iter()
        .map(|(_, c)| c.to_integer().abs())
        .max()
        .unwrap_or_default()
}

/// One attempt at the factors of a square-free p: those found, the rest, and whether
/// every factor of degree <= 2 of the integer image was explained (nothing more to find).
fn attempt_once(p: &Poly, x: Var, attempt: usize) -> (Vec<(Poly, bool)>, Poly, bool) {
    let grading = Gradings::of(p, x);
    let flat = grading.dehomogenise(p);
    let vars = parameters(&flat, x);
    let degrees = vars.iter().map(|&v| flat.degree(v)).collect();
    let norm = max_norm(&flat);
    // the first attempt allows factors with coefficients 256 times p's, the next ones more
    let bound = match attempt {
        0 => norm << 8,
        1 => (&norm * &norm) << 32,
        _ => num_traits::pow(norm, 4) << 64,
    };
    let point = Point::new(vars, degrees, &bound);
    let q = point.eval(&flat, x);
    let Some(images) = padic::small_factors(&q) else {
        // an unlucky point: the image is not square-free
        return (Vec::new(), p.clone(), false);
    };
    let lift = Lift {
        q: &q,
        point: &point,
        grading: &grading,
        x,
    };
    let mut rest = p.clone();
    let mut found = Vec::new();
    let mut explained = true;
    let mut linear = Vec::new();
    for g in &images {
        match lift.factor(g, &rest) {
            Some((f, quotient)) => {
                found.push((f, true));
                rest = quotient;
            }
            None if g.len() == 2 => linear.push(g.clone()),
            None => explained = false,
        }
    }
    // a quadratic factor whose image splits: the product of two linear images
    let mut used = vec![false; linear.len()];
    for i in 0..linear.len() {
        for k in i + 1..linear.len() {
            if used[i] || used[k] {
                continue;
            }
            let g = mul(&linear[i], &linear[k]);
            if let Some((f, quotient)) = lift.factor(&g, &rest) {
                found.push((f, false));
                rest = quotient;
                used[i] = true;
                used[k] = true;
            }
        }
    }
    explained &= used.iter().all(|&u| u);
    (found, rest, explained)
}

fn mul(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let mut out = vec![BigInt::zero(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

/// How a factor of the integer image becomes a factor of the polynomial.
struct Lift<'a> {
    /// The image of the dehomogenised polynomial at the point.
    q: &'a [BigInt],
    point: &'a Point,
    grading: &'a Gradings,
    x: Var,
}

impl Lift<'_> {
    /// The factor of p whose image is g (a primitive factor of q), and p divided by it.
    fn factor(&self, g: &[BigInt], p: &Poly) -> Option<(Poly, Poly)> {
        let x = self.x;
        let cofactor = padic::exact_quotient(self.q, g)?;
        let content = cofactor.iter().fold(BigInt::zero(), |c, a| c.gcd(a));
        let value: Vec<BigInt> = g.iter().map(|a| a * &content).collect();
        let flat = self.point.recover(&value, x)?;
        if flat.degree(x) as usize != g.len() - 1 {
            return None;
        }
        let mut f = self.grading.rehomogenise(&flat)?.primitive();
        normalise_in(&mut f, x);
        if !may_divide(p, &f, x) {
            return None;
        }
        let quotient = p.exact_div(&f)?;
        Some((f, quotient))
    }
}

/// The square-free parts of p (primitive in x) with their multiplicities, by Yun's
/// algorithm; p itself when an exact division fails (it cannot).
fn square_free_parts(p: &Poly, x: Var) -> Vec<(Poly, u32)> {
    let whole = || vec![(p.clone(), 1)];
    let dp = p.derivative(x);
    let a = gcd(p, &dp);
    if a.degree(x) == 0 {
        return whole();
    }
    let (Some(mut b), Some(mut c)) = (p.exact_div(&a), dp.exact_div(&a)) else {
        return whole();
    };
    let mut d = c.sub(&b.derivative(x));
    let mut out = Vec::new();
    let mut i = 1;
    while b.degree(x) > 0 {
        let a = gcd(&b, &d);
        if a.degree(x) > 0 {
            out.push((a.clone(), i));
        }
        let (Some(nb), Some(nc)) = (b.exact_div(&a), d.exact_div(&a)) else {
            return whole();
        };
        b = nb;
        c = nc;
        d = c.sub(&b.derivative(x));
        i += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(s: &str) -> Poly {
        s.parse::<crate::RatFunc>().unwrap().num().clone()
    }

    #[test]
    fn the_factor_with_a_sum_of_masses_is_found() {
        let x = Var::symbol("lambda");
        // det(K - lambda M), masses M + mB/4, 2M + mB/4, M + mB/4 on k[2 -1; -1 2 -1; -1 2]
        let p = poly(
            "(2*k - (M + mB/4)*lambda)*((2*k - (2*M + mB/4)*lambda)*(2*k - (M + mB/4)*lambda) - k^2) - k^2*(2*k - (M + mB/4)*lambda)",
        );
        let found = small_factors(&p, x);
        let polys: Vec<&Poly> = found.factors.iter().map(|f| &f.0).collect();
        let f = poly("(4*M + mB)*lambda - 8*k");
        // as SymPy's factor() has it
        let h = poly("32*M^2*lambda^2 - 96*M*k*lambda + 12*M*lambda^2*mB + 32*k^2 - 16*k*lambda*mB + lambda^2*mB^2");
        assert_eq!(polys, vec![&f, &h]);
        assert!(found.factors.iter().all(|f| f.2));
        assert!(found.rest.is_empty());
    }

    #[test]
    fn images_certify_irreducible_polynomials_only() {
        let x = Var::symbol("x");
        // det(K - x M) of a three-mass chain, every mass and spring distinct
        let chain = poly(
            "(k1 + k2 - m1*x)*((k2 + k3 - m2*x)*(k3 + k4 - m3*x) - k3^2) - k2^2*(k3 + k4 - m3*x)",
        );
        assert!(irreducible(&chain, x));
        // irreducible, though its images modulo primes of the form 4n + 3 all split
        assert!(irreducible(&poly("x^4 + a"), x));
        assert!(irreducible(&poly("x^6 + a*x + b"), x));
        // reducible: no image can rule out the degree of a factor
        for reducible in [
            "(x^3 + a*x + b)*(x^3 + b*x^2 + a)",
            "(x^2 + a)*(x^2 + b)",
            "(a*x - 1)*(x^2 + b*x + a)",
            "(x^3 + a)^2",
        ] {
            assert!(!irreducible(&poly(reducible), x), "{reducible}");
        }
        // irreducible, but every image splits into factors of degree 2 (its Galois group
        // is Klein's): no certificate, the caller searches
        assert!(!irreducible(&poly("x^4 - 10*a^2*x^2 + a^4"), x));
        assert!(!irreducible(&poly("x^4 - 10*x^2 + 1"), x));
        // degree 2 is the discriminant's business
        assert!(!irreducible(&poly("x^2 + a"), x));
    }

    #[test]
    fn factors_without_homogeneity_and_repeated_ones() {
        let x = Var::symbol("x");
        let f = poly("(a^2 + b)*x - a*b + 1");
        let g = poly("x^2 + a*x - b^2 - 3");
        let h = poly("x^3 + a*b*x + a + 2");
        let found = small_factors(&f.mul(&f).mul(&g).mul(&h), x);
        let mut got: Vec<(Poly, u32, bool)> = found.factors.clone();
        got.sort_by_key(|f| f.0.degree(x));
        assert_eq!(got, vec![(f, 2, true), (g, 1, true)]);
        assert_eq!(found.rest, vec![(h, 1)]);
    }
}
