"""dipole.track against dipole-track on the same states: the same numbers to the bit."""
import numpy as np
import pytest

import dipole
from conftest import run_app

MU = 3.986004418e14  # [m^3/s^2], for a plausible circular orbit only


def circular_states(n, step_s, radius_km=6878.0, inclination_deg=51.6, start="2025-06-30T22:00"):
    """A circular orbit sampled every step_s: (utc datetime64[ns], r [km], v [km/s])."""
    t = np.arange(n) * step_s
    w = np.sqrt(MU / (radius_km * 1e3) ** 3)
    inc = np.radians(inclination_deg)
    u = w * t + 0.3
    r = radius_km * np.stack([np.cos(u), np.sin(u) * np.cos(inc), np.sin(u) * np.sin(inc)], 1)
    speed = w * radius_km
    v = speed * np.stack([-np.sin(u), np.cos(u) * np.cos(inc), np.cos(u) * np.sin(inc)], 1)
    utc = np.datetime64(start, "ns") + (t * 1e9).astype(np.int64) * np.timedelta64(1, "ns")
    return utc, r, v


def ephemeris_csv(path, utc, r, v):
    """dipole-track's CSV ephemeris: repr() is the shortest round-trip text, read back by the
    tool to the very doubles given here; times with their nanoseconds."""
    with open(path, "w") as f:
        f.write("utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n")
        for t, p, q in zip(utc, r, v):
            f.write(f"{np.datetime_as_string(t, unit='ns')}Z," +
                    ",".join(repr(float(x)) for x in (*p, *q)) + "\n")


def tool(path, *flags):
    status, out, err = run_app("dipole-track", ["--ephemeris", str(path), *flags])
    assert status == 0, err
    lines = out.splitlines()
    header = lines[0].split(",")
    cells = [line.split(",") for line in lines[1:]]
    utc = [c[0] for c in cells]
    values = np.array([[float(x) for x in c[1:]] for c in cells], dtype=np.float64)
    return header, utc, values


CASES = [
    dict(frame_in="gcrf", model="igrf", frame="itrf", rate=False),
    dict(frame_in="gcrf", model="igrf", frame="orbit", rate=True),
    dict(frame_in="teme", model="igrf", frame="ned", rate=True, max_degree=8),
    dict(frame_in="itrf", model="dipole", frame="gcrf", rate=True),
    dict(frame_in="gcrf", model="wmm", frame="ned", rate=True, max_degree=12),
    dict(frame_in="eme2000", model="igrf", frame="teme", rate=True, dut1_s=-0.3,
         xp_arcsec=0.2, yp_arcsec=0.35),
]


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(str(v) for v in c.values()))
def test_the_same_bits_as_dipole_track(tmp_path, case):
    # Across 2025-07-01 00:00 UTC is no leap second, but across the decimal year's middle;
    # 120 samples at 61.25 s, fractions of a second included.
    utc, r, v = circular_states(120, 61.25)
    path = tmp_path / "states.csv"
    ephemeris_csv(path, utc, r, v)
    flags = ["--ephemeris-frame", case["frame_in"], "--model", case["model"], "--frame",
             case["frame"]]
    if case.get("rate"):
        flags.append("--rate")
    for key, flag in (("max_degree", "--max-degree"), ("dut1_s", "--dut1"),
                      ("xp_arcsec", "--xp-arcsec"), ("yp_arcsec", "--yp-arcsec")):
        if key in case:
            flags += [flag, repr(case[key])]
    header, utc_text, values = tool(path, *flags)
    got = dipole.track(utc, r, v, **case)
    assert list(got) == header
    assert np.array_equal(got["utc"], utc)
    # The tool prints microseconds; the times given are whole microseconds here.
    assert utc_text == [np.datetime_as_string(t, unit="us") + "Z" for t in utc]
    for j, name in enumerate(header[1:]):
        assert got[name].dtype == np.float64 and got[name].shape == (120,)
        assert np.array_equal(got[name], values[:, j]), name


def test_t_s_counts_the_leap_second():
    # 2016-12-31T23:59:60 was a leap second: 2 s of datetime64 across it are 3 SI seconds.
    utc = np.array(["2016-12-31T23:59:59", "2017-01-01T00:00:01"], dtype="datetime64[ns]")
    r = np.array([[7000.0, 0.0, 0.0], [7000.0, 22.5, 0.0]])
    v = np.array([[0.0, 7.5, 0.0], [0.0, 7.5, 0.0]])
    got = dipole.track(utc, r, v, frame_in="itrf")
    assert got["t_s"].tolist() == [0.0, 3.0]


def test_one_state_as_a_vector():
    utc, r, v = circular_states(1, 1.0)
    a = dipole.track(utc[0], r[0], v[0])
    b = dipole.track(utc, r, v)
    for name in b:
        assert np.array_equal(a[name], b[name])


@pytest.mark.parametrize("kwargs, message", [
    (dict(model="wmm2"), "^model: 'wmm2'"),
    (dict(frame="body2"), "^frame: 'body2'"),
    (dict(frame="body"), "^frame 'body' needs an attitude"),
    (dict(frame_in="ned"), "^frame_in: 'ned'"),
    (dict(model="dipole", max_degree=3), "^max_degree applies to igrf and wmm; allowed: with "
                                         "model igrf or model wmm"),
    (dict(max_degree=14), "^max_degree"),
    (dict(model="wmm", max_degree=13), "^max_degree 13: .*allowed: .* for WMM2025"),
    (dict(dut1_s=0.9), "^dut1_s: '0.9' is out of range"),
])
def test_bad_options_raise_the_tools_message(kwargs, message):
    utc, r, v = circular_states(3, 10.0)
    with pytest.raises(ValueError, match=message.replace("(", r"\(")) as e:
        dipole.track(utc, r, v, **kwargs)
    assert "--" not in str(e.value)  # the Python arguments' names, not the flags


def test_bad_samples_are_named():
    utc, r, v = circular_states(3, 10.0)
    bad = r.copy()
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match="sample 1: the state is not finite"):
        dipole.track(utc, bad, v)
    with pytest.raises(ValueError, match=r"utc\[2\] is NaT"):
        dipole.track(np.array([utc[0], utc[1], np.datetime64("NaT")]), r, v)
    with pytest.raises(ValueError, match=r"utc\[0\] is before 1972"):
        dipole.track(np.datetime64("1971-12-31T23:59:59", "ns"), r[0], v[0])
    with pytest.raises(ValueError, match="sample 0: decimal year 2040.* outside the igrf "
                                         "model's validity, 1900 to 2035"):
        dipole.track(np.datetime64("2040-01-01", "ns"), r[0], v[0])
    with pytest.raises(ValueError, match="one state per time"):
        dipole.track(utc, r[:2], v)
    with pytest.raises(ValueError, match=r"r_km: shape \(3, 2\)"):
        dipole.track(utc, r[:, :2], v)
