"""Figure rows and measured claims of paper 2's experiments (Sec. III, Figs. 1, 6, 8-11, App. Figs. 1-3, 7).

Shared by the notebooks: the configuration each figure runs (full and quick), downsampled data
sidecars with units in their column names, summaries (levels visited, fatigue episodes) and the
claims we measure on a :class:`repro.experiments.closed_loop.ClosedLoopResult`.  The plots
themselves are in :mod:`repro.plotting.arbitration`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._checks import as_positive_float
from repro.experiments.closed_loop import (
    ClosedLoopResult,
    ExperimentConfig,
    experiment,
    run_experiment,
    steady_states,
)

__all__ = [
    "figure_config",
    "figure_run",
    "run_summary",
    "levels_visited",
    "pre_experiment_frame",
    "control_frame",
    "emg_frame",
    "claims",
    "fatigue_episodes",
]

#: Sidecar column names (with units) of the control log's columns.
CONTROL_SIDECAR = {
    "t": "t_s",
    "pose": "pose",
    "a": "a",
    "level": "level",
    "m": "m",
    "f": "f",
    "desired_force": "desired_force_N",
    "robot_force": "robot_force_N",
    "measured_force": "measured_force_N",
    "human_force": "human_force_N",
    "activation_true": "activation_true",
}
#: Sidecar column names (with units) of the EMG log's columns.
EMG_SIDECAR = {"t": "t_s", "emg": "emg_mV", "activation": "activation", "fatigue": "fatigue"}


def _check(result) -> ClosedLoopResult:
    if not isinstance(result, ClosedLoopResult):
        raise TypeError(f"result must be a ClosedLoopResult, got {type(result).__name__}")
    return result


def figure_config(
    name: str,
    *,
    quick: bool = False,
    quick_duration_s: float = 20.0,
    repetitions: int = 1,
    quick_lift: tuple = (2.0, 10.0),
    recovery: float | None = None,
    activation_threshold: float | None = None,
    mvc: float | None = None,
    t_end_s: float | None = None,
    **changes,
) -> ExperimentConfig:
    """The configuration a figure runs: the named experiment of Sec. III, full or quick.

    Parameters
    ----------
    name : a key of :data:`repro.experiments.closed_loop.EXPERIMENTS`.
    quick : a short run of ``quick_duration_s`` s that still shows the figure's features: the
        manipulability schedule is compressed so every pose appears once; the fatigue experiment
        gets one lift ``quick_lift`` = (start s, duration s) early on; the others are cut short.
    repetitions : how many times the experiment's duration (and pose schedule) is run in a row.
    recovery, activation_threshold, mvc, t_end_s : R and A_th of Eq. (10), the MVC (mV, Eq. 11)
        and T_end (s, Eq. 12); None keeps the experiment's value.
    changes : other :class:`ExperimentConfig` fields (e.g. ``duration_s``).
    """
    knobs = {
        "recovery_rate": recovery,
        "fatigue_threshold": activation_threshold,
        "mvc": mvc,
        "t_end_s": t_end_s,
    }
    config = experiment(name, **changes, **{k: v for k, v in knobs.items() if v is not None})
    reps = int(repetitions)
    if reps != repetitions or reps < 1:
        raise ValueError(f"repetitions must be a positive integer, got {repetitions!r}")
    if reps != 1:
        config = config.replace(duration_s=config.duration_s * reps)
    if not quick:
        return config
    quick_duration_s = as_positive_float(quick_duration_s, "quick_duration_s")
    if name == "manipulability":
        scale = quick_duration_s / config.duration_s
        poses = tuple((pose, d * scale * reps) for pose, d in config.poses)
        return config.replace(duration_s=quick_duration_s, poses=poses)
    if name == "fatigue":
        return config.replace(duration_s=quick_duration_s, lifts=(tuple(quick_lift),), lift_period_s=0.0)
    return config.replace(duration_s=quick_duration_s)


def figure_run(config: ExperimentConfig, seed: int = 0, fsm: dict | None = None) -> ClosedLoopResult:
    """Run a figure's configuration in closed loop; ``fsm`` holds the FSM's ``low``, ``high``,
    ``dwell_s`` and ``transition_s`` (:class:`repro.arbitration.Arbiter`; None: the paper's)."""
    return run_experiment(config, seed=seed, arbiter_kwargs=dict(fsm or {}))


def run_summary(result: ClosedLoopResult) -> str:
    """One line: simulated seconds, wall seconds and the real-time factor of a run."""
    r = _check(result)
    return (
        f"simulated {r.config.duration_s:g} s in {r.timing['total']:.1f} s "
        f"(real-time factor {r.real_time_factor:.1f})"
    )


def levels_visited(levels) -> list:
    """The FSM levels in the order they were visited (consecutive repeats merged), rounded to 0.01.

    ``levels`` : a ClosedLoopResult (its control log's ``level``) or a 1-D sequence of levels.
    """
    values = _check(levels).control["level"] if isinstance(levels, ClosedLoopResult) else levels
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1 or not np.all(np.isfinite(arr)):
        raise ValueError(f"levels must be a 1-D sequence of finite values, got shape {arr.shape}")
    arr = np.round(arr, 2)
    keep = np.r_[True, arr[1:] != arr[:-1]] if arr.size else np.zeros(0, dtype=bool)
    return arr[keep].tolist()


def pre_experiment_frame(data: pd.DataFrame, every: int = 10) -> pd.DataFrame:
    """Every ``every``-th sample of each panel of :func:`repro.arbitration.pre_experiment` (Fig. 6's
    plotted rows and sidecar; 20 Hz at the paper's 200 Hz keeps the 5 s transitions smooth), with
    the time column named with its unit (``t_s``)."""
    if not isinstance(data, pd.DataFrame) or not {"panel", "t", "m", "f", "a"} <= set(data.columns):
        raise TypeError("data must be the DataFrame of repro.arbitration.pre_experiment")
    every = int(every)
    if every < 1:
        raise ValueError(f"every must be >= 1, got {every}")
    shown = data[data.groupby("panel").cumcount() % every == 0]
    return shown.rename(columns={"t": "t_s"})


def control_frame(result: ClosedLoopResult, every_s: float = 0.05) -> pd.DataFrame:
    """The control log sampled every ``every_s`` s (the figures' sidecar), columns with units:
    t_s, pose, a, level, m, f (NaN where not measured), desired, robot (calculated), measured
    (load cell) and human force (N), the person's true activation."""
    r = _check(result)
    step = max(1, int(round(as_positive_float(every_s, "every_s") * r.config.control_hz)))
    c = r.control.iloc[::step]
    return c[list(CONTROL_SIDECAR)].rename(columns=CONTROL_SIDECAR).reset_index(drop=True)


def emg_frame(result: ClosedLoopResult, every_s: float = 0.01) -> pd.DataFrame:
    """The EMG log sampled every ``every_s`` s: t_s, raw EMG (emg_mV), normalised envelope, fatigue."""
    r = _check(result)
    if r.emg.empty:
        raise ValueError("this run has no EMG (no muscle configured)")
    step = max(1, int(round(as_positive_float(every_s, "every_s") * r.config.emg_hz)))
    return r.emg.iloc[::step][list(EMG_SIDECAR)].rename(columns=EMG_SIDECAR).reset_index(drop=True)


def fatigue_episodes(result: ClosedLoopResult, high: float = 0.7, low: float = 0.3) -> pd.DataFrame:
    """Each time f enters the high interval: start, peak f, and when it next falls below ``low``.

    ``held_max`` is True when a stayed at the maximum-assistance level 0.9 from the first 0.9 after
    the start until f fell below ``low`` (fatigue hysteresis, Discussion D).
    """
    c = _check(result).control
    f = c["f"].to_numpy()
    t = c["t"].to_numpy()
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
                    "start": float(t[i]),
                    "peak_f": float(np.nanmax(f[i:j])) if j > i else float(f[i]),
                    "recovered_at": float(t[j]) if j < n else np.nan,
                    "held_max": held,
                }
            )
            i = j
        i += 1
    return pd.DataFrame(rows, columns=["start", "peak_f", "recovered_at", "held_max"])


