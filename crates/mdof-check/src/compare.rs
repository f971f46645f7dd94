//! Comparing a student's value with the expected one: exactly in the parameters (after the
//! derived parameters such as `k = G*J/L` are written out), or at the parameter values
//! within the relative tolerance for a numeric answer; numbers printed; the real roots of
//! a polynomial in numbers.

use mdof_algebra::calculus::try_substitute;
use mdof_algebra::elementary::{cos, sin};
use mdof_algebra::poly::{Poly, Q};
use mdof_algebra::var::Func;
use mdof_algebra::{print, RatFunc, Var};
use mdof_analysis::Lumped;
use std::collections::HashMap;

/// How two values were found equal.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Match {
    Exact,
    /// At the parameter values, within the tolerance.
    Numeric,
}

/// The parameter values of a problem and the tolerance of numeric answers.
pub(crate) struct Scale {
    /// Derived parameters (`k = G*J/L`) written in the parameters they are defined by.
    pub(crate) derived: HashMap<Var, RatFunc>,
    pub(crate) numeric: HashMap<Var, f64>,
    pub(crate) tolerance: f64,
}

impl Scale {
    pub(crate) fn of(a: &Lumped, tolerance: f64) -> Scale {
        let derived = a
            .problem
            .parameters
            .iter()
            .filter_map(|p| {
                let v = p.value.as_ref()?;
                let symbolic = v.value.symbols().iter().any(|s| !s.is_numeric());
                symbolic.then(|| (p.var, v.value.clone()))
            })
            .collect();
        Scale {
            derived,
            numeric: a.values.numeric.clone(),
            tolerance,
        }
    }

    /// With the derived parameters written out in the parameters that define them (kept
    /// as it is if that fails).
    pub(crate) fn expand(&self, f: &RatFunc) -> RatFunc {
        let mut f = expand_angles(f);
        for _ in 0..self.derived.len() {
            if !f.symbols().iter().any(|v| self.derived.contains_key(v)) {
                break;
            }
            match try_substitute(&f, &self.derived) {
                Some(g) => f = g,
                None => break,
            }
        }
        f
    }

    /// The value at the parameter values.
    pub(crate) fn value(&self, f: &RatFunc) -> Option<f64> {
        f.eval_f64(&|v| self.numeric.get(&v).copied())
            .filter(|x| x.is_finite())
    }

    /// The value at the parameter values, or at 1 for a parameter without one: for signs.
    pub(crate) fn at_point(&self, f: &RatFunc) -> Option<f64> {
        f.eval_f64(&|v| Some(self.numeric.get(&v).copied().unwrap_or(1.0)))
            .filter(|x| x.is_finite())
    }

    /// Whether two numbers agree within the tolerance, relative to |b| (to `size` when b is zero).
    pub(crate) fn close(&self, a: f64, b: f64, size: f64) -> bool {
        let zero = b.abs() <= 1e-9 * size.abs();
        let size = if zero { size.abs() } else { b.abs() }.max(f64::MIN_POSITIVE);
        (a - b).abs() <= self.tolerance * size
    }

    /// Whether `given` equals `expected`; `size` is the magnitude a zero is compared at.
    pub(crate) fn equal(&self, given: &RatFunc, expected: &RatFunc, size: f64) -> Option<Match> {
        if given == expected || self.expand(given) == self.expand(expected) {
            return Some(Match::Exact);
        }
        if is_number(given) {
            let g = given.eval_f64(&|_| None)?;
            let e = self.value(expected)?;
            if self.close(g, e, size) {
                return Some(Match::Numeric);
            }
        }
        None
    }

    /// Whether `given` equals `expected` where expected is only known as a number.
    pub(crate) fn equal_number(&self, given: &RatFunc, expected: f64, size: f64) -> bool {
        self.value(given)
            .is_some_and(|g| self.close(g, expected, size))
    }
}

/// The sine or cosine of a sum written out by the addition formulas, so that
/// `cos(theta1 - theta2)` and `cos(theta1)*cos(theta2) + sin(theta1)*sin(theta2)` (the
/// form the energies give) compare equal.
pub(crate) fn expand_angles(f: &RatFunc) -> RatFunc {
    fn of_sum(v: Var) -> bool {
        v.as_kernel().is_some_and(|k| {
            matches!(k.func, Func::Sin | Func::Cos)
                && k.arg.den().is_one()
                && (2..=4).contains(&k.arg.num().len())
        })
    }
    fn value(v: Var) -> RatFunc {
        let Some(k) = v.as_kernel().filter(|_| of_sum(v)) else {
            return RatFunc::var(v);
        };
        let terms = k.arg.num().terms();
        let a = RatFunc::from(Poly::term(terms[0].0.clone(), terms[0].1.clone()));
        let b = k.arg.sub(&a);
        let (sa, ca) = (expand_angles(&sin(&a)), expand_angles(&cos(&a)));
        let (sb, cb) = (expand_angles(&sin(&b)), expand_angles(&cos(&b)));
        match k.func {
            Func::Sin => sa.mul(&cb).add(&ca.mul(&sb)),
            _ => ca.mul(&cb).sub(&sa.mul(&sb)),
        }
    }
    fn poly(p: &Poly) -> RatFunc {
        let mut out = RatFunc::zero();
        for (m, c) in p.terms() {
            let mut t = RatFunc::constant(c.clone());
            for &(v, e) in m.pairs() {
                let x = value(v);
                for _ in 0..e {
                    t = t.mul(&x);
                }
            }
            out = out.add(&t);
        }
        out
    }
    if !f.vars().iter().any(|v| of_sum(*v)) {
        return f.clone();
    }
    poly(f.num())
        .div(&poly(f.den()))
        .unwrap_or_else(|| f.clone())
}

