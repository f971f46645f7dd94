//! Factorisation over Q of a polynomial in one variable whose coefficients are
//! polynomials in the parameters, as far as this course needs: the driver. It takes out
//! the parameter content and the powers of the variable; when a monomial substitution
//! `x = mu*w` makes the polynomial numeric, it factors the numeric polynomial
//! (square-free parts, every rational root, quadratic factors with real roots),
//! otherwise it searches linear factors with parameters (`rational_roots`). Each factor
//! of degree 3 or more left then is searched for every factor of degree 1 or 2 with
//! parameters (`search`, under its own work budget; a cut is `search_cut`). Every
//! factor is confirmed by exact division. Closed-form roots for factors of degree <= 2.

use crate::budget::{self, Budget};
use crate::elementary;
use crate::galois::{GoodPrimes, Reduction};
use crate::gcd::{content_in, gcd_all};
use crate::poly::dense::{self, UPoly};
use crate::poly::{Monomial, Poly, Q};
use crate::ratfunc::RatFunc;
use crate::rational::NonZeroQ;
use crate::rational_roots::{self, parametric_linear_factors};
use crate::rootisolation::{convergents, real_roots};
use crate::search;
use crate::sqfree::square_free;
use crate::var::Var;
use num_bigint::BigInt;
use num_traits::Signed;
use std::collections::BTreeMap;

/// One factor of a factorisation, with its multiplicity.
#[derive(Clone, Debug, PartialEq)]
pub struct Factor {
    /// The factor: primitive, with a positive leading coefficient in the variable.
    pub poly: Poly,
    /// Its power in the product.
    pub multiplicity: u32,
    /// Proven irreducible over Q(parameters): degree 1, a numeric polynomial of degree 2
    /// or 3 without rational roots, or a quadratic whose discriminant is proven not a
    /// square (by its value modulo a prime at a point).
    pub irreducible: bool,
}

/// A polynomial in one variable as content times powers of factors.
#[derive(Clone, Debug, PartialEq)]
pub struct Factorisation {
    /// The variable factored in.
    pub var: Var,
    /// The part free of the variable: sign, number and parameter content.
    pub content: RatFunc,
    /// The factors that involve the variable.
    pub factors: Vec<Factor>,
    /// The search for factors of degree 1 and 2 in a larger factor was stopped by its work
    /// budget ([`SEARCH_WORK`]): such a factor may have been missed.
    pub search_cut: bool,
}

impl Factorisation {
    /// The product again (equal to the input).
    pub fn expand(&self) -> RatFunc {
        let mut p = Poly::one();
        for f in &self.factors {
            p = p.mul(&f.poly.pow(f.multiplicity));
        }
        RatFunc::from(p).mul(&self.content)
    }

    /// Whether every factor is proven irreducible.
    pub fn complete(&self) -> bool {
        self.factors.iter().all(|f| f.irreducible)
    }

    /// Closed-form roots of the factors of degree <= 2, with their multiplicities.
    pub fn exact_roots(&self) -> Vec<(RatFunc, u32)> {
        let mut roots = Vec::new();
        for f in &self.factors {
            let c = f.poly.coefficients_in(self.var);
            let rf = |i: usize| RatFunc::from(c[i].clone());
            match c.len() - 1 {
                1 => roots.push((rf(0).neg().div(&rf(1)).expect("degree 1"), f.multiplicity)),
                2 => {
                    let (a, b, cc) = (rf(2), rf(1), rf(0));
                    let disc = b.mul(&b).sub(&a.mul(&cc).scale(&Q::from_integer(4.into())));
                    let root = elementary::sqrt(&disc);
                    let two_a = a.scale(&Q::from_integer(2.into()));
                    for r in [b.neg().sub(&root), b.neg().add(&root)] {
                        roots.push((r.div(&two_a).expect("degree 2"), f.multiplicity));
                    }
                }
                _ => {}
            }
        }
        roots
    }

    /// Degrees of factors left without closed-form roots.
    pub fn unsolved_degree(&self) -> u32 {
        self.factors
            .iter()
            .map(|f| f.poly.degree(self.var))
            .filter(|&d| d > 2)
            .sum()
    }
}

/// Factor f (a rational function whose denominator is free of x) in the variable x.
pub fn factor(f: &RatFunc, x: Var) -> Factorisation {
    factor_with_search(f, x, SEARCH_WORK)
}

