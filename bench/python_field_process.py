"""dipole.field on 1e6 geodetic points, each at its own time, against dipole-field --geodetic
as a process on the same points, the binding's own cost per point, and two Python threads
against one: the targets of issue 28, measured in one run.

Usage: python bench/python_field_process.py [--points N] [--repeat R] [--dipole-field PATH]
in a venv with the package, e.g. after scripts/test-python:
  build/python-venv/bin/python bench/python_field_process.py
Not a test: numbers depend on the machine and its load (the medians of R interleaved runs;
on a shared machine the thread ratio is bounded by the cores that are free).

- dipole.field("igrf", years, alt_km, colat_deg, lon_deg, geodetic=True): 1e6 random points,
  each with its own decimal year (1900 to 2030), wall time of the call.
- dipole-field --geodetic as a process: the same points as CSV text (shortest round-trip
  digits) in a file on its standard input, its output to /dev/null; wall time of the process
  (start, parsing, the batch, formatting). Target: dipole.field >= 3x faster per point.
- the binding's own cost: dipole.field's time less the batch's own time on the same arrays
  (dipole._core.kernel_seconds: field_NED_by_year, the evaluator's field_NED_years on the
  points a window at a time in the order of their years, timed inside C++: the code
  dipole.field runs), per point. Target: < 30 ns.
- threads: two Python threads each calling dipole.field on its own 1e6 points against one
  thread doing one call: throughput ratio 2 t1 / t2. Target: >= 1.7 (the GIL is released).
"""
import argparse
import os
import pathlib
import resource
import statistics
import subprocess
import tempfile
import threading
import time

import numpy as np

import dipole


def points(n, seed):
    rng = np.random.default_rng(seed)
    years = rng.uniform(1900.0, 2030.0, n)
    alt = rng.uniform(-1.0, 2000.0, n)
    colat = np.degrees(np.arccos(rng.uniform(-1.0, 1.0, n)))
    lon = rng.uniform(-180.0, 180.0, n)
    return years, alt, colat, lon


def timed(fn):
    """(wall, this thread's CPU) seconds of fn()."""
    t, c = time.perf_counter(), time.thread_time()
    fn()
    return time.perf_counter() - t, time.thread_time() - c


def timed_child(fn):
    """(wall, CPU) seconds of fn(), which runs a child process: its CPU time."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    fn()
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    root = pathlib.Path(__file__).resolve().parents[1]
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--dipole-field", default=str(root / "build/release/apps/dipole-field"))
    a = ap.parse_args()
    n = a.points
    p = points(n, 28)
    q = points(n, 29)
    # The process' input: the same doubles as text, written once (not timed).
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
        for row in zip(*(x.tolist() for x in p)):
            f.write(",".join(repr(v) for v in row) + "\n")
        csv_path = f.name
    try:
        # The same numbers first: the app's nT are the package's T times 1e9 (X, Y, Z).
        out = subprocess.run([a.dipole_field, "--geodetic"], stdin=open(csv_path),
                             capture_output=True, text=True, check=True).stdout.splitlines()
        cli = np.array([[float(x) for x in line.split(",")[:3]] for line in out[1:1001]])
        ours = dipole.field("igrf", *p, geodetic=True)
        assert np.array_equal(ours[:1000, :3] * 1e9, cli), "dipole.field differs from the app"

        flat = [np.ascontiguousarray(x) for x in p]
        rounds = {"field": [], "kernel": [], "process": [], "one_thread": [], "two_threads": [],
                  "parallelism": []}
        for _ in range(a.repeat):  # interleaved, so that a change of load hits all alike
            rounds["field"].append(timed(lambda: dipole.field("igrf", *p, geodetic=True)))
            rounds["kernel"].append(dipole._core.kernel_seconds(*flat, True))

            def process():
                with open(csv_path) as stdin, open(os.devnull, "w") as sink:
                    subprocess.run([a.dipole_field, "--geodetic"], stdin=stdin, stdout=sink,
                                   check=True)
            rounds["process"].append(timed_child(process))
            rounds["one_thread"].append(timed(lambda: dipole.field("igrf", *p, geodetic=True)))

            def two():
                ts = [threading.Thread(target=dipole.field, args=("igrf", *x),
                                       kwargs={"geodetic": True}) for x in (p, q)]
                for t in ts:
                    t.start()
                for t in ts:
                    t.join()
            c0 = time.process_time()
            rounds["two_threads"].append(timed(two))
            # The process' CPU time over the wall time of the two threads: 2 where both ran in
            # parallel the whole time (the GIL released), 1 where they took turns.
            rounds["parallelism"].append((time.process_time() - c0,) * 2)
    finally:
        os.unlink(csv_path)
    wall = {k: statistics.median(w for w, _ in v) for k, v in rounds.items()}
    cpu = {k: statistics.median(c for _, c in v) for k, v in rounds.items()}
    ns = lambda s: s / n * 1e9  # noqa: E731
    print(f"dipole {dipole.__version__}, {n} geodetic points each at its own year, "
          f"medians of {a.repeat} interleaved runs, {os.cpu_count()} cores, load average "
          f"{os.getloadavg()[0]:.1f}")
    print("| what | wall ns per point | CPU ns per point |")
    print("|---|---|---|")
    for key, what in (("field", "dipole.field (the call)"),
                      ("kernel", "its batch alone (C++, timed inside the call)"),
                      ("process", "dipole-field --geodetic as a process")):
        print(f"| {what} | {ns(wall[key]):.1f} | {ns(cpu[key]):.1f} |")
    print(f"process / dipole.field per point: {wall['process'] / wall['field']:.2f}x wall, "
          f"{cpu['process'] / cpu['field']:.2f}x CPU (target >= 3)")
    print(f"the binding's own cost (dipole.field less its batch): "
          f"{ns(wall['field'] - wall['kernel']):.1f} ns/point wall, "
          f"{ns(cpu['field'] - cpu['kernel']):.1f} CPU (target < 30)")
    print(f"two threads / one thread throughput: "
          f"{2 * wall['one_thread'] / wall['two_threads']:.2f}x (target >= 1.7; one "
          f"{wall['one_thread']:.3f} s, two {wall['two_threads']:.3f} s wall); process CPU "
          f"over wall during the two threads: {wall['parallelism'] / wall['two_threads']:.2f} "
          "(2: in parallel throughout)")


if __name__ == "__main__":
    main()
