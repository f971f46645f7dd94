//! The receptances in numbers at every frequency, by three routes: the direct solve of
//! `Z(omega) X = b` (complex LU with partial pivoting), the modal sum over the real modes
//! (`H = sum phi phi^T b / (k_r - omega^2 m_r + j omega c_r)`, one matrix product for a
//! sweep), and for non-proportional damping the sum over the complex modes of the
//! state-space form (`H = sum psi psi^T b / (a_r (j omega - s_r))`,
//! `a_r = psi^T (2 s_r M + C) psi`).

use crate::modal::eigen::{Dense, ModalError};
use faer::linalg::solvers::Solve;
use faer::{c64, Mat};

/// An input's excitation vector `b(omega) = b0 + j omega b1 - omega^2 b2`: a unit force
/// (`b0 = e_l`), or a base motion's stiffness, damping and inertia couplings.
#[derive(Clone, Debug)]
pub struct Excitation {
    /// The stiffness part, one entry per coordinate.
    pub(crate) b0: Vec<f64>,
    /// The damping part (times j omega).
    pub(crate) b1: Vec<f64>,
    /// The inertia part (times -omega^2).
    pub(crate) b2: Vec<f64>,
}

impl Excitation {
    /// A unit force on coordinate `l` of `n`.
    pub fn unit(n: usize, l: usize) -> Excitation {
        let mut b0 = vec![0.0; n];
        b0[l] = 1.0;
        Excitation {
            b0,
            b1: vec![0.0; n],
            b2: vec![0.0; n],
        }
    }

    /// b at omega = `w` (rad/s).
    pub(crate) fn at(&self, w: f64) -> Vec<c64> {
        (0..self.b0.len())
            .map(|a| c64::new(self.b0[a] - w * w * self.b2[a], w * self.b1[a]))
            .collect()
    }

    /// The projections on a vector: (u.b0, u.b1, u.b2).
    fn project(&self, u: &[f64]) -> [f64; 3] {
        let d = |b: &[f64]| u.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        [d(&self.b0), d(&self.b1), d(&self.b2)]
    }
}

/// Responses `[frequency][input][output]`; None at a frequency where Z is singular.
pub(crate) type Sweep = Vec<Option<Vec<Vec<c64>>>>;

fn finite(a: &Dense) -> bool {
    a.iter().flatten().all(|x| x.is_finite())
}

/// The direct route: one LU of Z(omega) per frequency, every input solved with it.
pub fn direct(
    m: &Dense,
    c: &Dense,
    k: &Dense,
    inputs: &[Excitation],
    outputs: &[usize],
    omegas: &[f64],
) -> Result<Sweep, ModalError> {
    if !(finite(m) && finite(c) && finite(k)) {
        return Err(ModalError::NotFinite);
    }
    Ok(omegas
        .iter()
        .map(|&w| solve_at(m, c, k, inputs, w).map(|x| pick(&x, outputs)))
        .collect())
}

fn pick(x: &[Vec<c64>], outputs: &[usize]) -> Vec<Vec<c64>> {
    x.iter()
        .map(|col| outputs.iter().map(|&o| col[o]).collect())
        .collect()
}

/// `Z(omega)^-1 b` for every input (every coordinate), or None when Z is singular there.
pub(crate) fn solve_at(
    m: &Dense,
    c: &Dense,
    k: &Dense,
    inputs: &[Excitation],
    w: f64,
) -> Option<Vec<Vec<c64>>> {
    let n = m.len();
    crate::modal::charge_dense(n, 3, 16);
    let z = Mat::from_fn(n, n, |a, b| {
        c64::new(k[a][b] - w * w * m[a][b], w * c[a][b])
    });
    let size = (0..n)
        .map(|a| (0..n).map(|b| z[(a, b)].norm()).sum::<f64>())
        .fold(0.0, f64::max);
    let lu = z.partial_piv_lu();
    let mut rhs = Mat::from_fn(n, inputs.len(), |a, i| inputs[i].at(w)[a]);
    let b = rhs.clone();
    lu.solve_in_place(rhs.as_mut());
    let mut out = Vec::with_capacity(inputs.len());
    for i in 0..inputs.len() {
        let x: Vec<c64> = (0..n).map(|a| rhs[(a, i)]).collect();
        if x.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
            return None;
        }
        // the residual of the solve: a singular Z shows here
        let xn = x.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let bn = (0..n).map(|a| b[(a, i)].norm()).fold(0.0, f64::max);
        let mut r = 0.0f64;
        for a in 0..n {
            let mut s = -b[(a, i)];
            for (bb, xb) in x.iter().enumerate() {
                s += z[(a, bb)] * xb;
            }
            r = r.max(s.norm());
        }
        if r > 1e-8 * (size * xn + bn).max(f64::MIN_POSITIVE) {
            return None;
        }
        out.push(x);
    }
    Some(out)
}

