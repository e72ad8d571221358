"""Paper 2's panels of one closed-loop run against time (Figs. 8-11, App. Figs. 1-3): the pose schedule,
m / f / a, the calculated robot force against the measured force, raw EMG with envelope and fatigue.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._constraints import (
    DURATION_S,
    Boolean,
    Instance,
    Interval,
    validate_params,
)
from repro.experiments.arbitration import control_frame, emg_frame
from repro.experiments.closed_loop import ClosedLoopResult
from repro.experiments.closed_loop.result import RESULT
from repro.plotting.arbitration._common import AXES, COLOURS

__all__ = [
    "POSE_LABELS",
    "POSE_NAMES",
    "POSE_CAPTION",
    "draw_metrics",
    "draw_forces",
    "draw_forces_compare",
    "draw_emg",
    "draw_poses",
]

#: Labels of the poses in the pose row (two short lines fit a 20 s span of a 4-minute run).
POSE_LABELS = {
    "LMP": "LMP\nlow",
    "MMP": "MMP\nmedium",
    "MMP_SIDEWAYS": "MMP\nsideways",
    "HMP": "HMP\nhigh",
}
#: The caption that spells the pose abbreviations out (Figs. 8 and 10).
POSE_NAMES = "LMP / MMP / HMP: low / medium / high manipulability pose"
#: The same with the sideways pose of Fig. 10.
POSE_CAPTION = POSE_NAMES + "; sideways: medium pose, arm to the side"


def _check(result) -> ClosedLoopResult:
    if not isinstance(result, ClosedLoopResult):
        raise TypeError(f"result must be a ClosedLoopResult, got {type(result).__name__}")
    return result


@validate_params({"ax": AXES, "result": RESULT, "thresholds": Boolean()})
def draw_metrics(ax, result: ClosedLoopResult, *, thresholds: bool = True) -> pd.DataFrame:
    """Row 1 of Figs. 8-11: manipulability m, fatigue f and arbitration a against time (s).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.arbitration.cached_run` or
        :func:`repro.experiments.ideal_loop.run_ideal_loop`).
    thresholds : bool, default True
        Shade the middle interval [0.3, 0.7).

    Returns
    -------
    pandas.DataFrame
        The curves drawn as the sidecar samples them
        (:func:`repro.experiments.arbitration.control_frame`): ``t_s``, ``m``, ``f`` (NaN where not
        measured), ``a``.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()   # no pyplot: nothing to close
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # a 0.2 s run
    >>> rows = draw_metrics(ax, r)
    >>> list(rows.columns), len(ax.get_lines())
    (['t_s', 'm', 'f', 'a'], 3)
    """
    c = _check(result).control
    if thresholds:
        ax.axhspan(0.3, 0.7, color="0.93", lw=0)
    if c["m"].notna().any():
        ax.plot(c["t_s"], c["m"], color=COLOURS["m"], lw=1, label="m")
    if c["f"].notna().any():
        ax.plot(c["t_s"], c["f"], color=COLOURS["f"], lw=1, label="f")
    ax.plot(c["t_s"], c["a"], color=COLOURS["a"], lw=1.5, label="a")
    ax.set_ylim(-0.05, 1.05)
    ax.set_ylabel("value")
    ax.legend(loc="upper right", ncol=3)
    return control_frame(result)[["t_s", "m", "f", "a"]]


def _headroom(ax, top: float) -> None:
    """Leave the top quarter of a force panel free for its legend, so no curve hides under it."""
    ax.set_ylim(min(0.0, ax.get_ylim()[0]), 1.35 * max(top, 1.0))


@validate_params({"ax": AXES, "result": RESULT, "human": Boolean(), "desired": Boolean()})
def draw_forces(ax, result: ClosedLoopResult, *, human: bool = True, desired: bool = True) -> pd.DataFrame:
    """Row 2 of Figs. 8-11: calculated robot force and measured (load cell) force against time, N.

    The measured force is drawn as a wide pale band under the calculated force (dashed), so both
    stay visible where they coincide; the legend sits in the headroom above the curves.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.arbitration.cached_run` or
        :func:`repro.experiments.ideal_loop.run_ideal_loop`).
    human : bool, default True
        Add the person's push (when they push).
    desired : bool, default True
        Add the task force.

    Returns
    -------
    pandas.DataFrame
        The forces drawn (N) as the sidecar samples them: ``t_s`` and the drawn ``*_force_N``
        columns.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()   # no pyplot: nothing to close
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # a 0.2 s run
    >>> list(draw_forces(ax, r).columns)
    ['t_s', 'desired_force_N', 'measured_force_N', 'robot_force_N', 'human_force_N']
    """
    r = _check(result)
    c = r.control
    if desired:
        ax.axhline(r.config.desired_force_n, color=COLOURS["desired"], lw=1.2, label="desired")
    ax.plot(
        c["t_s"],
        c["measured_force_N"],
        color=COLOURS["measured"],
        lw=2.2,
        alpha=0.45,
        label="measured (load cell)",
    )
    ax.plot(c["t_s"], c["robot_force_N"], color=COLOURS["robot"], lw=1.1, ls="--", label="robot (calculated)")
    shown = [c["measured_force_N"].max(), c["robot_force_N"].max()]
    if desired:
        shown.append(r.config.desired_force_n)
    columns = ["t_s", *(["desired_force_N"] if desired else []), "measured_force_N", "robot_force_N"]
    if human and r.config.human_pushes:
        ax.plot(c["t_s"], c["human_force_N"], color=COLOURS["human"], lw=0.8, alpha=0.8, label="person")
        shown.append(c["human_force_N"].max())
        columns.append("human_force_N")
    ax.set_ylabel("force (N)")
    _headroom(ax, float(np.nanmax(shown)))
    ax.legend(loc="upper left", ncol=4)
    return control_frame(r)[columns]


@validate_params(
    {
        "ax": AXES,
        "results": Instance(dict, example=lambda: {"run": RESULT.valid()}),
        "desired": [Interval(float, 0.0, 1e4), None],
    }
)
def draw_forces_compare(ax, results: dict, *, desired: float | None = None) -> pd.DataFrame:
    """The force panel of App. Figs. 2-3: calculated (solid) and measured (dashed) force of several runs.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    results : dict
        Label (e.g. ``"R = 0.1"``) -> ClosedLoopResult; at least one.
    desired : float, optional
        Draw the task force, N.

    Returns
    -------
    pandas.DataFrame
        ``run`` (the label), ``t_s``, ``robot_force_N``, ``measured_force_N``, one block of rows
        per run, as the sidecar samples them.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()   # no pyplot: nothing to close
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # a 0.2 s run
    >>> rows = draw_forces_compare(ax, {"R = 0.5": r}, desired=50.0)
    >>> list(rows.columns), rows.run.unique().tolist()
    (['run', 't_s', 'robot_force_N', 'measured_force_N'], ['R = 0.5'])
    """
    if not results:
        raise ValueError("results must hold at least one run")
    top = 0.0
    if desired is not None:
        ax.axhline(float(desired), color=COLOURS["desired"], lw=1.2, label="desired")
        top = float(desired)
    for label, res in results.items():
        c = _check(res).control
        (line,) = ax.plot(c["t_s"], c["robot_force_N"], lw=1.2, label=f"robot (calculated), {label}")
        ax.plot(
            c["t_s"],
            c["measured_force_N"],
            lw=0.8,
            ls="--",
            color=line.get_color(),
            label=f"measured, {label}",
        )
        top = max(top, float(c["robot_force_N"].max()), float(c["measured_force_N"].max()))
    ax.set_ylabel("force (N)")
    _headroom(ax, top)
    ax.legend(loc="upper left", ncol=3)
    drawn = [
        control_frame(res)[["t_s", "robot_force_N", "measured_force_N"]].assign(run=str(label))
        for label, res in results.items()
    ]
    return pd.concat(drawn, ignore_index=True)[["run", "t_s", "robot_force_N", "measured_force_N"]]


@validate_params({"ax": AXES, "result": RESULT, "every_s": DURATION_S})
def draw_emg(ax, result: ClosedLoopResult, every_s: float = 0.002) -> pd.DataFrame:
    """Row 3 of Figs. 9-11: raw EMG (mV, left axis), normalised envelope and fatigue (right axis).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.arbitration.cached_run` or
        :func:`repro.experiments.ideal_loop.run_ideal_loop`).
    every_s : float, default 0.002
        Sampling interval of what is drawn, s.

    Returns
    -------
    pandas.DataFrame
        The samples drawn (:func:`repro.experiments.arbitration.emg_frame` at ``every_s``):
        ``t_s``, ``emg_mV``, ``activation``, ``fatigue``.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()   # no pyplot: nothing to close
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # a 0.2 s run
    >>> draw_emg(ax, r, every_s=0.01).shape
    (2000, 4)
    """
    e = emg_frame(result, every_s)
    ax.plot(e["t_s"], e["emg_mV"], color="0.6", lw=0.3, label="raw EMG")
    ax.set_ylabel("EMG (mV)")
    ax2 = ax.twinx()
    ax2.plot(e["t_s"], e["activation"], color="tab:purple", lw=1, label="normalised envelope")
    ax2.plot(e["t_s"], e["fatigue"], color=COLOURS["f"], lw=1.2, label="f")
    ax2.set_ylim(-0.05, 1.05)
    ax2.set_ylabel("envelope / MVC, f")
    lines = ax.get_lines()[:1] + ax2.get_lines()
    ax.legend(lines, [ln.get_label() for ln in lines], loc="upper right", ncol=3)
    return e


@validate_params({"ax": AXES, "result": RESULT})
def draw_poses(ax, result: ClosedLoopResult) -> pd.DataFrame:
    """Shade the pose schedule, each span labelled with :data:`POSE_LABELS`.

    Row 0 of Figs. 8 and 10 shows photographs of the poses; the caption line
    :data:`POSE_CAPTION` spells the labels out.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.arbitration.cached_run` or
        :func:`repro.experiments.ideal_loop.run_ideal_loop`).

    Returns
    -------
    pandas.DataFrame
        One row per shaded span: ``pose``, ``start_s``, ``end_s``.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()   # no pyplot: nothing to close
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # a 0.2 s run
    >>> draw_poses(ax, r).to_dict("records")   # one pose all along
    [{'pose': 'D_HMP', 'start_s': 0.0, 'end_s': 19.995}]
    """
    c = _check(result).control
    pose = c["pose"].astype(str).to_numpy()
    t = c["t_s"].to_numpy()
    starts = np.flatnonzero(np.r_[True, pose[1:] != pose[:-1]])
    ends = np.r_[starts[1:], len(pose)]
    names = sorted({p for p in pose if "->" not in p})
    cmap = {n: f"C{i % 10}" for i, n in enumerate(names)}
    spans = []
    for s0, e0 in zip(starts, ends):
        name = pose[s0]
        if "->" in name:
            continue
        t0, t1 = t[s0], t[min(e0, len(t) - 1)]
        ax.axvspan(t0, t1, color=cmap[name], alpha=0.25, lw=0)
        spans.append({"pose": name, "start_s": float(t0), "end_s": float(t1)})
        short = name.replace("D_", "")
        ax.text(0.5 * (t0 + t1), 0.5, POSE_LABELS.get(short, short), ha="center", va="center", fontsize=6.5)
    ax.set_yticks([])
    ax.set_ylabel("pose")
    return pd.DataFrame(spans, columns=["pose", "start_s", "end_s"])
