"""What the two .npy read-back scripts share (npy_against_csv.py, track_npy_against_csv.py): run
an app in csv and in npy, read the npy with numpy, compare the float64 columns with the CSV's
bit for bit, and check that other thread counts and a pipe give the same bytes."""
import io
import os
import subprocess
import sys

import numpy as np


class checker:
    def __init__(self, app):
        self.app = app
        self.failures = []

    def run(self, args):
        r = subprocess.run([self.app, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if r.returncode != 0:
            sys.exit(f"{self.app} {' '.join(args)}: status {r.returncode}: {r.stderr.decode()}")
        if r.stderr:
            sys.exit(f"{self.app} {' '.join(args)}: unexpected stderr: {r.stderr.decode()}")
        return r.stdout

    def check(self, cond, what):
        if not cond:
            self.failures.append(what)
            print("FAIL:", what)

    def csv_and_npy(self, args, tmp):
        """(header, the CSV's cells per row, the .npy's bytes, the array numpy reads) of one run
        in each format (the npy one written to a file, on one thread)."""
        lines = self.run(args).decode().splitlines()
        npy_path = os.path.join(tmp, "f.npy")
        self.run([*args, "--format", "npy", "-o", npy_path, "--threads", "1"])
        with open(npy_path, "rb") as f:
            npy_bytes = f.read()
        return (lines[0].split(","), [line.split(",") for line in lines[1:]], npy_bytes,
                np.load(io.BytesIO(npy_bytes)))

    def same_float_columns(self, name, a, header, cells, first):
        """The columns from `first` on: <f8 fields equal to the CSV's numbers, bit for bit (the
        CSV is shortest round-trip, which Python's float() reads back exactly)."""
        self.check(a.dtype.names == tuple(header),
                   f"{name}: field names {a.dtype.names} vs {header}")
        self.check(all(a.dtype[n] == np.dtype("<f8") for n in header[first:]),
                   f"{name}: not all <f8")
        self.check(a.shape == (len(cells),), f"{name}: shape {a.shape} vs {len(cells)} rows")
        values = np.array([[float(x) for x in c[first:]] for c in cells])
        for j, n in enumerate(header[first:]):
            same = np.array_equal(a[n].view(np.uint64), values[:, j].view(np.uint64))
            self.check(same, f"{name}: column {n} differs from the CSV")

    def same_bytes_piped(self, name, args, npy_bytes):
        """Standard output (a pipe: the count is known up front) on 2 and 3 threads gives the
        file's bytes."""
        for threads in ("2", "3"):
            piped = self.run([*args, "--format", "npy", "--threads", threads])
            self.check(piped == npy_bytes, f"{name}: --threads {threads} to stdout differs")

    def finish(self, runs):
        if self.failures:
            sys.exit(f"{len(self.failures)} failures")
        print(f"{runs} runs: npy equal to the CSV bit for bit")
