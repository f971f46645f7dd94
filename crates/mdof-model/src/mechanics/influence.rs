//! Stiffness (and damping) influence coefficients of an element network, column by
//! column: give coordinate j a unit displacement (velocity) with every other held at zero;
//! each spring (damper) is deformed by the coefficient of q_j in its elongation, and the
//! forces needed to hold each coordinate are column j of K (C):
//! `k_ij = sum_e k_e a_ei a_ej`.

use super::error::Error;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{print, RatFunc};
use mdof_input::elements::{Connector, Elements};
use mdof_input::schema::Problem;

/// One element's part of a column.
#[derive(Clone, Debug)]
pub struct Contribution {
    /// The index of the spring or damper.
    pub element: usize,
    /// Its elongation (rate) when q_j = 1 (q_j' = 1) and the others are 0.
    pub deformation: RatFunc,
    /// The force it takes to hold each coordinate it moves: (coordinate, force).
    pub holding: Vec<(usize, RatFunc)>,
}

/// Column j: the unit displacement of coordinate j.
#[derive(Clone, Debug)]
pub struct Column {
    /// The index of the coordinate given the unit displacement (j).
    pub coordinate: usize,
    /// What each element contributes: the forces that hold the displacement.
    pub contributions: Vec<Contribution>,
    /// k_1j ... k_nj.
    pub entries: Vec<RatFunc>,
}

/// The influence coefficients of an element network, column by column.
#[derive(Clone, Debug)]
pub struct Influence {
    /// K, column by column.
    pub stiffness: Vec<Column>,
    /// Empty without dampers.
    pub damping: Vec<Column>,
}

fn columns(list: &[Connector], n: usize) -> Vec<Column> {
    (0..n)
        .map(|j| {
            let mut entries = vec![RatFunc::zero(); n];
            let mut contributions = Vec::new();
            for (e, c) in list.iter().enumerate() {
                let aj = c.coefficient(j);
                if aj.is_zero() {
                    continue;
                }
                let mut holding = Vec::new();
                for (i, entry) in entries.iter_mut().enumerate() {
                    let ai = c.coefficient(i);
                    if ai.is_zero() {
                        continue;
                    }
                    let f = c.value.mul(&ai).mul(&aj);
                    *entry = entry.add(&f);
                    holding.push((i, f));
                }
                contributions.push(Contribution {
                    element: e,
                    deformation: aj,
                    holding,
                });
            }
            Column {
                coordinate: j,
                contributions,
                entries,
            }
        })
        .collect()
}

/// The stiffness and damping influence coefficients of an element network, from its springs and dampers.
pub(crate) fn influence(problem: &Problem, el: &Elements) -> Influence {
    let n = problem.coordinates.len();
    Influence {
        stiffness: columns(&el.springs, n),
        damping: if el.dampers.is_empty() {
            Vec::new()
        } else {
            columns(&el.dampers, n)
        },
    }
}

/// The matrix whose columns these are.
pub fn matrix(columns: &[Column], n: usize) -> Matrix {
    Matrix::from_fn(n, n, |i, j| {
        columns
            .get(j)
            .map_or_else(RatFunc::zero, |c| c.entries[i].clone())
    })
}

/// The influence coefficients against Lagrange's K and C.
pub(crate) fn check(
    problem: &Problem,
    inf: &Influence,
    stiffness: &Matrix,
    damping: &Matrix,
) -> Result<(), Error> {
    let n = problem.coordinates.len();
    for (columns, given, what) in [
        (&inf.stiffness, stiffness, "K"),
        (&inf.damping, damping, "C"),
    ] {
        if columns.is_empty() && given.is_zero() {
            continue;
        }
        let m = matrix(columns, n);
        for i in 0..n {
            for j in 0..n {
                if m.get(i, j) != given.get(i, j) {
                    return Err(Error::RoutesDisagree {
                        detail: format!(
                            "entry ({}, {}) of [{what}]: the influence coefficients give {}, Lagrange's equation {}",
                            i + 1,
                            j + 1,
                            print::text(m.get(i, j)),
                            print::text(given.get(i, j))
                        ),
                    });
                }
            }
        }
    }
    Ok(())
}
