//! Modular images of a polynomial in x whose coefficients are polynomials in the
//! parameters: every parameter given a pseudo-random value modulo a prime, from a fixed
//! sequence (the same input gives the same images). An image of full degree that is
//! square-free says which factors are possible: a factor of degree d in x has an image of
//! degree d, so a linear factor needs a root of the image, and a quadratic one an
//! irreducible quadratic factor of it or two roots. One image allowing neither proves
//! that no such factor exists; most irreducible polynomials are proven so by a few images.

use crate::galois::{Field, GfPoly, MAX_SUMS_DEGREE, PRIMES};
use crate::poly::Poly;
use crate::var::Var;

/// A point modulo a prime: a value for every parameter.
pub(crate) struct ModPoint {
    pub(crate) field: Field,
    values: Vec<(Var, u64)>,
}

impl ModPoint {
    /// The k-th point for these parameters (the prime cycles through `PRIMES`).
    pub(crate) fn new(vars: &[Var], k: u64) -> ModPoint {
        let field = Field::new(PRIMES[(k % PRIMES.len() as u64) as usize]);
        let mut state = 0x9e37_79b9_7f4a_7c15_u64 ^ (k + 1).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        let values = vars
            .iter()
            .map(|&v| {
                state = state
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                (v, 1 + (state >> 33) % (field.p - 1))
            })
            .collect();
        ModPoint { field, values }
    }

    /// The image of p in GF(p)[x]; None when the prime divides a denominator or the
    /// leading coefficient vanishes at the point.
    pub(crate) fn image(&self, p: &Poly, x: Var) -> Option<GfPoly> {
        let f = self.field;
        let n = p.degree(x) as usize;
        crate::budget::charge(p.len() as u64);
        let mut out = vec![0u64; n + 1];
        // powers[i][k]: the i-th value to the power k, as far as needed
        let mut powers: Vec<Vec<u64>> = vec![vec![1]; self.values.len()];
        for (m, c) in p.terms() {
            let mut t = f.q(c)?;
            let mut e = 0;
            for &(v, k) in m.pairs() {
                if v == x {
                    e = k as usize;
                    continue;
                }
                let Some(i) = self.values.iter().position(|w| w.0 == v) else {
                    // a variable without a value counts as 1
                    continue;
                };
                let table = &mut powers[i];
                while table.len() <= k as usize {
                    let next = f.mul(table[table.len() - 1], self.values[i].1);
                    table.push(next);
                }
                t = f.mul(t, table[k as usize]);
            }
            out[e] = f.add(out[e], t);
        }
        (out[n] != 0).then_some(out)
    }
}

impl ModPoint {
    /// The value of p at the point; None when the prime divides a denominator.
    pub(crate) fn value(&self, p: &Poly) -> Option<u64> {
        let f = self.field;
        crate::budget::charge(p.len() as u64);
        let mut total = 0;
        for (m, c) in p.terms() {
            let mut t = f.q(c)?;
            for &(v, k) in m.pairs() {
                let value = self.values.iter().find(|w| w.0 == v).map_or(1, |w| w.1);
                t = f.mul(t, f.pow(value, k as u64));
            }
            total = f.add(total, t);
        }
        Some(total)
    }
}

/// The parameters of p: its variables other than x.
pub(crate) fn parameters(p: &Poly, x: Var) -> Vec<Var> {
    p.var_list().into_iter().filter(|&v| v != x).collect()
}

/// What the images allow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Screen {
    /// Some image was square-free (else p most likely has a repeated factor).
    pub(crate) squarefree: bool,
    /// A linear factor is possible.
    pub(crate) linear: bool,
    /// A quadratic factor is possible.
    pub(crate) quadratic: bool,
}

impl Screen {
    /// Neither a linear nor a quadratic factor is possible: proven.
    pub(crate) fn none(&self) -> bool {
        self.squarefree && !self.linear && !self.quadratic
    }
}

/// How many images are tried at most.
const SCREENS: u64 = 16;

