//! Dense univariate polynomials over a prime field GF(p), p < 2^31, lowest degree
//! first and without trailing zeros (the zero polynomial is empty). They carry the
//! modular tests of factorisation: square-freeness, the number of linear and quadratic
//! factors, and the roots that are lifted p-adically to rational roots. A modular fact
//! proves something over Q only for a prime that divides no leading coefficient, which
//! the callers check.

use crate::rational::Q;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::ToPrimitive;

/// Primes just below 2^31, tried in order.
pub(crate) const PRIMES: [u64; 16] = [
    2147483647, 2147483629, 2147483587, 2147483579, 2147483563, 2147483549, 2147483543, 2147483497,
    2147483489, 2147483477, 2147483423, 2147483399, 2147483353, 2147483323, 2147483269, 2147483249,
];

/// A polynomial over GF(p).
pub(crate) type GfPoly = Vec<u64>;

/// Arithmetic modulo one prime.
#[derive(Copy, Clone, Debug)]
pub(crate) struct Field {
    pub p: u64,
}

impl Field {
    pub fn new(p: u64) -> Self {
        debug_assert!(p > 2 && p < 1 << 31);
        Field { p }
    }

    pub fn mul(self, a: u64, b: u64) -> u64 {
        a * b % self.p
    }
    pub fn add(self, a: u64, b: u64) -> u64 {
        let s = a + b;
        if s >= self.p {
            s - self.p
        } else {
            s
        }
    }
    pub fn sub(self, a: u64, b: u64) -> u64 {
        if a >= b {
            a - b
        } else {
            a + self.p - b
        }
    }
    pub fn neg(self, a: u64) -> u64 {
        if a == 0 {
            0
        } else {
            self.p - a
        }
    }
    pub fn pow(self, mut a: u64, mut e: u64) -> u64 {
        let mut r = 1;
        while e > 0 {
            if e & 1 == 1 {
                r = self.mul(r, a);
            }
            a = self.mul(a, a);
            e >>= 1;
        }
        r
    }
    /// The inverse of a non-zero element (extended Euclid).
    pub fn inv(self, a: u64) -> u64 {
        debug_assert!(a % self.p != 0);
        let (mut r0, mut r1) = (self.p as i64, (a % self.p) as i64);
        let (mut t0, mut t1) = (0i64, 1i64);
        while r1 != 0 {
            let q = r0 / r1;
            (r0, r1) = (r1, r0 - q * r1);
            (t0, t1) = (t1, t0 - q * t1);
        }
        t0.rem_euclid(self.p as i64) as u64
    }

    /// An integer reduced into [0, p).
    pub fn int(self, n: &BigInt) -> u64 {
        n.mod_floor(&BigInt::from(self.p))
            .to_u64()
            .expect("a residue is below p")
    }
    /// A rational reduced into [0, p); None when p divides its denominator.
    pub fn q(self, q: &Q) -> Option<u64> {
        if let Some((n, d)) = q.as_small() {
            let p = self.p as i64;
            let n = n.rem_euclid(p) as u64;
            return match d {
                1 => Some(n),
                _ => {
                    let d = d.rem_euclid(p) as u64;
                    (d != 0).then(|| self.mul(n, self.inv(d)))
                }
            };
        }
        let d = self.int(&q.denom());
        if d == 0 {
            return None;
        }
        Some(self.mul(self.int(&q.numer()), self.inv(d)))
    }
    pub fn trim(self, mut a: GfPoly) -> GfPoly {
        while a.last() == Some(&0) {
            a.pop();
        }
        a
    }

    pub fn reduce(self, coeffs: &[BigInt]) -> GfPoly {
        self.trim(coeffs.iter().map(|c| self.int(c)).collect())
    }

    pub fn sub_poly(self, a: &[u64], b: &[u64]) -> GfPoly {
        let n = a.len().max(b.len());
        let at = |v: &[u64], i: usize| v.get(i).copied().unwrap_or(0);
        self.trim((0..n).map(|i| self.sub(at(a, i), at(b, i))).collect())
    }

