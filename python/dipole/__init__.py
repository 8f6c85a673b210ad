"""Earth's magnetic field along a satellite orbit: the dipole C++ library (include/dipole) for
Python, the same numbers as its command-line apps to the bit.

Every function converts its inputs to contiguous float64 (or datetime64[ns]) numpy arrays, then
calls the C++ core with the GIL released: calls are safe, and run in parallel, from several
threads. Bad inputs raise ValueError with the one-line message of the matching CLI.

"""
from __future__ import annotations

import os
import warnings
from typing import List, Optional, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

from . import _core

__version__: str = _core.__version__
__all__ = ["__version__", "orbit_field", "field", "gradient", "track", "tle_states", "read_gp",
           "GPElements"]

ArrayLike = npt.ArrayLike


def _float64_vector(name: str, value: ArrayLike) -> np.ndarray:
    a = np.asarray(value, dtype=np.float64)
    if a.ndim > 1:
        raise ValueError(f"{name}: shape {a.shape}; allowed: a scalar or a 1-D array")
    return np.ascontiguousarray(np.atleast_1d(a))


def orbit_field(
    t_s: ArrayLike,
    *,
    n: int = 20,
    inclination_deg: Optional[float] = None,
    r0_km: Optional[float] = None,
    altitude_km: Optional[float] = None,
    tilt_deg: Optional[float] = None,
    moment: Optional[float] = None,
    mu: Optional[float] = None,
    earth_rate: Optional[float] = None,
    raan_deg: float = 0.0,
    arg_lat_deg: float = 0.0,
    gmst_deg: float = 0.0,
    pole_lon_deg: float = -90.0,
    frame: str = "orbit",
    rate: bool = False,
) -> Union[np.ndarray, Tuple[np.ndarray, np.ndarray]]:
    """The closed-form tilted-dipole field along the report's circular orbit.

    The same numbers as ``dipole-csv`` with the same flags (``--n``, ``--inclination-deg``, ...),
    columns Hx, Hy, Hz (and with ``rate`` the dH/dt columns).

    Args:
        t_s: times [s] since the orbit's t = 0, a scalar or a 1-D array, |t| <= 1e9 s.
        n: the report's case number; the unset parameters below take its values.
        inclination_deg: orbit inclination [deg], in [0, 180].
        r0_km: orbit radius [km] from the Earth's centre (not with altitude_km).
        altitude_km: orbit altitude [km] above 6378.14 km (not with r0_km).
        tilt_deg: dipole tilt from the spin axis [deg].
        moment: dipole moment Me [Wb m].
        mu: gravitational parameter [m^3/s^2].
        earth_rate: Earth rotation rate [rad/s].
        raan_deg: right ascension of the ascending node [deg].
        arg_lat_deg: argument of latitude at t = 0 [deg].
        gmst_deg: Earth rotation angle at t = 0 [deg].
        pole_lon_deg: east longitude of the boreal geomagnetic pole [deg].
        frame: "orbit" (the report's frame), "eci" or "ecef".
        rate: also return dH/dt [T/s] in that frame (orbit: of the orbit-frame components;
            eci: as an inertial observer sees it; ecef: as an Earth-fixed observer sees it).

    Returns:
        The field, an (N, 3) float64 array [T]; with ``rate``, a tuple (field [T], rate [T/s]).

    Raises:
        ValueError: with dipole-csv's message for a bad parameter, or for a time out of range.
    """
    t = _float64_vector("t_s", t_s)
    out = _core.orbit_field(
        t, int(n), _opt(inclination_deg), _opt(r0_km), _opt(altitude_km), _opt(tilt_deg),
        _opt(moment), _opt(mu), _opt(earth_rate), float(raan_deg), float(arg_lat_deg),
        float(gmst_deg), float(pole_lon_deg), str(frame), bool(rate))
    return out


def _opt(v: Optional[float]) -> Optional[float]:
    return None if v is None else float(v)


def field(
    model: str,
    year: ArrayLike,
    radius_km: ArrayLike,
    colat_deg: ArrayLike,
    elon_deg: ArrayLike,
    *,
    geodetic: bool = False,
    max_degree: Optional[int] = None,
) -> np.ndarray:
    """The geomagnetic field at points, as ``dipole-field`` computes it.

    The four inputs broadcast together (numpy rules) and are flattened in C order.

    Args:
        model: "igrf" (IGRF-14), "dipole" (the epoch's centred dipole, degree 1 of IGRF-14) or
            "wmm" (WMM2025).
        year: decimal year, in [1900, 2035]; after 2030 the secular variation is extrapolated
            (a warning). With "wmm" in [2025, 2030], no extrapolation.
        radius_km: geocentric radius [km], in [3485, 100000]; with ``geodetic`` the altitude
            above the WGS84 ellipsoid [km], in [-2500, 100000].
        colat_deg: colatitude [deg], geocentric (geodetic with ``geodetic``), in [0, 180].
        elon_deg: east longitude [deg], in [-360, 360].
        geodetic: geodetic inputs, and the output in the geodetic north/east/down frame.
        max_degree: truncate the model at this degree, in [1, 13] (igrf) or [1, 12] (wmm).

    Returns:
        An (N, 4) float64 array: X north, Y east, Z down, F [nT].

    Raises:
        ValueError: dipole-field's message for a bad model, degree or point (the point named by
            its index in the flattened broadcast), or for inputs that do not broadcast.
    """
    out, late = _core.field(str(model), *_broadcast_points(year, radius_km, colat_deg, elon_deg),
                            bool(geodetic),
                            None if max_degree is None else _integer("max_degree", max_degree))
    _warn_late(late)
    return out


