#!/usr/bin/env python3
"""A bounded load test of `mdof serve` (standard library only).

Starts `mdof serve --playground` on an ephemeral port of 127.0.0.1, then sends a fixed
number of requests and stops by itself:

1. a first check of every library problem (cold: the problem is analysed);
2. POST /api/check of library answers with 1, 8 and 32 concurrent clients (each client
   on its own keep-alive connection), with /healthz probed every 50 ms throughout;
3. a mixed phase at 32 clients: checks, solves of library problems (POST /api/solve) and a
   problem whose exact work exceeds the budget;
4. a hostile phase: 64 hostile clients at once (symbolic 400x400 tridiagonal problems and
   the over-budget problem posted to /api/solve, request heads that never end, 100 KiB
   heads, bodies sent a byte a second, form posts with bad percent-encoding), each sending
   one such request, while 4 well-behaved clients check answers until the last hostile
   request is over; the checks' p50/p99 and every answer's status are reported.

Prints requests per second, p50/p99 latency, failed requests, /healthz latency during
load and the server's peak resident memory (VmHWM), as Markdown, with the machine.

    cargo build --release && python3 scripts/load_serve.py
"""

import argparse
import http.client
import os
import pathlib
import platform
import re
import signal
import socket
import statistics
import subprocess
import sys
import threading
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent


def heavy_problem():
    """Eight masses, each mass and spring a sum of three of sixteen symbols: the exact
    frequency equation is over the work budget (tests/it/serve.rs has the same problem)."""
    masses = ["a + b + c", "d + e + f", "g + h + l", "n + o + p", "q + r + s", "u + v + w",
              "a + e + z", "b + h + q"]
    springs = ["c + d + g", "f + l + n", "o + r + u", "p + s + w", "v + z + a", "e + q + b",
               "h + c + d", "g + l + o"]
    names = sorted({c for s in masses + springs for c in s if c.islower()})
    coords = ", ".join(f'"x{i}"' for i in range(1, 9))
    kinetic = " + ".join(f"1/2*({m})*x{i + 1}'^2" for i, m in enumerate(masses))
    potential = [f"1/2*({springs[0]})*x1^2"] + [
        f"1/2*({k})*(x{i + 1} - x{i})^2" for i, k in enumerate(springs) if i > 0]
    params = "".join(f"{c} = {{}}\n" for c in names)
    return (f'title = "Eight masses"\ncoordinates = [{coords}]\n[parameters]\n{params}'
            f'[energies]\nkinetic = "{kinetic}"\npotential = "{" + ".join(potential)}"\n')


def tridiagonal(n):
    """A symbolic tridiagonal [matrices] of n coordinates, a symbol per mass and spring:
    the exact work is far over any budget, and its matrices are large."""
    coords = ", ".join(f'"x{i}"' for i in range(n))
    params = "".join(f'm{i} = {{ description = "x" }}\n' for i in range(n))
    params += "".join(f'k{i} = {{ description = "x" }}\n' for i in range(n + 1))
    mass = ", ".join("[" + ", ".join(f'"m{i}"' if i == j else "0" for j in range(n)) + "]"
                     for i in range(n))

    def k(i, j):
        if i == j:
            return f'"k{i}+k{i + 1}"'
        return f'"-k{max(i, j)}"' if abs(i - j) == 1 else "0"
    stiffness = ", ".join("[" + ", ".join(k(i, j) for j in range(n)) + "]" for i in range(n))
    return (f'title = "Tridiagonal chain of {n}"\ncoordinates = [{coords}]\n\n[parameters]\n'
            f'{params}\n[matrices]\nmass = [{mass}]\nstiffness = [{stiffness}]\n')


