//! Thick-restart block Lanczos on (K - sigma M)^-1 M in the M inner product, with full
//! reorthogonalisation: the basis, its Gram-Schmidt, and the iteration.

use super::factor::Factor;
use super::lower::Lower;
use super::tall::{times_into, transpose_times};
use super::{Effort, ModalError};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par, Side};

/// A reproducible pseudo-random block (the output does not depend on the run).
fn random_block(n: usize, b: usize, seed: u64) -> Mat<f64> {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15 ^ seed.wrapping_mul(0xD1B5_4A32_D192_ED03);
    Mat::from_fn(n, b, |_, _| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    })
}

/// The basis and the M inner product.
struct Basis<'a> {
    mass: Lower<'a>,
    q: Mat<f64>,
    /// M W and a copy of W for a block W: kept between blocks, as a fresh n x b block each
    /// time costs the faults of its pages.
    mw: Mat<f64>,
    copy: Mat<f64>,
}

impl Basis<'_> {
    /// Remove from W its M-components along the first `j` basis vectors by classical
    /// Gram-Schmidt; the coefficients (j x b). The last `local` vectors (the blocks W was
    /// made from, where its large components lie) go first, then the whole basis, repeated
    /// while a column loses more than half its length (the DGKS criterion), so one pass over
    /// the whole basis usually suffices.
    fn project(&mut self, w: &mut Mat<f64>, j: usize, local: usize) -> Mat<f64> {
        let b = w.ncols();
        let mut total = Mat::<f64>::zeros(j, b);
        if j == 0 {
            return total;
        }
        let mut mw = self.scratch(w.nrows(), b);
        self.mass.mul(w.as_ref(), mw.as_mut());
        let local = local.min(j);
        if local > 0 && local < j {
            let c = self.remove(w, &mw, j - local, local);
            total.as_mut().subrows_mut(j - local, local).copy_from(&c);
            self.mass.mul(w.as_ref(), mw.as_mut());
        }
        let mut before = column_norms(w.as_ref(), mw.as_ref());
        for _ in 0..3 {
            total += mdof_algebra::stopwatch::time("lanczos: a pass over the basis", || {
                self.remove(w, &mw, 0, j)
            });
            self.mass.mul(w.as_ref(), mw.as_mut());
            let after = column_norms(w.as_ref(), mw.as_ref());
            if after.iter().zip(&before).all(|(a, b)| *a > 0.5 * b) {
                break;
            }
            before = after;
        }
        self.mw = mw;
        total
    }

    /// The kept n x b buffer for M W (taken; put back by the caller), or a new one.
    fn scratch(&mut self, n: usize, b: usize) -> Mat<f64> {
        let mw = std::mem::replace(&mut self.mw, Mat::new());
        if mw.nrows() == n && mw.ncols() == b {
            mw
        } else {
            Mat::zeros(n, b)
        }
    }

    /// W -= Q C for the basis vectors first..first + count, C = Q^T (M W); C.
    fn remove(&self, w: &mut Mat<f64>, mw: &Mat<f64>, first: usize, count: usize) -> Mat<f64> {
        let q = self.q.as_ref().subcols(first, count);
        let c = transpose_times(q, mw.as_ref());
        times_into(w.as_mut(), true, q, c.as_ref(), -1.0);
        c
    }

    /// M-orthonormalise W's columns among themselves by Cholesky QR in the M inner product,
    /// twice: W = V R, R upper triangular. Falls back to column-wise Gram-Schmidt where the
    /// block is nearly dependent.
    fn orthonormalise(&mut self, w: &mut Mat<f64>, j: usize, fresh: &mut u64) -> Mat<f64> {
        let (n, b) = (w.nrows(), w.ncols());
        let mut r_total = Mat::<f64>::identity(b, b);
        let mut mw = self.scratch(n, b);
        let mut copy = std::mem::replace(&mut self.copy, Mat::new());
        if copy.nrows() != n || copy.ncols() != b {
            copy = Mat::zeros(n, b);
        }
        for _ in 0..2 {
            self.mass.mul(w.as_ref(), mw.as_mut());
            let g = transpose_times(w.as_ref(), mw.as_ref());
            let biggest = (0..b).map(|i| g[(i, i)]).fold(0.0f64, f64::max);
            let l = match g.llt(Side::Lower) {
                Ok(llt) if (0..b).all(|i| llt.L()[(i, i)].powi(2) > 1e-12 * biggest) => llt,
                _ => {
                    (self.mw, self.copy) = (mw, copy);
                    return self.gram_schmidt(w, j, fresh, r_total);
                }
            };
            let l = l.L();
            // W <- W L^-T, R <- L^T R
            let mut rt = Mat::<f64>::zeros(b, b);
            for i in 0..b {
                for k in 0..=i {
                    rt[(k, i)] = l[(i, k)];
                }
            }
            let mut inv = Mat::<f64>::identity(b, b);
            faer::linalg::triangular_solve::solve_upper_triangular_in_place(
                rt.as_ref(),
                inv.as_mut(),
                Par::Seq,
            );
            copy.copy_from(&*w);
            times_into(w.as_mut(), false, copy.as_ref(), inv.as_ref(), 1.0);
            let prev = r_total.clone();
            matmul(
                r_total.as_mut(),
                Accum::Replace,
                rt.as_ref(),
                prev.as_ref(),
                1.0,
                Par::Seq,
            );
        }
        (self.mw, self.copy) = (mw, copy);
        r_total
    }

    /// Column-wise Gram-Schmidt of W = V R (on top of the factor `r` so far), replacing a
    /// column that vanishes (the Krylov space is invariant) by a fresh direction.
    fn gram_schmidt(
        &mut self,
        w: &mut Mat<f64>,
        j: usize,
        fresh: &mut u64,
        so_far: Mat<f64>,
    ) -> Mat<f64> {
        let (n, b) = (w.nrows(), w.ncols());
        let mut r = Mat::<f64>::zeros(b, b);
        let mut mcol = Mat::<f64>::zeros(n, 1);
        for c in 0..b {
            let before = self.norm(w.as_ref().subcols(c, 1), &mut mcol);
            for _ in 0..2 {
                for p in 0..c {
                    self.mass.mul(w.as_ref().subcols(c, 1), mcol.as_mut());
                    let h = dot(w.as_ref().col(p), mcol.as_ref().col(0));
                    for i in 0..n {
                        let v = w[(i, p)];
                        w[(i, c)] -= h * v;
                    }
                    r[(p, c)] += h;
                }
            }
            let after = self.norm(w.as_ref().subcols(c, 1), &mut mcol);
            if after > 1e-10 * before && after > 0.0 {
                r[(c, c)] = after;
                for i in 0..n {
                    w[(i, c)] /= after;
                }
                continue;
            }
            // an invariant subspace: continue with a fresh direction orthogonal to all so
            // far; W's column is its components along the earlier ones (R's diagonal 0)
            *fresh += 1;
            let mut x = random_block(n, 1, *fresh);
            let _ = self.project(&mut x, j, 0);
            for _ in 0..2 {
                for p in 0..c {
                    self.mass.mul(x.as_ref(), mcol.as_mut());
                    let h = dot(w.as_ref().col(p), mcol.as_ref().col(0));
                    for i in 0..n {
                        x[(i, 0)] -= h * w[(i, p)];
                    }
                }
            }
            let norm = self.norm(x.as_ref(), &mut mcol).max(f64::MIN_POSITIVE);
            for i in 0..n {
                w[(i, c)] = x[(i, 0)] / norm;
            }
        }
        let mut total = Mat::<f64>::zeros(b, b);
        matmul(
            total.as_mut(),
            Accum::Replace,
            r.as_ref(),
            so_far.as_ref(),
            1.0,
            Par::Seq,
        );
        total
    }

    fn norm(&self, x: MatRef<'_, f64>, scratch: &mut Mat<f64>) -> f64 {
        self.mass.mul(x, scratch.as_mut());
        dot(x.col(0), scratch.as_ref().col(0)).max(0.0).sqrt()
    }
}

