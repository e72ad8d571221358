"""Figures and measured claims of paper 2's robot experiments (Sec. III, Figs. 1, 8-11, App. Figs. 1-3, 7).

Thin helpers shared by the notebooks: the rows the paper plots (m, f and a against time; calculated
robot force against measured force; raw EMG, normalised envelope and fatigue), downsampled data
sidecars, and the claims we measure on a :class:`repro.experiments.closed_loop.ClosedLoopResult`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._checks import as_positive_float
from repro.experiments.closed_loop import ClosedLoopResult, steady_states

__all__ = [
    "control_frame",
    "emg_frame",
    "plot_metrics",
    "plot_forces",
    "plot_emg",
    "plot_poses",
    "claims",
    "fatigue_episodes",
]

_COLOURS = {
    "m": "tab:red",
    "f": "tab:green",
    "a": "k",
    "robot": "tab:orange",
    "measured": "tab:red",
    "desired": "tab:pink",
    "human": "tab:blue",
}


def _check(result) -> ClosedLoopResult:
    if not isinstance(result, ClosedLoopResult):
        raise TypeError(f"result must be a ClosedLoopResult, got {type(result).__name__}")
    return result


def control_frame(result: ClosedLoopResult, every_s: float = 0.05) -> pd.DataFrame:
    """The control log sampled every ``every_s`` s (the figures' sidecar): t, pose, a, level, m, f
    (NaN where not measured), desired, robot (calculated), measured (load cell) and human force."""
    r = _check(result)
    step = max(1, int(round(as_positive_float(every_s, "every_s") * r.config.control_hz)))
    c = r.control.iloc[::step]
    return c[
        [
            "t",
            "pose",
            "a",
            "level",
            "m",
            "f",
            "desired_force",
            "robot_force",
            "measured_force",
            "human_force",
            "activation_true",
        ]
    ].reset_index(drop=True)


def emg_frame(result: ClosedLoopResult, every_s: float = 0.01) -> pd.DataFrame:
    """The EMG log (raw EMG mV, normalised envelope, fatigue) sampled every ``every_s`` s."""
    r = _check(result)
    if r.emg.empty:
        raise ValueError("this run has no EMG (no muscle configured)")
    step = max(1, int(round(as_positive_float(every_s, "every_s") * r.config.emg_hz)))
    return r.emg.iloc[::step][["t", "emg", "activation", "fatigue"]].reset_index(drop=True)


def plot_metrics(ax, result: ClosedLoopResult, *, thresholds: bool = True) -> None:
    """Row 1 of Figs. 8-11: manipulability m, fatigue f and arbitration a against time."""
    c = _check(result).control
    if thresholds:
        ax.axhspan(0.3, 0.7, color="0.93", lw=0)
    if c["m"].notna().any():
        ax.plot(c["t"], c["m"], color=_COLOURS["m"], lw=1, label="m")
    if c["f"].notna().any():
        ax.plot(c["t"], c["f"], color=_COLOURS["f"], lw=1, label="f")
    ax.plot(c["t"], c["a"], color=_COLOURS["a"], lw=1.5, label="a")
    ax.set_ylim(-0.05, 1.05)
    ax.set_ylabel("value")
    ax.legend(loc="upper right", ncol=3)


def plot_forces(ax, result: ClosedLoopResult, *, human: bool = True, desired: bool = True) -> None:
    """Row 2 of Figs. 8-11: calculated robot force and measured (load cell) force against time, N."""
    r = _check(result)
    c = r.control
    if desired:
        ax.axhline(r.config.desired_force_n, color=_COLOURS["desired"], lw=1.2, label="desired")
    ax.plot(c["t"], c["robot_force"], color=_COLOURS["robot"], lw=1.2, label="robot (calculated)")
    ax.plot(c["t"], c["measured_force"], color=_COLOURS["measured"], lw=0.8, label="measured (load cell)")
    if human and r.config.human_pushes:
        ax.plot(c["t"], c["human_force"], color=_COLOURS["human"], lw=0.8, alpha=0.8, label="person")
    ax.set_ylabel("force (N)")
    ax.legend(loc="upper right", ncol=4)


def plot_emg(ax, result: ClosedLoopResult, every_s: float = 0.002) -> None:
    """Row 3 of Figs. 9-11: raw EMG (mV, left axis), normalised envelope and fatigue (right axis)."""
    e = emg_frame(result, every_s)
    ax.plot(e["t"], e["emg"], color="0.6", lw=0.3, label="raw EMG")
    ax.set_ylabel("EMG (mV)")
    ax2 = ax.twinx()
    ax2.plot(e["t"], e["activation"], color="tab:purple", lw=1, label="normalised envelope")
    ax2.plot(e["t"], e["fatigue"], color=_COLOURS["f"], lw=1.2, label="f")
    ax2.set_ylim(-0.05, 1.05)
    ax2.set_ylabel("envelope / MVC, f")
    lines = ax.get_lines()[:1] + ax2.get_lines()
    ax.legend(lines, [ln.get_label() for ln in lines], loc="upper right", ncol=3)


def plot_poses(ax, result: ClosedLoopResult) -> None:
    """Shade the pose schedule (row 0 of Figs. 8 and 10 shows photographs of the poses)."""
    c = _check(result).control
    pose = c["pose"].astype(str).to_numpy()
    t = c["t"].to_numpy()
    starts = np.flatnonzero(np.r_[True, pose[1:] != pose[:-1]])
    ends = np.r_[starts[1:], len(pose)]
    names = sorted({p for p in pose if "->" not in p})
    cmap = {n: f"C{i % 10}" for i, n in enumerate(names)}
    for s0, e0 in zip(starts, ends):
        name = pose[s0]
        if "->" in name:
            continue
        ax.axvspan(t[s0], t[min(e0, len(t) - 1)], color=cmap[name], alpha=0.25, lw=0)
        ax.text(
            0.5 * (t[s0] + t[min(e0, len(t) - 1)]),
            0.5,
            name.replace("D_", ""),
            ha="center",
            va="center",
            fontsize=7,
        )
    ax.set_yticks([])
    ax.set_ylabel("pose")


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
    """The measured claims of the issue for one run, one row each: name, value, goal, met.

    * combined force tracks the desired force in steady states (worst RMS error, N; goal <= 5 N;
      only when the person pushes);
    * the measured robot share (load cell minus the person's push) matches the calculated robot
      force within 5 % in steady states (worst relative error);
    * fatigue hysteresis: every high-fatigue episode holds a = 0.9 until f < 0.3;
    * conservative behaviour: whenever m is low (< 0.3) and f measured, the FSM's level is 0.9.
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
