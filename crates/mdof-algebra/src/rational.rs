//! Exact rational numbers with a fast path: a fraction of machine integers while it
//! fits, a big rational (num-rational) when it does not. Every value has one
//! representation (small whenever it fits, always reduced), so equality and hashing
//! are structural.

use num_bigint::{BigInt, BigUint};
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::fmt;

#[derive(Clone, PartialEq, Eq, Hash)]
enum Repr {
    /// n/d with d > 0 and gcd(n, d) = 1.
    Small(i64, i64),
    /// Only for values that do not fit `Small`.
    Big(BigRational),
}

/// An exact rational number.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Q(Repr);

fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

/// gcd(a, b) >= 0. num-integer's binary gcd needs a step (a shift and a subtraction of
/// the whole number) per bit of the larger operand, so gcd(huge, small) costs the square of
/// the huge one's length: one remainder first brings both to the smaller size (a
/// denominator is usually far shorter than its numerator), then Lehmer's algorithm.
pub(crate) fn gcd_big(a: &BigInt, b: &BigInt) -> BigInt {
    let (a, b) = (a.magnitude(), b.magnitude());
    let (large, small) = if a >= b { (a, b) } else { (b, a) };
    if small.is_zero() {
        return BigInt::from(large.clone());
    }
    if small.is_one() {
        return BigInt::one();
    }
    let r = large % small;
    if r.is_zero() {
        return BigInt::from(small.clone());
    }
    BigInt::from(lehmer(small.clone(), r))
}

/// lcm(a, b) >= 0 (0 when either is 0), by `gcd_big`.
pub(crate) fn lcm_big(a: &BigInt, b: &BigInt) -> BigInt {
    if a.is_zero() || b.is_zero() {
        return BigInt::zero();
    }
    let g = gcd_big(a, b);
    (a.abs() / g) * b.abs()
}

/// gcd(u, v) for u >= v by Lehmer's algorithm (Knuth 4.5.2, Algorithm L): while the
/// numbers are long, Euclid's steps run on their leading 63 bits in machine integers, as
/// long as the quotient is the same for both ends of the leading bits' range, and the
/// steps' cofactors then update the long numbers in one pass (about 30 bits of quotients
/// per pass, where the binary gcd makes a pass per bit); when no step is certain, one
/// long remainder.
fn lehmer(mut u: BigUint, mut v: BigUint) -> BigUint {
    loop {
        if v.is_zero() {
            return u;
        }
        if let (Some(x), Some(y)) = (u.to_u128(), v.to_u128()) {
            return BigUint::from(gcd_u128(x, y));
        }
        let shift = u.bits().saturating_sub(63);
        let lead = |x: &BigUint| i128::from((x >> shift).to_u64().unwrap_or(0));
        let (mut uh, mut vh) = (lead(&u), lead(&v));
        let (mut a, mut b, mut c, mut d) = (1i128, 0i128, 0i128, 1i128);
        while vh + c > 0 && vh + d > 0 && uh + a >= 0 && uh + b >= 0 {
            let q = (uh + a) / (vh + c);
            if q != (uh + b) / (vh + d) {
                break;
            }
            (a, c) = (c, a - q * c);
            (b, d) = (d, b - q * d);
            (uh, vh) = (vh, uh - q * vh);
        }
        let combined = (b != 0)
            .then(|| {
                let (su, sv) = (BigInt::from(u.clone()), BigInt::from(v.clone()));
                let t = &su * BigInt::from(a) + &sv * BigInt::from(b);
                let w = su * BigInt::from(c) + sv * BigInt::from(d);
                Some((t.to_biguint()?, w.to_biguint()?))
            })
            .flatten();
        match combined {
            Some((t, w)) if t >= w => (u, v) = (t, w),
            _ => {
                let r = &u % &v;
                (u, v) = (v, r);
            }
        }
    }
}

/// (a/b)(c/d) of reduced fractions, cancelled crosswise (Knuth 4.5.1), so the result is
/// reduced without a gcd of the full products.
fn mul_big(x: &BigRational, y: &BigRational) -> BigRational {
    let (a, b, c, d) = (x.numer(), x.denom(), y.numer(), y.denom());
    let g1 = gcd_big(a, d);
    let g2 = gcd_big(c, b);
    let num = (a / &g1) * (c / &g2);
    let den = (b / &g2) * (d / &g1);
    BigRational::new_raw(num, den)
}

