"""Declared parameter constraints, read by one validator and by the common test.

The scheme is scikit-learn's (``_parameter_constraints`` + ``validate_params``): each public
function declares, for every parameter, a list of constraints; a value is valid when it satisfies
any of them.  :func:`validate_params` checks a call's arguments against the declaration before the
function runs, and the common test (``tests/test_param_validation.py``) reads the same declaration
to generate invalid values (NaN, inf, text, booleans, huge counts and sizes, wrong shapes) and
checks that each is refused naming its parameter.

Every message has one form: ``<function>: <parameter>=<value> is not allowed; it must be <what>``.
A value of the wrong kind (text for a number, a float for a count, anything but ``bool`` for a flag)
raises ``TypeError``; a value of the right kind outside what is allowed raises ``ValueError``.

Constraints for dataclass configs are declared the same way (:func:`validated_fields`), and are
checked when the config is constructed.

Examples
--------
>>> from repro._constraints import Interval, validate_params
>>> @validate_params({"n": [Interval(int, 1, 10)]})
... def square(n):
...     return n * n
>>> square(3)
9
>>> square(11)
Traceback (most recent call last):
...
ValueError: square: n=11 is not allowed; it must be an int in [1, 10]
>>> square("3")
Traceback (most recent call last):
...
TypeError: square: n='3' is not allowed; it must be an int in [1, 10]
"""

from __future__ import annotations

import dataclasses
import functools
import inspect
import math
import numbers
import os
from collections.abc import Callable, Iterable, Mapping

import numpy as np

from repro import limits

__all__ = [
    "check_declared",
    "declare_params",
    "Ignored",
    "Array",
    "Boolean",
    "Collection",
    "Constraint",
    "HasAttributes",
    "Instance",
    "Interval",
    "IsCallable",
    "Options",
    "NotANumber",
    "Pair",
    "Recording",
    "Seed",
    "Vector",
    "check_ordered",
    "check_value",
    "constraints_of",
    "validate_params",
    "validated_fields",
]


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


def _as_list(declared) -> list:
    if isinstance(declared, Constraint) or declared is None:
        declared = [declared]
    out = []
    for c in declared:
        out.append(Instance(type(None)) if c is None else c)
        if not isinstance(out[-1], Constraint):
            raise TypeError(f"a declared constraint must be a Constraint or None, got {c!r}")
    return out


def _accepts(c: Constraint, value, context) -> bool:
    return c.accepts(value, context) if isinstance(c, Pair) else c.accepts(value)


def check_value(owner: str, name: str, value, declared, context: Mapping | None = None) -> None:
    """Raise ``TypeError``/``ValueError`` unless ``value`` satisfies one of ``declared``.

    ``owner`` is the function (or class) named in the message; ``context`` maps the call's other
    arguments (for constraints that refer to them, e.g. a band below ``fs / 2``).
    """
    constraints = _as_list(declared)
    if any(_accepts(c, value, context) for c in constraints):
        return
    allowed = " or ".join(c.describe() for c in constraints)
    detail = ""
    for c in constraints:
        if isinstance(c, (Array, Vector)) and c.kind_ok(value):
            detail = f" (got {c.problem(value)})"
    message = f"{owner}: {name}={_shown(value)} is not allowed; it must be {allowed}{detail}"
    if any(c.kind_ok(value) for c in constraints):
        raise ValueError(message)
    raise TypeError(message)


def check_ordered(owner: str, low_name: str, low, high_name: str, high, *, strict: bool = True) -> None:
    """The one rule for ordered pairs (band edges, thresholds, ranges): ``low < high`` (``<=``
    unless ``strict``), both already checked numbers; the message names both parameters."""
    if not (low < high if strict else low <= high):
        raise ValueError(
            f"{owner}: {low_name}={_shown(low)} is not allowed; it must be {'below' if strict else 'at most'} "
            f"{high_name}={_shown(high)}"
        )


def _declared_names(sig: inspect.Signature) -> list:
    return [
        n
        for n, p in sig.parameters.items()
        if n not in ("self", "cls") and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    ]


def _check_declaration(owner: str, sig: inspect.Signature, parsed: dict) -> None:
    names = _declared_names(sig)
    missing = [n for n in names if n not in parsed]
    extra = [n for n in parsed if n not in sig.parameters]
    if missing or extra:
        raise TypeError(f"{owner}: constraints missing for {missing}, declared for unknown {extra}")
    for n in names:
        default = sig.parameters[n].default
        if default is not inspect.Parameter.empty:
            check_value(f"{owner} (default)", n, default, parsed[n], _defaults(sig))


def _defaults(sig: inspect.Signature) -> dict:
    return {n: p.default for n, p in sig.parameters.items() if p.default is not inspect.Parameter.empty}


def validate_params(constraints: Mapping[str, object]) -> Callable:
    """Decorate a public function (or method) so that its arguments are checked before it runs.

    Parameters
    ----------
    constraints : mapping of str to Constraint, None or list of them
        One entry per parameter (``self`` and ``*args``/``**kwargs`` excepted): the value is valid
        when it satisfies any of the listed constraints; ``None`` in the list allows ``None``.
        A missing or unknown name, or a default that breaks its own constraint, raises at import.

    Returns
    -------
    callable
        The decorator; the decorated function keeps its signature and docstring and carries the
        parsed declaration as ``_parameter_constraints``.
    """
    parsed = {name: _as_list(c) for name, c in constraints.items()}

    def decorate(fn: Callable) -> Callable:
        sig = inspect.signature(fn)
        owner = fn.__qualname__.replace(".__init__", "")
        _check_declaration(owner, sig, parsed)

        @functools.wraps(fn)
        def checked(*args, **kwargs):
            bound = sig.bind(*args, **kwargs).arguments
            for name, value in bound.items():
                declared = parsed.get(name)
                if declared is not None:
                    check_value(owner, name, value, declared, bound)
            return fn(*args, **kwargs)

        checked._parameter_constraints = parsed
        return checked

    return decorate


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


