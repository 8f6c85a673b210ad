"""leap_seconds= (a leap-second file or load_leap_seconds()'s table) against dipole-track
--leap-seconds with the same file: the fictitious leap second at the end of 2027-06-30
(tests/data/leap-seconds_fictitious_2027.list, written by gen_leap_seconds_list.py). numpy's
datetime64 cannot name 23:59:60, so the package's rows across it are the tool's without its
23:59:60 row, bit for bit, and the second it holds is counted in t_s."""
import warnings

import numpy as np
import pytest

import dipole
from conftest import REPO, need
from test_track import assert_same_bytes, cli_npy, ephemeris_csv, iso

FICTITIOUS = REPO / "tests" / "data" / "leap-seconds_fictitious_2027.list"
IERS_DAT = REPO / "tests" / "data" / "Leap_Second.dat"


def with_checksum(line):
    """The line with its column-69 checksum recomputed (digits summed, '-' as 1, mod 10)."""
    total = sum(int(c) if c.isdigit() else c == "-" for c in line[:68])
    return line[:68] + str(total % 10)


# A LEO element set of 2027-06-30 12:00 UTC, half a day before the fictitious leap second.
LEO = (with_checksum("1 99902U 27999A   27181.50000000  .00001000  00000-0  50000-4 0  9990"),
       with_checksum("2 99902  51.6000 120.0000 0005000  90.0000 270.0000 15.50000000 10000"))

ACROSS = np.array(["2027-06-30T23:59:58", "2027-06-30T23:59:59", "2027-07-01T00:00:00",
                   "2027-07-01T00:00:01"], dtype="datetime64[ns]")


def without_leap_row(rows):
    """The tool's rows without its 23:59:60 one (datetime64 holds it at 23:59:59.999999)."""
    keep = rows["utc"] != np.datetime64("2027-06-30T23:59:59.999999", "us")
    assert keep.sum() == rows.shape[0] - 1  # there was exactly one
    return rows[keep]


def fixed_states(n):
    # A point held at 6778 km on the ITRF x axis: the field there changes only with the year.
    return np.tile([6778.0, 0.0, 0.0], (n, 1)), np.zeros((n, 3))


def test_ephemeris_track_across_the_fictitious_leap_second_is_dipole_tracks(tmp_path):
    need(FICTITIOUS)
    r, v = fixed_states(4)
    ephemeris_csv(tmp_path / "eph.csv", ACROSS, r, v)
    # The tool's ephemeris has the 23:59:60 sample too (which the file's table makes valid).
    text = (tmp_path / "eph.csv").read_text().splitlines(keepends=True)
    text.insert(3, "2027-06-30T23:59:60.000000000Z,6778.0,0.0,0.0,0.0,0.0,0.0\n")
    (tmp_path / "eph.csv").write_text("".join(text))
    expected = cli_npy(tmp_path, ["--ephemeris", str(tmp_path / "eph.csv"), "--ephemeris-frame",
                                  "itrf", "--frame", "itrf", "--rate", "--leap-seconds",
                                  str(FICTITIOUS)])
    assert expected.shape == (5,)
    for leap in (FICTITIOUS, dipole.load_leap_seconds(FICTITIOUS)):
        got = dipole.Ephemeris(ACROSS, r, v, frame="itrf").track(frame="itrf", rate=True,
                                                                 leap_seconds=leap)
        assert_same_bytes(got, without_leap_row(expected))
        assert got["t_s"].tolist() == [0.0, 1.0, 3.0, 4.0]  # the leap second counted
        same = dipole.track(ACROSS, r, v, frame_in="itrf", rate=True, leap_seconds=leap)
        assert_same_bytes(same, got)
    # The built-in table has no leap second there: 3 s, not 4, and 23:59:59 is another
    # decimal year (a day of 86400 s, not 86401).
    with pytest.warns(UserWarning, match="expiry of the leap-second table"):  # 2027-06-28
        builtin = dipole.Ephemeris(ACROSS, r, v, frame="itrf").track(frame="itrf", rate=True)
    assert builtin["t_s"].tolist() == [0.0, 1.0, 2.0, 3.0]
    assert builtin["Bx_ITRF_T"][1] != got["Bx_ITRF_T"][1]


