"""How mdof's sparse route scales: one `mdof solve` process per model, the 30 lowest modes
and a 200-point modal FRF at two outputs (as scripts/large_vs_scipy.py), for plane lattices
of about 1e4, 1e5, 4e5 and 1e6 degrees of freedom and a solid (3D) lattice of about 1e5
(more fill in the factor). Prints a Markdown table of time, peak memory, the factor's size
and the solver's effort. Models are written under target/large/ (never committed).

    python3 scripts/large_scale.py                  # every size
    python3 scripts/large_scale.py --only plane-1e4 solid-1e5

A million degrees of freedom of a plane lattice, and the solid one (its factor fills more),
need more memory than an analysis may hold by default (2 GiB), so every model is solved
with `--memory 16` (GiB).
"""

import argparse
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lattice import lattice, lattice3d, write_mtx_fast  # noqa: E402
from large_vs_scipy import ROOT, grid, problem, run_mdof  # noqa: E402

MODELS = {
    "plane-1e4": ("plane", 10_000),
    "plane-1e5": ("plane", 100_000),
    "plane-4e5": ("plane", 400_000),
    "plane-1e6": ("plane", 1_000_000),
    "solid-1e5": ("solid", 100_000),
}


def model(kind, dof):
    """The model's folder, with M, K and C written once."""
    if kind == "plane":
        nx, ny = grid(dof)
        make = lambda: lattice(nx, ny)  # noqa: E731
        n = 2 * (nx - 1) * ny
    else:
        side = round((dof / 3) ** (1 / 3))
        nx, ny, nz = side + 1, side, side
        make = lambda: lattice3d(nx, ny, nz)  # noqa: E731
        n = 3 * (nx - 1) * ny * nz
    # a plane lattice in the folder large_vs_scipy.py writes it to
    folder = os.path.join(ROOT, "target", "large", f"{n}" if kind == "plane" else f"solid-{n}")
    os.makedirs(folder, exist_ok=True)
    if not os.path.exists(os.path.join(folder, "C.mtx")):
        M, K = make()
        C = (0.1 * M + 1.0e-5 * K).tocsc()
        for name, A in (("M", M), ("K", K), ("C", C)):
            write_mtx_fast(os.path.join(folder, f"{name}.mtx"), A)
    return folder, n


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", nargs="*", default=list(MODELS))
    ap.add_argument("--binary", default=os.path.join(ROOT, "target/release/mdof"))
    args = ap.parse_args()
    print("| model | DOF | K entries | factor entries | solves | time | peak memory | JSON |")
    print("|---|---|---|---|---|---|---|---|")
    for name in args.only:
        kind, dof = MODELS[name]
        folder, n = model(kind, dof)
        with open(os.path.join(folder, "K.mtx")) as f:
            f.readline()
            f.readline()
            entries = int(f.readline().split()[2])
        # the sweep of large_vs_scipy.py needs the frequencies first: a fixed decade here
        path = problem(folder, 30, 200, [f"x{n}", f"x{n // 2}"], "modal", 0, 1.0, 100.0)
        # the million-DOF plane and the solid lattice need more than the default 2 GiB
        extra = ["--memory", "16"]
        t, peak, doc, size = run_mdof(args.binary, path, extra)
        s = doc["sparse"]
        print(f"| {kind} | {n:,} | {entries:,} | {s['factor_entries']:,} | {s['solves']} | {t:.2f} s "
              f"| {peak / 1024:.0f} MiB | {size / 1e6:.1f} MB |", flush=True)
        assert len(doc["natural_frequencies"]) == 30
        assert max(s["residuals"]) < 1e-7


if __name__ == "__main__":
    main()
