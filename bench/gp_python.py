#!/usr/bin/env python3
"""python-sgp4's OMM path on a catalogue, the baseline of bench/gp_vs_python.sh: read the file,
initialise a Satrec, propagate one sample at the epoch. Writes the state (TEME, km, km/s) to
stdout, and with --log appends 'wall cpu' seconds spent inside Python (after the imports).

usage: bench/gp_python.py MODE FILE NORAD [--log LOG]
  json-one   json.load, then sgp4.omm.initialize for the record of NORAD_CAT_ID NORAD only
  json-all   json.load, then initialize every record (what reading a whole catalogue costs)
  xml-all    sgp4.omm.parse_xml, then initialize every record
"""
import json
import sys
import time

from sgp4 import omm
from sgp4.api import Satrec


def main():
    args = sys.argv[1:]
    log = None
    if "--log" in args:
        k = args.index("--log")
        log = args[k + 1]
        del args[k:k + 2]
    mode, path, norad = args[0], args[1], int(args[2])
    wall, cpu = time.perf_counter(), time.process_time()
    if mode == "xml-all":
        with open(path) as f:
            records = list(omm.parse_xml(f))
    else:
        with open(path) as f:
            records = json.load(f)
    if mode == "json-one":
        records = [r for r in records if int(r["NORAD_CAT_ID"]) == norad]
    chosen = None
    for fields in records:
        sat = Satrec()
        omm.initialize(sat, fields)
        if int(fields["NORAD_CAT_ID"]) == norad:
            chosen = sat
    e, r, v = chosen.sgp4_tsince(0.0)
    if e:
        sys.exit("gp_python.py: SGP4 error %d" % e)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    print(",".join(repr(x) for x in (*r, *v)))
    if log:
        with open(log, "a") as f:
            f.write("%r %r\n" % (wall, cpu))


main()