def test_satellite_track_across_the_fictitious_leap_second_is_dipole_tracks(tmp_path):
    need(FICTITIOUS)
    (tmp_path / "leo.tle").write_text("\n".join(LEO) + "\n")
    expected = cli_npy(tmp_path, ["--tle", str(tmp_path / "leo.tle"), "--start", iso(ACROSS[0]),
                                  "--stop", iso(ACROSS[-1]), "--step", "1", "--frame", "gcrf",
                                  "--leap-seconds", str(FICTITIOUS)])
    assert expected.shape == (5,)
    sat = dipole.Satellite.from_tle(*LEO)
    # Even in Unix time but not in SI seconds (the leap second between): each time its own
    # instant, which here are the tool's whole seconds from the epoch exactly.
    got = sat.track(ACROSS, frame="gcrf", leap_seconds=FICTITIOUS)
    assert_same_bytes(got, without_leap_row(expected))
    assert got["t_s"].tolist() == [0.0, 1.0, 3.0, 4.0]


def test_satellite_grid_after_the_fictitious_leap_second_is_dipole_tracks(tmp_path):
    need(FICTITIOUS)
    (tmp_path / "leo.tle").write_text("\n".join(LEO) + "\n")
    times = np.datetime64("2027-07-01T00:10:00.25", "ns") + np.arange(20) * np.timedelta64(
        7_500_000_000, "ns")
    expected = cli_npy(tmp_path, ["--tle", str(tmp_path / "leo.tle"), "--start", iso(times[0]),
                                  "--stop", iso(times[-1]), "--step", "7.5", "--frame", "gcrf",
                                  "--rate", "--leap-seconds", str(FICTITIOUS)])
    sat = dipole.Satellite.from_tle(*LEO)
    got = sat.track(times, frame="gcrf", rate=True, leap_seconds=FICTITIOUS)
    assert_same_bytes(got, expected)
    # The table moves every UTC instant's TT by a second: GCRF's precession sees it.
    with pytest.warns(UserWarning, match="expiry of the leap-second table"):
        builtin = sat.track(times, frame="gcrf", rate=True)
    assert not np.array_equal(builtin["Bx_GCRF_T"], got["Bx_GCRF_T"])


def test_decimal_year_with_the_fictitious_leap_second():
    need(FICTITIOUS)
    t = np.array(["2027-06-30T23:59:59", "2027-07-01T00:00:00"], dtype="datetime64[ns]")
    got = dipole.decimal_year(t, leap_seconds=FICTITIOUS)
    # By hand: 2027 is not a leap year; 2027-06-30 is day 180 (0-based) of 365, a day of 86401 s
    # with the leap second, of which 23:59:59 is second 86399; 07-01 00:00 is day 181 exactly.
    # Each the double nearest the value (one rounding of the division, one of the addition).
    assert got[0] == 2027 + (180 + 86399 / 86401) / 365
    assert got[1] == 2027 + 181 / 365
    # The built-in table: a day of 86400 s.
    assert dipole.decimal_year(t[0]) == 2027 + (180 + 86399 / 86400) / 365


def test_the_tables_expiry_warns_as_dipole_track():
    need(FICTITIOUS)
    table = dipole.load_leap_seconds(FICTITIOUS)
    r, v = fixed_states(2)
    utc = np.datetime64("2027-07-02", "ns") + np.arange(2) * np.timedelta64(10, "s")
    with warnings.catch_warnings():  # after the built-in table's expiry, before the file's
        warnings.simplefilter("error")
        dipole.Ephemeris(utc, r, v, frame="itrf").track(leap_seconds=table)
    with pytest.warns(UserWarning, match="the expiry of the leap-second table"):
        dipole.Ephemeris(utc, r, v, frame="itrf").track()
    assert table.steps == 29 and table.tai_minus_utc_s == 38
    assert table.format == "ietf_list" and "steps=29" in repr(table)


def test_an_iers_leap_second_dat_is_read_too():
    need(IERS_DAT)
    table = dipole.load_leap_seconds(IERS_DAT)
    assert table.format == "iers_dat"
    t = np.datetime64("2016-12-31T23:59:59", "ns")
    # 2016 is a leap year; its last day, 365 (0-based) of 366, has 86401 s (the 2016 leap second).
    assert dipole.decimal_year(t, leap_seconds=table) == 2016 + (365 + 86399 / 86401) / 366


def test_bad_leap_second_files_name_the_argument(tmp_path):
    bad = tmp_path / "bad.list"
    bad.write_text("#@ 3000000000\n2272060800 10 # 1 Jan 1972\n2287785600 12\n")
    with pytest.raises(ValueError, match=r"^path: .*bad.list"):
        dipole.load_leap_seconds(bad)
    with pytest.raises(ValueError, match=r"^path: .*bad.list"):
        dipole.decimal_year(np.datetime64("2020-01-01"), leap_seconds=str(bad))
    with pytest.raises(TypeError, match=r"^leap_seconds: int; allowed: a LeapSeconds"):
        dipole.decimal_year(np.datetime64("2020-01-01"), leap_seconds=3)
