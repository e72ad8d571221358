"""The kinds of constraint a declaration is made of (:mod:`repro._constraints` reads them).

Each kind answers four questions for the validator and the common parameter test: is a value of
the right kind (``kind_ok``: else ``TypeError``), is it allowed (``accepts``: else ``ValueError``),
how to say what is allowed (``describe``), and which values to try against a declaration
(``invalid``, ``valid``).

Examples
--------
>>> from repro._constraint_kinds import Interval
>>> c = Interval(float, 0.0, 1.0)
>>> c.accepts(0.5), c.accepts(1.5), c.describe()
(True, False, 'a finite real number in [0, 1]')
"""

from __future__ import annotations

import math
import numbers
import os
from collections.abc import Callable, Iterable, Mapping

import numpy as np

from repro import limits


def _shown(value) -> str:
    if isinstance(value, np.ndarray):
        return f"<array shape {value.shape} dtype {value.dtype}>"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _is_bool(value) -> bool:
    return isinstance(value, (bool, np.bool_))


class Constraint:
    """One allowed kind of value.  Subclasses define :meth:`kind_ok`, :meth:`accepts`,
    :meth:`describe` and, for the common test, :meth:`invalid` and :meth:`valid`."""

    def kind_ok(self, value) -> bool:
        """Whether ``value`` is of this constraint's kind (else a refusal is a ``TypeError``)."""
        raise NotImplementedError

    def accepts(self, value) -> bool:
        """Whether ``value`` is allowed."""
        raise NotImplementedError

    def describe(self) -> str:
        raise NotImplementedError

    def invalid(self) -> list:
        """Values this constraint refuses (the common test tries each)."""
        return ["not a value", object()]

    def valid(self):
        """One value this constraint accepts (the common test fills other parameters with it)."""
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"<{self.describe()}>"


class Interval(Constraint):
    """A real number or an integer within ``[low, high]`` (``closed`` says which ends belong).

    ``kind`` is ``float`` (any real number, NaN and infinities refused) or ``int`` (integers only;
    a float such as ``3.0`` is refused: counts and indices are whole by type).  ``None`` for an end
    leaves it open; the upper end of a count, size, duration or rate should be one of
    :mod:`repro.limits`.
    """

    def __init__(self, kind: type, low=None, high=None, *, closed: str = "both"):
        if kind not in (int, float):
            raise TypeError(f"Interval: kind must be int or float, got {kind!r}")
        if closed not in ("both", "left", "right", "neither"):
            raise ValueError(f"Interval: closed must be both/left/right/neither, got {closed!r}")
        if low is not None and high is not None and not low <= high:
            raise ValueError(f"Interval: low={low!r} must not exceed high={high!r}")
        self.kind, self.low, self.high, self.closed = kind, low, high, closed

    def kind_ok(self, value) -> bool:
        if _is_bool(value):
            return False
        return isinstance(value, numbers.Integral if self.kind is int else numbers.Real)

    def accepts(self, value) -> bool:
        if not self.kind_ok(value):
            return False
        v = value if self.kind is int else float(value)
        if self.kind is float and not math.isfinite(v):
            return False
        lo_ok = self.low is None or (v >= self.low if self.closed in ("both", "left") else v > self.low)
        hi_ok = self.high is None or (v <= self.high if self.closed in ("both", "right") else v < self.high)
        return bool(lo_ok and hi_ok)

    def describe(self) -> str:
        name = "an int" if self.kind is int else "a finite real number"
        if self.low is None and self.high is None:
            return name
        left = "[" if self.closed in ("both", "left") else "("
        right = "]" if self.closed in ("both", "right") else ")"
        lo = "-inf" if self.low is None else f"{self.low:g}"
        hi = "inf" if self.high is None else f"{self.high:g}"
        return f"{name} in {left}{lo}, {hi}{right}"

    def invalid(self) -> list:
        out: list = ["1", True, None]
        if self.kind is int:
            out += [1.5]
        else:
            out += [math.nan, math.inf, -math.inf]
        if self.low is not None:
            out.append(self.low - (1 if self.kind is int else max(1.0, abs(self.low))))
        if self.high is not None:
            out.append(self.high + 1 if self.kind is int else self.high * 2 + 1)
            out.append(10**12 if self.kind is int else 1e12 * max(1.0, abs(self.high)))
        return out

    def valid(self):
        lo = self.low if self.low is not None else (0 if self.high is None or self.high >= 0 else self.high)
        if self.high is not None and self.closed in ("both", "right") and self.low is None:
            lo = min(lo, self.high)
        if self.closed in ("both", "left") or self.low is None:
            return self.kind(lo) if self.accepts(self.kind(lo)) else self._inner()
        return self._inner()

    def _inner(self):
        lo = self.low if self.low is not None else self.high - 1
        hi = self.high if self.high is not None else lo + 2
        return self.kind(lo + 1) if self.kind is int else (lo + hi) / 2.0


