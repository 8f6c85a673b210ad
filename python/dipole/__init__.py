"""Earth's magnetic field along a satellite orbit: the dipole C++ library (include/dipole) for
Python, the same numbers as its command-line apps to the bit.

Units: the field in tesla everywhere (its rate in T/s, its gradient in T/m), positions in km,
angles in degrees where the names say so. Array arguments broadcast with numpy's rules and
results have the shape ``broadcast_shape + (k,)`` (a scalar input gives ``(k,)``). Times are
numpy.datetime64 (any unit), datetime.datetime (naive = UTC), pandas Timestamp/DatetimeIndex or
astropy Time; durations numpy.timedelta64, datetime.timedelta or seconds; where a year is taken,
decimal years too. The C++ core runs with the GIL released: calls run in parallel from several
threads. Bad values raise ValueError naming the argument and its index; a wrong type TypeError.
"""
from __future__ import annotations

import os
import warnings
from typing import Any, List, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

from . import _core
from ._convert import (broadcast, check_range, durations_s, fspath_or_none, index_text, is_time,
                       real_array, times_ns, tle_line)
from ._attitude import *  # noqa: F401,F403 (calibration, Sun, attitude, states)
from ._attitude import __all__ as _attitude_all
from ._models import FILE_MODELS, file_model

__version__: str = _core.__version__
__all__ = ["__version__", "decimal_year", "orbit_field", "field", "gradient", "track",
           "tle_states", "read_gp", "load_model", "load_eop", "load_leap_seconds", "GPElements",
           "Model", "EOP", "LeapSeconds", "Satellite", "Ephemeris", "Magnetometer"]

ArrayLike = npt.ArrayLike
GPElements = _core.GPElements
Model = _core.Model
EOP = _core.EOP
LeapSeconds = _core.LeapSeconds

#: Positions of a track's states: |r| in this range [km] (dipole-field's radius range), so that
#: metres given for kilometres are refused, not read as an orbit a thousand times higher.
RADIUS_RANGE_KM = (3485.0, 100000.0)
__all__ += _attitude_all


