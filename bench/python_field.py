"""dipole.field("igrf", ...) against ppigrf and pyIGRF (both from PyPI) and against the C++
(the batch synthesis and dipole-field), in one run: first the fields must agree (within
0.1 nT), then the time per point of each, the single-point call overhead, and the batch
throughput against the C++ batch.

Usage: python bench/python_field.py [--points N] [--pyigrf-points M] [--dipole-field PATH]
                                    [--bench-igrf PATH]
in a venv with the package (pip install ./python), ppigrf and pyIGRF (0.3.3: 1.0.0's wheel
lacks its coefficient file); e.g. after scripts/test-python:
  build/python-venv/bin/python -m pip install ppigrf pyIGRF==0.3.3
  build/python-venv/bin/python bench/python_field.py
Defaults: 1e5 random points; pyIGRF, pure Python at ~1 ms per point, on the first 2000 of
them. Not a test: numbers depend on the machine (times are the best of a few runs; on a
loaded machine compare the CPU-time ratios).

- ppigrf (IGRF-14, vectorised numpy) takes one date for all points: 2025-01-01, year 2025.0,
  geocentric (igrf_gc), the same points as ours.
- pyIGRF 0.3.3 carries IGRF-13, which equals IGRF-14 up to 2015 (IGRF-14 revised only 2020 on):
  year 2010.0, geodetic inputs (its igrf_value), against dipole.field(..., geodetic=True).
- the C++ batch: dipole_bench_igrf's igrf/field_NED_years_deg/double (the bench preset,
  bench/bench_igrf.cpp), the same code dipole.field runs for one year (degrees and km in,
  geocentric NED out) without Python, on 4096 points like these; the target is dipole.field
  within 1.5x of it per point.
- dipole-field on the same points through a pipe: its time includes parsing and printing the
  text, so it is slower than the batch.
"""
import argparse
import datetime
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import dipole

AGREE_NT = 0.1  # the bound between implementations of the same model [nT]


def best_of(fn, repeat=5, clock=time.perf_counter):
    times = []
    for _ in range(repeat):
        t = clock()
        fn()
        times.append(clock() - t)
    return min(times)


