#!/usr/bin/env python3
"""A course under load (standard library only): 200 students x 5 attempts from 32 clients.

In a scratch folder: a course of two sheets (three-sledges, two-masses-three-springs, no
limit on attempts), a roster of 200 students, `mdof serve links` for their tokens, then
`mdof serve --course --roster --data --playground` on an ephemeral port. Each of 32 client
threads takes students in turn and posts their 5 attempts to POST /api/check with
`Authorization: Bearer TOKEN` (keep-alive, one connection per client); halfway through the
server is restarted (SIGTERM, which finishes the requests in progress, then started again on
the same data) and the clients retry what the restart refused. Meanwhile 4 more clients post
playground solves (POST /api/solve) of the heavy library problems, so the checks share the
machine with solves (these wait in a lane of their own and never hold every worker).

At the end `mdof serve export` must have exactly the attempts answered 200 (each stored once,
none lost across the restart), and the check latencies (p50, p99) are printed, with the
machine. Exit status 1 when a figure misses its aim (p99 of a check under 100 ms, rows equal
to attempts answered).

    cargo build --release && python3 scripts/load_course.py [--binary target/release/mdof]
"""

import argparse
import http.client
import os
import pathlib
import platform
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
STUDENTS = 200
ATTEMPTS = 5
CLIENTS = 32
SOLVERS = 4


def answers(i, k):
    """Student i's k-th attempt: right or wrong in turn, so that the marks differ."""
    if (i + k) % 2 == 0:
        return ('problem = "three-sledges"\n[answers]\n'
                'mass_matrix = [["M", 0, 0], [0, "M", 0], [0, 0, "%d*M"]]\n'
                'natural_frequencies = ["0", "sqrt(k/(2*M))", "sqrt(5*k/(2*M))"]\n' % (1 + k % 3)).encode()
    return ('problem = "two-masses-three-springs"\n[answers]\n'
            'mass_matrix = [["m", 0], [0, "%d*m"]]\n' % (1 + k % 2)).encode()


class ServerProcess:
    def __init__(self, binary, folder):
        self.binary, self.folder = binary, folder
        self.proc = None
        self.port = None

    def start(self):
        self.proc = subprocess.Popen(
            [self.binary, "serve", "--addr", "127.0.0.1:0", "--course", "course.toml",
             "--roster", "roster.csv", "--data", "data", "--playground",
             "--now", "2030-01-03T00:00:00Z"],
            cwd=self.folder, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE, text=True)
        for line in self.proc.stderr:
            if "listening on http://" in line:
                self.port = int(line.split("listening on http://")[1].split()[0].rsplit(":", 1)[1])
                break
        threading.Thread(target=lambda: [None for _ in self.proc.stderr], daemon=True).start()

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        self.proc.wait(timeout=120)


