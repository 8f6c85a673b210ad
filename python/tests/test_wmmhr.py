"""Issue 27 from Python: model="wmmhr" (the package's copy of data/WMMHR2025.COF) and a loaded
WMMHR2025 in field() and gradient() at degree 133, against dipole-field --model-file."""
import numpy as np
import pytest

import dipole
from conftest import REPO, need, read_csv, run_app
from test_field import same_as_cli


def points(seed, count):
    rng = np.random.default_rng(seed)
    return (rng.uniform(2025.0, 2030.0, count), rng.uniform(6000.0, 42000.0, count),
            rng.uniform(0.0, 180.0, count), rng.uniform(-180.0, 360.0, count))


def cli_rows(pts, flags):
    lines = "".join(",".join(repr(float(v)) for v in p) + "\n" for p in zip(*pts))
    status, out, err = run_app("dipole-field", flags, lines)
    assert status == 0, err
    return read_csv(out)


def test_wmmhr_word_is_the_file_and_dipole_field_model_file():
    path = str(need(REPO / "data" / "WMMHR2025.COF"))
    loaded = dipole.load_model(path)
    assert loaded.max_degree == 133
    pts = points(3, 40)
    by_word = dipole.field("wmmhr", *pts)
    assert np.array_equal(by_word, dipole.field(loaded, *pts))
    header, rows = cli_rows(pts, ["--model-file", path])
    assert header == ["X_north_nT", "Y_east_nT", "Z_down_nT", "F_nT"]
    same_as_cli(by_word, rows)
    # degree 133 really: truncated at 12 it differs (the crustal field, nT at these radii)
    assert not np.array_equal(by_word, dipole.field("wmmhr", *pts, max_degree=12))


def test_wmmhr_gradient_is_dipole_field_gradient():
    path = str(need(REPO / "data" / "WMMHR2025.COF"))
    pts = points(4, 20)
    G = dipole.gradient("wmmhr", *pts)
    assert G.shape == (20, 3, 3)
    header, rows = cli_rows(pts, ["--model-file", path, "--gradient"])
    assert header[4] == "dX_dN_nT_km"
    # nT/km = 1e-12 T/m: the CLI prints the same doubles times 1e12
    assert np.array_equal(G.reshape(20, 9) * 1e12, rows[:, 4:])


def test_wmmhr_word_outside_its_span():
    # (the tracks with model="wmmhr": test_track.py, against dipole-track --model-file)
    with pytest.raises(ValueError, match=r"^time\[0\]: 2024.5 \(decimal year\) outside \[2025"):
        dipole.field("wmmhr", [2024.5], 7000.0, 10.0, 0.0)
