"""The package's input conversions: times, durations, shapes and ranges, each refusal naming the
Python argument and the index."""
from __future__ import annotations

import datetime as _dt
import os
from typing import Any, Sequence, Tuple

import numpy as np

_NS_PER_S = 1_000_000_000


def index_text(name: str, shape: Tuple[int, ...], flat: int) -> str:
    """name[i, j] of the element at C-order position flat of an array of that shape."""
    if not shape:
        return name
    idx = np.unravel_index(flat, shape)
    return f"{name}[{', '.join(str(int(i)) for i in idx)}]"


def _is_astropy_time(value: Any) -> bool:
    return type(value).__module__.startswith("astropy.time") and hasattr(value, "utc")


def _is_pandas(value: Any) -> bool:
    return type(value).__module__.split(".")[0] == "pandas"


def _aware_datetime_ns(value: _dt.datetime) -> np.datetime64:
    if value.tzinfo is not None and value.utcoffset() is not None:
        value = value.astimezone(_dt.timezone.utc).replace(tzinfo=None)
    elif value.tzinfo is not None:
        value = value.replace(tzinfo=None)
    return np.datetime64(value, "us").astype("datetime64[ns]")


def times_ns(name: str, value: Any) -> np.ndarray:
    """UTC times as a datetime64[ns] array of the input's shape: numpy.datetime64 (any unit),
    datetime.datetime (naive: UTC; aware: converted), pandas Timestamp, DatetimeIndex or Series
    (aware: converted), astropy Time (its UTC). Anything else (numbers, strings, durations) is a
    TypeError naming the argument."""
    if _is_astropy_time(value):
        # astropy's UTC as datetime64; a time in a leap second (23:59:60), which datetime64
        # cannot name, is refused by astropy itself.
        return np.asarray(value.utc.datetime64).astype("datetime64[ns]")
    if _is_pandas(value):
        import pandas as pd

        if isinstance(value, pd.Timestamp):
            if value.tzinfo is not None:
                value = value.tz_convert("UTC").tz_localize(None)
            return np.asarray(value.to_datetime64()).astype("datetime64[ns]")
        if isinstance(value, pd.DatetimeIndex):
            if value.tz is not None:
                value = value.tz_convert("UTC").tz_localize(None)
            return np.asarray(value.to_numpy()).astype("datetime64[ns]")
        if isinstance(value, pd.Series) and isinstance(value.dtype, pd.DatetimeTZDtype):
            value = value.dt.tz_convert("UTC").dt.tz_localize(None)
        if isinstance(value, (pd.Series, pd.Index)):
            value = value.to_numpy()
    if isinstance(value, _dt.datetime):
        return np.asarray(_aware_datetime_ns(value))
    if isinstance(value, np.datetime64):
        return np.asarray(value).astype("datetime64[ns]")
    a = np.asarray(value)
    if np.issubdtype(a.dtype, np.datetime64):
        return a.astype("datetime64[ns]")
    if a.dtype == object and a.size > 0:
        flat = [times_ns(name, v)[()] for v in a.ravel()]  # each element as a scalar above
        return np.array(flat, dtype="datetime64[ns]").reshape(a.shape)
    raise TypeError(
        f"{name}: {type(value).__name__} of dtype {a.dtype} is not a time; allowed: "
        "numpy.datetime64, datetime.datetime (naive = UTC), pandas Timestamp/DatetimeIndex, "
        "astropy Time")


def is_time(value: Any) -> bool:
    """Whether value is one of the time types times_ns takes (not a number)."""
    if _is_astropy_time(value) or isinstance(value, (_dt.datetime, np.datetime64)):
        return True
    if _is_pandas(value):
        import pandas as pd

        if isinstance(value, (pd.Timestamp, pd.DatetimeIndex)):
            return True
        if isinstance(value, (pd.Series, pd.Index)):
            return np.issubdtype(value.to_numpy().dtype, np.datetime64) or isinstance(
                value.dtype, pd.DatetimeTZDtype)
    a = np.asarray(value)
    if np.issubdtype(a.dtype, np.datetime64):
        return True
    return a.dtype == object and a.size > 0 and all(
        isinstance(v, (_dt.datetime, np.datetime64)) for v in a.ravel())