class Options(Constraint):
    """One of a fixed set of values (e.g. method names)."""

    def __init__(self, options: Iterable):
        self.options = tuple(options)
        if not self.options:
            raise ValueError("Options: give at least one option")
        self._types = tuple({type(o) for o in self.options})

    def kind_ok(self, value) -> bool:
        return isinstance(value, self._types) and not (_is_bool(value) and bool not in self._types)

    def accepts(self, value) -> bool:
        return self.kind_ok(value) and value in self.options

    def describe(self) -> str:
        return "one of " + ", ".join(repr(o) for o in self.options)

    def invalid(self) -> list:
        bad = "__not_an_option__" if str in self._types else -987654321
        return [bad, object()]

    def valid(self):
        return self.options[0]


class Boolean(Constraint):
    """``True`` or ``False`` (numpy's booleans too); ``"no"``, ``0`` and ``None`` are refused."""

    def kind_ok(self, value) -> bool:
        return _is_bool(value)

    accepts = kind_ok

    def describe(self) -> str:
        return "a bool (True or False)"

    def invalid(self) -> list:
        return ["no", 1, None]

    def valid(self):
        return False


class Instance(Constraint):
    """An instance of one of ``types``; ``None`` among them allows ``None``."""

    def __init__(self, *types, example: Callable | None = None):
        if not types:
            raise ValueError("Instance: give at least one type")
        self.types = tuple(type(None) if t is None else t for t in types)
        self.example = example

    def kind_ok(self, value) -> bool:
        return isinstance(value, self.types)

    accepts = kind_ok

    def describe(self) -> str:
        if self.types == (type(None),):
            return "None"
        names = ["None" if t is type(None) else getattr(t, "__name__", str(t)) for t in self.types]
        return "an instance of " + " or ".join(names)

    def invalid(self) -> list:
        return [v for v in ("not a value", 12345, object()) if not self.accepts(v)]

    def valid(self):
        if self.example is not None:
            return self.example()
        if type(None) in self.types:
            return None
        if os.PathLike in self.types or str in self.types:
            return "."
        raise LookupError(f"{self.describe()}: no example value")


class HasAttributes(Constraint):
    """Any object with the attributes ``names`` (duck typing: a fitted mixture, a recording)."""

    def __init__(self, *names: str, what: str = "an object", example: Callable | None = None):
        self.names, self.what, self.example = names, what, example

    def kind_ok(self, value) -> bool:
        return all(hasattr(value, n) for n in self.names)

    accepts = kind_ok

    def describe(self) -> str:
        return f"{self.what} (with {', '.join('.' + n for n in self.names)})"

    def invalid(self) -> list:
        return ["not a value", 12345]

    def valid(self):
        if self.example is None:
            raise LookupError(f"{self.describe()}: no example value")
        return self.example()


def Recording() -> HasAttributes:
    """A recording: any object with an ``.emg`` (samples, channels) array and a rate ``.fs``, Hz
    (e.g. :class:`repro.io.Recording`); its contents are checked by the function that reads them."""
    return HasAttributes("emg", "fs", what="a recording")


