"""Issue 30 from Python: calibration, the Sun, the shadow and attitude from vectors, each against
an independent computation in numpy or ERFA (not the code under test), and issue 29's
dipole.states against Satellite.states."""
import warnings

import numpy as np
import pytest

import dipole
from conftest import oracle

EPS = np.finfo(float).eps
# chi-square with 9 degrees of freedom at 1 - 1e-4: a correct covariance fails it once in 1e4
# seeds (the seeds below are fixed, so a pass stays a pass).
CHI2_9_1E4 = 33.72


def rotation(rng):
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def sym_sqrt(A):
    w, V = np.linalg.eigh(A)
    return V @ np.diag(np.sqrt(w)) @ V.T


# ---- calibration --------------------------------------------------------------------------


def synthetic_readings(seed, n=400, sigma=5e-9):
    """Readings m = (I + D)^-1 U B + b + n of a field that turns through all directions and
    whose magnitude varies from 20 to 50 uT, with a known bias (hundreds of nT) and D (percent
    scale, milliradian misalignment)."""
    rng = np.random.default_rng(seed)
    dirs = rng.normal(size=(n, 3))
    dirs /= np.linalg.norm(dirs, axis=1)[:, None]
    B = dirs * rng.uniform(2e-5, 5e-5, size=(n, 1))
    bias = np.array([300e-9, -450e-9, 120e-9])
    D = np.array([[0.012, 0.002, -0.001], [0.002, -0.008, 0.0015], [-0.001, 0.0015, 0.02]])
    U = rotation(rng)
    m = (np.linalg.inv(np.eye(3) + D) @ (U @ B.T)).T + bias + rng.normal(scale=sigma, size=(n, 3))
    return m, np.linalg.norm(B, axis=1), bias, D


def params(bias, D):
    return np.concatenate([bias, [D[0, 0], D[1, 1], D[2, 2], D[0, 1], D[0, 2], D[1, 2]]])


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_twostep_recovers_bias_and_D_within_its_covariance(seed):
    m, B, bias, D = synthetic_readings(seed)
    for sigma in (5e-9, None):  # given, and estimated from the residuals
        c = dipole.calibrate(m, B, noise_sigma_T=sigma)
        err = params(c.bias_T, c.D) - params(bias, D)
        assert err @ np.linalg.solve(c.covariance, err) < CHI2_9_1E4
        assert c.bias_T.shape == (3,) and c.D.shape == (3, 3) and c.covariance.shape == (9, 9)
        assert np.array_equal(c.D, c.D.T)
        np.testing.assert_array_equal(c.standard_deviations, np.sqrt(np.diag(c.covariance)))
        assert c.count == len(B) and c.iterations >= 1 and c.reciprocal_condition > 0
    # sigma estimated: chi2 / (count - 9) is 1 up to the refit with the estimated sigma (the
    # weights' sigma^4 term and the Gauss-Newton stop at 1e-3 of a sigma move it: 2e-5
    # measured), and sigma near the true 5 nT (its relative sigma is 1 / sqrt(2 (N - 9)) =
    # 3.6 %: 5 of them)
    assert c.chi2 / (len(B) - 9) == pytest.approx(1, rel=1e-4)
    assert c.noise_sigma_T == pytest.approx(5e-9, rel=0.18)
    # the corrected readings give |B| back to the noise (5 nT per axis: 5 sigma of the norm)
    assert np.abs(np.linalg.norm(c.corrected_T(m), axis=1) - B).max() < 25e-9


def test_ellipsoid_fit_is_the_least_squares_quadric():
    """The ellipsoid fit against the same least squares solved by numpy (QR, not the normal
    equations): z = |m|^2 - |B|^2 = 2 m.c - S(m).E6 - k, then b_S = (I + E)^-1 c and
    I + D = (I + E)^(1/2)."""
    m, B, _, _ = synthetic_readings(7)
    c = dipole.calibrate(m, B, method="ellipsoid")
    s = np.sqrt(np.mean(B * B))  # the library's unit; the fit is invariant to it
    ms, Bs = m / s, B / s
    S6 = np.column_stack([ms[:, 0] ** 2, ms[:, 1] ** 2, ms[:, 2] ** 2, 2 * ms[:, 0] * ms[:, 1],
                          2 * ms[:, 0] * ms[:, 2], 2 * ms[:, 1] * ms[:, 2]])
    A = np.column_stack([2 * ms, -S6, -np.ones(len(B))])
    x = np.linalg.lstsq(A, np.sum(ms * ms, axis=1) - Bs * Bs, rcond=None)[0]
    E = np.array([[x[3], x[6], x[7]], [x[6], x[4], x[8]], [x[7], x[8], x[5]]])
    bias = np.linalg.solve(np.eye(3) + E, x[:3]) * s
    D = sym_sqrt(np.eye(3) + E) - np.eye(3)
    # the normal equations lose 1 / reciprocal_condition ulps against QR's sqrt of it
    tol = 64 * EPS / c.reciprocal_condition
    np.testing.assert_allclose(c.bias_T, bias, rtol=0, atol=tol * s)  # in the fit's unit s
    np.testing.assert_allclose(c.D, D, rtol=0, atol=tol)
    assert np.isnan(c.covariance).all() and c.iterations == 0


