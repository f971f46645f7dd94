#!/usr/bin/env python3
"""The time of ``mdof.solve`` against the command line's ``mdof solve --format json`` on
every library problem (problems/*.toml), each run interleaved (CLI, Python, CLI, ...) so
that a change in the machine's load falls on both; per problem the fastest of the runs
(the least disturbed), and the totals; and the CPU time of each side (user + system, the
median run), which a loaded machine disturbs less than the wall time.

    python python/tools/bench.py [--runs 5] [--cli target/release/mdof]

The Python side is the whole call from a path: the problem read, analysed and its JSON
rendered in the extension, as the command line does it, without the process start.
Exits 1 when Python's total is more than 10 % over the command line's.
"""

from __future__ import annotations

import argparse
import pathlib
import resource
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
    # the floor of a run of the command line: the process started, nothing solved
    start, start_cpu = [], []
    for _ in range(args.runs * 4):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t = time.perf_counter()
        subprocess.run([args.cli, "--version"], cwd=ROOT, capture_output=True, check=True)
        start.append(time.perf_counter() - t)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        start_cpu.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
    floor = min(start) * 1e3
    floor_cpu = sorted(start_cpu)[len(start_cpu) // 2] * 1e3
    print(f"`mdof --version` (the start of a process): {floor:.1f} ms, cpu {floor_cpu:.1f} ms")
    total_cli = total_py = cpu_cli = cpu_py = 0.0
    print(f"{'problem':36} {'cli ms':>8} {'python ms':>10} {'ratio':>6}   {'cli cpu':>8} {'py cpu':>8}")
    for p in problems:
        rel = str(p.relative_to(ROOT))
        cli, py, ccpu, pcpu = [], [], [], []
        for _ in range(args.runs):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t = time.perf_counter()
            out = subprocess.run([args.cli, "solve", rel, "--format", "json"], cwd=ROOT, capture_output=True)
            cli.append(time.perf_counter() - t)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            ccpu.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
            assert out.returncode == 0, out.stderr
            c0 = time.process_time()
            t = time.perf_counter()
            sol = mdof.solve(p)
            py.append(time.perf_counter() - t)
            pcpu.append(time.process_time() - c0)
            assert sol.to_json().encode() == out.stdout.rstrip(b"\n") or sol.to_json().encode() == out.stdout
        c, q = min(cli) * 1e3, min(py) * 1e3
        cc, qc = sorted(ccpu)[len(ccpu) // 2] * 1e3, sorted(pcpu)[len(pcpu) // 2] * 1e3
        total_cli += c
        total_py += q
        cpu_cli += cc
        cpu_py += qc
        print(f"{p.stem:36} {c:8.1f} {q:10.1f} {q / c:6.2f}   {cc:8.1f} {qc:8.1f}")
    ratio = total_py / total_cli
    print(f"{'total (wall: fastest run)':36} {total_cli:8.1f} {total_py:10.1f} {ratio:6.2f}   {cpu_cli:8.1f} {cpu_py:8.1f}")
    work = total_cli - floor * len(problems)
    print(f"{'wall, the process starts taken off':36} {work:8.1f} {total_py:10.1f} {total_py / work:6.2f}")
    print(f"{'cpu (median run; ratio)':36} {cpu_cli:8.1f} {cpu_py:10.1f} {cpu_py / max(cpu_cli, 1e-9):6.2f}")
    work_cpu = cpu_cli - floor_cpu * len(problems)
    print(f"{'cpu, the process starts taken off':36} {work_cpu:8.1f} {cpu_py:10.1f} {cpu_py / max(work_cpu, 1e-9):6.2f}")
    return 0 if ratio <= 1.10 else 1


if __name__ == "__main__":
    sys.exit(main())