/// The square-free monic images of p (in x) at the first [`SCREENS`] points where its
/// leading coefficient does not vanish, in order; none more after two images with repeated
/// factors come before any square-free one (most likely p has a repeated factor).
fn squarefree_images(p: &Poly, x: Var) -> impl Iterator<Item = (Field, GfPoly)> + '_ {
    let vars = parameters(p, x);
    let (mut k, mut seen, mut repeated) = (0, false, 0);
    std::iter::from_fn(move || {
        while k < SCREENS {
            let point = ModPoint::new(&vars, k);
            k += 1;
            let f = point.field;
            let Some(image) = point.image(p, x) else {
                continue;
            };
            let image = f.monic(&image);
            if f.coprime(&image, &f.derivative(&image)) {
                seen = true;
                return Some((f, image));
            }
            repeated += 1;
            if !seen && repeated >= 2 {
                k = SCREENS;
            }
        }
        None
    })
}

/// The factors of degree 1 and 2 that p (degree >= 1 in x) may have, from its images.
pub(crate) fn screen(p: &Poly, x: Var) -> Screen {
    let mut out = Screen {
        squarefree: false,
        linear: true,
        quadratic: true,
    };
    for (f, image) in squarefree_images(p, x) {
        out.squarefree = true;
        let (linear, quadratic) = f.small_parts(&image);
        let roots = linear.len() - 1;
        out.linear &= roots >= 1;
        out.quadratic &= quadratic.len() >= 3 || roots >= 2;
        if !out.linear && !out.quadratic {
            break;
        }
    }
    out
}

/// How many square-free images the certificate of [`irreducible`] looks at, at most: an
/// irreducible polynomial whose Galois group is the whole symmetric group (a frequency
/// equation's, as a rule) is proven so by 3 to 4 on average and by 8 in 96 cases of 100;
/// a reducible one, which no image can prove irreducible, costs no more than 8.
const CERTIFICATE_IMAGES: usize = 8;

/// Whether p (degree 3 to [`MAX_SUMS_DEGREE`] in x) is proven irreducible over
/// Q(parameters) by its images. A factorisation p = g h with both factors of positive
/// degree in x would give, at a point where the leading coefficient in x does not vanish
/// modulo the prime, a factorisation of the image with the same degrees; so deg g is a
/// sum of the degrees of some irreducible factors of every image of full degree. When the
/// square-free images together leave no degree but 0 and deg p, p is irreducible.
/// False when that is not shown (a reducible p, an unlucky run of points, or an
/// irreducible p whose every image splits alike, as x^4 - 10 x^2 + 1 does): the caller
/// falls back to the search.
pub(crate) fn irreducible(p: &Poly, x: Var) -> bool {
    let n = p.degree(x) as usize;
    if !(3..=MAX_SUMS_DEGREE).contains(&n) {
        return false;
    }
    let proven: u128 = 1 | 1 << n;
    let mut possible: u128 = u128::MAX >> (MAX_SUMS_DEGREE - n);
    let mut squarefree = 0;
    for (f, image) in squarefree_images(p, x) {
        possible &= f.factor_degree_sums(&image);
        if possible == proven {
            return true;
        }
        squarefree += 1;
        if squarefree >= CERTIFICATE_IMAGES {
            return false;
        }
    }
    false
}

/// Whether f may divide p: false when their images at a point prove it does not.
pub(crate) fn may_divide(p: &Poly, f: &Poly, x: Var) -> bool {
    let point = ModPoint::new(&parameters(p, x), 1 << 20);
    match (point.image(p, x), point.image(f, x)) {
        (Some(a), Some(b)) => point.field.rem(&a, &b).is_empty(),
        _ => true,
    }
}

/// Whether p is proven not the square of a polynomial over Q: at some point its value is
/// not a square modulo the prime.
pub(crate) fn not_a_square(p: &Poly) -> bool {
    let vars = p.var_list();
    (0..SCREENS).any(|k| {
        let point = ModPoint::new(&vars, (1 << 21) + k);
        let f = point.field;
        point
            .value(p)
            .is_some_and(|v| v != 0 && f.pow(v, (f.p - 1) / 2) == f.p - 1)
    })
}
