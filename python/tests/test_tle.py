"""dipole.tle_states against the sgp4 package (Vallado's C++ SGP4 in a wheel, or Debian's
python3-sgp4): an independent implementation of the same published algorithm."""
import numpy as np
import pytest

import dipole
from conftest import oracle

Satrec = oracle("sgp4.api").Satrec

SETS = {
    # ISS (the sgp4 package's own example), near-Earth SGP4
    "iss": ("1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
            "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537"),
    # Molniya 2-14 (the verification set's 08195), deep-space SDP4 with 12 h resonance
    "molniya": ("1 08195U 75081A   06176.33215444  .00000099  00000-0  11873-3 0   813",
                "2 08195  64.1586 279.0717 6877146 264.7651  20.2257  2.00491383225656"),
}


def wheel_states(line1, line2, utc):
    sat = Satrec.twoline2rv(line1, line2)  # WGS-72, improved mode: our defaults
    ns = utc.astype("datetime64[ns]").view(np.int64)
    day, in_day = np.divmod(ns, 86_400_000_000_000)
    jd = 2440587.5 + day.astype(np.float64)  # JD of 0 h UTC of each day
    fr = in_day.astype(np.float64) / 86_400e9
    err, r, v = sat.sgp4_array(jd, fr)
    assert not err.any()
    return r, v


@pytest.mark.parametrize("name", SETS)
def test_within_a_micrometre_per_km_of_the_sgp4_package(name):
    line1, line2 = SETS[name]
    epoch = np.datetime64("2008-09-20T12:25:40", "ns") if name == "iss" else np.datetime64(
        "2006-06-25T07:58:18", "ns")
    utc = epoch + (np.arange(-20, 60) * np.timedelta64(37_123_456_789, "ns") * 60)
    r, v = dipole.tle_states(line1, line2, utc)
    r_ref, v_ref = wheel_states(line1, line2, utc)
    assert r.shape == (80, 3) and r.dtype == np.float64
    # Two implementations of the same equations: positions within 1e-6 km (the project's bound
    # for SGP4 against the wheel), velocities within 1e-9 km/s (the same relative size, 1e-6 m
    # over the ~1000 s that divides a position into a velocity in the theory's units).
    assert np.max(np.abs(r - r_ref)) <= 1e-6
    assert np.max(np.abs(v - v_ref)) <= 1e-9


def test_utc_inputs():
    line1, line2 = SETS["iss"]
    utc = np.array(["2008-09-21T00:00:00", "2008-09-21T06:30:00.5"], dtype="datetime64[ns]")
    r, v = dipole.tle_states(line1, line2, utc)
    r1, _ = dipole.tle_states(line1, line2, np.datetime64("2008-09-21T06:30:00.5"))
    assert r1.shape == (3,) and np.array_equal(r1, r[1])  # a scalar time: (3,)
    r_us, _ = dipole.tle_states(line1, line2, utc.astype("datetime64[us]"))
    assert np.array_equal(r_us, r)
    r_2d, _ = dipole.tle_states(line1, line2, utc.reshape(2, 1))
    assert r_2d.shape == (2, 1, 3) and np.array_equal(r_2d[:, 0], r)
    with pytest.raises(TypeError, match="^utc: "):
        dipole.tle_states(line1, line2, ["2008-09-21T00:00:00"])  # text is not a time type


def test_lines_as_other_tools_give_them():
    # Trailing blanks, a \r from a DOS file, bytes from a socket: the same set.
    line1, line2 = SETS["iss"]
    utc = np.datetime64("2008-09-21T06:30", "ns")
    ref = dipole.tle_states(line1, line2, utc)
    for a, b in [(line1 + "  ", line2 + "\r"), (line1.encode(), line2.encode() + b"\r\n"),
                 (line1 + "\t\r\n", line2 + " ")]:
        got = dipole.tle_states(a, b, utc)
        assert np.array_equal(got[0], ref[0]) and np.array_equal(got[1], ref[1])
    three = "ISS (ZARYA)   \r\n" + line1 + " \r\n" + line2 + "  \r\n"
    (g,) = dipole.read_gp(three)
    assert g.object_name == "ISS (ZARYA)"
    assert np.array_equal(dipole.Satellite.from_gp(g).states(utc)[0], ref[0])
    (g,) = dipole.read_gp(three.encode())
    assert g.norad_cat_id == 25544


def test_bad_inputs():
    line1, line2 = SETS["iss"]
    bad_checksum = line1[:-1] + "8"
    with pytest.raises(ValueError, match="^line1, column 69: checksum does not match"):
        dipole.tle_states(bad_checksum, line2, np.datetime64("2008-09-21"))
    with pytest.raises(ValueError, match="^line2, .*line is not 69 characters long"):
        dipole.tle_states(line1, line2[:60], np.datetime64("2008-09-21"))
    with pytest.raises(ValueError, match=r"utc\[1\]: year must be on or after 1972"):
        dipole.tle_states(line1, line2, np.array(["2008-09-21", "1960-01-01"], "datetime64[ns]"))
    with pytest.raises(ValueError, match=r"utc\[0\] is NaT"):
        dipole.tle_states(line1, line2, np.array(["NaT"], "datetime64[ns]"))
    # The ISS set with a drag term B* = 0.5 / Earth radius decays within days.
    draggy = with_checksum(line1[:53] + " 50000-0" + line1[61:])
    with pytest.raises(ValueError, match=r"utc\[1\]: SGP4 error [1-6]: "):
        dipole.tle_states(draggy, line2, np.array(["2008-09-20T12:25:40", "2008-12-01"], "datetime64[ns]"))


def with_checksum(line):
    """The line with its column-69 checksum recomputed (digits summed, '-' as 1, mod 10)."""
    total = sum(int(c) if c.isdigit() else c == "-" for c in line[:68])
    return line[:68] + str(total % 10)


def test_utc_days_across_the_2005_leap_second():
    """SGP4 counts UTC days of 86400 s from the epoch (the sgp4 package's sgp4(jd, fr) too): the
    leap second at the end of 2005-12-31 adds nothing to the time since epoch."""
    line1 = with_checksum("1 99901U 05999A   05365.50000000  .00001000  00000-0  50000-4 0  9990")
    line2 = with_checksum("2 99901  51.6000 120.0000 0005000  90.0000 270.0000 15.50000000 10000")
    utc = np.array(["2005-12-31T18:00:00", "2005-12-31T23:59:59", "2006-01-01T00:00:00",
                    "2006-01-01T06:00:00", "2006-01-02T12:00:00"], dtype="datetime64[ns]")
    r, v = dipole.tle_states(line1, line2, utc)
    r_ref, v_ref = wheel_states(line1, line2, utc)
    # The bounds above; a second of SI time in the argument would move this LEO by 7.7 km.
    assert np.max(np.abs(r - r_ref)) <= 1e-6
    assert np.max(np.abs(v - v_ref)) <= 1e-9


def test_sgp4_xp_refused():
    line1, line2 = SETS["iss"]
    xp = with_checksum(line1[:62] + "4" + line1[63:])  # ephemeris type 4: SGP4-XP
    with pytest.raises(ValueError, match="column 63: EPHEMERIS_TYPE 4 is SGP4-XP"):
        dipole.tle_states(xp, line2, np.datetime64("2008-09-21"))
