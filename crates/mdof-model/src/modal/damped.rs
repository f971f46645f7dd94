//! Damped free vibration in floating point: the state-space (first-order) eigenproblem of
//! M x'' + C x' + K x = 0, with y = (x, x') and A = [[0, I], [-M^-1 K, -M^-1 C]]; its
//! eigenvalues s = -zeta omega +- j omega_d, damping ratios, damped frequencies and complex
//! mode shapes, with the residual of every eigenpair.

use super::eigen::{cholesky, mat_vec, Dense, ModalError};
use faer::Mat;

/// One damped mode: a conjugate pair s, s* (or one real root of an over-damped motion).
#[derive(Clone, Debug, PartialEq)]
pub struct DampedMode {
    /// The eigenvalue with non-negative imaginary part.
    pub re: f64,
    /// The imaginary part, the damped frequency (non-negative).
    pub im: f64,
    /// |s|: the undamped natural frequency of the pair.
    pub undamped: f64,
    /// -Re(s)/|s|; above 0 the motion decays, below 0 it grows.
    pub ratio: f64,
    /// Im(s), the damped natural frequency (0 for a real root).
    pub damped: f64,
    /// A real root: no oscillation (over-damped), one of a pair of real roots.
    pub overdamped: bool,
    /// The displacement part of the eigenvector, scaled so its largest component is 1.
    pub shape: Vec<(f64, f64)>,
}

/// The smallest eigenvalue of a symmetric matrix relative to its largest magnitude; below
/// zero (beyond rounding) the matrix is not positive semi-definite.
pub fn smallest_relative_eigenvalue(a: &Dense) -> Result<f64, ModalError> {
    let n = a.len();
    if a.iter().flatten().any(|x| !x.is_finite()) {
        return Err(ModalError::NotFinite);
    }
    super::charge_dense(n, 4, 8);
    let m = Mat::from_fn(n, n, |i, j| 0.5 * (a[i][j] + a[j][i]));
    let s = m
        .self_adjoint_eigenvalues(faer::Side::Lower)
        .map_err(|_| ModalError::NoConvergence)?;
    let biggest = s.iter().fold(0.0f64, |acc, x| acc.max(x.abs()));
    if biggest == 0.0 {
        return Ok(0.0);
    }
    Ok(s.iter().copied().fold(f64::INFINITY, f64::min) / biggest)
}

/// M^-1 B through the Cholesky factor of M.
fn solve_mass(l: &Dense, b: &Dense) -> Dense {
    let n = l.len();
    let cols = b.first().map_or(0, Vec::len);
    let mut x = vec![vec![0.0; cols]; n];
    for c in 0..cols {
        mdof_algebra::budget::checkpoint();
        // L y = b
        let mut y = vec![0.0; n];
        for i in 0..n {
            let mut s = b[i][c];
            for k in 0..i {
                s -= l[i][k] * y[k];
            }
            y[i] = s / l[i][i];
        }
        // L^T x = y
        for i in (0..n).rev() {
            let mut s = y[i];
            for k in i + 1..n {
                s -= l[k][i] * x[k][c];
            }
            x[i][c] = s / l[i][i];
        }
    }
    x
}

/// The damped modes, ascending in |s|, one per conjugate pair.
pub fn damped_modes(
    mass: &Dense,
    damping: &Dense,
    stiffness: &Dense,
) -> Result<Vec<DampedMode>, ModalError> {
    let n = mass.len();
    if damping
        .iter()
        .chain(stiffness)
        .flatten()
        .any(|x| !x.is_finite())
    {
        return Err(ModalError::NotFinite);
    }
    // the state-space matrix is 2n x 2n, its eigenvectors complex
    super::charge_dense(2 * n, 8, 16);
    let l = cholesky(mass)?;
    let mk = solve_mass(&l, stiffness);
    let mc = solve_mass(&l, damping);
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - n == i)),
        (false, true) => -mk[i - n][j],
        (false, false) => -mc[i - n][j - n],
    });
    let evd = a.eigen().map_err(|_| ModalError::NoConvergence)?;
    let s = evd.S().column_vector();
    let u = evd.U();
    let scale = (0..2 * n)
        .map(|i| (s[i].re * s[i].re + s[i].im * s[i].im).sqrt())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let mut out: Vec<DampedMode> = Vec::new();
    for r in 0..2 * n {
        let (re, im) = (s[r].re, s[r].im);
        // one of each conjugate pair: the one with the positive imaginary part
        if im < -1e-12 * scale {
            continue;
        }
        let real = im.abs() <= 1e-12 * scale;
        let im = if real { 0.0 } else { im };
        let mut shape: Vec<(f64, f64)> = (0..n).map(|i| (u[(i, r)].re, u[(i, r)].im)).collect();
        // scale by the component of largest magnitude: it becomes 1
        let (k, _) = shape
            .iter()
            .enumerate()
            .map(|(i, (a, b))| (i, a * a + b * b))
            .fold((0, -1.0), |best, x| if x.1 > best.1 { x } else { best });
        let (pr, pi) = shape[k];
        let d = pr * pr + pi * pi;
        if d > 0.0 {
            for z in &mut shape {
                let (a, b) = *z;
                *z = ((a * pr + b * pi) / d, (b * pr - a * pi) / d);
                if z.0.abs() < 1e-13 {
                    z.0 = 0.0;
                }
                if z.1.abs() < 1e-13 {
                    z.1 = 0.0;
                }
            }
        }
        let undamped = (re * re + im * im).sqrt();
        out.push(DampedMode {
            re,
            im,
            undamped,
            ratio: if undamped > 0.0 { -re / undamped } else { 0.0 },
            damped: im,
            overdamped: real,
            shape,
        });
    }
    out.sort_by(|a, b| a.undamped.total_cmp(&b.undamped));
    Ok(out)
}

