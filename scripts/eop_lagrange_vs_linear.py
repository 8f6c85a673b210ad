#!/usr/bin/env python3
"""What the IERS's recommended interpolation of its daily series would change against the
linear one the library uses (as astropy does): UT1 - UTC and the pole x_p, y_p from an IERS
finals2000A file (Bulletin B where the line has it, else Bulletin A, as
dipole/io/eop_reader.hpp reads it), each hour of every day from FROM to TO, interpolated
(a) linearly between the two days around the instant, and (b) with the 4-point Lagrange
polynomial through the two days before and the two after (the IERS's interp.f, LAGINT: IERS
Conventions (2010) section 8.2; its ocean-tide and libration terms are a separate addition,
left out here as in the library). UT1 - UTC is interpolated as UT1 - TAI (the leap seconds'
steps taken out), the nodes at their midnights in TAI seconds. Prints the largest and RMS
differences. Standard library only.

Run: scripts/eop_lagrange_vs_linear.py [FINALS] [LEAP_SECOND_DAT] [FROM_MJD] [TO_MJD]
(default: tests/data/finals2000A_1992_2027.all, tests/data/Leap_Second.dat, 1992-01-01 to
2026-12-31).
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "data")


def read_leap(path):
    steps = []  # (first MJD, TAI - UTC)
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        steps.append((int(float(f[0])), int(f[4])))
    return steps


def tai_minus_utc(steps, mjd):
    out = steps[0][1]
    for first, dat in steps:
        if mjd >= first:
            out = dat
    return out


def read_finals(path):
    days = []  # (mjd, ut1_utc_s, x_arcsec, y_arcsec)
    for line in open(path):
        if len(line.rstrip("\n")) < 69 or not line[58:68].strip():
            continue
        mjd = int(float(line[7:15]))
        b = line[134:165]
        if len(b.strip()) and line[154:165].strip():
            x, y, u = float(line[134:144]), float(line[144:154]), float(line[154:165])
        else:
            x, y, u = float(line[18:27]), float(line[37:46]), float(line[58:68])
        days.append((mjd, u, x, y))
    return days


def lagrange(ts, vs, t):
    out = 0.0
    for i, (ti, vi) in enumerate(zip(ts, vs)):
        w = 1.0
        for j, tj in enumerate(ts):
            if j != i:
                w *= (t - tj) / (ti - tj)
        out += w * vi
    return out


def main():
    finals = sys.argv[1] if len(sys.argv) > 1 else os.path.join(DATA, "finals2000A_1992_2027.all")
    leap = sys.argv[2] if len(sys.argv) > 2 else os.path.join(DATA, "Leap_Second.dat")
    lo = int(sys.argv[3]) if len(sys.argv) > 3 else 48622  # 1992-01-01
    hi = int(sys.argv[4]) if len(sys.argv) > 4 else 61405  # 2026-12-31
    steps = read_leap(leap)
    days = read_finals(finals)

    def midnight(mjd):  # TAI seconds of 0 h UTC of the day, from MJD 0 (exact integers)
        return mjd * 86400 + tai_minus_utc(steps, mjd)

    nodes = [(midnight(m), u - tai_minus_utc(steps, m), x, y) for m, u, x, y in days]
    worst = [0.0, 0.0, 0.0]
    where = [None, None, None]
    squares = [0.0, 0.0, 0.0]
    count = 0
    for k in range(1, len(days) - 2):
        mjd = days[k][0]
        if mjd < lo or mjd > hi:
            continue
        t0, t1 = nodes[k][0], nodes[k + 1][0]
        for hour in range(24):
            t = t0 + 3600 * hour
            f = (t - t0) / (t1 - t0)
            four = nodes[k - 1:k + 3]
            ts = [n[0] - t0 for n in four]
            for c in range(3):  # UT1 - TAI, x, y
                linear = nodes[k][c + 1] + f * (nodes[k + 1][c + 1] - nodes[k][c + 1])
                lag = lagrange(ts, [n[c + 1] for n in four], t - t0)
                d = lag - linear
                squares[c] += d * d
                if abs(d) > worst[c]:
                    worst[c], where[c] = abs(d), (mjd, hour)
            count += 1
    names = ["UT1 - UTC [s]", "x_p [arcsec]", "y_p [arcsec]"]
    print("%d hourly times, MJD %d to %d (%s, %s)" % (count, lo, hi, finals, leap))
    for c in range(3):
        print("%-14s max |Lagrange - linear| %.3g at MJD %d %02d h, RMS %.3g" %
              (names[c], worst[c], where[c][0], where[c][1], math.sqrt(squares[c] / count)))
    # Along a low orbit: UT1 turns the Earth (465 m/s at the equator, 6378 km x 7.29e-5 rad/s);
    # the pole moves the ITRF point by the angle times the radius (6378 km).
    print("as a position: UT1 %.3g m (equator), pole %.3g m (at 6378 km)" %
          (worst[0] * 6378137.0 * 7.292115e-5,
           max(worst[1], worst[2]) * math.pi / 648000.0 * 6378137.0))


if __name__ == "__main__":
    main()