/// The real modes as the modal route uses them.
#[derive(Clone, Debug)]
pub struct RealModes {
    /// `shapes[r]`, every coordinate.
    pub shapes: Vec<Vec<f64>>,
    /// m_r = phi_r^T M phi_r.
    pub mass: Vec<f64>,
    /// k_r = phi_r^T K phi_r.
    pub stiffness: Vec<f64>,
    /// c_r = phi_r^T C phi_r (or 2 zeta_r omega_r m_r for modal damping).
    pub damping: Vec<f64>,
}

/// The modal route over the real modes: for each input the modal responses of the whole
/// sweep, then one product with the modal matrix's output rows.
pub fn modal(modes: &RealModes, inputs: &[Excitation], outputs: &[usize], omegas: &[f64]) -> Sweep {
    let nm = modes.shapes.len();
    let nf = omegas.len();
    let phi = Mat::from_fn(outputs.len(), nm, |o, r| modes.shapes[r][outputs[o]]);
    let mut singular = vec![false; nf];
    let mut per_input: Vec<(Mat<f64>, Mat<f64>)> = Vec::with_capacity(inputs.len());
    for b in inputs {
        let proj: Vec<[f64; 3]> = modes.shapes.iter().map(|u| b.project(u)).collect();
        let mut qr = Mat::<f64>::zeros(nm, nf);
        let mut qi = Mat::<f64>::zeros(nm, nf);
        for (f, &w) in omegas.iter().enumerate() {
            for r in 0..nm {
                let d = c64::new(
                    modes.stiffness[r] - w * w * modes.mass[r],
                    w * modes.damping[r],
                );
                let p = proj[r];
                let force = c64::new(p[0] - w * w * p[2], w * p[1]);
                if force.norm() == 0.0 {
                    continue;
                }
                if d.norm() == 0.0 {
                    singular[f] = true;
                    continue;
                }
                let q = force / d;
                qr[(r, f)] = q.re;
                qi[(r, f)] = q.im;
            }
        }
        per_input.push((&phi * &qr, &phi * &qi));
    }
    (0..nf)
        .map(|f| {
            (!singular[f]).then(|| {
                per_input
                    .iter()
                    .map(|(hr, hi)| {
                        (0..outputs.len())
                            .map(|o| c64::new(hr[(o, f)], hi[(o, f)]))
                            .collect()
                    })
                    .collect()
            })
        })
        .collect()
}

/// The complex modes of the state-space form, as the modal route uses them.
#[derive(Clone, Debug)]
pub struct ComplexModes {
    /// The eigenvalues s_r, both of each conjugate pair.
    pub poles: Vec<c64>,
    /// The displacement parts psi_r (every coordinate).
    pub(crate) shapes: Vec<Vec<c64>>,
    /// a_r = psi_r^T (2 s_r M + C) psi_r.
    pub norms: Vec<c64>,
    /// Rigid-body modes without damping, kept as real modes: (shape, modal mass).
    pub(crate) rigid: Vec<(Vec<f64>, f64)>,
}