class Seed(Constraint):
    """A seed: an int in [0, 2**63) or a ``numpy.random.Generator`` (never the global state)."""

    def kind_ok(self, value) -> bool:
        return isinstance(value, (numbers.Integral, np.random.Generator)) and not _is_bool(value)

    def accepts(self, value) -> bool:
        if isinstance(value, np.random.Generator):
            return True
        return self.kind_ok(value) and 0 <= value < 2**63

    def describe(self) -> str:
        return "an int seed in [0, 2**63) or a numpy.random.Generator"

    def invalid(self) -> list:
        return [-1, 1.5, "0", True, np.random.RandomState(0)]

    def valid(self):
        return 0


class Pair(Constraint):
    """An ordered pair ``(low, high)`` of finite reals with ``low < high`` inside ``[lowest,
    highest]``: frequency bands, threshold pairs, ranges.  ``highest`` may also be a parameter's
    name, resolved at the call (e.g. a band below the Nyquist frequency ``fs / 2``: declare
    ``Pair(0, "fs", scale=0.5)``)."""

    def __init__(self, lowest=None, highest=None, *, scale: float = 1.0, strict: bool = True):
        self.lowest, self.highest, self.scale, self.strict = lowest, highest, scale, strict

    def kind_ok(self, value) -> bool:
        if isinstance(value, (str, bytes, Mapping)) or not hasattr(value, "__len__"):
            return False
        try:
            return len(value) == 2 and all(not _is_bool(v) and isinstance(v, numbers.Real) for v in value)
        except TypeError:
            return False

    def accepts(self, value, context: Mapping | None = None) -> bool:
        if not self.kind_ok(value):
            return False
        lo, hi = float(value[0]), float(value[1])
        if not (math.isfinite(lo) and math.isfinite(hi)) or not (lo < hi if self.strict else lo <= hi):
            return False
        top = self._top(context)
        return (self.lowest is None or lo >= self.lowest) and (top is None or hi <= top)

    def _top(self, context):
        if isinstance(self.highest, str):
            ref = (context or {}).get(self.highest)
            return None if ref is None or not isinstance(ref, numbers.Real) else float(ref) * self.scale
        return self.highest

    def describe(self) -> str:
        rel = "<" if self.strict else "<="
        lo = "-inf" if self.lowest is None else f"{self.lowest:g}"
        if isinstance(self.highest, str):
            hi = self.highest if self.scale == 1 else f"{self.scale:g} * {self.highest}"
        else:
            hi = "inf" if self.highest is None else f"{self.highest:g}"
        return f"a pair (low, high) of finite reals with {lo} <= low {rel} high <= {hi}"

    def invalid(self) -> list:
        base = 0.0 if self.lowest is None else float(self.lowest)
        return [(base + 2.0, base + 1.0), (math.nan, base + 1.0), (base + 1.0,), "ab", (base - 1e9, base + 1)]

    def valid(self):
        base = 0.0 if self.lowest is None else float(self.lowest)
        top = self.highest if isinstance(self.highest, (int, float)) else base + 2.0
        return (base + (top - base) * 0.25, base + (top - base) * 0.5)


