"""Satellite.track and Ephemeris.track against dipole-track --format npy with the same options:
the very structured array np.load gives, byte for byte (dtype, names, every double)."""
import warnings

import numpy as np
import pytest

import dipole
from conftest import REPO, need, run_app

MU = 3.986004418e14  # [m^3/s^2], for a plausible circular orbit only
ISS = ("1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
       "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537")
EOP_FILE = REPO / "tests" / "data" / "finals2000A_1992_2027.all"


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


def iso(t):
    return np.datetime_as_string(t, unit="ns") + "Z"


def ephemeris_csv(path, utc, r, v):
    """dipole-track's CSV ephemeris: repr() is the shortest round-trip text, read back by the
    tool to the very doubles given here; times with their nanoseconds."""
    with open(path, "w") as f:
        f.write("utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n")
        for t, p, q in zip(utc, r, v):
            f.write(f"{iso(t)}," + ",".join(repr(float(x)) for x in (*p, *q)) + "\n")


def attitude_series(start, n, step_s, seed=3):
    """(times, unit quaternions (n, 4)) of a tumbling body, and the same as --attitude's CSV."""
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    q[:, 0] = np.abs(q[:, 0])
    times = np.datetime64(start, "ns") + np.arange(n) * np.timedelta64(int(step_s * 1e9), "ns")
    text = "utc,qw,qx,qy,qz\n" + "".join(
        f"{iso(t)}," + ",".join(repr(float(x)) for x in row) + "\n" for t, row in zip(times, q))
    return (times, q), text


def cli_npy(tmp_path, args):
    out = tmp_path / "out.npy"
    status, _, err = run_app("dipole-track", [*args, "--format", "npy", "--output", str(out)])
    assert status == 0, err
    return np.load(out)


def assert_same_bytes(got, expected):
    assert got.dtype == expected.dtype  # names, order, <M8[us] and <f8
    assert got.shape == expected.shape
    assert got.tobytes() == expected.tobytes()  # every double, bit for bit
    for name in got.dtype.names[1:]:  # and numbers, not NaN on both sides
        assert not np.isnan(got[name]).any(), name


SENSOR = dict(bias=[1e-6, -2e-6, 3e-7], matrix=[[1.01, 0.002, 0.0], [0.0, 0.99, -0.003],
                                                [0.001, 0.0, 1.0]],
              mount=[0.9238795325112867, 0.0, 0.3826834323650898, 0.0], lsb=1e-9, range=6e-5,
              seed=11)
SENSOR_FLAGS = ["--mag-bias", "1e-06,-2e-06,3e-07",
                "--mag-matrix", "1.01,0.002,0.0,0.0,0.99,-0.003,0.001,0.0,1.0",
                "--mag-mount", "0.9238795325112867,0.0,0.3826834323650898,0.0",
                "--mag-lsb", "1e-09", "--mag-range", "6e-05", "--seed", "11"]
Q = [0.5, 0.5, -0.5, 0.5]

EPHEMERIS_CASES = [
    ("gcrf", dict(frame="gcrf"), []),
    ("teme", dict(frame="teme", rate=True), ["--rate"]),
    ("itrf", dict(frame="itrf", rate=True, xp_arcsec=0.2, yp_arcsec=0.35, dut1_s=-0.3),
     ["--rate", "--xp-arcsec", "0.2", "--yp-arcsec", "0.35", "--dut1", "-0.3"]),
    ("ned", dict(frame="ned", rate=True, max_degree=8), ["--rate", "--max-degree", "8"]),
    ("orbit", dict(frame="orbit", rate=True, model="dipole"), ["--rate", "--model", "dipole"]),
    ("body-inertial", dict(frame="body", rate=True, attitude=Q),
     ["--rate", "--attitude-inertial", "0.5,0.5,-0.5,0.5"]),
    ("body-orbit-sensor", dict(frame="body", attitude="orbit", magnetometer=SENSOR),
     ["--attitude-orbit", *SENSOR_FLAGS]),
    ("ned-sensor", dict(frame="ned", rate=True, attitude=Q, magnetometer=SENSOR, model="wmm"),
     ["--rate", "--attitude-inertial", "0.5,0.5,-0.5,0.5", "--model", "wmm", *SENSOR_FLAGS]),
    ("itrf-eop", dict(frame="itrf", rate=True, eop=EOP_FILE), ["--rate", "--eop", str(EOP_FILE)]),
]


