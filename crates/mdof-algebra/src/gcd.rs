//! Greatest common divisors of multivariate polynomials over Q. The result is primitive
//! with a positive leading coefficient.
//!
//! Before any real work: monomial contents come out, operands without a common
//! variable are coprime, and the images of both operands modulo a prime at a random
//! point bound the gcd's degree in each variable. A gcd of degree 0 in every variable is
//! 1; the variables it cannot involve are set to small integers, which shrinks the
//! problem, and the smaller problem's gcd is kept only if it divides both operands.
//! The gcd itself is the heuristic GCD (GCDHEU: Char, Geddes and Gonnet 1989, as
//! SymPy's `heugcd`): evaluate at a large integer, take the gcd of the values,
//! interpolate back from the integer's digits, confirm by exact division. Primitive
//! pseudo-remainder sequences, one variable at a time, remain for when it fails.

use crate::galois::{Field, PRIMES};
use crate::poly::{Monomial, Poly, Q};
use crate::var::Var;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

/// The greatest common divisor, primitive with a positive leading coefficient (the
/// primitive part of the other operand when one is zero).
pub fn gcd(a: &Poly, b: &Poly) -> Poly {
    if a.is_zero() {
        return b.primitive();
    }
    if b.is_zero() {
        return a.primitive();
    }
    if a.is_constant() || b.is_constant() {
        return Poly::one();
    }
    let (ma, mb) = (a.monomial_content(), b.monomial_content());
    let common = ma.gcd(&mb);
    let a1 = divide_monomial(a, &ma);
    let b1 = divide_monomial(b, &mb);
    gcd_core(&a1, &b1)
        .mul_monomial(&common, &Q::one())
        .primitive()
}

/// The gcd of several polynomials.
pub fn gcd_all<'a>(polys: impl IntoIterator<Item = &'a Poly>) -> Poly {
    let mut g = Poly::zero();
    for p in polys {
        g = gcd(&g, p);
        if g.is_one() {
            break;
        }
    }
    g
}

fn divide_monomial(p: &Poly, m: &Monomial) -> Poly {
    if m.is_one() {
        return p.clone();
    }
    p.exact_div(&Poly::term(m.clone(), Q::one()))
        .expect("the monomial content divides every term")
}

/// gcd of two polynomials without monomial content.
fn gcd_core(a: &Poly, b: &Poly) -> Poly {
    if a.is_constant() || b.is_constant() {
        return Poly::one();
    }
    let (a, b) = (a.primitive(), b.primitive());
    if a == b {
        return a;
    }
    let (va, vb) = (a.var_list(), b.var_list());
    let common: Vec<Var> = va.iter().copied().filter(|v| vb.contains(v)).collect();
    if common.is_empty() {
        return Poly::one();
    }
    let bounds = degree_bounds(&a, &b, &common);
    if bounds.iter().all(|&(_, d)| d == 0) {
        return Poly::one();
    }
    // the smaller operand is the gcd when it divides the other, which the bounds allow
    // only if it has no variable and no degree beyond them
    let (small, large) = if a.len() <= b.len() {
        (&a, &b)
    } else {
        (&b, &a)
    };
    let fits = small
        .var_list()
        .iter()
        .all(|&v| bounds.iter().any(|&(w, d)| w == v && d == small.degree(v)));
    if fits && large.exact_div(small).is_some() {
        return small.clone();
    }
    let involved: Vec<Var> = bounds.iter().filter(|b| b.1 > 0).map(|b| b.0).collect();
    let others: Vec<Var> = va
        .iter()
        .chain(vb.iter())
        .copied()
        .filter(|v| !involved.contains(v))
        .collect();
    if !others.is_empty() {
        // the gcd is free of `others`: it divides the operands with those set to numbers
        for attempt in 0..REDUCTION_ATTEMPTS {
            let values: Vec<(Var, i64)> = others
                .iter()
                .enumerate()
                .map(|(i, &v)| (v, small_value(i, attempt)))
                .collect();
            let (ra, rb) = (substitute_ints(&a, &values), substitute_ints(&b, &values));
            if ra.is_zero() || rb.is_zero() {
                continue;
            }
            let h = gcd_full(&ra, &rb);
            if h.is_constant() {
                return Poly::one();
            }
            if a.exact_div(&h).is_some() && b.exact_div(&h).is_some() {
                return h;
            }
        }
    }
    gcd_full(&a, &b)
}

