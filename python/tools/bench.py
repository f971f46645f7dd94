#!/usr/bin/env python3
"""The time of ``mdof.solve`` against the command line's ``mdof solve --format json`` on
every library problem (problems/*.toml), each run interleaved (CLI, Python, CLI, ...) so
that a change in the machine's load falls on both; per problem the fastest of the runs
(the least disturbed), and the totals.

    python python/tools/bench.py [--runs 5] [--cli target/release/mdof]

The Python side is the whole call from a path: the problem read, analysed and its JSON
rendered in the extension, as the command line does it, without the process start.
Exits 1 when Python's total is more than 10 % over the command line's.
"""

from __future__ import annotations

import argparse
import pathlib
import subprocess
import sys
import time

import mdof

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--cli", default=str(ROOT / "target" / "release" / "mdof"))
    args = ap.parse_args()
    problems = sorted((ROOT / "problems").glob("*.toml"))
    total_cli = total_py = 0.0
    print(f"{'problem':40} {'cli ms':>9} {'python ms':>10} {'ratio':>6}")
    for p in problems:
        rel = str(p.relative_to(ROOT))
        cli, py = [], []
        for _ in range(args.runs):
            t = time.perf_counter()
            out = subprocess.run([args.cli, "solve", rel, "--format", "json"], cwd=ROOT, capture_output=True)
            cli.append(time.perf_counter() - t)
            assert out.returncode == 0, out.stderr
            t = time.perf_counter()
            sol = mdof.solve(p)
            py.append(time.perf_counter() - t)
            assert sol.to_json().encode() == out.stdout.rstrip(b"\n") or sol.to_json().encode() == out.stdout
        c, q = min(cli) * 1e3, min(py) * 1e3
        total_cli += c
        total_py += q
        print(f"{p.stem:40} {c:9.1f} {q:10.1f} {q / c:6.2f}")
    ratio = total_py / total_cli
    print(f"{'total':40} {total_cli:9.1f} {total_py:10.1f} {ratio:6.2f}")
    return 0 if ratio <= 1.10 else 1


if __name__ == "__main__":
    sys.exit(main())