def _options(opts):
    opts = dict(opts)
    if "magnetometer" in opts:
        opts["magnetometer"] = dipole.Magnetometer(**opts["magnetometer"])
    return opts


# Every output case from GCRF states; the other input frames on two output frames.
INPUT_CASES = [("gcrf", c) for c in EPHEMERIS_CASES] + [
    (f, c) for f in ("teme", "itrf", "eme2000") for c in EPHEMERIS_CASES
    if c[0] in ("ned", "body-inertial")]


@pytest.mark.parametrize("frame_in,case", INPUT_CASES, ids=[f"{f}-{c[0]}" for f, c in INPUT_CASES])
def test_ephemeris_track_is_dipole_tracks_npy(tmp_path, frame_in, case):
    name, opts, flags = case
    if "eop" in opts:
        need(EOP_FILE)
    # Across 2025-07-01 00:00 UTC, 60 samples at 61.25 s (fractions of a second included).
    utc, r, v = circular_states(60, 61.25)
    path = tmp_path / "states.csv"
    ephemeris_csv(path, utc, r, v)
    expected = cli_npy(tmp_path, ["--ephemeris", str(path), "--ephemeris-frame", frame_in,
                                  "--frame", opts.get("frame", "ned"), *flags])
    got = dipole.Ephemeris(utc, r, v, frame=frame_in).track(**_options(opts))
    assert_same_bytes(got, expected)


def test_ephemeris_track_with_an_attitude_series(tmp_path):
    utc, r, v = circular_states(40, 30.0)
    path = tmp_path / "states.csv"
    ephemeris_csv(path, utc, r, v)
    attitude, text = attitude_series(utc[0] - np.timedelta64(5, "s"), 30, 45.0)
    (tmp_path / "q.csv").write_text(text)
    expected = cli_npy(tmp_path, ["--ephemeris", str(path), "--frame", "body", "--rate",
                                  "--attitude", str(tmp_path / "q.csv"), *SENSOR_FLAGS])
    got = dipole.Ephemeris(utc, r, v, frame="gcrf").track(
        frame="body", rate=True, attitude=attitude, magnetometer=dipole.Magnetometer(**SENSOR))
    assert_same_bytes(got, expected)


SAT_CASES = [
    ("ned", dict(frame="ned"), ["--frame", "ned"]),
    ("gcrf-rate", dict(frame="gcrf", rate=True), ["--frame", "gcrf", "--rate"]),
    ("teme-rate", dict(frame="teme", rate=True), ["--frame", "teme", "--rate"]),
    ("itrf-eop", dict(frame="itrf", rate=True, eop=str(EOP_FILE)),
     ["--frame", "itrf", "--rate", "--eop", str(EOP_FILE)]),
    ("orbit-wmm", dict(frame="orbit", rate=True, model="dipole"),
     ["--frame", "orbit", "--rate", "--model", "dipole"]),
    ("body-noise", dict(frame="body", rate=True, attitude="orbit",
                        magnetometer=dict(SENSOR, noise_density=2e-9, drift=(5e-8, 900.0))),
     ["--frame", "body", "--rate", "--attitude-orbit", *SENSOR_FLAGS, "--mag-noise", "2e-09",
      "--mag-drift", "5e-08,900.0"]),
]


@pytest.mark.parametrize("name,opts,flags", SAT_CASES, ids=[c[0] for c in SAT_CASES])
def test_satellite_track_is_dipole_tracks_npy(tmp_path, name, opts, flags):
    if "eop" in opts:
        need(EOP_FILE)
    # A grid from 31.5 s after an instant off the epoch's, every 7.25 s: --start, --step.
    (tmp_path / "iss.tle").write_text("ISS (ZARYA)\n" + "\n".join(ISS) + "\n")
    start = np.datetime64("2008-09-20T13:00:31.5", "ns")
    times = start + np.arange(50) * np.timedelta64(7_250_000_000, "ns")
    expected = cli_npy(tmp_path, ["--tle", str(tmp_path / "iss.tle"), "--start", iso(times[0]),
                                  "--stop", iso(times[-1]), "--step", "7.25", *flags])
    sat = dipole.Satellite.from_tle(*ISS)
    got = sat.track(times, **_options(opts))
    assert_same_bytes(got, expected)


