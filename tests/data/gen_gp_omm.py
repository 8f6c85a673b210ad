#!/usr/bin/python3
"""Writes tests/data/gp_omm.kvn, gp_omm.csv, gp_omm.xml, gp_omm_celestrak.json,
gp_omm_spacetrack.json and gp_omm_states.csv: four made-up GP element sets (not real objects)
as a CCSDS OMM KVN (502.0-B-3), as CelesTrak's CSV, as an OMM XML (an <ndm> of <omm>s, the
NDM/XML schema, as CelesTrak's FORMAT=xml), as CelesTrak's JSON (numbers as JSON numbers) and as
Space-Track's JSON (every value a string, with its extra fields), and the SGP4 states
python-sgp4 (Debian package python3-sgp4, 2.15) computes from the CSV through its own reader
(sgp4.omm.parse_csv, sgp4.omm.initialize), outside this project. The states python-sgp4
computes from the XML (sgp4.omm.parse_xml) and from both JSON files (json.load, then
sgp4.omm.initialize) are checked here to be the same doubles, so one states file serves all.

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
import json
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


XML_HEAD = ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<ndm xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
            'xsi:noNamespaceSchemaLocation="https://sanaregistry.org/r/ndmxml_unqualified/'
            'ndmxml-3.0.0-master-3.0.xsd">\n')
METADATA = ("OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "TIME_SYSTEM",
            "MEAN_ELEMENT_THEORY")
MEAN = ("EPOCH", "MEAN_MOTION", "ECCENTRICITY", "INCLINATION", "RA_OF_ASC_NODE",
        "ARG_OF_PERICENTER", "MEAN_ANOMALY")
TLE_PARAMETERS = ("EPHEMERIS_TYPE", "CLASSIFICATION_TYPE", "NORAD_CAT_ID", "ELEMENT_SET_NO",
                  "REV_AT_EPOCH", "BSTAR", "MEAN_MOTION_DOT", "MEAN_MOTION_DDOT")
META_VALUES = dict(CENTER_NAME="EARTH", REF_FRAME="TEME", TIME_SYSTEM="UTC",
                   MEAN_ELEMENT_THEORY="SGP4")
TEXT_FIELDS = ("OBJECT_NAME", "OBJECT_ID", "EPOCH", "CLASSIFICATION_TYPE") + tuple(META_VALUES)


def xml_omm(k, s):
    """One <omm>: version 2.0 and 3.0 alternating, units attributes on every other one, a
    COMMENT, GM and the spacecraft parameters on the second, as the schema places them."""
    v = dict(s, **META_VALUES)
    u = lambda f: ' units="%s"' % UNITS[f] if k % 2 == 0 and f in UNITS else ""
    el = lambda f, ind: "%s<%s%s>%s</%s>" % (ind, f, u(f), v[f], f)
    out = ['<omm id="CCSDS_OMM_VERS" version="%s">' % ("3.0" if k % 2 else "2.0"),
           "  <header>", "    <COMMENT>made up for dipole's tests (tests/data/gen_gp_omm.py)"
           "</COMMENT>", "    <CREATION_DATE>2026-12-24T00:00:00</CREATION_DATE>",
           "    <ORIGINATOR>DIPOLE</ORIGINATOR>", "  </header>", "  <body>", "    <segment>",
           "      <metadata>"]
    out += [el(f, "        ") for f in METADATA]
    out += ["      </metadata>", "      <data>", "        <meanElements>"]
    out += [el(f, "          ") for f in MEAN]
    if k == 1:
        out += ['          <GM units="km**3/s**2">398600.8</GM>', "        </meanElements>",
                "        <spacecraftParameters>", '          <MASS units="kg">100.0</MASS>',
                "        </spacecraftParameters>"]
    else:
        out += ["        </meanElements>"]
    out += ["        <tleParameters>"] + [el(f, "          ") for f in TLE_PARAMETERS]
    out += ["        </tleParameters>", "      </data>", "    </segment>", "  </body>",
            "</omm>"]
    return "\n".join(out) + "\n"


def celestrak_json(s):
    """CelesTrak's keys and order; the numbers written as JSON numbers with the set's digits."""
    keys = ("OBJECT_NAME", "OBJECT_ID", "EPOCH") + MEAN[1:] + TLE_PARAMETERS
    cells = ['"%s":%s' % (f, '"%s"' % s[f] if f in TEXT_FIELDS else s[f]) for f in keys]
    return "{" + ",".join(cells) + "}"


def spacetrack_json(k, s):
    """Space-Track's gp class: every value a string (DECAY_DATE null), its extra fields."""
    v = dict(s, **META_VALUES)
    cells = [("CCSDS_OMM_VERS", "3.0"), ("COMMENT", "GENERATED VIA SPACE-TRACK.ORG API"),
             ("CREATION_DATE", "2026-12-24T00:00:00"), ("ORIGINATOR", "18 SPCS")]
    cells += [(f, v[f]) for f in METADATA + MEAN + TLE_PARAMETERS]
    cells += [("SEMIMAJOR_AXIS", "7000.000"), ("PERIOD", "90.000"), ("APOAPSIS", "700.000"),
              ("PERIAPSIS", "600.000"), ("OBJECT_TYPE", "PAYLOAD"), ("RCS_SIZE", "SMALL"),
              ("COUNTRY_CODE", "TBD"), ("LAUNCH_DATE", "2026-01-01"), ("SITE", "TBD"),
              ("DECAY_DATE", None), ("FILE", "4000000"), ("GP_ID", str(300000000 + k)),
              ("TLE_LINE0", "0 " + s["OBJECT_NAME"]), ("TLE_LINE1", "1 made up"),
              ("TLE_LINE2", "2 made up")]
    return "{" + ",".join('"%s":%s' % (f, "null" if x is None else '"%s"' % x)
                          for f, x in cells) + "}"


