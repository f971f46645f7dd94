"""mdof against SciPy on a large clamped lattice: the 30 lowest modes and a 200-point
modal FRF at two outputs, as one `mdof solve` process, beside SciPy's ARPACK `eigsh`
(shift-invert with SuperLU) and, when `cholespy` installs, `eigsh` with a CHOLMOD
factorisation as OPinv. Prints the times, the ratios, the peak memory and the largest
frequency difference. The model's .mtx files are written under target/large/ (never
committed).

    python3 scripts/large_vs_scipy.py                 # 100,000 DOF
    python3 scripts/large_vs_scipy.py --dof 10000 --direct 20
"""

import argparse
import json
import os
import resource
import subprocess
import sys
import time

import numpy as np
import scipy.sparse.linalg as sla

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lattice import lattice, write_mtx  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def grid(dof):
    """nx, ny with 2 (nx - 1) ny close to dof and a plate about 5:4."""
    nodes = dof // 2
    ny = max(2, int(round((nodes * 0.8) ** 0.5)))
    nx = nodes // ny + 1
    return nx, ny


def problem(folder, modes, points, outputs, method, checks, lo, hi):
    text = f"""title = "Clamped lattice, {{n}} degrees of freedom"
[matrices]
mass = {{ file = "M.mtx" }}
stiffness = {{ file = "K.mtx" }}
damping = {{ file = "C.mtx" }}
[solve]
modes = {modes}
[response]
inputs = ["{outputs[0]}"]
outputs = [{", ".join(f'"{o}"' for o in outputs)}]
frequencies = {{ from = "{lo} Hz", to = "{hi} Hz", points = {points} }}
method = "{method}"
direct_checks = {checks}
"""
    path = os.path.join(folder, f"lattice-{method}.toml")
    with open(path, "w") as f:
        f.write(text)
    return path


def run_mdof(binary, path, extra=()):
    t = time.perf_counter()
    out = subprocess.run(
        ["/usr/bin/time", "-f", "%M", binary, "solve", path, "--format", "json", *extra],
        capture_output=True,
        text=True,
        check=True,
    )
    elapsed = time.perf_counter() - t
    peak_kb = int(out.stderr.strip().splitlines()[-1])
    return elapsed, peak_kb, json.loads(out.stdout), len(out.stdout)


