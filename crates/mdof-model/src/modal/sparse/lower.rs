//! A sparse symmetric matrix by its lower triangle, its product with a block of vectors, and
//! the threads the sparse solver may use.

use faer::{MatMut, MatRef};

/// A symmetric matrix by its lower triangle in compressed sparse columns (rows ascending).
#[derive(Copy, Clone, Debug)]
pub struct Lower<'a> {
    /// The order of the matrix.
    pub n: usize,
    /// Where each column starts in `row_idx` and `values`; n + 1 entries.
    pub col_ptr: &'a [usize],
    /// The row of each stored entry.
    pub row_idx: &'a [usize],
    /// The value of each stored entry.
    pub values: &'a [f64],
}

impl Lower<'_> {
    /// Y = A X for the whole symmetric A (a diagonal A at once; any other eight columns a
    /// pass, the columns shared among the threads).
    pub(crate) fn mul(&self, x: MatRef<'_, f64>, y: MatMut<'_, f64>) {
        mdof_algebra::stopwatch::time("sparse product", || self.mul_timed(x, y))
    }

    fn mul_timed(&self, x: MatRef<'_, f64>, mut y: MatMut<'_, f64>) {
        if let Some(d) = self.diagonal() {
            for c in 0..x.ncols() {
                let (xc, yc) = (column(x, c), column_mut(y.as_mut(), c));
                for ((y, x), d) in yc.iter_mut().zip(xc).zip(d) {
                    *y = d * x;
                }
            }
            return;
        }
        // columns shared among the threads when there is enough to share
        let threads = if x.ncols() >= 2 && self.values.len() * x.ncols() >= 1 << 20 {
            threads()
        } else {
            1
        };
        share_columns(y, threads, |first, mine| {
            self.mul_columns(x.subcols(first, mine.ncols()), mine)
        });
    }

    /// The diagonal, when the matrix is diagonal (a lumped mass matrix).
    pub(super) fn diagonal(&self) -> Option<&[f64]> {
        let diagonal = self.values.len() == self.n
            && self.row_idx.iter().enumerate().all(|(k, &i)| i == k)
            && self.col_ptr.iter().enumerate().all(|(j, &p)| p == j);
        diagonal.then_some(self.values)
    }

    /// Y = A X, at most eight columns a pass over A: the rows of X and Y interleaved, so
    /// each stored entry is read once a pass; each column's sums are those of one column at
    /// a time, in the same order.
    fn mul_columns(&self, x: MatRef<'_, f64>, mut y: MatMut<'_, f64>) {
        let mut first = 0;
        while first < x.ncols() {
            let take = 8.min(x.ncols() - first);
            let (xs, ys) = (x.subcols(first, take), y.as_mut().subcols_mut(first, take));
            match take {
                1 => self.mul_rows::<1>(xs, ys),
                2 => self.mul_rows::<2>(xs, ys),
                3 => self.mul_rows::<3>(xs, ys),
                4 => self.mul_rows::<4>(xs, ys),
                5 => self.mul_rows::<5>(xs, ys),
                6 => self.mul_rows::<6>(xs, ys),
                7 => self.mul_rows::<7>(xs, ys),
                _ => self.mul_rows::<8>(xs, ys),
            }
            first += take;
        }
    }

    /// Y = A X for exactly B columns.
    fn mul_rows<const B: usize>(&self, x: MatRef<'_, f64>, mut y: MatMut<'_, f64>) {
        let n = self.n;
        let mut xr = vec![[0.0f64; B]; n];
        for c in 0..B {
            for (row, v) in xr.iter_mut().zip(column(x, c)) {
                row[c] = *v;
            }
        }
        let mut yr = vec![[0.0f64; B]; n];
        for j in 0..n {
            let xj = xr[j];
            let mut acc = [0.0f64; B];
            for k in self.col_ptr[j]..self.col_ptr[j + 1] {
                let (i, v) = (self.row_idx[k], self.values[k]);
                if i == j {
                    for l in 0..B {
                        acc[l] += v * xj[l];
                    }
                } else {
                    let xi = xr[i];
                    let yi = &mut yr[i];
                    for l in 0..B {
                        yi[l] += v * xj[l];
                        acc[l] += v * xi[l];
                    }
                }
            }
            for l in 0..B {
                yr[j][l] += acc[l];
            }
        }
        for c in 0..B {
            for (v, row) in column_mut(y.as_mut(), c).iter_mut().zip(&yr) {
                *v = row[c];
            }
        }
    }

    pub(super) fn finite(&self) -> bool {
        self.values.iter().all(|v| v.is_finite())
    }

    pub(super) fn diagonal_sum(&self) -> f64 {
        (0..self.n)
            .map(|j| {
                let k = self.col_ptr[j];
                if k < self.col_ptr[j + 1] && self.row_idx[k] == j {
                    self.values[k]
                } else {
                    0.0
                }
            })
            .sum()
    }
}

/// Column c of a column-major matrix as a slice.
pub(super) fn column<'a>(x: MatRef<'a, f64>, c: usize) -> &'a [f64] {
    x.col(c).try_as_col_major().expect("a column").as_slice()
}

/// Column c of a column-major matrix as a mutable slice.
pub(super) fn column_mut<'a>(x: MatMut<'a, f64>, c: usize) -> &'a mut [f64] {
    x.col_mut(c)
        .try_as_col_major_mut()
        .expect("a column")
        .as_slice_mut()
}

/// `work(first, part)` for consecutive parts of X's columns (`first` the part's first
/// column), one part a thread, on at most `threads` threads (all on this one for 1).
pub(super) fn share_columns(
    x: MatMut<'_, f64>,
    threads: usize,
    work: impl Fn(usize, MatMut<'_, f64>) + Sync,
) {
    let threads = threads.clamp(1, x.ncols().max(1));
    if threads == 1 {
        return work(0, x);
    }
    let per = x.ncols().div_ceil(threads);
    std::thread::scope(|scope| {
        let (mut rest, mut first, work) = (x, 0, &work);
        while rest.ncols() > 0 {
            let take = per.min(rest.ncols());
            let (mine, others) = rest.split_at_col_mut(take);
            rest = others;
            let at = first;
            first += mine.ncols();
            scope.spawn(move || work(at, mine));
        }
    });
}

/// The threads the solver may use: the machine's cores.
pub(super) fn threads() -> usize {
    crate::threads::available()
}
