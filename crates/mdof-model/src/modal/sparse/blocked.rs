//! Solves with a supernodal LDL^T factor for a block of right-hand sides at once. The block
//! is held by rows (the values of one row of every right-hand side side by side), so each
//! entry of L, read once per pass, is applied to every right-hand side with vector
//! instructions, and four columns of a supernode are applied together, so a row outside the
//! supernode is loaded and stored once for four. A general-purpose solve (packing each panel
//! of L for a matrix product) spends most of its time on the packing when there are only a
//! few right-hand sides; this one streams L once forward and once backward.

use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::supernodal::{SupernodalLdltRef, SymbolicSupernodalCholesky};
use faer::MatMut;

/// The most right-hand sides solved in one pass over the factor.
pub(super) const LANES: usize = 8;

/// Columns of a supernode applied together.
const GROUP: usize = 4;

/// X = A^-1 X for A = P^T L D L^T P (P the factor's ordering), every column of X, in passes
/// of at most [`LANES`] columns.
pub(super) fn solve(
    (symbolic, values): (&SymbolicSupernodalCholesky<usize>, &[f64]),
    perm: Option<PermRef<'_, usize>>,
    rows: &Rows,
    mut x: MatMut<'_, f64>,
) {
    let factor = SupernodalLdltRef::new(symbolic, values);
    let mut buffer = rows.take(x.nrows() * LANES.min(x.ncols()));
    let mut first = 0;
    while first < x.ncols() {
        let take = LANES.min(x.ncols() - first);
        let part = x.as_mut().subcols_mut(first, take);
        let y = &mut buffer[..part.nrows() * take];
        match take {
            1 => pass::<1>(factor, perm, part, y),
            2 => pass::<2>(factor, perm, part, y),
            3 => pass::<3>(factor, perm, part, y),
            4 => pass::<4>(factor, perm, part, y),
            5 => pass::<5>(factor, perm, part, y),
            6 => pass::<6>(factor, perm, part, y),
            7 => pass::<7>(factor, perm, part, y),
            _ => pass::<8>(factor, perm, part, y),
        }
        first += take;
    }
    rows.give(buffer);
}

/// The buffers the passes hold the right-hand sides in by rows, kept between solves (a
/// fresh one each pass costs the faults of its pages): one for each thread solving at once.
#[derive(Default)]
pub(super) struct Rows(std::sync::Mutex<Vec<Vec<f64>>>);

impl Rows {
    /// A buffer of at least `len` values (their contents left as they were).
    fn take(&self, len: usize) -> Vec<f64> {
        let mut v = self
            .0
            .lock()
            .ok()
            .and_then(|mut pool| pool.pop())
            .unwrap_or_default();
        if v.len() < len {
            v.resize(len, 0.0);
        }
        v
    }

    fn give(&self, v: Vec<f64>) {
        if let Ok(mut pool) = self.0.lock() {
            pool.push(v);
        }
    }
}

/// One pass for exactly B columns, with the vector instructions of the machine (AVX2 and FMA
/// where the processor has them, found at run time; the baseline's otherwise).
fn pass<const B: usize>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    perm: Option<PermRef<'_, usize>>,
    x: MatMut<'_, f64>,
    y: &mut [f64],
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the processor has the features the function is compiled for
        return unsafe { pass_avx2::<B>(factor, perm, x, y) };
    }
    pass_with::<B>(factor, perm, x, y)
}

/// [`pass_with`] compiled for AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn pass_avx2<const B: usize>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    perm: Option<PermRef<'_, usize>>,
    x: MatMut<'_, f64>,
    y: &mut [f64],
) {
    pass_with::<B>(factor, perm, x, y)
}

/// One pass for exactly B columns: gathered by rows (in `y`, n x B values) in the factor's
/// order, solved, scattered back.
#[inline(always)]
fn pass_with<const B: usize>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    perm: Option<PermRef<'_, usize>>,
    mut x: MatMut<'_, f64>,
    y: &mut [f64],
) {
    let y = as_rows::<B>(y);
    let forward = perm.map(|p| p.arrays().0);
    for c in 0..B {
        let col = x.as_ref().col(c);
        for (i, row) in y.iter_mut().enumerate() {
            row[c] = col[forward.map_or(i, |f| f[i])];
        }
    }
    lower_solve(factor, y);
    diagonal_solve(factor, y);
    upper_solve(factor, y);
    for c in 0..B {
        let mut col = x.as_mut().col_mut(c);
        match forward {
            Some(f) => {
                for (i, row) in y.iter().enumerate() {
                    col[f[i]] = row[c];
                }
            }
            None => {
                for (i, row) in y.iter().enumerate() {
                    col[i] = row[c];
                }
            }
        }
    }
}

/// A buffer of n x B values as n rows of B (the rows' values side by side).
fn as_rows<const B: usize>(y: &mut [f64]) -> &mut [[f64; B]] {
    let rows = y.len() / B;
    // SAFETY: [f64; B] has f64's alignment and no padding, so the first rows * B values are
    // `rows` arrays of B; the borrow of y is carried over
    unsafe { std::slice::from_raw_parts_mut(y.as_mut_ptr().cast::<[f64; B]>(), rows) }
}

/// A supernode's columns start..start + width, its rows below them, and its values (column
/// major, width + rows below a column).
struct Node<'a> {
    start: usize,
    width: usize,
    below: &'a [usize],
    values: &'a [f64],
}