/// Attempts at shrinking a gcd problem by setting variables to numbers.
const REDUCTION_ATTEMPTS: u64 = 3;

/// A small non-zero integer for the i-th variable at the given attempt.
fn small_value(i: usize, attempt: u64) -> i64 {
    let x = (i as u64 + 1)
        .wrapping_mul(0x9e37_79b9)
        .wrapping_add(attempt.wrapping_mul(0x85eb_ca6b));
    (x % 97) as i64 + 2
}

/// p with each variable of `values` replaced by its integer.
fn substitute_ints(p: &Poly, values: &[(Var, i64)]) -> Poly {
    Poly::from_terms(p.terms().iter().map(|(m, c)| {
        let mut c = c.clone();
        let mut rest = Vec::with_capacity(m.pairs().len());
        for &(v, e) in m.pairs() {
            match values.iter().find(|x| x.0 == v) {
                Some(&(_, x)) => c *= Q::from_integer(num_traits::pow(BigInt::from(x), e as usize)),
                None => rest.push((v, e)),
            }
        }
        (Monomial::from_pairs(rest), c)
    }))
}

/// For each common variable v, an upper bound on the gcd's degree in v: the degree of
/// the gcd of the images in GF(p)[v] at a random point of the other variables, where
/// both leading coefficients in v survive (else the smaller degree).
fn degree_bounds(a: &Poly, b: &Poly, common: &[Var]) -> Vec<(Var, u32)> {
    let field = Field::new(PRIMES[1]);
    let fallback = || {
        common
            .iter()
            .map(|&v| (v, a.degree(v).min(b.degree(v))))
            .collect()
    };
    let (Some(ra), Some(rb)) = (residues(a, field), residues(b, field)) else {
        return fallback();
    };
    let mut vars = a.var_list();
    vars.extend(b.var_list());
    vars.sort_unstable();
    vars.dedup();
    let mut state = 0x243f_6a88_85a3_08d3_u64;
    let points: Vec<Point> = (0..3)
        .map(|_| {
            let values: Vec<(Var, u64)> = vars
                .iter()
                .map(|&v| {
                    state = state
                        .wrapping_mul(6_364_136_223_846_793_005)
                        .wrapping_add(1_442_695_040_888_963_407);
                    (v, 1 + (state >> 33) % (field.p - 1))
                })
                .collect();
            let value = |w: Var| values.iter().find(|x| x.0 == w).map_or(1, |x| x.1);
            let full = |p: &Poly, r: &[u64]| -> Vec<u64> {
                p.terms()
                    .iter()
                    .zip(r)
                    .map(|((m, _), &c)| {
                        m.pairs()
                            .iter()
                            .fold(c, |t, &(w, e)| field.mul(t, field.pow(value(w), e as u64)))
                    })
                    .collect()
            };
            let (fa, fb) = (full(a, &ra), full(b, &rb));
            Point { values, fa, fb }
        })
        .collect();
    common
        .iter()
        .map(|&v| {
            let (da, db) = (a.degree(v), b.degree(v));
            for pt in &points {
                let x = pt.values.iter().find(|x| x.0 == v).map_or(1, |x| x.1);
                let inv = field.inv(x);
                let (ia, ib) = (
                    image(a, &pt.fa, v, inv, field),
                    image(b, &pt.fb, v, inv, field),
                );
                if ia.len() == da as usize + 1 && ib.len() == db as usize + 1 {
                    return (v, (field.gcd(&ia, &ib).len() - 1) as u32);
                }
            }
            (v, da.min(db))
        })
        .collect()
}

/// A random point and, for each term of the two operands, its value there.
struct Point {
    values: Vec<(Var, u64)>,
    fa: Vec<u64>,
    fb: Vec<u64>,
}

/// The coefficients modulo p; None when p divides a denominator.
fn residues(p: &Poly, field: Field) -> Option<Vec<u64>> {
    p.terms().iter().map(|(_, c)| field.q(c)).collect()
}