    pub fn mul_poly(self, a: &[u64], b: &[u64]) -> GfPoly {
        if a.is_empty() || b.is_empty() {
            return Vec::new();
        }
        crate::budget::charge((a.len() * b.len()) as u64 / 4 + 1);
        let mut acc = vec![0u128; a.len() + b.len() - 1];
        for (i, &x) in a.iter().enumerate() {
            if x == 0 {
                continue;
            }
            for (j, &y) in b.iter().enumerate() {
                acc[i + j] += (x * y) as u128;
            }
        }
        let p = self.p as u128;
        self.trim(acc.into_iter().map(|c| (c % p) as u64).collect())
    }

    /// The monic multiple of a non-zero polynomial.
    pub fn monic(self, a: &[u64]) -> GfPoly {
        match a.last() {
            None => Vec::new(),
            Some(&l) => {
                let inv = self.inv(l);
                a.iter().map(|&c| self.mul(c, inv)).collect()
            }
        }
    }

    /// Quotient and remainder by a non-zero divisor.
    pub fn divrem(self, a: &[u64], b: &[u64]) -> (GfPoly, GfPoly) {
        let n = b.len() - 1;
        if a.len() <= n {
            return (Vec::new(), a.to_vec());
        }
        crate::budget::charge(((a.len() - n) * b.len()) as u64 / 4 + 1);
        let lead_inv = self.inv(b[n]);
        let p = self.p as u128;
        // remainders accumulate unreduced: each gets fewer than a.len() products < 2^62
        let mut r: Vec<u128> = a.iter().map(|&c| c as u128).collect();
        let mut q = vec![0u64; a.len() - n];
        for i in (n..a.len()).rev() {
            let c = self.mul((r[i] % p) as u64, lead_inv);
            q[i - n] = c;
            if c == 0 {
                continue;
            }
            let neg = self.p - c;
            for (j, &bj) in b[..n].iter().enumerate() {
                r[i - n + j] += (neg * bj) as u128;
            }
        }
        let rem = self.trim(r[..n].iter().map(|&c| (c % p) as u64).collect());
        (self.trim(q), rem)
    }

    pub fn rem(self, a: &[u64], b: &[u64]) -> GfPoly {
        self.divrem(a, b).1
    }

    /// Whether two non-zero polynomials have no common factor (Euclid, stopped at the
    /// first constant remainder).
    pub fn coprime(self, a: &[u64], b: &[u64]) -> bool {
        let (mut x, mut y) = (a.to_vec(), b.to_vec());
        while y.len() > 1 {
            let r = self.rem(&x, &y);
            x = y;
            y = r;
        }
        !y.is_empty()
    }

    /// The monic greatest common divisor (empty when both are zero).
    pub fn gcd(self, a: &[u64], b: &[u64]) -> GfPoly {
        let (mut x, mut y) = (a.to_vec(), b.to_vec());
        while !y.is_empty() {
            let r = self.rem(&x, &y);
            x = y;
            y = r;
        }
        self.monic(&x)
    }

    pub fn derivative(self, a: &[u64]) -> GfPoly {
        self.trim(
            a.iter()
                .enumerate()
                .skip(1)
                .map(|(i, &c)| self.mul(c, i as u64 % self.p))
                .collect(),
        )
    }

    /// base^e modulo a monic m of degree >= 1.
    pub fn powmod(self, base: &[u64], mut e: u64, m: &[u64]) -> GfPoly {
        let mut result = vec![1];
        let mut b = self.rem(base, m);
        while e > 0 {
            if e & 1 == 1 {
                result = self.rem(&self.mul_poly(&result, &b), m);
            }
            e >>= 1;
            if e > 0 {
                b = self.rem(&self.mul_poly(&b, &b), m);
            }
        }
        result
    }

    #[cfg(test)]
    pub fn eval(self, a: &[u64], x: u64) -> u64 {
        a.iter()
            .rev()
            .fold(0, |acc, &c| self.add(self.mul(acc, x), c))
    }

