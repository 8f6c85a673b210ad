"""dipole-track --gp FILE --all --states-only --format npy on a made-up catalogue against the
`sgp4` wheel's SatrecArray on the same sets and times, in one run: first the states must agree
(positions within 1e-5 km: the wheel's epoch rounding, below), then the wall time of
the whole dipole-track process (read, SGP4 at every time of every set twice: the check before
any output, then the rows; the .npy written) and ns per state, against the wheel's
SatrecArray.sgp4(jd, fr) on one (sets x times) call (propagation only; its OMM parsing and
initialisation timed apart), as a Markdown table. Rounds interleaved, medians.

Usage: python gp_all_vs_wheel.py --track EXE [--objects N] [--runs N] [--step S]
The catalogue: N sets (60 % LEO, 20 % MEO, 10 % Molniya, 10 % GEO) from a fixed seed, epochs on
2026-07-19, catalogue numbers 100000 on (the wheel takes at most 339999), as CelesTrak's CSV;
the grid one day from 2026-07-20T00:00:00Z every S seconds (60).
"""
import argparse
import io
import os
import random
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from sgp4 import __version__ as wheel_version
from sgp4 import omm
from sgp4.api import SatrecArray, Satrec, accelerated

# The wheel's OMM reader keeps the epoch as one double of days since 1949-12-31 (an ulp is
# 3.6e-12 day, 0.3 us): up to 8 km/s x 0.3 us = 2.5e-6 km on its side alone, so 1e-5 km (and
# 1e-8 km/s) rather than the 1e-6 km of two implementations given the same time since epoch.
POSITION_TOL_KM = 1e-5
VELOCITY_TOL_KM_S = 1e-8
COLUMNS = ["OBJECT_NAME", "OBJECT_ID", "EPOCH", "MEAN_MOTION", "ECCENTRICITY", "INCLINATION",
           "RA_OF_ASC_NODE", "ARG_OF_PERICENTER", "MEAN_ANOMALY", "EPHEMERIS_TYPE",
           "CLASSIFICATION_TYPE", "NORAD_CAT_ID", "ELEMENT_SET_NO", "REV_AT_EPOCH", "BSTAR",
           "MEAN_MOTION_DOT", "MEAN_MOTION_DDOT"]