def claims(result: ClosedLoopResult) -> pd.DataFrame:
    """The closed-loop checks we measure on one run, one row each: claim, value, goal, met.

    * combined force tracks the desired force in steady states (worst RMS error, N; goal <= 5 N;
      only when the person pushes);
    * the measured robot share (load cell minus the person's push) matches the calculated robot
      force within 5 % in steady states (worst relative error);
    * fatigue hysteresis: every high-fatigue episode holds a = 0.9 until f < 0.3;
    * conservative behaviour: whenever m is low (< 0.3) and f measured, the FSM's level is 0.9.

    Only the second could fail against something outside our own code (the physics engine's
    contact forces against the impedance law); the others are *consistency* checks: they restate
    the simulated person's force tracking and the FSM's own logic.
    """
    r = _check(result)
    ss = steady_states(r)
    rows = []
    if r.config.human_pushes and not ss.empty:
        worst = float(ss["combined_rms_error"].max())
        rows.append(
            {
                "claim": "combined force RMS error in steady states (worst), N",
                "value": worst,
                "goal": "<= 5 N",
                "met": worst <= 5.0,
            }
        )
    if not ss.empty and ss["robot_rel_error"].notna().any():
        worst = float(ss["robot_rel_error"].max())
        rows.append(
            {
                "claim": "measured robot force vs calculated in steady states (worst rel. error)",
                "value": worst,
                "goal": "<= 5 %",
                "met": worst <= 0.05,
            }
        )
    rows.append(
        {"claim": "steady states found", "value": float(len(ss)), "goal": ">= 1", "met": len(ss) >= 1}
    )
    ep = fatigue_episodes(r)
    if not ep.empty:
        rows.append(
            {
                "claim": "high-fatigue episodes holding a = 0.9 until f < 0.3",
                "value": float(ep["held_max"].sum()),
                "goal": f"all {len(ep)}",
                "met": bool(ep["held_max"].all()),
            }
        )
    c = r.control
    # m low for at least dwell + transition (10 s): the FSM has had time to reach its state
    low = ((c["m"] < 0.3) & c["f"].notna()).to_numpy()
    run = np.zeros(len(low), dtype=int)
    for i in range(len(low)):
        run[i] = run[i - 1] + 1 if (low[i] and i > 0) else int(low[i])
    settled = run >= int(10.0 * r.config.control_hz)
    if settled.any():
        frac = float((c["level"].to_numpy()[settled] == 0.9).mean())
        rows.append(
            {
                "claim": "m low (>= 10 s) and f measured -> level 0.9 (fraction of periods)",
                "value": frac,
                "goal": "1.0",
                "met": frac == 1.0,
            }
        )
    return pd.DataFrame(rows)