/// x_c^T (M x)_c for each column.
fn column_norms(x: MatRef<'_, f64>, mx: MatRef<'_, f64>) -> Vec<f64> {
    (0..x.ncols()).map(|c| dot(x.col(c), mx.col(c))).collect()
}

pub(super) fn dot(a: faer::ColRef<'_, f64>, b: faer::ColRef<'_, f64>) -> f64 {
    (0..a.nrows()).map(|i| a[i] * b[i]).sum()
}

/// What the modes must satisfy: each one's residual ||K phi - lambda M phi|| below
/// [`RESIDUAL`] of ||K phi|| (of ||lambda M phi|| when larger, of the scale of M phi for a
/// rigid-body mode), the self-check the solution reports. The Ritz residual of
/// (K - sigma M)^-1 M bounds it only up to the spread of the spectrum, so the modes are
/// checked against K itself before they are accepted.
pub(super) struct Target<'a> {
    pub(super) stiffness: Lower<'a>,
    pub(super) sigma: f64,
    /// trace(K) / trace(M): the scale of the eigenvalues.
    pub(super) scale: f64,
}

/// The largest residual the modes are accepted with.
pub(super) const RESIDUAL: f64 = 1e-7;

impl Target<'_> {
    /// The largest relative residual of the vectors as modes with lambda = sigma + 1/theta.
    fn worst(&self, mass: Lower<'_>, vectors: &Mat<f64>, thetas: &[f64]) -> f64 {
        let (n, count) = (vectors.nrows(), vectors.ncols());
        let mut kv = Mat::<f64>::zeros(n, count);
        let mut mv = Mat::<f64>::zeros(n, count);
        self.stiffness.mul(vectors.as_ref(), kv.as_mut());
        mass.mul(vectors.as_ref(), mv.as_mut());
        let norm = |c: faer::ColRef<'_, f64>| dot(c, c).sqrt();
        (0..count)
            .map(|c| {
                let l = self.sigma + 1.0 / thetas[c];
                let (k, m) = (kv.col(c), mv.col(c));
                let r: f64 = (0..n)
                    .map(|i| (k[i] - l * m[i]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                let denominator = if l.abs() <= 1e-9 * self.scale {
                    self.scale * norm(m)
                } else {
                    norm(k).max(l.abs() * norm(m))
                };
                r / denominator.max(f64::MIN_POSITIVE)
            })
            .fold(0.0, f64::max)
    }
}

/// The Ritz pairs of the basis so far: the eigenpairs of H, largest |theta| first, and how
/// many of the wanted ones have converged.
struct Ritz {
    theta: Vec<f64>,
    /// The eigenvectors of H, a column each, in the order of `theta`.
    s: Mat<f64>,
    converged: usize,
}

/// The Ritz pairs of H's leading `end` x `end` block; `r_last` is the R of the block that
/// would follow the basis (its columns end - b..end), whose product with a Ritz vector's last
/// b components is that pair's residual.
fn ritz(
    h: &Mat<f64>,
    end: usize,
    r_last: &Mat<f64>,
    count: usize,
    tolerance: f64,
) -> Result<Ritz, ModalError> {
    let b = r_last.ncols();
    let evd = h
        .as_ref()
        .submatrix(0, 0, end, end)
        .to_owned()
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| ModalError::NoConvergence)?;
    let (theta, s) = (evd.S().column_vector(), evd.U());
    let mut order: Vec<usize> = (0..end).collect();
    order.sort_by(|&a, &bb| theta[bb].abs().total_cmp(&theta[a].abs()));
    let residual = |i: usize| -> f64 {
        (0..b)
            .map(|row| {
                (0..b)
                    .map(|k| r_last[(row, k)] * s[(end - b + k, i)])
                    .sum::<f64>()
                    .powi(2)
            })
            .sum::<f64>()
            .sqrt()
    };
    let converged = order[..count.min(end)]
        .iter()
        .take_while(|&&i| residual(i) <= tolerance * theta[i].abs())
        .count();
    Ok(Ritz {
        theta: order.iter().map(|&i| theta[i]).collect(),
        s: Mat::from_fn(end, end, |r, c| s[(r, order[c])]),
        converged,
    })
}