def test_calibration_filter_settles_within_its_covariance():
    m, B, bias, D = synthetic_readings(11, n=2000)
    f = dipole.CalibrationFilter(noise_sigma_T=5e-9)
    f.update(m[0], B[0])  # one reading
    f.update(m[1:], B[1:])  # the rest at once
    assert f.count == len(B)
    c = f.estimate()
    err = params(c.bias_T, c.D) - params(bias, D)
    assert err @ np.linalg.solve(c.covariance, err) < CHI2_9_1E4
    with pytest.raises(ValueError, match=r"^B_T\[0\]: reading 0: .*not.*> 0"):
        f.update(m[0], -1.0)
    assert f.count == len(B)  # refused, not counted
    with pytest.raises(ValueError, match=r"^noise_sigma_T: 0.0; allowed"):
        dipole.CalibrationFilter(0.0)


def test_calibration_refusals_name_the_argument():
    m, B, _, _ = synthetic_readings(5, n=50)
    bad = m.copy()
    bad[7, 1] = np.nan
    with pytest.raises(ValueError, match=r"^m_S_T\[7\]: reading 7: .*not finite"):
        dipole.calibrate(bad, B)
    badB = B.copy()
    badB[3] = 0.0
    with pytest.raises(ValueError, match=r"^B_T\[3\]: reading 3: "):
        dipole.calibrate(m, badB)
    with pytest.raises(ValueError, match=r"^m_S_T: .*9 readings, at least 10"):
        dipole.calibrate(m[:9], B[:9])
    with pytest.raises(ValueError, match=r"^B_T: shape \(49,\); allowed: \(50,\)"):
        dipole.calibrate(m, B[:49])
    with pytest.raises(ValueError, match=r"^m_S_T: shape \(50, 2\)"):
        dipole.calibrate(m[:, :2], B)
    with pytest.raises(ValueError, match=r"^method: 'magcal'; allowed: twostep, ellipsoid"):
        dipole.calibrate(m, B, method="magcal")
    with pytest.raises(ValueError, match=r"^noise_sigma_T: "):
        dipole.calibrate(m, B, noise_sigma_T=-1e-9)
    # a field that keeps one direction in sensor axes (only its magnitude varies) leaves D and
    # the bias across it free
    line = B[:, None] * np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0)
    with pytest.raises(ValueError, match=r"^the geometry is unobservable: .*reciprocal condition"):
        dipole.calibrate(line, B, noise_sigma_T=5e-9)


# ---- the Sun and the shadow -----------------------------------------------------------------


def test_sun_direction_against_erfa():
    """ERFA's Earth ephemeris (eraEpv00) with its stellar aberration (eraAb), as
    tests/test_sun_erfa.cpp: the apparent direction in the GCRS axes."""
    erfa = oracle("erfa")
    t = np.arange(np.datetime64("1972-01-01"), np.datetime64("2050-12-31"),
                  np.timedelta64(97, "D")).astype("datetime64[ns]")
    u, d = dipole.sun_direction(t)
    day, in_day = np.divmod(t.view(np.int64), 86_400_000_000_000)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # ERFA's "dubious year" beyond its leap-second table
        tt = erfa.taitt(*erfa.utctai(2440587.5 + day, in_day / 86_400e9))
    pvh, pvb = erfa.epv00(*tt)
    ph = -pvh["p"]
    dist = np.linalg.norm(ph, axis=1)
    v = pvb["v"] / erfa.DC
    ua = erfa.ab(ph / dist[:, None], v, dist, np.sqrt(1 - np.sum(v * v, axis=1)))
    angle_deg = np.degrees(np.arctan2(np.linalg.norm(np.cross(u, ua), axis=1),
                                      np.sum(u * ua, axis=1)))
    assert angle_deg.max() < 0.01  # Meeus's stated accuracy of the theory
    np.testing.assert_allclose(np.linalg.norm(u, axis=-1), 1, rtol=0, atol=4 * EPS)
    # the distance: the theory leaves out the Moon's pull on the Earth (the barycentre is
    # 4671 km = 3.1e-5 au off) and the planets' (a few 1e-5 au); 7.8e-5 measured
    np.testing.assert_allclose(d / erfa.DAU, dist, rtol=1e-4)


