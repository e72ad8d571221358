"""Paper 2's FSM without time: the intervals of both metrics, the states and their levels, and the
rules from (m, f) to a target level (Sec. II-A, Fig. 3); :mod:`repro.arbitration.fsm` steps them.

Intervals (both metrics): low [0, low), middle [low, high), high [high, 1] with low = 0.3, high = 0.7.

Levels (the FSM's states):

* both metrics measured (multi-metric): m low or f high -> 0.9; m and f middle -> 0.6;
  (m high and f middle) or (f low and m middle) -> 0.3; m high and f low -> 0.1;
* one metric measured (single-metric; the other is ``None``/NaN, which the paper writes as 0):
  good (m high or f low) -> 0.1, middle -> 0.5, bad (m low or f high) -> 0.9;
* no metric measured: the initial state, a = 0.
"""

from __future__ import annotations

import math
import numbers

import numpy as np
import pandas as pd

from repro._constraints import (
    Boolean,
    Interval,
    NotANumber,
    check_ordered,
    validate_params,
)

__all__ = [
    "interval",
    "target_level",
    "transition_table",
    "INTERVALS",
    "STATES",
    "HIGH_ASSISTANCE",
    "MIN_ASSISTANCE",
    "state_conditions",
]

#: Interval names, indexed by the codes used internally (0 low, 1 middle, 2 high, 3 not measured).
INTERVALS = ("low", "middle", "high", "none")
LOW, MID, HIGH, NONE = 0, 1, 2, 3

#: The FSM's states: name -> arbitration level.
STATES = {
    "initial": 0.0,
    "maximum assistance": 0.9,
    "robot-dominated": 0.6,
    "intermediate (single metric)": 0.5,
    "human-dominated": 0.3,
    "minimum assistance": 0.1,
}
#: The maximum-assistance level (Sec. II-A): the robot takes 90 % of the force.
HIGH_ASSISTANCE = STATES["maximum assistance"]
#: The minimum-assistance level (m high, f low): a fatigue loop starts when a leaves it.
MIN_ASSISTANCE = STATES["minimum assistance"]


def _level_table() -> np.ndarray:
    """levels[m_code, f_code] for the four interval codes of each metric (no hysteresis)."""
    t = np.empty((4, 4))
    for mi in range(4):
        for fi in range(4):
            if mi == NONE and fi == NONE:
                t[mi, fi] = 0.0
            elif mi == NONE:  # fatigue only: low good, high bad
                t[mi, fi] = (0.1, 0.5, 0.9)[fi]
            elif fi == NONE:  # manipulability only: high good, low bad
                t[mi, fi] = (0.9, 0.5, 0.1)[mi]
            elif mi == LOW or fi == HIGH:
                t[mi, fi] = 0.9
            elif mi == MID and fi == MID:
                t[mi, fi] = 0.6
            elif (mi == HIGH and fi == MID) or (mi == MID and fi == LOW):
                t[mi, fi] = 0.3
            else:  # m high and f low
                t[mi, fi] = 0.1
    return t


_LEVELS = _level_table()
_LEVELS_LIST = _LEVELS.tolist()
_STATE_OF_LEVEL = {v: k for k, v in STATES.items()}


def _code(value: float, low: float, high: float) -> int:
    if value < low:
        return LOW
    return MID if value < high else HIGH


#: An interval threshold of both metrics: strictly inside (0, 1); ``low < high`` is checked by
#: :func:`repro._constraints.check_ordered` wherever a pair of them is given.
THRESHOLD = Interval(float, 0.0, 1.0, closed="neither")
#: A metric sample: a number in [0, 1], or None/NaN when not measured.
METRIC = [Interval(float, 0.0, 1.0), NotANumber(), None]


def _check_metric(value, name: str, owner: str) -> float | None:
    """None/NaN -> None (not measured); otherwise a float in [0, 1] (text and bools refused)."""
    if value is None:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(
            f"{owner}: {name}={value!r:.60} is not allowed; it must be a number in [0, 1], "
            "or None/NaN when not measured"
        )
    v = float(value)
    if math.isnan(v):
        return None
    if not 0.0 <= v <= 1.0:
        raise ValueError(
            f"{owner}: {name}={value!r} is not allowed; it must be a number in [0, 1], "
            "or None/NaN when not measured"
        )
    return v


def _thresholds(owner: str, low, high) -> tuple[float, float]:
    """The interval thresholds (each already declared in (0, 1)), ordered: low < high."""
    check_ordered(owner, "low", low, "high", high)
    return float(low), float(high)


@validate_params({"value": METRIC, "low": THRESHOLD, "high": THRESHOLD})
def interval(value, low: float = 0.3, high: float = 0.7) -> str:
    """Name of the interval holding a metric value: 'low', 'middle', 'high', or 'none' if not measured.

    Parameters
    ----------
    value : float or None
        Metric value in [0, 1]; None or NaN when not measured.
    low : float, default 0.3
        Lower interval threshold.
    high : float, default 0.7
        Upper interval threshold (0 < low < high < 1).

    Returns
    -------
    str

    Examples
    --------
    >>> from repro.arbitration import interval
    >>> [interval(v) for v in (0.1, 0.3, 0.7, None)]
    ['low', 'middle', 'high', 'none']
    """
    low, high = _thresholds("interval", low, high)
    v = _check_metric(value, "value", "interval")
    return "none" if v is None else INTERVALS[_code(v, low, high)]


