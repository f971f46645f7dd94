//! Every factor of degree 1 or 2 of a square-free integer polynomial in one variable, by
//! p-adic lifting. Modulo a good prime p (one dividing neither the leading coefficient nor
//! the discriminant) the polynomial q has roots r_i and irreducible quadratic factors g_j.
//! A factor of degree 1 over Z is `x - r` modulo p for one root; a factor of degree 2 is
//! `(x - r_i)(x - r_k)` for two roots, or one of the g_j. Each root is lifted by Newton's
//! iteration to the p-adic root it belongs to, in Z_p for a root r_i and in the unramified
//! extension Z_p[t]/(t^2 + a t + b) for a quadratic g_j = t^2 + a t + b (where the root and
//! its conjugate give the factor's trace and norm). Lifted until p^k exceeds
//! `2 |lc| (R + 1)^2`, R Cauchy's bound on the roots, the candidates `lc (x - r)`,
//! `lc (x - r)(x - s)` and `lc (x - rho)(x - conj rho)` in symmetric residues hold
//! `lc / lc(f)` times every true factor f exactly; each is made primitive and kept only
//! when it divides q exactly. So none is missed and none is wrong.

use crate::budget;
use crate::galois::{Field, GfPoly, PRIMES};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

/// An integer polynomial, lowest degree first.
pub(crate) type ZPoly = Vec<BigInt>;

/// The irreducible factors over Q of degree 1 and 2 of a square-free q (degree >= 1,
/// integer coefficients, lowest first), primitive with positive leading coefficients,
/// linear ones first, each in increasing order of its coefficients. None when no prime
/// tried is good (q is most likely not square-free).
///
/// Every root is lifted one precision at a time, and the candidates are tried at each:
/// a factor with small coefficients is found long before the bound (early termination),
/// which only the roots that remain unexplained have to reach.
pub(crate) fn small_factors(q: &[BigInt]) -> Option<Vec<ZPoly>> {
    let n = q.len() - 1;
    if n == 0 {
        return Some(Vec::new());
    }
    let reduction = best_reduction(q)?;
    let lc = q[n].clone();
    let r = cauchy_bound(q);
    let bound = BigInt::from(2) * lc.abs() * (&r + 1u32) * (&r + 1u32);
    let p = BigInt::from(reduction.field.p);
    let dq = derivative(q);
    let mut roots: Vec<Root> = reduction
        .roots
        .iter()
        .map(|&r| Root::new(&dq, BigInt::from(r), &p))
        .collect();
    let mut quadratics: Vec<Quadratic> = reduction
        .quadratics
        .iter()
        .map(|g| Quadratic::new(&dq, g, &p))
        .collect();
    let mut m = p;
    let mut out = Vec::new();
    loop {
        let try_monic = |monic: &[BigInt]| candidate(q, monic, &lc, &m);
        roots.retain(|r| match try_monic(&[-r.x.clone(), BigInt::one()]) {
            Some(f) => {
                out.push(f);
                false
            }
            None => true,
        });
        out.extend(pairs(&mut roots, &try_monic));
        quadratics.retain(|g| {
            let (trace, norm) = g.rho.trace_norm();
            match try_monic(&[norm, -trace, BigInt::one()]) {
                Some(f) => {
                    out.push(f);
                    false
                }
                None => true,
            }
        });
        if (roots.is_empty() && quadratics.is_empty()) || m > bound {
            break;
        }
        m = &m * &m;
        roots.iter_mut().for_each(|r| r.step(q, &dq, &m));
        quadratics.iter_mut().for_each(|g| g.step(q, &dq, &m));
    }
    out.sort_by(|a, b| a.len().cmp(&b.len()).then_with(|| a.cmp(b)));
    out.dedup();
    Some(out)
}

