//! Whether a symmetric matrix of the parameters is positive (semi-)definite for every
//! positive value of its parameters, proven exactly: over a common monomial denominator the
//! matrix is a sum of monomials times rational matrices, and it is semi-definite when each
//! of those is (decided by symmetric elimination in the rationals). Symbols are positive, as
//! the physical parameters they stand for. The parts are kept sparse and each decided on the
//! coordinates it touches; the work is charged to a budget of its own, past which the
//! answer is `Unknown`.

use mdof_algebra::budget::{self, Budget, Limit};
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

/// The work of deciding one matrix, in the units of `mdof_algebra::budget`: past it the
/// definiteness is not decided ([`Definiteness::Unknown`]), never an error.
const WORK: u64 = 2_000_000;

/// (semi-definite, definite) of a symmetric rational matrix, by elimination with the
/// largest positive diagonal pivot; each update charges the budget.
fn rational_definiteness(mut a: Vec<Vec<Q>>) -> (bool, bool) {
    let n = a.len();
    let mut remaining: Vec<usize> = (0..n).collect();
    let mut pivots = 0;
    while !remaining.is_empty() {
        budget::charge(remaining.len() as u64);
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
                if a[p][j].is_zero() {
                    continue;
                }
                budget::charge(1);
                let delta = &f * &a[p][j];
                a[i][j] = &a[i][j] - &delta;
            }
        }
        pivots += 1;
    }
    (true, pivots == n)
}

/// One monomial's part of a matrix: its entries, sparse (a chain's spring touches two
/// coordinates of many).
type Part = BTreeMap<(usize, usize), Q>;

/// The principal sub-matrix of a part on the coordinates it touches, dense: the part is
/// semi-definite exactly when this is (its other rows and columns are zero).
fn touched(part: &Part) -> Vec<Vec<Q>> {
    let mut index: Vec<usize> = part.keys().flat_map(|&(i, j)| [i, j]).collect();
    index.sort_unstable();
    index.dedup();
    reserve_dense(index.len());
    let at = |i: usize| index.binary_search(&i).unwrap_or(0);
    let mut a = vec![vec![Q::zero(); index.len()]; index.len()];
    for (&(i, j), c) in part {
        a[at(i)][at(j)] = c.clone();
    }
    a
}

/// Ask the budget for the memory of a dense n x n rational matrix (before it is made).
fn reserve_dense(n: usize) {
    let bytes = (n as u64)
        .saturating_mul(n as u64)
        .saturating_mul(std::mem::size_of::<Q>() as u64 + 16);
    budget::reserve(bytes);
}

/// Whether a symmetric matrix of the parameters is positive (semi-)definite for every
/// positive value of them, within its own work budget (`Unknown` past it; the deadline and
/// the memory of the whole analysis stop it as any exact stage).
pub(crate) fn classify(m: &Matrix) -> Definiteness {
    match budget::run(Budget::work(WORK), || decide(m)) {
        Ok(d) => d,
        Err(e) => {
            if e.limit != Limit::Work {
                budget::pass_on(e);
            }
            Definiteness::Unknown
        }
    }
}

/// The matrix split by monomial of a common monomial denominator; None when that does not
/// exist or a term is not a product of positive symbols.
fn parts(m: &Matrix) -> Option<BTreeMap<Vec<(String, u32)>, Part>> {
    let entries = m.to_rows();
    // a common denominator that is a positive monomial, to multiply through
    let mut scale = Poly::term(Monomial::one(), Q::one());
    for e in entries.iter().flatten() {
        let d = e.den();
        if !d.is_monomial() || d.terms()[0].1.is_negative() {
            return None;
        }
        if scale.exact_div(d).is_none() {
            scale = scale.mul(d);
        }
    }
    let mut parts: BTreeMap<Vec<(String, u32)>, Part> = BTreeMap::new();
    for (i, row) in entries.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            if e.is_zero() {
                continue;
            }
            let top = e.num().mul(&scale).exact_div(e.den())?;
            for (mono, c) in top.terms() {
                budget::charge(1);
                if mono
                    .pairs()
                    .iter()
                    .any(|(v, _)| v.is_kernel() || v.is_numeric())
                {
                    return None;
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
                parts.entry(key).or_default().insert((i, j), c.clone());
            }
        }
    }
    Some(parts)
}

fn decide(m: &Matrix) -> Definiteness {
    let n = m.rows();
    let Some(parts) = parts(m) else {
        return Definiteness::Unknown;
    };
    if parts.is_empty() {
        return Definiteness::Semidefinite;
    }
    let single = parts.len() == 1;
    reserve_dense(n);
    let mut sum = vec![vec![Q::zero(); n]; n];
    for (_, part) in parts {
        for (&(i, j), x) in &part {
            sum[i][j] = &sum[i][j] + x;
        }
        if !rational_definiteness(touched(&part)).0 {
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