def catalogue(n):
    rng = random.Random(2026)
    rows = []
    for k in range(n):
        u = k % 10
        if u < 6:  # LEO
            mm, e, inc, bstar = rng.uniform(14.0, 15.8), rng.uniform(0, 0.01), rng.uniform(0, 100), 1e-5
        elif u < 8:  # MEO (navigation)
            mm, e, inc, bstar = rng.uniform(1.9, 2.1), rng.uniform(0, 0.02), rng.uniform(50, 65), 0.0
        elif u < 9:  # Molniya
            mm, e, inc, bstar = rng.uniform(2.0, 2.01), rng.uniform(0.65, 0.74), 63.4, 1e-4
        else:  # GEO
            mm, e, inc, bstar = rng.uniform(1.0, 1.003), rng.uniform(0, 0.001), rng.uniform(0, 5), 0.0
        seconds = rng.uniform(0, 86399)
        epoch = "2026-07-19T%02d:%02d:%09.6f" % (seconds // 3600, seconds % 3600 // 60, seconds % 60)
        rows.append(dict(
            OBJECT_NAME="BENCH %d" % k, OBJECT_ID="2026-%03d%s" % (k // 26 + 1, chr(65 + k % 26)),
            EPOCH=epoch, MEAN_MOTION="%.8f" % mm, ECCENTRICITY="%.7f" % e,
            INCLINATION="%.4f" % inc, RA_OF_ASC_NODE="%.4f" % rng.uniform(0, 360),
            ARG_OF_PERICENTER="%.4f" % rng.uniform(0, 360),
            MEAN_ANOMALY="%.4f" % rng.uniform(0, 360), EPHEMERIS_TYPE="0",
            CLASSIFICATION_TYPE="U", NORAD_CAT_ID=str(100000 + k), ELEMENT_SET_NO="999",
            REV_AT_EPOCH="1", BSTAR="%.5g" % bstar, MEAN_MOTION_DOT="0", MEAN_MOTION_DDOT="0"))
    return ",".join(COLUMNS) + "\n" + "".join(",".join(r[c] for c in COLUMNS) + "\n" for r in rows)


def wheel_setup(text):
    sats = []
    for fields in omm.parse_csv(io.StringIO(text)):
        s = Satrec()
        omm.initialize(s, fields)
        sats.append(s)
    return SatrecArray(sats)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--track", required=True)
    ap.add_argument("--objects", type=int, default=1000)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--step", type=int, default=60)
    a = ap.parse_args()
    if not accelerated:
        sys.exit("gp_all_vs_wheel.py: the sgp4 wheel has no compiled core (sgp4.api.accelerated)")
    text = catalogue(a.objects)
    times = 86400 // a.step + 1
    states = a.objects * times
    # The grid as the wheel takes it: whole UTC days (JD of 0 h) and their fractions.
    jd = np.full(times, 2440587.5 + 20654.0)  # 2026-07-20 is day 20654 of Unix time
    fr = np.arange(times) * a.step / 86400.0
    with tempfile.TemporaryDirectory() as d:
        cat, out = os.path.join(d, "cat.csv"), os.path.join(d, "all.npy")
        with open(cat, "w") as f:
            f.write(text)
        cmd = [a.track, "--gp", cat, "--all", "--states-only", "--format", "npy", "--start",
               "2026-07-20T00:00:00Z", "--stop", "2026-07-21T00:00:00Z", "--step", str(a.step),
               "--output", out]
        # Agreement first.
        subprocess.run(cmd, check=True)
        ours = np.load(out)
        arr = wheel_setup(text)
        e, r, v = arr.sgp4(jd, fr)
        if e.any():
            sys.exit("gp_all_vs_wheel.py: the wheel fails on %d states" % int((e != 0).sum()))
        assert ours.shape == (states,) and ours.dtype["norad_cat_id"] == np.int64
        xyz = np.stack([ours[c] for c in ("x_teme_km", "y_teme_km", "z_teme_km")], 1)
        vel = np.stack([ours[c] for c in ("vx_teme_km_s", "vy_teme_km_s", "vz_teme_km_s")], 1)
        dr = float(np.max(np.abs(xyz - r.reshape(-1, 3))))
        dv = float(np.max(np.abs(vel - v.reshape(-1, 3))))
        if dr > POSITION_TOL_KM or dv > VELOCITY_TOL_KM_S:
            sys.exit("gp_all_vs_wheel.py: states differ by %.3g km, %.3g km/s" % (dr, dv))
        rounds = {k: [] for k in ("ours", "ours1", "wheel", "wheel_setup")}
        cpu = {k: [] for k in rounds}

        def children_cpu():
            u = resource.getrusage(resource.RUSAGE_CHILDREN)
            return u.ru_utime + u.ru_stime

        def timed(name, f):
            w0, c0, p0 = time.perf_counter(), children_cpu(), time.process_time()
            f()
            rounds[name].append(time.perf_counter() - w0)
            cpu[name].append(children_cpu() - c0 + time.process_time() - p0)

        for _ in range(a.runs):
            timed("ours", lambda: subprocess.run(cmd, check=True))
            timed("ours1", lambda: subprocess.run(cmd + ["--threads", "1"], check=True))
            box = []
            timed("wheel_setup", lambda: box.append(wheel_setup(text)))
            timed("wheel", lambda: box[0].sgp4(jd, fr))
    med = {k: statistics.median(x) for k, x in rounds.items()}
    med_cpu = {k: statistics.median(x) for k, x in cpu.items()}
    load = os.getloadavg()[0]
    print("%d sets x %d times = %d states; our states agree with the wheel's within %.2g km, "
          "%.2g km/s. Medians of %d interleaved rounds; `sgp4` %s (accelerated); 1-minute load "
          "average %.1f at the end." % (a.objects, times, states, dr, dv, a.runs, wheel_version,
                                        load))
    print()
    print("| what | wall | wall ns per state | CPU | CPU ns per state |")
    print("|---|---:|---:|---:|---:|")
    rows = [("`dipole-track --gp FILE --all --states-only --format npy` (whole process, default "
             "threads)", "ours"), ("the same, `--threads 1`", "ours1"),
            ("the wheel: `SatrecArray.sgp4(jd, fr)`, propagation only (one thread)", "wheel"),
            ("the wheel: its OMM CSV read and `Satrec` initialisation", "wheel_setup")]
    for what, k in rows:
        print("| %s | %.3f s | %.0f | %.3f s | %.0f |" % (what, med[k], med[k] / states * 1e9,
                                                         med_cpu[k], med_cpu[k] / states * 1e9))


main()
