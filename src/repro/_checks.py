"""Input validation shared by the library's public functions.

Every public function validates at the boundary and raises ``ValueError``/``TypeError`` that names
the argument and what was wrong, so bad input never turns into a silent NaN downstream.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

#: Largest magnitude accepted in an array of inputs.  No quantity of this library (mV, counts, N,
#: m, rad, s, weights) comes near it, and beyond it squares overflow (energy operator, covariances,
#: DTW costs): such values are a units or parsing mistake, refused here instead of becoming inf.
MAX_MAGNITUDE = 1e150

#: Highest sampling or loop rate accepted, Hz: far above any EMG amplifier, camera or control loop;
#: beyond it sample counts of a few seconds no longer fit in memory.
MAX_RATE_HZ = 1e6

#: Lowest rate accepted, Hz (one sample in 11.6 days): below it durations n / fs overflow.
MIN_RATE_HZ = 1e-6


def _numeric_array(x, name: str) -> np.ndarray:
    """``x`` as a float64 array; strings, bytes, complex numbers and ragged nesting are refused."""
    if isinstance(x, (str, bytes)) or x is None:
        raise TypeError(f"{name} must be array-like of numbers, got {type(x).__name__}")
    try:
        raw = np.asarray(x)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be array-like of numbers: {' '.join(str(exc).split()[:12])}") from None
    kind = raw.dtype.kind
    if kind in "USV" or (kind == "O" and any(isinstance(v, (str, bytes)) for v in raw.ravel())):
        raise TypeError(f"{name} must hold numbers, not text (got {raw.dtype} values)")
    if kind == "c":
        raise TypeError(f"{name} must hold real numbers, got complex values")
    try:
        return np.asarray(raw, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be array-like of numbers: {exc}") from None


def as_float_array(x, name: str, *, ndim=None, min_samples: int = 1, finite: bool = True) -> np.ndarray:
    """Return ``x`` as a float64 array, checking dimensionality, length and finiteness.

    ``ndim`` is an int or a tuple of allowed ints; ``min_samples`` applies to axis 0.  Finite values
    beyond :data:`MAX_MAGNITUDE` are refused; with ``finite=False`` NaN and inf pass (for inputs
    where NaN means "missing").
    """
    arr = _numeric_array(x, name)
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
    ok = np.isfinite(arr)
    if finite and not np.all(ok):
        bad = int(np.size(arr) - np.count_nonzero(ok))
        raise ValueError(f"{name} contains {bad} NaN or infinite value(s)")
    if arr.size and np.any(np.abs(arr[ok]) > MAX_MAGNITUDE):
        raise ValueError(
            f"{name} has values up to {np.max(np.abs(arr[ok])):.3g} in magnitude, beyond "
            f"{MAX_MAGNITUDE:g}: check the units (their squares would overflow)"
        )
    return arr


def as_float(value, name: str, *, finite: bool = True) -> float:
    """Return a real number ``value`` as a float, naming ``name`` when it is not one.

    Strings, bools, None, sequences and complex numbers raise ``TypeError``; NaN/inf raise
    ``ValueError`` unless ``finite=False``.  Use it instead of a bare ``float(value)``, whose
    message ("could not convert string to float") does not say which argument was wrong.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__} {value!r:.40}")
    v = float(value)
    if finite and not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return v


def as_float_sequence(values, name: str, *, min_length: int = 1) -> tuple[float, ...]:
    """Return a sequence of finite real numbers (e.g. band edges in Hz) as a tuple of floats."""
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise TypeError(f"{name} must be a sequence of numbers, got {type(values).__name__}")
    out = tuple(as_float(v, f"{name}[{i}]") for i, v in enumerate(values))
    if len(out) < min_length:
        raise ValueError(f"{name} must hold at least {min_length} value(s), got {len(out)}")
    return out


def as_positive_float(value, name: str, *, allow_zero: bool = False) -> float:
    """Return ``value`` as a finite float > 0 (>= 0 with ``allow_zero``)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    v = float(value)
    if not np.isfinite(v) or v < 0 or (v == 0 and not allow_zero):
        raise ValueError(f"{name} must be {'>= 0' if allow_zero else '> 0'} and finite, got {value!r}")
    if v > MAX_MAGNITUDE:
        raise ValueError(f"{name}={v:g} is beyond {MAX_MAGNITUDE:g}: check the units")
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


def check_sampling_rate(
    fs, name: str = "fs", *, above_hz: float | None = None, above_name: str = ""
) -> float:
    """Return ``fs`` (Hz) as a positive float <= :data:`MAX_RATE_HZ`.

    With ``above_hz``, require fs / 2 > above_hz (Nyquist); ``above_name`` (e.g. "highpass_hz")
    names the argument that set it in the message.
    """
    rate = as_positive_float(fs, name)
    if not MIN_RATE_HZ <= rate <= MAX_RATE_HZ:
        raise ValueError(
            f"{name}={rate:g} Hz is outside [{MIN_RATE_HZ:g}, {MAX_RATE_HZ:g}] Hz: check the units (Hz, not s)"
        )
    if above_hz is not None and rate / 2.0 <= above_hz:
        raise ValueError(
            f"{name}={rate:g} Hz is too low: its Nyquist frequency {rate / 2:g} Hz must "
            f"exceed {above_name + '=' if above_name else ''}{above_hz:g} Hz"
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
