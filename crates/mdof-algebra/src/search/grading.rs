//! Homogeneity: the gradings of a polynomial, and the variables they let the search set
//! to 1. A grading is an integer weight per variable under which every term of p has the
//! same weighted degree (det(K - lambda M) has one for the masses, with lambda of weight
//! -1, one for the stiffnesses, with lambda of weight 1, and often one for the lengths).
//! The factors of a polynomial homogeneous under a grading are homogeneous under it
//! (the product of the highest and of the lowest parts of two factors is not zero), so a
//! variable of non-zero weight can be set to 1 and put back in every factor afterwards:
//! its exponent in each term is what makes the term's weighted degree that of the
//! factor. The gradings are the integer kernel of the differences of the exponent
//! vectors; in reduced echelon form over the parameters each has a pivot parameter of
//! weight zero in all the others, and every pivot is set to 1 at once.

use crate::poly::{Monomial, Poly, Q};
use crate::var::Var;
use num_traits::Zero;

/// One grading: its pivot, the pivot's weight, and the weights of the variables that are
/// not pivots (those of the other pivots are zero).
type Grading = (Var, i64, Vec<(Var, i64)>);

/// Gradings of a polynomial, each with the parameter it sets to 1.
#[derive(Clone, Debug, Default)]
pub(crate) struct Gradings {
    rows: Vec<Grading>,
}

impl Gradings {
    /// The gradings of p, with x (the main variable) never a pivot.
    pub(crate) fn of(p: &Poly, x: Var) -> Gradings {
        let mut vars = super::screen::parameters(p, x);
        if vars.is_empty() {
            return Gradings::default();
        }
        vars.push(x);
        let Some(space) = row_space(p, &vars) else {
            return Gradings::default();
        };
        let kernel = reduced(kernel(&space, vars.len()));
        let mut rows = Vec::new();
        for w in &kernel {
            let Some(pivot) = (0..vars.len() - 1).find(|&j| !w[j].is_zero()) else {
                continue;
            };
            let Some(w) = integers(w) else {
                continue;
            };
            let others = (0..vars.len())
                .filter(|&j| j != pivot && w[j] != 0)
                .map(|j| (vars[j], w[j]))
                .collect();
            rows.push((vars[pivot], w[pivot], others));
        }
        Gradings { rows }
    }

    /// Whether there is nothing to set to 1.
    #[cfg(test)]
    pub(crate) fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// p with every pivot set to 1.
    pub(crate) fn dehomogenise(&self, p: &Poly) -> Poly {
        if self.rows.is_empty() {
            return p.clone();
        }
        let pivot = |v: Var| self.rows.iter().any(|r| r.0 == v);
        Poly::from_terms(p.terms().iter().map(|(m, c)| {
            let pairs = m.pairs().iter().copied().filter(|&(v, _)| !pivot(v));
            (Monomial::from_pairs(pairs.collect()), c.clone())
        }))
    }

    /// Every pivot put back in f (a factor of the dehomogenised polynomial), or None when
    /// f is homogeneous under some grading in no way (it is then no such factor).
    pub(crate) fn rehomogenise(&self, f: &Poly) -> Option<Poly> {
        if self.rows.is_empty() {
            return Some(f.clone());
        }
        let mut exponents: Vec<Vec<(Var, u32)>> =
            f.terms().iter().map(|(m, _)| m.pairs().to_vec()).collect();
        for (pivot, weight, others) in &self.rows {
            let degrees: Vec<i64> = f
                .terms()
                .iter()
                .map(|(m, _)| others.iter().map(|&(v, w)| w * m.degree(v) as i64).sum())
                .collect();
            let top = if *weight > 0 {
                degrees.iter().max()
            } else {
                degrees.iter().min()
            };
            let top = *top?;
            for (pairs, t) in exponents.iter_mut().zip(&degrees) {
                let diff = top - t;
                if diff % weight != 0 {
                    return None;
                }
                pairs.push((*pivot, u32::try_from(diff / weight).ok()?));
            }
        }
        Some(Poly::from_terms(exponents.into_iter().zip(f.terms()).map(
            |(pairs, (_, c))| (Monomial::from_pairs(pairs), c.clone()),
        )))
    }
}