/// No symbol but fixed numbers (pi, sqrt(2)).
pub(crate) fn is_number(f: &RatFunc) -> bool {
    f.symbols().iter().all(|s| s.is_numeric())
}

/// A value as the problem file would write it (angles contracted: `cos(theta1 - theta2)`).
pub(crate) fn text(f: &RatFunc) -> String {
    print::text_led(&mdof_algebra::trig::contract(f))
}

/// Whether a value is written with a decimal point (`0.6622`, `3.`, `.5`).
pub(crate) fn has_decimals(text: &str) -> bool {
    let b = text.as_bytes();
    (0..b.len()).any(|i| {
        b[i] == b'.'
            && (i > 0 && b[i - 1].is_ascii_digit() || b.get(i + 1).is_some_and(u8::is_ascii_digit))
    })
}

/// A value from a student's entry written as they wrote theirs: with its number in
/// decimals when they used decimals (`-2.5*k`, not `-5*k/2`), else as [`text`].
pub(crate) fn as_typed(f: &RatFunc, typed: &str) -> String {
    let exact = text(f);
    if !has_decimals(typed) || f.is_zero() {
        return exact;
    }
    let c = f.num().content();
    let Some(d) = decimal(&c).filter(|_| !c.is_integer()) else {
        return exact;
    };
    let rest = f.scale(&c.recip());
    if rest.num().len() > 1 {
        return exact;
    }
    let r = text(&rest);
    let (sign, r) = match r.strip_prefix('-') {
        Some(r) => ("-", r),
        None => ("", r.as_str()),
    };
    if r == "1" {
        format!("{sign}{d}")
    } else if let Some(den) = r.strip_prefix("1/") {
        format!("{sign}{d}/{den}")
    } else {
        format!("{sign}{d}*{r}")
    }
}

/// A rational as a finite decimal of at most 12 places (`2.5`, `1.2808`), if it is one.
fn decimal(c: &Q) -> Option<String> {
    let ten = Q::int(10);
    let mut x = c.clone();
    for places in 0..=12usize {
        if x.is_integer() {
            return Some(format!("{:.*}", places, c.to_f64()?));
        }
        x = &x * &ten;
    }
    None
}

/// A number to four significant figures, without trailing zeros.
pub(crate) fn number(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return "0".into();
    }
    let digits = 4i32;
    let magnitude = x.abs().log10().floor() as i32;
    if !(-4..6).contains(&magnitude) {
        return format!("{:.3e}", x);
    }
    let decimals = (digits - 1 - magnitude).max(0) as usize;
    let s = format!("{:.*}", decimals, x);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The ratio given/expected when it is free of `vars` and not zero (a rescaling).
pub(crate) fn ratio_free_of(given: &RatFunc, expected: &RatFunc, vars: &[Var]) -> Option<RatFunc> {
    let r = given.div(expected)?;
    (!r.is_zero() && vars.iter().all(|v| !r.depends_on(*v))).then_some(r)
}

/// Real roots of a polynomial with real coefficients (lowest power first), by
/// Durand-Kerner iteration: for frequency equations given with decimals.
pub(crate) fn real_roots(coeffs: &[f64]) -> Vec<f64> {
    let mut c: Vec<f64> = coeffs.to_vec();
    while c.last().is_some_and(|x| *x == 0.0) {
        c.pop();
    }
    let n = c.len().saturating_sub(1);
    if n == 0 {
        return Vec::new();
    }
    let lead = c[n];
    let a: Vec<f64> = c.iter().map(|x| x / lead).collect();
    let eval = |z: (f64, f64)| {
        let mut acc = (0.0, 0.0);
        for k in (0..=n).rev() {
            acc = (acc.0 * z.0 - acc.1 * z.1 + a[k], acc.0 * z.1 + acc.1 * z.0);
        }
        acc
    };
    let radius = 1.0 + a[..n].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut z: Vec<(f64, f64)> = (0..n)
        .map(|k| {
            let t = 0.4 + 2.0 * std::f64::consts::PI * k as f64 / n as f64;
            (radius * t.cos(), radius * t.sin())
        })
        .collect();
    for _ in 0..500 {
        let mut moved = 0.0f64;
        for i in 0..n {
            let p = eval(z[i]);
            let mut d = (1.0, 0.0);
            for (j, zj) in z.iter().enumerate() {
                if j != i {
                    let w = (z[i].0 - zj.0, z[i].1 - zj.1);
                    d = (d.0 * w.0 - d.1 * w.1, d.0 * w.1 + d.1 * w.0);
                }
            }
            let den = d.0 * d.0 + d.1 * d.1;
            if den == 0.0 {
                continue;
            }
            let q = ((p.0 * d.0 + p.1 * d.1) / den, (p.1 * d.0 - p.0 * d.1) / den);
            z[i] = (z[i].0 - q.0, z[i].1 - q.1);
            moved = moved.max(q.0.hypot(q.1));
        }
        if moved <= 1e-14 * radius {
            break;
        }
    }
    let mut roots: Vec<f64> = z
        .into_iter()
        .filter(|r| r.1.abs() <= 1e-7 * r.0.abs().max(1e-9 * radius))
        .map(|r| r.0)
        .collect();
    roots.sort_by(f64::total_cmp);
    roots
}