class Vector(Constraint):
    """A fixed-shape sequence of finite reals (a point, a joint vector, a table of axes), each
    within ``[low, high]``; text, booleans, complex numbers and other shapes are refused."""

    def __init__(self, shape, low=None, high=None, *, max_length: int = 64):
        """``shape`` None: a flat sequence of 1 .. ``max_length`` values."""
        self.shape = None if shape is None else (shape,) if isinstance(shape, int) else tuple(shape)
        self.low, self.high, self.max_length = low, high, max_length

    def kind_ok(self, value) -> bool:
        if isinstance(value, (str, bytes, Mapping)) or value is None or _is_bool(value):
            return False
        try:
            arr = np.asarray(value)
        except (TypeError, ValueError):
            return False
        return arr.dtype.kind in "iuf"

    def problem(self, value) -> str | None:
        """What is wrong with ``value`` (None when it is allowed)."""
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            return "not real numbers"
        if self.shape is None:
            if arr.ndim != 1 or not 1 <= arr.size <= self.max_length:
                return f"shape {arr.shape}"
        elif arr.shape != self.shape:
            return f"shape {arr.shape}"
        if not np.isfinite(arr).all():
            return "NaN or infinite values"
        if (self.low is not None and arr.min() < self.low) or (
            self.high is not None and arr.max() > self.high
        ):
            return f"values from {arr.min():g} to {arr.max():g}"
        return None

    def accepts(self, value) -> bool:
        return self.kind_ok(value) and self.problem(value) is None

    def describe(self) -> str:
        shape = f"1 to {self.max_length}" if self.shape is None else "x".join(map(str, self.shape))
        lo = "-inf" if self.low is None else f"{self.low:g}"
        hi = "inf" if self.high is None else f"{self.high:g}"
        return f"{shape} finite real numbers in [{lo}, {hi}]"

    def invalid(self) -> list:
        good = np.asarray(self.valid(), dtype=float)
        nan = good.copy()
        nan.flat[0] = np.nan
        short = [] if self.shape is None else good.ravel()[:-1].tolist()
        out = ["abc", None, short, nan.tolist(), (good + 0j).tolist()]
        if self.high is not None:
            out.append((good * 0 + self.high * 2 + 1).tolist())
        return out

    def valid(self):
        lo = 0.0 if self.low is None else self.low
        hi = lo + 1.0 if self.high is None else self.high
        return np.full(self.shape or (1,), lo + (hi - lo) * 0.5).tolist()


class Array(Constraint):
    """An array-like of real numbers: ``ndim`` one of the allowed dimensions, at least
    ``min_samples`` rows, at most ``max_size`` elements (checked before any conversion: a huge
    broadcast view is refused without being read), finite unless ``allow_nan``, real (no text,
    complex or booleans-as-text)."""

    def __init__(
        self,
        ndim=(1, 2),
        *,
        min_samples: int = 1,
        max_size: int = limits.MAX_ARRAY_VALUES,
        allow_nan: bool = False,
        columns: int | None = None,
        shape: tuple | None = None,
    ):
        self.shape = None if shape is None else tuple(shape)  # an exact shape, e.g. (3,) a point
        self.ndim = (ndim,) if isinstance(ndim, int) else tuple(ndim)
        self.min_samples, self.max_size, self.allow_nan, self.columns = (
            min_samples,
            max_size,
            allow_nan,
            columns,
        )

    def kind_ok(self, value) -> bool:
        if isinstance(value, (str, bytes, Mapping)) or value is None or _is_bool(value):
            return False
        try:
            arr = np.asarray(value) if not isinstance(value, np.ndarray) else value
        except (TypeError, ValueError):  # ragged nesting
            return False
        return arr.dtype.kind in "iuf" or (arr.dtype.kind == "O" and _numeric_objects(arr))

    def problem(self, value) -> str | None:
        """What is wrong with ``value`` (None when it is allowed)."""
        shape = np.shape(value) if isinstance(value, np.ndarray) else None
        size = value.size if isinstance(value, np.ndarray) else None
        if size is not None and size > self.max_size:
            return f"{size} elements, more than {self.max_size:g} (repro.limits)"
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            return "not an array of real numbers"
        shape = arr.shape
        if arr.ndim not in self.ndim:
            return f"shape {shape}: {arr.ndim} dimension(s)"
        if arr.size > self.max_size:
            return f"{arr.size} elements, more than {self.max_size:g} (repro.limits)"
        if arr.ndim and shape[0] < self.min_samples:
            return f"{shape[0]} rows, fewer than {self.min_samples}"
        if self.columns is not None and (arr.ndim != 2 or shape[1] != self.columns):
            return f"shape {shape}, not (n, {self.columns})"
        if self.shape is not None and shape != self.shape:
            return f"shape {shape}, not {self.shape}"
        if not arr.size:
            return None
        lo, hi = float(arr.min()), float(arr.max())
        if -limits.MAX_MAGNITUDE <= lo and hi <= limits.MAX_MAGNITUDE:  # finite and bounded
            return None
        if not self.allow_nan and not np.isfinite(arr).all():
            return "NaN or infinite values"
        finite = arr[np.isfinite(arr)] if self.allow_nan else arr
        if finite.size and float(np.abs(finite).max()) > limits.MAX_MAGNITUDE:
            return f"values beyond {limits.MAX_MAGNITUDE:g} in magnitude"
        if not self.allow_nan or np.isnan(arr).all() or np.isfinite(arr[~np.isnan(arr)]).all():
            return None
        return "infinite values"

    def accepts(self, value) -> bool:
        return self.kind_ok(value) and self.problem(value) is None

    def describe(self) -> str:
        dims = " or ".join(f"{d}-D" for d in self.ndim)
        cols = f" with {self.columns} columns" if self.columns is not None else ""
        cols += f" of shape {self.shape}" if self.shape is not None else ""
        nan = "NaN allowed" if self.allow_nan else "finite"
        return f"a {dims} array of real numbers{cols} ({nan}, >= {self.min_samples} rows, <= {self.max_size:g} values)"

    def invalid(self) -> list:
        shape = self.shape or (max(self.min_samples, 4),) + (() if 1 in self.ndim else (self.columns or 2,))
        nan = np.full(shape, np.nan)
        huge = np.broadcast_to(np.float64(0.0), (self.max_size + 1,) + shape[1:])
        out = ["abc", np.zeros((2, 2, 2, 2)), huge, np.full(shape, 1e200)]
        return out + ([] if self.allow_nan else [nan])

    def valid(self):
        if self.shape is not None:
            return np.linspace(-1.0, 1.0, int(np.prod(self.shape))).reshape(self.shape)
        rows = max(self.min_samples, 64)
        if 2 in self.ndim:
            return np.linspace(-1.0, 1.0, rows * (self.columns or 2)).reshape(rows, self.columns or 2)
        return np.linspace(-1.0, 1.0, rows)