    /// The distinct roots of a monic polynomial that is a product of distinct linear
    /// factors (Cantor–Zassenhaus splitting with x + 1, x + 2, ...).
    pub fn split_linear(self, g: &[u64]) -> Vec<u64> {
        match g.len() {
            0 | 1 => Vec::new(),
            2 => vec![self.neg(g[0])],
            _ => {
                for a in 1..self.p {
                    let h = self.powmod(&[a, 1], (self.p - 1) / 2, g);
                    let d = self.gcd(&self.sub_poly(&h, &[1]), g);
                    if d.len() > 1 && d.len() < g.len() {
                        let (other, _) = self.divrem(g, &d);
                        let mut roots = self.split_linear(&d);
                        roots.extend(self.split_linear(&self.monic(&other)));
                        return roots;
                    }
                }
                unreachable!("some shift splits a product of distinct linear factors")
            }
        }
    }

    /// The monic irreducible quadratic factors of a monic polynomial that is a product of
    /// distinct irreducible quadratics (Cantor–Zassenhaus: the gcd with
    /// (x + a)^((p^2 - 1)/2) - 1 for a = 0, 1, ... splits it).
    pub fn split_quadratics(self, g: &[u64]) -> Vec<GfPoly> {
        match g.len() {
            0..=2 => Vec::new(),
            3 => vec![g.to_vec()],
            _ => {
                let e = (self.p * self.p - 1) / 2;
                for a in 0..self.p {
                    let h = self.powmod(&[a, 1], e, g);
                    let d = self.gcd(&self.sub_poly(&h, &[1]), g);
                    if d.len() > 1 && d.len() < g.len() {
                        let (other, _) = self.divrem(g, &d);
                        let mut out = self.split_quadratics(&d);
                        out.extend(self.split_quadratics(&self.monic(&other)));
                        return out;
                    }
                }
                unreachable!("some shift splits a product of distinct quadratics")
            }
        }
    }

    /// A monic square-free polynomial's product of linear factors and product of
    /// irreducible quadratic factors (distinct-degree factorisation up to degree 2).
    pub fn small_parts(self, f: &[u64]) -> (GfPoly, GfPoly) {
        let xp = self.powmod(&[0, 1], self.p, f);
        let linear = self.gcd(&self.sub_poly(&xp, &[0, 1]), f);
        let (rest, _) = self.divrem(f, &linear);
        let rest = self.monic(&rest);
        if rest.len() < 3 {
            return (linear, vec![1]);
        }
        let xp = self.rem(&xp, &rest);
        let xp2 = self.powmod(&xp, self.p, &rest);
        (linear, self.gcd(&self.sub_poly(&xp2, &[0, 1]), &rest))
    }
}

/// The highest degree whose factor degrees [`Field::factor_degree_sums`] describes.
pub(crate) const MAX_SUMS_DEGREE: usize = 127;

impl Field {
    /// x^e modulo a monic m of degree >= 1: a squaring per bit of e, and for each set bit
    /// a product by x (a shift and one reduction step).
    pub fn x_pow_mod(self, e: u64, m: &[u64]) -> GfPoly {
        let n = m.len() - 1;
        let mut r: GfPoly = vec![1];
        for bit in (0..u64::BITS - e.leading_zeros()).rev() {
            r = self.rem(&self.mul_poly(&r, &r), m);
            if e >> bit & 1 == 1 {
                r.insert(0, 0);
                if r.len() > n {
                    let c = r.pop().expect("degree n");
                    for (ri, &mi) in r.iter_mut().zip(m) {
                        *ri = self.sub(*ri, self.mul(c, mi));
                    }
                }
                r = self.trim(r);
            }
        }
        r
    }

