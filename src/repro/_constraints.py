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
checked when the config is constructed.  The kinds of constraint live in
:mod:`repro._constraint_kinds`; hot-path methods declare theirs with :func:`declare_params`.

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
import os
import threading
from collections.abc import Callable, Mapping

import numpy as np

from repro import limits
from repro._constraint_kinds import (  # the kinds, re-exported: declarations import them from here
    Array,
    Boolean,
    Collection,
    Constraint,
    HasAttributes,
    Ignored,
    Instance,
    Interval,
    IsCallable,
    NotANumber,
    Options,
    Pair,
    Recording,
    Seed,
    Vector,
    _shown,
)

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
    "trusted",
]

_TRUST = threading.local()


class trusted:  # lower case: used as ``with trusted():``
    """Inside ``with trusted():`` this thread's :func:`validate_params` checks are skipped.

    For a hot path that has checked its own input at the boundary and then runs the library's
    public functions on values it computed (the streaming manipulability estimator runs the
    batch skeleton chain on each frame: nine checked calls, most of a millisecond).  Nothing
    else changes: the functions compute the same numbers; only their argument checks are not
    repeated.  Never around code that calls back into a user's code.

    Examples
    --------
    >>> from repro._constraints import trusted
    >>> from repro.manipulability import torso_yaw
    >>> with trusted():
    ...     round(torso_yaw([0.0, 0.0, 0.0], [0.0, 0.36, 0.0]), 6)
    0.0
    """

    def __enter__(self):
        self._previous = getattr(_TRUST, "on", False)
        _TRUST.on = True
        return self

    def __exit__(self, *exc) -> None:
        _TRUST.on = self._previous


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
            if getattr(_TRUST, "on", False):  # a trusted hot path: checked at its boundary
                return fn(*args, **kwargs)
            bound = sig.bind(*args, **kwargs).arguments
            for name, value in bound.items():
                declared = parsed.get(name)
                if declared is not None:
                    check_value(owner, name, value, declared, bound)
            return fn(*args, **kwargs)

        checked._parameter_constraints = parsed
        return checked

    return decorate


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
