#!/usr/bin/env python3
"""Writes a made-up GP catalogue the size of CelesTrak's active one: N element sets drawn at
random (seeded) from realistic ranges, as CelesTrak's JSON (FORMAT=json: a pretty-printed array,
numbers as JSON numbers) and as an OMM XML <ndm> of <omm>s (FORMAT=xml), the same values in both.
Prints the catalogue number and the epoch of the set in the middle, for a selector.

usage: bench/make_gp_catalogue.py [--count N] [--seed S] [--epoch-day D] JSON_OUT XML_OUT

--epoch-day D puts every epoch on December D (the time of day still drawn), so that a grid on
the days after it propagates every set (the high-drag LEO sets decay within weeks); the other
values are those of the same seed without it.

The mix: 80 % LEO (14 to 16.4 rev/day, e < 0.02, any inclination), 8 % MEO (about 2 rev/day,
55 deg), 8 % GEO (1.0027 rev/day), 4 % Molniya (e 0.6 to 0.74, 63.4 deg); catalogue numbers
of five digits, then six (from 100000, as since July 2026), and a few of nine; epochs in
December 2026 with microseconds. Not real objects.
"""
import argparse
import json
import random

XML_HEAD = ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<ndm xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
            'xsi:noNamespaceSchemaLocation="https://sanaregistry.org/r/ndmxml_unqualified/'
            'ndmxml-3.0.0-master-3.0.xsd">\n')


def one_set(rng, k, count, epoch_day=None):
    kind = rng.random()
    if kind < 0.80:
        n, e, i = rng.uniform(14.0, 16.4), rng.uniform(0, 0.02), rng.uniform(0, 100)
    elif kind < 0.88:
        n, e, i = rng.uniform(1.99, 2.01), rng.uniform(0, 0.03), rng.uniform(54, 56)
    elif kind < 0.96:
        n, e, i = rng.uniform(1.0026, 1.0028), rng.uniform(0, 0.001), rng.uniform(0, 15)
    else:
        n, e, i = rng.uniform(2.00, 2.01), rng.uniform(0.6, 0.74), 63.4
    norad = 10000 + k if k < count // 2 else 100000 + k
    if k % 1000 == 999:
        norad = 900000000 + k
    day = rng.randint(1, 31)
    if epoch_day is not None:
        day = epoch_day
    micro = rng.randrange(86400 * 1000000)
    epoch = "2026-12-%02dT%02d:%02d:%02d.%06d" % (day, micro // 3600000000,
                                                  micro // 60000000 % 60,
                                                  micro // 1000000 % 60, micro % 1000000)
    return {
        "OBJECT_NAME": "MADE UP %d" % k, "OBJECT_ID": "2026-%03d%s" % (1 + k // 26 % 999,
                                                                     chr(65 + k % 26)),
        "EPOCH": epoch, "MEAN_MOTION": "%.8f" % n, "ECCENTRICITY": "%.7f" % e,
        "INCLINATION": "%.4f" % i, "RA_OF_ASC_NODE": "%.4f" % rng.uniform(0, 359.9999),
        "ARG_OF_PERICENTER": "%.4f" % rng.uniform(0, 359.9999),
        "MEAN_ANOMALY": "%.4f" % rng.uniform(0, 359.9999), "EPHEMERIS_TYPE": "0",
        "CLASSIFICATION_TYPE": "U", "NORAD_CAT_ID": str(norad),
        "ELEMENT_SET_NO": str(rng.randint(1, 999)), "REV_AT_EPOCH": str(rng.randint(0, 99999)),
        "BSTAR": "%.8f" % rng.uniform(0, 5e-4), "MEAN_MOTION_DOT": "%.8f" % rng.uniform(0, 2e-5),
        "MEAN_MOTION_DDOT": "0"}


TEXT = ("OBJECT_NAME", "OBJECT_ID", "EPOCH", "CLASSIFICATION_TYPE")
INTEGER = ("EPHEMERIS_TYPE", "NORAD_CAT_ID", "ELEMENT_SET_NO", "REV_AT_EPOCH")


def celestrak_record(s):
    return {f: v if f in TEXT else int(v) if f in INTEGER else float(v) for f, v in s.items()}


def xml_omm(s):
    v = dict(s, CENTER_NAME="EARTH", REF_FRAME="TEME", TIME_SYSTEM="UTC",
             MEAN_ELEMENT_THEORY="SGP4")
    el = lambda fields: "".join("<%s>%s</%s>" % (f, v[f], f) for f in fields)
    return ('<omm id="CCSDS_OMM_VERS" version="2.0"><header><CREATION_DATE/><ORIGINATOR/>'
            "</header><body><segment><metadata>" +
            el(("OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "TIME_SYSTEM",
                "MEAN_ELEMENT_THEORY")) + "</metadata><data><meanElements>" +
            el(("EPOCH", "MEAN_MOTION", "ECCENTRICITY", "INCLINATION", "RA_OF_ASC_NODE",
                "ARG_OF_PERICENTER", "MEAN_ANOMALY")) + "</meanElements><tleParameters>" +
            el(("EPHEMERIS_TYPE", "CLASSIFICATION_TYPE", "NORAD_CAT_ID", "ELEMENT_SET_NO",
                "REV_AT_EPOCH", "BSTAR", "MEAN_MOTION_DOT", "MEAN_MOTION_DDOT")) +
            "</tleParameters></data></segment></body></omm>\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=12000)
    ap.add_argument("--seed", type=int, default=20261224)
    ap.add_argument("--epoch-day", type=int, choices=range(1, 32), metavar="D")
    ap.add_argument("json_out")
    ap.add_argument("xml_out")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    sets = [one_set(rng, k, a.count, a.epoch_day) for k in range(a.count)]
    with open(a.json_out, "w") as f:
        json.dump([celestrak_record(s) for s in sets], f, indent=4)
        f.write("\n")
    with open(a.xml_out, "w") as f:
        f.write(XML_HEAD + "".join(xml_omm(s) for s in sets) + "</ndm>\n")
    middle = sets[a.count // 2]
    print(middle["NORAD_CAT_ID"], middle["EPOCH"])


main()
