"""Input validation shared by the library's public functions.

Every public function validates at the boundary and raises ``ValueError``/``TypeError`` that names
the argument and what was wrong, so bad input never turns into a silent NaN downstream.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from repro import limits
from repro.limits import MAX_MAGNITUDE, MAX_RATE_HZ, MAX_SAMPLES, MIN_RATE_HZ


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
    if arr.size:
        # two reductions without temporaries: NaN propagates through min/max, so one comparison
        # clears finite, bounded arrays (nearly every call); the rest takes the exact path below
        lo, hi = float(arr.min()), float(arr.max())
        if -MAX_MAGNITUDE <= lo and hi <= MAX_MAGNITUDE:
            return arr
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
    if (
        isinstance(values, (str, bytes))
        or not hasattr(values, "__iter__")
        or (isinstance(values, np.ndarray) and values.ndim == 0)  # iterating it raises unnamed
    ):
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


def check_vector(values, n: int, name: str) -> list:
    """Return ``values`` as a list of ``n`` finite floats (the form the physics engine takes).

    Cheap enough for a kHz loop: a list (or tuple, or float array) of floats costs one ``sum``
    (a NaN or inf anywhere makes the sum non-finite); anything else takes the element-wise path.
    A NaN, an infinity, a wrong length or a non-number raise naming ``name``.
    """
    kind = type(values)
    if kind is np.ndarray and values.ndim == 1 and values.dtype.kind == "f":
        values, kind = values.tolist(), list
    if (kind is list or kind is tuple) and len(values) == n:
        try:
            total = sum(values)
        except TypeError:
            total = None
        if type(total) is float and total - total == 0.0:
            return values if kind is list else list(values)
    return _check_vector_slow(values, n, name)


def _check_vector_slow(values, n: int, name: str) -> list:
    if isinstance(values, (str, bytes)) or values is None:
        raise TypeError(f"{name} must be a sequence of {n} numbers, got {type(values).__name__}")
    if any(isinstance(v, (complex, np.complexfloating)) for v in np.ravel(np.asarray(values, dtype=object))):
        raise TypeError(f"{name} must hold real numbers, got complex values")
    if isinstance(values, np.ndarray) and values.ndim != 1:
        raise ValueError(f"{name} must be a flat vector of {n} numbers, got shape {values.shape}")
    try:
        out = [float(v) for v in values]
    except TypeError:
        raise TypeError(f"{name} must be a sequence of {n} numbers, got {type(values).__name__}") from None
    except ValueError as exc:
        raise TypeError(f"{name} must hold numbers: {exc}") from None
    if len(out) != n:
        raise ValueError(f"{name} must have {n} components, got {len(out)}")
    bad = sum(1 for v in out if not abs(v) <= 1.7976931348623157e308)
    if bad:
        raise ValueError(f"{name} contains {bad} NaN or infinite value(s)")
    return out


def signal_and_rate(x, fs, name: str = "x"):
    """Return ``(samples, fs)`` of ``x``: an array with an explicit ``fs`` (Hz), or a recording.

    A recording is any object with ``.emg`` ((samples, channels) array) and ``.fs`` (Hz), e.g.
    ``repro.io.MyoRecording``; its rate is used, and an ``fs`` given beside it must agree with it.
    Returns the samples unconverted (the caller checks their shape) and the rate as a float.
    """
    if hasattr(x, "emg") and hasattr(x, "fs"):
        rate = check_sampling_rate(x.fs, f"{name}.fs")
        if fs is not None and check_sampling_rate(fs) != rate:
            raise ValueError(f"fs={fs!r} Hz disagrees with {name}.fs={rate:g} Hz of the recording")
        return x.emg, rate
    if fs is None:
        raise TypeError(f"fs (Hz) is required when {name} is an array, not a recording with .emg and .fs")
    return x, check_sampling_rate(fs)


def as_finite_float(value, name: str) -> float:
    """Return ``value`` as a finite float (any sign)."""
    if type(value) is float and value - value == 0.0:  # a finite float (the closed loop's per-period path)
        return value
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    v = float(value)
    if not np.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return v


def as_index_pairs(x, name: str) -> np.ndarray:
    """Return ``x`` as an (L, 2) int64 array of index pairs (L >= 1); floats must be whole numbers."""
    if isinstance(x, (str, bytes)) or x is None:
        raise TypeError(f"{name} must be an (L, 2) array of integer index pairs, got {type(x).__name__}")
    try:
        arr = np.asarray(x)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be an (L, 2) array of integer index pairs: {exc}") from None
    if arr.ndim != 2 or arr.shape[1] != 2 or arr.shape[0] == 0:
        raise ValueError(f"{name} must be an (L, 2) array of index pairs, got shape {arr.shape}")
    if arr.dtype.kind not in "iu":
        if arr.dtype.kind != "f" or not np.all(np.isfinite(arr)) or np.any(arr != np.round(arr)):
            raise TypeError(f"{name} must hold integer indices, got dtype {arr.dtype}")
    return arr.astype(np.int64)


def check_max_abs(arr: np.ndarray, name: str, limit: float) -> np.ndarray:
    """Return ``arr`` if every ``|value| <= limit``; else ``ValueError`` naming ``name``.

    For inputs that are finite but so large that a filter's state or a sum of them overflows (a
    sample of 1e308 is finite, twice it is not).  NaN fails the comparison and is rejected too.
    """
    if not arr.size:
        return arr
    # two reductions without a temporary for large arrays; one call is faster for small chunks
    peak = float(max(arr.max(), -arr.min())) if arr.size > 4096 else float(np.abs(arr).max())
    if not peak <= limit:
        raise ValueError(
            f"{name} holds a NaN, infinite or too large value (max |value| = {peak:g} > {limit:g}): "
            "the filters' state would overflow"
        )
    return arr


def check_count(count, what: str, *, limit: float = MAX_SAMPLES) -> None:
    """Refuse a number of samples ``count`` (int or float, possibly inf/NaN) above ``limit``.

    ``what`` says where the count comes from and must name the arguments that set it.
    """
    if not count <= limit:
        raise ValueError(f"{what} gives {float(count):.3g} samples, more than {limit:g}: check the units")


def sample_count(
    duration_s: float,
    fs: float,
    name: str,
    *,
    fs_name: str = "fs",
    minimum: int = 0,
    limit: float = MAX_SAMPLES,
) -> int:
    """Return ``round(duration_s * fs)``, the samples of ``duration_s`` seconds at ``fs`` Hz.

    Both are checked floats already; more than ``limit`` or fewer than ``minimum`` samples raise a
    ``ValueError`` that names ``name`` (the duration) and ``fs_name`` (the rate) with their values.
    """
    what = f"{name}={duration_s:g} s at {fs_name}={fs:g} Hz"
    check_count(duration_s * fs, what, limit=limit)
    n = int(round(duration_s * fs))
    if n < minimum:
        raise ValueError(f"{what} gives {n} samples, fewer than {minimum}")
    return n


def as_bounded_float(value, name: str, *, nonzero: bool = False) -> float:
    """Return ``value`` as a finite float with ``|value| <= MAX_MAGNITUDE`` (any sign).

    For quantities that enter products and squares (angles, amplitudes, goals): beyond
    :data:`MAX_MAGNITUDE` they overflow downstream.  With ``nonzero`` the magnitude must also be at
    least ``1 / MAX_MAGNITUDE`` (the value divides something).
    """
    v = as_finite_float(value, name)
    if abs(v) > MAX_MAGNITUDE:
        raise ValueError(f"{name}={v:g} is beyond {MAX_MAGNITUDE:g} in magnitude: check the units")
    if nonzero and not abs(v) >= 1.0 / MAX_MAGNITUDE:
        raise ValueError(f"{name} must be non-zero (|{name}| >= {1.0 / MAX_MAGNITUDE:g}), got {v:g}")
    return v


def as_index_vector(values, name: str) -> np.ndarray:
    """Return an int or a sequence of ints (feature indices) as a non-empty 1-D integer array.

    Ragged nesting, text, floats and bools raise ``TypeError`` naming ``name`` (numpy's own
    message for a ragged list does not say which argument it was).
    """
    if isinstance(values, (str, bytes)) or values is None:
        raise TypeError(f"{name} must be a sequence of integer indices, got {type(values).__name__}")
    try:
        arr = np.atleast_1d(np.asarray(values))
    except (TypeError, ValueError) as exc:
        raise TypeError(
            f"{name} must be a sequence of integer indices: {' '.join(str(exc).split()[:12])}"
        ) from None
    if arr.ndim != 1 or arr.size == 0 or not np.issubdtype(arr.dtype, np.integer):
        raise TypeError(
            f"{name} must be a non-empty sequence of integer indices, got {arr.dtype} of shape {arr.shape}"
        )
    return arr


def check_allocation(shape, what: str, *, itemsize: int = 8, copies: int = 1) -> None:
    """Refuse an allocation of ``copies`` arrays of ``shape`` beyond :data:`repro.limits.MEMORY_BUDGET_BYTES`.

    Parameters
    ----------
    shape : int or tuple of int
        Shape of the array the call is about to allocate (estimate it from the arguments first).
    what : str
        The argument(s) that set the shape, named in the message.
    itemsize : int, default 8
        Bytes per element (float64).
    copies : int, default 1
        How many arrays of that shape the call holds at once.

    Raises
    ------
    ValueError
        When the arrays would exceed the budget.

    Examples
    --------
    >>> check_allocation((1000, 8), "x")
    >>> check_allocation((10**9, 8), "x")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: x would need 59.6 GiB (shape (1000000000, 8) of 8-byte values), more than the 2 GiB budget ...
    """
    dims = (shape,) if isinstance(shape, (int, float)) else tuple(shape)
    nbytes = float(itemsize) * float(copies) * math.prod(float(d) for d in dims)
    if not nbytes <= limits.MEMORY_BUDGET_BYTES:
        shown = tuple(int(d) if float(d).is_integer() else d for d in dims)
        raise ValueError(
            f"{what} would need {nbytes / 1024**3:.1f} GiB (shape {shown} of {itemsize}-byte values), "
            f"more than the {limits.MEMORY_BUDGET_BYTES / 1024**3:g} GiB budget (repro.limits.MEMORY_BUDGET_BYTES)"
        )
