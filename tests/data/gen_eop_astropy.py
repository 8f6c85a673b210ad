#!/usr/bin/env python3
"""Reference values of the Earth-orientation series from astropy (an independent reader and
interpolator of the IERS files), for tests/test_eop_reader.cpp.

Run outside the build, in a venv with astropy (not a dependency of the project):
  python3 -m venv /tmp/astropy-venv && /tmp/astropy-venv/bin/pip install astropy
  /tmp/astropy-venv/bin/python tests/data/gen_eop_astropy.py

Writes, next to this script:
  eop_astropy_finals.csv  UT1-UTC and polar motion at 1000 random UTC times over 1992-2026 and
                          at 9 times around each leap second since 1992, from
                          astropy.utils.iers.IERS_A.open(finals2000A_1992_2027.all): ut1_utc(),
                          pm_xy() (linear interpolation; Bulletin B where the line has it, else A),
                          and whether astropy marks the UT1 value as a prediction.
  eop_astropy_c04.csv     the same from IERS_B.open(eopc04_2016_2017.txt) at 100 times.
  eop_celestrak_2016_2017.csv
                          astropy's combined finals values for MJD 57700-57800 (across the
                          2016-12-31 leap second) written in CelesTrak's EOP-All.csv layout, TAI-UTC
                          from erfa.dat, LOD from Bulletin A; DPSI, DEPS left empty (the
                          finals2000A file has none).
Times are written as ISO 8601 UTC text with 6 decimals; the values with repr (17 digits).
"""
import os
import random

import erfa
import numpy as np
from astropy.time import Time
from astropy.utils import iers

here = os.path.dirname(os.path.abspath(__file__))
finals = os.path.join(here, "finals2000A_1992_2027.all")
c04 = os.path.join(here, "eopc04_2016_2017.txt")

# The leap seconds since 1992: the last day of each, which ends with 23:59:60.
leap_days = ["1992-06-30", "1993-06-30", "1994-06-30", "1995-12-31", "1997-06-30", "1998-12-31",
             "2005-12-31", "2008-12-31", "2012-06-30", "2015-06-30", "2016-12-31"]


def next_day(day):
    return (Time(day + "T12:00:00", scale="utc") + 1).iso[:10]


def times_around_leaps():
    out = []
    for d in leap_days:
        n = next_day(d)
        out += [d + "T22:00:00.000000", d + "T23:00:00.000000", d + "T23:59:59.500000",
                d + "T23:59:60.250000", d + "T23:59:60.750000", n + "T00:00:00.000000",
                n + "T00:30:00.000000", n + "T01:00:00.000000", n + "T02:00:00.000000"]
    return out


def random_times(rng, start, stop, count):
    a = Time(start, scale="utc").mjd
    b = Time(stop, scale="utc").mjd
    mjds = sorted(rng.uniform(a, b) for _ in range(count))
    t = Time(mjds, format="mjd", scale="utc", precision=6)
    return [s.replace(" ", "T") for s in t.iso]


def write_values(path, table, texts, note):
    t = Time(texts, scale="utc")
    ut1, status = table.ut1_utc(t, return_status=True)
    x, y = table.pm_xy(t)
    with open(path, "w") as f:
        f.write("# " + note + "\n")
        f.write("utc,ut1_utc_s,pm_x_arcsec,pm_y_arcsec,ut1_predicted\n")
        for k, s in enumerate(texts):
            predicted = int(status[k] == iers.FROM_IERS_A_PREDICTION)
            f.write("%sZ,%r,%r,%r,%d\n" % (s, float(ut1[k].value), float(x[k].value),
                                           float(y[k].value), predicted))


def main():
    rng = random.Random(20261224)
    a = iers.IERS_A.open(finals)
    texts = random_times(rng, "1992-01-01T00:00:00", "2026-12-31T23:59:59", 1000)
    texts = sorted(set(texts + times_around_leaps()))
    write_values(os.path.join(here, "eop_astropy_finals.csv"), a, texts,
                 "astropy %s IERS_A.open(finals2000A_1992_2027.all): ut1_utc, pm_xy "
                 "(gen_eop_astropy.py)" % __import__("astropy").__version__)

    b = iers.IERS_B.open(c04)
    texts = random_times(rng, "2016-07-02T00:00:00", "2017-06-29T00:00:00", 91)
    texts = sorted(set(texts + times_around_leaps()[-9:]))
    write_values(os.path.join(here, "eop_astropy_c04.csv"), b, texts,
                 "astropy %s IERS_B.open(eopc04_2016_2017.txt): ut1_utc, pm_xy "
                 "(gen_eop_astropy.py)" % __import__("astropy").__version__)

    with open(os.path.join(here, "eop_celestrak_2016_2017.csv"), "w") as f:
        f.write("DATE,MJD,X,Y,UT1-UTC,LOD,DPSI,DEPS,DX,DY,DAT,DATA_TYPE\n")
        for row in a:
            mjd = int(row["MJD"].value)
            if mjd < 57700 or mjd > 57800:
                continue
            y, m, d, _ = erfa.jd2cal(2400000.5, mjd)
            dat = int(round(erfa.dat(y, m, d, 0.0)))
            lod = float(row["LOD_A"].value)  # ms, 4 decimals: written in s with 7
            lod_s = "" if np.isnan(lod) else "%.7f" % (lod / 1000.0)
            predicted = "P" if (row["UT1Flag"] == "P" or row["PolPMFlag"] == "P") else "O"
            # dX, dY: mas with 3 decimals, written in arcsec with 6 (CelesTrak's digits).
            f.write("%04d-%02d-%02d,%d,%r,%r,%r,%s,,,%.6f,%.6f,%d,%s\n" % (
                y, m, d, mjd, float(row["PM_x"].value), float(row["PM_y"].value),
                float(row["UT1_UTC"].value), lod_s, float(row["dX_2000A"].value) / 1000.0,
                float(row["dY_2000A"].value) / 1000.0, dat, predicted))


if __name__ == "__main__":
    main()
