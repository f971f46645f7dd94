"""Whole-process `mdof solve FILE --format json` beside SymPy doing less (M, K and the
expanded det(K - lambda M) only, derived from the energies as mdof derives them), measured in
the same run, for the README's speed table.

    cargo build --release --bin mdof
    python3 scripts/compare_sympy.py [target/release/mdof]

Prints the median of repeated runs of each, in wall time and in CPU time (user + system of
this process and of the children it waited for, from getrusage: for mdof its process and the
spawning of it, for SymPy its work), and the ratios. On
a machine shared with other work the wall time includes waiting for a core; the CPU time
does not, so it is the steadier of the two. SymPy (BSD) is an independent baseline;
sympy_baseline.py holds its two cases.
"""
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

import sympy_baseline as sb

ROOT = Path(__file__).resolve().parent.parent
MDOF = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "target/release/mdof")


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def median_seconds(f, runs):
    """The medians of `runs` calls of f: (wall seconds, CPU seconds of this process and of
    the children it waited for)."""
    walls, cpus = [], []
    for _ in range(runs):
        # SymPy caches results: without clearing, a repeat costs next to nothing
        sb.sp.core.cache.clear_cache()
        c = time.process_time() + children_cpu()
        t = time.perf_counter()
        f()
        walls.append(time.perf_counter() - t)
        cpus.append(time.process_time() + children_cpu() - c)
    return statistics.median(walls), statistics.median(cpus)


def mdof(problem):
    subprocess.run([MDOF, "solve", str(problem), "--format", "json"], check=True,
                   stdout=subprocess.DEVNULL)


def main():
    cases = [
        ("6-mass chain, 13 distinct symbols", ROOT / "benches/problems/chain6.toml",
         lambda: sb.chain(6)),
        ("5-link pendulum, non-linear energies", ROOT / "benches/problems/pendulum5.toml",
         lambda: sb.pendulum(5)),
    ]
    print(f"load average at the start: {' '.join(f'{x:.1f}' for x in os.getloadavg())}")
    print("| problem | mdof whole process, wall (CPU) | SymPy M, K, det, wall (CPU) "
          "| ratio, wall (CPU) |")
    print("|---|---|---|---|")
    for name, problem, sympy_case in cases:
        ours = median_seconds(lambda: mdof(problem), 30)
        theirs = median_seconds(sympy_case, 3)
        print(f"| {name} | {ours[0] * 1000:.1f} ms ({ours[1] * 1000:.1f} ms) "
              f"| {theirs[0] * 1000:,.0f} ms ({theirs[1] * 1000:,.0f} ms) "
              f"| {theirs[0] / ours[0]:.0f}x ({theirs[1] / ours[1]:.0f}x) |")
    lib = sorted((ROOT / "problems").glob("*.toml"))
    times = [median_seconds(lambda p=p: mdof(p), 15) for p in lib]
    for k, what in [(0, "wall"), (1, "CPU")]:
        t = [x[k] for x in times]
        print(f"every library problem ({len(lib)}) as one process, {what}: median "
              f"{statistics.median(t) * 1000:.1f} ms, slowest {max(t) * 1000:.1f} ms "
              f"({lib[t.index(max(t))].stem})")
    chain30 = median_seconds(lambda: mdof(ROOT / "benches/problems/chain30.toml"), 15)
    print(f"30-mass numeric chain as one process: median {chain30[0] * 1000:.1f} ms wall "
          f"({chain30[1] * 1000:.1f} ms CPU)")
    print(f"load average at the end: {' '.join(f'{x:.1f}' for x in os.getloadavg())}")

if __name__ == "__main__":
    main()