/// The quadratic factors `(x - r)(x - s)` of two roots at this precision; the roots of
/// each one found are removed.
fn pairs(roots: &mut Vec<Root>, try_monic: &dyn Fn(&[BigInt]) -> Option<ZPoly>) -> Vec<ZPoly> {
    let mut out = Vec::new();
    let mut used = vec![false; roots.len()];
    for i in 0..roots.len() {
        for k in i + 1..roots.len() {
            if used[i] || used[k] {
                continue;
            }
            let (x, y) = (&roots[i].x, &roots[k].x);
            charge_product(x, y);
            if let Some(f) = try_monic(&[x * y, -(x + y), BigInt::one()]) {
                out.push(f);
                used[i] = true;
                used[k] = true;
            }
        }
    }
    let mut i = 0;
    roots.retain(|_| {
        i += 1;
        !used[i - 1]
    });
    out
}

/// What a good prime says of q: its roots and its irreducible quadratic factors.
struct Small {
    field: Field,
    roots: Vec<u64>,
    quadratics: Vec<GfPoly>,
}

/// Of the first good primes, the one leaving the fewest candidates.
fn best_reduction(q: &[BigInt]) -> Option<Small> {
    let mut best: Option<(usize, Small)> = None;
    let mut good = 0;
    for &p in PRIMES.iter() {
        let field = Field::new(p);
        let fp = field.reduce(q);
        if fp.len() != q.len() {
            continue;
        }
        let fp = field.monic(&fp);
        if !field.coprime(&fp, &field.derivative(&fp)) {
            continue;
        }
        let (linear, quadratic) = field.small_parts(&fp);
        let roots = field.split_linear(&linear);
        let quadratics = field.split_quadratics(&quadratic);
        let r = roots.len();
        let cost = r + r * r.saturating_sub(1) / 2 + quadratics.len();
        if best.as_ref().is_none_or(|b| cost < b.0) {
            best = Some((
                cost,
                Small {
                    field,
                    roots,
                    quadratics,
                },
            ));
        }
        good += 1;
        if good == GOOD_PRIMES || cost == 0 {
            break;
        }
    }
    best.map(|b| b.1)
}

/// How many good primes are compared for the fewest candidates.
const GOOD_PRIMES: usize = 3;

/// 1 + ceil(max |q_i| / |lc|) over the lower coefficients: every complex root has
/// absolute value at most this.
fn cauchy_bound(q: &[BigInt]) -> BigInt {
    let lc = q[q.len() - 1].abs();
    let top = q[..q.len() - 1]
        .iter()
        .map(|c| c.abs())
        .max()
        .unwrap_or_default();
    BigInt::one() + top.div_ceil(&lc)
}

fn derivative(q: &[BigInt]) -> ZPoly {
    q.iter()
        .enumerate()
        .skip(1)
        .map(|(i, c)| c * BigInt::from(i))
        .collect()
}

/// Charges a product (or a division) of two integers: about a unit per 256 products of
/// limbs, so that a unit stays about the time of one term product of small coefficients.
pub(crate) fn charge_product(a: &BigInt, b: &BigInt) {
    budget::charge(1 + a.bits().div_ceil(64) * b.bits().div_ceil(64) / 256);
}

/// q(x) mod m by Horner's rule.
fn eval_mod(q: &[BigInt], x: &BigInt, m: &BigInt) -> BigInt {
    let mut acc = BigInt::zero();
    for c in q.iter().rev() {
        charge_product(m, m);
        charge_product(c, m);
        acc = (acc * x + c).mod_floor(m);
    }
    acc
}

/// The inverse of a unit modulo m.
fn inverse(a: &BigInt, m: &BigInt) -> BigInt {
    let e = a.mod_floor(m).extended_gcd(m);
    debug_assert!(e.gcd.is_one(), "a unit modulo a power of a good prime");
    e.x.mod_floor(m)
}

