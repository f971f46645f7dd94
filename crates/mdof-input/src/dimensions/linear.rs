//! Linear forms in the unknown dimensions: a dimension as a known part plus rational
//! multiples of unknowns (the dimensions of the coordinates, of parameters without a unit and
//! of bare numbers), and the solver that keeps their equations in reduced row echelon form.

use super::dimension::{q, Dimension};
use mdof_algebra::poly::Q;
use std::collections::BTreeMap;

/// A dimension as a linear form: a known part plus rational multiples of unknowns.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Lin {
    pub(super) known: [Q; 4],
    pub(super) terms: BTreeMap<usize, Q>,
}

impl Lin {
    pub(super) fn of(d: [i64; 4]) -> Lin {
        Lin {
            known: d.map(q),
            terms: BTreeMap::new(),
        }
    }
    pub(super) fn one() -> Lin {
        Lin::of([0, 0, 0, 0])
    }
    pub(super) fn unknown(u: usize) -> Lin {
        let mut l = Lin::one();
        l.terms.insert(u, Q::one());
        l
    }
    pub(super) fn known(d: &Dimension) -> Lin {
        Lin {
            known: d.0.clone(),
            terms: BTreeMap::new(),
        }
    }
    pub(super) fn add(&self, o: &Lin) -> Lin {
        let mut out = self.clone();
        for (a, b) in out.known.iter_mut().zip(&o.known) {
            *a += b;
        }
        for (u, c) in &o.terms {
            let e = out.terms.entry(*u).or_insert_with(Q::zero);
            *e += c;
            if e.is_zero() {
                out.terms.remove(u);
            }
        }
        out
    }
    pub(super) fn scale(&self, k: &Q) -> Lin {
        if k.is_zero() {
            return Lin::one();
        }
        Lin {
            known: self.known.clone().map(|x| x * k),
            terms: self.terms.iter().map(|(u, c)| (*u, c * k)).collect(),
        }
    }
    pub(super) fn sub(&self, o: &Lin) -> Lin {
        self.add(&o.scale(&q(-1)))
    }
}

pub(super) fn energy() -> Lin {
    Lin::of([1, 2, -2, 0])
}
pub(super) fn power() -> Lin {
    Lin::of([1, 2, -3, 0])
}
pub(super) fn time() -> Lin {
    Lin::of([0, 0, 1, 0])
}

/// Linear equations in the unknowns, kept in reduced row echelon form; each row is
/// `unknown[pivot] + sum c_j unknown[j] = rhs`, one for kg, m and s alike.
#[derive(Clone, Default)]
pub(super) struct Solver {
    rows: Vec<(usize, BTreeMap<usize, Q>, [Q; 3])>,
}

impl Solver {
    /// Add `lin = 0`; false (and nothing added) when it contradicts the equations so far.
    pub(super) fn add(&mut self, lin: &Lin) -> bool {
        let mut coeffs = lin.terms.clone();
        let mut rhs = [-&lin.known[0], -&lin.known[1], -&lin.known[2]];
        for (pivot, row, r) in &self.rows {
            if let Some(c) = coeffs.get(pivot).cloned() {
                for (u, x) in row {
                    let e = coeffs.entry(*u).or_insert_with(Q::zero);
                    *e -= &(&c * x);
                }
                for (a, b) in rhs.iter_mut().zip(r) {
                    *a -= &(&c * b);
                }
            }
        }
        coeffs.retain(|_, c| !c.is_zero());
        let Some((&pivot, lead)) = coeffs.iter().next() else {
            return rhs.iter().all(Q::is_zero);
        };
        let inv = lead.recip();
        let coeffs: BTreeMap<usize, Q> = coeffs.iter().map(|(u, c)| (*u, c * &inv)).collect();
        let rhs = rhs.map(|x| x * &inv);
        for (_, row, r) in &mut self.rows {
            if let Some(c) = row.get(&pivot).cloned() {
                for (u, x) in &coeffs {
                    let e = row.entry(*u).or_insert_with(Q::zero);
                    *e -= &(&c * x);
                }
                row.retain(|_, x| !x.is_zero());
                for (a, b) in r.iter_mut().zip(&rhs) {
                    *a -= &(&c * b);
                }
            }
        }
        self.rows.push((pivot, coeffs, rhs));
        true
    }

    /// The dimension of an unknown, if the equations fix it.
    pub(super) fn value(&self, u: usize) -> Option<[Q; 3]> {
        self.rows
            .iter()
            .find(|(p, row, _)| *p == u && row.len() == 1)
            .map(|(_, _, r)| r.clone())
    }

    /// The form with every fixed unknown replaced by its dimension.
    pub(super) fn eval(&self, lin: &Lin) -> Lin {
        let mut out = Lin {
            known: lin.known.clone(),
            terms: BTreeMap::new(),
        };
        for (u, c) in &lin.terms {
            match self.value(*u) {
                Some(v) => {
                    for (a, b) in out.known.iter_mut().zip(&v) {
                        *a += &(c * b);
                    }
                }
                None => {
                    out.terms.insert(*u, c.clone());
                }
            }
        }
        out
    }
}