def _broadcast_points(year, radius_km, colat_deg, elon_deg):
    """The four point inputs broadcast together (numpy rules), flattened in C order."""
    arrays = [np.asarray(a, dtype=np.float64) for a in (year, radius_km, colat_deg, elon_deg)]
    try:  # equal shapes (e.g. four scalars) need no broadcast: a few microseconds less
        same = all(a.shape == arrays[0].shape for a in arrays)
        broadcast = arrays if same else np.broadcast_arrays(*arrays)
    except ValueError:
        shapes = ", ".join(str(a.shape) for a in arrays)
        raise ValueError(
            f"year, radius_km, colat_deg, elon_deg: shapes {shapes} do not broadcast; "
            "allowed: shapes that broadcast together") from None
    return [np.ascontiguousarray(b).reshape(-1) for b in broadcast]


def _warn_late(late: int) -> None:
    if late:
        warnings.warn("year after 2030.0: the 2025-2030 secular variation is extrapolated "
                      "beyond its span", stacklevel=3)


def gradient(
    model: str,
    year: ArrayLike,
    radius_km: ArrayLike,
    colat_deg: ArrayLike,
    elon_deg: ArrayLike,
    *,
    geodetic: bool = False,
    max_degree: Optional[int] = None,
) -> np.ndarray:
    """The gradient tensor of the field at points, as ``dipole-field --gradient`` computes it.

    The arguments are those of :func:`field`. G[k, i, j] = dB_i/ds_j [nT/km], B = (X, Y, Z) and
    s the displacement along north, east, down of point k's NED basis (geocentric, or geodetic
    with ``geodetic``): G_NED = C G_E C^T, the tensor of the fixed Earth-fixed field, symmetric
    and trace-free (it is not the derivative of the NED components while moving). Analytic
    (IGRF-14, WMM2025: the spherical-harmonic synthesis differentiated; dipole: closed form).

    Returns:
        An (N, 3, 3) float64 array [nT/km].

    Raises:
        ValueError: dipole-field's message for a bad model, degree or point, as for field().
    """
    out, late = _core.gradient(str(model),
                               *_broadcast_points(year, radius_km, colat_deg, elon_deg),
                               bool(geodetic),
                               None if max_degree is None else _integer("max_degree", max_degree))
    _warn_late(late)
    return out


def _integer(name: str, v) -> int:
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
        raise ValueError(f"{name}: {v!r}; allowed: an integer")
    return int(v)


GPElements = _core.GPElements


def read_gp(path_or_text: Union[str, bytes, "os.PathLike[str]"]) -> List[GPElements]:
    """The GP element sets of a file or a text, as ``dipole-track --gp`` reads them.

    Args:
        path_or_text: a path (str or os.PathLike), or the text itself: a str holding a line
            break is read as text. CCSDS OMM KVN (502.0-B-3, versions 2.0 and 3.0; one message
            or several) or XML (one <omm> or an <ndm> of them), CelesTrak's or Space-Track's
            JSON, CelesTrak's CSV, or two- and three-line TLEs, told from the content.

    Returns:
        A list of :class:`GPElements` in the file's order (SI attributes; see its docstring).

    Raises:
        ValueError: "path_or_text: ..." with dipole-track's one-line message naming the file (or
            the text), the line, the object and the field; a catalogue number twice; no set.
    """
    if isinstance(path_or_text, os.PathLike):
        return _core.read_gp(os.fspath(path_or_text), True)
    if isinstance(path_or_text, (bytes, bytearray)):  # the content, as a file would give it
        try:
            return _core.read_gp(bytes(path_or_text).decode("utf-8"), False)
        except UnicodeDecodeError as e:
            raise ValueError(f"path_or_text: byte {e.start} is not UTF-8") from None
    if not isinstance(path_or_text, str):
        raise TypeError(
            f"path_or_text: {type(path_or_text).__name__}; allowed: a path, a str or bytes")
    # A JSON or XML text can be one line (CelesTrak's JSON is): no file name starts like it.
    is_text = ("\n" in path_or_text or "\r" in path_or_text
               or path_or_text.lstrip("\ufeff \t").startswith(("{", "[", "<")))
    return _core.read_gp(path_or_text, not is_text)


@overload
def tle_states(line1: str, line2: str, utc: ArrayLike) -> Tuple[np.ndarray, np.ndarray]: ...
@overload
def tle_states(line1: GPElements, line2: ArrayLike) -> Tuple[np.ndarray, np.ndarray]: ...
@overload
def tle_states(line1: GPElements, *, utc: ArrayLike) -> Tuple[np.ndarray, np.ndarray]: ...


