"""A clamped plane lattice of point masses on springs, for mdof's large-model tests and
benchmarks: nodes on an nx x ny grid with two degrees of freedom each (u, v), axial
springs to the right and upper neighbours and both diagonals, the left column clamped.
The masses and spring rates vary smoothly so that no two modes coincide.

    from lattice import lattice, write_mtx
    M, K = lattice(50, 40)           # scipy.sparse CSC, 2 * 49 * 40 degrees of freedom
    write_mtx("M.mtx", M)
"""

import numpy as np
import scipy.sparse as sp


def lattice(nx, ny, k=1.0e6, m=1.0, clamped=True):
    """M and K (scipy.sparse, symmetric) of the lattice with nx columns (the first clamped,
    or every node free)."""
    free = [(i, j) for i in range(0 if not clamped else 1, nx) for j in range(ny)]
    index = {node: 2 * a for a, node in enumerate(free)}
    n = 2 * len(free)
    rows, cols, vals = [], [], []

    def spring(a, b, rate):
        (i0, j0), (i1, j1) = a, b
        e = np.array([i1 - i0, j1 - j0], dtype=float)
        e /= np.linalg.norm(e)
        block = rate * np.outer(e, e)
        ends = [index.get(a), index.get(b)]
        signs = [1.0, -1.0]
        for p in range(2):
            for q in range(2):
                if ends[p] is None or ends[q] is None:
                    continue
                for r in range(2):
                    for s in range(2):
                        rows.append(ends[p] + r)
                        cols.append(ends[q] + s)
                        vals.append(signs[p] * signs[q] * block[r, s])

    for i in range(nx):
        for j in range(ny):
            rate = k * (1.0 + 0.3 * np.sin(0.7 * i + 1.3 * j))
            if i + 1 < nx:
                spring((i, j), (i + 1, j), rate)
            if j + 1 < ny:
                spring((i, j), (i, j + 1), rate)
            if i + 1 < nx and j + 1 < ny:
                spring((i, j), (i + 1, j + 1), 0.5 * rate)
            if i + 1 < nx and j > 0:
                spring((i, j), (i + 1, j - 1), 0.5 * rate)
    K = sp.csc_matrix((vals, (rows, cols)), shape=(n, n))
    masses = np.array([m * (1.0 + 0.2 * np.cos(0.9 * i + 0.4 * j)) for (i, j) in free])
    M = sp.diags(np.repeat(masses, 2)).tocsc()
    return M, K


def write_mtx(path, A, comment="written by scripts/lattice.py"):
    """The lower triangle of a symmetric matrix as a Matrix Market coordinate file."""
    L = sp.tril(A).tocoo()
    order = np.lexsort((L.row, L.col))
    with open(path, "w") as f:
        f.write("%%MatrixMarket matrix coordinate real symmetric\n")
        f.write(f"% {comment}\n")
        f.write(f"{A.shape[0]} {A.shape[1]} {L.nnz}\n")
        for r, c, v in zip(L.row[order], L.col[order], L.data[order]):
            f.write(f"{r + 1} {c + 1} {float(v)!r}\n")


def lattice3d(nx, ny, nz, k=1.0e6, m=1.0):
    """M and K of a solid lattice: nodes on an nx x ny x nz grid with three degrees of
    freedom each, axial springs to the neighbours along the three axes and across the
    diagonals of each face, the face x = 0 clamped (more fill in the factor than a plane
    lattice of the same size). Built with numpy, so a million degrees of freedom take
    seconds."""
    ii, jj, kk = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    ii, jj, kk = ii.ravel(), jj.ravel(), kk.ravel()
    free = ii > 0
    index = np.full(ii.shape, -1)
    index[free] = 3 * np.arange(free.sum())
    n = 3 * int(free.sum())
    node = lambda i, j, l: (i * ny + j) * nz + l  # noqa: E731
    rows, cols, vals = [], [], []
    directions = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, -1, 0), (1, 0, 1),
                  (1, 0, -1), (0, 1, 1), (0, 1, -1)]
    for d in directions:
        e = np.array(d, dtype=float) / np.linalg.norm(d)
        block = np.outer(e, e)
        i1, j1, k1 = ii + d[0], jj + d[1], kk + d[2]
        ok = (i1 < nx) & (j1 >= 0) & (j1 < ny) & (k1 >= 0) & (k1 < nz)
        a = node(ii[ok], jj[ok], kk[ok])
        b = node(i1[ok], j1[ok], k1[ok])
        rate = k * (1.0 + 0.3 * np.sin(0.7 * ii[ok] + 1.3 * jj[ok] + 0.5 * kk[ok]))
        rate = rate * (1.0 if sum(map(abs, d)) == 1 else 0.5)
        ends = [index[a], index[b]]
        for p in range(2):
            for q in range(2):
                keep = (ends[p] >= 0) & (ends[q] >= 0)
                sign = 1.0 if p == q else -1.0
                for r in range(3):
                    for s in range(3):
                        rows.append(ends[p][keep] + r)
                        cols.append(ends[q][keep] + s)
                        vals.append(sign * block[r, s] * rate[keep])
    K = sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
    masses = m * (1.0 + 0.2 * np.cos(0.9 * ii[free] + 0.4 * jj[free] + 0.3 * kk[free]))
    M = sp.diags(np.repeat(masses, 3)).tocsc()
    return M, K


def write_mtx_fast(path, A, comment="written by scripts/lattice.py"):
    """As write_mtx, with numpy's formatting (for models of millions of entries)."""
    L = sp.tril(A).tocoo()
    order = np.lexsort((L.row, L.col))
    data = np.column_stack([L.row[order] + 1, L.col[order] + 1, L.data[order]])
    with open(path, "w") as f:
        f.write("%%MatrixMarket matrix coordinate real symmetric\n")
        f.write(f"% {comment}\n")
        f.write(f"{A.shape[0]} {A.shape[1]} {L.nnz}\n")
        np.savetxt(f, data, fmt=["%d", "%d", "%.17g"])