/// [`factor`], with this work budget (instead of [`SEARCH_WORK`]) for the search for
/// factors of degree 1 and 2 in each larger factor.
pub fn factor_with_search(f: &RatFunc, x: Var, search_work: u64) -> Factorisation {
    let num = f.num();
    let den = RatFunc::from(f.den().clone());
    if num.is_zero() || !num.contains_var(x) {
        return Factorisation {
            var: x,
            content: f.clone(),
            factors: Vec::new(),
            search_cut: false,
        };
    }
    let coeffs = num.coefficients_in(x);
    let lowest = coeffs.iter().position(|c| !c.is_zero()).unwrap_or(0) as u32;
    let g = gcd_all(coeffs.iter().filter(|c| !c.is_zero()));
    let shift = Poly::term(Monomial::var(x, lowest), Q::one());
    let mut rest = num.exact_div(&g.mul(&shift)).expect("content divides");
    let mut scalar = normalise_in(&mut rest, x);
    let mut factors = Vec::new();
    if lowest > 0 {
        factors.push(Factor {
            poly: Poly::var(x),
            multiplicity: lowest,
            irreducible: true,
        });
    }
    if rest.degree(x) > 0 {
        let found = factor_primitive(&rest, x);
        if matches!(found.as_slice(), [f] if f.multiplicity == 1 && f.poly == rest) {
            // rest itself: the product is rest
            factors.extend(found);
        } else if let Some(ratio) = ratio_to(&found, &rest) {
            scalar *= ratio;
            factors.extend(found);
        } else {
            factors.push(Factor {
                poly: rest.clone(),
                multiplicity: 1,
                irreducible: false,
            });
        }
    }
    let mut search_cut = false;
    // factor_primitive has tried the certificate on rest
    let tried = (rest.degree(x) >= 3).then_some(&rest);
    let factors =
        complete_small_factors(factors, x, search_work, tried, &mut scalar, &mut search_cut);
    let factors = split_rational_quadratics(factors, x, &mut scalar);
    let content = RatFunc::from(g.scale(&scalar))
        .div(&den)
        .expect("denominator");
    Factorisation {
        var: x,
        content,
        factors,
        search_cut,
    }
}

/// The number r with r times the product of the factors equal to p, when there is one.
fn ratio_to(found: &[Factor], p: &Poly) -> Option<Q> {
    let mut product = Poly::one();
    for f in found {
        product = product.mul(&f.poly.pow(f.multiplicity));
    }
    let ratio = p
        .leading_coeff()
        .checked_div(&product.leading_coeff())
        .expect("a product of factors is not zero");
    (product.scale(&ratio) == *p).then_some(ratio)
}

/// The work budget of the search for factors of degree 1 and 2 in one factor of degree 3
/// or more that the rules above left unsplit (at most half of what the caller's budget has
/// left).
pub const SEARCH_WORK: u64 = 400_000;

/// Each factor of degree >= 3 not proven irreducible, certified irreducible by its images
/// (unless it is `tried`, the polynomial whose certificate already failed) or searched for
/// factors of degree 1 and 2 (`search`): replaced by those found and what is left. A search stopped by its
/// budget leaves its factor as it was and sets `cut`.
fn complete_small_factors(
    factors: Vec<Factor>,
    x: Var,
    work: u64,
    tried: Option<&Poly>,
    scalar: &mut Q,
    cut: &mut bool,
) -> Vec<Factor> {
    let mut out = Vec::new();
    for f in factors {
        if f.irreducible || f.poly.degree(x) < 3 {
            out.push(f);
            continue;
        }
        if tried != Some(&f.poly) && search::irreducible(&f.poly, x) {
            out.push(Factor {
                irreducible: true,
                ..f
            });
            continue;
        }
        // at most half of what the caller has left, so that a search cut leaves enough
        // for the rest of the caller's stage
        let work = budget::remaining().map_or(work, |left| work.min(left / 2));
        let found = match budget::run(Budget::work(work), || search::small_factors(&f.poly, x)) {
            Ok(found) if !found.factors.is_empty() => found,
            Ok(_) => {
                out.push(f);
                continue;
            }
            Err(_) => {
                *cut = true;
                out.push(f);
                continue;
            }
        };
        let mut parts: Vec<Factor> = found
            .factors
            .into_iter()
            .map(|(poly, mult, irreducible)| Factor {
                irreducible: irreducible || poly.degree(x) == 1,
                poly,
                multiplicity: mult,
            })
            .collect();
        for (poly, mult) in found.rest {
            parts.push(Factor {
                poly,
                multiplicity: mult,
                irreducible: false,
            });
        }
        let mut product = Poly::one();
        for p in &parts {
            product = product.mul(&p.poly.pow(p.multiplicity));
        }
        let ratio = f
            .poly
            .leading_coeff()
            .checked_div(&product.leading_coeff())
            .expect("a product of factors is not zero");
        if product.scale(&ratio) != f.poly {
            // cannot happen: every factor divided exactly
            out.push(f);
            continue;
        }
        *scalar *= num_traits::pow(ratio, f.multiplicity as usize);
        out.extend(parts.into_iter().map(|p| Factor {
            multiplicity: p.multiplicity * f.multiplicity,
            ..p
        }));
    }
    out
}