def check_declared(fn: Callable, **values) -> None:
    """Check ``values`` against the declaration of ``fn`` (a :func:`declare_params` method): the
    slow path of a hot method's inline check, with the messages of :func:`validate_params`."""
    declared = fn._parameter_constraints
    owner = fn.__qualname__
    for name, value in values.items():
        check_value(owner, name, value, declared[name], values)


def declare_params(constraints: Mapping[str, object]) -> Callable:
    """Declare the parameters of a hot-path method without wrapping it (no cost per call).

    For the calls a loop makes every period or sample (``Arbiter.step``, the streaming
    ``update``/``process`` methods, the physics steps): they check their arguments inline, with a
    fast path for the values a loop passes, and this declaration states what those checks must
    refuse.  The common parameter test (``tests/test_param_validation.py``) generates the invalid
    values from it and holds the inline checks to it, as it does for :func:`validate_params`.
    The declaration is parsed and its defaults checked at import, as there.
    """
    parsed = {name: _as_list(c) for name, c in constraints.items()}

    def decorate(fn: Callable) -> Callable:
        _check_declaration(fn.__qualname__, inspect.signature(fn), parsed)
        fn._parameter_constraints = parsed
        return fn

    return decorate


def validated_fields(constraints: Mapping[str, object]) -> Callable:
    """Class decorator for a dataclass config: every field checked on construction.

    The declaration must name every field; the class's own ``__post_init__`` (if any) runs after
    the checks.  The parsed declaration is the class attribute ``_parameter_constraints``.
    """
    parsed = {name: _as_list(c) for name, c in constraints.items()}

    def decorate(cls):
        if not dataclasses.is_dataclass(cls):
            raise TypeError(f"validated_fields: {cls.__name__} is not a dataclass")
        names = [f.name for f in dataclasses.fields(cls) if f.init]
        missing, extra = sorted(set(names) - set(parsed)), sorted(set(parsed) - set(names))
        if missing or extra:
            raise TypeError(
                f"{cls.__name__}: constraints missing for {missing}, declared for unknown {extra}"
            )
        own_post = cls.__dict__.get("__post_init__")

        def check(self):
            values = {n: getattr(self, n) for n in names}
            for n in names:
                check_value(cls.__name__, n, values[n], parsed[n], values)

        if own_post is not None:
            # dataclass's __init__ calls self.__post_init__(), looked up at call time
            def __post_init__(self, *args):
                check(self)
                own_post(self, *args)

            cls.__post_init__ = __post_init__
        else:
            init = cls.__init__

            @functools.wraps(init)
            def __init__(self, *args, **kwargs):
                init(self, *args, **kwargs)
                check(self)

            cls.__init__ = __init__
        cls._parameter_constraints = parsed
        return cls

    return decorate


def constraints_of(obj) -> dict | None:
    """The declared constraints of a public function, method or config class (None: undeclared)."""
    declared = getattr(obj, "_parameter_constraints", None)
    if declared is None and inspect.isclass(obj):
        declared = getattr(obj.__init__, "_parameter_constraints", None)
    return None if declared is None else {name: _as_list(c) for name, c in declared.items()}


# -- declarations shared by many entry points -------------------------------------------------------

#: A sampling or loop rate, Hz.
RATE_HZ = Interval(float, limits.MIN_RATE_HZ, limits.MAX_RATE_HZ)
#: A frequency (a band edge, a cut-off), Hz.
FREQUENCY_HZ = Interval(float, 0.0, limits.MAX_RATE_HZ, closed="right")
#: A duration or a window, s.
DURATION_S = Interval(float, 0.0, limits.MAX_DURATION_S, closed="right")
#: A signal: (samples,) or (samples, channels) finite values, or a recording with ``.emg``, ``.fs``.
SIGNAL = [Array((1, 2)), Recording()]
#: Band edges, Hz (increasing and below Nyquist: checked by the function, which knows fs).
EDGES_HZ = Vector(None, 0.0, limits.MAX_RATE_HZ)
#: Butterworth order.
FILTER_ORDER = Interval(int, 1, limits.MAX_FILTER_ORDER)
#: A seed of a numpy Generator.
SEED = Interval(int, 0, 2**63 - 1)
#: A file or folder path.
PATH = Instance(str, os.PathLike)
#: A selection of channels: names or 0-based indices (the reader checks them against the file).
CHANNELS = [Instance(str, int, list, tuple, range, np.ndarray, example=lambda: [0]), None]
#: A position (3,) or positions (frames, 3), m; NaN marks a dropout where a function says so.
POSITIONS = Array((1, 2), allow_nan=True)
#: One position (3,), m; NaN marks a dropout where a function says so.
POSITION = Array(1, allow_nan=True, shape=(3,))
#: A length of a limb or link, m.
LENGTH_M = Interval(float, 0.0, 5.0, closed="right")
