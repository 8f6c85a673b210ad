#!/usr/bin/env python3
"""dipole-track --format npy read back by numpy (the reference reader) against the CSV of the
same run: every float64 field bit for bit (the CSV's numbers are shortest round-trip, so
Python's float() gives back the very doubles), utc as datetime64[us] equal to the CSV's text,
and the same bytes for any thread count and to a pipe.

usage: track_npy_against_csv.py PATH/TO/dipole-track
"""
import io
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

app = sys.argv[1]
failures = []


def run(args):
    r = subprocess.run([app, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if r.returncode != 0:
        sys.exit(f"{app} {' '.join(args)}: status {r.returncode}: {r.stderr.decode()}")
    return r.stdout


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def ephemeris(path):
    """A circular LEO orbit every 0.75 s across the leap second 2016-12-31T23:59:60, so that
    a sample falls inside it, in GCRF (two-body: any smooth states do)."""
    lines = ["utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s"]
    n = math.sqrt(3.986004418e14 / 6.9e6**3)
    for k in range(400):
        t = k * 0.75  # SI seconds from 23:58:00 UTC
        sec = 23 * 3600 + 58 * 60 + t
        if sec < 86400:
            day, hh = "2016-12-31", int(sec // 3600)
            mm, ss = int(sec % 3600 // 60), sec % 60
        elif sec < 86401:  # the leap second
            day, hh, mm, ss = "2016-12-31", 23, 59, 60 + (sec - 86400)
        else:
            day, s2 = "2017-01-01", sec - 86401
            hh, mm, ss = int(s2 // 3600), int(s2 % 3600 // 60), s2 % 60
        u = n * t
        r = (6900 * math.cos(u), 6900 * math.sin(u) * 0.6, 6900 * math.sin(u) * 0.8)
        v = (-6900 * n * math.sin(u), 6900 * n * math.cos(u) * 0.6, 6900 * n * math.cos(u) * 0.8)
        lines.append(f"{day}T{hh:02d}:{mm:02d}:{ss:09.6f}Z," + ",".join(repr(x) for x in r + v))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def datetime64_of(text):
    """The CSV's utc text as numpy datetime64[us]; inside the leap second, the last microsecond
    of the day (what the tool's npy holds there)."""
    if text[17:19] == "60":
        return np.datetime64(text[:10] + "T23:59:59.999999", "us")
    return np.datetime64(text.rstrip("Z"), "us")


cases = [
    [],
    ["--rate"],
    ["--frame", "orbit", "--rate", "--model", "dipole"],
    ["--frame", "ned", "--step", "0.3"],
]
with tempfile.TemporaryDirectory() as tmp:
    eph = os.path.join(tmp, "states.csv")
    ephemeris(eph)
    for extra in cases:
        args = ["--ephemeris", eph, *extra]
        name = " ".join(extra) or "default"
        csv_text = run(args).decode()
        npy_path = os.path.join(tmp, "f.npy")
        run([*args, "--format", "npy", "-o", npy_path, "--threads", "1"])
        with open(npy_path, "rb") as f:
            npy_bytes = f.read()
        a = np.load(io.BytesIO(npy_bytes))
        lines = csv_text.splitlines()
        header = lines[0].split(",")
        cells = [line.split(",") for line in lines[1:]]
        check(a.dtype.names == tuple(header), f"{name}: field names {a.dtype.names} vs {header}")
        check(a.dtype["utc"] == np.dtype("<M8[us]"), f"{name}: utc is {a.dtype['utc']}")
        check(all(a.dtype[n] == np.dtype("<f8") for n in header[1:]), f"{name}: not all <f8")
        check(a.shape == (len(cells),), f"{name}: shape {a.shape} vs {len(cells)} rows")
        utc = np.array([datetime64_of(c[0]) for c in cells])
        check(np.array_equal(a["utc"], utc), f"{name}: utc differs from the CSV's text")
        check(any(c[0][17:19] == "60" for c in cells), f"{name}: no sample in the leap second")
        check(bool(np.all(np.diff(a["utc"].astype(np.int64)) >= 0)), f"{name}: utc decreases")
        values = np.array([[float(x) for x in c[1:]] for c in cells])
        for j, n in enumerate(header[1:]):
            same = np.array_equal(a[n].view(np.uint64), values[:, j].view(np.uint64))
            check(same, f"{name}: column {n} differs from the CSV")
        for threads in ("2", "3"):
            piped = run([*args, "--format", "npy", "--threads", threads])
            check(piped == npy_bytes, f"{name}: --threads {threads} to stdout differs")

if failures:
    sys.exit(f"{len(failures)} failures")
print(f"{len(cases)} runs: npy equal to the CSV bit for bit")
