"""From the readings back to the spacecraft (issue 30) and many satellites at once (issue 29):
magnetometer calibration against the model's |B|, the Sun's direction and the Earth's shadow,
attitude from vector observations (TRIAD, Davenport's q-method, QUEST), and the SGP4 batch.

Units: SI (T, m, rad), the SGP4 states in km and km/s (TEME, as Satellite.states). Quaternions
are scalar first (w, x, y, z), Hamilton, of C_BN: v_B = C_BN v_N (the library's attitude.hpp
convention; Shuster's scalar-last quaternion of the same matrix is its conjugate).
"""
from __future__ import annotations

from typing import Any, Optional, Tuple, Union

import numpy as np

from . import _core
from ._convert import index_text, real_array, times_ns

__all__ = ["Calibration", "calibrate", "CalibrationFilter", "sun_direction", "shadow",
           "Attitude", "triad", "q_method", "quest", "AttitudeMEKF", "states", "SHADOW_REGIONS"]

#: shadow()'s region codes (dipole::shadow_region).
SHADOW_REGIONS = ("sunlit", "penumbra", "umbra", "antumbra", "undefined")


def _ns_int(ns: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(ns.reshape(-1)).view(np.int64)


def _rows3(name: str, value: Any) -> np.ndarray:
    a = real_array(name, value)
    if a.ndim < 1 or a.shape[-1] != 3:
        raise ValueError(f"{name}: shape {a.shape}; allowed: (..., 3)")
    return a


# ---- calibration ------------------------------------------------------------------------------


class Calibration:
    """A magnetometer calibration: m = (I + D)^-1 U B + bias + noise (docs/calibration.md).

    Attributes:
        bias_T: the sensor's bias b_S [T], sensor axes, (3,).
        D: the symmetric scale/misalignment/soft-iron matrix [-], (3, 3).
        covariance: of (b_S [T], D11, D22, D33, D12, D13, D23), (9, 9) (NaN for the ellipsoid
            fit, which has no noise model).
        standard_deviations: sqrt of its diagonal, same order, (9,).
        chi2: the weighted residual sum at the estimate (chi-square with count - 9 degrees of
            freedom where the noise is right; the ellipsoid fit: residual sum of squares, T^4).
        count: readings used. iterations: Gauss-Newton steps (0 for the ellipsoid fit).
        reciprocal_condition: of the dimensionless information matrix (small: poorly observable).
        noise_sigma_T: the per-axis noise used [T] (given, or estimated from the residuals).
    """

    def __init__(self, d: dict) -> None:
        self.bias_T: np.ndarray = d["bias_T"]
        self.D: np.ndarray = d["D"]
        self.covariance: np.ndarray = d["covariance"]
        self.standard_deviations: np.ndarray = d["standard_deviations"]
        self.chi2: float = float(d["chi2"])
        self.count: int = int(d["count"])
        self.iterations: int = int(d["iterations"])
        self.reciprocal_condition: float = float(d["reciprocal_condition"])
        self.noise_sigma_T: float = float(d["noise_sigma_T"])

    def corrected_T(self, m_S_T: Any) -> np.ndarray:
        """The corrected readings (I + D)(m - b_S) [T], shape of m_S_T (..., 3): |B| back."""
        m = _rows3("m_S_T", m_S_T)
        return (m - self.bias_T) @ (np.eye(3) + self.D).T

    def __repr__(self) -> str:
        return (f"Calibration(bias_T={self.bias_T.tolist()}, D={self.D.tolist()}, "
                f"chi2={self.chi2:g}, count={self.count})")


def _readings(m_S_T: Any, B_T: Any) -> Tuple[np.ndarray, np.ndarray]:
    m = _rows3("m_S_T", m_S_T)
    if m.ndim != 2:
        raise ValueError(f"m_S_T: shape {m.shape}; allowed: (N, 3)")
    B = real_array("B_T", B_T)
    if B.shape != (m.shape[0],):
        raise ValueError(f"B_T: shape {B.shape}; allowed: ({m.shape[0]},), one magnitude per "
                         "reading of m_S_T")
    return np.ascontiguousarray(m), np.ascontiguousarray(B)


def calibrate(m_S_T: Any, B_T: Any, noise_sigma_T: Optional[float] = None,
              method: str = "twostep") -> Calibration:
    """Attitude-independent magnetometer calibration against the model's field magnitude.

    Args:
        m_S_T: readings [T] in sensor axes, (N, 3), N >= 10.
        B_T: the model's |B| [T] at the same instants, (N,).
        noise_sigma_T: the white noise per axis per reading [T]; None: estimated from the
            residuals (TWOSTEP only).
        method: "twostep" (Alonso and Shuster 2002: the centred estimate, then Gauss-Newton,
            with the Fisher-information covariance) or "ellipsoid" (the plain least-squares
            ellipsoid fit, the baseline; no covariance).

    Raises:
        ValueError: naming the argument and the reading's index (a non-finite reading, a
            magnitude not > 0, too few readings), or an unobservable geometry (the field must
            turn through enough directions in sensor axes; its reciprocal condition stated).
    """
    m, B = _readings(m_S_T, B_T)
    sigma = None if noise_sigma_T is None else float(noise_sigma_T)
    return Calibration(_core.calibrate(m, B, sigma, str(method)))


class CalibrationFilter:
    """The sequential calibration (Crassidis, Lai and Harman 2005): an extended Kalman filter
    on the bias and D, one reading at a time, bounded memory. Starts at b_S = 0, D = 0 with
    standard deviations bias_sigma_T [T] and D_sigma [-]; noise_sigma_T [T] the reading noise per
    axis; scale_T a typical |B| [T]; the process noise per reading bias_process_T2 [T^2] and
    D_process [-] (0: constant)."""

    def __init__(self, noise_sigma_T: float, bias_sigma_T: float = 2e-6, D_sigma: float = 0.03,
                 scale_T: float = 4e-5, bias_process_T2: float = 0.0,
                 D_process: float = 0.0) -> None:
        args = {"noise_sigma_T": noise_sigma_T, "bias_sigma_T": bias_sigma_T, "D_sigma": D_sigma,
                "scale_T": scale_T}
        for name, v in args.items():
            x = float(v)
            if not (np.isfinite(x) and x > 0):
                raise ValueError(f"{name}: {x!r}; allowed: finite and > 0")
        for name, v in {"bias_process_T2": bias_process_T2, "D_process": D_process}.items():
            x = float(v)
            if not (np.isfinite(x) and x >= 0):
                raise ValueError(f"{name}: {x!r}; allowed: finite and >= 0")
        self._core = _core.CalibrationFilterCore(float(noise_sigma_T), float(bias_sigma_T),
                                                 float(D_sigma), float(scale_T),
                                                 float(bias_process_T2), float(D_process))

    def update(self, m_S_T: Any, B_T: Any) -> None:
        """Feeds readings m_S_T [T] ((3,) or (N, 3)) with the model's |B| [T] (scalar or (N,)),
        in order. A bad reading raises ValueError naming it; the readings before it are kept."""
        m = _rows3("m_S_T", m_S_T)
        B = real_array("B_T", B_T)
        if m.ndim == 1:
            m, B = m.reshape(1, 3), B.reshape(-1)
        self._core.update(*_readings(m, B))

    def estimate(self) -> Calibration:
        """The estimate now, as calibrate()'s (iterations 0, chi2 0)."""
        return Calibration(self._core.estimate())

    @property
    def count(self) -> int:
        """Readings taken."""
        return int(self._core.count)


# ---- the Sun and the shadow -------------------------------------------------------------------


def sun_direction(times: Any) -> Tuple[np.ndarray, np.ndarray]:
    """The Sun's apparent direction from the Earth's centre in the GCRF (Meeus 1998, chapter
    25: 0.01 deg) and its distance.

    Args:
        times: UTC times (numpy.datetime64, datetime.datetime, pandas, astropy Time), from 1972.

    Returns:
        (u, distance_m): unit vectors of shape ``times.shape + (3,)`` and distances [m] of
        ``times.shape``.
    """
    ns = times_ns("times", times)
    u, d = _core.sun_position(_ns_int(ns), "times")
    return u.reshape(ns.shape + (3,)), d.reshape(ns.shape)


def shadow(r_m: Any, sun_m: Any, model: str = "conical",
           return_region: bool = False) -> Union[np.ndarray, Tuple[np.ndarray, np.ndarray]]:
    """The fraction of the Sun's disc seen from positions r_m [m] (GCRF, (..., 3)): 1 lit, 0 in
    the umbra, between in the penumbra.

    Args:
        r_m: spacecraft positions [m], (..., 3).
        sun_m: the Sun's position from the Earth's centre [m], (..., 3), broadcast with r_m:
            ``u * distance_m[..., None]`` of :func:`sun_direction`.
        model: "conical" (umbra and penumbra, Montenbruck and Gill 2000, sec. 3.4) or
            "cylindrical" (lit or not).
        return_region: also return the region codes (indices into SHADOW_REGIONS).
    """
    r = _rows3("r_m", r_m)
    s = _rows3("sun_m", sun_m)
    try:
        shape = np.broadcast_shapes(r.shape, s.shape)
    except ValueError:
        raise ValueError(f"r_m {r.shape}, sun_m {s.shape}: shapes that do not broadcast") from None
    rf = np.ascontiguousarray(np.broadcast_to(r, shape)).reshape(-1, 3)
    sf = np.ascontiguousarray(np.broadcast_to(s, shape)).reshape(-1, 3)
    for name, a in (("r_m", rf), ("sun_m", sf)):
        bad = ~np.isfinite(a).all(axis=1)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise ValueError(f"{index_text(name, shape[:-1], k)}: not finite; allowed: finite "
                             "positions in m")
    lit, region = _core.shadow(rf, sf, str(model))
    lit = lit.reshape(shape[:-1])
    if return_region:
        return lit, region.astype(np.int8).reshape(shape[:-1])
    return lit


# ---- attitude from vectors --------------------------------------------------------------------


class Attitude:
    """Attitude estimate(s), leading shape the problems' broadcast shape.

    Attributes:
        q_BN: quaternion (w, x, y, z), scalar first, Hamilton, w >= 0, of C_BN: (..., 4).
        dcm_BN: C_BN, v_B = C_BN v_N: (..., 3, 3).
        covariance_rad2: of the body error angles theta, C_true = (I - [theta x]) C_est
            [rad^2] (Shuster and Oh 1981): (..., 3, 3).
        loss: Wahba's loss with the weights normalised to sum 1: (...).
    """

    def __init__(self, q: np.ndarray, C: np.ndarray, P: np.ndarray, loss: np.ndarray) -> None:
        self.q_BN, self.dcm_BN, self.covariance_rad2, self.loss = q, C, P, loss

    def __repr__(self) -> str:
        return f"Attitude(q_BN={self.q_BN.tolist()}, loss={self.loss})"


def _solve(method: str, b: Any, r: Any, sigma: Any) -> Attitude:
    bb = _rows3("b", b)
    rr = _rows3("r", r)
    if bb.ndim < 2 or rr.ndim < 2:
        raise ValueError(f"b {bb.shape}, r {rr.shape}: allowed (..., n, 3), n directions")
    s = real_array("sigma", 1.0 if sigma is None else sigma)
    try:
        shape = np.broadcast_shapes(bb.shape, rr.shape, s.shape + (3,))
    except ValueError:
        raise ValueError(f"b {bb.shape}, r {rr.shape}, sigma {s.shape}: shapes that do not "
                         "broadcast; allowed: b, r (..., n, 3) and sigma (..., n)") from None
    lead, n = shape[:-2], shape[-2]
    obs_shape = shape[:-1]
    bf = np.ascontiguousarray(np.broadcast_to(bb, shape)).reshape(-1, 3)
    rf = np.ascontiguousarray(np.broadcast_to(rr, shape)).reshape(-1, 3)
    sf = np.ascontiguousarray(np.broadcast_to(s, obs_shape)).reshape(-1)
    for name, a in (("b", bf), ("r", rf)):
        bad = ~np.isfinite(a).all(axis=1)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise ValueError(f"{index_text(name, obs_shape, k)}: not finite")
        zero = ~(np.linalg.norm(a, axis=1) > 0)
        if zero.any():
            k = int(np.flatnonzero(zero)[0])
            raise ValueError(f"{index_text(name, obs_shape, k)}: a zero vector; allowed: a "
                             "direction (any length > 0)")
    bad_s = ~(np.isfinite(sf) & (sf > 0))
    if bad_s.any():
        k = int(np.flatnonzero(bad_s)[0])
        raise ValueError(f"{index_text('sigma', obs_shape, k)}: {float(sf[k])!r}; allowed: "
                         "finite and > 0 [rad]")
    if n < 2:
        raise ValueError(f"b: {n} direction(s); allowed: at least 2 (one direction leaves the "
                         "rotation about it free)")
    batches = int(np.prod(lead, dtype=np.int64)) if lead else 1
    try:
        q, C, P, loss = _core.attitude(method, bf, rf, sf, batches, n)
    except ValueError as e:
        parts = str(e).split("|", 2)
        if len(parts) != 3:
            raise
        j, i, text = parts
        where = index_text("b", lead, int(j)) if lead else "b"
        raise ValueError(f"{where}, r: {text} (observation {i}); allowed: at least two "
                         "directions that are not parallel") from None
    return Attitude(q.reshape(lead + (4,)), C.reshape(lead + (3, 3)),
                    P.reshape(lead + (3, 3)), loss.reshape(lead))


def triad(b: Any, r: Any, sigma: Any = None) -> Attitude:
    """TRIAD (Black 1964; Shuster and Oh 1981): C_BN from two directions measured in body axes
    b (..., 2, 3) and known in the reference frame r (..., 2, 3); the first is reproduced
    exactly. sigma (..., 2) [rad]: each direction's noise (None: 1 rad both, which only scales
    the covariance). Vectors need not be unit length."""
    bb = _rows3("b", b)
    if bb.ndim >= 2 and bb.shape[-2] != 2:
        raise ValueError(f"b: shape {bb.shape}; TRIAD takes two directions, (..., 2, 3)")
    return _solve("triad", bb, r, sigma)


def q_method(b: Any, r: Any, sigma: Any = None) -> Attitude:
    """Davenport's q-method: the C_BN minimising Wahba's loss, the eigenvector of Davenport's K of
    its largest eigenvalue. b (..., n, 3) body directions, r (..., n, 3) reference directions,
    sigma (..., n) [rad] their noise (weights 1/sigma^2; None: equal)."""
    return _solve("q_method", b, r, sigma)


def quest(b: Any, r: Any, sigma: Any = None) -> Attitude:
    """QUEST (Shuster and Oh 1981): the q-method's solution by Newton's method on K's
    characteristic equation, with sequential rotations near a rotation by pi. Arguments as
    :func:`q_method`."""
    return _solve("quest", b, r, sigma)


# ---- the attitude filter ----------------------------------------------------------------------


def _finite(name: str, value: Any, shape: Tuple[int, ...]) -> np.ndarray:
    a = real_array(name, value)
    if a.shape != shape:
        raise ValueError(f"{name}: shape {a.shape}; allowed: {shape}")
    bad = ~np.isfinite(a.reshape(-1))
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise ValueError(f"{index_text(name, shape, k)}: {float(a.reshape(-1)[k])!r}; "
                         "allowed: finite")
    return np.ascontiguousarray(a)


class AttitudeMEKF:
    """The multiplicative extended Kalman filter of the attitude (Markley 2003; Markley and
    Crassidis 2014, sec. 6.2): the estimate q_BN and the gyro bias, and the 6 x 6 covariance of
    (body error angles theta [rad], bias error [rad/s]).

    Args:
        q_BN: the initial quaternion (w, x, y, z) of C_BN (normalised here).
        bias_rad_s: the initial gyro bias [rad/s], (3,).
        covariance: (6, 6), symmetric positive definite.
        angle_random_walk_rad_sqrt_s, bias_random_walk_rad_s_sqrt_s: the gyro's noise (>= 0).
    """

    def __init__(self, q_BN: Any, bias_rad_s: Any, covariance: Any,
                 angle_random_walk_rad_sqrt_s: float = 0.0,
                 bias_random_walk_rad_s_sqrt_s: float = 0.0) -> None:
        q = _finite("q_BN", q_BN, (4,))
        if not np.linalg.norm(q) > 0:
            raise ValueError("q_BN: a zero quaternion; allowed: any length > 0")
        noise = {"angle_random_walk_rad_sqrt_s": angle_random_walk_rad_sqrt_s,
                 "bias_random_walk_rad_s_sqrt_s": bias_random_walk_rad_s_sqrt_s}
        for name, v in noise.items():
            x = float(v)
            if not (np.isfinite(x) and x >= 0):
                raise ValueError(f"{name}: {x!r}; allowed: finite and >= 0")
        self._core = _core.MEKFCore(q, _finite("bias_rad_s", bias_rad_s, (3,)),
                                    _finite("covariance", covariance, (6, 6)),
                                    float(angle_random_walk_rad_sqrt_s),
                                    float(bias_random_walk_rad_s_sqrt_s))

    def propagate(self, omega_B_rad_s: Any, dt_s: float) -> None:
        """Over dt_s [s] (> 0) with the gyro's reading [rad/s] (body axes), held constant."""
        self._core.propagate(_finite("omega_B_rad_s", omega_B_rad_s, (3,)), float(dt_s))

    def update(self, y_B: Any, r_N: Any, sigma: float) -> None:
        """With a vector y_B measured in body axes of the reference r_N (the same unit: T for a
        magnetometer against the model, a unit vector for a Sun sensor), noise sigma (> 0) per
        axis in that unit."""
        s = float(sigma)
        if not (np.isfinite(s) and s > 0):
            raise ValueError(f"sigma: {s!r}; allowed: finite and > 0")
        self._core.update(_finite("y_B", y_B, (3,)), _finite("r_N", r_N, (3,)), s)

    @property
    def q_BN(self) -> np.ndarray:
        """(w, x, y, z), scalar first, of C_BN."""
        return self._core.q_wxyz()

    @property
    def dcm_BN(self) -> np.ndarray:
        w, x, y, z = self.q_BN
        return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])

    @property
    def bias_rad_s(self) -> np.ndarray:
        return self._core.bias_rad_s()

    @property
    def covariance(self) -> np.ndarray:
        """(6, 6) of (theta [rad], bias error [rad/s])."""
        return self._core.covariance()


