"""dipole.field against dipole-field: the same points give the same doubles. dipole-field
writes X, Y, Z in nT as the library's tesla times 1e9 (one multiplication, ned_field.hpp's
doubles): dipole.field's tesla times 1e9 is that very multiplication, so X, Y, Z compare
exactly; F is the norm of the nT vector there and of the tesla vector here."""
import warnings

import numpy as np
import pytest

import dipole
from conftest import as_arguments, cli_error, read_csv, run_app


def random_points(seed, count, geodetic=False):
    rng = np.random.default_rng(seed)
    year = rng.uniform(1900.0, 2030.0, count)  # a different year on every point
    second = rng.uniform(-100.0, 2000.0, count) if geodetic else rng.uniform(6000.0, 42000.0, count)
    colat = rng.uniform(0.0, 180.0, count)
    colat[:2] = [0.0, 180.0]  # the poles
    lon = rng.uniform(-360.0, 360.0, count)
    return year, second, colat, lon


def same_as_cli(got_T, expected_nT):
    """X, Y, Z: the same doubles (the same multiplication by 1e9); F: |B| of the scaled vector
    against the scaled |B|, within 4 ulp: each side's X^2 + Y^2 + Z^2 (three products, two
    sums) is within 2.5 u relative, its square root within 1.25 u + 0.5 u, and the scaling by
    1e9 adds 0.5 u on one side: under 4 ulp of F between them (3 ulp seen in 17884 points)."""
    assert np.array_equal(got_T[..., :3] * 1e9, expected_nT[..., :3])
    F = got_T[..., 3] * 1e9
    assert np.all(np.abs(F - expected_nT[..., 3]) <= 4 * np.spacing(expected_nT[..., 3]))


def cli_field(points, flags):
    # repr() is Python's shortest round trip: the app reads back the very doubles.
    lines = "".join(",".join(repr(float(v)) for v in p) + "\n" for p in zip(*points))
    status, out, err = run_app("dipole-field", flags, lines)
    assert status == 0, err
    header, rows = read_csv(out)
    assert header == ["X_north_nT", "Y_east_nT", "Z_down_nT", "F_nT"]
    return rows


@pytest.mark.parametrize("model,geodetic,max_degree", [
    ("igrf", False, None), ("igrf", True, None), ("igrf", False, 5), ("igrf", True, 1),
    ("dipole", False, None), ("dipole", True, None)])
def test_same_doubles_as_dipole_field(model, geodetic, max_degree):
    points = random_points(16, 300, geodetic)
    flags = ["--model", model] + (["--geodetic"] if geodetic else [])
    flags += ["--max-degree", str(max_degree)] if max_degree else []
    expected = cli_field(points, flags)
    got = dipole.field(model, *points, geodetic=geodetic, max_degree=max_degree)
    assert got.shape == (300, 4) and got.dtype == np.float64
    same_as_cli(got, expected)


@pytest.mark.parametrize("geodetic", [False, True])
@pytest.mark.parametrize("years", ["one", "runs"])
def test_points_sharing_a_year_give_dipole_fields_doubles(geodetic, years):
    # Points sharing a year, or runs of one: the series batch's shared segments
    # (include/dipole/igrf_batch.hpp), 1003 points: not a multiple of any lane width or block.
    year, second, colat, lon = random_points(17, 1003, geodetic)
    year = np.full_like(year, 2021.5) if years == "one" else np.repeat(year[::7], 7)[:1003]
    points = (year, second, colat, lon)
    expected = cli_field(points, ["--geodetic"] if geodetic else [])
    got = dipole.field("igrf", *points, geodetic=geodetic)
    same_as_cli(got, expected)


def test_years_in_random_order_over_two_windows_give_dipole_fields_doubles():
    # dipole.field takes the points a window of 16384 at a time in the order of their whole
    # years (python/src/module.cpp, field_NED_by_year): every point back in its place, over a
    # window's end and a short last window holding a run of years within one year too.
    year, second, colat, lon = random_points(19, 16384 + 1500, True)
    year[16384:16384 + 700] = 2020.25 + year[16384:16384 + 700] / 1e4  # spread < 1 yr
    points = (year, second, colat, lon)
    expected = cli_field(points, ["--geodetic"])
    got = dipole.field("igrf", *points, geodetic=True)
    same_as_cli(got, expected)


@pytest.mark.parametrize("geodetic,max_degree", [(False, None), (True, None), (True, 4)])
def test_wmm_same_doubles_as_dipole_field(geodetic, max_degree):
    year, second, colat, lon = random_points(17, 200, geodetic)
    year = np.random.default_rng(18).uniform(2025.0, 2030.0, year.size)  # WMM2025's span
    points = (year, second, colat, lon)
    flags = ["--model", "wmm"] + (["--geodetic"] if geodetic else [])
    flags += ["--max-degree", str(max_degree)] if max_degree else []
    expected = cli_field(points, flags)
    got = dipole.field("wmm", *points, geodetic=geodetic, max_degree=max_degree)
    same_as_cli(got, expected)
    assert not np.array_equal(got, dipole.field("igrf", *points, geodetic=geodetic))


