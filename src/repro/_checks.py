"""Input validation shared by the library's public functions.

Every public function validates at the boundary and raises ``ValueError``/``TypeError`` that names
the argument and what was wrong, so bad input never turns into a silent NaN downstream.
"""

from __future__ import annotations

import numbers

import numpy as np


def as_float_array(x, name: str, *, ndim=None, min_samples: int = 1, finite: bool = True) -> np.ndarray:
    """Return ``x`` as a float64 array, checking dimensionality, length and finiteness.

    ``ndim`` is an int or a tuple of allowed ints; ``min_samples`` applies to axis 0.
    """
    if isinstance(x, (str, bytes)) or x is None:
        raise TypeError(f"{name} must be array-like of numbers, got {type(x).__name__}")
    try:
        arr = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be array-like of numbers: {exc}") from None
    if ndim is not None:
        allowed = (ndim,) if isinstance(ndim, int) else tuple(ndim)
        if arr.ndim not in allowed:
            raise ValueError(
                f"{name} must have {' or '.join(map(str, allowed))} dimension(s), got shape {arr.shape}"
            )
    if arr.ndim == 0:
        if min_samples > 1:
            raise ValueError(f"{name} must be a sequence, got a scalar")
    elif arr.shape[0] < min_samples:
        raise ValueError(f"{name} needs at least {min_samples} samples along axis 0, got {arr.shape[0]}")
    if finite and not np.all(np.isfinite(arr)):
        bad = int(np.size(arr) - np.count_nonzero(np.isfinite(arr)))
        raise ValueError(f"{name} contains {bad} NaN or infinite value(s)")
    return arr


def as_positive_float(value, name: str, *, allow_zero: bool = False) -> float:
    """Return ``value`` as a finite float > 0 (>= 0 with ``allow_zero``)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    v = float(value)
    if not np.isfinite(v) or v < 0 or (v == 0 and not allow_zero):
        raise ValueError(f"{name} must be {'>= 0' if allow_zero else '> 0'} and finite, got {value!r}")
    return v


def as_unit_interval(value, name: str) -> float:
    """Return ``value`` as a float in [0, 1]."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number in [0, 1], got {type(value).__name__}")
    v = float(value)
    if not 0.0 <= v <= 1.0:
        raise ValueError(f"{name} must lie in [0, 1], got {value!r}")
    return v


def as_int(value, name: str, *, minimum: int | None = None) -> int:
    """Return ``value`` as an int (numpy integers accepted), optionally >= ``minimum``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    v = int(value)
    if minimum is not None and v < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {v}")
    return v


def check_sampling_rate(fs, name: str = "fs", *, above_hz: float | None = None) -> float:
    """Return ``fs`` (Hz) as a positive float; with ``above_hz``, require fs / 2 > above_hz (Nyquist)."""
    rate = as_positive_float(fs, name)
    if above_hz is not None and rate / 2.0 <= above_hz:
        raise ValueError(
            f"{name}={rate:g} Hz is too low: its Nyquist frequency {rate / 2:g} Hz must "
            f"exceed {above_hz:g} Hz"
        )
    return rate


def check_nonnegative_fields(obj, names, *, why: str = "") -> None:
    """Check that the attributes ``names`` of ``obj`` (e.g. a dataclass) are finite reals >= 0.

    Raises ``TypeError`` for a non-number and ``ValueError`` for a negative value, naming the field;
    ``why`` is appended to the ``ValueError`` message.
    """
    for name in names:
        value = getattr(obj, name)
        if isinstance(value, bool) or not isinstance(value, numbers.Real) or not np.isfinite(value):
            raise TypeError(f"{name} must be a finite real number, got {value!r}")
        if value < 0:
            raise ValueError(f"{name} must be >= 0{why}, got {value!r}")


def check_max_abs(arr: np.ndarray, name: str, limit: float) -> np.ndarray:
    """Return ``arr`` if every ``|value| <= limit``; else ``ValueError`` naming ``name``.

    For inputs that are finite but so large that a filter's state or a sum of them overflows (a
    sample of 1e308 is finite, twice it is not).  NaN fails the comparison and is rejected too.
    """
    peak = float(np.abs(arr).max()) if arr.size else 0.0
    if not peak <= limit:
        raise ValueError(
            f"{name} holds a NaN, infinite or too large value (max |value| = {peak:g} > {limit:g}): "
            "the filters' state would overflow"
        )
    return arr