def durations_s(name: str, value: Any) -> np.ndarray:
    """Durations as float64 seconds of the input's shape: numbers (seconds), numpy.timedelta64
    of a fixed unit, datetime.timedelta, pandas Timedelta/TimedeltaIndex; each converted to the
    double nearest its exact value (integer nanoseconds over 1e9, rounded once). A time (a date)
    or a calendar unit (months, years) is a TypeError."""
    if isinstance(value, _dt.timedelta) and not isinstance(value, np.timedelta64):
        value = np.timedelta64(value.days * 86_400_000_000 + value.seconds * 1_000_000
                               + value.microseconds, "us") if not _is_pandas(value) else \
            np.timedelta64(int(value.value), "ns")
    if _is_pandas(value):
        value = np.asarray(value)
    if is_time(value):
        raise TypeError(f"{name}: a time ({type(value).__name__}) where a duration is taken; "
                        "allowed: seconds as numbers, numpy.timedelta64, datetime.timedelta")
    a = np.asarray(value)
    if a.dtype == object and a.size > 0:
        return np.array([durations_s(name, v)[()] for v in a.ravel()],
                        dtype=np.float64).reshape(a.shape)
    if np.issubdtype(a.dtype, np.timedelta64):
        unit, _ = np.datetime_data(a.dtype)
        if unit in ("Y", "M", "generic"):
            raise TypeError(f"{name}: timedelta64[{unit}] has no fixed length in seconds; "
                            "allowed: a fixed unit (W, D, h, m, s, ms, us, ns, ...)")
        ns = a.astype("timedelta64[ns]").view(np.int64)
        if np.any(ns == np.iinfo(np.int64).min):
            k = int(np.flatnonzero(ns == np.iinfo(np.int64).min)[0])
            raise ValueError(f"{index_text(name, a.shape, k)} is NaT; allowed: a duration")
        if np.all(np.abs(ns) < 2**53):  # exact as doubles: one correctly rounded division
            return ns.astype(np.float64) / 1e9
        # Python's int / int is correctly rounded whatever the size.
        return np.array([int(x) / _NS_PER_S for x in ns.ravel()],
                        dtype=np.float64).reshape(a.shape)
    if a.dtype.kind in "biuf":
        return a.astype(np.float64)
    raise TypeError(f"{name}: {type(value).__name__} of dtype {a.dtype} is not a duration; "
                    "allowed: seconds as numbers, numpy.timedelta64, datetime.timedelta")


def real_array(name: str, value: Any) -> np.ndarray:
    """A float64 array of the input's shape, or TypeError naming the argument."""
    if is_time(value):
        raise TypeError(f"{name}: a time ({type(value).__name__}) where a number is taken")
    a = np.asarray(value)
    if a.dtype.kind not in "biuf":
        raise TypeError(f"{name}: {type(value).__name__} of dtype {a.dtype} is not a number; "
                        "allowed: real numbers")
    return a.astype(np.float64, copy=False)


def _g(x: float) -> str:
    return f"{x:g}"


def check_range(name: str, a: np.ndarray, lo: float, hi: float, unit: str = "",
                shown: Any = None) -> None:
    """ValueError naming name[index] for the first element outside [lo, hi] (NaN included)."""
    ok = (a >= lo) & (a <= hi)
    if ok.all():
        return
    k = int(np.flatnonzero(~ok.ravel())[0])
    value = a.ravel()[k]
    what = repr(float(value)) if shown is None else f"{shown.ravel()[k]} ({float(value)!r})"
    raise ValueError(f"{index_text(name, a.shape, k)}: {what}{unit} outside "
                     f"[{_g(lo)}, {_g(hi)}]")


def broadcast(names: Sequence[str], arrays: Sequence[np.ndarray]) -> Tuple[Tuple[int, ...], list]:
    """The arrays broadcast together (numpy's rules) and flattened in C order, contiguous."""
    try:
        shape = np.broadcast_shapes(*(a.shape for a in arrays))
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(names, arrays))
        raise ValueError(f"{shapes}: shapes that do not broadcast; allowed: shapes that "
                         "broadcast together (numpy's rules)") from None
    out = []
    for a in arrays:
        if a.shape != shape:
            a = np.broadcast_to(a, shape)
        out.append(np.ascontiguousarray(a, dtype=np.float64).reshape(-1))
    return shape, out


def tle_line(name: str, line: Any) -> str:
    """A TLE line as str: bytes decoded (ASCII), trailing whitespace and line ends stripped."""
    if isinstance(line, (bytes, bytearray)):
        try:
            line = bytes(line).decode("ascii")
        except UnicodeDecodeError as e:
            raise ValueError(f"{name}: byte {e.start} is not ASCII") from None
    if not isinstance(line, str):
        raise TypeError(f"{name}: {type(line).__name__}; allowed: str or bytes")
    return line.rstrip(" \t\r\n")


def fspath_or_none(value: Any):
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if isinstance(value, str):
        return value
    return None