/// a/b + c/d of reduced fractions with the gcds of Knuth 4.5.1: of the denominators, then
/// of the sum with that gcd only.
fn add_big(x: &BigRational, y: &BigRational) -> BigRational {
    let (a, b, c, d) = (x.numer(), x.denom(), y.numer(), y.denom());
    let g = gcd_big(b, d);
    if g.is_one() {
        return BigRational::new_raw(a * d + c * b, b * d);
    }
    let t = a * (d / &g) + c * (b / &g);
    if t.is_zero() {
        return BigRational::zero();
    }
    let g2 = gcd_big(&t, &g);
    BigRational::new_raw(&t / &g2, (b / &g) * (d / &g2))
}

impl Q {
    /// n/d from wide integers, reduced; None when it does not fit `Small`.
    pub(crate) fn small(n: i128, d: i128) -> Option<Q> {
        debug_assert!(d != 0);
        let (n, d) = if d < 0 {
            (n.checked_neg()?, d.checked_neg()?)
        } else {
            (n, d)
        };
        let g = gcd_u128(n.unsigned_abs(), d.unsigned_abs()) as i128;
        let (n, d) = if g > 1 { (n / g, d / g) } else { (n, d) };
        Some(Q(Repr::Small(
            i64::try_from(n).ok()?,
            i64::try_from(d).ok()?,
        )))
    }

    fn from_big(r: BigRational) -> Q {
        match (r.numer().to_i64(), r.denom().to_i64()) {
            (Some(n), Some(d)) => Q(Repr::Small(n, d)),
            _ => Q(Repr::Big(r)),
        }
    }

    fn big(&self) -> BigRational {
        match &self.0 {
            Repr::Small(n, d) => BigRational::new_raw(BigInt::from(*n), BigInt::from(*d)),
            Repr::Big(r) => r.clone(),
        }
    }