/// A quadratic factor whose discriminant is a perfect square splits into two linear ones.
fn split_rational_quadratics(factors: Vec<Factor>, x: Var, scalar: &mut Q) -> Vec<Factor> {
    let mut out = Vec::new();
    for f in factors {
        if f.poly.degree(x) != 2 {
            out.push(f);
            continue;
        }
        let single = Factorisation {
            var: x,
            content: RatFunc::one(),
            factors: vec![Factor {
                multiplicity: 1,
                ..f.clone()
            }],
            search_cut: false,
        };
        let roots = single.exact_roots();
        let rational = roots.iter().all(|(r, _)| {
            !r.vars().iter().any(|v| {
                v.as_kernel()
                    .is_some_and(|k| k.func == crate::var::Func::Sqrt)
            })
        });
        if !rational {
            out.push(f);
            continue;
        }
        let mut product = Poly::one();
        let mut linear = Vec::new();
        for (r, _) in roots {
            // x - num/den  ~  den*x - num
            let mut lin = Poly::var(x).mul(r.den()).sub(r.num());
            let c = content_in(&lin, x);
            lin = lin.exact_div(&c).expect("content divides");
            normalise_in(&mut lin, x);
            product = product.mul(&lin);
            linear.push(lin);
        }
        let ratio = f
            .poly
            .leading_coeff()
            .checked_div(&product.leading_coeff())
            .expect("a product of factors is not zero");
        if product.scale(&ratio) != f.poly {
            out.push(f);
            continue;
        }
        *scalar *= num_traits::pow(ratio, f.multiplicity as usize);
        if linear[0] == linear[1] {
            out.push(Factor {
                poly: linear.swap_remove(0),
                multiplicity: 2 * f.multiplicity,
                irreducible: true,
            });
        } else {
            for l in linear {
                out.push(Factor {
                    poly: l,
                    multiplicity: f.multiplicity,
                    irreducible: true,
                });
            }
        }
    }
    out
}

/// Make p primitive with positive leading coefficient in x; returns the removed scalar.
pub(crate) fn normalise_in(p: &mut Poly, x: Var) -> Q {
    let mut c = p.content();
    if p.leading_coeff_in(x).is_negative() {
        c = -c;
    }
    *p = p.scale(&c.recip());
    c
}

/// Factors of a polynomial with no content in x and no power of x.
fn factor_primitive(p: &Poly, x: Var) -> Vec<Factor> {
    let d = p.degree(x);
    let unfactored = || {
        vec![Factor {
            poly: p.clone(),
            multiplicity: 1,
            irreducible: d == 1,
        }]
    };
    if d == 1 {
        return unfactored();
    }
    if search::irreducible(p, x) {
        return vec![Factor {
            poly: p.clone(),
            multiplicity: 1,
            irreducible: true,
        }];
    }
    let Some((numeric, n_mono, d_mono)) = numeric_form(p, x) else {
        return parametric_linear_factors(p, x);
    };
    // p(x) is a monomial times numeric(x/w) * w^d with w = N/D
    let mut out = Vec::new();
    for (u, mult, irreducible) in factor_numeric(&numeric) {
        let k = u.len() - 1;
        let mut terms = Vec::new();
        for (l, c) in u.iter().enumerate() {
            if c.is_zero() {
                continue;
            }
            let m = Monomial::var(x, l as u32)
                .mul(&n_mono.pow((k - l) as u32))
                .mul(&d_mono.pow(l as u32));
            terms.push((m, c.clone()));
        }
        let mut poly = Poly::from_terms(terms);
        let cont = content_in(&poly, x);
        poly = poly.exact_div(&cont).expect("content divides");
        normalise_in(&mut poly, x);
        out.push(Factor {
            poly,
            multiplicity: mult,
            irreducible,
        });
    }
    out
}

