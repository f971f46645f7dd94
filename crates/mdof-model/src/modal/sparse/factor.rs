//! The LDL^T factorisation of a sparse symmetric matrix (faer's supernodal or simplicial
//! factor after an approximate-minimum-degree ordering, or for a large matrix a
//! nested-dissection one when its factor is smaller), its inertia (Sylvester's law), and
//! solves with it.

use super::blocked;
use super::lower::{share_columns, threads, Lower};
use super::ordering::nested_dissection;
use super::ModalError;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, simplicial, supernodal, LdltRef, SymbolicCholesky,
    SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// a K + b M on the union of their patterns, by the lower triangle.
pub(super) fn combine(
    k: Lower<'_>,
    m: Lower<'_>,
    a: f64,
    b: f64,
) -> (Vec<usize>, Vec<usize>, Vec<f64>) {
    let n = k.n;
    let mut col_ptr = Vec::with_capacity(n + 1);
    let mut row_idx = Vec::with_capacity(k.values.len() + m.values.len());
    let mut values = Vec::with_capacity(k.values.len() + m.values.len());
    col_ptr.push(0);
    for j in 0..n {
        let (mut p, mut q) = (k.col_ptr[j], m.col_ptr[j]);
        let (pe, qe) = (k.col_ptr[j + 1], m.col_ptr[j + 1]);
        while p < pe || q < qe {
            let ik = if p < pe { k.row_idx[p] } else { usize::MAX };
            let im = if q < qe { m.row_idx[q] } else { usize::MAX };
            let i = ik.min(im);
            let mut v = 0.0;
            if ik == i {
                v += a * k.values[p];
                p += 1;
            }
            if im == i {
                v += b * m.values[q];
                q += 1;
            }
            row_idx.push(i);
            values.push(v);
        }
        col_ptr.push(row_idx.len());
    }
    (col_ptr, row_idx, values)
}

/// Matrices of at least this order are ordered by nested dissection as well as by AMD, and
/// factorised in the ordering with the smaller factor: AMD's is smaller on some plane
/// meshes (400,000 DOF: 3 % smaller), nested dissection's on others (100,000 DOF: 16 %) and
/// far smaller on solid ones (98,304 DOF: 44 %).
pub(super) const DISSECT_FROM: usize = 20_000;

/// Factors with at least this many entries are factorised over every core.
const PARALLEL_FACTOR_ENTRIES: usize = 20_000_000;

/// The LDL^T factorisation of a sparse symmetric matrix, with its fill-reducing ordering.
pub struct Factor {
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    /// The buffers of its solves.
    rows: blocked::Rows,
    /// Entries of the factor L.
    pub(crate) factor_entries: usize,
}

impl Factor {
    /// Factorise the symmetric matrix given by its lower triangle.
    pub(crate) fn new(a: Lower<'_>) -> Result<Factor, ModalError> {
        Factor::with(a, Default::default())
    }

    /// Factorise with the given choice of simplicial or supernodal factor.
    pub(super) fn with(
        a: Lower<'_>,
        supernodal: faer::sparse::linalg::SupernodalThreshold,
    ) -> Result<Factor, ModalError> {
        let pattern = SymbolicSparseColMatRef::new_checked(a.n, a.n, a.col_ptr, None, a.row_idx);
        let matrix = SparseColMatRef::new(pattern, a.values);
        let started = std::time::Instant::now();
        let symbolic = |ordering| {
            factorize_symbolic_cholesky(
                pattern,
                Side::Lower,
                ordering,
                faer::sparse::linalg::cholesky::CholeskySymbolicParams {
                    supernodal_flop_ratio_threshold: supernodal,
                    ..Default::default()
                },
            )
            .map_err(|_| ModalError::OutOfMemory)
        };
        let mut symbolic_factor = symbolic(SymmetricOrdering::Amd)?;
        if a.n >= DISSECT_FROM {
            // nested dissection too, and the ordering with the smaller factor
            let nd = nested_dissection(a.n, a.col_ptr, a.row_idx);
            let perm = faer::perm::PermRef::new_checked(&nd.forward, &nd.inverse, a.n);
            let dissected = symbolic(SymmetricOrdering::Custom(perm))?;
            if dissected.len_val() < symbolic_factor.len_val() {
                symbolic_factor = dissected;
            }
        }
        let symbolic = symbolic_factor;
        mdof_algebra::stopwatch::add(
            "factor: ordering, symbolic",
            started.elapsed().as_secs_f64(),
        );
        let started = std::time::Instant::now();
        mdof_algebra::budget::reserve((symbolic.len_val() as u64).saturating_mul(8));
        let mut values = Vec::new();
        values
            .try_reserve_exact(symbolic.len_val())
            .map_err(|_| ModalError::OutOfMemory)?;
        values.resize(symbolic.len_val(), 0.0);
        // a factor of dense blocks large enough to share (a solid mesh's) is factorised
        // over every core; a small one on this thread
        let par = match threads() {
            t if t > 1 && symbolic.len_val() >= PARALLEL_FACTOR_ENTRIES => Par::rayon(t),
            _ => Par::Seq,
        };
        let mut scratch = MemBuffer::try_new(
            symbolic.factorize_numeric_ldlt_scratch::<f64>(par, Default::default()),
        )
        .map_err(|_| ModalError::OutOfMemory)?;
        symbolic
            .factorize_numeric_ldlt(
                &mut values,
                matrix,
                Side::Lower,
                Default::default(),
                par,
                MemStack::new(&mut scratch),
                Default::default(),
            )
            .map_err(|_| ModalError::SingularShift)?;
        if values.iter().any(|v| !v.is_finite()) {
            return Err(ModalError::SingularShift);
        }
        let factor_entries = symbolic.len_val();
        mdof_algebra::stopwatch::add("factor: numeric LDL^T", started.elapsed().as_secs_f64());
        Ok(Factor {
            symbolic,
            values,
            rows: Default::default(),
            factor_entries,
        })
    }