def library(problems):
    """The answer files to check and the problem files to solve."""
    names = sorted(p.stem for p in problems.glob("*.toml"))
    checks = []
    for f in sorted((problems / "answers").glob("*.toml")):
        text = re.sub(r'problem = "\.\./([^"]+)\.toml"', r'problem = "\1"', f.read_text())
        checks.append(text.encode())
    # one wrong answer for every library problem, so that every one is marked
    for n in names:
        checks.append(f'problem = "{n}"\n[answers]\nnatural_frequencies = ["1 rad/s"]\n'.encode())
    solves = [(problems / f"{n}.toml").read_bytes() for n in names]
    return names, checks, solves


class Server:
    def __init__(self, binary, problems, workers):
        args = [binary, "serve", "--addr", "127.0.0.1:0", "--problems", str(problems),
                "--playground"]
        if workers:
            args += ["--workers", str(workers)]
        self.proc = subprocess.Popen(args, stdin=subprocess.DEVNULL,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                     text=True)
        self.lines = 0
        line = self.proc.stderr.readline()
        m = re.search(r"listening on http://([0-9.]+):([0-9]+)", line)
        if not m:
            self.proc.kill()
            sys.exit(f"mdof serve did not start: {line}")
        self.host, self.port = m.group(1), int(m.group(2))
        assert self.host == "127.0.0.1"
        # the log (one line per request) is drained so that the pipe never fills
        threading.Thread(target=self._drain, daemon=True).start()

    def _drain(self):
        for _ in self.proc.stderr:
            self.lines += 1

    def peak_rss_mib(self):
        with open(f"/proc/{self.proc.pid}/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
        return float("nan")

    def rss_mib(self):
        with open(f"/proc/{self.proc.pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024
        return float("nan")

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        try:
            return self.proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            return None


def post(conn, path, body):
    conn.request("POST", path, body=body, headers={"Content-Type": "application/toml"})
    r = conn.getresponse()
    data = r.read()
    return r.status, data


def run_clients(server, clients, jobs):
    """Run the jobs (path, body, accepted statuses, label) on `clients` threads, each with
    its own connection; per label, the latencies in ms and the failures."""
    results = {}
    lock = threading.Lock()
    cursor = iter(range(len(jobs)))

    def client():
        conn = http.client.HTTPConnection(server.host, server.port, timeout=60)
        while True:
            with lock:
                i = next(cursor, None)
            if i is None:
                break
            path, body, ok, label = jobs[i]
            start = time.perf_counter()
            try:
                status, _ = post(conn, path, body)
            except (OSError, http.client.HTTPException) as e:
                status = f"{type(e).__name__}"
                conn.close()
                conn = http.client.HTTPConnection(server.host, server.port, timeout=60)
            ms = (time.perf_counter() - start) * 1000
            with lock:
                r = results.setdefault(label, {"ms": [], "failed": 0, "statuses": {}})
                r["ms"].append(ms)
                r["statuses"][status] = r["statuses"].get(status, 0) + 1
                if status not in ok:
                    r["failed"] += 1
        conn.close()

    start = time.perf_counter()
    threads = [threading.Thread(target=client) for _ in range(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results, time.perf_counter() - start


class Prober:
    """GET /healthz every 50 ms while the load runs."""

    def __init__(self, server):
        self.server, self.ms, self.failed = server, [], 0
        self.stopping = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        while not self.stopping.is_set():
            start = time.perf_counter()
            try:
                conn = http.client.HTTPConnection(self.server.host, self.server.port, timeout=10)
                conn.request("GET", "/healthz")
                r = conn.getresponse()
                ok = r.status == 200 and r.read() == b"ok\n"
                conn.close()
            except (OSError, http.client.HTTPException):
                ok = False
            self.ms.append((time.perf_counter() - start) * 1000)
            self.failed += 0 if ok else 1
            self.stopping.wait(0.05)

    def stop(self):
        self.stopping.set()
        self.thread.join()


def hostile(server, kind, body):
    """One hostile request of `kind`: its status (or what became of the connection)."""
    host, port = server.host, server.port
    try:
        if kind in ("symbolic", "over budget"):
            conn = http.client.HTTPConnection(host, port, timeout=120)
            status, _ = post(conn, "/api/solve", body)
            conn.close()
            return status
        s = socket.create_connection((host, port), timeout=60)
        if kind == "endless head":
            s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n")
            for _ in range(30):
                time.sleep(1)
                s.sendall(b"X-Slow: 1\r\n")
        elif kind == "100 KiB head":
            s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Big: " + b"a" * (100 << 10)
                      + b"\r\n\r\n")
        elif kind == "trickled body":
            s.sendall(b"POST /api/check HTTP/1.1\r\nHost: x\r\nContent-Length: 1000\r\n\r\n")
            for _ in range(40):
                time.sleep(1)
                s.sendall(b"#")
        elif kind == "bad percent-encoding":
            form = b"answers=natural_frequencies+%3D+%5B%22%zz"
            s.sendall(b"POST /problems/three-sledges HTTP/1.1\r\nHost: x\r\n"
                      b"Content-Type: application/x-www-form-urlencoded\r\n"
                      b"Content-Length: %d\r\n\r\n" % len(form) + form)
        data = s.recv(200)
        s.close()
        m = re.match(rb"HTTP/1.1 (\d+)", data)
        return int(m.group(1)) if m else "closed"
    except (OSError, http.client.HTTPException) as e:
        return "closed" if isinstance(e, (ConnectionError, BrokenPipeError)) else type(e).__name__


def hostile_phase(server, checks):
    """64 hostile requests at once while 4 clients check; the checks' latencies and the
    hostile requests' statuses by kind."""
    symbolic, heavy = tridiagonal(400).encode(), heavy_problem().encode()
    kinds = (["symbolic"] * 24 + ["over budget"] * 8 + ["endless head"] * 8
             + ["100 KiB head"] * 8 + ["trickled body"] * 8 + ["bad percent-encoding"] * 8)
    outcomes, lock = {}, threading.Lock()

    def attack(kind):
        status = hostile(server, kind, symbolic if kind == "symbolic" else heavy)
        with lock:
            by = outcomes.setdefault(kind, {})
            by[status] = by.get(status, 0) + 1

    attackers = [threading.Thread(target=attack, args=(k,)) for k in kinds]
    start = time.perf_counter()
    for t in attackers:
        t.start()
    ms, failed, statuses = [], 0, {}

    def checker():
        nonlocal failed
        conn = http.client.HTTPConnection(server.host, server.port, timeout=60)
        i = 0
        while any(t.is_alive() for t in attackers):
            t0 = time.perf_counter()
            try:
                status, _ = post(conn, "/api/check", checks[i % len(checks)])
            except (OSError, http.client.HTTPException) as e:
                status = type(e).__name__
                conn.close()
                conn = http.client.HTTPConnection(server.host, server.port, timeout=60)
            with lock:
                ms.append((time.perf_counter() - t0) * 1000)
                statuses[status] = statuses.get(status, 0) + 1
                failed += status != 200
            i += 1
            time.sleep(0.02)
        conn.close()

    checkers = [threading.Thread(target=checker) for _ in range(4)]
    for t in checkers:
        t.start()
    for t in attackers + checkers:
        t.join()
    return {"ms": ms, "failed": failed, "statuses": statuses}, outcomes, time.perf_counter() - start


def pct(values, p):
    if not values:
        return float("nan")
    values = sorted(values)
    k = min(len(values) - 1, max(0, round(p / 100 * (len(values) - 1))))
    return values[k]


def machine():
    model = platform.processor() or "?"
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        m = re.search(r"Model name:\s*(.+)", out)
        if m:
            model = m.group(1).strip()
    except OSError:
        pass
    return f"{os.cpu_count()} cores ({model}), {platform.system()} {platform.release()}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--binary", default=str(ROOT / "target/release/mdof"))
    ap.add_argument("--problems", default=str(ROOT / "problems"))
    ap.add_argument("--requests", type=int, default=600,
                    help="checks per concurrency level (default 600)")
    ap.add_argument("--mixed", type=int, default=300, help="requests of the mixed phase")
    ap.add_argument("--workers", type=int, default=0, help="--workers of the server")
    ap.add_argument("--no-hostile", action="store_true", help="leave out the hostile phase")
    a = ap.parse_args()
    problems = pathlib.Path(a.problems)
    names, checks, solves = library(problems)
    server = Server(a.binary, problems, a.workers)
    prober = Prober(server)
    rows = []
    try:
        cold = [("/api/check", f'problem = "{n}"\n'.encode(), {200}, "cold") for n in names]
        res, secs = run_clients(server, 1, cold)
        rows.append(("first check of each problem (cold)", 1, res["cold"], secs))
        for clients in (1, 8, 32):
            jobs = [("/api/check", checks[i % len(checks)], {200}, "check")
                    for i in range(a.requests)]
            res, secs = run_clients(server, clients, jobs)
            rows.append((f"/api/check", clients, res["check"], secs))
        heavy = heavy_problem().encode()
        jobs = []
        for i in range(a.mixed):
            if i % 20 == 10:
                # over the work budget: answered with the exact part cut (200), or 422/503
                jobs.append(("/api/solve", heavy, {200, 422, 503}, "over budget"))
            elif i % 5 == 1:
                jobs.append(("/api/solve", solves[i % len(solves)], {200}, "solve"))
            else:
                jobs.append(("/api/check", checks[i % len(checks)], {200}, "check"))
        res, secs = run_clients(server, 32, jobs)
        for label in ("check", "solve", "over budget"):
            if label in res:
                rows.append((f"mixed: {label}", 32, res[label], secs))
        if not a.no_hostile:
            hostile_checks, outcomes, hostile_secs = hostile_phase(server, checks)
            rows.append(("hostile: check", 4, hostile_checks, hostile_secs))
        idle = server.rss_mib()
    finally:
        prober.stop()
        peak = server.peak_rss_mib()
        code = server.stop()

    print(f"Machine: {machine()}; server `--workers {a.workers or 'default'}`.\n")
    print("| requests | clients | n | requests/s | p50 ms | p99 ms | failed | statuses |")
    print("|---|---:|---:|---:|---:|---:|---:|---|")
    for label, clients, r, secs in rows:
        n = len(r["ms"])
        statuses = ", ".join(f"{k}: {v}" for k, v in sorted(r["statuses"].items(), key=str))
        rate = n / secs if not label.startswith(("mixed", "hostile")) else float("nan")
        rate_s = f"{rate:.0f}" if rate == rate else "—"
        print(f"| {label} | {clients} | {n} | {rate_s} | {pct(r['ms'], 50):.1f} | "
              f"{pct(r['ms'], 99):.1f} | {r['failed']} | {statuses} |")
    mixed = [r for r in rows if r[0].startswith("mixed")]
    if mixed:
        total = sum(len(r[2]["ms"]) for r in mixed)
        print(f"\nMixed phase: {total} requests in {mixed[0][3]:.1f} s "
              f"({total / mixed[0][3]:.0f} requests/s).")
    print(f"\n/healthz during the load: {len(prober.ms)} probes, p50 {pct(prober.ms, 50):.1f} ms, "
          f"p99 {pct(prober.ms, 99):.1f} ms, max {max(prober.ms):.1f} ms, "
          f"{prober.failed} failed.")
    if not a.no_hostile:
        print(f"\nHostile phase: {hostile_secs:.1f} s; the 64 hostile requests were answered:")
        for kind, by in outcomes.items():
            shown = ", ".join(f"{k}: {v}" for k, v in sorted(by.items(), key=str))
            print(f"- {kind}: {shown}")
    print(f"\nResident memory of the idle server after the load (VmRSS): {idle:.0f} MiB.")
    print(f"Peak memory of the server (VmHWM): {peak:.0f} MiB. "
          f"Log lines: {server.lines}. Exit status after SIGTERM: {code}.")
    failed = sum(r[2]["failed"] for r in rows) + prober.failed
    sys.exit(1 if failed or code != 0 else 0)


if __name__ == "__main__":
    main()