/// A root of q modulo a power of p, with the inverse of q' there: Newton's iteration
/// doubles the precision, and carries the inverse by its own Newton iteration
/// (y <- y (2 - q'(x) y)) instead of an extended gcd at every step.
struct Root {
    x: BigInt,
    y: BigInt,
}

impl Root {
    fn new(dq: &[BigInt], r: BigInt, p: &BigInt) -> Root {
        let y = inverse(&eval_mod(dq, &r, p), p);
        Root { x: r, y }
    }
    /// From the precision sqrt(m) to m.
    fn step(&mut self, q: &[BigInt], dq: &[BigInt], m: &BigInt) {
        self.x = (&self.x - eval_mod(q, &self.x, m) * &self.y).mod_floor(m);
        let dy = eval_mod(dq, &self.x, m) * &self.y;
        charge_product(&dy, &self.y);
        self.y = (&self.y * (BigInt::from(2) - dy)).mod_floor(m);
    }
}

/// An element a + b t of (Z / m)[t] / (t^2 + g1 t + g0).
#[derive(Clone)]
struct Ext {
    a: BigInt,
    b: BigInt,
    g1: BigInt,
    g0: BigInt,
    m: BigInt,
}

impl Ext {
    fn with(&self, a: BigInt, b: BigInt) -> Ext {
        Ext {
            a: a.mod_floor(&self.m),
            b: b.mod_floor(&self.m),
            ..self.clone()
        }
    }
    fn mul(&self, o: &Ext) -> Ext {
        charge_product(&self.m, &self.m);
        let bd = &self.b * &o.b;
        let a = &self.a * &o.a - &bd * &self.g0;
        let b = &self.a * &o.b + &self.b * &o.a - bd * &self.g1;
        self.with(a, b)
    }
    /// q at this element, by Horner's rule.
    fn eval(&self, q: &[BigInt]) -> Ext {
        let mut acc = self.with(BigInt::zero(), BigInt::zero());
        for c in q.iter().rev() {
            acc = acc.mul(self);
            acc.a = (&acc.a + c).mod_floor(&self.m);
        }
        acc
    }
    /// The norm (this times its conjugate a + b(-g1 - t)), an integer modulo m.
    fn norm(&self) -> BigInt {
        (&self.a * &self.a - &self.g1 * &self.a * &self.b + &self.g0 * &self.b * &self.b)
            .mod_floor(&self.m)
    }
    /// The inverse of a unit: its conjugate over its norm.
    fn inverse(&self) -> Ext {
        let n = inverse(&self.norm(), &self.m);
        let conj = self.with(&self.a - &self.g1 * &self.b, -&self.b);
        conj.mul(&self.with(n, BigInt::zero()))
    }
    /// This plus its conjugate, and this times it.
    fn trace_norm(&self) -> (BigInt, BigInt) {
        let trace = (BigInt::from(2) * &self.a - &self.g1 * &self.b).mod_floor(&self.m);
        (trace, self.norm())
    }
}

/// The root of q in the unramified extension given by the quadratic g (monic modulo p)
/// that is t modulo p, with the inverse of q' there, lifted as a [`Root`] is.
struct Quadratic {
    rho: Ext,
    y: Ext,
}

impl Quadratic {
    fn new(dq: &[BigInt], g: &[u64], p: &BigInt) -> Quadratic {
        let rho = Ext {
            a: BigInt::zero(),
            b: BigInt::one(),
            g1: BigInt::from(g[1]),
            g0: BigInt::from(g[0]),
            m: p.clone(),
        };
        let y = rho.eval(dq).inverse();
        Quadratic { rho, y }
    }
    /// From the precision sqrt(m) to m.
    fn step(&mut self, q: &[BigInt], dq: &[BigInt], m: &BigInt) {
        let rho = Ext {
            m: m.clone(),
            ..self.rho.clone()
        };
        let y = Ext {
            m: m.clone(),
            ..self.y.clone()
        };
        let step = rho.eval(q).mul(&y);
        let rho = rho.with(&rho.a - &step.a, &rho.b - &step.b);
        let dy = rho.eval(dq).mul(&y);
        let y = y.mul(&y.with(BigInt::from(2) - &dy.a, -&dy.b));
        *self = Quadratic { rho, y };
    }
}

