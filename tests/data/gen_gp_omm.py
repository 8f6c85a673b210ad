#!/usr/bin/python3
"""Writes tests/data/gp_omm.kvn, gp_omm.csv and gp_omm_states.csv: four made-up GP element sets
(not real objects) as a CCSDS OMM KVN (502.0-B-3) and as CelesTrak's CSV, and the SGP4 states
python-sgp4 (Debian package python3-sgp4, 2.15) computes from the CSV through its own reader
(sgp4.omm.parse_csv, sgp4.omm.initialize), outside this project.

Run:  /usr/bin/python3 tests/data/gen_gp_omm.py tests/data

The sets span LEO, MEO, Molniya and GEO with catalogue numbers of five, six and nine digits.
The KVN mixes versions 2.0 and 3.0, COMMENT and USER_DEFINED_* lines, units in brackets, the
spacecraft-parameter and covariance blocks; the CSV has its columns out of order and an extra
one. The LEO's values are those of a TLE,
so the TLE and the OMM give the same states. The TLE's two lines are the
first two lines of gp_omm_states.csv, each after '# '.

States: Satrec.sgp4_tsince(t) at t = -1440 .. +1440 min every 120 min (TEME, WGS-72, 'improved'
mode). Columns: norad_cat_id,tsince_min,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s (Python's repr,
which round-trips the double).
"""

import io
import os
import sys

from sgp4 import omm
from sgp4.api import Satrec

SETS = [
    dict(OBJECT_NAME="DIPOLE TEST LEO", OBJECT_ID="2026-001A", EPOCH="2026-01-15T12:00:00.000000",
         MEAN_MOTION="15.50000000", ECCENTRICITY="0.0005000", INCLINATION="51.6000",
         RA_OF_ASC_NODE="120.0000", ARG_OF_PERICENTER="90.0000", MEAN_ANOMALY="270.0000",
         EPHEMERIS_TYPE="0", CLASSIFICATION_TYPE="U", NORAD_CAT_ID="69991", ELEMENT_SET_NO="999",
         REV_AT_EPOCH="1000", BSTAR="0.00005", MEAN_MOTION_DOT="0.00001",
         MEAN_MOTION_DDOT="0"),
    dict(OBJECT_NAME="DIPOLE TEST MEO", OBJECT_ID="2026-123A", EPOCH="2026-07-20T03:25:45.123456",
         MEAN_MOTION="2.00563541", ECCENTRICITY="0.0123456", INCLINATION="55.1234",
         RA_OF_ASC_NODE="300.5000", ARG_OF_PERICENTER="45.2500", MEAN_ANOMALY="10.7500",
         EPHEMERIS_TYPE="0", CLASSIFICATION_TYPE="U", NORAD_CAT_ID="100042", ELEMENT_SET_NO="12",
         REV_AT_EPOCH="35", BSTAR="0", MEAN_MOTION_DOT="-0.00000012",
         MEAN_MOTION_DDOT="0"),
    dict(OBJECT_NAME="DIPOLE TEST MOLNIYA", OBJECT_ID="2026-200B",
         EPOCH="2026-09-01T18:00:00.500000", MEAN_MOTION="2.00612345", ECCENTRICITY="0.7400000",
         INCLINATION="63.4000", RA_OF_ASC_NODE="75.0000", ARG_OF_PERICENTER="270.0000",
         MEAN_ANOMALY="5.5000", EPHEMERIS_TYPE="0", CLASSIFICATION_TYPE="U",
         NORAD_CAT_ID="987654321", ELEMENT_SET_NO="5", REV_AT_EPOCH="7", BSTAR="0.00012",
         MEAN_MOTION_DOT="0.00000150", MEAN_MOTION_DDOT="0.000000000012"),
    dict(OBJECT_NAME="DIPOLE TEST GEO", OBJECT_ID="2026-150C", EPOCH="2026-12-01T00:00:01.000001",
         MEAN_MOTION="1.00273791", ECCENTRICITY="0.0002000", INCLINATION="0.0500",
         RA_OF_ASC_NODE="250.0000", ARG_OF_PERICENTER="100.0000", MEAN_ANOMALY="200.0000",
         EPHEMERIS_TYPE="0", CLASSIFICATION_TYPE="U", NORAD_CAT_ID="123456", ELEMENT_SET_NO="1",
         REV_AT_EPOCH="2", BSTAR="0", MEAN_MOTION_DOT="-0.00000100", MEAN_MOTION_DDOT="0"),
]