/// The first `keep` Ritz vectors of the basis's first `end` vectors: Q Y.
fn ritz_vectors(q: &Mat<f64>, end: usize, ritz: &Ritz, keep: usize) -> Mat<f64> {
    let mut vectors = Mat::<f64>::zeros(q.nrows(), keep);
    times_into(
        vectors.as_mut(),
        false,
        q.as_ref().subcols(0, end),
        ritz.s.as_ref().subcols(0, keep),
        1.0,
    );
    vectors
}

/// The next block W (W = Q_next R) appended to the basis after the block at `current`, R
/// in H below and beside it; where the next block starts.
fn append(
    q: &mut Basis<'_>,
    h: &mut Mat<f64>,
    (w, r): (&Mat<f64>, &Mat<f64>),
    current: usize,
) -> usize {
    let b = w.ncols();
    let end = current + b;
    q.q.as_mut().subcols_mut(end, b).copy_from(w);
    for i in 0..b {
        for k in 0..b {
            h[(end + i, current + k)] = r[(i, k)];
            h[(current + k, end + i)] = r[(i, k)];
        }
    }
    end
}

/// Thick-restart block Lanczos for the largest |theta| of (K - sigma M)^-1 M, which is
/// self-adjoint in the M inner product. Every new block is projected against the whole
/// basis, so the projected matrix H = Q^T M OP Q is formed exactly, arrowhead after a
/// restart included. Convergence is tested after every block once the basis holds the
/// modes asked for and one block more, so the iteration stops as soon as they have
/// converged rather than at the end of a cycle.
pub(super) fn lanczos(
    mass: Lower<'_>,
    factor: &Factor,
    target: &Target<'_>,
    (count, block, basis): (usize, usize, usize),
    effort: &mut Effort,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(Vec<f64>, Mat<f64>), ModalError> {
    // ||OP y - theta y||_M <= tolerance |theta|, tightened while the modes miss the target
    // (eigenvalues to about 1e-14); below 1e-14 the modes are as good as the factor allows
    let mut tolerance = 1e-10;
    const MAX_RESTARTS: usize = 500;
    let n = mass.n;
    let b = block;
    let mut q = Basis {
        mass,
        q: Mat::<f64>::zeros(n, basis),
        mw: Mat::zeros(n, b),
        copy: Mat::zeros(n, b),
    };
    let mut fresh = 0u64;
    let mut w = random_block(n, b, 0);
    q.orthonormalise(&mut w, 0, &mut fresh);
    q.q.as_mut().subcols_mut(0, b).copy_from(&w);
    let mut h = Mat::<f64>::zeros(basis, basis);
    let mut current = 0usize;
    for restart in 0..=MAX_RESTARTS {
        mdof_algebra::budget::checkpoint();
        effort.restarts = restart;
        // expand the basis block by block
        let (end, found) = loop {
            // W = OP Q_current = (K - sigma M)^-1 M Q_current
            mass.mul(q.q.as_ref().subcols(current, b), w.as_mut());
            factor.solve(w.as_mut());
            effort.solves += b;
            let c = mdof_algebra::stopwatch::time("lanczos: project", || {
                q.project(&mut w, current + b, 2 * b)
            });
            for i in 0..current + b {
                for k in 0..b {
                    h[(i, current + k)] = c[(i, k)];
                    h[(current + k, i)] = c[(i, k)];
                }
            }
            let r = mdof_algebra::stopwatch::time("lanczos: orthonormalise", || {
                q.orthonormalise(&mut w, current + b, &mut fresh)
            });
            let end = current + b;
            let full = end + b > basis;
            if full || end >= count + b {
                let found = mdof_algebra::stopwatch::time("lanczos: Ritz pairs", || {
                    ritz(&h, end, &r, count, tolerance)
                })?;
                progress(found.converged, count);
                if found.converged == count {
                    let vectors = ritz_vectors(&q.q, end, &found, count);
                    let worst = mdof_algebra::stopwatch::time("lanczos: check against K", || {
                        target.worst(mass, &vectors, &found.theta[..count])
                    });
                    if worst <= RESIDUAL || tolerance < 1e-14 {
                        return Ok((found.theta[..count].to_vec(), vectors));
                    }
                    // the residuals scale with the Ritz residuals: tighten by what is missing
                    tolerance *= (0.3 * RESIDUAL / worst).clamp(1e-3, 0.5);
                    if !full {
                        // go on with this basis
                        current = append(&mut q, &mut h, (&w, &r), current);
                        continue;
                    }
                }
                if full {
                    break (end, found);
                }
            }
            current = append(&mut q, &mut h, (&w, &r), current);
        };
        // thick restart: keep the best Ritz vectors, then the last block
        let keep = (count + (end - count) / 2).min(basis - 2 * b).max(count);
        let kept = ritz_vectors(&q.q, end, &found, keep);
        q.q.as_mut().subcols_mut(0, keep).copy_from(&kept);
        q.q.as_mut().subcols_mut(keep, b).copy_from(&w);
        h.fill(0.0);
        for c in 0..keep {
            h[(c, c)] = found.theta[c];
        }
        current = keep;
    }
    Err(ModalError::NoConvergence)
}
