#!/usr/bin/python3
"""Writes tests/data/gp_all_states.csv and gp_decaying.kvn, for dipole-track --gp FILE --all:
the SGP4 states python-sgp4 (Debian package python3-sgp4, 2.15) computes on one UTC grid for
every element set of gp_omm.csv (made up by gen_gp_omm.py; read here by python-sgp4's own
reader, sgp4.omm.parse_csv and sgp4.omm.initialize), outside this project; and a made-up
decaying set (low perigee, high B* and dn/dt) with the first grid time where python-sgp4's
SGP4 fails for it.

Run:  /usr/bin/python3 tests/data/gen_gp_all.py tests/data

Grid: 2026-07-20T00:00:00Z to 2026-07-21T00:00:00Z every 2 h (13 times), the same for every
set. Time since each set's epoch: the difference of Python datetimes (UTC days of 86400 s, no
leap second, as SGP4 counts; exact in microseconds) divided by one minute, then
Satrec.sgp4_tsince (TEME, WGS-72, 'improved' mode). Columns of the states:
norad_cat_id,utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s (Python's repr, which round-trips the
double), the sets in the file's order, then the times. The decaying set's line, last, after
'# ': its catalogue number, the first failing grid time and python-sgp4's error code.
"""

import datetime as dt
import io
import os
import sys

from sgp4 import omm
from sgp4.api import Satrec

GRID_START = dt.datetime(2026, 7, 20, 0, 0, 0)
GRID_STEP = dt.timedelta(hours=2)
GRID_COUNT = 13

DECAYING = dict(OBJECT_NAME="DIPOLE TEST DECAYING", OBJECT_ID="2026-300A",
                EPOCH="2026-07-20T00:00:00.000000", MEAN_MOTION="16.20000000",
                ECCENTRICITY="0.0010000", INCLINATION="97.4000", RA_OF_ASC_NODE="10.0000",
                ARG_OF_PERICENTER="0.0000", MEAN_ANOMALY="0.0000", EPHEMERIS_TYPE="0",
                CLASSIFICATION_TYPE="U", NORAD_CAT_ID="100777", ELEMENT_SET_NO="1",
                REV_AT_EPOCH="1", BSTAR="0.05", MEAN_MOTION_DOT="0.05", MEAN_MOTION_DDOT="0")


def epoch_of(fields):
    return dt.datetime.strptime(fields["EPOCH"], "%Y-%m-%dT%H:%M:%S.%f")


def minutes_since(fields, t):
    return (t - epoch_of(fields)) / dt.timedelta(minutes=1)


def satrec(fields):
    sat = Satrec()
    omm.initialize(sat, fields)
    return sat


def main():
    d = sys.argv[1]
    grid = [GRID_START + k * GRID_STEP for k in range(GRID_COUNT)]
    with open(os.path.join(d, "gp_omm.csv")) as f:
        sets = list(omm.parse_csv(io.StringIO(f.read())))
    with open(os.path.join(d, "gp_all_states.csv"), "w") as f:
        f.write("norad_cat_id,utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n")
        for fields in sets:
            sat = satrec(fields)
            for t in grid:
                e, r, v = sat.sgp4_tsince(minutes_since(fields, t))
                if e:
                    raise SystemExit("%s fails at %s: %d" % (fields["NORAD_CAT_ID"], t, e))
                f.write("%s,%s,%s\n" % (fields["NORAD_CAT_ID"], t.strftime("%Y-%m-%dT%H:%M:%SZ"),
                                        ",".join(repr(x) for x in (*r, *v))))
        sat = satrec(DECAYING)
        for t in grid:
            e, r, v = sat.sgp4_tsince(minutes_since(DECAYING, t))
            if e:
                f.write("# %s,%s,%d\n" % (DECAYING["NORAD_CAT_ID"],
                                          t.strftime("%Y-%m-%dT%H:%M:%SZ"), e))
                break
        else:
            raise SystemExit("the decaying set propagates over the whole grid")
    keys = ["OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "TIME_SYSTEM",
            "MEAN_ELEMENT_THEORY", "EPOCH", "MEAN_MOTION", "ECCENTRICITY", "INCLINATION",
            "RA_OF_ASC_NODE", "ARG_OF_PERICENTER", "MEAN_ANOMALY", "EPHEMERIS_TYPE",
            "CLASSIFICATION_TYPE", "NORAD_CAT_ID", "ELEMENT_SET_NO", "REV_AT_EPOCH", "BSTAR",
            "MEAN_MOTION_DOT", "MEAN_MOTION_DDOT"]
    values = dict(DECAYING, CENTER_NAME="EARTH", REF_FRAME="TEME", TIME_SYSTEM="UTC",
                  MEAN_ELEMENT_THEORY="SGP4")
    with open(os.path.join(d, "gp_decaying.kvn"), "w") as f:
        f.write("CCSDS_OMM_VERS = 3.0\n"
                "COMMENT made up for dipole's tests (tests/data/gen_gp_all.py): decays in hours\n"
                "CREATION_DATE = 2026-12-24T00:00:00\nORIGINATOR = DIPOLE\n")
        f.write("".join("%s = %s\n" % (k, values[k]) for k in keys))


main()