def test_broadcasting_follows_numpy():
    year, radius = 2020.5, [6771.0, 7000.0, 8000.0]
    colat = np.array([[10.0], [90.0]])  # (2, 1) with (3,) -> (2, 3)
    got = dipole.field("igrf", year, radius, colat, 45.0)
    assert got.shape == (2, 3, 4)  # broadcast_shape + (4,), not flattened
    b = np.broadcast_arrays(np.float64(year), np.array(radius), colat, np.float64(45.0))
    for idx in np.ndindex(2, 3):
        assert np.array_equal(got[idx], dipole.field("igrf", *(x[idx] for x in b)))
    assert dipole.field("igrf", year, 7000.0, 10.0, 45.0).shape == (4,)  # a scalar: (k,)


def test_dtype_rules():
    ref = dipole.field("igrf", [2025.0], [6771.0], [30.0], [10.0])
    assert np.array_equal(dipole.field("igrf", 2025, 6771, 30, 10), ref[0])  # ints and scalars
    colat32 = np.float32(30.1)
    got = dipole.field("igrf", 2025.0, 6771.0, np.array([colat32]), 10.0)
    assert got.dtype == np.float64
    assert np.array_equal(got[0], dipole.field("igrf", 2025.0, 6771.0, float(colat32), 10.0))
    assert dipole.field("igrf", [], [], [], []).shape == (0, 4)
    with pytest.raises(TypeError, match="^elon_deg: "):
        dipole.field("igrf", 2025.0, 6771.0, 30.0, "10")


def test_shapes_that_do_not_broadcast():
    with pytest.raises(ValueError, match="do not broadcast"):
        dipole.field("igrf", 2025.0, [6771.0, 7000.0], [1.0, 2.0, 3.0], 0.0)


@pytest.mark.parametrize("model,max_degree,flags", [
    ("wmm2025", None, ["--model", "wmm2025"]),
    ("wmm", 13, ["--model", "wmm", "--max-degree", "13"]),
    ("dipole", 5, ["--model", "dipole", "--max-degree", "5"]),
    ("igrf", 14, ["--max-degree", "14"]),
    ("igrf", 0, ["--max-degree", "0"]),
])
def test_bad_options_raise_the_cli_message(model, max_degree, flags):
    expected = as_arguments(cli_error("dipole-field", flags))
    # The CLI lists the degree range of every set built into it; the Python module's build has
    # no built-in WMMHR2025 (it reads the shipped COF for model="wmmhr"), so its range text
    # lists the others: the one difference allowed.
    expected = expected.replace("wmmhr [1, 133], ", "")
    with pytest.raises(ValueError) as e:
        dipole.field(model, 2025.0, 6771.0, 0.0, 0.0, max_degree=max_degree)
    assert str(e.value) == expected and "--" not in expected  # Python's names, not the flags


@pytest.mark.parametrize("point,geodetic,message", [
    ((2025.0, 100.0, 90.0, 0.0), False, "radius_km[1]: 100.0 km outside [3485, 100000]"),
    ((1899.5, 7000.0, 90.0, 0.0), False, "time[1]: 1899.5 (decimal year) outside [1900, 2035]"),
    ((2025.0, 7000.0, 180.5, 0.0), False, "colat_deg[1]: 180.5 deg outside [0, 180]"),
    ((2025.0, 7000.0, 90.0, float("nan")), False, "elon_deg[1]: nan deg outside [-360, 360]"),
    ((2025.0, -3000.0, 90.0, 0.0), True, "altitude_km[1]: -3000.0 km outside [-2500, 100000]"),
])
def test_bad_points_name_the_argument_and_index(point, geodetic, message):
    # The ranges are dipole-field's input columns' (its --help states them).
    good = (2025.0, 7000.0, 90.0, 0.0)
    with pytest.raises(ValueError) as e:
        dipole.field("igrf", *([g, p] for g, p in zip(good, point)), geodetic=geodetic)
    assert str(e.value) == message
    with pytest.raises(ValueError, match=r"^colat_deg\[1, 0\]: 200.0 deg outside"):
        dipole.field("igrf", 2025.0, 7000.0, [[1.0], [200.0]], [0.0, 1.0])


def test_warns_after_2030_as_the_cli():
    status, _, err = run_app("dipole-field", [], "2031,7000,90,0\n")
    assert status == 0 and "extrapolated" in err
    with pytest.warns(UserWarning, match="extrapolated"):
        dipole.field("igrf", 2031.0, 7000.0, 90.0, 0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        dipole.field("igrf", 2030.0, 7000.0, 90.0, 0.0)