@validate_params({"m": METRIC, "f": METRIC, "latched": Boolean(), "low": THRESHOLD, "high": THRESHOLD})
def target_level(m, f, *, latched: bool = False, low: float = 0.3, high: float = 0.7) -> float:
    """The FSM level for metrics ``m``, ``f`` (None = not measured), without timing.

    Parameters
    ----------
    m : float or None
        Manipulability in [0, 1]; None or NaN when not measured.
    f : float or None
        Fatigue in [0, 1]; None or NaN when not measured.
    latched : bool, default False
        The fatigue-hysteresis latch (f reached high and has not yet fallen below low).
    low : float, default 0.3
        Lower interval threshold.
    high : float, default 0.7
        Upper interval threshold.

    Returns
    -------
    float
        The arbitration level a of the state.

    Examples
    --------
    >>> from repro.arbitration import target_level
    >>> target_level(0.9, 0.1), target_level(0.5, 0.5), target_level(0.1, 0.1)
    (0.1, 0.6, 0.9)
    >>> target_level(None, 0.5), target_level(0.9, 0.5, latched=True)  # single metric; hysteresis
    (0.5, 0.9)
    """
    low, high = _thresholds("target_level", low, high)
    mv, fv = _check_metric(m, "m", "target_level"), _check_metric(f, "f", "target_level")
    if latched and fv is not None:
        return 0.9
    mi = NONE if mv is None else _code(mv, low, high)
    fi = NONE if fv is None else _code(fv, low, high)
    return float(_LEVELS[mi, fi])


def transition_table() -> pd.DataFrame:
    """The FSM's table: one row per (m interval, f interval, latch), with the level and state name.

    Fig. 3 is drawn from this table, so the diagram cannot drift from the code.

    Returns
    -------
    DataFrame
        Columns ``m``, ``f`` (interval names), ``hysteresis`` (bool), ``mode`` ('multi',
        'single', 'none'), ``level`` and ``state``.

    Examples
    --------
    >>> from repro.arbitration import transition_table
    >>> table = transition_table()
    >>> len(table), table.columns.tolist()
    (24, ['m', 'f', 'hysteresis', 'mode', 'level', 'state'])
    >>> print(table.query("m == 'high' and f == 'low'")[["level", "state"]].to_string(index=False))
    level              state
      0.1 minimum assistance
    """
    rows = []
    for mi in range(4):
        for fi in range(4):
            for latched in (False, True):
                if latched and fi in (LOW, NONE):
                    continue  # the latch exists only while f is measured and not yet below low
                level = 0.9 if latched else float(_LEVELS[mi, fi])
                rows.append(
                    {
                        "m": INTERVALS[mi],
                        "f": INTERVALS[fi],
                        "hysteresis": latched,
                        "mode": (
                            "none" if mi == NONE and fi == NONE else "single" if NONE in (mi, fi) else "multi"
                        ),
                        "level": level,
                        "state": _STATE_OF_LEVEL[level],
                    }
                )
    return pd.DataFrame(rows)


@validate_params({"low": THRESHOLD, "high": THRESHOLD})
def state_conditions(low: float = 0.3, high: float = 0.7) -> pd.DataFrame:
    """The conditions leading to each state, reduced from :func:`transition_table` (for Fig. 3).

    Multi-metric rows whose level does not depend on one metric are merged ("m low" stands for m
    low and f anything).  Returns columns ``level``, ``state``, ``mode`` ('multi', 'single',
    'hysteresis', 'none'), ``metrics`` ('m', 'f' or 'mf': which metrics the condition reads) and
    ``condition`` (text).

    Parameters
    ----------
    low : float, default 0.3
        Lower interval threshold, for the text.
    high : float, default 0.7
        Upper interval threshold, for the text.

    Examples
    --------
    >>> from repro.arbitration import state_conditions
    >>> rows = state_conditions()
    >>> rows.columns.tolist()
    ['level', 'state', 'mode', 'metrics', 'condition']
    >>> rows[rows.state == "minimum assistance"].condition.tolist()
    ['m high and f low', 'only m: m high [0.7, 1]', 'only f: f low [0, 0.3)']
    """
    _thresholds("state_conditions", low, high)
    names = {"low": f"[0, {low:g})", "middle": f"[{low:g}, {high:g})", "high": f"[{high:g}, 1]"}
    table = transition_table()
    rows = []
    plain = table[~table.hysteresis]
    measured = ("low", "middle", "high")
    for level, group in plain.groupby("level", sort=False):
        multi = {(r.m, r.f) for r in group.itertuples() if r.mode == "multi"}
        covered = set()
        for m in measured:
            if all((m, f) in multi for f in measured):
                rows.append((level, "multi", "m", f"m {m} {names[m]}, any f"))
                covered |= {(m, f) for f in measured}
        for f in measured:
            if all((m, f) in multi for m in measured):
                rows.append((level, "multi", "f", f"f {f} {names[f]}, any m"))
                covered |= {(m, f) for m in measured}
        for m, f in sorted(multi - covered, key=lambda p: (measured.index(p[0]), measured.index(p[1]))):
            rows.append((level, "multi", "mf", f"m {m} and f {f}"))
        for r in group.itertuples():
            if r.mode == "single":
                metric, value = ("f", r.f) if r.m == "none" else ("m", r.m)
                rows.append((level, "single", metric, f"only {metric}: {metric} {value} {names[value]}"))
            elif r.mode == "none":
                rows.append((level, "none", "", "no metric measured"))
    rows.append((0.9, "hysteresis", "f", f"f reached high: hold until f < {low:g}, any m"))
    frame = pd.DataFrame(rows, columns=["level", "mode", "metrics", "condition"])
    frame.insert(1, "state", frame.level.map(_STATE_OF_LEVEL))
    return frame
