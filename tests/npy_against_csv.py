#!/usr/bin/env python3
"""dipole-csv --format npy read back by numpy (the reference reader) against the CSV of the same
run, value for value and bit for bit: the CSV's numbers are shortest round-trip, so Python's
correctly rounded float() gives back the very doubles the npy must hold.

usage: npy_against_csv.py PATH/TO/dipole-csv
"""
import io
import os
import subprocess
import sys
import tempfile

import numpy as np

app = sys.argv[1]
failures = []


def run(args, **kw):
    r = subprocess.run([app, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kw)
    if r.returncode != 0:
        sys.exit(f"{app} {' '.join(args)}: status {r.returncode}: {r.stderr.decode()}")
    if r.stderr:
        sys.exit(f"{app} {' '.join(args)}: unexpected stderr: {r.stderr.decode()}")
    return r.stdout


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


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
        csv_text = run(args).decode()
        npy_path = os.path.join(tmp, "f.npy")
        run([*args, "--format", "npy", "-o", npy_path, "--threads", "1"])
        with open(npy_path, "rb") as f:
            npy_bytes = f.read()
        a = np.load(io.BytesIO(npy_bytes))
        lines = csv_text.splitlines()
        header = lines[0].split(",")
        check(a.dtype.names == tuple(header), f"{name}: field names {a.dtype.names} vs {header}")
        check(all(a.dtype[n] == np.dtype("<f8") for n in a.dtype.names), f"{name}: not all <f8")
        check(a.shape == (len(lines) - 1,), f"{name}: shape {a.shape} vs {len(lines) - 1} rows")
        values = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
        for j, n in enumerate(header):
            same = np.array_equal(a[n].view(np.uint64), values[:, j].view(np.uint64))
            check(same, f"{name}: column {n} differs from the CSV")
        # The header ends on a multiple of 64 bytes, as numpy's own writer keeps it.
        hlen = int.from_bytes(npy_bytes[8:10], "little")
        check((10 + hlen) % 64 == 0, f"{name}: header of {10 + hlen} bytes")
        check(len(npy_bytes) == 10 + hlen + a.size * 8 * len(header), f"{name}: file size")
        # Standard output (a pipe: the count is known up front) and any thread count: the same
        # bytes.
        for threads in ("2", "3"):
            piped = run([*args, "--format", "npy", "--threads", threads])
            check(piped == npy_bytes, f"{name}: --threads {threads} to stdout differs")

if failures:
    sys.exit(f"{len(failures)} failures")
print(f"{len(cases)} runs: npy equal to the CSV bit for bit")