/// p in GF(p)[v]: each term's value at the point with v's part taken out again.
fn image(p: &Poly, full: &[u64], v: Var, inv: u64, field: Field) -> Vec<u64> {
    let mut out = vec![0u64; p.degree(v) as usize + 1];
    for ((m, _), &t) in p.terms().iter().zip(full) {
        let e = m.degree(v) as usize;
        let t = if e == 0 {
            t
        } else {
            field.mul(t, field.pow(inv, e as u64))
        };
        out[e] = field.add(out[e], t);
    }
    field.trim(out)
}

/// The gcd by the heuristic, or by pseudo-remainder sequences when it fails.
fn gcd_full(a: &Poly, b: &Poly) -> Poly {
    let (a, b) = (a.primitive(), b.primitive());
    match heu_gcd(&a, &b) {
        Some((h, _, _)) => h.primitive(),
        None => gcd_prs(&a, &b),
    }
}

/// How many evaluation points the heuristic tries at each level.
const HEU_GCD_TRIES: usize = 6;

/// The heuristic gcd of two non-zero polynomials with integer coefficients, with the
/// cofactors: (h, a/h, b/h). None when it finds no gcd it can confirm.
fn heu_gcd(a: &Poly, b: &Poly) -> Option<(Poly, Poly, Poly)> {
    let first = |p: &Poly| {
        p.terms()
            .first()
            .and_then(|(m, _)| m.pairs().first().map(|x| x.0))
    };
    let v = match (first(a), first(b)) {
        (Some(x), Some(y)) => x.min(y),
        (Some(x), None) | (None, Some(x)) => x,
        (None, None) => {
            let (x, y) = (a.as_constant()?.to_integer(), b.as_constant()?.to_integer());
            let g = crate::rational::gcd_big(&x, &y);
            if g.is_zero() {
                return None;
            }
            let q = |n: &BigInt| Poly::constant(Q::from_integer(n / &g));
            return Some((Poly::constant(Q::from_integer(g.clone())), q(&x), q(&y)));
        }
    };
    // integer content common to both
    let g = crate::rational::gcd_big(&integer_content(a), &integer_content(b));
    let (a, b) = (divide_integer(a, &g), divide_integer(b, &g));
    let (na, nb) = (max_norm(&a), max_norm(&b));
    let bound: BigInt = BigInt::from(2) * na.clone().min(nb.clone()) + 29;
    let lead = |p: &Poly, n: &BigInt| n / p.leading_coeff().to_integer().abs();
    let by_size = bound.clone().min(BigInt::from(99) * bound.sqrt());
    let by_lead = BigInt::from(2) * lead(&a, &na).min(lead(&b, &nb)) + 4;
    let mut x = by_size.max(by_lead);
    let scale = |h: Poly| h.scale(&Q::from_integer(g.clone()));
    for _ in 0..HEU_GCD_TRIES {
        let (fa, fb) = (eval_at(&a, v, &x), eval_at(&b, v, &x));
        if !fa.is_zero() && !fb.is_zero() {
            if let Some((h, ca, cb)) = heu_gcd(&fa, &fb) {
                let h = interpolate(&h, &x, v).primitive();
                if let (Some(qa), Some(qb)) = (a.exact_div(&h), b.exact_div(&h)) {
                    return Some((scale(h), qa, qb));
                }
                let ca = interpolate(&ca, &x, v);
                if let Some(h) = a.exact_div(&ca) {
                    if let Some(qb) = b.exact_div(&h) {
                        return Some((scale(h), ca, qb));
                    }
                }
                let cb = interpolate(&cb, &x, v);
                if let Some(h) = b.exact_div(&cb) {
                    if let Some(qa) = a.exact_div(&h) {
                        return Some((scale(h), qa, cb));
                    }
                }
            }
        }
        // the next point, as SymPy: x * 73794 * x^(1/4) / 27011
        x = &x * 73794 * x.sqrt().sqrt() / 27011;
    }
    None
}

/// The gcd of the (integer) coefficients.
fn integer_content(p: &Poly) -> BigInt {
    p.terms().iter().fold(BigInt::zero(), |g, (_, c)| {
        crate::rational::gcd_big(&g, &c.to_integer())
    })
}

fn divide_integer(p: &Poly, g: &BigInt) -> Poly {
    if g.is_one() {
        return p.clone();
    }
    p.scale(&Q::new(BigInt::one(), g.clone()))
}