/// max |(K + s C + s^2 M) x| relative, over the damped modes (complex arithmetic).
pub fn residual(mass: &Dense, damping: &Dense, stiffness: &Dense, modes: &[DampedMode]) -> f64 {
    let mut worst = 0.0f64;
    for md in modes {
        let (xr, xi): (Vec<f64>, Vec<f64>) = md.shape.iter().copied().unzip();
        let (s_re, s_im) = (md.re, md.im);
        let (s2_re, s2_im) = (s_re * s_re - s_im * s_im, 2.0 * s_re * s_im);
        let (kr, ki) = (mat_vec(stiffness, &xr), mat_vec(stiffness, &xi));
        let (cr, ci) = (mat_vec(damping, &xr), mat_vec(damping, &xi));
        let (mr, mi) = (mat_vec(mass, &xr), mat_vec(mass, &xi));
        let mut num = 0.0f64;
        let mut den = 0.0f64;
        for i in 0..xr.len() {
            let re = kr[i] + (s_re * cr[i] - s_im * ci[i]) + (s2_re * mr[i] - s2_im * mi[i]);
            let im = ki[i] + (s_re * ci[i] + s_im * cr[i]) + (s2_re * mi[i] + s2_im * mr[i]);
            num = num.max((re * re + im * im).sqrt());
            den = den.max((kr[i] * kr[i] + ki[i] * ki[i]).sqrt()).max(
                (s2_re * s2_re + s2_im * s2_im).sqrt() * (mr[i] * mr[i] + mi[i] * mi[i]).sqrt(),
            );
        }
        worst = worst.max(num / den.max(f64::MIN_POSITIVE));
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_damped_oscillator() {
        // m = 1, c = 0.4, k = 4: omega = 2, zeta = 0.1, omega_d = 2 sqrt(0.99)
        let modes = damped_modes(&vec![vec![1.0]], &vec![vec![0.4]], &vec![vec![4.0]]).unwrap();
        assert_eq!(modes.len(), 1);
        let m = &modes[0];
        assert!((m.undamped - 2.0).abs() < 1e-12);
        assert!((m.ratio - 0.1).abs() < 1e-12);
        assert!((m.damped - 2.0 * 0.99f64.sqrt()).abs() < 1e-12);
        assert!(!m.overdamped);
        let r = residual(&vec![vec![1.0]], &vec![vec![0.4]], &vec![vec![4.0]], &modes);
        assert!(r < 1e-12, "{r}");
    }

    #[test]
    fn an_overdamped_oscillator_has_two_real_roots() {
        // m = 1, c = 5, k = 4: s = -1 and -4
        let modes = damped_modes(&vec![vec![1.0]], &vec![vec![5.0]], &vec![vec![4.0]]).unwrap();
        assert_eq!(modes.len(), 2);
        assert!(modes.iter().all(|m| m.overdamped));
        assert!((modes[0].re + 1.0).abs() < 1e-10 && (modes[1].re + 4.0).abs() < 1e-10);
    }

    #[test]
    fn semi_definiteness() {
        assert!(
            smallest_relative_eigenvalue(&vec![vec![1.0, -1.0], vec![-1.0, 1.0]])
                .unwrap()
                .abs()
                < 1e-14
        );
        assert!(
            smallest_relative_eigenvalue(&vec![vec![-1.0, 0.0], vec![0.0, 2.0]]).unwrap() < -0.4
        );
    }
}