    /// The value as an integer, borrowed when it is big, when it is one.
    fn as_big_integer(&self) -> Option<std::borrow::Cow<'_, BigInt>> {
        match &self.0 {
            Repr::Small(n, 1) => Some(std::borrow::Cow::Owned(BigInt::from(*n))),
            Repr::Small(..) => None,
            Repr::Big(r) if r.is_integer() => Some(std::borrow::Cow::Borrowed(r.numer())),
            Repr::Big(_) => None,
        }
    }

    /// n/d when both fit machine integers (d > 0, reduced).
    pub(crate) fn as_small(&self) -> Option<(i64, i64)> {
        match self.0 {
            Repr::Small(n, d) => Some((n, d)),
            Repr::Big(_) => None,
        }
    }

    /// n/d, reduced.
    ///
    /// # Panics
    ///
    /// When d is zero.
    pub fn new(n: BigInt, d: BigInt) -> Q {
        assert!(!d.is_zero(), "rational with zero denominator");
        if let (Some(a), Some(b)) = (n.to_i128(), d.to_i128()) {
            if let Some(q) = Q::small(a, b) {
                return q;
            }
        }
        Q::from_big(BigRational::new(n, d))
    }
    /// The integer n.
    pub fn from_integer(n: BigInt) -> Q {
        match n.to_i64() {
            Some(v) => Q(Repr::Small(v, 1)),
            None => Q(Repr::Big(BigRational::from_integer(n))),
        }
    }
    /// The machine integer n.
    pub fn int(n: i64) -> Q {
        Q(Repr::Small(n, 1))
    }
    /// 0.
    pub fn zero() -> Q {
        Q::int(0)
    }
    /// 1.
    pub fn one() -> Q {
        Q::int(1)
    }
    /// The numerator, of the sign of the number.
    pub fn numer(&self) -> BigInt {
        match &self.0 {
            Repr::Small(n, _) => BigInt::from(*n),
            Repr::Big(r) => r.numer().clone(),
        }
    }
    /// The denominator, positive and coprime to the numerator.
    pub fn denom(&self) -> BigInt {
        match &self.0 {
            Repr::Small(_, d) => BigInt::from(*d),
            Repr::Big(r) => r.denom().clone(),
        }
    }
    /// The size in 64-bit limbs of numerator and denominator (1 for a machine fraction):
    /// what a product with it costs, for the work budgets.
    pub fn limbs(&self) -> u64 {
        match &self.0 {
            Repr::Small(..) => 1,
            Repr::Big(r) => (r.numer().bits() + r.denom().bits()).div_ceil(64).max(1),
        }
    }
    /// Whether this is 0.
    pub fn is_zero(&self) -> bool {
        matches!(self.0, Repr::Small(0, _))
    }
    /// Whether this is 1.
    pub fn is_one(&self) -> bool {
        matches!(self.0, Repr::Small(1, 1))
    }
    /// Whether the denominator is 1.
    pub fn is_integer(&self) -> bool {
        match &self.0 {
            Repr::Small(_, d) => *d == 1,
            Repr::Big(r) => r.is_integer(),
        }
    }
    /// Whether this is below 0.
    pub fn is_negative(&self) -> bool {
        match &self.0 {
            Repr::Small(n, _) => *n < 0,
            Repr::Big(r) => r.is_negative(),
        }
    }
    /// Whether this is above 0.
    pub fn is_positive(&self) -> bool {
        match &self.0 {
            Repr::Small(n, _) => *n > 0,
            Repr::Big(r) => r.is_positive(),
        }
    }
    /// |self|.
    pub fn abs(&self) -> Q {
        if self.is_negative() {
            -self
        } else {
            self.clone()
        }
    }
    /// 1 / self.
    ///
    /// # Panics
    ///
    /// When self is zero; [`Q::checked_recip`] and [`NonZeroQ`] do not.
    pub fn recip(&self) -> Q {
        self.checked_recip().expect("reciprocal of zero")
    }
    /// 1 / self, or None when self is zero.
    pub fn checked_recip(&self) -> Option<Q> {
        NonZeroQ::new(self.clone()).map(|q| q.recip().0)
    }
    /// self / other, or None when other is zero.
    pub fn checked_div(&self, other: &Q) -> Option<Q> {
        Some(mul(self, &other.checked_recip()?))
    }
    /// The nearest double, for numerics; None when out of range.
    pub fn to_f64(&self) -> Option<f64> {
        match &self.0 {
            Repr::Small(n, d) => Some(*n as f64 / *d as f64),
            Repr::Big(r) => r.to_f64(),
        }
    }
    /// The greatest integer not above self.
    pub fn floor(&self) -> Q {
        match &self.0 {
            Repr::Small(n, d) => Q::int(n.div_euclid(*d)),
            Repr::Big(r) => Q::from_big(r.floor()),
        }
    }
    /// The integer part, rounded towards zero.
    pub fn to_integer(&self) -> BigInt {
        match &self.0 {
            Repr::Small(n, d) => BigInt::from(n / d),
            Repr::Big(r) => r.to_integer(),
        }
    }
}

impl Default for Q {
    fn default() -> Self {
        Q::zero()
    }
}

impl fmt::Display for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            Repr::Small(n, 1) => write!(f, "{n}"),
            Repr::Small(n, d) => write!(f, "{n}/{d}"),
            Repr::Big(r) => write!(f, "{r}"),
        }
    }
}

impl fmt::Debug for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl Ord for Q {
    fn cmp(&self, other: &Self) -> Ordering {
        match (&self.0, &other.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => {
                (*a as i128 * *d as i128).cmp(&(*c as i128 * *b as i128))
            }
            _ => self.big().cmp(&other.big()),
        }
    }
}