    /// The degrees of the products of irreducible factors of a monic square-free f of
    /// degree 1 to [`MAX_SUMS_DEGREE`] over GF(p): bit d is set when some product of its
    /// irreducible factors has degree d (bits 0 and deg f always). By distinct-degree
    /// factorisation: the gcd of f with x^(p^d) - x is the product of its factors of degree
    /// dividing d, and x^(p^d) comes from x^(p^(d-1)) by the Frobenius map g -> g^p, which
    /// is linear: the matrix of x^(ip) modulo f, i < deg f.
    pub fn factor_degree_sums(self, f: &[u64]) -> u128 {
        let n = f.len() - 1;
        debug_assert!((1..=MAX_SUMS_DEGREE).contains(&n) && f[n] == 1);
        let xp = self.x_pow_mod(self.p, f);
        let mut frobenius: Vec<GfPoly> = vec![vec![1]];
        for i in 1..n {
            let next = self.rem(&self.mul_poly(&frobenius[i - 1], &xp), f);
            frobenius.push(next);
        }
        let mut sums: u128 = 1;
        let mut rest = f.to_vec();
        let mut power = xp;
        let mut d = 1;
        while 2 * d < rest.len() {
            // rest has degree >= 2d: a factor of degree d is possible
            let g = self.gcd(&self.sub_poly(&power, &[0, 1]), &rest);
            for _ in 0..(g.len() - 1) / d {
                sums |= sums << d;
            }
            if g.len() > 1 {
                rest = self.monic(&self.divrem(&rest, &g).0);
            }
            power = self.frobenius(&power, &frobenius);
            d += 1;
        }
        if rest.len() > 1 {
            // what is left is one irreducible factor
            sums |= sums << (rest.len() - 1);
        }
        sums
    }

    /// g^p modulo f, for g of degree below deg f: the sum of g_i x^(ip).
    fn frobenius(self, g: &[u64], rows: &[GfPoly]) -> GfPoly {
        let n = rows.len();
        crate::budget::charge((g.len() * n) as u64 / 4 + 1);
        let mut acc = vec![0u128; n];
        for (&gi, row) in g.iter().zip(rows) {
            if gi == 0 {
                continue;
            }
            for (a, &r) in acc.iter_mut().zip(row) {
                *a += (gi * r) as u128;
            }
        }
        let p = self.p as u128;
        self.trim(acc.into_iter().map(|c| (c % p) as u64).collect())
    }
}

/// What one good prime says about a polynomial over Z: square-free there, with these
/// roots and this many irreducible quadratic factors.
pub(crate) struct Reduction {
    pub field: Field,
    pub roots: Vec<u64>,
    pub quadratics: usize,
}

/// The reductions of f (integer coefficients, lowest first, degree >= 1) modulo the
/// primes of [`PRIMES`] that keep its degree and its square-freeness, in order. None at
/// all means that no prime tried was good: most likely f is not square-free.
pub(crate) struct GoodPrimes {
    f: Vec<BigInt>,
    quadratics: bool,
    next: usize,
}

impl GoodPrimes {
    /// `quadratics`: count the irreducible quadratic factors too.
    pub fn new(f: Vec<BigInt>, quadratics: bool) -> Self {
        GoodPrimes {
            f,
            quadratics,
            next: 0,
        }
    }
}

impl Iterator for GoodPrimes {
    type Item = Reduction;