    /// Whether the factor is supernodal (dense blocks) rather than simplicial.
    #[cfg(test)]
    pub(super) fn supernodal(&self) -> bool {
        matches!(self.symbolic.raw(), SymbolicCholeskyRaw::Supernodal(_))
    }

    /// The inertia of A = L D L^T: how many pivots of D are negative and how many zero.
    /// By Sylvester's law of inertia, A has that many negative and zero eigenvalues (the
    /// pencil (K, M) that many below and at sigma, when A is K - sigma M and M is positive
    /// definite).
    pub(crate) fn inertia(&self) -> Inertia {
        let mut inertia = Inertia::default();
        let mut count = |d: f64| {
            if d < 0.0 {
                inertia.negative += 1;
            } else if d == 0.0 || d.is_nan() {
                inertia.zero += 1;
            }
        };
        match self.symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => {
                let l = simplicial::SimplicialLdltRef::new(s, &self.values);
                // each column of L starts with its diagonal, which holds D
                let (col_ptr, values) = (s.col_ptr(), l.values());
                for j in 0..s.nrows() {
                    count(if col_ptr[j] < col_ptr[j + 1] {
                        values[col_ptr[j]]
                    } else {
                        0.0
                    });
                }
            }
            SymbolicCholeskyRaw::Supernodal(s) => {
                let l = supernodal::SupernodalLdltRef::new(s, &self.values);
                for k in 0..s.n_supernodes() {
                    // the diagonal of the supernode's diagonal block holds D
                    let v = l.supernode(k).val();
                    for i in 0..v.ncols() {
                        count(v[(i, i)]);
                    }
                }
            }
        }
        inertia
    }

    /// X = A^-1 X in place, for every column of X.
    pub(crate) fn solve(&self, x: MatMut<'_, f64>) {
        mdof_algebra::stopwatch::time("solve with the factor", || self.solve_timed(x))
    }

    fn solve_timed(&self, x: MatMut<'_, f64>) {
        // a small problem's simplicial factor: faer's own solve
        let SymbolicCholeskyRaw::Supernodal(symbolic) = self.symbolic.raw() else {
            return self.simplicial_solve(x);
        };
        let perm = self.symbolic.perm();
        let threads = if x.nrows() < 10_000 { 1 } else { threads() };
        let factor = (symbolic, &self.values[..]);
        // the columns shared among the threads, each solving its own with the one factor
        share_columns(x, threads, |_, mine| {
            blocked::solve(factor, perm, &self.rows, mine)
        });
    }

    /// X = A^-1 X by faer's solve, on this thread.
    fn simplicial_solve(&self, x: MatMut<'_, f64>) {
        let mut scratch = MemBuffer::new(
            self.symbolic
                .solve_in_place_scratch::<f64>(x.ncols(), Par::Seq),
        );
        LdltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            x,
            Par::Seq,
            MemStack::new(&mut scratch),
        );
    }
}

/// How many pivots of an LDL^T factorisation are negative, and how many zero.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct Inertia {
    pub(crate) negative: usize,
    pub(crate) zero: usize,
}

/// M is positive definite: every pivot of its LDL^T positive.
pub(super) fn check_mass(mass: Lower<'_>) -> Result<(), ModalError> {
    if let Some(d) = mass.diagonal() {
        // a lumped mass matrix: its own pivots
        return if d.iter().all(|&m| m > 0.0) {
            Ok(())
        } else {
            Err(ModalError::MassNotPositiveDefinite)
        };
    }
    match Factor::new(mass) {
        Ok(f) if f.inertia() == Inertia::default() => Ok(()),
        Err(ModalError::OutOfMemory) => Err(ModalError::OutOfMemory),
        _ => Err(ModalError::MassNotPositiveDefinite),
    }
}

/// K - sigma M factorised; SingularShift when a pivot is zero.
pub(super) fn factor_at(
    mass: Lower<'_>,
    stiffness: Lower<'_>,
    sigma: f64,
) -> Result<Factor, ModalError> {
    let (cp, ri, va) = combine(stiffness, mass, 1.0, -sigma);
    let factor = Factor::new(Lower {
        n: mass.n,
        col_ptr: &cp,
        row_idx: &ri,
        values: &va,
    })?;
    if factor.inertia().zero > 0 {
        return Err(ModalError::SingularShift);
    }
    Ok(factor)
}

/// The entries of the factor of K - sigma M (sigma just below zero, as the solver takes it)
/// in one ordering: nested dissection or AMD.
#[cfg(test)]
pub(super) fn symbolic_entries(mass: Lower<'_>, stiffness: Lower<'_>, dissect: bool) -> usize {
    let (cp, ri, _) = combine(stiffness, mass, 1.0, 1.0);
    let n = mass.n;
    let pattern = SymbolicSparseColMatRef::new_checked(n, n, &cp, None, &ri);
    let nd = nested_dissection(n, &cp, &ri);
    let ordering = if dissect {
        SymmetricOrdering::Custom(faer::perm::PermRef::new_checked(
            &nd.forward,
            &nd.inverse,
            n,
        ))
    } else {
        SymmetricOrdering::Amd
    };
    factorize_symbolic_cholesky(pattern, Side::Lower, ordering, Default::default())
        .expect("a symbolic factor")
        .len_val()
}