def states(fields):
    sat = Satrec()
    omm.initialize(sat, fields)
    rows = []
    for t in range(-1440, 1441, 120):
        e, r, v = sat.sgp4_tsince(float(t))
        if e:
            raise SystemExit("%s fails at %d min: %d" % (fields["NORAD_CAT_ID"], t, e))
        rows.append((t, *r, *v))
    return rows


def main():
    d = sys.argv[1]
    with open(os.path.join(d, "gp_omm.kvn"), "w") as f:
        f.write("\n".join(kvn(k, s) for k, s in enumerate(SETS)))
    csv_text = ",".join(CSV_COLUMNS) + "\n" + "".join(
        ",".join(s.get(c, "") for c in CSV_COLUMNS) + "\n" for s in SETS)
    with open(os.path.join(d, "gp_omm.csv"), "w") as f:
        f.write(csv_text)
    xml_text = XML_HEAD + "".join(xml_omm(k, s) for k, s in enumerate(SETS)) + "</ndm>\n"
    with open(os.path.join(d, "gp_omm.xml"), "w") as f:
        f.write(xml_text)
    celestrak = "[" + ",\n".join(celestrak_json(s) for s in SETS) + "]\n"
    with open(os.path.join(d, "gp_omm_celestrak.json"), "w") as f:
        f.write(celestrak)
    spacetrack = "[" + ",".join(spacetrack_json(k, s) for k, s in enumerate(SETS)) + "]\n"
    with open(os.path.join(d, "gp_omm_spacetrack.json"), "w") as f:
        f.write(spacetrack)
    # python-sgp4's states from each rendering: the same doubles as from the CSV.
    from_csv = [states(x) for x in omm.parse_csv(io.StringIO(csv_text))]
    for name, sets in (("xml", list(omm.parse_xml(io.StringIO(xml_text)))),
                       ("celestrak json", json.loads(celestrak)),
                       ("spacetrack json", json.loads(spacetrack))):
        if [states(x) for x in sets] != from_csv:
            raise SystemExit("python-sgp4's states from the %s differ from the CSV's" % name)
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
