"""The package as a numpy user meets it: shapes that broadcast, the time types of the ecosystem,
one unit (tesla), refusals that name the Python argument and index. Each trap of issue 28 that
gave wrong numbers without a word is a test here or in test_track.py / test_orbit_field.py."""
import datetime
import warnings

import numpy as np
import pytest

import dipole
from conftest import REPO, need

T0 = np.datetime64("2027-07-02T06:00:00", "ns")


def test_decimal_year_is_the_librarys_convention():
    # 2027 has 365 days; 2 July 00:00 is 182 days after 1 January 00:00 (31 + 28 + 31 + 30 +
    # 31 + 30 + 1): 2027 + 182/365, and 06:00 adds a quarter day. ppigrf's convention differs.
    assert dipole.decimal_year(np.datetime64("2027-07-02")) == 2027 + 182 / 365
    assert dipole.decimal_year(T0) == 2027 + (182 + 0.25) / 365
    # A leap year's days: 2024-03-01 is 2024 + 60/366.
    assert dipole.decimal_year(np.datetime64("2024-03-01T00:00")) == 2024 + 60 / 366
    days = np.array([["2025-01-01", "2026-01-01"]], dtype="datetime64[D]")
    assert dipole.decimal_year(days).shape == (1, 2)
    assert dipole.decimal_year(days).tolist() == [[2025.0, 2026.0]]
    with pytest.raises(TypeError, match="^times: "):
        dipole.decimal_year(2025.5)
    with pytest.raises(ValueError, match=r"^times\[1\] is NaT"):
        dipole.decimal_year(np.array(["2025-01-01", "NaT"], dtype="datetime64[s]"))


def same_instant_in_every_type():
    """T0 as each time type the package takes (aware ones in other zones)."""
    pd = pytest.importorskip("pandas")
    plus2 = datetime.timezone(datetime.timedelta(hours=2))
    out = {
        "datetime64[s]": T0.astype("datetime64[s]"),
        "datetime64[us]": T0.astype("datetime64[us]"),
        "datetime naive (UTC)": datetime.datetime(2027, 7, 2, 6, 0, 0),
        "datetime aware +02:00": datetime.datetime(2027, 7, 2, 8, 0, 0, tzinfo=plus2),
        "pandas Timestamp aware": pd.Timestamp("2027-07-02T01:00:00", tz="America/New_York")
        + pd.Timedelta(hours=1),
        "pandas DatetimeIndex aware": pd.DatetimeIndex(["2027-07-02T08:00:00"],
                                                       tz="Europe/Berlin"),
        "pandas Series aware": pd.Series(pd.DatetimeIndex(["2027-07-02T15:00:00"],
                                                          tz="Asia/Tokyo")),
        "list of datetimes": [datetime.datetime(2027, 7, 2, 6, 0, 0)],
    }
    try:
        from astropy.time import Time

        out["astropy Time (UTC)"] = Time("2027-07-02T06:00:00", scale="utc")
        out["astropy Time (TAI, converted)"] = Time("2027-07-02T06:00:37", scale="tai")
    except ImportError:
        pass
    return out


def test_every_time_type_is_the_same_instant():
    ref = dipole.decimal_year(T0)
    for name, t in same_instant_in_every_type().items():
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # no warning per element (pandas' aware times)
            got = np.ravel(dipole.decimal_year(t))
        assert got.tolist() == [ref], name


def test_field_takes_times_and_years_alike():
    by_year = dipole.field("igrf", dipole.decimal_year(T0), 6878.0, 60.0, 10.0)
    for name, t in same_instant_in_every_type().items():
        got = dipole.field("igrf", t, 6878.0, 60.0, 10.0)
        assert np.array_equal(got.reshape(-1, 4)[0], by_year), name