/// When every coefficient of x^j is a single term a_j * m_j with m_j = m_d * w^(d-j)
/// for one Laurent monomial w = N/D: the numeric polynomial sum a_j mu^j, N and D.
fn numeric_form(p: &Poly, x: Var) -> Option<(Vec<Q>, Monomial, Monomial)> {
    let coeffs = p.coefficients_in(x);
    let d = coeffs.len() - 1;
    let mut numeric = vec![Q::zero(); d + 1];
    let exps = |m: &Monomial| -> BTreeMap<Var, i64> {
        m.pairs().iter().map(|&(v, e)| (v, e as i64)).collect()
    };
    let (lead_m, lead_c) = coeffs[d].terms().first()?.clone();
    let lead_c = NonZeroQ::new(lead_c).expect("polynomials hold no zero coefficient");
    if coeffs[d].len() != 1 {
        return None;
    }
    let lead_e = exps(&lead_m);
    let mut w: Option<BTreeMap<Var, i64>> = None;
    for (j, c) in coeffs.iter().enumerate() {
        if c.is_zero() {
            continue;
        }
        if c.len() != 1 {
            return None;
        }
        let (m, a) = &c.terms()[0];
        numeric[j] = a / &lead_c;
        if j == d {
            continue;
        }
        let e = exps(m);
        let step = (d - j) as i64;
        let mut cand = BTreeMap::new();
        for v in lead_e.keys().chain(e.keys()) {
            let diff = e.get(v).copied().unwrap_or(0) - lead_e.get(v).copied().unwrap_or(0);
            if diff % step != 0 {
                return None;
            }
            if diff != 0 {
                cand.insert(*v, diff / step);
            }
        }
        match &w {
            None => w = Some(cand),
            Some(prev) if *prev == cand => {}
            Some(_) => return None,
        }
    }
    let w = w.unwrap_or_default();
    let n_mono = Monomial::from_pairs(
        w.iter()
            .filter(|e| *e.1 > 0)
            .map(|(&v, &e)| (v, e as u32))
            .collect(),
    );
    let d_mono = Monomial::from_pairs(
        w.iter()
            .filter(|e| *e.1 < 0)
            .map(|(&v, &e)| (v, (-e) as u32))
            .collect(),
    );
    Some((numeric, n_mono, d_mono))
}

/// Rational roots and quadratic factors are searched with denominators up to this bound
/// (the leading coefficient's, when it is smaller): the isolating intervals are refined
/// until one rational of that size at most can lie in each.
pub const MAX_DENOMINATOR: i64 = 1_000_000_000;

/// Factor a numeric polynomial over Q: (factor, multiplicity, proven irreducible).
pub(crate) fn factor_numeric(p: &UPoly) -> Vec<(UPoly, u32, bool)> {
    let p = dense::primitive(&dense::trim(p.clone()));
    if dense::degree(&p) == 0 {
        return Vec::new();
    }
    // a good prime proves p square-free; without one, Yun's decomposition
    let mut primes = GoodPrimes::new(dense::integer_coefficients(&p), dense::degree(&p) >= 4);
    let parts: Vec<(UPoly, u32, GoodPrimes, Option<Reduction>)> = match primes.next() {
        Some(first) => vec![(p, 1, primes, Some(first))],
        None => square_free(&p)
            .into_iter()
            .map(|(sf, mult)| {
                let sf = dense::primitive(&sf);
                let mut primes =
                    GoodPrimes::new(dense::integer_coefficients(&sf), dense::degree(&sf) >= 4);
                let first = primes.next();
                (sf, mult, primes, first)
            })
            .collect(),
    };
    let mut out = Vec::new();
    for (sf, mult, primes, first) in parts {
        let mut rest = sf;
        let (roots, complete) = match &first {
            Some(red) => (
                rational_roots::rational_roots(&dense::integer_coefficients(&rest), red),
                true,
            ),
            None => rational_roots::by_isolation(&rest),
        };
        for c in &roots {
            let linear = dense::primitive(&vec![-c.clone(), Q::one()]);
            rest = dense::divrem(&rest, &linear).0;
            out.push((linear, mult, true));
        }
        // no quadratic factor when, modulo a good prime, what is left has at most one
        // linear and no irreducible quadratic factor
        let found = roots.len();
        let mut no_quadratic = dense::degree(&rest) < 4
            || first
                .into_iter()
                .chain(primes.take(QUADRATIC_PRIMES))
                .any(|r| r.roots.len() - found <= 1 && r.quadratics == 0);
        while !no_quadratic && dense::degree(&rest) >= 4 {
            match quadratic_factor(&rest) {
                Some(q) => {
                    rest = dense::primitive(&dense::divrem(&rest, &q).0);
                    out.push((q, mult, true));
                    no_quadratic = dense::degree(&rest) < 4 || no_quadratic_factor(&rest);
                }
                None => break,
            }
        }
        if dense::degree(&rest) > 0 {
            let d = dense::degree(&rest);
            out.push((dense::primitive(&rest), mult, d <= 3 && complete));
        }
    }
    out
}

