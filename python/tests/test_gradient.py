"""dipole.gradient against dipole-field --gradient: the same points give the same doubles."""
import numpy as np
import pytest

import dipole
from conftest import read_csv, run_app
from test_field import random_points

GRADIENT_COLUMNS = [f"d{b}_d{s}_nT_km" for b in "XYZ" for s in "NED"]


def cli_gradient(points, flags):
    lines = "".join(",".join(repr(float(v)) for v in p) + "\n" for p in zip(*points))
    status, out, err = run_app("dipole-field", [*flags, "--gradient"], lines)
    assert status == 0, err
    header, rows = read_csv(out)
    assert header[-9:] == GRADIENT_COLUMNS
    return rows[:, -9:].reshape(-1, 3, 3)


@pytest.mark.parametrize("model,geodetic,max_degree", [
    ("igrf", False, None), ("igrf", True, None), ("igrf", False, 2), ("wmm", True, None),
    ("wmm", False, 6), ("dipole", False, None), ("dipole", True, None)])
def test_same_doubles_as_dipole_field(model, geodetic, max_degree):
    points = random_points(21, 250, geodetic)
    if model == "wmm":  # WMM2025's span
        points = (np.random.default_rng(22).uniform(2025.0, 2030.0, 250),) + points[1:]
    flags = ["--model", model] + (["--geodetic"] if geodetic else [])
    flags += ["--max-degree", str(max_degree)] if max_degree else []
    expected = cli_gradient(points, flags)
    got = dipole.gradient(model, *points, geodetic=geodetic, max_degree=max_degree)
    assert got.shape == (250, 3, 3) and got.dtype == np.float64
    # dipole-field writes T/m times 1e12 (1e9 nT/T x 1e3 m/km, one exact constant, one
    # multiplication): the same doubles.
    assert np.array_equal(got * 1e12, expected)


def test_a_potential_fields_gradient_is_symmetric_and_trace_free():
    # The tensor of a curl- and divergence-free field, in an orthonormal basis. Rounding: the
    # synthesis' 32 eps of the gradient's size per entry (dipole/igrf_derivatives.hpp), doubled
    # for the NED rotation.
    points = random_points(23, 500, False)
    G = dipole.gradient("igrf", *points)
    size = np.linalg.norm(G, axis=(1, 2))
    bound = 64 * np.finfo(float).eps * size
    assert np.all(np.abs(G - np.transpose(G, (0, 2, 1))).max(axis=(1, 2)) <= bound)
    assert np.all(np.abs(np.trace(G, axis1=1, axis2=2)) <= bound)


def test_broadcasting_and_bad_inputs():
    G = dipole.gradient("igrf", 2020.5, [6771.0, 7000.0, 8000.0], [[10.0], [90.0]], 45.0)
    assert G.shape == (2, 3, 3, 3)
    assert dipole.gradient("igrf", 2020.5, 7000.0, 10.0, 45.0).shape == (3, 3)
    with pytest.raises(ValueError, match="^model: 'wmm2025' is not a known choice"):
        dipole.gradient("wmm2025", 2020.5, 7000.0, 10.0, 45.0)
    with pytest.raises(ValueError, match=r"^time: 2020.5 \(decimal year\) outside \[2025, 2030\]"):
        dipole.gradient("wmm", 2020.5, 7000.0, 10.0, 45.0)  # before WMM2025's span
    with pytest.raises(ValueError, match="do not broadcast"):
        dipole.gradient("igrf", [2020.0, 2021.0], [7000.0, 7100.0, 7200.0], 10.0, 45.0)
