//! Products of tall blocks, the basis's Gram-Schmidt: A^T B and Y + A C for A with many
//! rows, the rows shared among the threads. With at most eight columns in B (or C), as for
//! a Lanczos block, the product streams A once in chunks of rows, B's chunk held by rows in
//! the first-level cache, four columns of A at a time (a matrix product packs A first,
//! reading it twice); wider ones go to faer's matrix product.

use super::lower::{column, column_mut, threads};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};

/// The most columns of B or C the streamed products take.
const NARROW: usize = 8;

/// Rows of a chunk: B's (or Y's) chunk by rows, ROWS x 8 (64 KiB), stays in the
/// second-level cache while each column of A is read in runs long enough to stream.
const ROWS: usize = 1024;

/// Row ranges for the threads: at most `threads()` of them, none when the work (rows times
/// the other sizes of a product) is too small to share.
fn row_ranges(rows: usize, work: usize) -> Vec<(usize, usize)> {
    let threads = if work >= 1 << 21 { threads() } else { 1 };
    let per = rows.div_ceil(threads.max(1)).max(1);
    (0..rows)
        .step_by(per)
        .map(|start| (start, per.min(rows - start)))
        .collect()
}

/// A^T B for tall A (n x j) and B (n x k), the rows shared among the threads.
pub(super) fn transpose_times(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> Mat<f64> {
    let ranges = row_ranges(a.nrows(), a.nrows() * a.ncols() * b.ncols());
    let part = |(start, len): (usize, usize)| {
        let (a, b) = (a.subrows(start, len), b.subrows(start, len));
        if b.ncols() <= NARROW && unit_stride(a) && unit_stride(b) {
            return narrow_transpose_times(a, b);
        }
        let mut c = Mat::<f64>::zeros(a.ncols(), b.ncols());
        matmul(c.as_mut(), Accum::Replace, a.transpose(), b, 1.0, Par::Seq);
        c
    };
    if ranges.len() <= 1 {
        return part((0, a.nrows()));
    }
    std::thread::scope(|scope| {
        let handles: Vec<_> = ranges
            .iter()
            .map(|&r| scope.spawn(move || part(r)))
            .collect();
        let mut sum = Mat::<f64>::zeros(a.ncols(), b.ncols());
        for h in handles {
            sum += h.join().expect("a product thread");
        }
        sum
    })
}

/// Y = beta Y + alpha A C for tall A (n x j), C (j x k), the rows shared among the threads
/// (`accumulate` false: Y is replaced).
pub(super) fn times_into(
    y: MatMut<'_, f64>,
    accumulate: bool,
    a: MatRef<'_, f64>,
    c: MatRef<'_, f64>,
    alpha: f64,
) {
    let ranges = row_ranges(a.nrows(), a.nrows() * a.ncols() * c.ncols());
    let part = |y: MatMut<'_, f64>, a: MatRef<'_, f64>| {
        if c.ncols() <= NARROW && unit_stride(a) && unit_stride(y.as_ref()) {
            return narrow_times_into(y, accumulate, a, c, alpha);
        }
        let accum = if accumulate {
            Accum::Add
        } else {
            Accum::Replace
        };
        matmul(y, accum, a, c, alpha, Par::Seq)
    };
    if ranges.len() <= 1 {
        return part(y, a);
    }
    std::thread::scope(|scope| {
        let mut rest = y;
        for (start, len) in ranges {
            let (mine, others) = rest.split_at_row_mut(len);
            rest = others;
            let a = a.subrows(start, len);
            let part = &part;
            scope.spawn(move || part(mine, a));
        }
    });
}

/// Whether each column of X is contiguous.
fn unit_stride(x: MatRef<'_, f64>) -> bool {
    x.row_stride() == 1 || x.nrows() <= 1
}

/// Whether the processor has AVX2 and FMA (the standard library caches the answer).
#[cfg(target_arch = "x86_64")]
fn avx2() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

/// A^T B for B of at most eight columns, A streamed once.
fn narrow_transpose_times(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> Mat<f64> {
    let mut sums = vec![[0.0f64; NARROW]; a.ncols()];
    #[cfg(target_arch = "x86_64")]
    if avx2() {
        // SAFETY: the processor has the features the function is compiled for
        unsafe { transpose_times_avx2(a, b, &mut sums) };
        return Mat::from_fn(a.ncols(), b.ncols(), |p, l| sums[p][l]);
    }
    transpose_times_rows::<false>(a, b, &mut sums);
    Mat::from_fn(a.ncols(), b.ncols(), |p, l| sums[p][l])
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn transpose_times_avx2(a: MatRef<'_, f64>, b: MatRef<'_, f64>, sums: &mut [[f64; NARROW]]) {
    transpose_times_rows::<true>(a, b, sums)
}

/// s + x y, fused where the processor has FMA.
#[inline(always)]
fn add_product<const FUSED: bool>(s: f64, x: f64, y: f64) -> f64 {
    if FUSED {
        x.mul_add(y, s)
    } else {
        s + x * y
    }
}

/// sums[p] += A[:, p]^T B chunk by chunk of rows: B's chunk by rows, then four columns of A
/// against it at a time, each with its own sums.
#[inline(always)]
fn transpose_times_rows<const FUSED: bool>(
    a: MatRef<'_, f64>,
    b: MatRef<'_, f64>,
    sums: &mut [[f64; NARROW]],
) {
    let (n, j, k) = (a.nrows(), a.ncols(), b.ncols());
    let mut rows = [[0.0f64; NARROW]; ROWS];
    let mut start = 0;
    while start < n {
        let len = ROWS.min(n - start);
        for l in 0..k {
            for (row, v) in rows.iter_mut().zip(&column(b, l)[start..start + len]) {
                row[l] = *v;
            }
        }
        let rows = &rows[..len];
        let mut p = 0;
        while p + 4 <= j {
            let cols: [&[f64]; 4] = std::array::from_fn(|g| &column(a, p + g)[start..start + len]);
            let mut s = [[0.0f64; NARROW]; 4];
            for (i, row) in rows.iter().enumerate() {
                for g in 0..4 {
                    let x = cols[g][i];
                    for l in 0..NARROW {
                        s[g][l] = add_product::<FUSED>(s[g][l], x, row[l]);
                    }
                }
            }
            for g in 0..4 {
                for l in 0..NARROW {
                    sums[p + g][l] += s[g][l];
                }
            }
            p += 4;
        }
        for (p, sum) in sums.iter_mut().enumerate().skip(p) {
            let col = &column(a, p)[start..start + len];
            let mut s = [0.0f64; NARROW];
            for (x, row) in col.iter().zip(rows) {
                for l in 0..NARROW {
                    s[l] = add_product::<FUSED>(s[l], *x, row[l]);
                }
            }
            for l in 0..NARROW {
                sum[l] += s[l];
            }
        }
        start += len;
    }
}

/// Y = beta Y + alpha A C for C of at most eight columns, A streamed once.
fn narrow_times_into(
    y: MatMut<'_, f64>,
    accumulate: bool,
    a: MatRef<'_, f64>,
    c: MatRef<'_, f64>,
    alpha: f64,
) {
    let mut coefficients = vec![[0.0f64; NARROW]; a.ncols()];
    for (p, row) in coefficients.iter_mut().enumerate() {
        for (l, v) in row.iter_mut().enumerate().take(c.ncols()) {
            *v = c[(p, l)];
        }
    }
    #[cfg(target_arch = "x86_64")]
    if avx2() {
        // SAFETY: the processor has the features the function is compiled for
        return unsafe { times_into_avx2(y, accumulate, a, &coefficients, alpha) };
    }
    times_into_rows::<false>(y, accumulate, a, &coefficients, alpha)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn times_into_avx2(
    y: MatMut<'_, f64>,
    accumulate: bool,
    a: MatRef<'_, f64>,
    coefficients: &[[f64; NARROW]],
    alpha: f64,
) {
    times_into_rows::<true>(y, accumulate, a, coefficients, alpha)
}

/// Y = beta Y + alpha A C chunk by chunk of rows: A C's chunk by rows from four columns of A
/// at a time, then added to Y's columns.
#[inline(always)]
fn times_into_rows<const FUSED: bool>(
    mut y: MatMut<'_, f64>,
    accumulate: bool,
    a: MatRef<'_, f64>,
    coefficients: &[[f64; NARROW]],
    alpha: f64,
) {
    let (n, j, k) = (a.nrows(), a.ncols(), y.ncols());
    let mut rows = [[0.0f64; NARROW]; ROWS];
    let mut start = 0;
    while start < n {
        let len = ROWS.min(n - start);
        let rows = &mut rows[..len];
        rows.fill([0.0; NARROW]);
        let mut p = 0;
        while p + 4 <= j {
            let cols: [&[f64]; 4] = std::array::from_fn(|g| &column(a, p + g)[start..start + len]);
            let cs: [[f64; NARROW]; 4] = std::array::from_fn(|g| coefficients[p + g]);
            for (i, row) in rows.iter_mut().enumerate() {
                // two short sums rather than one chain of four, so the products overlap
                let x: [f64; 4] = std::array::from_fn(|g| cols[g][i]);
                for l in 0..NARROW {
                    let first = add_product::<FUSED>(x[0] * cs[0][l], x[1], cs[1][l]);
                    let second = add_product::<FUSED>(x[2] * cs[2][l], x[3], cs[3][l]);
                    row[l] += first + second;
                }
            }
            p += 4;
        }
        for (p, cp) in coefficients.iter().enumerate().skip(p) {
            let col = &column(a, p)[start..start + len];
            for (x, row) in col.iter().zip(rows.iter_mut()) {
                for l in 0..NARROW {
                    row[l] = add_product::<FUSED>(row[l], *x, cp[l]);
                }
            }
        }
        for l in 0..k {
            let out = &mut column_mut(y.as_mut(), l)[start..start + len];
            if accumulate {
                for (v, row) in out.iter_mut().zip(rows.iter()) {
                    *v += alpha * row[l];
                }
            } else {
                for (v, row) in out.iter_mut().zip(rows.iter()) {
                    *v = alpha * row[l];
                }
            }
        }
        start += len;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn block(n: usize, k: usize, seed: f64) -> Mat<f64> {
        Mat::from_fn(n, k, |i, j| ((i * 7 + j * 13) as f64 * seed).sin())
    }

    /// The streamed products agree with faer's matrix product, for every width up to eight
    /// and lengths that are not whole chunks.
    #[test]
    fn the_streamed_products_are_the_matrix_products() {
        for &(n, j, k) in &[
            (1000, 13, 8),
            (777, 4, 3),
            (300, 1, 1),
            (2 * ROWS + 5, 30, 5),
        ] {
            let a = block(n, j, 0.37);
            let b = block(n, k, 0.11);
            let mut expected = Mat::<f64>::zeros(j, k);
            matmul(
                expected.as_mut(),
                Accum::Replace,
                a.transpose(),
                b.as_ref(),
                1.0,
                Par::Seq,
            );
            let got = narrow_transpose_times(a.as_ref(), b.as_ref());
            assert!((&got - &expected).norm_max() <= 1e-12 * expected.norm_max());

            let c = block(j, k, 0.23);
            for accumulate in [false, true] {
                let mut y = block(n, k, 0.05);
                let mut expected = y.clone();
                let accum = if accumulate {
                    Accum::Add
                } else {
                    Accum::Replace
                };
                matmul(
                    expected.as_mut(),
                    accum,
                    a.as_ref(),
                    c.as_ref(),
                    -0.5,
                    Par::Seq,
                );
                narrow_times_into(y.as_mut(), accumulate, a.as_ref(), c.as_ref(), -0.5);
                assert!((&y - &expected).norm_max() <= 1e-12 * expected.norm_max());
            }
        }
    }
}