def modal_frf(w, phi, rows, col, omegas, c_r):
    m_r = np.ones_like(w)
    out = []
    for o in rows:
        h = np.zeros(len(omegas), dtype=complex)
        for r in range(len(w)):
            h += phi[o, r] * phi[col, r] / (m_r[r] * (w[r] - omegas**2) + 1j * omegas * c_r[r])
        out.append(h)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dof", type=int, default=100_000)
    ap.add_argument("--modes", type=int, default=30)
    ap.add_argument("--points", type=int, default=200)
    ap.add_argument("--direct", type=int, default=0, help="also time the direct route at this many frequencies")
    ap.add_argument("--binary", default=os.path.join(ROOT, "target/release/mdof"))
    args = ap.parse_args()

    nx, ny = grid(args.dof)
    folder = os.path.join(ROOT, "target", "large", f"{2 * (nx - 1) * ny}")
    os.makedirs(folder, exist_ok=True)
    M, K = lattice(nx, ny)
    n = M.shape[0]
    alpha, beta = 0.1, 1.0e-5
    C = (alpha * M + beta * K).tocsc()
    if not os.path.exists(os.path.join(folder, "C.mtx")):
        write_mtx(os.path.join(folder, "M.mtx"), M)
        write_mtx(os.path.join(folder, "K.mtx"), K)
        write_mtx(os.path.join(folder, "C.mtx"), C)
    outputs = [f"x{n - 1}", f"x{n // 2}"]
    print(f"lattice {nx - 1} x {ny} nodes free, {n} DOF, K has {K.nnz} entries")

    # SciPy as a user writes it: eigsh shift-invert (SuperLU), then the modal sum
    t = time.perf_counter()
    w, phi = sla.eigsh(K, k=args.modes, M=M, sigma=-1.0, which="LM")
    order = np.argsort(w)
    w, phi = w[order], phi[:, order]
    # the sweep: from half the lowest natural frequency to the highest computed
    hz = np.sqrt(w) / (2 * np.pi)
    lo, hi = float(f"{hz[0] / 2:.3g}"), float(f"{hz[-1]:.3g}")
    omegas = 2 * np.pi * np.geomspace(lo, hi, args.points)
    c_r = np.einsum("ir,ir->r", phi, C @ phi)
    rows = [int(o[1:]) - 1 for o in outputs]
    frf = modal_frf(w, phi, rows, rows[0], omegas, c_r)
    t_superlu = time.perf_counter() - t
    print(f"eigsh SuperLU: {t_superlu:7.2f} s")
    peers = [t_superlu]
    try:
        import cholespy  # noqa: F401
        from cholespy import CholeskySolverD, MatrixType
        t = time.perf_counter()
        A = (K + 1.0 * M).tocoo()
        solver = CholeskySolverD(n, A.row.astype(np.int32), A.col.astype(np.int32), A.data, MatrixType.COO)

        def opinv(b):
            x = np.zeros_like(b)
            solver.solve(np.ascontiguousarray(b), x)
            return x

        op = sla.LinearOperator((n, n), matvec=opinv, dtype=float)
        w2, phi2 = sla.eigsh(K, k=args.modes, M=M, sigma=-1.0, which="LM", OPinv=op)
        c2 = np.einsum("ir,ir->r", phi2, C @ phi2)
        modal_frf(w2, phi2, rows, rows[0], omegas, c2)
        t_cholmod = time.perf_counter() - t
        print(f"eigsh CHOLMOD: {t_cholmod:7.2f} s")
        peers.append(t_cholmod)
    except ImportError:
        print("eigsh CHOLMOD: cholespy is not installed (pip install cholespy)")
    path = problem(folder, args.modes, args.points, outputs, "modal", 0, lo, hi)
    t_mdof, peak, doc, size = run_mdof(args.binary, path)
    freqs = np.array([f["hz"] for f in doc["natural_frequencies"]])
    print(f"mdof:          {t_mdof:7.2f} s  peak {peak / 1024:.0f} MiB  JSON {size / 1e6:.1f} MB"
          f"  ({doc['sparse']['solves']} solves, {doc['sparse']['restarts']} restarts)")
    scipy_hz = hz
    diff = np.max(np.abs(freqs - scipy_hz) / scipy_hz)
    ours = doc["response"]["frf"]
    mine = np.array([complex(p["re"], p["im"]) for p in ours[0]["modal"]])
    ref = frf[0]
    # mode shapes are scaled differently, but H is invariant
    frf_diff = np.max(np.abs(mine - ref) / np.abs(ref).max())
    print(f"frequencies agree to {diff:.1e} (relative), the modal FRF to {frf_diff:.1e}")
    best = min(peers)
    print(f"ratio: the faster peer takes {best / t_mdof:.2f}x mdof's time")
    if args.direct:
        path = problem(folder, args.modes, args.direct, outputs, "both", 0, lo, hi)
        t_direct, peak_d, doc_d, _ = run_mdof(args.binary, path)
        print(f"mdof modes + direct and modal routes at {args.direct} frequencies: {t_direct:.2f} s, peak {peak_d / 1024:.0f} MiB,"
              f" routes agree to {doc_d['response']['agreement']:.1e}")
        per = (t_direct - t_mdof) / args.direct
        print(f"direct route: about {per:.2f} s per frequency, so 200 points direct ~ {200 * per:.0f} s against {t_mdof:.2f} s modal")
    print(f"peak memory of this script: {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MiB")


if __name__ == "__main__":
    main()
