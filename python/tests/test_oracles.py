"""The Python package against independent oracles, not against the apps (which share its
row-filling code): ppigrf (IGRF-14 in pure Python), pygeomag (WMM2025 in pure Python), pyerfa
(ERFA: GCRF -> ITRF, WGS84 geodetic coordinates) and the sgp4 package (test_tle.py)."""
import datetime

import numpy as np
import pytest

import dipole
from conftest import oracle

erfa = oracle("erfa")
ppigrf = oracle("ppigrf")

# IGRF-14's epochs: at an epoch, every implementation's decimal-year convention gives the
# epoch's own coefficients, so the comparison is of the syntheses alone.
EPOCHS = [2000, 2010, 2020, 2025]


def ppigrf_gc(year, r_km, colat_deg, elon_deg):
    """(X north, Y east, Z down) [nT], geocentric, from ppigrf at 1 January of year."""
    br, bt, bp = ppigrf.igrf_gc(r_km, colat_deg, elon_deg, datetime.datetime(year, 1, 1))
    return np.stack([-np.ravel(bt), np.ravel(bp), -np.ravel(br)], axis=1)


def ppigrf_gd(year, h_km, lat_deg, elon_deg):
    """(X north, Y east, Z down) [nT], geodetic, from ppigrf at 1 January of year."""
    be, bn, bu = ppigrf.igrf(elon_deg, lat_deg, h_km, datetime.datetime(year, 1, 1))
    return np.stack([np.ravel(bn), np.ravel(be), -np.ravel(bu)], axis=1)


def points(seed, count, geodetic):
    rng = np.random.default_rng(seed)
    second = rng.uniform(0.0, 2000.0, count) if geodetic else rng.uniform(6371.2, 42000.0, count)
    colat = rng.uniform(0.5, 179.5, count)
    lon = rng.uniform(-180.0, 180.0, count)
    return second, colat, lon


# Two double-precision syntheses of the same 195 coefficients: each term rounds to a few ulps of
# the largest (|B| <= 65000 nT at the surface), and the sums differ by at most ~200 terms x 4
# ulps: 200 x 4 x 1.1e-16 x 65000 nT = 6e-9 nT. 1e-8 nT, plus ppigrf's 1e-9 km step in nothing:
# the inputs are the same doubles.
@pytest.mark.parametrize("year", EPOCHS)
def test_field_geocentric_against_ppigrf(year):
    r, colat, lon = points(year, 200, geodetic=False)
    ours = dipole.field("igrf", float(year), r, colat, lon) * 1e9
    want = ppigrf_gc(year, r, colat, lon)
    assert ours.shape == (200, 4)
    assert np.max(np.abs(ours[:, :3] - want)) <= 1e-8
    assert np.max(np.abs(ours[:, 3] - np.linalg.norm(want, axis=1))) <= 1e-8


# Geodetic inputs: ppigrf converts geodetic to geocentric itself (its own WGS84 constants and
# formulas), then turns the components by an angle it takes as psi ~ sin(psi) (ppigrf's
# geod2geoc), psi the geodetic-geocentric latitude difference, <= 3.4e-3 rad: that costs
# |B| psi^3 / 6 <= 6.5e-9 |B|, 4.3e-4 nT at 65000 nT. Bound: 6.5e-9 |B| + the synthesis' 1e-8 nT.
@pytest.mark.parametrize("year", EPOCHS)
def test_field_geodetic_against_ppigrf(year):
    h, colat, lon = points(year + 1, 200, geodetic=True)
    ours = dipole.field("igrf", float(year), h, colat, lon, geodetic=True) * 1e9
    want = ppigrf_gd(year, h, 90.0 - colat, lon)
    bound = 6.5e-9 * ours[:, 3:4] + 1e-8
    assert np.all(np.abs(ours[:, :3] - want) <= bound)
    # A rotation by the whole psi (geocentric components taken as geodetic) would miss by up to
    # psi |B| = 3.4e-3 |B|: the bound sees it.
    assert np.max(np.abs(dipole.field("igrf", float(year), h + 6371.2, colat, lon)[:, :3] * 1e9
                         - want) - bound) > 1.0