impl PartialOrd for Q {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

fn add(x: &Q, y: &Q) -> Q {
    if let (Repr::Small(a, b), Repr::Small(c, d)) = (&x.0, &y.0) {
        if *b == 1 && *d == 1 {
            if let Some(s) = a.checked_add(*c) {
                return Q::int(s);
            }
        }
        let (a, b, c, d) = (*a as i128, *b as i128, *c as i128, *d as i128);
        if let (Some(p), Some(q)) = (a.checked_mul(d), c.checked_mul(b)) {
            if let (Some(n), Some(den)) = (p.checked_add(q), b.checked_mul(d)) {
                if let Some(r) = Q::small(n, den) {
                    return r;
                }
            }
        }
    }
    if let (Some(a), Some(b)) = (x.as_big_integer(), y.as_big_integer()) {
        return Q::from_integer(a.into_owned() + b.as_ref());
    }
    Q::from_big(add_big(&x.big(), &y.big()))
}

fn mul(x: &Q, y: &Q) -> Q {
    if let (Repr::Small(a, b), Repr::Small(c, d)) = (&x.0, &y.0) {
        if *b == 1 && *d == 1 {
            if let Some(p) = a.checked_mul(*c) {
                return Q::int(p);
            }
        }
        let (a, b, c, d) = (*a as i128, *b as i128, *c as i128, *d as i128);
        if let Some(r) = Q::small(a * c, b * d) {
            return r;
        }
    }
    // integers multiply without reducing a fraction
    if let (Some(a), Some(b)) = (x.as_big_integer(), y.as_big_integer()) {
        return Q::from_integer(a.as_ref() * b.as_ref());
    }
    Q::from_big(mul_big(&x.big(), &y.big()))
}

fn neg(x: &Q) -> Q {
    match &x.0 {
        Repr::Small(n, d) => match n.checked_neg() {
            Some(m) => Q(Repr::Small(m, *d)),
            None => Q::from_big(-x.big()),
        },
        Repr::Big(r) => Q::from_big(-r.clone()),
    }
}

use crate::ops::{fold_iterators, forward_assign, forward_binop, forward_neg};

fn sub(x: &Q, y: &Q) -> Q {
    add(x, &neg(y))
}

fn div(x: &Q, y: &NonZeroQ) -> Q {
    mul(x, &y.recip().0)
}

forward_binop!(Add, add, Q, Q, Q, add);
forward_binop!(Sub, sub, Q, Q, Q, sub);
forward_binop!(Mul, mul, Q, Q, Q, mul);
forward_binop!(Div, div, Q, NonZeroQ, Q, div);
forward_assign!(AddAssign, add_assign, Q, Q, add);
forward_assign!(SubAssign, sub_assign, Q, Q, sub);
forward_assign!(MulAssign, mul_assign, Q, Q, mul);
forward_assign!(DivAssign, div_assign, Q, NonZeroQ, div);
forward_neg!(Q, neg);
fold_iterators!(Q, Q::zero(), Q::one(), add, mul);

/// A rational number that is not zero: the divisor of `/`, which therefore cannot fail.
///
/// ```
/// use mdof_algebra::rational::{NonZeroQ, Q};
/// let three = NonZeroQ::new(Q::int(3)).expect("3 is not zero");
/// assert_eq!((Q::int(1) / &three).to_string(), "1/3");
/// assert!(NonZeroQ::new(Q::zero()).is_none());
/// ```
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct NonZeroQ(Q);

impl NonZeroQ {
    /// `q`, unless it is zero.
    pub fn new(q: Q) -> Option<NonZeroQ> {
        if q.is_zero() {
            None
        } else {
            Some(NonZeroQ(q))
        }
    }
    /// The value.
    pub fn get(&self) -> &Q {
        &self.0
    }
    /// The value, by value.
    pub fn into_inner(self) -> Q {
        self.0
    }
    /// 1 / self, not zero either.
    pub fn recip(&self) -> NonZeroQ {
        NonZeroQ(match &self.0 .0 {
            Repr::Small(n, d) => {
                Q::small(*d as i128, *n as i128).expect("a small fraction's reciprocal fits")
            }
            Repr::Big(r) => Q::from_big(r.recip()),
        })
    }
}

impl From<NonZeroQ> for Q {
    fn from(q: NonZeroQ) -> Q {
        q.0
    }
}

impl Zero for Q {
    fn zero() -> Self {
        Q::zero()
    }
    fn is_zero(&self) -> bool {
        Q::is_zero(self)
    }
}

impl One for Q {
    fn one() -> Self {
        Q::one()
    }
}

impl From<i64> for Q {
    fn from(n: i64) -> Self {
        Q::int(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_and_big_meet_in_one_representation() {
        let big = Q::new(BigInt::from(i64::MAX) * 4, BigInt::from(2));
        let two = NonZeroQ::new(Q::int(2)).unwrap();
        let back = &big / &two;
        assert_eq!(back, Q::int(i64::MAX));
        assert!(matches!(back.0, Repr::Small(..)));
        assert_eq!(
            Q::new(BigInt::from(6), BigInt::from(-4)),
            Q::new(BigInt::from(-3), BigInt::from(2))
        );
        assert_eq!(Q::int(i64::MAX) + Q::int(1) - Q::int(1), Q::int(i64::MAX));
        assert_eq!(-Q::int(i64::MIN), Q::from_integer(-BigInt::from(i64::MIN)));
    }

    #[test]
    fn arithmetic() {
        let h = Q::new(1.into(), 2.into());
        let t = Q::new(1.into(), 3.into());
        assert_eq!(&h + &t, Q::new(5.into(), 6.into()));
        assert_eq!(&h * &t, Q::new(1.into(), 6.into()));
        assert_eq!(h.checked_div(&t), Some(Q::new(3.into(), 2.into())));
        assert_eq!(h.checked_div(&Q::zero()), None);
        let t = NonZeroQ::new(t).unwrap();
        assert_eq!(&h / &t, Q::new(3.into(), 2.into()));
        assert_eq!(t.recip().get(), &Q::int(3));
        let sum: Q = [Q::int(1), h.clone(), h.clone()].iter().sum();
        assert_eq!(sum, Q::int(2));
        let product: Q = [Q::int(4), h.clone()].into_iter().product();
        assert_eq!(product, Q::int(2));
        assert_eq!(Q::new((-7).into(), 2.into()).floor(), Q::int(-4));
        assert!(&h > t.get());
        assert_eq!(h.to_string(), "1/2");
    }

    /// A big integer from machine factors (shared factors are likely, so cancellation is).
    fn big(factors: &[i64]) -> BigInt {
        factors
            .iter()
            .fold(BigInt::one(), |p, f| p * BigInt::from(*f))
    }

    proptest::proptest! {
        #[test]
        fn big_sums_and_products_are_num_rationals(
            a in proptest::collection::vec(-40i64..40, 1..12),
            b in proptest::collection::vec(1i64..40, 0..12),
            c in proptest::collection::vec(-40i64..40, 1..12),
            d in proptest::collection::vec(1i64..40, 0..12),
            w in proptest::collection::vec(i64::MAX - 100..i64::MAX, 0..3),
        ) {
            let (a, b, c, d) = (big(&a) * big(&w), big(&b), big(&c), big(&d) * big(&w));
            let x = Q::new(a.clone(), b.clone());
            let y = Q::new(c.clone(), d.clone());
            let (rx, ry) = (BigRational::new(a, b), BigRational::new(c, d));
            proptest::prop_assert_eq!((&x * &y).big(), &rx * &ry);
            proptest::prop_assert_eq!((&x + &y).big(), &rx + &ry);
            proptest::prop_assert_eq!((&x - &y).big(), &rx - &ry);
        }
    }

    #[test]
    fn lehmer_gcd_agrees_with_the_binary_gcd() {
        use num_integer::Integer;
        // a deterministic stream of 64-bit words
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut word = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut number = |words: usize| {
            let digits: Vec<u32> = (0..words * 2).map(|_| word() as u32).collect();
            BigInt::from(BigUint::new(digits))
        };
        for (n, m, k) in [
            (1, 1, 0),
            (3, 2, 1),
            (8, 8, 3),
            (20, 5, 7),
            (40, 39, 12),
            (2, 9, 2),
        ] {
            let common: BigInt = number(k) + 1;
            let a: BigInt = number(n) * &common;
            let b: BigInt = -(number(m) * &common);
            assert_eq!(gcd_big(&a, &b), a.gcd(&b), "{n} {m} {k}");
            assert_eq!(lcm_big(&a, &b), a.lcm(&b), "{n} {m} {k}");
        }
        // consecutive Fibonacci numbers: every quotient 1, the longest Euclid
        let (mut f, mut g) = (BigInt::one(), BigInt::one());
        for _ in 0..3000 {
            (f, g) = (g.clone(), f + g);
        }
        assert!(gcd_big(&f, &g).is_one());
        let h = BigInt::from(3).pow(700u32);
        assert_eq!(gcd_big(&(&f * &h), &(&g * &h * 2)), h);
        assert_eq!(lcm_big(&BigInt::zero(), &g), BigInt::zero());
    }

    #[test]
    fn gcd_of_a_huge_and_a_small_integer() {
        let huge = BigInt::from(3).pow(5000u32) * BigInt::from(14);
        assert_eq!(gcd_big(&huge, &BigInt::from(-21)), BigInt::from(21));
        assert_eq!(
            gcd_big(&BigInt::from(0), &BigInt::from(-5)),
            BigInt::from(5)
        );
        assert_eq!(gcd_big(&huge, &BigInt::one()), BigInt::one());
        let other = BigInt::from(3).pow(4000u32) * BigInt::from(10);
        assert_eq!(gcd_big(&huge, &other), BigInt::from(3).pow(4000u32) * 2);
    }
}
