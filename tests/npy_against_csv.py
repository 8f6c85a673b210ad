#!/usr/bin/env python3
"""dipole-csv --format npy read back by numpy (the reference reader) against the CSV of the same
run, value for value and bit for bit: the CSV's numbers are shortest round-trip, so Python's
correctly rounded float() gives back the very doubles the npy must hold.

usage: npy_against_csv.py PATH/TO/dipole-csv
"""
import sys
import tempfile

from npy_csv_check import checker

c = checker(sys.argv[1])


# 20011 rows: several blocks of rows in both formats, and a short last one.
cases = [
    [],
    ["--rate"],
    ["--frame", "eci"],
    ["--frame", "eci", "--rate"],
    ["--frame", "ecef"],
    ["--frame", "ecef", "--rate"],
    ["--model", "igrf", "--frame", "ecef", "--rate", "--samples", "700", "--dt", "7"],
    ["--n", "0", "--t0", "-5000", "--dt", "0.37"],
]
with tempfile.TemporaryDirectory() as tmp:
    for extra in cases:
        args = ["--samples", "20011", *extra] if "--samples" not in extra else extra
        name = " ".join(extra) or "default"
        header, cells, npy_bytes, a = c.csv_and_npy(args, tmp)
        c.same_float_columns(name, a, header, cells, 0)
        # The header ends on a multiple of 64 bytes, as numpy's own writer keeps it.
        hlen = int.from_bytes(npy_bytes[8:10], "little")
        c.check((10 + hlen) % 64 == 0, f"{name}: header of {10 + hlen} bytes")
        c.check(len(npy_bytes) == 10 + hlen + a.size * 8 * len(header), f"{name}: file size")
        c.same_bytes_piped(name, args, npy_bytes)

c.finish(len(cases))