# ---- many satellites --------------------------------------------------------------------------


def states(element_sets: Any, times: Any) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """TEME states of many satellites at the same times through the SGP4 batch (the lanes across
    the (set, time) pairs; bit for bit Satellite.states of each).

    Args:
        element_sets: a sequence of GPElements (read_gp) or Satellite, or one of them.
        times: UTC times, any shape (numpy.datetime64, datetime, pandas, astropy Time).

    Returns:
        (r_km, v_km_s, error): positions [km] and velocities [km/s] of shape
        ``(n_sat,) + times.shape + (3,)``, and the SGP4 error code of each pair
        (``(n_sat,) + times.shape``, int32: 0 none, 1 mean eccentricity, 2 mean motion,
        3 perturbed eccentricity, 4 semi-latus rectum, 6 decayed, 7 not finite, 8 inclination
        out of range); a failing pair's state is NaN, the others are unaffected.
    """
    if isinstance(element_sets, _core.GPElements) or hasattr(element_sets, "elements"):
        element_sets = [element_sets]
    sets = []
    for i, e in enumerate(element_sets):
        e = getattr(e, "elements", e)
        if not isinstance(e, _core.GPElements):
            raise TypeError(f"element_sets[{i}]: {type(e).__name__}; allowed: GPElements "
                            "(read_gp) or Satellite")
        sets.append(e)
    ns = times_ns("times", times)
    r, v, err = _core.gp_states_many(sets, _ns_int(ns), "times")
    n = len(sets)
    return (r.reshape((n,) + ns.shape + (3,)), v.reshape((n,) + ns.shape + (3,)),
            err.reshape((n,) + ns.shape))

