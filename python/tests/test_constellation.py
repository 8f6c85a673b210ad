"""examples/constellation.py on a small constellation with 2 Dask workers: the Parquet file
holds one row group per satellite, in order, equal to the single-process computation."""
import importlib.util
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO, oracle

pq = oracle("pyarrow.parquet")

EXAMPLE = REPO / "examples" / "constellation.py"
pytestmark = pytest.mark.skipif(not EXAMPLE.exists(), reason=f"{EXAMPLE} is not here: the repository's (scripts/test runs these)")


def example_module():
    spec = importlib.util.spec_from_file_location("constellation", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ARGS = ["--planes", "3", "--sats-per-plane", "2", "--phasing", "1", "--days", "0.05",
        "--step-s", "30", "--altitude-km", "700", "--inclination-deg", "97.5",
        "--start", "2025-12-31T23:00:00"]


def test_two_workers_equal_the_single_process_result(tmp_path):
    out = tmp_path / "field.parquet"
    r = subprocess.run([sys.executable, str(EXAMPLE), *ARGS, "--workers", "2", "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "6 satellites, 870 samples" in r.stderr
    assert not (tmp_path / "field.parquet.tmp").exists()
    m = example_module()
    a = m.parse_args(ARGS + ["--out", "unused"])
    sats = m.walker_elements(a.planes, a.sats_per_plane, a.phasing)
    f = pq.ParquetFile(out)
    assert f.num_row_groups == len(sats) == 6
    for k, sat in enumerate(sats):
        got = f.read_row_group(k)
        expected = m.satellite_field(sat, a.start, a.days, a.step_s, a.altitude_km,
                                     a.inclination_deg, a.model, a.frame)
        assert got.schema == expected.schema
        assert got.num_rows == 145
        for name in expected.column_names:
            x, y = got[name].to_numpy(), expected[name].to_numpy()
            assert np.array_equal(x, y), (k, name)  # bit for bit: the same C++ on each worker
        assert got["satellite"].to_numpy()[0] == k


def test_walker_pattern():
    m = example_module()
    sats = m.walker_elements(3, 2, 1)  # 6/3/1
    assert [s["raan_deg"] for s in sats] == [0.0, 0.0, 120.0, 120.0, 240.0, 240.0]
    # slot s: 180 s, plus 360 F p / T = 60 p degrees
    assert [s["arg_lat_deg"] for s in sats] == [0.0, 180.0, 60.0, 240.0, 120.0, 300.0]


def test_states_are_circular_at_the_altitude():
    m = example_module()
    t = np.linspace(0.0, 6000.0, 50)
    r, v = m.circular_states(30.0, 53.0, 10.0, 550.0, t)
    radius = m.R_EARTH_KM + 550.0
    speed = np.sqrt(m.MU_EARTH_M3_S2 / (radius * 1e3)) / 1e3
    eps = np.finfo(float).eps
    # |r| = radius and r.v = 0 to the rounding of a few operations: 8 eps relative
    assert np.max(np.abs(np.linalg.norm(r, axis=1) - radius)) <= 8 * eps * radius
    assert np.max(np.abs(np.linalg.norm(v, axis=1) - speed)) <= 8 * eps * speed
    assert np.max(np.abs(np.einsum("ij,ij->i", r, v))) <= 8 * eps * radius * speed
    # v = dr/dt: a central difference over +-h has truncation |r| n^3 h^2 / 6 (n the mean
    # motion) plus rounding ~ 4 eps |r| / (2 h)
    h = 0.1
    n = np.sqrt(m.MU_EARTH_M3_S2 / (radius * 1e3) ** 3)
    bound = radius * n**3 * h**2 / 6 + 4 * np.finfo(float).eps * radius / (2 * h)
    rp, _ = m.circular_states(30.0, 53.0, 10.0, 550.0, t + h)
    rm, _ = m.circular_states(30.0, 53.0, 10.0, 550.0, t - h)
    assert np.max(np.abs((rp - rm) / (2 * h) - v)) <= bound


@pytest.mark.parametrize("args, message", [
    (["--planes", "0"], "--planes 0; allowed: >= 1"),
    (["--phasing", "3"], "--phasing 3; allowed: 0 to planes - 1 = 2"),
    (["--step-s", "0"], "allowed: both > 0"),
])
def test_bad_arguments(tmp_path, args, message):
    out = tmp_path / "x.parquet"
    r = subprocess.run([sys.executable, str(EXAMPLE), "--planes", "3", *args, "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and message in r.stderr
    assert not out.exists()