def test_field_dipole_is_ppigrf_degree_one():
    # ppigrf has no truncation: the degree-1 field from its own coefficients (g10, g11, h11 of
    # 2020) by the textbook dipole formula: B_r = 2 (a/r)^3 (g10 cos t + (g11 cos p + h11 sin p)
    # sin t), B_t = (a/r)^3 (g10 sin t - (g11 cos p + h11 sin p) cos t), B_p = (a/r)^3 (g11 sin p
    # - h11 cos p), with the published coefficients (data/igrf14coeffs.txt, IAGA 2024).
    r, colat, lon = points(7, 100, geodetic=False)
    g10, g11, h11 = -29403.41, -1451.37, 4653.35  # IGRF-14's 2020.0 column [nT]
    a = 6371.2
    t, p = np.radians(colat), np.radians(lon)
    k = (a / r) ** 3
    horizontal = g11 * np.cos(p) + h11 * np.sin(p)
    br = 2 * k * (g10 * np.cos(t) + horizontal * np.sin(t))
    bt = k * (g10 * np.sin(t) - horizontal * np.cos(t))
    bp = k * (g11 * np.sin(p) - h11 * np.cos(p))
    want = np.stack([-bt, bp, -br], axis=1)
    ours = dipole.field("dipole", 2020.0, r, colat, lon) * 1e9
    # Three terms, a few ulps of 30000 nT each: 1e-10 nT.
    assert np.max(np.abs(ours[:, :3] - want)) <= 1e-9
    # And ppigrf's full field differs from the dipole by the higher degrees (tens of percent at
    # the surface): the model word is not ignored.
    assert np.max(np.abs(ppigrf_gc(2020, r, colat, lon) - want)) > 100.0


def test_field_wmm_against_pygeomag():
    pygeomag = pytest.importorskip("pygeomag")
    import os
    here = os.path.dirname(pygeomag.__file__)
    cof = os.path.join(here, "wmm", "WMM_2025.COF")
    if not os.path.isfile(cof):
        pytest.fail(f"pygeomag has no WMM2025 table ({cof}); install pygeomag >= 1.1")
    gm = pygeomag.GeoMag(coefficients_file=cof)
    h, colat, lon = points(2025, 60, geodetic=True)
    years = np.linspace(2025.0, 2029.9, h.size)
    ours = dipole.field("wmm", years, h, colat, lon, geodetic=True) * 1e9
    want = np.array([[res.x, res.y, res.z] for res in (
        gm.calculate(glat=90.0 - c, glon=lo, alt=a, time=y, allow_date_outside_lifespan=False)
        for a, c, lo, y in zip(h, colat, lon, years))])
    # pygeomag follows NOAA's reference code in double precision with the same 12-degree table
    # and decimal year, but returns X, Y, Z rebuilt from F, D and I in degrees (each a few ulps
    # of its own rounding): 1e-10 |B| (measured 2.5e-11 |B|).
    assert np.all(np.abs(ours[:, :3] - want) <= 1e-10 * ours[:, 3:4])


# ---- dipole.track against ERFA (pyerfa) and ppigrf ------------------------------------------

def gcrf_states(count, step_s):
    mu = 398600.4418
    a, inc = 6878.0, np.radians(97.4)
    n = np.sqrt(mu / a**3)
    u = n * np.arange(count) * step_s + 0.7
    r = a * np.stack([np.cos(u), np.sin(u) * np.cos(inc), np.sin(u) * np.sin(inc)], axis=1)
    v = a * n * np.stack([-np.sin(u), np.cos(u) * np.cos(inc), np.cos(u) * np.sin(inc)], axis=1)
    return r, v


