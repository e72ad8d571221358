"""Episodes and loops of a run's FSM level: the high-fatigue episodes, the fatigue loops and their
entries into the high state (Fig. 11, App. Fig. 8), the transitions, and the pose each period
is in.

Part of :mod:`repro.experiments.arbitration` (its names are re-exported there).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro import limits
from repro._constraints import Array, Instance, Interval, check_ordered, validate_params
from repro.arbitration import HIGH_ASSISTANCE, MIN_ASSISTANCE
from repro.arbitration.fsm import THRESHOLD
from repro.experiments.arbitration.sidecars import _check
from repro.experiments.closed_loop import (
    ClosedLoopResult,
)
from repro.experiments.closed_loop.result import RESULT

#: An arbitration level (a in [0, 1]) and a time or level series of one run.
_LEVEL = Interval(float, 0.0, 1.0)
_SAMPLES = Array(1, max_size=limits.MAX_SAMPLES)

__all__ = [
    "fatigue_episodes",
    "high_state_entries",
    "loops_from_levels",
    "loops_frame",
    "transition_count",
]


@validate_params({"result": RESULT, "high": THRESHOLD, "low": THRESHOLD})
def fatigue_episodes(result: ClosedLoopResult, high: float = 0.7, low: float = 0.3) -> pd.DataFrame:
    """Each time f enters the high interval: start, peak f, and when it next falls below ``low``.

    Parameters
    ----------
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.closed_loop.run_experiment`,
        :func:`repro.experiments.ideal_loop.run_ideal_loop` or :func:`cached_run`).
    high : float, default 0.7
        f at or above which an episode starts (the FSM's high-fatigue interval).
    low : float, default 0.3
        f below which the episode has recovered (``low < high``).

    Returns
    -------
    pandas.DataFrame
        One row per episode: ``start_s``, ``peak_f``, ``recovered_at_s`` (s; NaN if the run ends
        first) and ``held_max`` (True when a stayed at 0.9 from its first 0.9 after the start until
        f fell below ``low``: fatigue hysteresis, Discussion D).

    Examples
    --------
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # ideal force split, 0.2 s
    >>> list(fatigue_episodes(r).columns)   # f stays below 0.7 in 20 s: no episode
    ['start_s', 'peak_f', 'recovered_at_s', 'held_max']
    """
    check_ordered("fatigue_episodes", "low", low, "high", high)
    c = _check(result).control
    f = c["f"].to_numpy()
    t = c["t_s"].to_numpy()
    level = c["level"].to_numpy()
    rows = []
    i, n = 0, len(f)
    while i < n:
        if np.isfinite(f[i]) and f[i] >= high:
            j = i
            while j < n and not (np.isfinite(f[j]) and f[j] < low):
                j += 1
            seg = level[i:j]
            first = np.flatnonzero(seg == 0.9)
            held = bool(first.size) and bool(np.all(seg[first[0] :] == 0.9))
            rows.append(
                {
                    "start_s": float(t[i]),
                    "peak_f": float(np.nanmax(f[i:j])) if j > i else float(f[i]),
                    "recovered_at_s": float(t[j]) if j < n else np.nan,
                    "held_max": held,
                }
            )
            i = j
        i += 1
    return pd.DataFrame(rows, columns=["start_s", "peak_f", "recovered_at_s", "held_max"])


@validate_params({"result": RESULT, "base": _LEVEL, "high": _LEVEL})
def high_state_entries(
    result: ClosedLoopResult, *, base: float = MIN_ASSISTANCE, high: float = HIGH_ASSISTANCE
) -> pd.DataFrame:
    """The fatigue loops of a run and how often the FSM entered the high state in each (Fig. 11).

    A loop is a stretch of control periods in which the FSM's level is above the
    minimum-assistance level ``base`` (0.1: m high and f low): f has left the low interval, the
    robot assists, and the loop ends when f is low again and the level is back at ``base``.

    Parameters
    ----------
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.closed_loop.run_experiment`,
        :func:`repro.experiments.ideal_loop.run_ideal_loop` or :func:`cached_run`).
    base : float, default 0.1
        The minimum-assistance level.
    high : float, default 0.9
        The high (maximum-assistance) level.

    Returns
    -------
    pandas.DataFrame
        One row per loop: ``loop`` (1, 2, ...), ``start_s``, ``end_s`` (s; NaN when the run ends
        inside the loop), ``complete``, ``peak_level``, ``high_entries`` (times the level rose to
        ``high``) and ``judged``: the loop is complete or reached the high state (a loop cut short
        by the end of the run before reaching it says nothing about whether it would have).

    Examples
    --------
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # ideal force split, 0.2 s
    >>> high_state_entries(r)[["loop", "start_s", "complete", "peak_level"]].to_dict("records")
    [{'loop': 1, 'start_s': 17.1, 'complete': False, 'peak_level': 0.3}]
    """
    check_ordered("high_state_entries", "base", base, "high", high)
    c = _check(result).control
    return loops_from_levels(
        c["t_s"].to_numpy(dtype=float), c["level"].to_numpy(dtype=float), base=base, high=high
    )


@validate_params({"t": _SAMPLES, "level": _SAMPLES, "base": _LEVEL, "high": _LEVEL})
def loops_from_levels(
    t, level, *, base: float = MIN_ASSISTANCE, high: float = HIGH_ASSISTANCE
) -> pd.DataFrame:
    """:func:`high_state_entries` on a time axis and the FSM's level per period.

    Parameters
    ----------
    t : array_like
        (n,) time of each control period, s.
    level : array_like
        (n,) the FSM's level in each period.
    base : float, default 0.1
        The minimum-assistance level.
    high : float, default 0.9
        The high level.

    Returns
    -------
    pandas.DataFrame
        As :func:`high_state_entries`.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 60.0, 0.5)
    >>> level = np.where((t > 10) & (t < 30), 0.9, 0.1)
    >>> loops_from_levels(t, level)[["start_s", "end_s", "high_entries", "judged"]].to_dict("records")
    [{'start_s': 10.5, 'end_s': 30.0, 'high_entries': 1, 'judged': True}]
    """
    check_ordered("loops_from_levels", "base", base, "high", high)
    base, high = float(base), float(high)
    t = np.asarray(t, dtype=float)
    level = np.asarray(level, dtype=float)
    if t.shape != level.shape or t.ndim != 1:
        raise ValueError(f"t and level must be 1-D of one length, got shapes {t.shape} and {level.shape}")
    above = level > base + 1e-9
    edges = np.diff(np.r_[0, above.astype(np.int8), 0])
    rows = []
    for k, (i, j) in enumerate(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)), start=1):
        seg = level[i:j]
        at_high = seg >= high - 1e-9
        entries = int(at_high[0]) + int(np.count_nonzero(at_high[1:] & ~at_high[:-1]))
        complete = bool(j < len(level))
        rows.append(
            {
                "loop": k,
                "start_s": float(t[i]),
                "end_s": float(t[j]) if complete else np.nan,
                "complete": complete,
                "peak_level": float(seg.max()),
                "high_entries": entries,
                "judged": complete or entries > 0,
            }
        )
    columns = ["loop", "start_s", "end_s", "complete", "peak_level", "high_entries", "judged"]
    return pd.DataFrame(rows, columns=columns)


@validate_params({"results": Instance(dict, example=dict)})
def loops_frame(results: dict) -> pd.DataFrame:
    """:func:`high_state_entries` of several runs, with a ``variant`` column.

    Parameters
    ----------
    results : dict
        ``{label: ClosedLoopResult}``, not empty.

    Returns
    -------
    pandas.DataFrame
        ``variant`` (the label) then :func:`high_state_entries`' columns, one row per loop.

    Examples
    --------
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # ideal force split, 0.2 s
    >>> loops_frame({"unchanging": r})[["variant", "loop", "peak_level"]].to_dict("records")
    [{'variant': 'unchanging', 'loop': 1, 'peak_level': 0.3}]
    """
    if not isinstance(results, dict) or not results:
        raise TypeError("results must be a non-empty dict label -> ClosedLoopResult")
    frames = [high_state_entries(r).assign(variant=str(label)) for label, r in results.items()]
    out = pd.concat(frames, ignore_index=True)
    return out[["variant", *[c for c in out.columns if c != "variant"]]]


@validate_params({"result": RESULT})
def transition_count(result: ClosedLoopResult) -> int:
    """How many times the FSM's target level changed during a run.

    Parameters
    ----------
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.closed_loop.run_experiment`,
        :func:`repro.experiments.ideal_loop.run_ideal_loop` or :func:`cached_run`).

    Returns
    -------
    int
        Changes of the control log's ``level``.

    Examples
    --------
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # ideal force split, 0.2 s
    >>> transition_count(r)   # 0.1 -> 0.3 as f passes 0.3
    1
    """
    level = _check(result).control["level"].to_numpy(dtype=float)
    return int(np.count_nonzero(np.diff(level) != 0))


def _targets(result: ClosedLoopResult) -> np.ndarray:
    """The pose each control period is in or moving to (labels ``"A->B"`` count as B)."""
    return np.array([str(p).split("->")[-1] for p in result.control["pose"]], dtype=object)


def _stretches(mask: np.ndarray) -> list:
    """(start, stop) index pairs of the runs of True in ``mask``."""
    edges = np.diff(np.r_[0, np.asarray(mask, dtype=np.int8), 0])
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)))


def _rest_into_next_pose(targets, level, t, before: str, after: str) -> float | None:
    """Seconds the level stays at 0.9 after the first change ``before`` -> ``after`` that finds it
    at 0.9; None when no such change happens."""
    change = np.flatnonzero((targets[1:] == after) & (targets[:-1] == before)) + 1
    for i in change:
        if np.isclose(level[i], HIGH_ASSISTANCE):
            left = np.flatnonzero(~np.isclose(level[i:], HIGH_ASSISTANCE))
            if left.size:
                return float(t[i + left[0]] - t[i])
    return None
