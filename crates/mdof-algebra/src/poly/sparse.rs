//! Sparse multivariate polynomials over Q: a vector of (monomial, coefficient) in
//! descending lexicographic order, so that every polynomial has one form. Addition by
//! merge, multiplication by hash accumulation, exact division, contents.

use super::{q_int, Monomial, Q};
use crate::budget;
use crate::hash::FxBuild;
use crate::var::Var;
use num_bigint::BigInt;
use num_traits::{One, Zero};
use std::cmp::Ordering;
use std::collections::{BTreeMap, BTreeSet, HashMap};

/// A polynomial: terms in descending monomial order, no zero coefficients.
#[derive(Clone, PartialEq, Eq, Hash, Debug, Default)]
pub struct Poly {
    terms: Vec<(Monomial, Q)>,
}

impl Poly {
    /// The zero polynomial (no terms).
    pub fn zero() -> Self {
        Poly { terms: Vec::new() }
    }
    /// The constant 1.
    pub fn one() -> Self {
        Poly::constant(Q::one())
    }
    /// The constant c.
    pub fn constant(c: Q) -> Self {
        if c.is_zero() {
            Poly::zero()
        } else {
            Poly {
                terms: vec![(Monomial::one(), c)],
            }
        }
    }
    /// The integer constant n.
    pub fn int(n: i64) -> Self {
        Poly::constant(q_int(n))
    }
    /// The variable v.
    pub fn var(v: Var) -> Self {
        Poly::term(Monomial::var(v, 1), Q::one())
    }
    /// The single term c * m (zero when c is).
    pub fn term(m: Monomial, c: Q) -> Self {
        if c.is_zero() {
            Poly::zero()
        } else {
            Poly {
                terms: vec![(m, c)],
            }
        }
    }
    /// Builds a polynomial from terms in any order, merging equal monomials.
    pub fn from_terms(terms: impl IntoIterator<Item = (Monomial, Q)>) -> Self {
        let mut terms: Vec<(Monomial, Q)> = terms.into_iter().collect();
        terms.sort_unstable_by(|x, y| y.0.cmp(&x.0));
        let mut out: Vec<(Monomial, Q)> = Vec::with_capacity(terms.len());
        for (m, c) in terms {
            match out.last_mut() {
                Some(last) if last.0 == m => last.1 += c,
                _ => {
                    if out.last().is_some_and(|t| t.1.is_zero()) {
                        out.pop();
                    }
                    out.push((m, c));
                }
            }
        }
        if out.last().is_some_and(|t| t.1.is_zero()) {
            out.pop();
        }
        Poly { terms: out }
    }
    /// The terms, in descending monomial order, no coefficient zero.
    pub fn terms(&self) -> &[(Monomial, Q)] {
        &self.terms
    }
    /// The number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }
    /// Whether there are no terms, i.e. the polynomial is zero.
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }
    /// Whether this is zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// Whether this is the constant 1.
    pub fn is_one(&self) -> bool {
        self.terms.len() == 1 && self.terms[0].0.is_one() && self.terms[0].1.is_one()
    }
    /// The value, when the polynomial is a constant (zero included).
    pub fn as_constant(&self) -> Option<Q> {
        match self.terms.as_slice() {
            [] => Some(Q::zero()),
            [(m, c)] if m.is_one() => Some(c.clone()),
            _ => None,
        }
    }
    /// Whether the polynomial is a constant (zero included).
    pub fn is_constant(&self) -> bool {
        self.as_constant().is_some()
    }
    /// Whether the polynomial is a single term.
    pub fn is_monomial(&self) -> bool {
        self.terms.len() == 1
    }
    /// The first term in the monomial order, if any.
    pub fn leading(&self) -> Option<&(Monomial, Q)> {
        self.terms.first()
    }
    /// The coefficient of the leading term (0 for zero).
    pub fn leading_coeff(&self) -> Q {
        self.terms.first().map_or_else(Q::zero, |t| t.1.clone())
    }
    /// The variables that occur (kernels as variables of their own).
    pub fn vars(&self) -> BTreeSet<Var> {
        self.var_list().into_iter().collect()
    }
    /// The distinct variables, in order.
    pub fn var_list(&self) -> Vec<Var> {
        // few distinct variables among many occurrences: deduplicate by identity first
        let mut seen: Vec<Var> = Vec::new();
        for (m, _) in &self.terms {
            for &(v, _) in m.pairs() {
                if !seen.contains(&v) {
                    seen.push(v);
                }
            }
        }
        seen.sort_unstable();
        seen
    }
    /// Whether v occurs.
    pub fn contains_var(&self, v: Var) -> bool {
        self.terms.iter().any(|(m, _)| m.degree(v) > 0)
    }
    /// The highest power of v.
    pub fn degree(&self, v: Var) -> u32 {
        self.terms
            .iter()
            .map(|(m, _)| m.degree(v))
            .max()
            .unwrap_or(0)
    }
    /// The highest total degree of a term.
    pub fn total_degree(&self) -> u32 {
        self.terms
            .iter()
            .map(|(m, _)| m.total_degree())
            .max()
            .unwrap_or(0)
    }
    /// -self.
    pub fn neg(&self) -> Poly {
        Poly {
            terms: self.terms.iter().map(|(m, c)| (m.clone(), -c)).collect(),
        }
    }
    /// The total size of the coefficients in limbs (at least one per term).
    fn limbs(&self) -> u64 {
        self.terms.iter().map(|(_, c)| c.limbs()).sum()
    }
    /// Charges the work of multiplying every coefficient by one of `k_limbs` limbs.
    fn charge_scaling(&self, k_limbs: u64) {
        if k_limbs > 1 {
            budget::charge(self.limbs().saturating_mul(k_limbs));
        } else {
            budget::charge(self.terms.len() as u64);
        }
    }
    /// k * self.
    pub fn scale(&self, k: &Q) -> Poly {
        if k.is_zero() {
            return Poly::zero();
        }
        self.charge_scaling(k.limbs());
        Poly {
            terms: self.terms.iter().map(|(m, c)| (m.clone(), c * k)).collect(),
        }
    }
    /// k * mono * self.
    pub fn mul_monomial(&self, mono: &Monomial, k: &Q) -> Poly {
        if k.is_zero() {
            return Poly::zero();
        }
        self.charge_scaling(k.limbs());
        Poly {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.mul(mono), c * k))
                .collect(),
        }
    }
    /// self + other.
    pub fn add(&self, other: &Poly) -> Poly {
        self.merge(other, false)
    }
    /// self - other.
    pub fn sub(&self, other: &Poly) -> Poly {
        self.merge(other, true)
    }
    fn merge(&self, other: &Poly, negate: bool) -> Poly {
        let (a, b) = (&self.terms, &other.terms);
        budget::charge((a.len() + b.len()) as u64);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        let sign = |c: &Q| if negate { -c } else { c.clone() };
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                Ordering::Greater => {
                    out.push(a[i].clone());
                    i += 1;
                }
                Ordering::Less => {
                    out.push((b[j].0.clone(), sign(&b[j].1)));
                    j += 1;
                }
                Ordering::Equal => {
                    let c = if negate {
                        &a[i].1 - &b[j].1
                    } else {
                        &a[i].1 + &b[j].1
                    };
                    if !c.is_zero() {
                        out.push((a[i].0.clone(), c));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend(a[i..].iter().cloned());
        out.extend(b[j..].iter().map(|(m, c)| (m.clone(), sign(c))));
        Poly { terms: out }
    }
    /// self * other.
    pub fn mul(&self, other: &Poly) -> Poly {
        if self.is_zero() || other.is_zero() {
            return Poly::zero();
        }
        if self.terms.len() == 1 {
            return other.mul_monomial(&self.terms[0].0, &self.terms[0].1);
        }
        if other.terms.len() == 1 {
            return self.mul_monomial(&other.terms[0].0, &other.terms[0].1);
        }
        // each term product, or each limb product when the coefficients are big
        let products = (self.terms.len() as u64).saturating_mul(other.terms.len() as u64);
        budget::charge(products.max(self.limbs().saturating_mul(other.limbs())));
        let mut acc: HashMap<Monomial, Q, FxBuild> = HashMap::with_capacity_and_hasher(
            self.terms.len() * other.terms.len(),
            FxBuild::default(),
        );
        for (ma, ca) in &self.terms {
            for (mb, cb) in &other.terms {
                let c = ca * cb;
                match acc.entry(ma.mul(mb)) {
                    std::collections::hash_map::Entry::Occupied(mut e) => *e.get_mut() += c,
                    std::collections::hash_map::Entry::Vacant(e) => {
                        e.insert(c);
                    }
                }
            }
        }
        let mut terms: Vec<(Monomial, Q)> = acc.into_iter().filter(|(_, c)| !c.is_zero()).collect();
        terms.sort_unstable_by(|x, y| y.0.cmp(&x.0));
        Poly { terms }
    }
    /// self^n, by repeated squaring.
    pub fn pow(&self, n: u32) -> Poly {
        let mut result = Poly::one();
        let mut base = self.clone();
        let mut n = n;
        while n > 0 {
            if n & 1 == 1 {
                result = result.mul(&base);
            }
            n >>= 1;
            if n > 0 {
                base = base.mul(&base);
            }
        }
        result
    }
    /// self / divisor when the division is exact, else None.
    pub fn exact_div(&self, divisor: &Poly) -> Option<Poly> {
        if divisor.is_zero() {
            return None;
        }
        if self.is_zero() {
            return Some(Poly::zero());
        }
        if divisor.terms.len() == 1 {
            let (dm, dc) = &divisor.terms[0];
            let inv = dc.recip();
            let mut terms = Vec::with_capacity(self.terms.len());
            for (m, c) in &self.terms {
                terms.push((m.div(dm)?, c * &inv));
            }
            return Some(Poly { terms });
        }
        let (lead_m, lead_c) = &divisor.terms[0];
        let lead_inv = lead_c.recip();
        let mut rem: BTreeMap<Monomial, Q> = self.terms.iter().cloned().collect();
        let mut quotient = Vec::new();
        let step = (divisor.terms.len() as u64).saturating_mul(2);
        let divisor_limbs = divisor.limbs();
        while let Some((m, c)) = rem.pop_last() {
            budget::charge(step.max(c.limbs().saturating_mul(divisor_limbs)));
            let qm = m.div(lead_m)?;
            let qc = c * &lead_inv;
            for (dm, dc) in &divisor.terms[1..] {
                let prod = qm.mul(dm);
                let delta = &qc * dc;
                match rem.entry(prod) {
                    std::collections::btree_map::Entry::Occupied(mut e) => {
                        *e.get_mut() -= delta;
                        if e.get().is_zero() {
                            e.remove();
                        }
                    }
                    std::collections::btree_map::Entry::Vacant(e) => {
                        e.insert(-delta);
                    }
                }
            }
            quotient.push((qm, qc));
        }
        Some(Poly { terms: quotient })
    }
    /// The positive rational c such that self / c has coprime integer coefficients.
    pub fn content(&self) -> Q {
        let mut num = BigInt::zero();
        let mut den = BigInt::one();
        for (_, c) in &self.terms {
            num = crate::rational::gcd_big(&num, &c.numer());
            den = crate::rational::lcm_big(&den, &c.denom());
        }
        if num.is_zero() {
            Q::one()
        } else {
            Q::new(num, den)
        }
    }
    /// The greatest monomial dividing every term.
    pub fn monomial_content(&self) -> Monomial {
        let mut it = self.terms.iter();
        let Some((first, _)) = it.next() else {
            return Monomial::one();
        };
        let mut g = first.clone();
        for (m, _) in it {
            if g.is_one() {
                break;
            }
            g = g.gcd(m);
        }
        g
    }
    /// self divided by its content, with positive leading coefficient.
    pub fn primitive(&self) -> Poly {
        if self.is_zero() {
            return Poly::zero();
        }
        let mut c = self.content();
        if self.leading_coeff().is_negative() {
            c = -c;
        }
        self.scale(&c.recip())
    }
    /// Coefficients of self as a polynomial in v: index d holds the coefficient of v^d.
    pub fn coefficients_in(&self, v: Var) -> Vec<Poly> {
        let deg = self.degree(v) as usize;
        let mut buckets: Vec<Vec<(Monomial, Q)>> = vec![Vec::new(); deg + 1];
        for (m, c) in &self.terms {
            buckets[m.degree(v) as usize].push((m.without(v), c.clone()));
        }
        // distinct monomials stay distinct without v: sorting is enough
        buckets
            .into_iter()
            .map(|mut terms| {
                terms.sort_unstable_by(|x, y| y.0.cmp(&x.0));
                Poly { terms }
            })
            .collect()
    }
    /// The leading number of the coefficient of the highest power of v: that of
    /// `coefficients_in(v).pop()`, without building the other coefficients.
    pub fn leading_coeff_in(&self, v: Var) -> Q {
        let deg = self.degree(v);
        self.terms
            .iter()
            .filter(|(m, _)| m.degree(v) == deg)
            .map(|(m, c)| (m.without(v), c))
            .max_by(|x, y| x.0.cmp(&y.0))
            .map_or_else(Q::zero, |(_, c)| c.clone())
    }
    /// Inverse of `coefficients_in`.
    pub fn from_coefficients(coeffs: &[Poly], v: Var) -> Poly {
        let mut terms = Vec::new();
        for (d, c) in coeffs.iter().enumerate() {
            let vm = Monomial::var(v, d as u32);
            for (m, k) in c.terms() {
                terms.push((m.mul(&vm), k.clone()));
            }
        }
        Poly::from_terms(terms)
    }
    /// Partial derivative with respect to v, treating every other variable (kernels too) as independent.
    pub fn derivative(&self, v: Var) -> Poly {
        let mut terms = Vec::new();
        for (m, c) in &self.terms {
            let e = m.degree(v);
            if e > 0 {
                let reduced = Monomial::from_pairs(
                    m.pairs()
                        .iter()
                        .map(|&(w, f)| if w == v { (w, f - 1) } else { (w, f) })
                        .collect(),
                );
                terms.push((reduced, c * q_int(e as i64)));
            }
        }
        Poly::from_terms(terms)
    }
    /// Evaluate exactly, given a rational value for every variable.
    pub fn eval_q(&self, value: &dyn Fn(Var) -> Option<Q>) -> Option<Q> {
        let mut total = Q::zero();
        for (m, c) in &self.terms {
            let mut t = c.clone();
            for &(v, e) in m.pairs() {
                t *= num_traits::pow(value(v)?, e as usize);
            }
            total += t;
        }
        Some(total)
    }
}

use crate::ops::{fold_iterators, forward_assign, forward_binop, forward_neg};
use crate::rational::NonZeroQ;

forward_binop!(Add, add, Poly, Poly, Poly, Poly::add);
forward_binop!(Sub, sub, Poly, Poly, Poly, Poly::sub);
forward_binop!(Mul, mul, Poly, Poly, Poly, Poly::mul);
forward_binop!(Mul, mul, Poly, Q, Poly, Poly::scale);
forward_binop!(Div, div, Poly, NonZeroQ, Poly, |p: &Poly, k: &NonZeroQ| p
    .scale(k.recip().get()));
forward_assign!(AddAssign, add_assign, Poly, Poly, Poly::add);
forward_assign!(SubAssign, sub_assign, Poly, Poly, Poly::sub);
forward_assign!(MulAssign, mul_assign, Poly, Poly, Poly::mul);
forward_assign!(MulAssign, mul_assign, Poly, Q, Poly::scale);
forward_neg!(Poly, Poly::neg);
fold_iterators!(Poly, Poly::zero(), Poly::one(), Poly::add, Poly::mul);

impl From<Q> for Poly {
    fn from(c: Q) -> Poly {
        Poly::constant(c)
    }
}

impl From<i64> for Poly {
    fn from(n: i64) -> Poly {
        Poly::int(n)
    }
}

impl From<Var> for Poly {
    fn from(v: Var) -> Poly {
        Poly::var(v)
    }
}

impl From<Monomial> for Poly {
    fn from(m: Monomial) -> Poly {
        Poly::term(m, Q::one())
    }
}

/// The problem-file syntax, as [`crate::print::poly_text`]: `k1 + k2 - m1*lambda`.
impl std::fmt::Display for Poly {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&crate::print::poly_text(self))
    }
}
