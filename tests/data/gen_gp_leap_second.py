#!/usr/bin/python3
"""Writes tests/data/gp_leap_second_states.csv: SGP4 states of one element set across the leap
second at the end of 2005-12-31 (TAI - UTC 32 s -> 33 s), computed by the reference port
python-sgp4 (Debian package python3-sgp4, pure Python), outside this project.

Run:  /usr/bin/python3 tests/data/gen_gp_leap_second.py > tests/data/gp_leap_second_states.csv
Needs: apt-get install python3-sgp4 (2.15-0.1 was used).

The element set is made up for this test (catalogue 99901, not a real object): a LEO at
400 km, 51.6 deg, epoch 2005 day 365.5 = 2005-12-31 12:00:00 UTC. Each sample's time is given
as UTC text; python-sgp4 takes it as jday(...) -> Satrec.sgp4(jd, fr), which counts UTC days of
86400 s from the epoch (Vallado's tsince), so a leap second between the epoch and the sample
adds nothing to SGP4's argument. The column tsince_min is python-sgp4's own (jd - jdsatepoch +
fr - jdsatepochF) * 1440.

Columns: utc,tsince_min,error,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s (TEME, WGS-72, 'improved'
mode; Python's repr, which round-trips the double). The two TLE lines are the first two lines,
each after '# '.
"""

import sys

from sgp4.api import WGS72, Satrec, jday

LINE1 = "1 99901U 05999A   05365.50000000  .00001000  00000-0  50000-4 0  999"
LINE2 = "2 99901  51.6000 120.0000 0005000  90.0000 270.0000 15.50000000 1000"

# Before the leap second, in it (23:59:60.5: jday counts the second of day 86400.5, as the next
# day's 00:00:00.5), and after it.
SAMPLES = [
    (2005, 12, 31, 12, 0, 0.0),
    (2005, 12, 31, 18, 0, 0.0),
    (2005, 12, 31, 23, 59, 59.0),
    (2005, 12, 31, 23, 59, 60.5),
    (2006, 1, 1, 0, 0, 0.0),
    (2006, 1, 1, 0, 0, 1.0),
    (2006, 1, 1, 0, 30, 0.0),
    (2006, 1, 1, 6, 0, 0.0),
    (2006, 1, 1, 12, 0, 0.0),
    (2006, 1, 2, 12, 0, 0.0),
]


def checksum(line):
    s = sum(int(c) if c.isdigit() else (1 if c == "-" else 0) for c in line[:68])
    return line[:68] + str(s % 10)


def main():
    l1, l2 = checksum(LINE1.ljust(68)), checksum(LINE2.ljust(68))
    sat = Satrec.twoline2rv(l1, l2, WGS72)
    w = sys.stdout.write
    w("# %s\n# %s\n" % (l1, l2))
    w("utc,tsince_min,error,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n")
    for y, mo, d, h, mi, s in SAMPLES:
        jd, fr = jday(y, mo, d, h, mi, s)
        e, r, v = sat.sgp4(jd, fr)
        if e:
            raise SystemExit("fails at %r: %d" % ((y, mo, d, h, mi, s), e))
        tsince = (jd - sat.jdsatepoch + fr - sat.jdsatepochF) * 1440.0
        sec = "%02d" % int(s) + (".%d" % round(10 * (s % 1)) if s % 1 else "")
        utc = "%04d-%02d-%02dT%02d:%02d:%sZ" % (y, mo, d, h, mi, sec)
        w("%s,%r,0,%s\n" % (utc, tsince, ",".join(repr(x) for x in (*r, *v))))


main()