/// The complex modes, in the coordinates of the real modes (rigid-body modes that the
/// damping does not touch kept apart): None when the eigenproblem is defective.
pub(crate) fn complex_modes(
    m: &Dense,
    c: &Dense,
    k: &Dense,
    real: &[Vec<f64>],
) -> Result<Option<ComplexModes>, ModalError> {
    let n = m.len();
    if !(finite(m) && finite(c) && finite(k)) {
        return Err(ModalError::NotFinite);
    }
    let mv = |a: &Dense, x: &[f64]| -> Vec<f64> {
        a.iter()
            .map(|row| row.iter().zip(x).map(|(p, q)| p * q).sum())
            .collect()
    };
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    let mr: Vec<f64> = real.iter().map(|u| dot(u, &mv(m, u))).collect();
    let kr: Vec<f64> = real.iter().map(|u| dot(u, &mv(k, u))).collect();
    let cm: Dense = real
        .iter()
        .map(|u| real.iter().map(|v| dot(u, &mv(c, v))).collect())
        .collect();
    let kscale = kr
        .iter()
        .fold(0.0f64, |a, x| a.max(x.abs()))
        .max(f64::MIN_POSITIVE);
    let cscale = cm
        .iter()
        .flatten()
        .fold(0.0f64, |a, x| a.max(x.abs()))
        .max(f64::MIN_POSITIVE);
    let rigid_idx: Vec<usize> = (0..real.len())
        .filter(|&r| {
            kr[r].abs() <= 1e-10 * kscale && cm[r].iter().all(|x| x.abs() <= 1e-12 * cscale)
        })
        .collect();
    let e: Vec<usize> = (0..real.len()).filter(|r| !rigid_idx.contains(r)).collect();
    let ne = e.len();
    crate::modal::charge_dense(2 * ne, 8, 16);
    // A = [[0, I], [-M^-1 K, -M^-1 C]] in the elastic modal coordinates (M, K diagonal)
    let a = Mat::from_fn(2 * ne, 2 * ne, |i, j| match (i < ne, j < ne) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - ne == i)),
        (false, true) => {
            let r = i - ne;
            if j == r {
                -kr[e[r]] / mr[e[r]]
            } else {
                0.0
            }
        }
        (false, false) => -cm[e[i - ne]][e[j - ne]] / mr[e[i - ne]],
    });
    let mut poles = Vec::new();
    let mut shapes = Vec::new();
    let mut norms = Vec::new();
    if ne > 0 {
        let evd = a.eigen().map_err(|_| ModalError::NoConvergence)?;
        let s = evd.S().column_vector();
        let u = evd.U();
        for r in 0..2 * ne {
            let sr = c64::new(s[r].re, s[r].im);
            let mut psi: Vec<c64> = (0..ne)
                .map(|i| c64::new(u[(i, r)].re, u[(i, r)].im))
                .collect();
            // scaled so that the physical shape's largest component is 1
            let phys0: Vec<c64> = (0..n)
                .map(|x| (0..ne).fold(c64::new(0.0, 0.0), |acc, i| acc + psi[i] * real[e[i]][x]))
                .collect();
            if let Some(big) = phys0
                .iter()
                .copied()
                .max_by(|a, b| a.norm().total_cmp(&b.norm()))
                .filter(|b| b.norm() > 0.0)
            {
                for x in &mut psi {
                    *x /= big;
                }
            }
            // a_r = psi^T (2 s M + C) psi, in modal coordinates
            let mut ar = c64::new(0.0, 0.0);
            for i in 0..ne {
                let mut row = psi[i] * (sr * 2.0 * mr[e[i]]);
                for j in 0..ne {
                    row += psi[j] * cm[e[i]][e[j]];
                }
                ar += psi[i] * row;
            }
            let size: f64 = psi.iter().map(|x| x.norm_sqr()).sum::<f64>()
                * (sr.norm() * mr.iter().fold(0.0f64, |a, x| a.max(*x)) + cscale);
            if ar.norm() <= 1e-10 * size {
                return Ok(None);
            }
            // back to physical coordinates
            let phys: Vec<c64> = (0..n)
                .map(|x| (0..ne).fold(c64::new(0.0, 0.0), |acc, i| acc + psi[i] * real[e[i]][x]))
                .collect();
            poles.push(sr);
            shapes.push(phys);
            norms.push(ar);
        }
    }
    let rigid = rigid_idx
        .iter()
        .map(|&r| (real[r].clone(), mr[r]))
        .collect();
    Ok(Some(ComplexModes {
        poles,
        shapes,
        norms,
        rigid,
    }))
}