LEO_TLE = ["1 69991U 26001A   26015.50000000  .00001000  00000-0  50000-4 0  999",
           "2 69991  51.6000 120.0000 0005000  90.0000 270.0000 15.50000000 1000"]


def checksum(line):
    s = sum(int(c) if c.isdigit() else (1 if c == "-" else 0) for c in line[:68])
    return line[:68] + str(s % 10)


CSV_COLUMNS = ["NORAD_CAT_ID", "OBJECT_NAME", "EPOCH", "OBJECT_ID", "MEAN_MOTION", "ECCENTRICITY",
               "INCLINATION", "RA_OF_ASC_NODE", "ARG_OF_PERICENTER", "MEAN_ANOMALY",
               "EPHEMERIS_TYPE", "CLASSIFICATION_TYPE", "ELEMENT_SET_NO", "REV_AT_EPOCH",
               "BSTAR", "MEAN_MOTION_DOT", "MEAN_MOTION_DDOT", "DECAY_DATE"]

UNITS = dict(MEAN_MOTION="rev/day", INCLINATION="deg", RA_OF_ASC_NODE="deg",
             ARG_OF_PERICENTER="deg", MEAN_ANOMALY="deg", MEAN_MOTION_DOT="rev/day**2",
             MEAN_MOTION_DDOT="rev/day**3")


def kvn(k, s):
    u = lambda f: " [%s]" % UNITS[f] if k % 2 == 0 and f in UNITS else ""
    out = ["CCSDS_OMM_VERS = %s" % ("3.0" if k % 2 else "2.0"),
           "COMMENT made up for dipole's tests (tests/data/gen_gp_omm.py)",
           "CREATION_DATE = 2026-12-24T00:00:00", "ORIGINATOR = DIPOLE", ""]
    out += ["OBJECT_NAME = " + s["OBJECT_NAME"], "OBJECT_ID = " + s["OBJECT_ID"],
            "CENTER_NAME = EARTH", "REF_FRAME = TEME", "TIME_SYSTEM = UTC",
            "MEAN_ELEMENT_THEORY = SGP4", ""]
    out += ["COMMENT mean elements"]
    for f in ("EPOCH", "MEAN_MOTION", "ECCENTRICITY", "INCLINATION", "RA_OF_ASC_NODE",
              "ARG_OF_PERICENTER", "MEAN_ANOMALY"):
        out.append("%s = %s%s" % (f, s[f], u(f)))
    if k == 1:
        out += ["GM = 398600.8 [km**3/s**2]", "MASS = 100.0 [kg]", "DRAG_AREA = 1.0 [m**2]",
                "DRAG_COEFF = 2.2"]
    for f in ("EPHEMERIS_TYPE", "CLASSIFICATION_TYPE", "NORAD_CAT_ID", "ELEMENT_SET_NO",
              "REV_AT_EPOCH", "BSTAR", "MEAN_MOTION_DOT", "MEAN_MOTION_DDOT"):
        out.append("%s = %s%s" % (f, s[f], u(f)))
    if k == 2:
        out += ["COV_REF_FRAME = TEME", "CX_X = 1.0e-3", "CY_X = 0.0", "CZ_DOT_Z_DOT = 1.0e-9"]
    if k == 3:
        out += ["USER_DEFINED_SOURCE = dipole"]
    return "\n".join(out) + "\n"


def main():
    d = sys.argv[1]
    with open(os.path.join(d, "gp_omm.kvn"), "w") as f:
        f.write("\n".join(kvn(k, s) for k, s in enumerate(SETS)))
    csv_text = ",".join(CSV_COLUMNS) + "\n" + "".join(
        ",".join(s.get(c, "") for c in CSV_COLUMNS) + "\n" for s in SETS)
    with open(os.path.join(d, "gp_omm.csv"), "w") as f:
        f.write(csv_text)
    with open(os.path.join(d, "gp_omm_states.csv"), "w") as f:
        for line in LEO_TLE:
            f.write("# %s\n" % checksum(line.ljust(68)))
        f.write("norad_cat_id,tsince_min,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n")
        for fields in omm.parse_csv(io.StringIO(csv_text)):
            sat = Satrec()
            omm.initialize(sat, fields)
            for t in range(-1440, 1441, 120):
                e, r, v = sat.sgp4_tsince(float(t))
                if e:
                    raise SystemExit("%s fails at %d min: %d" % (fields["NORAD_CAT_ID"], t, e))
                f.write("%s,%d,%s\n" % (fields["NORAD_CAT_ID"], t,
                                        ",".join(repr(x) for x in (*r, *v))))


main()
