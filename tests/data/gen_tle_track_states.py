#!/usr/bin/python3
"""Writes tests/data/tle_track_states.csv: the SGP4 states dipole-track --tle must reproduce,
computed by the reference port python-sgp4 (Debian package python3-sgp4, pure Python), outside
this project.

Run:  /usr/bin/python3 tests/data/gen_tle_track_states.py > tests/data/tle_track_states.csv
Needs: apt-get install python3-sgp4 (2.15-0.1 was used).

Rows: catalogue,tsince_min,error,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s (TEME, WGS-72, the
'improved' mode). For each set of tle_track_sets.tle: every 10 min over the day from the epoch
(the ISS: the chain test's samples) or every 60 min (the others). For tle_track_decay.tle: the
first time on a 60 s grid from the epoch where propagation fails, with python-sgp4's error code
(states left empty).
"""

import os
import sys

from sgp4.api import WGS72, Satrec

HERE = os.path.dirname(os.path.abspath(__file__))


def element_sets(path):
    """The (line1, line2) pairs of a two- or three-line file."""
    lines = [l.rstrip("\r\n") for l in open(path) if l.strip()]
    out = []
    k = 0
    while k < len(lines):
        if not lines[k].startswith("1 "):
            k += 1  # a name line
        out.append((lines[k], lines[k + 1]))
        k += 2
    return out


def catalogue(line1):
    return line1[2:7]


def main():
    w = sys.stdout.write
    w("catalogue,tsince_min,error,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n")
    for l1, l2 in element_sets(os.path.join(HERE, "tle_track_sets.tle")):
        sat = Satrec.twoline2rv(l1, l2, WGS72)
        step = 10 if catalogue(l1) == "25544" else 60
        for minutes in range(0, 1441, step):
            e, r, v = sat.sgp4_tsince(float(minutes))
            if e:
                raise SystemExit("%s fails at %d min: %d" % (catalogue(l1), minutes, e))
            w("%s,%d,0,%s\n" % (catalogue(l1), minutes, ",".join(repr(x) for x in (*r, *v))))
    for l1, l2 in element_sets(os.path.join(HERE, "tle_track_decay.tle")):
        sat = Satrec.twoline2rv(l1, l2, WGS72)
        for seconds in range(0, 86401, 60):
            e, r, v = sat.sgp4_tsince(seconds / 60.0)
            if e:
                w("%s,%r,%d,,,,,,\n" % (catalogue(l1), seconds / 60.0, e))
                break
        else:
            raise SystemExit("%s does not fail within a day" % catalogue(l1))


main()