/// A basis of the span of the differences of p's exponent vectors, in echelon form with
/// integer entries; None if an entry outgrows i128.
fn row_space(p: &Poly, vars: &[Var]) -> Option<Vec<Vec<i128>>> {
    let exps = |m: &Monomial| -> Vec<i128> { vars.iter().map(|&v| m.degree(v) as i128).collect() };
    let mut terms = p.terms().iter();
    let first = exps(&terms.next()?.0);
    let mut basis: Vec<(usize, Vec<i128>)> = Vec::new();
    crate::budget::charge(p.len() as u64);
    for (m, _) in terms {
        if basis.len() == vars.len() {
            break;
        }
        let mut row: Vec<i128> = exps(m).iter().zip(&first).map(|(a, b)| a - b).collect();
        for (col, b) in &basis {
            let c = row[*col];
            if c == 0 {
                continue;
            }
            let k = b[*col];
            for (x, y) in row.iter_mut().zip(b) {
                *x = x.checked_mul(k)?.checked_sub(c.checked_mul(*y)?)?;
            }
            let g = row.iter().fold(0i128, |g, &x| gcd(g, x));
            if g > 1 {
                row.iter_mut().for_each(|x| *x /= g);
            }
        }
        if let Some(col) = row.iter().position(|&x| x != 0) {
            basis.push((col, row));
        }
    }
    Some(basis.into_iter().map(|b| b.1).collect())
}

fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.abs(), b.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// Rows in reduced echelon form over Q, zero rows dropped.
fn reduced(mut rows: Vec<Vec<Q>>) -> Vec<Vec<Q>> {
    let cols = rows.first().map_or(0, Vec::len);
    let mut r = 0;
    for c in 0..cols {
        let Some(p) = (r..rows.len()).find(|&i| !rows[i][c].is_zero()) else {
            continue;
        };
        rows.swap(r, p);
        let inv = rows[r][c].recip();
        rows[r].iter_mut().for_each(|x| *x = &*x * &inv);
        for i in 0..rows.len() {
            if i != r && !rows[i][c].is_zero() {
                let k = rows[i][c].clone();
                let pivot_row = rows[r].clone();
                for (x, y) in rows[i].iter_mut().zip(&pivot_row) {
                    *x -= &k * y;
                }
            }
        }
        r += 1;
    }
    rows.truncate(r);
    rows
}

/// A basis of the vectors w with row . w = 0 for every row.
fn kernel(space: &[Vec<i128>], n: usize) -> Vec<Vec<Q>> {
    let rows = reduced(
        space
            .iter()
            .map(|r| r.iter().map(|&x| Q::from_integer(x.into())).collect())
            .collect(),
    );
    let pivots: Vec<usize> = rows
        .iter()
        .map(|r| r.iter().position(|x| !x.is_zero()).expect("no zero rows"))
        .collect();
    (0..n)
        .filter(|j| !pivots.contains(j))
        .map(|free| {
            let mut w = vec![Q::zero(); n];
            w[free] = Q::from_integer(1.into());
            for (row, &p) in rows.iter().zip(&pivots) {
                w[p] = -row[free].clone();
            }
            w
        })
        .collect()
}

/// A rational vector scaled to coprime integers; None if they outgrow i64.
fn integers(w: &[Q]) -> Option<Vec<i64>> {
    use num_integer::Integer;
    let den = w
        .iter()
        .fold(num_bigint::BigInt::from(1), |l, x| l.lcm(&x.denom()));
    let ints: Vec<num_bigint::BigInt> = w
        .iter()
        .map(|x| (x * Q::from_integer(den.clone())).to_integer())
        .collect();
    let g = ints
        .iter()
        .fold(num_bigint::BigInt::zero(), |g, x| g.gcd(x));
    ints.iter().map(|x| i64::try_from(x / &g).ok()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(s: &str) -> Poly {
        s.parse::<crate::RatFunc>().unwrap().num().clone()
    }

    #[test]
    fn a_frequency_equation_dehomogenises_to_one_parameter() {
        let x = Var::symbol("lambda");
        // det(K - lambda M) for masses M + mB/4, 2M + mB/4, M + mB/4 on k[2 -1; -1 2 -1; -1 2]
        let f = poly("(4*M + mB)*lambda - 8*k");
        let p = f.mul(&poly(
            "(4*M + mB)*(8*M + mB)*lambda^2 - 4*k*(16*M + 3*mB)*lambda + 32*k^2",
        ));
        let g = Gradings::of(&p, x);
        assert_eq!(g.rows.len(), 2);
        let flat = g.dehomogenise(&p);
        assert_eq!(super::super::screen::parameters(&flat, x).len(), 1);
        let back = g.rehomogenise(&g.dehomogenise(&f)).unwrap();
        assert_eq!(back, f);
        // a polynomial with no grading is left alone
        let q = poly("lambda^3 + a*lambda + a^2 + 1");
        assert!(Gradings::of(&q, x).is_empty());
    }
}
