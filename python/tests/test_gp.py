"""dipole.read_gp and dipole.tle_states(elements, utc): the element sets of an OMM KVN, a
CelesTrak CSV or TLEs, their fields against the sgp4 package's own OMM reader, their states
equal to dipole-track --gp's and within the SGP4 bounds of the sgp4 package's."""
import io
import math
import pathlib

import numpy as np
import pytest

import dipole
from conftest import REPO, oracle, read_csv, run_app

Satrec = oracle("sgp4.api").Satrec
omm = oracle("sgp4.omm")

DATA = REPO / "tests/data"
pytestmark = pytest.mark.skipif(not DATA.exists(), reason=f"{DATA} is not here: the repository's (scripts/test runs these)")
KVN = DATA / "gp_omm.kvn"
CSV = DATA / "gp_omm.csv"


def reference_fields():
    """The sets of gp_omm.csv (the same as gp_omm.kvn's) as the sgp4 package's reader gives them."""
    return {int(f["NORAD_CAT_ID"]): f for f in omm.parse_csv(io.StringIO(CSV.read_text()))}


def test_fields_against_the_sgp4_packages_reader():
    sets = dipole.read_gp(KVN)
    assert [g.norad_cat_id for g in sets] == [69991, 100042, 987654321, 123456]
    ref = reference_fields()
    day = 86400.0
    for g in sets:
        f = ref[g.norad_cat_id]
        assert isinstance(g, dipole.GPElements)
        assert g.object_name == f["OBJECT_NAME"] and g.object_id == f["OBJECT_ID"]
        assert g.classification_type == f["CLASSIFICATION_TYPE"]
        assert g.epoch == np.datetime64(f["EPOCH"], "ns")
        assert g.epoch.dtype == np.dtype("datetime64[ns]")
        assert g.epoch_unix_ns == np.datetime64(f["EPOCH"], "ns").astype(np.int64)
        # The unit conversions, each a product of correctly rounded factors: a few ulps.
        rel = 4 * np.finfo(float).eps
        assert math.isclose(g.mean_motion_rad_s, float(f["MEAN_MOTION"]) * 2 * math.pi / day,
                            rel_tol=rel)
        assert g.eccentricity == float(f["ECCENTRICITY"])
        for name, key in (("inclination_rad", "INCLINATION"),
                          ("ra_of_asc_node_rad", "RA_OF_ASC_NODE"),
                          ("arg_of_pericenter_rad", "ARG_OF_PERICENTER"),
                          ("mean_anomaly_rad", "MEAN_ANOMALY")):
            assert math.isclose(getattr(g, name), math.radians(float(f[key])), rel_tol=rel,
                                abs_tol=1e-300), name
        assert g.bstar_per_earth_radius == float(f["BSTAR"])
        # dn/dt is twice OMM's MEAN_MOTION_DOT (rev/day^2), d2n/dt2 six times its DDOT.
        assert math.isclose(g.mean_motion_dot_rad_s2,
                            2 * float(f["MEAN_MOTION_DOT"]) * 2 * math.pi / day**2, rel_tol=rel)
        assert math.isclose(g.mean_motion_ddot_rad_s3,
                            6 * float(f["MEAN_MOTION_DDOT"]) * 2 * math.pi / day**3, rel_tol=rel)
        assert g.element_set_no == int(f["ELEMENT_SET_NO"])
        assert g.rev_at_epoch == int(f["REV_AT_EPOCH"])
        assert g.ephemeris_type == int(f["EPHEMERIS_TYPE"])
        assert str(g.norad_cat_id) in repr(g)


def test_path_text_and_pathlike_read_the_same():
    by_path = dipole.read_gp(str(CSV))
    by_text = dipole.read_gp(CSV.read_text())
    by_pathlike = dipole.read_gp(pathlib.Path(CSV))
    assert [g.norad_cat_id for g in by_path] == [g.norad_cat_id for g in by_text]
    utc = np.datetime64("2026-07-20T00:00:00", "ns") + np.arange(3) * np.timedelta64(3600, "s")
    for a, b, c in zip(by_path, by_text, by_pathlike):
        for x, y in zip(dipole.tle_states(a, utc), dipole.tle_states(b, utc=utc)):
            assert np.array_equal(x, y)
        assert np.array_equal(dipole.tle_states(a, utc)[0], dipole.tle_states(c, utc)[0])


def test_xml_and_both_jsons_read_as_the_kvn():
    # The same four sets in every rendering (tests/data/gen_gp_omm.py): the same fields, the
    # same states, bit for bit.
    kvn = dipole.read_gp(KVN)
    utc = np.datetime64("2026-07-20T00:00:00", "ns") + np.arange(3) * np.timedelta64(3600, "s")
    for name in ("gp_omm.xml", "gp_omm_celestrak.json", "gp_omm_spacetrack.json"):
        other = dipole.read_gp(DATA / name)
        assert [g.norad_cat_id for g in other] == [g.norad_cat_id for g in kvn]
        for a, b in zip(kvn, other):
            assert a.epoch_unix_ns == b.epoch_unix_ns and a.object_id == b.object_id
            for x, y in zip(dipole.tle_states(a, utc), dipole.tle_states(b, utc)):
                assert np.array_equal(x, y)


