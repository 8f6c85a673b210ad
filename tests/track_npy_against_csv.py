#!/usr/bin/env python3
"""dipole-track --format npy read back by numpy (the reference reader) against the CSV of the
same run: every float64 field bit for bit (the CSV's numbers are shortest round-trip, so
Python's float() gives back the very doubles), utc as datetime64[us] equal to the CSV's text,
and the same bytes for any thread count and to a pipe.

usage: track_npy_against_csv.py PATH/TO/dipole-track
"""
import math
import os
import sys
import tempfile

import numpy as np

from npy_csv_check import checker

c = checker(sys.argv[1])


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
        header, cells, npy_bytes, a = c.csv_and_npy(args, tmp)
        c.same_float_columns(name, a, header, cells, 1)
        c.check(a.dtype["utc"] == np.dtype("<M8[us]"), f"{name}: utc is {a.dtype['utc']}")
        utc = np.array([datetime64_of(row[0]) for row in cells])
        c.check(np.array_equal(a["utc"], utc), f"{name}: utc differs from the CSV's text")
        c.check(any(row[0][17:19] == "60" for row in cells), f"{name}: no sample in the leap second")
        c.check(bool(np.all(np.diff(a["utc"].astype(np.int64)) >= 0)), f"{name}: utc decreases")
        c.same_bytes_piped(name, args, npy_bytes)

c.finish(len(cases))