def test_satellite_from_gp_with_an_attitude_series_is_dipole_track_gp(tmp_path):
    (tmp_path / "iss.tle").write_text("\n".join(ISS) + "\n")
    times = np.datetime64("2008-09-20T14:00", "ns") + np.arange(30) * np.timedelta64(20, "s")
    attitude, text = attitude_series(times[0], 12, 60.0)
    (tmp_path / "q.csv").write_text(text)
    expected = cli_npy(tmp_path, ["--gp", str(tmp_path / "iss.tle"), "--start", iso(times[0]),
                                  "--stop", iso(times[-1]), "--step", "20", "--frame", "ned",
                                  "--attitude", str(tmp_path / "q.csv"), *SENSOR_FLAGS,
                                  "--mag-noise", "1e-09"])
    sat = dipole.Satellite.from_gp(dipole.read_gp(tmp_path / "iss.tle")[0])
    got = sat.track(times, frame="ned", attitude=attitude,
                    magnetometer=dipole.Magnetometer(**SENSOR, noise_density=1e-9))
    assert_same_bytes(got, expected)


def test_irregular_times_are_each_their_own_instant():
    sat = dipole.Satellite.from_tle(*ISS)
    times = np.array(["2008-09-20T13:00:00.25", "2008-09-20T13:00:03", "2008-09-20T13:01:10"],
                     dtype="datetime64[ns]")
    rows = sat.track(times, rate=True)
    for k, t in enumerate(times):
        one = sat.track(t, rate=True)
        assert one.shape == (1,)
        for name in rows.dtype.names:
            if name != "t_s":
                assert np.array_equal(one[name][0], rows[name][k]), name
    assert rows["t_s"][0] == 0.0


def test_frames_must_be_named_and_positions_be_km():
    utc, r, v = circular_states(3, 10.0)
    with pytest.raises(TypeError, match="frame"):
        dipole.Ephemeris(utc, r, v)  # the trap: TEME states read as GCRF without a word
    with pytest.raises(TypeError, match="frame_in"):
        dipole.track(utc, r, v)
    with pytest.raises(ValueError, match=r"^frame: 'ned'; allowed: one of gcrf, eme2000, teme"):
        dipole.Ephemeris(utc, r, v, frame="ned")
    with pytest.raises(ValueError, match=r"^r_km\[0\]: \|r\| = 6878000.0 km outside "
                                         r"\[3485, 100000\] \(positions in km\)"):
        dipole.Ephemeris(utc, r * 1000, v * 1000, frame="gcrf")  # metres


def test_t_s_counts_the_leap_second():
    # 2016-12-31T23:59:60 was a leap second: 2 s of datetime64 across it are 3 SI seconds.
    utc = np.array(["2016-12-31T23:59:59", "2017-01-01T00:00:01"], dtype="datetime64[ns]")
    r = np.array([[7000.0, 0.0, 0.0], [7000.0, 22.5, 0.0]])
    v = np.array([[0.0, 7.5, 0.0], [0.0, 7.5, 0.0]])
    got = dipole.track(utc, r, v, frame_in="itrf")
    assert got["t_s"].tolist() == [0.0, 3.0]


def test_tables_go_into_pandas_as_they_are():
    pd = pytest.importorskip("pandas")
    utc, r, v = circular_states(4, 10.0)
    rows = dipole.Ephemeris(utc, r, v, frame="gcrf").track(rate=True)
    frame = pd.DataFrame(rows)
    assert list(frame.columns) == list(rows.dtype.names)
    assert np.array_equal(frame["BN_T"].to_numpy(), rows["BN_T"])


@pytest.mark.parametrize("kwargs, message", [
    (dict(model="wmm2"), "^model: 'wmm2'"),
    (dict(frame="body2"), "^frame: 'body2'"),
    (dict(frame="body"), "^frame 'body' needs an attitude"),
    (dict(model="dipole", max_degree=3), "^max_degree applies to igrf and wmm; allowed: with "
                                         "model igrf or model wmm"),
    (dict(max_degree=14), "^max_degree"),
    (dict(model="wmm", max_degree=13), "^max_degree 13: .*allowed: .* for WMM2025"),
    (dict(dut1_s=0.9), "^dut1_s: '0.9' is out of range"),
    (dict(eop=EOP_FILE, dut1_s=0.1), "^eop and dut1_s: allowed: one of them"),
    (dict(attitude=[1.0, 0.1, 0.0, 0.0]), "^attitude: the quaternion's norm is"),
    (dict(magnetometer=dipole.Magnetometer(bias=[1e-6, 0, 0])), "^magnetometer needs an attitude"),
    (dict(attitude="orbit", magnetometer=dipole.Magnetometer(noise_density=1e-9)),
     "^magnetometer.noise_density needs evenly spaced times"),
    (dict(attitude="orbit", magnetometer=dipole.Magnetometer(mount=[1.0, 0.1, 0.0, 0.0])),
     "^magnetometer.mount: "),
])
def test_bad_options_name_the_arguments(kwargs, message):
    utc, r, v = circular_states(3, 10.0)
    with pytest.raises(ValueError, match=message.replace("(", r"\(")) as e:
        dipole.Ephemeris(utc, r, v, frame="gcrf").track(**kwargs)
    assert "--" not in str(e.value)  # the Python arguments' names, not the flags