impl Node<'_> {
    /// Column k of L: the supernode's diagonal block rows, then the rows below.
    #[inline(always)]
    fn column(&self, k: usize) -> &[f64] {
        let height = self.width + self.below.len();
        &self.values[k * height..(k + 1) * height]
    }
}

#[inline(always)]
fn node<'a>(factor: SupernodalLdltRef<'a, usize, f64>, s: usize) -> Node<'a> {
    let symbolic = factor.symbolic();
    let start = symbolic.supernode_begin()[s];
    let width = symbolic.supernode_end()[s] - start;
    let pointers = symbolic.col_ptr_for_val();
    Node {
        start,
        width,
        below: factor.supernode(s).pattern(),
        values: &factor.values()[pointers[s]..pointers[s + 1]],
    }
}

/// y -= sum_k a_k z_k over four rows z_k and their coefficients.
#[inline(always)]
fn subtract_four<const B: usize>(y: &mut [f64; B], a: [f64; GROUP], z: &[[f64; B]; GROUP]) {
    for lane in 0..B {
        y[lane] -= a[0] * z[0][lane] + a[1] * z[1][lane] + a[2] * z[2][lane] + a[3] * z[3][lane];
    }
}

/// L z = y in place (L unit lower triangular), supernode by supernode.
#[inline(always)]
fn lower_solve<const B: usize>(factor: SupernodalLdltRef<'_, usize, f64>, y: &mut [[f64; B]]) {
    for s in 0..factor.symbolic().n_supernodes() {
        let node = node(factor, s);
        let mut k0 = 0;
        while k0 < node.width {
            let k1 = (k0 + GROUP).min(node.width);
            // within the group: its own triangle
            for k in k0..k1 {
                let zk = y[node.start + k];
                let column = node.column(k);
                for i in k + 1..k1 {
                    let a = column[i];
                    let row = &mut y[node.start + i];
                    for lane in 0..B {
                        row[lane] -= a * zk[lane];
                    }
                }
            }
            if k1 - k0 == GROUP {
                let z: [[f64; B]; GROUP] = std::array::from_fn(|g| y[node.start + k0 + g]);
                let columns: [&[f64]; GROUP] = std::array::from_fn(|g| node.column(k0 + g));
                for i in k1..node.width {
                    let a = std::array::from_fn(|g| columns[g][i]);
                    subtract_four(&mut y[node.start + i], a, &z);
                }
                for (idx, &row) in node.below.iter().enumerate() {
                    let a = std::array::from_fn(|g| columns[g][node.width + idx]);
                    subtract_four(&mut y[row], a, &z);
                }
            } else {
                for k in k0..k1 {
                    let zk = y[node.start + k];
                    let column = node.column(k);
                    for i in k1..node.width {
                        let a = column[i];
                        let row = &mut y[node.start + i];
                        for lane in 0..B {
                            row[lane] -= a * zk[lane];
                        }
                    }
                    for (idx, &r) in node.below.iter().enumerate() {
                        let a = column[node.width + idx];
                        let row = &mut y[r];
                        for lane in 0..B {
                            row[lane] -= a * zk[lane];
                        }
                    }
                }
            }
            k0 = k1;
        }
    }
}

/// z = D^-1 z, D the diagonal of each supernode's diagonal block.
#[inline(always)]
fn diagonal_solve<const B: usize>(factor: SupernodalLdltRef<'_, usize, f64>, y: &mut [[f64; B]]) {
    for s in 0..factor.symbolic().n_supernodes() {
        let node = node(factor, s);
        for k in 0..node.width {
            let d = node.column(k)[k];
            for v in &mut y[node.start + k] {
                *v /= d;
            }
        }
    }
}

/// L^T x = z in place, supernode by supernode from the last.
#[inline(always)]
fn upper_solve<const B: usize>(factor: SupernodalLdltRef<'_, usize, f64>, y: &mut [[f64; B]]) {
    for s in (0..factor.symbolic().n_supernodes()).rev() {
        let node = node(factor, s);
        // groups from the last columns: every row they need below the group is final
        let mut k1 = node.width;
        while k1 > 0 {
            let k0 = k1.saturating_sub(GROUP);
            let width = k1 - k0;
            let mut sums = [[0.0f64; B]; GROUP];
            let columns: [&[f64]; GROUP] =
                std::array::from_fn(|g| node.column((k0 + g).min(k1 - 1)));
            let mut gather = |a: [f64; GROUP], z: &[f64; B]| {
                for (g, sum) in sums.iter_mut().enumerate().take(width) {
                    for lane in 0..B {
                        sum[lane] += a[g] * z[lane];
                    }
                }
            };
            for i in k1..node.width {
                gather(std::array::from_fn(|g| columns[g][i]), &y[node.start + i]);
            }
            for (idx, &row) in node.below.iter().enumerate() {
                gather(
                    std::array::from_fn(|g| columns[g][node.width + idx]),
                    &y[row],
                );
            }
            // within the group, from its last column
            for g in (0..width).rev() {
                let k = k0 + g;
                let column = columns[g];
                let mut value = y[node.start + k];
                for i in k + 1..k1 {
                    let zi = y[node.start + i];
                    for lane in 0..B {
                        value[lane] -= column[i] * zi[lane];
                    }
                }
                for lane in 0..B {
                    value[lane] -= sums[g][lane];
                }
                y[node.start + k] = value;
            }
            k1 = k0;
        }
    }
}