def post(conn_box, server, path, body, token=None):
    """POST on the client's keep-alive connection (reopened when needed): status, seconds."""
    headers = {"Content-Type": "application/toml"}
    if token:
        headers["Authorization"] = "Bearer " + token
    started = time.perf_counter()
    try:
        if conn_box[0] is None or conn_box[1] != server.port:
            conn_box[0] = http.client.HTTPConnection("127.0.0.1", server.port, timeout=120)
            conn_box[1] = server.port
        conn_box[0].request("POST", path, body=body, headers=headers)
        r = conn_box[0].getresponse()
        r.read()
        status = r.status
        if r.getheader("connection", "").lower() == "close":
            conn_box[0].close()
            conn_box[0] = None
    except (OSError, http.client.HTTPException):
        if conn_box[0] is not None:
            conn_box[0].close()
        conn_box[0] = None
        status = None
    return status, time.perf_counter() - started


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", default=str(ROOT / "target/release/mdof"))
    args = ap.parse_args()
    args.binary = str(pathlib.Path(args.binary).resolve())
    folder = pathlib.Path(tempfile.mkdtemp(prefix="mdof-load-course-"))
    problems = ROOT / "problems"
    (folder / "course.toml").write_text(
        'title = "Load"\n[[sheets]]\ntitle = "Sheet 1"\n'
        f'problems = ["{problems}/three-sledges.toml", "{problems}/two-masses-three-springs.toml"]\n')
    (folder / "roster.csv").write_text(
        "id,name\n" + "".join(f"s{i:03},Student {i}\n" for i in range(STUDENTS)))
    out = subprocess.run([args.binary, "serve", "links", "--course", "course.toml", "--roster",
                          "roster.csv", "--base-url", "http://localhost", "--data", "data"],
                         cwd=folder, check=True, capture_output=True, text=True).stdout
    tokens = [line.split("\t")[1].rsplit("/", 1)[1] for line in out.splitlines()]
    assert len(tokens) == STUDENTS

    server = ServerProcess(args.binary, folder)
    server.start()
    jobs = [(i, k) for i in range(STUDENTS) for k in range(ATTEMPTS)]
    lock = threading.Lock()
    latencies, answered, refused = [], [0], [0]
    done = threading.Event()
    pause = threading.Event()
    pause.set()

    def client():
        box = [None, None]
        while True:
            with lock:
                if not jobs:
                    return
                i, k = jobs.pop()
            while True:
                pause.wait()
                status, secs = post(box, server, "/api/check", answers(i, k), tokens[i])
                if status == 200:
                    with lock:
                        answered[0] += 1
                        latencies.append(secs)
                    break
                with lock:
                    refused[0] += 1
                time.sleep(0.05)  # refused by the restart, or busy: again

    solve_times = []
    solve_statuses = {}

    def solver():
        box = [None, None]
        heavy = [(problems / n).read_bytes() for n in
                 ("clamped-rotor-three-discs.toml", "car-bounce-pitch-forced.toml", "half-car.toml")]
        n = 0
        while not done.is_set():
            pause.wait()
            status, secs = post(box, server, "/api/solve", heavy[n % len(heavy)], tokens[n % STUDENTS])
            n += 1
            solve_statuses[status] = solve_statuses.get(status, 0) + 1
            if status == 200:
                solve_times.append(secs)
            else:
                time.sleep(0.05)

    threads = [threading.Thread(target=client) for _ in range(CLIENTS)]
    solvers = [threading.Thread(target=solver, daemon=True) for _ in range(SOLVERS)]
    started = time.perf_counter()
    for t in threads + solvers:
        t.start()
    # the restart, halfway
    while True:
        with lock:
            if answered[0] >= STUDENTS * ATTEMPTS // 2:
                break
        time.sleep(0.01)
    pause.clear()
    time.sleep(0.2)
    server.stop()
    server.start()
    pause.set()
    for t in threads:
        t.join()
    elapsed = time.perf_counter() - started
    done.set()
    server.stop()
    subprocess.run([args.binary, "serve", "export", "--data", "data", "--course", "course.toml",
                    "--gradebook", "marks.csv"], cwd=folder, check=True, capture_output=True)
    # rows of the database: every attempt of every student, counted from the export's
    # source (the admin's count is the same query)
    import sqlite3
    rows = sqlite3.connect(folder / "data" / "course.sqlite3").execute(
        "SELECT count(*) FROM attempts").fetchone()[0]
    lat = sorted(latencies)
    p50 = statistics.median(lat) * 1000
    p99 = lat[int(len(lat) * 0.99) - 1] * 1000
    cpu = platform.processor() or platform.machine()
    try:
        model = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
        cpu = model
    except (OSError, StopIteration):
        pass
    print(f"Machine: {cpu}, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}")
    print(f"| students | attempts | clients | answered | rows | retried | elapsed s | check p50 ms | check p99 ms | solves during |")
    print(f"|---|---|---|---|---|---|---|---|---|---|")
    print(f"| {STUDENTS} | {ATTEMPTS} | {CLIENTS} | {answered[0]} | {rows} | {refused[0]} | {elapsed:.1f} | {p50:.1f} | {p99:.1f} | {len(solve_times)} |")
    print(f"Solves during the checks: {solve_statuses}"
          + (f", p50 {statistics.median(solve_times) * 1000:.0f} ms" if solve_times else ""))
    ok = rows == answered[0] == STUDENTS * ATTEMPTS and p99 < 100
    shutil.rmtree(folder, ignore_errors=True)
    if not ok:
        print("FAILED: rows must equal the attempts answered (1000) and a check's p99 be under 100 ms")
        sys.exit(1)


if __name__ == "__main__":
    main()
