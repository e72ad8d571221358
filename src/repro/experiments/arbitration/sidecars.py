"""The figures' data sidecars of paper 2's closed-loop runs: the control and EMG logs sampled
for the figures (columns named with their units, as the library's logs are) and Fig. 6's rows.

Part of :mod:`repro.experiments.arbitration` (its names are re-exported there).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_positive_float
from repro._constraints import DURATION_S, Array, Instance, Interval, validate_params
from repro.experiments.closed_loop import (
    ClosedLoopResult,
)
from repro.experiments.closed_loop.result import RESULT

__all__ = [
    "CONTROL_COLUMNS",
    "EMG_COLUMNS",
    "levels_visited",
    "pre_experiment_frame",
    "control_frame",
    "emg_frame",
]

#: The control log's columns in the figures' sidecars (:func:`control_frame`), in order.
CONTROL_COLUMNS = (
    "t_s",
    "pose",
    "a",
    "level",
    "m",
    "f",
    "desired_force_N",
    "robot_force_N",
    "measured_force_N",
    "human_force_N",
    "activation_true",
)
#: The EMG log's columns in the figures' sidecars (:func:`emg_frame`), in order.
EMG_COLUMNS = ("t_s", "emg_mV", "activation", "fatigue")


def _check(result) -> ClosedLoopResult:
    if not isinstance(result, ClosedLoopResult):
        raise TypeError(f"result must be a ClosedLoopResult, got {type(result).__name__}")
    return result


@validate_params({"levels": [RESULT, Array(1, min_samples=0, max_size=limits.MAX_SAMPLES)]})
def levels_visited(levels) -> list:
    """The FSM levels in the order they were visited (consecutive repeats merged), rounded to 0.01.

    Parameters
    ----------
    levels : ClosedLoopResult or array_like
        A run (its control log's ``level``) or a 1-D sequence of finite levels.

    Returns
    -------
    list of float

    Examples
    --------
    >>> levels_visited([0.1, 0.1, 0.3, 0.3, 0.9, 0.3])
    [0.1, 0.3, 0.9, 0.3]
    """
    values = levels.control["level"] if isinstance(levels, ClosedLoopResult) else levels
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1 or not np.all(np.isfinite(arr)):
        raise ValueError(f"levels must be a 1-D sequence of finite values, got shape {arr.shape}")
    arr = np.round(arr, 2)
    keep = np.r_[True, arr[1:] != arr[:-1]] if arr.size else np.zeros(0, dtype=bool)
    return arr[keep].tolist()


def _example_pre_experiment() -> pd.DataFrame:
    from repro.arbitration import pre_experiment  # noqa: PLC0415

    return pre_experiment(ramp_s=2.0, hold_s=1.0)


@validate_params(
    {
        "data": Instance(pd.DataFrame, example=_example_pre_experiment),
        "every": Interval(int, 1, limits.MAX_SAMPLES),
    }
)
def pre_experiment_frame(data: pd.DataFrame, every: int = 10) -> pd.DataFrame:
    """Every ``every``-th sample of each panel of :func:`repro.arbitration.pre_experiment`.

    Fig. 6's plotted rows and sidecar: 20 Hz at the paper's 200 Hz keeps the 5 s transitions
    smooth.

    Parameters
    ----------
    data : pandas.DataFrame
        A :func:`repro.arbitration.pre_experiment` frame.
    every : int, default 10
        Keep every ``every``-th sample of each panel.

    Returns
    -------
    pandas.DataFrame
        The kept rows, the time column renamed ``t_s``.

    Examples
    --------
    >>> from repro.arbitration import pre_experiment
    >>> data = pre_experiment(ramp_s=2.0, hold_s=1.0)
    >>> shown = pre_experiment_frame(data)
    >>> len(data) // len(shown), "t_s" in shown.columns
    (10, True)
    """
    if not isinstance(data, pd.DataFrame) or not {"panel", "t", "m", "f", "a"} <= set(data.columns):
        raise TypeError("data must be the DataFrame of repro.arbitration.pre_experiment")
    every = int(every)
    if every < 1:
        raise ValueError(f"every must be >= 1, got {every}")
    shown = data[data.groupby("panel").cumcount() % every == 0]
    return shown.rename(columns={"t": "t_s"})


@validate_params({"result": RESULT, "every_s": DURATION_S})
def control_frame(result: ClosedLoopResult, every_s: float = 0.05) -> pd.DataFrame:
    """The control log sampled every ``every_s`` s (the figures' sidecar), columns with units.

    Parameters
    ----------
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.closed_loop.run_experiment`,
        :func:`repro.experiments.ideal_loop.run_ideal_loop` or :func:`cached_run`).
    every_s : float, default 0.05
        Sampling interval, s (rounded to whole control periods).

    Returns
    -------
    pandas.DataFrame
        :data:`CONTROL_COLUMNS`: ``t_s``, ``pose``, ``a``, ``level``, ``m``, ``f`` (NaN where not
        measured), desired, robot (calculated), measured (load cell) and human force (N), the
        person's true activation.

    Examples
    --------
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # ideal force split, 0.2 s
    >>> frame = control_frame(r)
    >>> frame.shape, list(frame.columns[:4])
    ((400, 11), ['t_s', 'pose', 'a', 'level'])
    """
    r = _check(result)
    step = max(1, int(round(as_positive_float(every_s, "every_s") * r.config.control_hz)))
    c = r.control.iloc[::step]
    return c[list(CONTROL_COLUMNS)].reset_index(drop=True)


@validate_params({"result": RESULT, "every_s": DURATION_S})
def emg_frame(result: ClosedLoopResult, every_s: float = 0.01) -> pd.DataFrame:
    """The EMG log sampled every ``every_s`` s.

    Parameters
    ----------
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.closed_loop.run_experiment`,
        :func:`repro.experiments.ideal_loop.run_ideal_loop` or :func:`cached_run`).
    every_s : float, default 0.01
        Sampling interval, s (rounded to whole EMG samples).

    Returns
    -------
    pandas.DataFrame
        :data:`EMG_COLUMNS`: ``t_s``, raw EMG ``emg_mV``, the normalised envelope ``activation``,
        ``fatigue``.  ``ValueError`` for a run without a muscle.

    Examples
    --------
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # ideal force split, 0.2 s
    >>> frame = emg_frame(r)
    >>> frame.shape, list(frame.columns)
    ((2000, 4), ['t_s', 'emg_mV', 'activation', 'fatigue'])
    """
    r = _check(result)
    if r.emg.empty:
        raise ValueError("this run has no EMG (no muscle configured)")
    step = max(1, int(round(as_positive_float(every_s, "every_s") * r.config.emg_hz)))
    return r.emg.iloc[::step][list(EMG_COLUMNS)].reset_index(drop=True)