/// lc times a monic polynomial modulo m, in symmetric residues and made primitive, when
/// it divides q exactly.
fn candidate(q: &[BigInt], monic: &[BigInt], lc: &BigInt, m: &BigInt) -> Option<ZPoly> {
    let half = m / 2;
    let f: ZPoly = monic
        .iter()
        .map(|c| {
            charge_product(lc, c);
            let r = (lc * c).mod_floor(m);
            if r > half {
                r - m
            } else {
                r
            }
        })
        .collect();
    // f is lc(h) times a factor when q = factor * h: then it divides lc * q, which a
    // check modulo a prime rules out cheaply for all the others
    let field = Field::new(PRIMES[PRIMES.len() - 1]);
    let (fp, qp) = (field.reduce(&f), field.reduce(q));
    let lcp = field.int(lc);
    if fp.len() == f.len() && !field.rem(&qp, &fp).is_empty() && lcp != 0 {
        return None;
    }
    let g = f.iter().fold(BigInt::zero(), |g, c| g.gcd(c));
    if g.is_zero() {
        return None;
    }
    let sign = if f[f.len() - 1].is_negative() { -&g } else { g };
    let f: ZPoly = f.iter().map(|c| c / &sign).collect();
    exact_quotient(q, &f).map(|_| f)
}

/// q / f when f (primitive) divides q over the integers.
pub(crate) fn exact_quotient(q: &[BigInt], f: &[BigInt]) -> Option<ZPoly> {
    let (n, d) = (q.len() - 1, f.len() - 1);
    if n < d {
        return None;
    }
    let mut r = q.to_vec();
    let mut out = vec![BigInt::zero(); n - d + 1];
    for i in (0..=n - d).rev() {
        let (quot, rem) = r[i + d].div_rem(&f[d]);
        if !rem.is_zero() {
            return None;
        }
        for (j, c) in f.iter().enumerate() {
            charge_product(&quot, c);
            r[i + j] -= &quot * c;
        }
        out[i] = quot;
    }
    r.iter().all(Zero::is_zero).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn z(v: &[i64]) -> ZPoly {
        v.iter().map(|&c| BigInt::from(c)).collect()
    }

    fn mul(a: &[BigInt], b: &[BigInt]) -> ZPoly {
        let mut out = vec![BigInt::zero(); a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                out[i + j] += x * y;
            }
        }
        out
    }

    #[test]
    fn finds_linear_real_and_complex_quadratic_factors() {
        // (3x - 2)(x^2 + x + 1)(5x^2 - 7)(x^3 - 2)(2x + 9)
        let parts = [
            z(&[-2, 3]),
            z(&[1, 1, 1]),
            z(&[-7, 0, 5]),
            z(&[-2, 0, 0, 1]),
            z(&[9, 2]),
        ];
        let q = parts.iter().fold(z(&[1]), |acc, f| mul(&acc, f));
        let found = small_factors(&q).unwrap();
        assert_eq!(
            found,
            vec![z(&[-2, 3]), z(&[9, 2]), z(&[-7, 0, 5]), z(&[1, 1, 1])]
        );
    }

    #[test]
    fn large_coefficients_are_lifted_far_enough() {
        let big: BigInt = num_traits::pow(BigInt::from(10), 40) + 7;
        // (big x^2 + 3x - big)(x^3 + x + 1)
        let f = vec![-big.clone(), BigInt::from(3), big.clone()];
        let q = mul(&f, &z(&[1, 1, 0, 1]));
        assert_eq!(small_factors(&q).unwrap(), vec![f]);
        assert!(small_factors(&z(&[1, 1, 0, 1])).unwrap().is_empty());
    }
}