def test_nine_digit_set_from_kvn_equals_dipole_track_gp():
    (g,) = [s for s in dipole.read_gp(KVN) if s.norad_cat_id == 987654321]
    args = ["--gp", str(KVN), "--norad", "987654321", "--states-only", "--start",
            "2026-09-01T00:00:00Z", "--stop", "2026-09-02T12:00:00Z", "--step", "3600"]
    status, out, err = run_app("dipole-track", args)
    assert status == 0, err
    lines = out.splitlines()
    utc = np.array([line.split(",")[0].rstrip("Z") for line in lines[1:]], "datetime64[ns]")
    header, rows = read_csv("\n".join([",".join(lines[0].split(",")[1:])] +
                                      [line.split(",", 1)[1] for line in lines[1:]]))
    assert header[1:4] == ["x_teme_km", "y_teme_km", "z_teme_km"] and len(utc) == 37
    r, v = dipole.tle_states(g, utc)
    # The same code and the same time since epoch: the same doubles (the CSV's shortest
    # round-trip text reads back to them).
    assert np.array_equal(r, rows[:, 1:4])
    assert np.array_equal(v, rows[:, 4:7])
    # And the sgp4 package, from its own reading of the same set (the CSV's).
    sat = Satrec()
    # The wheel's Satrec takes catalogue numbers up to 339999 (Alpha-5) only; the number takes
    # no part in the propagation.
    omm.initialize(sat, dict(reference_fields()[987654321], NORAD_CAT_ID="0"))
    tsince = (utc - g.epoch) / np.timedelta64(1, "m")
    ref = [sat.sgp4_tsince(float(t)) for t in tsince]
    assert all(e == 0 for e, _, _ in ref)
    # Two implementations of SGP4/SDP4 in doubles: the project's bounds (test_tle.py).
    assert np.max(np.abs(r - np.array([x[1] for x in ref]))) <= 1e-6
    assert np.max(np.abs(v - np.array([x[2] for x in ref]))) <= 1e-9


def test_tle_text_gives_the_lines_states():
    lines = (DATA / "gp_omm_states.csv").read_text().splitlines()
    line1, line2 = lines[0][2:], lines[1][2:]
    (g,) = dipole.read_gp("DIPOLE TEST LEO\n" + line1 + "\n" + line2 + "\n")
    assert g.norad_cat_id == 69991 and g.object_name == "DIPOLE TEST LEO"
    utc = np.datetime64("2026-01-15T12:00:00", "ns") + np.arange(-5, 5) * np.timedelta64(997, "s")
    for x, y in zip(dipole.tle_states(g, utc), dipole.tle_states(line1, line2, utc)):
        assert np.array_equal(x, y)


def test_one_line_json_and_bytes_are_texts():
    # A JSON text on one line without a final newline (as an HTTP body often is) is a text,
    # not a file name.
    text = "".join(line.strip() for line in (DATA / "gp_omm_celestrak.json").open())
    assert "\n" not in text and not text.endswith("\n")
    by_path = dipole.read_gp(DATA / "gp_omm_celestrak.json")
    for other in (dipole.read_gp(text), dipole.read_gp(text.encode()),
                  dipole.read_gp(KVN.read_bytes())):
        assert [g.norad_cat_id for g in other] == [g.norad_cat_id for g in by_path]
        assert [g.epoch_unix_ns for g in other] == [g.epoch_unix_ns for g in by_path]


def test_refusals_name_the_argument(tmp_path):
    with pytest.raises(ValueError, match=r"^path_or_text: .*absent: No such file or directory$"):
        dipole.read_gp(str(tmp_path / "absent"))
    first = KVN.read_text().split("CCSDS_OMM_VERS", 2)[1]
    with pytest.raises(ValueError, match=r"^path_or_text line \d+: object 69991: BSTAR is missing"):
        dipole.read_gp("CCSDS_OMM_VERS" + first.replace("BSTAR = 0.00005\n", ""))
    with pytest.raises(ValueError, match="NORAD_CAT_ID 69991 also at line 1"):
        dipole.read_gp("CCSDS_OMM_VERS" + first + "CCSDS_OMM_VERS" + first)
    with pytest.raises(TypeError, match=r"^path_or_text: int; allowed: a path, a str or bytes$"):
        dipole.read_gp(17)
    with pytest.raises(ValueError, match=r"^path_or_text: byte 3 is not UTF-8$"):
        dipole.read_gp(b"CCS\xffDS_OMM_VERS = 2.0\n")
    (g,) = dipole.read_gp(DATA / "gp_decaying.kvn")
    with pytest.raises(ValueError, match=r"^utc\[1\]: SGP4 error 6: "):
        dipole.tle_states(g, np.array(["2026-07-20T00:00", "2026-07-21T00:00"], "datetime64[ns]"))
    with pytest.raises(TypeError, match="utc given twice"):
        dipole.tle_states(g, np.datetime64("2026-07-20"), np.datetime64("2026-07-20"))
    with pytest.raises(TypeError, match="utc missing"):
        dipole.tle_states(g)
    with pytest.raises(TypeError, match="utc missing"):
        dipole.tle_states("1 25544U", "2 25544")