def test_tesla_everywhere():
    # |B| at the surface is 22 000 to 67 000 nT: 2.2e-5 to 6.7e-5 T (field read as nT would be
    # 1e9 times that). The same for every function.
    F = dipole.field("igrf", 2025.0, 6371.2, np.linspace(0, 180, 7), 0.0)[..., 3]
    assert np.all((F > 2.2e-5) & (F < 6.7e-5))
    B = dipole.orbit_field(0.0, altitude_km=100.0)
    assert 2e-5 < np.linalg.norm(B) < 7e-5
    # The gradient at the surface is tens of nT/km: ~1e-11 T/m.
    G = dipole.gradient("igrf", 2025.0, 6371.2, 60.0, 0.0)
    assert 1e-12 < np.abs(G).max() < 1e-10


def test_outputs_keep_the_broadcast_shape():
    colat = np.linspace(0.5, 179.5, 179)[:, None]
    lon = np.linspace(-180, 180, 361)[None, :]
    assert dipole.field("igrf", 2025.0, 6878.0, colat, lon).shape == (179, 361, 4)
    assert dipole.gradient("igrf", 2025.0, 6878.0, colat[:3], lon[:, :2]).shape == (3, 2, 3, 3)
    assert dipole.field("igrf", 2025.0, 6878.0, 60.0, 10.0).shape == (4,)
    times = T0 + np.arange(6).reshape(2, 3) * np.timedelta64(1, "h")
    assert dipole.field("igrf", times, 6878.0, 60.0, 10.0).shape == (2, 3, 4)
    assert dipole.orbit_field(np.zeros((2, 2)), rate=True)[1].shape == (2, 2, 3)


@pytest.mark.parametrize("call, message", [
    (lambda: dipole.field("bogus", 2025.0, 6878.0, 0.0, 0.0), "^model: 'bogus' is not a known"),
    (lambda: dipole.field("igrf", 2025.0, 6878.0, 0.0, 0.0, max_degree=14), "^max_degree"),
    (lambda: dipole.field("igrf", [2025.0, 2040.0], 6878.0, 0.0, 0.0),
     r"^time\[1\]: 2040.0 \(decimal year\) outside \[1900, 2035\]"),
    (lambda: dipole.field("igrf", np.array(["2025-01-01", "2036-01-01"], "datetime64[D]"),
                          6878.0, 0.0, 0.0),
     r"^time\[1\]: 2036-01-01T00:00:00.000000000 \(2036.0\) \(decimal year\) outside"),
    (lambda: dipole.field("wmm", 2024.0, 6878.0, 0.0, 0.0), r"^time: 2024.0 \(decimal year\)"),
    (lambda: dipole.orbit_field(0.0, r0_km=7000.0, altitude_km=500.0), "r0_km and altitude_km"),
    (lambda: dipole.orbit_field(0.0, inclination_deg=200.0), "^inclination_deg"),
    (lambda: dipole.Magnetometer(bias=[1e-6, 0.0]), r"^bias: shape \(2,\); allowed: \(3,\)"),
    (lambda: dipole.Magnetometer(noise_density=1.0), r"^noise_density: 1.0 outside \[0, 0.001\]"),
    (lambda: dipole.Magnetometer(drift=(1e-7, 0.0)), r"^drift: .*allowed: \(sigma >= 0 T, tau > 0"),
    (lambda: dipole.Magnetometer(matrix=np.eye(3) * np.nan), r"^matrix\[0, 0\]: nan is not finite"),
    (lambda: dipole.Satellite.from_tle("1 25544U", "2 25544"), "^line1, column"),
])
def test_refusals_name_the_python_argument(call, message):
    with pytest.raises(ValueError, match=message) as e:
        call()
    assert "--" not in str(e.value)  # no command-line flag


def test_wrong_types_are_type_errors():
    with pytest.raises(TypeError, match="^time: "):
        dipole.field("igrf", "2025-01-01", 6878.0, 0.0, 0.0)
    with pytest.raises(TypeError, match="^model: "):
        dipole.field(3, 2025.0, 6878.0, 0.0, 0.0)
    with pytest.raises(TypeError, match="^times: "):
        dipole.Satellite.from_tle(*ISS).states(2025.5)
    with pytest.raises(TypeError, match="^max_degree: "):
        dipole.field("igrf", 2025.0, 6878.0, 0.0, 0.0, max_degree=3.0)


ISS = ("1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
       "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537")