    fn next(&mut self) -> Option<Reduction> {
        while let Some(&p) = PRIMES.get(self.next) {
            self.next += 1;
            let field = Field::new(p);
            let fp = field.reduce(&self.f);
            if fp.len() != self.f.len() || fp.len() < 2 {
                continue;
            }
            let fp = field.monic(&fp);
            if field.gcd(&fp, &field.derivative(&fp)).len() != 1 {
                continue;
            }
            let xp = field.powmod(&[0, 1], p, &fp);
            let linear = field.gcd(&field.sub_poly(&xp, &[0, 1]), &fp);
            let roots = field.split_linear(&linear);
            let mut quadratics = 0;
            if self.quadratics {
                let (rest, _) = field.divrem(&fp, &linear);
                let rest = field.monic(&rest);
                if rest.len() >= 3 {
                    let xp = field.rem(&xp, &rest);
                    let xp2 = field.powmod(&xp, p, &rest);
                    quadratics = (field.gcd(&field.sub_poly(&xp2, &[0, 1]), &rest).len() - 1) / 2;
                }
            }
            return Some(Reduction {
                field,
                roots,
                quadratics,
            });
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_primes_are_prime() {
        for p in PRIMES {
            assert!((2..=46341u64).all(|d| p % d != 0), "{p}");
        }
    }

    #[test]
    fn division_and_gcd() {
        let f = Field::new(PRIMES[0]);
        for a in [1, 2, 12345, f.p - 1] {
            assert_eq!(f.mul(a, f.inv(a)), 1);
        }
        assert!(f.coprime(&[1, 1], &[2, 1]));
        assert!(!f.coprime(&f.mul_poly(&[1, 1], &[3, 1]), &[1, 1]));
        // (x + 1)(x + 2)(x^2 + 1)
        let a = f.mul_poly(&f.mul_poly(&[1, 1], &[2, 1]), &[1, 0, 1]);
        let b = f.mul_poly(&[2, 1], &[f.neg(3), 1]);
        assert_eq!(f.gcd(&a, &b), vec![2, 1]);
        let (q, r) = f.divrem(&a, &[1, 0, 1]);
        assert!(r.is_empty());
        assert_eq!(q, f.mul_poly(&[1, 1], &[2, 1]));
        let mut roots = f.split_linear(&f.mul_poly(&[1, 1], &[2, 1]));
        roots.sort();
        assert_eq!(roots, vec![f.neg(2), f.neg(1)]);
    }

    #[test]
    fn degrees_of_factors_by_distinct_degrees() {
        // p = 2^31 - 1: -1 and -4 are not squares (p = 3 mod 4), 5 is not a cube
        let f = Field::new(PRIMES[0]);
        assert_eq!(f.x_pow_mod(f.p, &[f.neg(1), 1]), vec![1]);
        let xp = f.x_pow_mod(12345, &[1, 0, 1]);
        assert_eq!(xp, f.powmod(&[0, 1], 12345, &[1, 0, 1]));
        let cubic = [f.neg(5), 0, 0, 1];
        let quadratics = f.mul_poly(&[1, 0, 1], &[4, 0, 1]);
        let bits = |ds: &[u32]| ds.iter().fold(0u128, |b, &d| b | 1 << d);
        assert_eq!(f.factor_degree_sums(&cubic), bits(&[0, 3]));
        assert_eq!(f.factor_degree_sums(&quadratics), bits(&[0, 2, 4]));
        let all = f.mul_poly(&f.mul_poly(&cubic, &quadratics), &[3, 1]);
        // degrees 1, 2, 2, 3: every sum from 0 to 8
        assert_eq!(
            f.factor_degree_sums(&all),
            bits(&[0, 1, 2, 3, 4, 5, 6, 7, 8])
        );
        let no_linear = f.mul_poly(&cubic, &[1, 0, 1]);
        assert_eq!(f.factor_degree_sums(&no_linear), bits(&[0, 2, 3, 5]));
        // x^p - x over GF(p) of degree 1: every linear factor
        let linear = f.mul_poly(&f.mul_poly(&[1, 1], &[2, 1]), &[5, 1]);
        assert_eq!(f.factor_degree_sums(&linear), bits(&[0, 1, 2, 3]));
    }

    #[test]
    fn counts_linear_and_quadratic_factors() {
        // (x - 3)(x^2 - 2)(x^2 + x + 1) over Z: modulo a prime the quadratics may split
        let f = [6, 4, 1, -4, -2, 1].map(BigInt::from);
        // the same polynomial, expanded by hand: check it first
        let field = Field::new(PRIMES[0]);
        let built = field.mul_poly(
            &field.mul_poly(&[field.neg(3), 1], &[field.neg(2), 0, 1]),
            &[1, 1, 1],
        );
        assert_eq!(field.reduce(&f), built);
        for r in GoodPrimes::new(f.to_vec(), true).take(4) {
            let linear = r.roots.len();
            assert!(linear >= 1);
            assert_eq!(linear + 2 * r.quadratics, 5, "p = {}", r.field.p);
            let fp = r.field.reduce(&f);
            for x in r.roots {
                assert_eq!(r.field.eval(&fp, x), 0);
            }
        }
    }
}
