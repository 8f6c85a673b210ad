"""dipole.orbit_field against dipole-csv: the same flags give the same doubles."""
import datetime

import numpy as np
import pytest

import dipole
from conftest import as_arguments, cli_error, read_csv, run_app

# (Python keyword arguments, the same as dipole-csv flags)
CASES = [
    ({}, []),
    ({"n": 5, "inclination_deg": 70.5, "altitude_km": 500, "tilt_deg": 11.2, "raan_deg": 30,
      "arg_lat_deg": 10, "gmst_deg": 40, "pole_lon_deg": -70.25},
     ["--n", "5", "--inclination-deg", "70.5", "--altitude-km", "500", "--tilt-deg", "11.2",
      "--raan-deg", "30", "--arg-lat-deg", "10", "--gmst-deg", "40", "--pole-lon-deg", "-70.25"]),
    ({"r0_km": 7000, "moment": 7.9e15, "mu": 3.986e14, "earth_rate": 7.3e-5},
     ["--r0-km", "7000", "--moment", "7.9e15", "--mu", "3.986e14", "--earth-rate", "7.3e-5"]),
]
FRAMES = [("orbit", False), ("orbit", True), ("eci", False), ("eci", True), ("ecef", False),
          ("ecef", True)]


@pytest.mark.parametrize("kwargs,flags", CASES)
@pytest.mark.parametrize("frame,rate", FRAMES)
def test_same_doubles_as_dipole_csv(kwargs, flags, frame, rate):
    args = [*flags, "--frame", frame, "--samples", "40", "--dt", "37.5", "--t0", "-100"]
    status, out, err = run_app("dipole-csv", args + (["--rate"] if rate else []))
    assert status == 0, err
    header, rows = read_csv(out)
    t = rows[:, 0]
    got = dipole.orbit_field(t, frame=frame, rate=rate, **kwargs)
    if rate:
        field, field_rate = got
        assert np.array_equal(field_rate, rows[:, 7:10])  # bit-identical
    else:
        field = got
    assert field.shape == (40, 3) and field.dtype == np.float64
    assert np.array_equal(field, rows[:, 1:4])  # bit-identical
    assert header[1].startswith("Hx")


def test_inputs_lists_scalars_float32():
    t64 = np.array([0.0, 12.5, 1000.0])
    ref = dipole.orbit_field(t64)
    assert np.array_equal(dipole.orbit_field([0, 12.5, 1000]), ref)
    assert np.array_equal(dipole.orbit_field(12.5), ref[1])  # a scalar: (3,)
    assert dipole.orbit_field(np.zeros((2, 5))).shape == (2, 5, 3)  # no flattening
    t32 = np.array([0.1, 7.3], dtype=np.float32)
    got = dipole.orbit_field(t32)
    assert got.dtype == np.float64
    assert np.array_equal(got, dipole.orbit_field(t32.astype(np.float64)))
    assert dipole.orbit_field(np.array([])).shape == (0, 3)


@pytest.mark.parametrize("kwargs,flags", [
    ({"r0_km": 7000, "altitude_km": 500}, ["--r0-km", "7000", "--altitude-km", "500"]),
    ({"frame": "gcrf"}, ["--frame", "gcrf"]),
    ({"n": 10**6}, ["--n", "1000000"]),
    ({"moment": 1e-300, "mu": 1e-300}, ["--moment", "1e-300", "--mu", "1e-300"]),
])
def test_bad_parameters_raise_the_cli_message(kwargs, flags):
    expected = as_arguments(cli_error("dipole-csv", [*flags, "--samples", "1"]))
    with pytest.raises(ValueError) as e:
        dipole.orbit_field([0.0], **kwargs)
    assert str(e.value) == expected and "--" not in expected  # Python's names, not the flags


@pytest.mark.parametrize("kwargs,flags,message", [
    # The request holds radians and metres: its range, and the value, are stated in them
    # (200 deg = 10 pi / 9 = 3.4906585..., 360.5 deg = 6.2919119..., 360 deg = 2 pi).
    ({"inclination_deg": 200}, ["--inclination-deg", "200"],
     r"^inclination_deg: '3\.49065850398865\d*' is out of range; "
     r"allowed: 0 <= X <= 3\.14159265358979\d* \(rad\)$"),
    ({"tilt_deg": float("nan")}, ["--tilt-deg", "nan"],
     r"^tilt_deg: 'nan' is not a finite number; allowed: 0 <= X <= 3\.14159265358979\d* \(rad\)$"),
    ({"raan_deg": -360.5}, ["--raan-deg=-360.5"],
     r"^raan_deg: '-6\.29191195\d*' is out of range; "
     r"allowed: -6\.28318530717958\d* <= X <= 6\.28318530717958\d* \(rad\)$"),
    ({"altitude_km": 0}, ["--altitude-km", "0"],
     r"^altitude_km: '0' is out of range; allowed: 0 < X <= 1e\+10 \(m above 6378140 m\)$"),
])
def test_bad_values_in_degrees_or_km_are_named_by_argument(kwargs, flags, message):
    # The command line refuses them too, in its own units; Python's request refuses them in SI,
    # naming the argument.
    assert cli_error("dipole-csv", [*flags, "--samples", "1"]).startswith(flags[0].split("=")[0])
    with pytest.raises(ValueError, match=message) as e:
        dipole.orbit_field([0.0], **kwargs)
    assert "--" not in str(e.value)


def test_bad_times():
    with pytest.raises(ValueError, match=r"^t_s\[1\]: 2000000000.0 s outside \[-1e\+09, 1e\+09\]"):
        dipole.orbit_field([0.0, 2e9])
    with pytest.raises(ValueError, match=r"^t_s\[0, 1\]: nan s outside"):
        dipole.orbit_field([[0.0, float("nan")]])


def test_durations_are_converted_by_their_unit():
    # 90 minutes are 5400 s, not 90 s (the trap: timedelta64's integer read as seconds).
    ref = dipole.orbit_field(5400.0)
    assert np.array_equal(dipole.orbit_field(np.timedelta64(90, "m")), ref)
    assert not np.array_equal(dipole.orbit_field(90.0), ref)
    assert np.array_equal(dipole.orbit_field(datetime.timedelta(minutes=90)), ref)
    ns = np.array([1, 1_500_000_001, -7], dtype="timedelta64[ns]")
    # Whole nanoseconds over 1e9, each rounded once (exact integers in a double here).
    assert np.array_equal(dipole.orbit_field(ns), dipole.orbit_field(np.array([1, 1500000001, -7]) / 1e9))
    pd = pytest.importorskip("pandas")
    assert np.array_equal(dipole.orbit_field(pd.to_timedelta([90], unit="min")), ref[None])
    with pytest.raises(TypeError, match="^t_s: a time"):
        dipole.orbit_field(np.datetime64("2025-01-01"))  # was read as 20089 s
    with pytest.raises(TypeError, match=r"^t_s: timedelta64\[M\] has no fixed length"):
        dipole.orbit_field(np.timedelta64(1, "M"))