/// The largest absolute value of a coefficient.
fn max_norm(p: &Poly) -> BigInt {
    p.terms()
        .iter()
        .map(|(_, c)| c.to_integer().abs())
        .max()
        .unwrap_or_default()
}

/// p with v = x.
fn eval_at(p: &Poly, v: Var, x: &BigInt) -> Poly {
    let limbs = x.bits().div_ceil(64).max(1);
    crate::budget::charge((p.len() as u64).saturating_mul(limbs * u64::from(p.degree(v) + 1)));
    let mut powers: Vec<Q> = vec![Q::one()];
    Poly::from_terms(p.terms().iter().map(|(m, c)| {
        let e = m.degree(v) as usize;
        while powers.len() <= e {
            let next = &powers[powers.len() - 1] * &Q::from_integer(x.clone());
            powers.push(next);
        }
        (m.without(v), c * &powers[e])
    }))
}

/// The polynomial in v whose coefficients are the balanced base-x digits of h's
/// coefficients, with a positive leading coefficient.
fn interpolate(h: &Poly, x: &BigInt, v: Var) -> Poly {
    let half = x / 2;
    let mut terms = Vec::new();
    let mut rest: Vec<(Monomial, BigInt)> = h
        .terms()
        .iter()
        .map(|(m, c)| (m.clone(), c.to_integer()))
        .collect();
    let mut i = 0;
    while !rest.is_empty() {
        let vm = Monomial::var(v, i);
        crate::budget::charge(rest.len() as u64 * x.bits().div_ceil(64).max(1));
        let mut next = Vec::with_capacity(rest.len());
        for (m, c) in rest {
            let mut digit = c.mod_floor(x);
            if digit > half {
                digit -= x;
            }
            if !digit.is_zero() {
                terms.push((m.mul(&vm), Q::from_integer(digit.clone())));
            }
            let high = (c - digit) / x;
            if !high.is_zero() {
                next.push((m, high));
            }
        }
        rest = next;
        i += 1;
    }
    let p = Poly::from_terms(terms);
    if p.leading_coeff().is_negative() {
        p.neg()
    } else {
        p
    }
}

/// The gcd by primitive pseudo-remainder sequences, one variable at a time.
fn gcd_prs(a: &Poly, b: &Poly) -> Poly {
    if a.is_constant() || b.is_constant() {
        return Poly::one();
    }
    let (small, large) = if a.len() <= b.len() { (a, b) } else { (b, a) };
    if large.exact_div(small).is_some() {
        return small.primitive();
    }
    let (va, vb) = (a.vars(), b.vars());
    // A variable in one operand only can only be in the gcd through that operand's content in it.
    if let Some(&v) = va.iter().find(|v| !vb.contains(v)) {
        return gcd(&content_in(a, v), b);
    }
    if let Some(&v) = vb.iter().find(|v| !va.contains(v)) {
        return gcd(a, &content_in(b, v));
    }
    let Some(&v) = va.iter().next() else {
        return Poly::one();
    };
    let (ca, cb) = (content_in(a, v), content_in(b, v));
    let pa = a.exact_div(&ca).expect("content divides");
    let pb = b.exact_div(&cb).expect("content divides");
    let c = gcd(&ca, &cb);
    prs(&pa, &pb, v).mul(&c)
}

/// The gcd of the coefficients of p as a polynomial in v.
pub fn content_in(p: &Poly, v: Var) -> Poly {
    let coeffs = p.coefficients_in(v);
    gcd_all(coeffs.iter().filter(|c| !c.is_zero()))
}

fn primitive_in(p: &Poly, v: Var) -> Poly {
    let c = content_in(p, v);
    p.exact_div(&c).expect("content divides").primitive()
}

fn prs(a: &Poly, b: &Poly, v: Var) -> Poly {
    let (mut r0, mut r1) = if a.degree(v) >= b.degree(v) {
        (a.clone(), b.clone())
    } else {
        (b.clone(), a.clone())
    };
    loop {
        let r = pseudo_remainder(&r0, &r1, v);
        if r.is_zero() {
            return primitive_in(&r1, v);
        }
        if r.degree(v) == 0 {
            return Poly::one();
        }
        r0 = r1;
        r1 = primitive_in(&r, v);
    }
}

