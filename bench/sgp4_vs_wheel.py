"""Our SGP4 against the `sgp4` wheel's compiled core (sgp4.api.Satrec, which wraps Vallado's
C++), in one run: first the states must agree (positions within 1e-6 km, the issue's bound for
two implementations of the same algorithm), then ns per state of Satrec.sgp4_array over the
benchmark's times against our Google Benchmark figures, as a Markdown table.

Usage: python sgp4_vs_wheel.py --states FILE --ours JSON [--repetitions N]
  --states FILE  output of build/bench/bench/sgp4_states (the sets and our states)
  --ours JSON    Google Benchmark JSON of dipole_bench --benchmark_filter=sgp4/...
Only the TLE -> TEME state propagation is timed (initialisation is outside the loop on both
sides). The wheel is called on one array of times: its per-call overhead (numpy, output
arrays) is shared by all the states of the call.
"""
import argparse
import json
import statistics
import sys
import time

import numpy as np
from sgp4 import __version__ as wheel_version
from sgp4.api import Satrec, accelerated

POSITION_TOL_KM = 1e-6  # the bound between two SGP4 implementations [km]
STATES_PER_CALL = 256 * 40  # the benchmark's 256 times, 40 times over: ~10k states per call


def read_states(path):
    sets, states = {}, {}
    with open(path) as f:
        for line in f:
            kind, name, rest = line.rstrip("\n").split(" ", 2)
            if kind == "tle":
                l1, l2 = rest.split(" | ")
                sets[name] = (l1, l2)
            elif kind == "state":
                states.setdefault(name, []).append([float(x) for x in rest.split()])
    return sets, {k: np.array(v) for k, v in states.items()}


def ours_ns(path):
    with open(path) as f:
        data = json.load(f)
    out = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"]).removeprefix("sgp4/")
        if "items_per_second" in b and (b.get("aggregate_name") == "median" or name not in out):
            out[name] = 1e9 / b["items_per_second"]
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--states", required=True)
    ap.add_argument("--ours", required=True)
    ap.add_argument("--repetitions", type=int, default=9)
    args = ap.parse_args()
    if not accelerated:
        sys.exit("sgp4_vs_wheel: sgp4.api.accelerated is False: the wheel's C++ core is missing, "
                 "the comparison would time pure Python")
    sets, states = read_states(args.states)
    ours = ours_ns(args.ours)
    rows = []
    for name, (l1, l2) in sets.items():
        sat = Satrec.twoline2rv(l1, l2)  # WGS-72, 'improved' mode: our defaults
        ref = states[name]
        minutes = ref[:, 0]
        # Agreement, at exactly our minutes since epoch, then through sgp4_array's (jd, fr).
        worst = 0.0
        for row in ref:
            e, r, v = sat.sgp4_tsince(row[0])
            if e != 0:
                sys.exit(f"sgp4_vs_wheel: the wheel fails on {name} at {row[0]} min (code {e})")
            worst = max(worst, float(np.max(np.abs(np.array(r) - row[1:4]))))
        jd = np.full(minutes.size, sat.jdsatepoch)
        fr = sat.jdsatepochF + minutes / 1440.0
        e, r, v = sat.sgp4_array(jd, fr)
        worst_array = float(np.max(np.abs(r - ref[:, 1:4])))
        if worst > POSITION_TOL_KM or worst_array > POSITION_TOL_KM or np.any(e):
            sys.exit(f"sgp4_vs_wheel: {name}: positions differ by {worst:.3g} km (sgp4_tsince) "
                     f"and {worst_array:.3g} km (sgp4_array), bound {POSITION_TOL_KM} km")
        # Timing: the benchmark's times, repeated; median over repetitions of CPU time per state.
        reps = STATES_PER_CALL // minutes.size
        jd_t = np.tile(jd, reps)
        fr_t = np.tile(fr, reps)
        sat.sgp4_array(jd_t, fr_t)  # warm-up
        per_state = []
        for _ in range(args.repetitions):
            t0 = time.process_time_ns()
            sat.sgp4_array(jd_t, fr_t)
            per_state.append((time.process_time_ns() - t0) / jd_t.size)
        wheel = statistics.median(per_state)
        if name not in ours:
            sys.exit(f"sgp4_vs_wheel: no benchmark sgp4/{name} in {args.ours}")
        rows.append((name, ours[name], wheel, max(worst, worst_array)))
    print(f"### SGP4: ours against the `sgp4` wheel {wheel_version} (compiled core, "
          f"Satrec.sgp4_array), same run")
    print()
    print(f"- Per state: one TEME position and velocity; the benchmark's 256 times over one day "
          f"from the epoch. Ours: Google Benchmark CPU time, median; wheel: CPU time of "
          f"sgp4_array on {STATES_PER_CALL} times, median of {args.repetitions} calls.")
    print(f"- Agreement checked first: |dr| <= {POSITION_TOL_KM} km at all 256 times.")
    print()
    print("| TLE | ours ns/state | wheel ns/state | time ratio ours/wheel | speed-up | max abs dr [km] |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, o, w, d in rows:
        print(f"| `{name}` | {o:.4g} | {w:.4g} | {o / w:.3f} | {w / o:.2f}x | {d:.2g} |")


if __name__ == "__main__":
    main()