def _ns_int(ns: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(ns.reshape(-1)).view(np.int64)


def decimal_year(times: Any, *, leap_seconds: Any = None) -> Union[float, np.ndarray]:
    """The decimal year of UTC times with the library's convention (the models' time argument):
    year + (days since 1 January 00:00 UTC) / (days in that year, 365 or 366), a day counted as
    one whatever its length. 2024-03-01 is 2024 + 60/366.

    Args:
        times: UTC times (numpy.datetime64 of any unit, datetime.datetime, pandas Timestamp or
            DatetimeIndex, astropy Time), from 1972 on.
        leap_seconds: a leap-second table (:func:`load_leap_seconds`, or its path) whose leap
            seconds lengthen their days, as ``dipole-track --leap-seconds``; default: the
            built-in table.

    Returns:
        float64 of the input's shape (a float for a scalar).
    """
    ns = times_ns("times", times)
    out = _core.decimal_year(_ns_int(ns), "times", _leap_args(leap_seconds)).reshape(ns.shape)
    return float(out) if out.ndim == 0 else out


def _years(name: str, value: Any) -> Tuple[np.ndarray, Optional[np.ndarray]]:
    """(decimal years, the times given or None) of a time argument that takes years too."""
    if is_time(value):
        ns = times_ns(name, value)
        return _core.decimal_year(_ns_int(ns), name, None).reshape(ns.shape), ns
    return real_array(name, value), None


# ---- orbit_field: dipole-csv --------------------------------------------------------------


def orbit_field(
    t_s: Any,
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
    """The closed-form tilted-dipole field [T] along the report's circular orbit.

    The same numbers as ``dipole-csv`` with the same options, columns Hx, Hy, Hz [T] (and with
    ``rate`` dH/dt [T/s]).

    Args:
        t_s: durations since the orbit's t = 0: seconds (numbers), numpy.timedelta64 of a fixed
            unit or datetime.timedelta (converted exactly to the nearest double), any shape,
            |t| <= 1e9 s. A time (datetime64, datetime) is a TypeError.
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
        rate: also return dH/dt [T/s] in that frame.

    Returns:
        The field [T], shape ``t_s.shape + (3,)``; with ``rate`` the tuple (field [T], rate [T/s]).

    Raises:
        ValueError: naming the argument (and the index of a time out of range).
        TypeError: for a time where a duration is taken.
    """
    ts = durations_s("t_s", t_s)
    check_range("t_s", ts, -1e9, 1e9, " s")
    out = _core.orbit_field(
        np.ascontiguousarray(ts.reshape(-1)), int(n), _opt(inclination_deg), _opt(r0_km),
        _opt(altitude_km), _opt(tilt_deg), _opt(moment), _opt(mu), _opt(earth_rate),
        float(raan_deg), float(arg_lat_deg), float(gmst_deg), float(pole_lon_deg), str(frame),
        bool(rate))
    if rate:
        return out[0].reshape(ts.shape + (3,)), out[1].reshape(ts.shape + (3,))
    return out.reshape(ts.shape + (3,))


def _opt(v: Optional[float]) -> Optional[float]:
    return None if v is None else float(v)


# ---- field and gradient: dipole-field -----------------------------------------------------


def _model_args(model: Union[str, Model]) -> Tuple[str, Optional[Model]]:
    if isinstance(model, Model):
        return "", model
    if not isinstance(model, str):
        raise TypeError(f"model: {type(model).__name__}; allowed: a built-in model's name "
                        "('igrf', 'wmm', 'dipole', 'wmmhr') or a Model from load_model()")
    if model in FILE_MODELS:  # wmmhr: the package's data/WMMHR2025.COF (_models.py)
        return "", file_model(model)
    if model not in _core.model_words():  # the core's words and wmmhr, as dipole-field words it
        raise ValueError(f"model: '{model}' is not a known choice; allowed: one of "
                         + ", ".join(list(_core.model_words()) + list(FILE_MODELS)))
    return model, None


def _field_points(model, time, radius_km, colat_deg, elon_deg, geodetic):
    name, loaded = _model_args(model)
    second = "altitude_km" if geodetic else "radius_km"
    ranges, warn_after, display = _core.point_ranges(name, loaded, bool(geodetic))
    years, ns = _years("time", time)
    args = [years, real_array(second, radius_km), real_array("colat_deg", colat_deg),
            real_array("elon_deg", elon_deg)]
    names = ["time", second, "colat_deg", "elon_deg"]
    units = [" (decimal year)", " km", " deg", " deg"]
    for j, (arg_name, a, (lo, hi)) in enumerate(zip(names, args, ranges)):
        check_range(arg_name, a, lo, hi, units[j], ns if j == 0 and ns is not None else None)
    shape, flat = broadcast(names, args)
    return name, loaded, shape, flat, warn_after, display


def _warn_late(late: int, warn_after: float, display: str) -> None:
    if late:
        warnings.warn(f"{late} point(s) after {warn_after:g}: {display}'s secular variation is "
                      "extrapolated beyond its span", stacklevel=3)


def field(
    model: Union[str, Model],
    time: Any,
    radius_km: ArrayLike,
    colat_deg: ArrayLike,
    elon_deg: ArrayLike,
    *,
    geodetic: bool = False,
    max_degree: Optional[int] = None,
) -> np.ndarray:
    """The geomagnetic field [T] at points, as ``dipole-field`` computes it (which writes the
    same numbers in nT: these times 1e9).

    The four point arguments broadcast together (numpy's rules).

    Args:
        model: "igrf" (IGRF-14), "dipole" (the epoch's centred dipole, degree 1 of IGRF-14),
            "wmm" (WMM2025), "wmmhr" (WMMHR2025, degree 133: the package's copy of
            data/WMMHR2025.COF, read at the first use), or a Model from :func:`load_model`.
        time: decimal years, or UTC times (datetime64, datetime, pandas, astropy; the decimal
            year of :func:`decimal_year`). IGRF: [1900, 2035], after 2030 the secular variation
            is extrapolated (a warning); WMM: [2025, 2030].
        radius_km: geocentric radius [km], in [3485, 100000]; with ``geodetic`` the altitude
            above the WGS84 ellipsoid [km], in [-2500, 100000] (named altitude_km in errors).
        colat_deg: colatitude [deg], geocentric (geodetic with ``geodetic``), in [0, 180].
        elon_deg: east longitude [deg], in [-360, 360].
        geodetic: geodetic inputs, and the output in the geodetic north/east/down frame.
        max_degree: truncate the model at this degree.

    Returns:
        float64, shape ``broadcast_shape + (4,)``: X north, Y east, Z down, F [T].

    Raises:
        ValueError: naming the argument and index of a value out of range
            (``colat_deg[3]: 181.0 deg outside [0, 180]``), a bad model or degree, or shapes
            that do not broadcast.
    """
    name, loaded, shape, flat, warn_after, display = _field_points(
        model, time, radius_km, colat_deg, elon_deg, geodetic)
    out, late = _core.field(name, loaded, *flat, bool(geodetic),
                            None if max_degree is None else _integer("max_degree", max_degree))
    _warn_late(late, warn_after, display)
    return out.reshape(shape + (4,))


def gradient(
    model: Union[str, Model],
    time: Any,
    radius_km: ArrayLike,
    colat_deg: ArrayLike,
    elon_deg: ArrayLike,
    *,
    geodetic: bool = False,
    max_degree: Optional[int] = None,
) -> np.ndarray:
    """The gradient tensor [T/m] of the field at points, as ``dipole-field --gradient``
    computes it (which writes the same numbers in nT/km: these times 1e12).

    The arguments are those of :func:`field`. G[..., i, j] = dB_i/ds_j [T/m], B = (X, Y, Z) and
    s the displacement along north, east, down of the point's NED basis (geocentric, or
    geodetic with ``geodetic``): the tensor of the fixed Earth-fixed field, symmetric and
    trace-free. Analytic (the spherical-harmonic synthesis differentiated; dipole: closed form).

    Returns:
        float64, shape ``broadcast_shape + (3, 3)`` [T/m].

    Raises:
        ValueError: as for field().
    """
    name, loaded, shape, flat, warn_after, display = _field_points(
        model, time, radius_km, colat_deg, elon_deg, geodetic)
    out, late = _core.gradient(name, loaded, *flat, bool(geodetic),
                               None if max_degree is None else _integer("max_degree", max_degree))
    _warn_late(late, warn_after, display)
    return out.reshape(shape + (3, 3))


def _integer(name: str, v: Any) -> int:
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
        raise TypeError(f"{name}: {v!r}; allowed: an integer")
    return int(v)


def load_model(path: Union[str, "os.PathLike[str]"]) -> Model:
    """A geomagnetic model read from a coefficient file, as ``dipole-field --model-file`` reads
    it: NOAA's WMM-format .COF (WMM2010 to WMM2025, WMMHR2025), IAGA's IGRF table
    (igrf14coeffs.txt) or an SHC file. Pass it as ``model=`` to :func:`field` and
    :func:`gradient`.

    Raises:
        ValueError: "path: FILE line N: ..." naming what is wrong.
    """
    p = fspath_or_none(path)
    if p is None:
        raise TypeError(f"path: {type(path).__name__}; allowed: a path")
    return _core.load_model(p)


def load_eop(path: Union[str, "os.PathLike[str]"]) -> EOP:
    """An Earth-orientation series (UT1 - UTC, polar motion, dX/dY) read from an IERS
    finals2000A / finals.all, an IERS EOP 14/20 C04 or CelesTrak's EOP-All.csv, as
    ``dipole-track --eop`` reads it. Pass it (or the path) as ``eop=`` to the track functions.

    Raises:
        ValueError: "path: FILE line N, column C: ..." naming what is wrong.
    """
    p = fspath_or_none(path)
    if p is None:
        raise TypeError(f"path: {type(path).__name__}; allowed: a path")
    return _core.load_eop(p)


def load_leap_seconds(path: Union[str, "os.PathLike[str]"]) -> LeapSeconds:
    """A leap-second table (TAI - UTC steps and the table's expiry) read from an IERS
    Leap_Second.dat or an IETF leap-seconds.list (its SHA-1 line checked), the format told from
    the content, as ``dipole-track --leap-seconds`` reads it. Pass it (or the path) as
    ``leap_seconds=`` to the track functions and :func:`decimal_year`: every UTC time is then
    read with its leap seconds, and a time after its expiry (not the built-in table's) warns.

    Raises:
        ValueError: "path: FILE line N column C: ..." naming what is wrong.
    """
    p = fspath_or_none(path)
    if p is None:
        raise TypeError(f"path: {type(path).__name__}; allowed: a path")
    return _core.load_leap_seconds(p)


def _leap_args(leap_seconds: Any) -> Optional[LeapSeconds]:
    if leap_seconds is None or isinstance(leap_seconds, LeapSeconds):
        return leap_seconds
    if fspath_or_none(leap_seconds) is None:
        raise TypeError(f"leap_seconds: {type(leap_seconds).__name__}; allowed: a LeapSeconds "
                        "of load_leap_seconds() or a path")
    return load_leap_seconds(leap_seconds)


# ---- GP element sets and SGP4 -------------------------------------------------------------


def _gp_text(text: str) -> str:
    """Each line's trailing blanks and carriage return stripped: what TLE files from other tools
    carry, and nothing the formats give a meaning."""
    return "\n".join(line.rstrip(" \t\r") for line in text.split("\n"))


def read_gp(path_or_text: Union[str, bytes, "os.PathLike[str]"]) -> List[GPElements]:
    """The GP element sets of a file or a text, as ``dipole-track --gp`` reads them.

    Args:
        path_or_text: a path (str or os.PathLike), or the text itself (str or bytes): a str
            holding a line break, or starting like JSON or XML, is text. CCSDS OMM KVN or XML,
            CelesTrak's or Space-Track's JSON, CelesTrak's CSV, or two- and three-line TLEs
            (trailing blanks and \\r stripped), told from the content.

    Returns:
        A list of :class:`GPElements` in the file's order.

    Raises:
        ValueError: naming the file (or "path_or_text"), the line, the object and the field.
    """
    if isinstance(path_or_text, (bytes, bytearray)):
        try:
            text = bytes(path_or_text).decode("utf-8")
        except UnicodeDecodeError as e:
            raise ValueError(f"path_or_text: byte {e.start} is not UTF-8") from None
        return _core.read_gp(_gp_text(text), "path_or_text")
    if isinstance(path_or_text, os.PathLike) or (
            isinstance(path_or_text, str) and not (
                "\n" in path_or_text or "\r" in path_or_text
                or path_or_text.lstrip("\ufeff \t").startswith(("{", "[", "<")))):
        path = os.fspath(path_or_text)
        try:
            with open(path, "rb") as f:
                data = f.read()
        except OSError as e:
            raise ValueError(f"path_or_text: {path}: {e.strerror}") from None
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as e:
            raise ValueError(f"path_or_text: {path}: byte {e.start} is not UTF-8") from None
        return _core.read_gp(_gp_text(text), path)
    if not isinstance(path_or_text, str):
        raise TypeError(
            f"path_or_text: {type(path_or_text).__name__}; allowed: a path, a str or bytes")
    return _core.read_gp(_gp_text(path_or_text), "path_or_text")


def _states_shape(ns: np.ndarray, r: np.ndarray, v: np.ndarray):
    return r.reshape(ns.shape + (3,)), v.reshape(ns.shape + (3,))


@overload
def tle_states(line1: Union[str, bytes], line2: Union[str, bytes],
               utc: Any) -> Tuple[np.ndarray, np.ndarray]: ...
@overload
def tle_states(line1: GPElements, line2: Any) -> Tuple[np.ndarray, np.ndarray]: ...


def tle_states(line1, line2=None, utc=None):
    """TEME states from SGP4: ``tle_states(line1, line2, utc)`` or ``tle_states(elements,
    utc)`` with a :class:`GPElements`. The same as ``Satellite.from_tle(line1,
    line2).states(utc)``.

    Returns:
        (positions [km], velocities [km/s]), each of shape ``utc.shape + (3,)``, TEME.
    """
    if isinstance(line1, GPElements):
        if (line2 is None) == (utc is None):
            raise TypeError("tle_states(elements, utc): utc %s"
                            % ("missing" if utc is None else "given twice"))
        return Satellite.from_gp(line1).states(utc if line2 is None else line2, name="utc")
    if line2 is None or utc is None:
        raise TypeError("tle_states(line1, line2, utc): utc missing")
    return Satellite.from_tle(line1, line2).states(utc, name="utc")


# ---- tracks: dipole-track ------------------------------------------------------------------


class Magnetometer:
    """A magnetometer as dipole-track's flags describe it (docs/magnetometer.md):
    m_S = sat(Q(M C_SB B_B + bias + drift + noise)), read at every sample of a track.

    Args:
        noise_density: white-noise density [T/sqrt(Hz)], in [0, 1e-3] (--mag-noise); sigma
            per sample noise_density * sqrt(f_s / 2), f_s = 1 / the times' spacing.
        bias: constant bias in sensor axes [T], three numbers (--mag-bias).
        drift: (sigma [T], tau [s]) of a Gauss-Markov bias drift (--mag-drift).
        matrix: M (scale, misalignment, soft iron), 3 x 3 or nine numbers row by row.
        mount: the mounting C_SB as (qw, qx, qy, qz), norm 1 within 1e-6 (--mag-mount).
        lsb: quantisation step [T], in (0, 1] (--mag-lsb).
        range: saturation at +-range [T], in (0, 1] (--mag-range).
        seed: the noise seed, >= 0 (--seed): (seed, k, axis) fixes every random number.

    Noise and drift need evenly spaced times (a Satellite's track on a regular grid): sample k
    is round(t / spacing), t from the element set's epoch, as dipole-track --tle --step counts.
    """

    def __init__(self, *, noise_density: float = 0.0, bias: Optional[ArrayLike] = None,
                 drift: Optional[Tuple[float, float]] = None,
                 matrix: Optional[ArrayLike] = None, mount: Optional[ArrayLike] = None,
                 lsb: Optional[float] = None, range: Optional[float] = None,  # noqa: A002
                 seed: int = 1) -> None:
        a = _core.MagnetometerArgs()
        a.noise_density = _real_in("noise_density", noise_density, 0.0, 1e-3)
        a.bias = _finite_list("bias", bias, (3,))
        a.matrix = _finite_list("matrix", matrix, (3, 3), (9,))
        a.mount = _finite_list("mount", mount, (4,))
        if drift is not None:
            d = _finite_list("drift", drift, (2,))
            if not (d[0] >= 0.0 and d[1] > 0.0):
                raise ValueError(f"drift: {tuple(d)}; allowed: (sigma >= 0 T, tau > 0 s)")
            a.drift_sigma, a.drift_tau = d
        if lsb is not None:
            a.lsb = _real_in("lsb", lsb, 0.0, 1.0, open_lo=True)
        if range is not None:
            a.range = _real_in("range", range, 0.0, 1.0, open_lo=True)
        a.seed = _integer("seed", seed)
        if a.seed < 0:
            raise ValueError(f"seed: {a.seed}; allowed: >= 0")
        self._args = a

    def __repr__(self) -> str:
        a = self._args
        return (f"Magnetometer(noise_density={a.noise_density!r}, bias={a.bias or None}, "
                f"drift={None if a.drift_sigma is None else (a.drift_sigma, a.drift_tau)}, "
                f"matrix={a.matrix or None}, mount={a.mount or None}, lsb={a.lsb}, "
                f"range={a.range}, seed={a.seed})")


def _real_in(name: str, v: Any, lo: float, hi: float, open_lo: bool = False) -> float:
    x = float(v)
    if not (x > lo if open_lo else x >= lo) or not x <= hi:
        raise ValueError(f"{name}: {x!r} outside {'(' if open_lo else '['}{lo:g}, {hi:g}]")
    return x


def _finite_list(name: str, v: Any, *shapes: Tuple[int, ...]) -> List[float]:
    if v is None:
        return []
    a = real_array(name, v)
    if a.shape not in shapes:
        raise ValueError(f"{name}: shape {a.shape}; allowed: {' or '.join(map(str, shapes))}")
    bad = ~np.isfinite(a)
    if bad.any():
        k = int(np.flatnonzero(bad.ravel())[0])
        raise ValueError(f"{index_text(name, a.shape, k)}: {float(a.ravel()[k])!r} is not finite")
    return [float(x) for x in a.ravel()]


_NO_Q = np.zeros(0)
_NO_NS = np.zeros(0, dtype=np.int64)


def _attitude_args(attitude: Any):
    """(kind, q, series times ns, series quaternions) for the core."""
    if attitude is None:
        return "", _NO_Q, _NO_NS, _NO_Q
    if isinstance(attitude, str):
        if attitude != "orbit":
            raise ValueError(f"attitude: {attitude!r}; allowed: 'orbit', a quaternion "
                             "(qw, qx, qy, qz) or (times, quaternions (M, 4))")
        return "orbit", _NO_Q, _NO_NS, _NO_Q
    if isinstance(attitude, tuple) and len(attitude) == 2:
        ns = times_ns("attitude times", attitude[0]).reshape(-1)
        q = real_array("attitude quaternions", attitude[1])
        if q.shape != (ns.shape[0], 4):
            raise ValueError(f"attitude quaternions: shape {q.shape}; allowed: "
                             f"({ns.shape[0]}, 4), one (qw, qx, qy, qz) per time")
        bad = ~np.isfinite(q)
        if bad.any():
            k = int(np.flatnonzero(bad.ravel())[0])
            raise ValueError(f"{index_text('attitude quaternions', q.shape, k)}: "
                             f"{float(q.ravel()[k])!r} is not finite")
        return ("series", _NO_Q, np.ascontiguousarray(ns).view(np.int64),
                np.ascontiguousarray(q.reshape(-1)))
    q = np.array(_finite_list("attitude", attitude, (4,)))
    return "inertial", q, _NO_NS, _NO_Q


def _eop_args(eop: Any, dut1_s, xp_arcsec, yp_arcsec):
    if eop is not None:
        for name, v in (("dut1_s", dut1_s), ("xp_arcsec", xp_arcsec), ("yp_arcsec", yp_arcsec)):
            if v is not None:
                raise ValueError(f"eop and {name}: allowed: one of them (the series' values or "
                                 "the constants)")
        if not isinstance(eop, EOP):
            eop = load_eop(eop)
    return (eop, float(dut1_s or 0.0), float(xp_arcsec or 0.0), float(yp_arcsec or 0.0))


def _track_model(model: Any) -> Tuple[str, Optional[Model]]:
    """(a built-in word, None) or ("", the loaded Model): dipole-track's --model or
    --model-file."""
    if isinstance(model, Model):
        return "", model
    if not isinstance(model, str):
        raise TypeError(f"model: {type(model).__name__}; allowed: 'igrf', 'wmm', 'dipole', "
                        "'wmmhr' or a Model from load_model()")
    if model in FILE_MODELS:  # wmmhr: the package's data/WMMHR2025.COF, as --model-file
        return "", file_model(model)
    return model, None


def _table(names: Sequence[str], values: np.ndarray, utc_us: np.ndarray,
           notes: Sequence[str]) -> np.ndarray:
    """dipole-track's rows as the structured array np.load gives for its --format npy."""
    for note in notes:
        warnings.warn(note, stacklevel=4)
    dtype = np.dtype([("utc", "<M8[us]")] + [(n, "<f8") for n in names])
    out = np.empty(values.shape[0], dtype=dtype)
    out["utc"] = utc_us.view("datetime64[us]")
    for j, n in enumerate(names):
        out[n] = values[:, j]
    return out


_TRACK_DOC = """
        times: UTC times (datetime64 any unit, datetime, pandas, astropy), 1-D (a scalar gives
            one row).
        model: "igrf" (IGRF-14), "wmm" (WMM2025, 2025.0 to 2030.0), "dipole", "wmmhr"
            (WMMHR2025, degree 133, 2025.0 to 2030.0) or a Model from :func:`load_model`
            (``dipole-track --model-file``: the file's degree, epochs and span).
        frame: the field's frame: "gcrf", "teme", "itrf", "ned" (local geodetic), "orbit" or
            "body" (the attitude's axes; needs ``attitude``).
        rate: add the field's time derivative seen in that frame [T/s].
        max_degree: truncate the model at this degree.
        eop: an Earth-orientation series (:func:`load_eop`, or its path): UT1 - UTC and polar
            motion interpolated at each sample (not with the constants below).
        dut1_s, xp_arcsec, yp_arcsec: constant UT1 - UTC [s] and polar motion [arcsec]
            (default 0).
        leap_seconds: a leap-second table (:func:`load_leap_seconds`, or its path) for every
            UTC time (``dipole-track --leap-seconds``); default: the built-in table.
        attitude: C_BN of the body (v_B = C_BN v_N, N = GCRF): a quaternion (qw, qx, qy, qz),
            "orbit" (the orbit frame's axes) or (times, quaternions (M, 4)) SLERPed between.
        magnetometer: a :class:`Magnetometer`; adds its reading mx_S_T, my_S_T, mz_S_T [T]
            (needs ``attitude``).

    Returns:
        The structured array ``np.load`` gives for ``dipole-track --format npy`` with the same
        options, bit for bit: utc (datetime64[us]), t_s [s since the first sample], x_itrf_km,
        y_itrf_km, z_itrf_km, lat_deg, lon_deg, alt_km, the field [T] (Bx_ITRF_T, ... or BN_T,
        BE_T, BD_T), B_T, with ``rate`` dBx_..._dt_T_s ..., with a magnetometer mx_S_T, my_S_T,
        mz_S_T. ``pandas.DataFrame(result)`` takes it as is.

    Raises:
        ValueError: naming the argument and the sample index.
"""


class Satellite:
    """A satellite given by a GP element set, propagated with SGP4 (WGS-72, improved mode) to
    TEME states: :meth:`from_tle` or :meth:`from_gp` (an element set of :func:`read_gp`)."""

    def __init__(self, elements: GPElements) -> None:
        if not isinstance(elements, GPElements):
            raise TypeError(f"elements: {type(elements).__name__}; allowed: a GPElements of "
                            "read_gp()")
        self.elements: GPElements = elements

    @classmethod
    def from_tle(cls, line1: Union[str, bytes], line2: Union[str, bytes]) -> "Satellite":
        """From a TLE's two data lines (str or bytes; trailing blanks and \\r stripped;
        checksums verified). ValueError names the line and column."""
        return cls(_core.gp_of_tle(tle_line("line1", line1), tle_line("line2", line2)))

    @classmethod
    def from_gp(cls, elements: GPElements) -> "Satellite":
        """From a GP element set of :func:`read_gp`."""
        return cls(elements)

    def __repr__(self) -> str:
        return f"Satellite({self.elements!r})"

    def states(self, times: Any, *, name: str = "times") -> Tuple[np.ndarray, np.ndarray]:
        """TEME position [km] and velocity [km/s] at UTC times, each of shape
        ``times.shape + (3,)``. SGP4's time since epoch counts UTC days of 86400 s."""
        ns = times_ns(name, times)
        r, v = _core.gp_states(self.elements, _ns_int(ns), name)
        return _states_shape(ns, r, v)

    def track(self, times: Any, *, model: Union[str, Model] = "igrf", frame: str = "ned",
              rate: bool = False,
              max_degree: Optional[int] = None, eop: Any = None,
              dut1_s: Optional[float] = None, xp_arcsec: Optional[float] = None,
              yp_arcsec: Optional[float] = None, leap_seconds: Any = None, attitude: Any = None,
              magnetometer: Optional[Magnetometer] = None) -> np.ndarray:
        """The field along the satellite's SGP4 track, as ``dipole-track --tle`` (or ``--gp``)
        computes it: times on a regular grid are its ``--start`` (the first time) ``--step``
        (their spacing) grid, timed from the element set's epoch; other times each at its own
        instant.

        Args:"""
        ns = np.atleast_1d(times_ns("times", times))
        eop, dut1, xp, yp = _eop_args(eop, dut1_s, xp_arcsec, yp_arcsec)
        names, values, utc_us, notes = _core.track_gp(
            self.elements, _ns_int(ns), str(frame), *_track_model(model), bool(rate),
            None if max_degree is None else _integer("max_degree", max_degree), dut1, xp, yp,
            eop, _leap_args(leap_seconds), *_attitude_args(attitude),
            _magnetometer_args(magnetometer))
        return _table(names, values, utc_us, notes).reshape(ns.shape)


Satellite.track.__doc__ = (Satellite.track.__doc__ or "") + _TRACK_DOC


def _magnetometer_args(m: Optional[Magnetometer]):
    if m is None:
        return None
    if not isinstance(m, Magnetometer):
        raise TypeError(f"magnetometer: {type(m).__name__}; allowed: a Magnetometer")
    return m._args


_FRAMES_IN = ("gcrf", "eme2000", "teme", "itrf")


class Ephemeris:
    """States from any propagator: UTC times, positions [km] and velocities [km/s] in a frame
    that must be named (``frame=``: "gcrf", "eme2000", "teme" or "itrf"), as dipole-track's
    ``--ephemeris`` CSV with ``--ephemeris-frame``.

    Args:
        times: UTC times (datetime64 any unit, datetime, pandas, astropy), N of them,
            increasing.
        r_km: positions [km], (N, 3); each |r| in [3485, 100000] km.
        v_km_s: velocities [km/s], (N, 3).
        frame: the states' frame (required: TEME states read as GCRF are 30 km off).
    """

    def __init__(self, times: Any, r_km: ArrayLike, v_km_s: ArrayLike, *, frame: str) -> None:
        if frame not in _FRAMES_IN:
            raise ValueError(f"frame: {frame!r}; allowed: one of {', '.join(_FRAMES_IN)}")
        ns = np.atleast_1d(times_ns("times", times)).reshape(-1)
        r = _state_array("r_km", r_km, ns.shape[0])
        v = _state_array("v_km_s", v_km_s, ns.shape[0])
        radius = np.sqrt(np.sum(r * r, axis=1))
        lo, hi = RADIUS_RANGE_KM
        ok = (radius >= lo) & (radius <= hi)
        if not ok.all():
            k = int(np.flatnonzero(~ok)[0])
            raise ValueError(f"r_km[{k}]: |r| = {float(radius[k])!r} km outside [{lo:g}, {hi:g}] "
                             "(positions in km)")
        self.times, self.r_km, self.v_km_s, self.frame = ns, r, v, frame

    def __len__(self) -> int:
        return int(self.times.shape[0])

    def track(self, *, model: Union[str, Model] = "igrf", frame: str = "ned", rate: bool = False,
              max_degree: Optional[int] = None, eop: Any = None,
              dut1_s: Optional[float] = None, xp_arcsec: Optional[float] = None,
              yp_arcsec: Optional[float] = None, leap_seconds: Any = None, attitude: Any = None,
              magnetometer: Optional[Magnetometer] = None) -> np.ndarray:
        """The field at the ephemeris's own epochs, as ``dipole-track --ephemeris`` (without
        ``--step``) computes it: the options are those of :meth:`Satellite.track` (a
        magnetometer's noise and drift need a grid: not here)."""
        eop, dut1, xp, yp = _eop_args(eop, dut1_s, xp_arcsec, yp_arcsec)
        names, values, utc_us, notes = _core.track_ephemeris(
            _ns_int(self.times), self.r_km, self.v_km_s, self.frame, str(frame),
            *_track_model(model), bool(rate),
            None if max_degree is None else _integer("max_degree", max_degree), dut1, xp, yp,
            eop, _leap_args(leap_seconds), *_attitude_args(attitude),
            _magnetometer_args(magnetometer))
        return _table(names, values, utc_us, notes)


def _state_array(name: str, value: ArrayLike, n: int) -> np.ndarray:
    a = real_array(name, value)
    if a.shape == (3,) and n == 1:
        a = a.reshape(1, 3)
    if a.shape != (n, 3):
        raise ValueError(f"{name}: shape {a.shape}; allowed: ({n}, 3), one state per time")
    return np.ascontiguousarray(a)


def track(
    utc: Any,
    r_km: ArrayLike,
    v_km_s: ArrayLike,
    *,
    frame_in: str,
    model: Union[str, Model] = "igrf",
    frame: str = "itrf",
    rate: bool = False,
    max_degree: Optional[int] = None,
    eop: Any = None,
    dut1_s: Optional[float] = None,
    xp_arcsec: Optional[float] = None,
    yp_arcsec: Optional[float] = None,
    leap_seconds: Any = None,
) -> np.ndarray:
    """``Ephemeris(utc, r_km, v_km_s, frame=frame_in).track(...)``: the field along states at
    their own epochs, as dipole-track computes it. ``frame_in`` is required ("gcrf",
    "eme2000", "teme" or "itrf"); the result is that structured array (``out["B_T"]``...)."""
    return Ephemeris(utc, r_km, v_km_s, frame=frame_in).track(
        model=model, frame=frame, rate=rate, max_degree=max_degree, eop=eop, dut1_s=dut1_s,
        xp_arcsec=xp_arcsec, yp_arcsec=yp_arcsec, leap_seconds=leap_seconds)
