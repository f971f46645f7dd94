//! Kronecker's substitution: the parameters y_1, ..., y_m replaced by integers
//! xi_1 < xi_2 < ... < xi_m so large that a polynomial with degree at most D_i in y_i and
//! coefficients at most C in absolute value is recovered from its value by balanced digits.
//! The value in base xi_m has as digits the values of the coefficients of y_m^k at
//! (xi_1, ..., xi_{m-1}), each less than xi_m / 2 when
//! xi_m > 2 C prod_{i<m} (1 + xi_i + ... + xi_i^D_i); each digit is then written in base
//! xi_{m-1}, and so on down to xi_1 > 2 C. Each xi_i is 1 modulo those before it, so
//! that no two share a factor.

use crate::hash::FxBuild;
use crate::poly::{Monomial, Poly, Q};
use crate::var::Var;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};
use std::collections::HashMap;

/// The integers substituted for the parameters, with the degree bounds they allow.
pub(crate) struct Point {
    vars: Vec<Var>,
    degrees: Vec<u32>,
    values: Vec<BigInt>,
}

use super::padic::charge_product as charge;

impl Point {
    /// The point that recovers polynomials of degree at most `degrees[i]` in `vars[i]`
    /// with coefficients at most `bound` in absolute value.
    pub(crate) fn new(vars: Vec<Var>, degrees: Vec<u32>, bound: &BigInt) -> Point {
        let two_c = BigInt::from(2) * bound;
        let mut product = BigInt::one();
        // the values so far multiplied: each value is 1 modulo the ones before, so that no
        // two share a factor (a shared one would put a content in every image)
        let mut before = BigInt::one();
        let mut values = Vec::with_capacity(vars.len());
        for &d in &degrees {
            let least = &two_c * &product + 1u32;
            let xi = (&least - 1u32).div_ceil(&before) * &before + 1u32;
            before *= &xi;
            // 1 + xi + ... + xi^d
            let mut sum = BigInt::zero();
            for _ in 0..=d {
                sum = sum * &xi + 1u32;
            }
            charge(&sum, &product);
            product *= sum;
            values.push(xi);
        }
        Point {
            vars,
            degrees,
            values,
        }
    }

    /// The coefficients in x (lowest first) of p, whose coefficients are integers, at the
    /// point: the parameters substituted one at a time, terms merged as they go.
    pub(crate) fn eval(&self, p: &Poly, x: Var) -> Vec<BigInt> {
        let m = self.vars.len();
        let index = |v: Var| self.vars.iter().position(|&w| w == v);
        // key: the exponents of the parameters not yet substituted, then that of x
        let mut terms: HashMap<Vec<u32>, BigInt, FxBuild> = HashMap::default();
        for (mono, c) in p.terms() {
            let mut key = vec![0u32; m + 1];
            for &(v, e) in mono.pairs() {
                match index(v) {
                    Some(i) => key[i] = e,
                    None => key[m] = e,
                }
            }
            *terms.entry(key).or_default() += c.to_integer();
        }
        for i in 0..m {
            let mut powers = vec![BigInt::one()];
            let mut next: HashMap<Vec<u32>, BigInt, FxBuild> = HashMap::default();
            for (key, c) in terms {
                let e = key[i] as usize;
                while powers.len() <= e {
                    let last = &powers[powers.len() - 1];
                    charge(last, &self.values[i]);
                    let p = last * &self.values[i];
                    powers.push(p);
                }
                charge(&c, &powers[e]);
                let mut k = key;
                k[i] = 0;
                *next.entry(k).or_default() += c * &powers[e];
            }
            terms = next;
        }
        let n = p.degree(x) as usize;
        let mut out = vec![BigInt::zero(); n + 1];
        for (key, c) in terms {
            out[key[m] as usize] += c;
        }
        out
    }

    /// The polynomial in x and the parameters whose value at the point has these
    /// coefficients in x, if every digit fits the degree bounds.
    pub(crate) fn recover(&self, coeffs: &[BigInt], x: Var) -> Option<Poly> {
        let mut terms = Vec::new();
        for (j, c) in coeffs.iter().enumerate() {
            let mut exps = vec![0u32; self.vars.len()];
            self.digits(c.clone(), self.vars.len(), &mut exps, &mut |e, d| {
                let mut pairs: Vec<(Var, u32)> =
                    self.vars.iter().copied().zip(e.iter().copied()).collect();
                pairs.push((x, j as u32));
                terms.push((Monomial::from_pairs(pairs), Q::from_integer(d)));
            })?;
        }
        Some(Poly::from_terms(terms))
    }

    /// Writes v, the value at xi_1..xi_level of a polynomial in y_1..y_level, as its
    /// terms; None when it needs more digits than the degree bound allows.
    fn digits(
        &self,
        mut v: BigInt,
        level: usize,
        exps: &mut Vec<u32>,
        emit: &mut dyn FnMut(&[u32], BigInt),
    ) -> Option<()> {
        if v.is_zero() {
            return Some(());
        }
        if level == 0 {
            emit(exps, v);
            return Some(());
        }
        let i = level - 1;
        let xi = &self.values[i];
        let half = xi / 2u32;
        for k in 0..=self.degrees[i] {
            if v.is_zero() {
                break;
            }
            charge(&v, xi);
            let mut d = v.mod_floor(xi);
            if d > half {
                d -= xi;
            }
            v = (v - &d) / xi;
            exps[i] = k;
            self.digits(d, i, exps, emit)?;
        }
        exps[i] = 0;
        v.is_zero().then_some(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_polynomial_comes_back_from_its_value() {
        let f: Poly = "3*a^2*b*x - 7*b^3*x^2 + 5 - a*b + 12*a^2*b^3"
            .parse::<crate::RatFunc>()
            .unwrap()
            .num()
            .clone();
        let (a, b, x) = (Var::symbol("a"), Var::symbol("b"), Var::symbol("x"));
        let point = Point::new(vec![a, b], vec![2, 3], &BigInt::from(12));
        let value = point.eval(&f, x);
        assert_eq!(point.recover(&value, x), Some(f.clone()));
        // too low a degree bound: not the polynomial
        let small = Point::new(vec![a, b], vec![1, 3], &BigInt::from(12));
        assert_ne!(small.recover(&small.eval(&f, x), x), Some(f));
    }
}
