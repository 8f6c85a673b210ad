#!/usr/bin/python3
"""Writes tests/data/wmm_pygeomag.csv: the field of WMMHR2025 (degree 133), WMM2010, WMM2015,
WMM2015v2 and WMM2020 at random points, as pygeomag (PyPI, pure Python, an implementation of
NOAA's geomag algorithm independent of this project) computes them from NOAA's .COF files.

Run:  PYTHONPATH=<pygeomag 1.1.0> /usr/bin/python3 tests/data/gen_wmm_pygeomag.py tests/data
(pygeomag from `pip download pygeomag==1.1.0`, the wheel unzipped; tests/data/PROVENANCE.md.)

The coefficient files are read from pygeomag's own package (pygeomag/wmm/*.COF, byte-identical
to data/WMMHR2025.COF and tests/data/wmm/*.COF). Points: geodetic latitude in [-89.9, 89.9]
deg (pygeomag divides by cos(lat) at the poles), longitude in [-180, 180) deg, height above
WGS84 in [-1, 850] km, decimal year uniform over each model's 5-year span. Columns:
model,file,decimal_year,lat_deg,lon_deg,height_km,X_nT,Y_nT,Z_nT (the geodetic north, east,
down components; Python's repr, which round-trips the double).
"""

import os
import random
import sys

from pygeomag import GeoMag

MODELS = [
    # (model word, file name under data/ or tests/data/, pygeomag file, high resolution, epoch)
    ("wmmhr2025", "WMMHR2025.COF", "wmm/WMMHR_2025.COF", True, 2025.0, 24),
    ("wmm2010", "wmm/WMM2010.COF", "wmm/WMM_2010.COF", False, 2010.0, 12),
    ("wmm2015", "wmm/WMM2015.COF", "wmm/WMM_2015.COF", False, 2015.0, 12),
    ("wmm2015v2", "wmm/WMM2015v2.COF", "wmm/WMM_2015v2.COF", False, 2015.0, 12),
    ("wmm2020", "wmm/WMM2020.COF", "wmm/WMM_2020.COF", False, 2020.0, 12),
]


def main(out_dir):
    rng = random.Random(20250127)
    lines = ["model,file,decimal_year,lat_deg,lon_deg,height_km,X_nT,Y_nT,Z_nT"]
    for word, name, pyg_file, hr, epoch, count in MODELS:
        g = GeoMag(coefficients_file=pyg_file, high_resolution=hr)
        for _ in range(count):
            year = epoch + 5.0 * rng.random()
            lat = -89.9 + 179.8 * rng.random()
            lon = -180.0 + 360.0 * rng.random()
            h = -1.0 + 851.0 * rng.random()
            r = g.calculate(glat=lat, glon=lon, alt=h, time=year)
            lines.append(",".join([word, name] + [repr(v) for v in (year, lat, lon, h, r.x, r.y, r.z)]))
    with open(os.path.join(out_dir, "wmm_pygeomag.csv"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__)))