def test_sun_direction_shapes_and_time_types():
    import datetime
    u, d = dipole.sun_direction(np.datetime64("2025-06-21T12:00"))
    assert u.shape == (3,) and d.shape == ()
    grid = np.array([["2025-01-01", "2025-04-01", "2025-07-01"]] * 2, "datetime64[s]")
    u2, d2 = dipole.sun_direction(grid)
    assert u2.shape == (2, 3, 3) and d2.shape == (2, 3)
    u3, _ = dipole.sun_direction(datetime.datetime(2025, 6, 21, 12))
    np.testing.assert_array_equal(u3, u)
    with pytest.raises(TypeError, match=r"^times: "):
        dipole.sun_direction(2025.5)
    with pytest.raises(ValueError, match=r"^times\[1\]: NaT or before 1972"):
        dipole.sun_direction(np.array(["2025-01-01", "1960-01-01"], "datetime64[D]"))


def disc_fraction_seen(r, sun, R_E, R_S, n=801):
    """The fraction of the Sun's disc not behind the Earth's, by counting the points of an n x n
    grid over the Sun's (flat) disc that lie outside the Earth's disc, both seen from r."""
    to_sun = sun - r
    a = np.arcsin(R_S / np.linalg.norm(to_sun))
    b = np.arcsin(R_E / np.linalg.norm(r))
    c = np.arctan2(np.linalg.norm(np.cross(-r, to_sun)), np.dot(-r, to_sun))
    g = np.linspace(-a, a, n)
    x, y = np.meshgrid(g, g)
    inside = x * x + y * y <= a * a
    seen = (x - c) ** 2 + y * y > b * b  # the Earth's centre at (c, 0)
    return np.count_nonzero(inside & seen) / np.count_nonzero(inside)