def test_bad_samples_are_named():
    need(EOP_FILE)
    utc, r, v = circular_states(3, 10.0)
    bad = r.copy()
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match=r"^r_km\[1\]: \|r\| = nan km outside"):
        dipole.Ephemeris(utc, bad, v, frame="gcrf")
    with pytest.raises(ValueError, match=r"^times\[2\] is NaT"):
        dipole.Ephemeris(np.array([utc[0], utc[1], np.datetime64("NaT")]), r, v, frame="gcrf").track()
    with pytest.raises(ValueError, match=r"^times\[0\] is before 1972"):
        dipole.Ephemeris(np.datetime64("1971-12-31T23:59:59", "ns"), r[0], v[0], frame="gcrf").track()
    with pytest.raises(ValueError, match=r"^times\[0\]: decimal year 2040.* outside the igrf "
                                         "model's validity, 1900 to 2035"):
        dipole.Ephemeris(np.datetime64("2040-01-01", "ns"), r[0], v[0], frame="gcrf").track()
    with pytest.raises(ValueError, match=r"^times\[0\]: .* is outside its Earth-orientation series"):
        dipole.Ephemeris(np.datetime64("2030-01-01", "ns"), r[0], v[0], frame="gcrf").track(eop=EOP_FILE)
    with pytest.raises(ValueError, match=r"^r_km: shape \(2, 3\); allowed: \(3, 3\)"):
        dipole.Ephemeris(utc, r[:2], v, frame="gcrf")
    with pytest.raises(ValueError, match=r"^times\[1\]: not after times\[0\]"):
        dipole.Ephemeris(utc[[0, 0, 1]], r, v, frame="gcrf").track()


def test_predicted_eop_values_are_reported():
    need(EOP_FILE)
    # The file's values are predictions from 2026-12-04 (tests/data/PROVENANCE.md).
    utc, r, v = circular_states(2, 10.0, start="2027-01-10T00:00")
    with pytest.warns(UserWarning, match="predicted values"):
        dipole.Ephemeris(utc, r, v, frame="gcrf").track(eop=dipole.load_eop(EOP_FILE))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        dipole.Ephemeris(utc - np.timedelta64(400, "D"), r, v, frame="gcrf").track(eop=EOP_FILE)


def test_times_after_the_leap_second_tables_expiry_warn():
    # The built-in table expires 2027-06-28 (IERS Bulletin C 72): dipole-track warns, so do we.
    utc, r, v = circular_states(2, 10.0, start="2027-08-01T00:00")
    with pytest.warns(UserWarning, match="2027-08-01 is on or after 2027-06-28, the expiry of "
                                         "the leap-second table"):
        dipole.Ephemeris(utc, r, v, frame="gcrf").track()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        dipole.Ephemeris(utc - np.timedelta64(60, "D"), r, v, frame="gcrf").track()


# Issue 27: model= a loaded Model (dipole-track --model-file FILE) or "wmmhr" (the package's
# data/WMMHR2025.COF): the CLI's rows, byte for byte, at degree 133 and for a file that takes
# the built-in series' path.
HR_COF = REPO / "data" / "WMMHR2025.COF"
IGRF_TABLE = REPO / "data" / "igrf14coeffs.txt"
FILE_CASES = [
    ("ned", dict(frame="ned"), ["--frame", "ned"]),
    ("itrf-rate", dict(frame="itrf", rate=True), ["--frame", "itrf", "--rate"]),
    ("gcrf-rate-degree-40", dict(frame="gcrf", rate=True, max_degree=40),
     ["--frame", "gcrf", "--rate", "--max-degree", "40"]),
    ("body-sensor", dict(frame="body", rate=True, attitude=Q, magnetometer=SENSOR),
     ["--frame", "body", "--rate", "--attitude-inertial", "0.5,0.5,-0.5,0.5", *SENSOR_FLAGS]),
]