/// The pseudo-remainder of a by b in the variable v.
pub fn pseudo_remainder(a: &Poly, b: &Poly, v: Var) -> Poly {
    let n = b.degree(v);
    let b_coeffs = b.coefficients_in(v);
    let lead = b_coeffs[n as usize].clone();
    let mut r = a.clone();
    while !r.is_zero() && r.degree(v) >= n {
        let d = r.degree(v);
        let r_lead = r.coefficients_in(v).swap_remove(d as usize);
        let shift = Poly::term(Monomial::var(v, d - n), Q::one());
        r = r.mul(&lead).sub(&b.mul(&r_lead).mul(&shift));
    }
    r
}

/// The least common multiple, primitive up to the operands' contents.
pub fn lcm(a: &Poly, b: &Poly) -> Poly {
    if a.is_one() {
        return b.clone();
    }
    if b.is_one() || a == b {
        return a.clone();
    }
    let g = gcd(a, b);
    a.exact_div(&g).expect("gcd divides").mul(b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const NAMES: [&str; 6] = ["a", "b", "c", "d", "e", "f"];

    /// A random polynomial: up to 5 terms over a..f with small coefficients.
    fn poly() -> impl Strategy<Value = Poly> {
        let term = (
            -6i64..=6,
            proptest::collection::vec((0usize..6, 1u32..=2), 0..3),
        );
        proptest::collection::vec(term, 1..5).prop_map(|terms| {
            Poly::from_terms(terms.into_iter().map(|(c, pairs)| {
                let pairs = pairs
                    .into_iter()
                    .map(|(i, e)| (Var::symbol(NAMES[i]), e))
                    .collect();
                (Monomial::from_pairs(pairs), Q::int(c))
            }))
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// The gcd divides both operands, holds every planted common factor, and agrees
        /// with pseudo-remainder sequences.
        #[test]
        fn gcd_of_products_with_a_common_factor(x in poly(), y in poly(), c in poly()) {
            prop_assume!(!x.is_zero() && !y.is_zero() && !c.is_zero());
            let (a, b) = (x.mul(&c), y.mul(&c));
            let g = gcd(&a, &b);
            prop_assert!(a.exact_div(&g).is_some());
            prop_assert!(b.exact_div(&g).is_some());
            prop_assert!(g.exact_div(&c.primitive()).is_some() || c.is_constant());
            prop_assert_eq!(&g, &g.primitive());
            prop_assert_eq!(g, gcd_prs(&a.primitive(), &b.primitive()).primitive());
        }

        #[test]
        fn heuristic_gcd_returns_cofactors(x in poly(), y in poly(), c in poly()) {
            prop_assume!(!x.is_zero() && !y.is_zero() && !c.is_zero());
            let (a, b) = (x.mul(&c).primitive(), y.mul(&c).primitive());
            if let Some((h, ca, cb)) = heu_gcd(&a, &b) {
                prop_assert_eq!(h.mul(&ca), a);
                prop_assert_eq!(h.mul(&cb), b);
            }
        }
    }

    #[test]
    fn coprime_operands_in_many_variables_need_no_elimination() {
        let p = |s: &[(&str, u32)], c: i64| {
            Poly::term(
                Monomial::from_pairs(s.iter().map(|&(n, e)| (Var::symbol(n), e)).collect()),
                Q::int(c),
            )
        };
        // (s + e + p + h)(3d + j + f + z) and (3g + l + p + a)(v + b + n + w)
        let sum = |names: &[&str], first: i64| {
            names.iter().enumerate().fold(Poly::zero(), |acc, (i, n)| {
                acc.add(&p(&[(n, 1)], if i == 0 { first } else { 1 }))
            })
        };
        let a = sum(&["s", "e", "p", "h"], 1).mul(&sum(&["d", "j", "f", "z"], 3));
        let b = sum(&["g", "l", "p", "a"], 3).mul(&sum(&["v", "b", "n", "w"], 1));
        let bounds = degree_bounds(&a, &b, &[Var::symbol("p")]);
        assert_eq!(bounds, vec![(Var::symbol("p"), 0)]);
        assert!(gcd(&a, &b).is_one());
        let common = sum(&["o", "u", "q", "r"], 3);
        assert_eq!(gcd(&a.mul(&common), &b.mul(&common)), common);
    }
}