def _numeric_objects(arr: np.ndarray) -> bool:
    flat = arr.ravel()
    return all(isinstance(v, numbers.Real) and not _is_bool(v) for v in flat[:64])


class NotANumber(Constraint):
    """NaN itself, where a function documents it as a value ("not measured", "leave undefined")."""

    def kind_ok(self, value) -> bool:
        return isinstance(value, numbers.Real) and not _is_bool(value)

    def accepts(self, value) -> bool:
        return self.kind_ok(value) and math.isnan(float(value))

    def describe(self) -> str:
        return "NaN"

    def invalid(self) -> list:
        return ["nan"]

    def valid(self):
        return math.nan


class IsCallable(Constraint):
    """A callable (a function, a class, a bound method)."""

    def kind_ok(self, value) -> bool:
        return callable(value)

    accepts = kind_ok

    def describe(self) -> str:
        return "a callable"

    def invalid(self) -> list:
        return ["not a function", 12345]

    def valid(self):
        return len


class Collection(Constraint):
    """A finite collection of items (list, tuple, set, range, array, generator), never text or a
    mapping; the items are checked by the function that reads them."""

    def kind_ok(self, value) -> bool:
        return hasattr(value, "__iter__") and not isinstance(value, (str, bytes, Mapping))

    accepts = kind_ok

    def describe(self) -> str:
        return "a collection (list, tuple, set, range, array)"

    def invalid(self) -> list:
        return ["abc", 12345, {"a": 1}]

    def valid(self):
        return []


class Ignored(Constraint):
    """A parameter the call ignores, kept for an API's sake (scikit-learn's ``y=None`` of an
    unsupervised ``fit``, a velocity a position-only quantity does not use): anything is allowed
    and there is nothing to refuse."""

    def kind_ok(self, value) -> bool:
        return True

    def accepts(self, value) -> bool:
        return True

    def describe(self) -> str:
        return "anything (ignored)"

    def invalid(self) -> list:
        return []

    def valid(self):
        return None
