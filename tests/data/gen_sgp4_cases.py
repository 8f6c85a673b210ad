#!/usr/bin/python3
"""Writes tests/data/sgp4_random_cases.csv: SGP4 states of random element sets, computed by the
reference port python-sgp4 (Debian package python3-sgp4, pure Python), outside this project.

Run:  /usr/bin/python3 tests/data/gen_sgp4_cases.py > tests/data/sgp4_random_cases.csv
Needs: apt-get install python3-sgp4 (2.15-0.1 was used). Fixed seed: the output is reproducible.

Orbit classes: low (LEO, near-Earth), medium (MEO, near-Earth below 225 min and deep space above),
high (highly elliptical), Molniya (12-h resonance, e ~ 0.7), geosynchronous (24-h resonance,
including inclinations below 0.2 rad, where the Lyddane form of the periodics applies).
Each set is propagated at -1440 to +1440 min every 240 min under four configurations: WGS-72
improved (the standard), WGS-72 'afspc' mode, WGS-84 improved, WGS-72 "old" improved.
"""

import random
import sys

from sgp4.earth_gravity import wgs72, wgs72old, wgs84
from sgp4.io import twoline2rv
from sgp4.propagation import sgp4

SEED = 20261216
CONFIGS = [("wgs72", "i", wgs72), ("wgs72", "a", wgs72), ("wgs84", "i", wgs84),
           ("wgs72old", "i", wgs72old)]
TIMES = [float(t) for t in range(-1440, 1441, 240)]


def checksum(line68):
    s = sum(int(c) if c.isdigit() else (1 if c == "-" else 0) for c in line68)
    return str(s % 10)


def exp_field(x):
    """The implied-point, implied-exponent field: ' 12345-4' = 0.12345e-4."""
    if x == 0.0:
        return " 00000-0"
    sign = "-" if x < 0 else " "
    x = abs(x)
    e = 0
    while x >= 1.0:
        x /= 10.0
        e += 1
    while x < 0.1:
        x *= 10.0
        e -= 1
    m = int(round(x * 1e5))
    if m == 100000:
        m = 10000
        e += 1
    return "%s%05d%s%d" % (sign, m, "-" if e < 0 else "+", abs(e))


def make_tle(rng, catalog, cls):
    year = rng.choice([1980, 1995, 2006, 2019, 2024, 2031])
    day = rng.uniform(1.0, 365.0)
    incl = rng.uniform(0.0, 180.0)
    ecc = rng.uniform(0.0, 0.02)
    bstar = rng.uniform(-1e-4, 5e-4)
    if cls == "low":
        n = rng.uniform(14.0, 16.0)
    elif cls == "medium":
        n = rng.choice([rng.uniform(6.5, 12.0), rng.uniform(2.1, 6.3)])
        ecc = rng.uniform(0.0, 0.2)
        bstar = rng.uniform(-1e-5, 1e-4)
    elif cls == "high":
        n = rng.uniform(0.5, 3.0)
        ecc = rng.uniform(0.3, 0.85)
        bstar = rng.uniform(0.0, 1e-4)
    elif cls == "molniya":
        n = rng.uniform(2.0, 2.012)
        ecc = rng.uniform(0.6, 0.75)
        incl = rng.uniform(62.0, 65.0)
        bstar = rng.uniform(0.0, 2e-4)
    else:  # geosynchronous
        n = rng.uniform(0.99, 1.01)
        ecc = rng.uniform(0.0, 0.005)
        incl = rng.choice([rng.uniform(0.0, 3.0), rng.uniform(3.0, 15.0)])
        bstar = rng.uniform(0.0, 1e-4)
    raan = rng.uniform(0.0, 360.0)
    argp = rng.uniform(0.0, 360.0)
    ma = rng.uniform(0.0, 360.0)
    ndot = rng.uniform(-1e-6, 1e-5)
    l1 = "1 %05dU 24001A   %02d%012.8f %s%s  00000-0 %s 0  999" % (
        catalog, year % 100, day, "-" if ndot < 0 else " ",
        ("%.8f" % abs(ndot))[1:], exp_field(bstar))
    l2 = "2 %05d %8.4f %8.4f %07d %8.4f %8.4f %11.8f%5d" % (
        catalog, incl, raan, int(round(ecc * 1e7)), argp, ma, n, 1234)
    assert len(l1) == 68 and len(l2) == 68, (l1, l2)
    return l1 + checksum(l1), l2 + checksum(l2)


def main():
    rng = random.Random(SEED)
    out = sys.stdout
    out.write("case,class,gravity,mode,line1,line2,t_min,error,"
              "x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n")
    catalog = 90000
    for cls in ["low", "medium", "high", "molniya", "geosynchronous"]:
        for _ in range(8):
            catalog += 1
            l1, l2 = make_tle(rng, catalog, cls)
            for gname, mode, grav in CONFIGS:
                sat = twoline2rv(l1, l2, grav, mode)
                for t in TIMES:
                    r, v = sgp4(sat, t)
                    err = sat.error
                    if err:
                        vals = ["0"] * 6
                    else:
                        vals = ["%.17g" % x for x in list(r) + list(v)]
                    out.write("%d,%s,%s,%s,%s,%s,%.1f,%d,%s\n" % (
                        catalog, cls, gname, mode, l1, l2, t, err, ",".join(vals)))


if __name__ == "__main__":
    main()
