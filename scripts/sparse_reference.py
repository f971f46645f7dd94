"""Reference numbers for tests/it/large.rs from SciPy: a clamped lattice of 480 degrees of
freedom (M, K and Rayleigh damping C as Matrix Market files) with its 12 lowest modes by
ARPACK's shift-invert eigsh (SuperLU), the 12-mode modal receptances with c_r = phi_r^T C
phi_r and the direct receptances by spsolve at a few frequencies; and a free lattice of
160 degrees of freedom (three rigid-body modes) with its lowest eigenvalues by the dense
scipy.linalg.eigh; and a clamped lattice of 2,000 degrees of freedom with its 30 lowest
modes by the dense scipy.linalg.eigh and the 30-mode modal receptances from them (the
sparse solver's modes and FRFs against the dense solution). Writes tests/problems/large/. Run: python3 scripts/sparse_reference.py
"""

import json
import os
import sys

import numpy as np
import scipy.linalg as la
import scipy.sparse.linalg as sla

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lattice import lattice, write_mtx  # noqa: E402

OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests/problems/large")


def dense_lattice():
    """The 2,000-DOF lattice, its 30 lowest modes by the dense eigh, and the 30-mode modal
    receptances from them."""
    M, K = lattice(41, 25)
    C = (0.1 * M + 1.0e-5 * K).tocsc()
    for name, A in (("M", M), ("K", K), ("C", C)):
        write_mtx(os.path.join(OUT, f"lattice-2000-{name}.mtx"), A, "scripts/sparse_reference.py")
    n = M.shape[0]
    w, phi = la.eigh(K.toarray(), M.toarray(), subset_by_index=[0, 29])
    outputs = [n - 1, n // 2]
    inp = n - 1
    c_r = np.einsum("ir,ir->r", phi, C @ phi)
    m_r = np.einsum("ir,ir->r", phi, M @ phi)
    omegas = [10.0, 40.0, 90.0, 150.0, 230.0]
    modal = []
    for o in outputs:
        for x in omegas:
            h = np.sum(phi[o] * phi[inp] / (m_r * (w - x**2) + 1j * x * c_r))
            modal.append([h.real, h.imag])
    return {
        "dof": n,
        "eigenvalues": list(map(float, w)),
        "outputs": [f"x{o + 1}" for o in outputs],
        "input": f"x{inp + 1}",
        "rad_per_s": omegas,
        "modal": modal,
    }


def main():
    os.makedirs(OUT, exist_ok=True)
    M, K = lattice(21, 12)
    C = (0.1 * M + 1.0e-5 * K).tocsc()
    for name, A in (("M", M), ("K", K), ("C", C)):
        write_mtx(os.path.join(OUT, f"lattice-{name}.mtx"), A, "scripts/sparse_reference.py")
    n = M.shape[0]
    modes = 12
    w, phi = sla.eigsh(K, k=modes, M=M, sigma=-1.0, which="LM")
    order = np.argsort(w)
    w, phi = w[order], phi[:, order]
    outputs = [n - 1, n // 2]  # 0-based: x480, x241
    inp = n - 1
    c_r = np.einsum("ir,ir->r", phi, C @ phi)
    m_r = np.einsum("ir,ir->r", phi, M @ phi)
    omegas = [20.0, 55.0, 140.0]
    modal, direct = [], []
    for o in outputs:
        for x in omegas:
            h = np.sum(phi[o] * phi[inp] / (m_r * (w - x**2) + 1j * x * c_r))
            modal.append([h.real, h.imag])
            Z = (K - x**2 * M + 1j * x * C).tocsc()
            e = np.zeros(n, dtype=complex)
            e[inp] = 1.0
            d = sla.spsolve(Z, e)[o]
            direct.append([d.real, d.imag])
    Mf, Kf = lattice(10, 8, clamped=False)
    write_mtx(os.path.join(OUT, "free-M.mtx"), Mf, "scripts/sparse_reference.py")
    write_mtx(os.path.join(OUT, "free-K.mtx"), Kf, "scripts/sparse_reference.py")
    free = la.eigh(Kf.toarray(), Mf.toarray(), eigvals_only=True)[:8]
    dense = dense_lattice()
    ref = {
        "dense_2000": dense,
        "lattice": {
            "dof": n,
            "eigenvalues": list(map(float, w)),
            "outputs": [f"x{o + 1}" for o in outputs],
            "input": f"x{inp + 1}",
            "rad_per_s": omegas,
            "modal": modal,
            "direct": direct,
        },
        "free": {"dof": Mf.shape[0], "eigenvalues": list(map(float, free))},
    }
    with open(os.path.join(OUT, "reference.json"), "w") as f:
        json.dump(ref, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
