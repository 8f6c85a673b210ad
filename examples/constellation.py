#!/usr/bin/env python3
"""The geomagnetic field along every satellite of a Walker constellation, on Dask.

Each satellite is one task: its states over the span (a circular two-body orbit in GCRF, the
Walker delta pattern i: T/P/F), then dipole.track at those states (IGRF-14 at each sample's own
UTC time, by default in the orbit frame). The results are written to one Parquet file with one
row group per satellite, in satellite order, whatever order the workers finish in.

It runs on a LocalCluster of --workers processes by default, or on any running Dask cluster
with --scheduler ADDRESS (the workers need this package installed). Example, the default
constellation (12 planes x 20 satellites, a day at 60 s: 345 600 samples):

    python examples/constellation.py --out field.parquet
    python examples/constellation.py --scheduler tcp://10.0.0.5:8786 --out field.parquet

Reading it back: pyarrow.parquet.read_table("field.parquet").to_pandas(), or one satellite
with ParquetFile("field.parquet").read_row_group(k).

The orbits are Keplerian (no J2, no drag): this is an example of distributing the field
computation, not a propagator. For real satellites, give dipole.track states from your own
ephemeris (dipole.Ephemeris) or from a TLE (dipole.Satellite).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from typing import Dict, List

import numpy as np

import dipole

MU_EARTH_M3_S2 = 3.986004418e14  # WGS84 gravitational parameter (EGM96) [m^3/s^2]
R_EARTH_KM = 6378.137  # WGS84 equatorial radius [km]


def walker_elements(planes: int, per_plane: int, phasing: int) -> List[Dict[str, float]]:
    """Walker delta pattern: T = planes x per_plane satellites, RAAN 360 p / P, argument of
    latitude at the start 360 s / S + 360 F p / T [deg] (Walker, J. Br. Interplanet. Soc.
    24, 369, 1971)."""
    total = planes * per_plane
    return [{"satellite": p * per_plane + s, "plane": p, "slot": s,
             "raan_deg": 360.0 * p / planes,
             "arg_lat_deg": (360.0 * s / per_plane + 360.0 * phasing * p / total) % 360.0}
            for p in range(planes) for s in range(per_plane)]


def circular_states(raan_deg: float, inclination_deg: float, arg_lat_deg: float,
                    altitude_km: float, t_s: np.ndarray):
    """GCRF position [km] and velocity [km/s] on a circular two-body orbit at times t_s."""
    radius_km = R_EARTH_KM + altitude_km
    n = np.sqrt(MU_EARTH_M3_S2 / (radius_km * 1e3) ** 3)  # mean motion [rad/s]
    u = np.radians(arg_lat_deg) + n * t_s
    O, i = np.radians(raan_deg), np.radians(inclination_deg)
    # The node direction and the in-plane normal to it (the orbit's perifocal-like axes).
    p = np.array([np.cos(O), np.sin(O), 0.0])
    q = np.array([-np.sin(O) * np.cos(i), np.cos(O) * np.cos(i), np.sin(i)])
    cu, su = np.cos(u)[:, None], np.sin(u)[:, None]
    r = radius_km * (cu * p + su * q)
    v = n * radius_km * (-su * p + cu * q)
    return r, v


def satellite_field(elements: Dict[str, float], start: str, days: float, step_s: float,
                    altitude_km: float, inclination_deg: float, model: str, frame: str):
    """One satellite's samples as a pyarrow Table: its identity, then dipole.track's columns."""
    import pyarrow as pa

    count = int(np.floor(days * 86400.0 / step_s + 1e-9)) + 1
    t_s = np.arange(count) * step_s
    utc = np.datetime64(start, "ns") + np.round(t_s * 1e9).astype(np.int64).astype(
        "timedelta64[ns]")
    r, v = circular_states(elements["raan_deg"], inclination_deg, elements["arg_lat_deg"],
                           altitude_km, t_s)
    rows = dipole.Ephemeris(utc, r, v, frame="gcrf").track(model=model, frame=frame, rate=True)
    table = {"satellite": np.full(count, elements["satellite"], dtype=np.int32),
             "plane": np.full(count, elements["plane"], dtype=np.int32),
             "slot": np.full(count, elements["slot"], dtype=np.int32)}
    table.update({name: rows[name] for name in rows.dtype.names})
    return pa.table(table)


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--planes", type=int, default=12, help="orbital planes P [12]")
    ap.add_argument("--sats-per-plane", type=int, default=20, help="satellites per plane [20]")
    ap.add_argument("--phasing", type=int, default=1, help="Walker phasing F, 0..P-1 [1]")
    ap.add_argument("--altitude-km", type=float, default=550.0, help="altitude [km] [550]")
    ap.add_argument("--inclination-deg", type=float, default=53.0, help="inclination [53]")
    ap.add_argument("--start", default="2025-06-01T00:00:00", help="UTC start [2025-06-01]")
    ap.add_argument("--days", type=float, default=1.0, help="span [days] [1]")
    ap.add_argument("--step-s", type=float, default=60.0, help="sample step [s] [60]")
    ap.add_argument("--model", default="igrf", help="dipole.track's model [igrf]")
    ap.add_argument("--frame", default="orbit", help="dipole.track's frame [orbit]")
    ap.add_argument("--out", required=True, help="the Parquet file to write")
    ap.add_argument("--scheduler", help="a running Dask scheduler's address")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers [2]")
    a = ap.parse_args(argv)
    for name, lo in (("planes", 1), ("sats_per_plane", 1), ("workers", 1)):
        if getattr(a, name) < lo:
            ap.error(f"--{name.replace('_', '-')} {getattr(a, name)}; allowed: >= {lo}")
    if not 0 <= a.phasing < a.planes:
        ap.error(f"--phasing {a.phasing}; allowed: 0 to planes - 1 = {a.planes - 1}")
    if not (a.days > 0 and a.step_s > 0):
        ap.error(f"--days {a.days}, --step-s {a.step_s}; allowed: both > 0")
    if not a.altitude_km > -R_EARTH_KM / 2:
        ap.error(f"--altitude-km {a.altitude_km}; allowed: > {-R_EARTH_KM / 2}")
    return a


def main(argv=None) -> int:
    import pyarrow.parquet as pq
    from dask.distributed import Client, LocalCluster

    a = parse_args(argv)
    sats = walker_elements(a.planes, a.sats_per_plane, a.phasing)
    cluster = None
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    began = time.perf_counter()
    rows = 0
    try:
        futures = client.map(satellite_field, sats, start=a.start, days=a.days, step_s=a.step_s,
                             altitude_km=a.altitude_km, inclination_deg=a.inclination_deg,
                             model=a.model, frame=a.frame, pure=False)
        writer = None
        tmp = a.out + ".tmp"
        try:
            for f in futures:  # in satellite order: one row group each
                table = f.result()
                f.release()
                if writer is None:
                    writer = pq.ParquetWriter(tmp, table.schema)
                writer.write_table(table, row_group_size=table.num_rows)
                rows += table.num_rows
            writer.close()
        except BaseException:
            if writer is not None:
                writer.close()
            if os.path.exists(tmp):
                os.remove(tmp)
            raise
        os.replace(tmp, a.out)  # no half-written output under the final name
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    seconds = time.perf_counter() - began
    where = a.scheduler or f"a LocalCluster of {a.workers} workers"
    print(f"constellation: {len(sats)} satellites, {rows} samples in {seconds:.2f} s on {where} "
          f"({rows / seconds:.0f} samples/s); wrote {a.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