/// Whether some good prime proves that p, square-free without rational roots, has no
/// quadratic factor: modulo it p has at most one linear and no quadratic factor.
fn no_quadratic_factor(p: &UPoly) -> bool {
    GoodPrimes::new(dense::integer_coefficients(p), true)
        .take(QUADRATIC_PRIMES + 1)
        .any(|r| r.roots.len() <= 1 && r.quadratics == 0)
}

/// How many more good primes may try to rule quadratic factors out.
const QUADRATIC_PRIMES: usize = 7;

/// A quadratic factor with rational coefficients, from pairs of real roots.
fn quadratic_factor(p: &UPoly) -> Option<UPoly> {
    let lead = p[dense::degree(p)]
        .numer()
        .abs()
        .min(BigInt::from(MAX_DENOMINATOR));
    let lead_q = Q::from_integer(lead.clone());
    let lead_nz = NonZeroQ::new(lead_q.clone()).expect("a leading coefficient is not zero");
    let bound = Q::one()
        + p.iter()
            .map(|c| c.abs() / &lead_nz)
            .fold(Q::zero(), |m, c| if c > m { c } else { m });
    let four = Q::from_integer(4.into());
    let eps = (&four * &lead_q * &lead_q * (&bound * Q::from_integer(2.into()) + Q::one())).recip();
    let roots = real_roots(p, &eps);
    let half = Q::new(1.into(), 2.into());
    let mids: Vec<Q> = roots.iter().map(|(a, b)| (a + b) * &half).collect();
    for i in 0..mids.len() {
        for j in i + 1..mids.len() {
            let s = &mids[i] + &mids[j];
            let prod = &mids[i] * &mids[j];
            for sc in convergents(&s, &lead) {
                if (&sc - &s).abs() > &eps * &four {
                    continue;
                }
                for pc in convergents(&prod, &lead) {
                    if (&pc - &prod).abs() > &eps * &four * (&bound + Q::one()) {
                        continue;
                    }
                    let q = dense::primitive(&vec![pc.clone(), -sc.clone(), Q::one()]);
                    let (_, r) = dense::divrem(p, &q);
                    if dense::is_zero(&r) {
                        return Some(q);
                    }
                }
            }
        }
    }
    None
}

/// Numeric polynomial helpers for tests and other layers.
pub fn numeric_factors(coeffs: &[Q]) -> Vec<(Vec<Q>, u32, bool)> {
    factor_numeric(&coeffs.to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> Q {
        Q::from_integer(n.into())
    }

    #[test]
    fn numeric_cubic_splits_into_linear_and_quadratic() {
        // (1 - mu)(4 mu^2 - 10 mu + 1) = -4 mu^3 + 14 mu^2 - 11 mu + 1
        let f = factor_numeric(&vec![q(1), q(-11), q(14), q(-4)]);
        let shapes: Vec<(usize, bool)> = f.iter().map(|(u, _, irr)| (u.len() - 1, *irr)).collect();
        assert_eq!(shapes, vec![(1, true), (2, true)]);
        assert_eq!(f[0].0, vec![q(-1), q(1)]);
        assert_eq!(f[1].0, vec![q(1), q(-10), q(4)]);
    }

    #[test]
    fn quartic_without_rational_roots_splits_into_quadratics() {
        // (mu^2 - 2)(mu^2 - 3 mu + 1)
        let p = dense::mul(&vec![q(-2), q(0), q(1)], &vec![q(1), q(-3), q(1)]);
        let f = factor_numeric(&p);
        assert_eq!(f.len(), 2);
        assert!(f.iter().all(|(u, m, irr)| u.len() == 3 && *m == 1 && *irr));
        let product = dense::mul(&f[0].0, &f[1].0);
        assert_eq!(product, p);
    }

    #[test]
    fn repeated_roots_keep_their_multiplicity() {
        // (2 mu - 1)^2 (mu + 3)
        let p = dense::mul(
            &dense::mul(&vec![q(-1), q(2)], &vec![q(-1), q(2)]),
            &vec![q(3), q(1)],
        );
        let mut f = factor_numeric(&p);
        f.sort_by_key(|x| x.1);
        assert_eq!(f[0], (vec![q(3), q(1)], 1, true));
        assert_eq!(f[1], (vec![q(-1), q(2)], 2, true));
    }

    #[test]
    fn irreducible_cubic_stays_a_cubic() {
        let f = factor_numeric(&vec![q(-2), q(0), q(0), q(1)]);
        assert_eq!(f, vec![(vec![q(-2), q(0), q(0), q(1)], 1, true)]);
    }
}
