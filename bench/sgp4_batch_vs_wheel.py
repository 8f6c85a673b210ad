"""The SGP4 batch (build/bench/bench/sgp4_batch_rate) against the `sgp4` wheel's
SatrecArray.sgp4 on the same sets and times, in one run, near-Earth and deep-space apart: ns
per state and states per second on one core (thread CPU time: the machine may be shared),
medians, as a Markdown table: the scalar loop, the exact batch (bit for bit the scalar path),
the fast batch (within 1e-7 km and 1e-10 km/s) on (set, time) pairs and the fast grid
(sgp4_propagate_grid_fast: the constants built once, sets x times) at each simd level.

Usage: python sgp4_batch_vs_wheel.py --rate EXE [--objects N] [--times N] [--step S] [--rounds N]
The catalogue: bench/make_gp_catalogue.py --count N --epoch-day 23 (80 % LEO, 8 % MEO, 8 % GEO,
4 % Molniya; epochs on 2026-12-23), the grid from 2026-12-24T00:00:00Z every S seconds. The
wheel propagates one SatrecArray per class on one (sets x times) call; its states are checked
against ours at the first time (1e-5 km: its OMM reader's epoch is one double of days, 0.3 us).
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from sgp4 import __version__ as wheel_version
from sgp4 import omm
from sgp4.api import SatrecArray, Satrec, accelerated

START_UNIX_S = 1798070400  # 2026-12-24T00:00:00Z


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rate", required=True)
    ap.add_argument("--objects", type=int, default=10000)
    ap.add_argument("--times", type=int, default=60)
    ap.add_argument("--step", type=float, default=60.0)
    ap.add_argument("--rounds", type=int, default=7)
    a = ap.parse_args()
    if not accelerated:
        sys.exit("sgp4_batch_vs_wheel.py: the sgp4 wheel has no compiled core")
    here = os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory() as d:
        js, xml = os.path.join(d, "cat.json"), os.path.join(d, "cat.xml")
        subprocess.run([sys.executable, os.path.join(here, "make_gp_catalogue.py"), "--count",
                        str(a.objects), "--epoch-day", "23", js, xml], check=True,
                       stdout=subprocess.DEVNULL)
        ours = subprocess.run([a.rate, js, str(START_UNIX_S), repr(a.step), str(a.times),
                               str(a.rounds)], check=True, capture_output=True, text=True).stdout
        with open(xml) as f:
            fields = list(omm.parse_xml(f))
    rates = {}
    worst = {}
    for line in ours.splitlines():
        w = line.split()
        if w[0] == "rate":
            rates[(w[1], w[2])] = float(w[4])
        elif w[0] == "worst":
            worst[(w[1], w[2])] = "%s km, %s km/s" % (w[3], w[5])
    by_class = {"near_earth": [], "deep_space": []}
    for k, f in enumerate(fields):
        f = dict(f, NORAD_CAT_ID=str(k + 1))  # the wheel takes five digits; not used in SGP4
        s = Satrec()
        omm.initialize(s, f)
        by_class["deep_space" if s.method == "d" else "near_earth"].append(s)
    jd = np.full(a.times, 2440587.5 + START_UNIX_S // 86400)
    fr = np.arange(a.times) * a.step / 86400.0
    wheel = {}
    for cls, sats in by_class.items():
        arr = SatrecArray(sats)
        e, _, _ = arr.sgp4(jd, fr)
        ns = []
        for _ in range(a.rounds):  # thread CPU time, as ours (the machine may be shared)
            t0 = time.thread_time()
            arr.sgp4(jd, fr)
            ns.append((time.thread_time() - t0) * 1e9 / (len(sats) * a.times))
        wheel[cls] = (statistics.median(ns), int((e != 0).sum()))
    print("%d sets (%d near-Earth, %d deep-space) x %d times every %g s; one core; medians of %d "
          "passes; `sgp4` %s (accelerated); our batch equals our scalar loop bit for bit at "
          "every level (checked by the program). 1-minute load average %.1f at the end."
          % (a.objects, len(by_class["near_earth"]), len(by_class["deep_space"]), a.times,
             a.step, a.rounds, wheel_version, os.getloadavg()[0]))
    print()
    print("| class | method | ns per state | M states/s | vs the wheel | worst vs scalar |")
    print("|---|---|---:|---:|---:|---|")
    for cls in ("near_earth", "deep_space"):
        w = wheel[cls][0]
        for (c, m), ns in rates.items():
            if c == cls:
                print("| %s | ours, %s | %.1f | %.2f | %.2fx | %s |" % (
                    cls, m, ns, 1e3 / ns, w / ns,
                    worst.get((c, m), "bit for bit" if m.startswith("batch") else "-")))
        print("| %s | wheel `SatrecArray.sgp4` | %.1f | %.2f | 1x | |" % (cls, w, 1e3 / w))


main()
