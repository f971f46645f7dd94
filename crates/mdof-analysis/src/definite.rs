//! Whether a symmetric matrix of the parameters is positive (semi-)definite for every
//! positive value of its parameters, proven exactly: over a common monomial denominator the
//! matrix is a sum of monomials times rational matrices, and it is semi-definite when each
//! of those is (decided by symmetric elimination in the rationals). Symbols are positive, as
//! the physical parameters they stand for.

use mdof_algebra::matrix::Matrix;
use mdof_algebra::poly::{Monomial, Poly, Q};
use std::collections::BTreeMap;

/// Whether a symmetric matrix in the parameters is positive definite, as far as can be proven.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Definiteness {
    /// Positive definite for every positive value of the parameters.
    Definite,
    /// Positive semi-definite (singular somewhere) for every positive value.
    Semidefinite,
    /// Not semi-definite (proven for a matrix of numbers or of one monomial times numbers).
    Indefinite,
    /// Not decided exactly.
    Unknown,
}

/// (semi-definite, definite) of a symmetric rational matrix, by elimination with the
/// largest positive diagonal pivot.
fn rational_definiteness(mut a: Vec<Vec<Q>>) -> (bool, bool) {
    let n = a.len();
    let mut remaining: Vec<usize> = (0..n).collect();
    let mut pivots = 0;
    while !remaining.is_empty() {
        let pivot = remaining
            .iter()
            .copied()
            .filter(|&i| a[i][i].is_positive())
            .max_by(|&i, &j| a[i][i].cmp(&a[j][j]));
        let Some(p) = pivot else {
            // no positive diagonal left: semi-definite only if the rest is zero
            let zero = remaining
                .iter()
                .all(|&i| remaining.iter().all(|&j| a[i][j].is_zero()));
            return (zero, false);
        };
        remaining.retain(|&i| i != p);
        let d = a[p][p].clone();
        for &i in &remaining {
            if a[i][p].is_zero() {
                continue;
            }
            let f = &a[i][p] * &d.recip();
            for &j in &remaining {
                let delta = &f * &a[p][j];
                a[i][j] = &a[i][j] - &delta;
            }
        }
        pivots += 1;
    }
    (true, pivots == n)
}

pub(crate) fn classify(m: &Matrix) -> Definiteness {
    let n = m.rows();
    let entries = m.to_rows();
    // a common denominator that is a positive monomial, to multiply through
    let mut scale = Poly::term(Monomial::one(), Q::one());
    for e in entries.iter().flatten() {
        let d = e.den();
        if !d.is_monomial() || d.terms()[0].1.is_negative() {
            return Definiteness::Unknown;
        }
        if scale.exact_div(d).is_none() {
            scale = scale.mul(d);
        }
    }
    let mut parts: BTreeMap<Vec<(String, u32)>, Vec<Vec<Q>>> = BTreeMap::new();
    for (i, row) in entries.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            let Some(top) = e.num().mul(&scale).exact_div(e.den()) else {
                return Definiteness::Unknown;
            };
            for (mono, c) in top.terms() {
                if mono
                    .pairs()
                    .iter()
                    .any(|(v, _)| v.is_kernel() || v.is_numeric())
                {
                    return Definiteness::Unknown;
                }
                let key: Vec<(String, u32)> = mono
                    .pairs()
                    .iter()
                    .map(|(v, e)| {
                        (
                            v.symbol_name().map(|s| s.to_string()).unwrap_or_default(),
                            *e,
                        )
                    })
                    .collect();
                let part = parts
                    .entry(key)
                    .or_insert_with(|| vec![vec![Q::zero(); n]; n]);
                part[i][j] = c.clone();
            }
        }
    }
    if parts.is_empty() {
        return Definiteness::Semidefinite;
    }
    let single = parts.len() == 1;
    let mut sum = vec![vec![Q::zero(); n]; n];
    for (_, a) in parts {
        for (s, x) in sum.iter_mut().flatten().zip(a.iter().flatten()) {
            *s = &*s + x;
        }
        if !rational_definiteness(a).0 {
            return if single {
                Definiteness::Indefinite
            } else {
                Definiteness::Unknown
            };
        }
    }
    // a sum of semi-definite parts with positive weights is singular exactly where all
    // parts are, whatever the weights: the plain sum decides definiteness
    if rational_definiteness(sum).1 {
        Definiteness::Definite
    } else {
        Definiteness::Semidefinite
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mdof_algebra::{canon::canonical, parse::parse, RatFunc, Var};

    fn ex(s: &str) -> RatFunc {
        canonical(&parse(s).unwrap(), &mut |n, _, _| Ok(Var::symbol(n))).unwrap()
    }

    fn m(rows: &[&[&str]]) -> Matrix {
        Matrix::from_rows(
            rows.iter()
                .map(|r| r.iter().map(|s| ex(s)).collect())
                .collect(),
        )
    }

    #[test]
    fn chains_are_semidefinite_and_definite_when_held() {
        // a free chain: k1 (x1 - x2)^2 + k2 (x2 - x3)^2
        let free = m(&[
            &["k1", "-k1", "0"],
            &["-k1", "k1 + k2", "-k2"],
            &["0", "-k2", "k2"],
        ]);
        assert_eq!(classify(&free), Definiteness::Semidefinite);
        let held = m(&[&["k0 + k1", "-k1"], &["-k1", "k1"]]);
        assert_eq!(classify(&held), Definiteness::Definite);
        let flexible = m(&[&["3*E*I/L^3", "0"], &["0", "E*I/L^3"]]);
        assert_eq!(classify(&flexible), Definiteness::Definite);
    }

    #[test]
    fn an_inverted_pendulum_is_indefinite_only_with_numbers() {
        assert_eq!(
            classify(&m(&[&["-5", "0"], &["0", "3"]])),
            Definiteness::Indefinite
        );
        assert_eq!(classify(&m(&[&["-k"]])), Definiteness::Indefinite);
        // k L^2 - m g L: its sign depends on the values
        assert_eq!(classify(&m(&[&["k*L^2 - m*g*L"]])), Definiteness::Unknown);
    }
}