def test_satellite_states_shapes_and_tle_states():
    sat = dipole.Satellite.from_tle(*ISS)
    t = np.datetime64("2008-09-20T13:00", "ns") + np.arange(4).reshape(2, 2) * np.timedelta64(1, "m")
    r, v = sat.states(t)
    assert r.shape == v.shape == (2, 2, 3)
    r2, v2 = dipole.tle_states(*ISS, t)
    assert np.array_equal(r, r2) and np.array_equal(v, v2)
    assert sat.states(t[0, 0])[0].shape == (3,)


def test_a_loaded_model_is_the_built_in_one_bit_for_bit():
    # data/WMM2025.COF and data/igrf14coeffs.txt are the files the compiled-in sets are made
    # from: read at run time they give the same doubles (issue 27).
    wmm = dipole.load_model(need(REPO / "data" / "WMM2025.COF"))
    igrf = dipole.load_model(need(REPO / "data" / "igrf14coeffs.txt"))
    assert wmm.max_degree == 12 and igrf.max_degree == 13
    rng = np.random.default_rng(5)
    colat, lon = rng.uniform(0, 180, 50), rng.uniform(-180, 180, 50)
    years = rng.uniform(2025.0, 2030.0, 50)
    for built_in, loaded in (("wmm", wmm), ("igrf", igrf)):
        a = dipole.field(built_in, years, 500.0, colat, lon, geodetic=True)
        b = dipole.field(loaded, years, 500.0, colat, lon, geodetic=True)
        assert np.array_equal(a, b)
        assert np.array_equal(dipole.gradient(built_in, years, 7000.0, colat, lon),
                              dipole.gradient(loaded, years, 7000.0, colat, lon))
    with pytest.raises(ValueError, match=r"^time\[0\]: 2024.0 \(decimal year\) outside \[2025, "):
        dipole.field(wmm, [2024.0], 500.0, 0.0, 0.0)
    # The tracks take it too (test_track.py: dipole-track --model-file's bytes), in its span.
    with pytest.raises(ValueError, match=r"^times\[0\]: decimal year 2008.7.* is outside the "
                                         r"WMM2025 model's validity, 2025 to 2030"):
        dipole.Satellite.from_tle(*ISS).track(np.datetime64("2008-09-20T13:00"), model=wmm)


def test_a_high_degree_model_and_its_refusals(tmp_path):
    hr = dipole.load_model(need(REPO / "data" / "WMMHR2025.COF"))
    assert hr.max_degree == 133
    B = dipole.field(hr, 2026.0, 0.0, [10.0, 90.0], [0.0, 120.0], geodetic=True)
    assert B.shape == (2, 4) and np.all((B[:, 3] > 2e-5) & (B[:, 3] < 7e-5))
    # The gradient at degree 133 (the run-time model's, dipole/sh_model.hpp): symmetric and
    # trace-free as a potential field's is, to rounding (4 N eps of the largest entry, N = 133,
    # the synthesis' bound), and within a few per cent of IGRF-14's degree-13 tensor at 629 km
    # (the crustal terms above degree 13 are that small there).
    G = dipole.gradient(hr, 2026.0, 7000.0, 10.0, 0.0)
    scale = np.abs(G).max()
    bound = 4 * 133 * np.finfo(float).eps * scale
    assert abs(np.trace(G)) <= 3 * bound and np.abs(G - G.T).max() <= 2 * bound
    G13 = dipole.gradient("igrf", 2026.0, 7000.0, 10.0, 0.0)
    assert np.abs(G - G13).max() < 0.05 * scale and np.abs(G - G13).max() > 0
    (tmp_path / "bad.COF").write_text("    2025.0            WMM2025        11/13/2024\n1 0 x\n")
    with pytest.raises(ValueError, match="^path: .*bad.COF"):
        dipole.load_model(tmp_path / "bad.COF")


def test_load_eop():
    eop = dipole.load_eop(need(REPO / "tests" / "data" / "finals2000A_1992_2027.all"))
    assert eop.days > 12000 and eop.first_mjd == 48622
    with pytest.raises(ValueError, match="^path: "):
        dipole.load_eop(REPO / "no-such-file")
