//! The participation of the modes in a base motion: the influence vector iota = K^-1 b0
//! (exactly where K inverts in closed form, else in numbers), the participation factors
//! Gamma_r = phi_r^T M iota / m_r and the effective masses (phi_r^T M iota)^2 / m_r.

use super::closed::EXACT_RESPONSE_DOF;
use super::routes::NumericSystem;
use super::{Participation, Request, Setup};
use crate::modal::eigen::{self, Dense};
use crate::Forms;
use mdof_algebra::RatFunc;

/// The participation of the modes in each base motion that moves the system statically.
pub(super) fn participations(
    setup: &Setup,
    request: &Request,
    parts: &[[Vec<RatFunc>; 3]],
    system: &NumericSystem,
) -> Vec<Participation> {
    request
        .inputs
        .iter()
        .enumerate()
        .filter(|(i, input)| input.is_base() && parts[*i][0].iter().any(|x| !x.is_zero()))
        .map(|(i, _)| {
            participate(
                i,
                &parts[i][0],
                setup,
                system.mass.as_ref(),
                system.stiffness.as_ref(),
            )
        })
        .collect()
}

fn participate(
    input: usize,
    b0: &[RatFunc],
    setup: &Setup,
    m: Option<&Dense>,
    k: Option<&Dense>,
) -> Participation {
    let lin = setup.linear;
    let n = lin.mass.rows();
    let influence_exact = (n <= EXACT_RESPONSE_DOF * 2)
        .then(|| lin.stiffness.inverse())
        .flatten()
        .map(|inv| inv.mul_vec(b0));
    let value = setup.value;
    let influence: Option<Vec<f64>> = match &influence_exact {
        Some(v) => v.iter().map(|x| x.eval_f64(value)).collect(),
        None => {
            let bv: Option<Vec<f64>> = b0.iter().map(|x| x.eval_f64(value)).collect();
            match (k, bv) {
                (Some(k), Some(b)) => solve_real(k, &b),
                _ => None,
            }
        }
    };
    let factors_exact = match (&influence_exact, &setup.shapes) {
        (Some(iota), Some(shapes)) => {
            let miota = lin.mass.mul_vec(iota);
            shapes
                .iter()
                .map(|u| {
                    let top = u
                        .iter()
                        .zip(&miota)
                        .fold(RatFunc::zero(), |s, (a, b)| s.add(&a.mul(b)));
                    top.div(&lin.mass.inner(u, u))
                })
                .collect::<Option<Vec<RatFunc>>>()
        }
        _ => None,
    };
    let (mut factors, mut effective, mut total) = (None, None, None);
    if let (Some(iota), Some(m), Some(sol)) = (&influence, m, setup.solution) {
        let miota = eigen::mat_vec(m, iota);
        let tops: Vec<f64> = sol.modes.iter().map(|u| eigen::dot(u, &miota)).collect();
        factors = Some(
            tops.iter()
                .zip(&sol.modal_mass)
                .map(|(t, mr)| t / mr)
                .collect(),
        );
        effective = Some(
            tops.iter()
                .zip(&sol.modal_mass)
                .map(|(t, mr)| t * t / mr)
                .collect(),
        );
        total = Some(eigen::dot(iota, &miota));
    }
    Participation {
        input,
        influence: Forms {
            symbolic: influence_exact,
            at_values: None,
            numeric: influence,
        },
        factors: Forms {
            symbolic: factors_exact,
            at_values: None,
            numeric: factors,
        },
        effective_masses: effective,
        total,
    }
}

/// K x = b by Gaussian elimination with partial pivoting; None when K is singular.
fn solve_real(k: &Dense, b: &[f64]) -> Option<Vec<f64>> {
    let n = k.len();
    let mut a: Vec<Vec<f64>> = k
        .iter()
        .zip(b)
        .map(|(r, x)| {
            let mut row = r.clone();
            row.push(*x);
            row
        })
        .collect();
    let scale = k.iter().flatten().fold(0.0f64, |s, x| s.max(x.abs()));
    for col in 0..n {
        let p = (col..n).max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))?;
        if a[p][col].abs() <= 1e-12 * scale {
            return None;
        }
        a.swap(col, p);
        let pivot = a[col].clone();
        for row in a.iter_mut().skip(col + 1) {
            let f = row[col] / pivot[col];
            for (x, p) in row.iter_mut().zip(&pivot).skip(col) {
                *x -= f * p;
            }
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|j| a[i][j] * x[j]).sum();
        x[i] = (a[i][n] - s) / a[i][i];
    }
    Some(x)
}