def cpp_batch_ns(bench_igrf):
    """(real, cpu) ns per point of the C++ batch, the median of 5 repetitions, or None."""
    if not pathlib.Path(bench_igrf).is_file():
        return None
    name = "igrf/field_NED_years_deg/double"
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        subprocess.run([bench_igrf, f"--benchmark_filter=^{name}$", "--benchmark_repetitions=5",
                        "--benchmark_min_time=0.2", f"--benchmark_out={out.name}",
                        "--benchmark_out_format=json"], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=True)
        runs = json.load(open(out.name))["benchmarks"]
    med = [r for r in runs if r.get("aggregate_name") == "median" and r["run_name"] == name][0]
    points = 4096  # bench_igrf.cpp's num_points, per iteration
    return med["real_time"] / points, med["cpu_time"] / points


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=100_000)
    ap.add_argument("--pyigrf-points", type=int, default=2000)
    root = pathlib.Path(__file__).resolve().parents[1]
    ap.add_argument("--dipole-field", default=str(root / "build/release/apps/dipole-field"))
    ap.add_argument("--bench-igrf", default=str(root / "build/bench/bench/dipole_bench_igrf"))
    args = ap.parse_args()
    n = args.points
    rng = np.random.default_rng(2025)
    r_km = rng.uniform(6371.2, 6371.2 + 2000.0, n)
    colat = np.degrees(np.arccos(rng.uniform(-1.0, 1.0, n)))  # uniform on the sphere
    lon = rng.uniform(-180.0, 180.0, n)
    rows = []

    # ours against ppigrf, geocentric, 2025.0
    import ppigrf
    ours = dipole.field("igrf", 2025.0, r_km, colat, lon) * 1e9  # [T] -> [nT], as the peers
    t_ours = best_of(lambda: dipole.field("igrf", 2025.0, r_km, colat, lon))
    cpu_ours = best_of(lambda: dipole.field("igrf", 2025.0, r_km, colat, lon),
                       clock=time.process_time)
    date = datetime.datetime(2025, 1, 1)
    br, bth, bph = ppigrf.igrf_gc(r_km, colat, lon, date)
    ref = np.column_stack([-bth.ravel(), bph.ravel(), -br.ravel()])  # X north, Y east, Z down
    diff_pp = np.max(np.abs(ours[:, :3] - ref))
    t_pp = best_of(lambda: ppigrf.igrf_gc(r_km, colat, lon, date), repeat=3)
    cpu_pp = best_of(lambda: ppigrf.igrf_gc(r_km, colat, lon, date), repeat=3,
                     clock=time.process_time)

    # ours against pyIGRF, geodetic, 2010.0, on the first points
    import pyIGRF
    m = min(args.pyigrf_points, n)
    h_km = r_km[:m] - 6371.2
    lat = 90.0 - colat[:m]
    ours_gd = dipole.field("igrf", 2010.0, h_km, colat[:m], lon[:m], geodetic=True) * 1e9
    t = time.perf_counter()
    ref_gd = np.array([pyIGRF.igrf_value(la, lo, h, 2010.0)[3:6]
                       for la, lo, h in zip(lat, lon[:m], h_km)])
    t_py = time.perf_counter() - t
    diff_py = np.max(np.abs(ours_gd[:, :3] - ref_gd))

    # the single-point call, and the C++ batch
    one = (2025.0, 6771.0, 45.0, 10.0)
    reps = 20000
    t = time.perf_counter()
    for _ in range(reps):
        dipole.field("igrf", *one)
    t_single = (time.perf_counter() - t) / reps
    lines = "".join(f"2025,{float(a)!r},{float(b)!r},{float(c)!r}\n"
                    for a, b, c in zip(r_km, colat, lon)).encode()

    def run_cli():
        subprocess.run([args.dipole_field], input=lines, stdout=subprocess.DEVNULL, check=True)

    t_cli = best_of(run_cli, repeat=3)
    cpp = cpp_batch_ns(args.bench_igrf)

    ns = lambda seconds, count: seconds / count * 1e9  # noqa: E731
    print(f"dipole {dipole.__version__}, ppigrf {getattr(ppigrf, '__version__', '?')}, "
          f"pyIGRF 0.3.x, numpy {np.__version__}, Python {sys.version.split()[0]}")
    print(f"agreement: ppigrf max |dB| = {diff_pp:.3g} nT ({n} points, 2025.0, geocentric); "
          f"pyIGRF max |dB| = {diff_py:.3g} nT ({m} points, 2010.0, geodetic); bound {AGREE_NT} nT")
    print()
    print("| implementation | points | ns per point | dipole.field faster by |")
    print("|---|---:|---:|---:|")
    ours_ns = ns(t_ours, n)
    print(f"| dipole.field (this package) | {n} | {ours_ns:.0f} | 1 |")
    print(f"| ppigrf.igrf_gc | {n} | {ns(t_pp, n):.0f} | {ns(t_pp, n) / ours_ns:.0f}x |")
    print(f"| pyIGRF.igrf_value (loop) | {m} | {ns(t_py, m):.0f} | {ns(t_py, m) / ours_ns:.0f}x |")
    print(f"| dipole-field (C++ CLI, text in and out) | {n} | {ns(t_cli, n):.0f} | "
          f"{ns(t_cli, n) / ours_ns:.2f}x |")
    if cpp:
        print(f"| C++ batch (field_NED_years, no Python) | 4096 | {cpp[0]:.0f} | "
              f"{cpp[0] / ours_ns:.2f}x |")
    print()
    pp_cpu_ratio = ns(cpu_pp, n) / ns(cpu_ours, n)
    print(f"CPU time per point: dipole.field {ns(cpu_ours, n):.0f} ns, ppigrf "
          f"{ns(cpu_pp, n):.0f} ns: {pp_cpu_ratio:.0f}x (target 100x)")
    print(f"single-point call dipole.field('igrf', scalars): {t_single * 1e9:.0f} ns per call")
    ok = diff_pp <= AGREE_NT and diff_py <= AGREE_NT
    if cpp:
        real_ratio, cpu_ratio = ours_ns / cpp[0], ns(cpu_ours, n) / cpp[1]
        print(f"batch: dipole.field / C++ batch time per point = {real_ratio:.2f} real, "
              f"{cpu_ratio:.2f} CPU (within 1.5 required)")
        ok = ok and min(real_ratio, cpu_ratio) <= 1.5
    else:
        print(f"batch: no {args.bench_igrf} (cmake --preset bench && cmake --build --preset "
              "bench): no C++ batch figure")
    if not ok:
        sys.exit("python_field: agreement or batch ratio out of bounds")


if __name__ == "__main__":
    main()
