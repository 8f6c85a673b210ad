#!/usr/bin/env python3
"""The numpy baseline of dipole-csv: the report's run (n = 20, 54000 rows, dt = 0.1 s) computed
vectorised from the closed form, eqs. (1)-(3) of the report as corrected
(docs/differences-from-report.md) and the unit vector, then written with np.savetxt.

Format: '%.17g' with ',' between values. 17 significant digits is what C's printf needs for any
double to read back exactly, so the file carries the same information as dipole-csv's shortest
round-trip numbers; it is the format a numpy user picks for a lossless text table (numpy's
default '%.18e' is one digit longer and no more exact). np.savetxt applies it row by row in C
(the '%' operator on a tuple of floats), which is numpy's fast path for text output.

usage: numpy_baseline.py OUT.csv [--log FILE] [--check DIPOLE_CSV_FILE] [--rows N]
  --log FILE    append the wall and CPU seconds of compute + np.savetxt (no interpreter start,
                no import)
  --check FILE  compare the values with dipole-csv's CSV (|difference| <= 1e-12 K)
"""
import argparse
import time

import numpy as np

# The report's case n = 20 (include/dipole/constants.hpp): radius 6378.14 + 500 + 2 n km,
# inclination 80 + 0.5 n deg, tilt 11.7 deg, moment 7.943e15 Wb m, mu 3.98601e14 m^3/s^2,
# Earth rate 7.29e-5 rad/s, pole longitude -90 deg: the phase delta is 0 and u0 = 0.
N_CASE = 20
R0 = 6378140.0 + 500000.0 + 2000.0 * N_CASE
INC = np.radians(80.0 + 0.5 * N_CASE)
EPS = np.radians(11.7)
ME, MU, WE = 7.943e15, 3.98601e14, 7.29e-5


def table(rows, dt):
    K = ME / R0**3
    w0 = np.sqrt(MU / R0**3)
    t = np.arange(rows) * dt
    u = w0 * t
    e = WE * t
    cu, su, ce, se = np.cos(u), np.sin(u), np.cos(e), np.sin(e)
    A = np.cos(EPS) * np.sin(INC) - np.sin(EPS) * np.cos(INC) * ce
    H1 = K * (cu * A - su * np.sin(EPS) * se)                       # eq. (1)
    H2 = -K * (np.cos(EPS) * np.cos(INC) + np.sin(EPS) * np.sin(INC) * ce)  # eq. (2)
    H3 = 2 * K * (su * A + cu * np.sin(EPS) * se)                   # eq. (3)
    H = np.column_stack((H1, H2, H3))
    unit = H / np.linalg.norm(H, axis=1)[:, None]
    return np.column_stack((t, H, unit)), K


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--log")
    ap.add_argument("--check")
    ap.add_argument("--rows", type=int, default=54000)
    a = ap.parse_args()
    start, start_cpu = time.perf_counter(), time.process_time()
    data, K = table(a.rows, 0.1)
    np.savetxt(a.out, data, fmt="%.17g", delimiter=",",
               header="t_s,Hx_T,Hy_T,Hz_T,Hx0,Hy0,Hz0", comments="")
    seconds, cpu = time.perf_counter() - start, time.process_time() - start_cpu
    if a.log:
        with open(a.log, "a") as f:
            f.write(f"{seconds} {cpu}\n")
    if a.check:
        ref = np.loadtxt(a.check, delimiter=",", skiprows=1)
        err = np.abs(ref - data)
        worst_field = err[:, 1:4].max() / K
        worst_unit = err[:, 4:7].max()
        print(f"max |numpy - dipole-csv|: field {worst_field:.2g} K, unit vector {worst_unit:.2g}")
        # The two differ by rounding only: a few ulp of the phase w t (|t| <= 5400 s).
        if not (worst_field <= 1e-12 and worst_unit <= 1e-12 and err[:, 0].max() <= 1e-9):
            raise SystemExit("numpy_baseline.py: the numpy table is not dipole-csv's")


if __name__ == "__main__":
    main()