def tle_states(line1, line2=None, utc=None):
    """TEME states from SGP4 for a two-line element set, or for a GP element set.

    ``tle_states(line1, line2, utc)``, or ``tle_states(elements, utc)`` (``utc`` positional or
    by name) with a :class:`GPElements` of :func:`read_gp` in place of the two lines.

    Args:
        line1, line2: the TLE's two 69-character data lines (checksums verified).
        utc: UTC times, anything numpy turns into datetime64 (a datetime64 array, ISO strings),
            a scalar or a 1-D array, from 1972 on. datetime64 has no leap seconds. The time
            since epoch is counted in UTC days of 86400 s, as SGP4's element sets are fitted.

    Returns:
        (positions [km], velocities [km/s]), each an (N, 3) float64 array in TEME.

    Raises:
        ValueError: for a bad TLE (the line, column and problem), a time before 1972 or NaT,
            or an SGP4 error at a time (its code and meaning).
    """
    if isinstance(line1, GPElements):
        if (line2 is None) == (utc is None):
            raise ValueError("utc: %s; allowed: tle_states(elements, utc)"
                             % ("missing" if utc is None else "given twice"))
        return _core.gp_states(line1, _utc_ns(utc if line2 is None else line2).view(np.int64))
    if line2 is None or utc is None:
        raise ValueError("utc: missing; allowed: tle_states(line1, line2, utc) or "
                         "tle_states(elements, utc)")
    ns = _utc_ns(utc).view(np.int64)
    return _core.tle_states(str(line1), str(line2), ns)


def _utc_ns(utc: ArrayLike) -> np.ndarray:
    t = np.asarray(utc)
    if not np.issubdtype(t.dtype, np.datetime64):
        t = t.astype("datetime64[ns]")
    if t.ndim > 1:
        raise ValueError(f"utc: shape {t.shape}; allowed: a scalar or a 1-D array")
    return np.ascontiguousarray(np.atleast_1d(t.astype("datetime64[ns]", copy=False)))


def _states(name: str, value: ArrayLike) -> np.ndarray:
    a = np.asarray(value, dtype=np.float64)
    if a.ndim == 1 and a.shape[0] == 3:
        a = a.reshape(1, 3)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{name}: shape {a.shape}; allowed: (N, 3) or (3,)")
    return np.ascontiguousarray(a)


def track(
    utc: ArrayLike,
    r_km: ArrayLike,
    v_km_s: ArrayLike,
    *,
    frame_in: str = "gcrf",
    model: str = "igrf",
    frame: str = "itrf",
    rate: bool = False,
    max_degree: Optional[int] = None,
    dut1_s: float = 0.0,
    xp_arcsec: float = 0.0,
    yp_arcsec: float = 0.0,
) -> "dict[str, np.ndarray]":
    """The field along a trajectory, as ``dipole-track`` computes it for an ephemeris of these
    states read at its own epochs.

    Each sample's model time follows its own UTC time (the decimal year of that instant).

    Args:
        utc: UTC times, anything numpy turns into datetime64 (a datetime64 array, ISO strings),
            a scalar or a 1-D array, from 1972 on. datetime64 has no leap seconds.
        r_km: positions [km], (N, 3), in ``frame_in``.
        v_km_s: velocities [km/s], (N, 3), in ``frame_in``.
        frame_in: "gcrf", "eme2000", "teme" or "itrf" (``--ephemeris-frame``).
        model: "igrf" (IGRF-14), "wmm" (WMM2025, times in 2025.0-2030.0) or "dipole" (IGRF-14's
            centred dipole of each sample's year).
        frame: the field's frame, "gcrf", "teme", "itrf", "ned" (geodetic) or "orbit".
        rate: also the field's time derivative seen in that frame [T/s].
        max_degree: truncate the model at this degree (igrf: [1, 13], wmm: [1, 12]).
        dut1_s: UT1 - UTC [s], |dut1_s| < 0.9; xp_arcsec, yp_arcsec: polar motion [arcsec].

    Returns:
        A dict of 1-D arrays named as dipole-track's columns: "utc" (the times given, as
        datetime64[ns]), "t_s" (SI seconds since the first sample, leap seconds counted),
        "x_itrf_km" ... "alt_km", the field [T] ("Bx_ITRF_T", ... or "BN_T", ...), "B_T", and
        with ``rate`` the rate columns ("dBx_ITRF_dt_T_s", ...).

    Raises:
        ValueError: with dipole-track's message for a bad option, or naming the bad sample (a
            NaT, a time before 1972, a state that is not finite, a year outside the model).
    """
    t = _utc_ns(utc)
    r = _states("r_km", r_km)
    v = _states("v_km_s", v_km_s)
    names, values = _core.track(
        t.view(np.int64), r, v, str(frame_in), str(model), str(frame), bool(rate),
        None if max_degree is None else _integer("max_degree", max_degree), float(dut1_s),
        float(xp_arcsec), float(yp_arcsec))
    columns = np.ascontiguousarray(values.T)  # each column contiguous
    out = {"utc": t}
    for j, name in enumerate(names):
        out[name] = columns[j]
    return out