@pytest.mark.parametrize("word", [False, True], ids=["load_model", "wmmhr"])
@pytest.mark.parametrize("name,opts,flags", FILE_CASES, ids=[c[0] for c in FILE_CASES])
def test_ephemeris_track_of_a_degree_133_model_is_dipole_track_model_file(tmp_path, name, opts,
                                                                          flags, word):
    path = need(HR_COF)
    utc, r, v = circular_states(25, 97.5, radius_km=6771.0, start="2027-03-01T05:00")
    states = tmp_path / "states.csv"
    ephemeris_csv(states, utc, r, v)
    expected = cli_npy(tmp_path, ["--ephemeris", str(states), "--model-file", str(path), *flags])
    model = "wmmhr" if word else dipole.load_model(path)
    got = dipole.Ephemeris(utc, r, v, frame="gcrf").track(model=model, **_options(opts))
    assert_same_bytes(got, expected)
    if name == "ned":  # and dipole.track, the same call
        assert_same_bytes(dipole.track(utc, r, v, frame_in="gcrf", model=model, frame="ned"),
                          expected)


@pytest.mark.parametrize("flags,opts", [(["--frame", "ned"], dict(frame="ned")),
                                         (["--rate", "--frame", "orbit"],
                                          dict(rate=True, frame="orbit"))], ids=["ned", "orbit-rate"])
def test_satellite_track_of_wmmhr_is_dipole_track_model_file(tmp_path, flags, opts):
    path = need(HR_COF)
    (tmp_path / "iss.tle").write_text("ISS (ZARYA)\n" + "\n".join(ISS) + "\n")
    start = np.datetime64("2026-01-01T00:00:00.5", "ns")
    times = start + np.arange(30) * np.timedelta64(10_500_000_000, "ns")
    expected = cli_npy(tmp_path, ["--tle", str(tmp_path / "iss.tle"), "--start", iso(times[0]),
                                  "--stop", iso(times[-1]), "--step", "10.5",
                                  "--model-file", str(path), *flags])
    got = dipole.Satellite.from_tle(*ISS).track(times, model=dipole.load_model(path), **opts)
    assert_same_bytes(got, expected)
    # Not the degree-12 WMM2025: the crustal field is in the rows.
    wmm = dipole.Satellite.from_tle(*ISS).track(times, model="wmm", **opts)
    assert not np.array_equal(got["B_T"], wmm["B_T"])


def test_track_of_a_built_in_sets_file_is_the_built_in_model(tmp_path):
    # IGRF-14's own table read at run time takes the series' path: the built-in bytes.
    path = need(IGRF_TABLE)
    utc, r, v = circular_states(20, 61.25)
    eph = dipole.Ephemeris(utc, r, v, frame="gcrf")
    got = eph.track(model=dipole.load_model(path), frame="ned", rate=True, max_degree=9)
    assert_same_bytes(got, eph.track(model="igrf", frame="ned", rate=True, max_degree=9))
    states = tmp_path / "states.csv"
    ephemeris_csv(states, utc, r, v)
    assert_same_bytes(got, cli_npy(tmp_path, ["--ephemeris", str(states), "--frame", "ned",
                                              "--rate", "--max-degree", "9", "--model-file",
                                              str(path)]))


def test_track_of_a_loaded_model_refuses_by_argument():
    path = need(HR_COF)
    hr = dipole.load_model(path)
    utc, r, v = circular_states(3, 10.0, start="2027-03-01T05:00")
    eph = dipole.Ephemeris(utc, r, v, frame="gcrf")
    with pytest.raises(ValueError, match=r"^max_degree 134: .*allowed: \[1, 133\] for WMMHR2025"):
        eph.track(model=hr, max_degree=134)
    early = dipole.Ephemeris(*circular_states(3, 10.0, start="2024-12-31T23:00")[0:3],
                             frame="gcrf")
    with pytest.raises(ValueError, match=r"^times\[0\]: decimal year 2024.99.* is outside the "
                                         r"WMMHR2025 model's validity, 2025 to 2030"):
        early.track(model="wmmhr")
    with pytest.raises(TypeError, match=r"^model: int; allowed: .*a Model from load_model"):
        eph.track(model=3)