/// The modal route over the complex modes.
pub(crate) fn state_space(
    cm: &ComplexModes,
    inputs: &[Excitation],
    outputs: &[usize],
    omegas: &[f64],
) -> Sweep {
    omegas
        .iter()
        .map(|&w| {
            let jw = c64::new(0.0, w);
            let mut out = Vec::with_capacity(inputs.len());
            for b in inputs {
                let bw = b.at(w);
                let mut h = vec![c64::new(0.0, 0.0); outputs.len()];
                for r in 0..cm.poles.len() {
                    let psi = &cm.shapes[r];
                    let f: c64 = psi.iter().zip(&bw).map(|(x, y)| x * y).sum();
                    let q = f / (cm.norms[r] * (jw - cm.poles[r]));
                    for (o, &x) in outputs.iter().enumerate() {
                        h[o] += psi[x] * q;
                    }
                }
                for (u, mr) in &cm.rigid {
                    let f: c64 = u.iter().zip(&bw).map(|(x, y)| y * *x).sum();
                    if w == 0.0 && f.norm() > 0.0 {
                        return None;
                    }
                    if f.norm() == 0.0 {
                        continue;
                    }
                    let q = f / c64::new(-w * w * mr, 0.0);
                    for (o, &x) in outputs.iter().enumerate() {
                        h[o] += q * u[x];
                    }
                }
                out.push(h);
            }
            Some(out)
        })
        .collect()
}

/// The largest relative difference between two sweeps, where both have a value.
pub fn agreement(a: &Sweep, b: &Sweep) -> Option<f64> {
    let mut worst: Option<f64> = None;
    for (x, y) in a.iter().zip(b) {
        let (Some(x), Some(y)) = (x, y) else {
            continue;
        };
        for (xi, yi) in x.iter().zip(y) {
            for (p, q) in xi.iter().zip(yi) {
                let scale = p.norm().max(q.norm());
                let d = if scale == 0.0 {
                    0.0
                } else {
                    (p - q).norm() / scale
                };
                worst = Some(worst.unwrap_or(0.0).max(d));
            }
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_oscillator_by_every_route() {
        // m = 2, c = 0.4, k = 50: H = 1/(k - m w^2 + j c w)
        let (m, c, k) = (vec![vec![2.0]], vec![vec![0.4]], vec![vec![50.0]]);
        let omegas = [1.0, 5.0, 9.0];
        let b = [Excitation::unit(1, 0)];
        let d = direct(&m, &c, &k, &b, &[0], &omegas).unwrap();
        let modes = RealModes {
            shapes: vec![vec![1.0]],
            mass: vec![2.0],
            stiffness: vec![50.0],
            damping: vec![0.4],
        };
        let md = modal(&modes, &b, &[0], &omegas);
        let cm = complex_modes(&m, &c, &k, &[vec![1.0]]).unwrap().unwrap();
        let ss = state_space(&cm, &b, &[0], &omegas);
        for (f, &w) in omegas.iter().enumerate() {
            let exact = c64::new(1.0, 0.0) / c64::new(50.0 - 2.0 * w * w, 0.4 * w);
            for s in [&d, &md, &ss] {
                let h = s[f].as_ref().unwrap()[0][0];
                assert!((h - exact).norm() < 1e-14 * exact.norm(), "{h} {exact}");
            }
        }
        assert!(agreement(&d, &ss).unwrap() < 1e-13);
    }

    #[test]
    fn a_singular_impedance_gives_no_value() {
        let (m, c, k) = (vec![vec![1.0]], vec![vec![0.0]], vec![vec![4.0]]);
        let d = direct(&m, &c, &k, &[Excitation::unit(1, 0)], &[0], &[2.0, 3.0]).unwrap();
        assert!(d[0].is_none());
        assert!(d[1].is_some());
    }
}