def test_shadow_against_the_geometry():
    R_E, R_S = 6378137.0, 6.957e8
    u, d = dipole.sun_direction(np.datetime64("2025-03-20T00:00"))
    sun = u * d
    # a circular orbit of 7000 km in the plane that holds the Sun's direction, through the
    # shadow's entry: angles from the anti-Sun direction
    perp = np.cross(u, [0, 0, 1.0])
    perp /= np.linalg.norm(perp)
    beta = np.linspace(1.0, 1.3, 4001)  # rad from the anti-Sun point; the edge near 1.15
    r = 7.0e6 * (-np.cos(beta)[:, None] * u + np.sin(beta)[:, None] * perp)
    lit, region = dipole.shadow(r, sun, return_region=True)
    assert lit.shape == (4001,) and region.dtype == np.int8
    pen = np.flatnonzero(region == dipole.SHADOW_REGIONS.index("penumbra"))
    assert len(pen) > 3
    for k in pen[:: max(1, len(pen) // 5)]:
        # the grid's area error is about the disc's perimeter times a cell over its area:
        # 2 * 2 / 801 = 5e-3
        assert lit[k] == pytest.approx(disc_fraction_seen(r[k], sun, R_E, R_S), abs=5e-3)
    assert (lit[region == 2] == 0).all() and (lit[region == 0] == 1).all()
    # cylindrical: hidden exactly where behind the Earth within R_E of the Sun line
    cyl = dipole.shadow(r, sun, model="cylindrical")
    along = r @ u
    hidden = (along < 0) & (np.linalg.norm(r - along[:, None] * u, axis=1) < R_E)
    np.testing.assert_array_equal(cyl, np.where(hidden, 0.0, 1.0))
    # shapes broadcast: one Sun for a (2, 4001) grid of positions
    assert dipole.shadow(np.stack([r, r]), sun).shape == (2, 4001)
    with pytest.raises(ValueError, match=r"^model: 'flat'; allowed: conical, cylindrical"):
        dipole.shadow(r, sun, model="flat")
    bad = r.copy()
    bad[5, 0] = np.inf
    with pytest.raises(ValueError, match=r"^r_m\[5\]: not finite"):
        dipole.shadow(bad, sun)


# ---- attitude from vectors ------------------------------------------------------------------


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def triad_formula(b1, b2, r1, r2):
    """C_BN = [t1b t2b t3b][t1r t2r t3r]^T (Black 1964)."""
    def triad_of(u1, u2):
        t1 = unit(u1)
        t2 = unit(np.cross(u1, u2))
        return np.column_stack([t1, t2, np.cross(t1, t2)])
    return triad_of(b1, b2) @ triad_of(r1, r2).T


def davenport_q(b, r, sigma):
    """Davenport's K (Shuster's scalar-last order), its top eigenvector by numpy.linalg.eigh,
    returned as the scalar-first quaternion of C_BN (the conjugate of Shuster's)."""
    a = 1 / sigma**2
    a = a / a.sum()
    bu, ru = unit(b), unit(r)
    B = (a[:, None, None] * bu[:, :, None] * ru[:, None, :]).sum(axis=0)
    S = B + B.T
    s = np.trace(B)
    z = (a[:, None] * np.cross(bu, ru)).sum(axis=0)
    K = np.zeros((4, 4))
    K[:3, :3] = S - s * np.eye(3)
    K[:3, 3] = K[3, :3] = z
    K[3, 3] = s
    w, V = np.linalg.eigh(K)
    e, q4 = V[:3, -1], V[3, -1]
    q = np.array([q4, -e[0], -e[1], -e[2]])
    return q * np.sign(q[0]), 1 - w[-1]


def quat_dcm(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def noisy_problem(seed, n=4, noise=1e-3):
    rng = np.random.default_rng(seed)
    C = rotation(rng)
    r = unit(rng.normal(size=(n, 3)))
    sigma = rng.uniform(1e-4, 2e-3, size=n)
    b = r @ C.T + noise * rng.normal(size=(n, 3)) * sigma[:, None] / 1e-3
    return b, r, sigma, C


def test_triad_is_its_formula_and_exact_without_noise():
    rng = np.random.default_rng(3)
    C = rotation(rng)
    r = unit(rng.normal(size=(2, 3))) * [[3.0], [0.5]]  # lengths do not matter
    b = r @ C.T
    a = dipole.triad(b, r, [1e-3, 2e-3])
    # each entry of C_BN a sum of three products of unit-vector components: a few ulps
    np.testing.assert_allclose(a.dcm_BN, C, rtol=0, atol=16 * EPS)
    bn, rn, _, _ = noisy_problem(4, n=2)
    a = dipole.triad(bn, rn)
    np.testing.assert_allclose(a.dcm_BN, triad_formula(bn[0], bn[1], rn[0], rn[1]), rtol=0,
                               atol=16 * EPS)  # the same sums in another order: a few ulps
    np.testing.assert_allclose(quat_dcm(a.q_BN), a.dcm_BN, rtol=0, atol=16 * EPS)
    assert a.q_BN[0] >= 0
    # the first direction is reproduced exactly (to rounding)
    np.testing.assert_allclose(a.dcm_BN @ unit(rn[0]), unit(bn[0]), rtol=0, atol=16 * EPS)


@pytest.mark.parametrize("seed", range(5))
def test_q_method_and_quest_against_davenports_eigenproblem(seed):
    b, r, sigma, _ = noisy_problem(seed)
    q_ref, loss_ref = davenport_q(b, r, sigma)
    for solve in (dipole.q_method, dipole.quest):
        a = solve(b, r, sigma)
        assert a.q_BN.shape == (4,) and a.dcm_BN.shape == (3, 3)
        # an eigenvector of a well-separated top eigenvalue (gap ~1) to a few ulps of K's norm
        np.testing.assert_allclose(a.q_BN, q_ref, rtol=0, atol=1e-12)
        np.testing.assert_allclose(a.loss, loss_ref, rtol=0, atol=1e-14)  # a few ulps of 1
        # Shuster and Oh's covariance at b_i = C r_i
        bi = unit(r) @ a.dcm_BN.T
        F = sum((np.eye(3) - np.outer(x, x)) / s**2 for x, s in zip(bi, sigma))
        np.testing.assert_allclose(a.covariance_rad2, np.linalg.inv(F), rtol=1e-10)  # 3x3 inverse


def test_attitude_broadcasts_and_refuses_by_name():
    b, r, sigma, _ = noisy_problem(8)
    many_b = np.stack([b, b * 2, b[::-1] * 0 + b])  # (3, 4, 3)
    a = dipole.q_method(many_b, r, sigma)  # r and sigma broadcast over the leading axis
    assert a.q_BN.shape == (3, 4) and a.dcm_BN.shape == (3, 3, 3) and a.loss.shape == (3,)
    np.testing.assert_array_equal(a.q_BN[0], dipole.q_method(b, r, sigma).q_BN)
    bad = many_b.copy()
    bad[1, 2] = 0.0
    with pytest.raises(ValueError, match=r"^b\[1, 2\]: a zero vector"):
        dipole.quest(bad, r, sigma)
    with pytest.raises(ValueError, match=r"^sigma\[2\]: -1.0; allowed: finite and > 0"):
        dipole.q_method(b, r, [1e-3, 1e-3, -1.0, 1e-3])
    with pytest.raises(ValueError, match=r"^r\[0\]: not finite"):
        dipole.q_method(b, np.vstack([[np.nan, 0, 1], r[1:]]), sigma)
    parallel = np.array([[1.0, 0, 0], [2.0, 0, 0]])
    with pytest.raises(ValueError, match=r"^b, r: .*parallel"):
        dipole.triad(parallel, r[:2])
    with pytest.raises(ValueError, match=r"^b\[1\], r: .*parallel"):
        dipole.quest(np.stack([b[:2], parallel]), r[:2])
    with pytest.raises(ValueError, match=r"^b: 1 direction\(s\); allowed: at least 2"):
        dipole.q_method(b[:1], r[:1])
    with pytest.raises(ValueError, match=r"TRIAD takes two directions"):
        dipole.triad(b, r)
    with pytest.raises(ValueError, match=r"^b \(4, 3\), r \(3, 3\), sigma .*do not broadcast"):
        dipole.q_method(b, r[:3])


# ---- many satellites: the SGP4 batch --------------------------------------------------------

ISS = ("1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
       "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537")
MOLNIYA = ("1 08195U 75081A   06176.33215444  .00000099  00000-0  11873-3 0   813",
           "2 08195  64.1586 279.0717 6877146 264.7651  20.2257  2.00491383225656")


def with_checksum(line):
    digits = sum(int(ch) if ch.isdigit() else ch == "-" for ch in line[:68])
    return line[:68] + str(digits % 10)


def test_states_bit_for_bit_satellite_states_with_failures_in_their_own_pairs():
    # the ISS set with a drag term B* = 0.5 / Earth radius decays within days
    draggy = with_checksum(ISS[0][:53] + " 50000-0" + ISS[0][61:])
    sats = [dipole.Satellite.from_tle(*ISS), dipole.Satellite.from_tle(*MOLNIYA),
            dipole.Satellite.from_tle(draggy, ISS[1])]
    # (2, 5) times from the ISS set's epoch to 10 days on
    times = (np.datetime64("2008-09-20T12:25:40") + np.array(
        [[0, 10, 30, 60, 90], [600, 1200, 2400, 5000, 14400]]) * np.timedelta64(1, "m"))
    r, v, err = dipole.states(sats, times)
    assert r.shape == (3, 2, 5, 3) and v.shape == (3, 2, 5, 3) and err.shape == (3, 2, 5)
    assert err.dtype == np.int32
    for i, s in enumerate(sats):
        ok = err[i] == 0
        for k in np.ndindex(times.shape):
            if ok[k]:
                r1, v1 = s.states(times[k])
                np.testing.assert_array_equal(r[i][k], r1)  # bit for bit
                np.testing.assert_array_equal(v[i][k], v1)
            else:
                assert np.isnan(r[i][k]).all() and np.isnan(v[i][k]).all()
                with pytest.raises(ValueError, match=rf"SGP4 error {err[i][k]}: "):
                    s.states(times[k])
    assert (err[:2] == 0).all()  # the others are unaffected by the failing set
    assert (err[2] == 6).any()  # the decaying set decays (code 6)
    # one set, one time: (1, 3) and the list of GPElements as read_gp gives them
    gp = sats[0].elements
    r1, _, e1 = dipole.states(gp, times[0, 0])
    assert r1.shape == (1, 3) and e1.shape == (1,)
    np.testing.assert_array_equal(r1[0], r[0, 0, 0])
    with pytest.raises(TypeError, match=r"^element_sets\[1\]: str"):
        dipole.states([gp, "ISS"], times)
    with pytest.raises(ValueError, match=r"^times\[1\]: NaT"):
        dipole.states([gp], np.array(["2008-09-21", "NaT"], "datetime64[s]"))


def test_stubs_name_the_attitude_core_and_the_package_exports_it():
    import pathlib
    import re

    stub = (pathlib.Path(dipole.__file__).parent / "_core.pyi").read_text()
    for name in ("calibrate", "sun_position", "shadow", "attitude", "gp_states_many",
                 "model_words"):
        assert re.search(rf"^def {name}\(", stub, re.M), name
    assert re.search(r"^class CalibrationFilterCore:", stub, re.M)
    assert re.search(r"^class MEKFCore:", stub, re.M)
    for name in ("calibrate", "CalibrationFilter", "sun_direction", "shadow", "triad",
                 "q_method", "quest", "states", "AttitudeMEKF"):
        assert name in dipole.__all__ and callable(getattr(dipole, name)), name


# ---- the MEKF -------------------------------------------------------------------------------


def rodrigues(axis_angle):
    """exp([v x]) by Rodrigues' formula."""
    angle = np.linalg.norm(axis_angle)
    k = axis_angle / angle
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def test_mekf_propagates_by_the_exact_rotation_and_converges_from_30_degrees():
    rng = np.random.default_rng(21)
    C0 = rotation(rng)
    w0, x0, y0, z0 = 0.5, 0.5, 0.5, 0.5  # any start: C_BN of (w, x, y, z)
    q0 = np.array([w0, x0, y0, z0])
    f = dipole.AttitudeMEKF(q0, [0, 0, 0], np.eye(6) * 1e-4)
    omega = np.array([1e-3, -2e-3, 5e-4])
    f.propagate(omega, 10.0)
    # dC_BN/dt = -[omega x] C_BN: C(dt) = exp(-[omega x] dt) C(0)
    expected = rodrigues(-omega * 10.0) @ quat_dcm(q0)
    # a few roundings in the angle-axis, quaternion product and normalisation
    np.testing.assert_allclose(f.dcm_BN, expected, rtol=0, atol=32 * EPS)
    # from 30 deg off, noise-free field and Sun directions at a fixed attitude
    truth = C0
    start = rodrigues(np.radians(30.0) * unit(np.array([1.0, 1.0, 0.0]))) @ truth
    q_start = dipole.q_method(start.T, np.eye(3)).q_BN  # b_i = C e_i: the quaternion of C
    f = dipole.AttitudeMEKF(q_start, np.zeros(3), np.diag([0.3] * 3 + [1e-8] * 3),
                            1e-6, 1e-9)
    b_N, s_N = unit(np.array([0.3, -0.5, 0.8])), unit(np.array([1.0, 0.2, -0.1]))
    for _ in range(200):
        f.propagate(np.zeros(3), 1.0)
        f.update(truth @ b_N * 4e-5, b_N * 4e-5, 1e-7)  # 100 nT of 40 uT: 2.5e-3 rad
        f.update(truth @ s_N, s_N, 1e-3)
    dC = f.dcm_BN @ truth.T
    err = np.arccos(np.clip((np.trace(dC) - 1) / 2, -1, 1))
    P = f.covariance
    assert P.shape == (6, 6) and f.bias_rad_s.shape == (3,)
    assert err < 3 * np.sqrt(np.trace(P[:3, :3]))  # within its own covariance (3 sigma)
    with pytest.raises(ValueError, match=r"^dt_s: time step must be > 0"):
        f.propagate(np.zeros(3), 0.0)
    with pytest.raises(ValueError, match=r"^omega_B_rad_s\[1\]: nan; allowed: finite"):
        f.propagate([0.0, np.nan, 0.0], 1.0)
    with pytest.raises(ValueError, match=r"^sigma: 0.0; allowed: finite and > 0"):
        f.update(b_N, b_N, 0.0)
    with pytest.raises(ValueError, match=r"^covariance: .*symmetric positive definite"):
        dipole.AttitudeMEKF(q0, np.zeros(3), -np.eye(6))
    with pytest.raises(ValueError, match=r"^covariance: shape \(3, 3\); allowed: \(6, 6\)"):
        dipole.AttitudeMEKF(q0, np.zeros(3), np.eye(3))