def erfa_itrf(utc, r_km):
    """ITRF positions [km] of GCRF positions at UTC times (dUT1 = 0, no polar motion):
    eraC2t06a (IAU 2006/2000A) at TT and UT1 from eraUtctai/eraTaitt/eraUtcut1."""
    out = []
    for t, r in zip(utc, r_km):
        s = np.datetime_as_string(t, unit="us")
        date, clock = s.split("T")
        y, mo, d = (int(x) for x in date.split("-"))
        hh, mm, ss = clock.split(":")
        u1, u2 = erfa.dtf2d("UTC", y, mo, d, int(hh), int(mm), float(ss))
        tai1, tai2 = erfa.utctai(u1, u2)
        tt1, tt2 = erfa.taitt(tai1, tai2)
        ut11, ut12 = erfa.utcut1(u1, u2, 0.0)
        out.append(erfa.c2t06a(tt1, tt2, ut11, ut12, 0.0, 0.0) @ r)
    return np.array(out)


# ITRF: our IAU 2006/2000B against ERFA's 2000A, <= 1.01 mas = 4.9e-9 rad: 3.4 cm at 6878 km,
# 5e-5 km. Geodetic: eraGc2gd (WGS84) of our own ITRF column, exact to rounding: 1e-11 deg and
# 1e-9 km (a few ulps of 7000 km). The field: ppigrf at the geodetic point ERFA gives, at the
# epoch 2020.0 (the samples span 2 minutes: at most 80 nT/yr x 4e-6 yr = 3e-4 nT of secular
# change), moved by 3.4 cm (3 |B| / r x 0.034 m = 2e-4 nT at 45000 nT): 1e-3 nT.
def test_track_against_erfa_and_ppigrf():
    utc = np.datetime64("2020-01-01T00:00:00", "ns") + np.arange(25) * np.timedelta64(5, "s")
    r, v = gcrf_states(25, 5.0)
    out = dipole.track(utc, r, v, frame_in="gcrf", frame="ned")
    itrf = np.stack([out["x_itrf_km"], out["y_itrf_km"], out["z_itrf_km"]], axis=1)
    assert np.max(np.abs(itrf - erfa_itrf(utc, r))) <= 5e-5
    lon, lat, h = erfa.gc2gd(1, itrf * 1000.0)  # 1 = WGS84
    assert np.max(np.abs(out["lat_deg"] - np.degrees(lat))) <= 1e-11
    assert np.max(np.abs(out["lon_deg"] - np.degrees(lon))) <= 1e-11
    assert np.max(np.abs(out["alt_km"] - h / 1000.0)) <= 1e-9
    want = ppigrf_gd(2020, h / 1000.0, np.degrees(lat), np.degrees(lon))
    ours = np.stack([out["BN_T"], out["BE_T"], out["BD_T"]], axis=1) * 1e9
    assert np.max(np.abs(ours - want)) <= 1e-3


def test_track_eme2000_frame_bias_against_erfa():
    # EME2000 = B GCRF with B the IAU 2006 frame bias (eraBp06's rb): the same orbit given in
    # EME2000 lands on ERFA's ITRF positions of the GCRF states (bound as above, 5e-5 km),
    # while the bias itself moves them by more than 1.5e-4 km.
    utc = np.datetime64("2024-05-17T06:00:00", "ns") + np.arange(30) * np.timedelta64(60, "s")
    r, v = gcrf_states(30, 60.0)
    rb, _, _ = erfa.bp06(2451545.0, 0.0)
    out = dipole.track(utc, r @ rb.T, v @ rb.T, frame_in="eme2000")
    itrf = np.stack([out["x_itrf_km"], out["y_itrf_km"], out["z_itrf_km"]], axis=1)
    want = erfa_itrf(utc, r)
    assert np.max(np.abs(itrf - want)) <= 5e-5
    assert np.min(np.linalg.norm(erfa_itrf(utc, r @ rb.T) - want, axis=1)) > 1.5e-4
