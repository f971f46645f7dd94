//! Harmonic forces in `[forces]`: `A sin(Omega t) + B cos(Omega t)` on each coordinate, with
//! one frequency Omega, read off the exact force vector as the complex amplitude
//! `F = A + j B` of `f(t) = Im(F e^{j Omega t})`; what is not harmonic at Omega is kept apart.

use mdof_algebra::calculus::partial;
use mdof_algebra::complex::Complex;
use mdof_algebra::var::Func;
use mdof_algebra::{Monomial, Poly, RatFunc, Var};

#[derive(Clone, Debug)]
pub(crate) struct Harmonic {
    /// Omega, exactly (in the parameters).
    pub(crate) frequency: RatFunc,
    /// The complex amplitude A + j B on each forced coordinate.
    pub(crate) amplitudes: Vec<(usize, Complex)>,
    /// The parts of forces that are not harmonic at Omega (constant loads, other frequencies).
    pub(crate) rest: Vec<(usize, RatFunc)>,
}

/// The harmonic kernel of a term: (is it a sine, the frequency w of sin(w t) or cos(w t)).
fn harmonic_kernel(v: Var, t: Var) -> Option<(bool, RatFunc)> {
    let k = v.as_kernel()?;
    let sine = match k.func {
        Func::Sin => true,
        Func::Cos => false,
        _ => return None,
    };
    let w = partial(&k.arg, t);
    if w.is_zero() || w.depends_on(t) || !k.arg.sub(&w.mul(&RatFunc::var(t))).is_zero() {
        return None;
    }
    Some((sine, w))
}

/// The harmonic forces, when some force is harmonic in time.
pub(crate) fn harmonic(forces: &[RatFunc]) -> Option<Harmonic> {
    let t = Var::symbol("t");
    let mut frequency: Option<RatFunc> = None;
    let mut amplitudes = Vec::new();
    let mut rest = Vec::new();
    for (i, f) in forces.iter().enumerate() {
        if f.is_zero() {
            continue;
        }
        if f.den().contains_var(t)
            || f.den()
                .vars()
                .iter()
                .any(|v| v.as_kernel().is_some_and(|k| k.arg.depends_on(t)))
        {
            rest.push((i, f.clone()));
            continue;
        }
        let den = RatFunc::from(f.den().clone());
        let mut amp = Complex::zero();
        let mut other: Vec<(Monomial, mdof_algebra::Q)> = Vec::new();
        for (m, c) in f.num().terms() {
            let timed: Vec<(Var, u32)> = m
                .pairs()
                .iter()
                .copied()
                .filter(|(v, _)| *v == t || v.as_kernel().is_some_and(|k| k.arg.depends_on(t)))
                .collect();
            let found = match timed.as_slice() {
                [(v, 1)] => harmonic_kernel(*v, t).map(|h| (*v, h)),
                _ => None,
            };
            let Some((v, (sine, w))) = found else {
                other.push((m.clone(), c.clone()));
                continue;
            };
            let same = frequency.as_ref().is_none_or(|f| *f == w);
            if !same {
                other.push((m.clone(), c.clone()));
                continue;
            }
            frequency.get_or_insert(w);
            let coefficient =
                Monomial::from_pairs(m.pairs().iter().copied().filter(|p| p.0 != v).collect());
            let x = RatFunc::from(Poly::term(coefficient, c.clone()))
                .div(&den)
                .unwrap_or_default();
            amp = if sine {
                amp.add(&Complex::real(x))
            } else {
                amp.add(&Complex::imaginary(x))
            };
        }
        if !amp.is_zero() {
            amplitudes.push((i, amp));
        }
        if !other.is_empty() {
            let o = RatFunc::from(Poly::from_terms(other))
                .div(&den)
                .unwrap_or_default();
            rest.push((i, o));
        }
    }
    let frequency = frequency?;
    Some(Harmonic {
        frequency,
        amplitudes,
        rest,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rf(s: &str) -> RatFunc {
        s.parse().unwrap()
    }

    #[test]
    fn sines_and_cosines_at_one_frequency() {
        let h = harmonic(&[rf("F0*sin(Omega*t)"), rf("0"), rf("3*cos(Omega*t) + P")]).unwrap();
        assert_eq!(h.frequency, rf("Omega"));
        assert_eq!(h.amplitudes[0], (0, Complex::real(rf("F0"))));
        assert_eq!(h.amplitudes[1], (2, Complex::imaginary(rf("3"))));
        assert_eq!(h.rest, vec![(2, rf("P"))]);
        assert!(harmonic(&[rf("f1"), rf("0")]).is_none());
        let two = harmonic(&[rf("sin(2*t)"), rf("sin(3*t)")]).unwrap();
        assert_eq!(two.frequency, rf("2"));
        assert_eq!(two.rest.len(), 1);
    }
}
