"""Plot helpers of paper 2's figures, in the convention both papers share:
``draw_<thing>(ax_or_axes, data..., **style) -> pandas.DataFrame`` draws on the axes it is given
and returns the sidecar rows of what it drew (columns named with their units).

The rows the paper plots (Figs. 8-11, App. Figs. 1-3): pose schedule, m / f / a against time,
calculated robot force against measured force, raw EMG with envelope and fatigue; the FSM
diagram of Fig. 3 (drawn from :func:`repro.arbitration.state_conditions`) and the pre-experiment
panels of Fig. 6.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.patches import FancyBboxPatch

from repro._constraints import (
    DURATION_S,
    Boolean,
    Collection,
    HasAttributes,
    Instance,
    Interval,
    validate_params,
)
from repro.arbitration import STATES
from repro.experiments.arbitration import control_frame, emg_frame
from repro.experiments.closed_loop import ClosedLoopResult
from repro.experiments.closed_loop.result import RESULT


def _example_axes():
    from matplotlib.figure import Figure  # noqa: PLC0415 (no pyplot: nothing to close)

    return Figure().add_subplot()


#: A matplotlib Axes to draw on.
AXES = HasAttributes("plot", "axhline", "set", what="a matplotlib Axes", example=_example_axes)
_FRAME = Instance(pd.DataFrame, example=pd.DataFrame)

__all__ = [
    "COLOURS",
    "POSE_LABELS",
    "POSE_NAMES",
    "POSE_CAPTION",
    "PRE_EXPERIMENT_TITLES",
    "draw_metrics",
    "draw_forces",
    "draw_forces_compare",
    "draw_emg",
    "draw_poses",
    "draw_fsm",
    "draw_pre_experiment",
    "draw_loop_entries",
    "draw_loop_regions",
    "draw_rest_vs_rate",
]

COLOURS = {
    "m": "tab:red",
    "f": "tab:green",
    "a": "k",
    "robot": "tab:orange",
    "measured": "tab:red",
    "desired": "tab:pink",
    "human": "tab:blue",
}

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

#: Panel titles of Fig. 6, keyed by (column, row) of :func:`repro.arbitration.pre_experiment`.
PRE_EXPERIMENT_TITLES = {
    (0, 0): "m low (0.15), f swept",
    (0, 1): "m middle (0.5), f swept",
    (0, 2): "m high (0.85), f swept",
    (0, 3): "m not measured, f swept",
    (1, 0): "f low (0.15), m swept",
    (1, 1): "f middle (0.5), m swept",
    (1, 2): "f high (0.85), m swept",
    (1, 3): "f not measured, m swept",
}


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


def _box(ax, x: float, y: float, text: str, colour: str = "white") -> None:
    ax.add_patch(
        FancyBboxPatch(
            (x - 0.088, y - 0.05), 0.176, 0.1, boxstyle="round,pad=0.01", fc=colour, ec="black", lw=1.2
        )
    )
    ax.text(x, y, text, ha="center", va="center", fontsize=9)


@validate_params({"ax": AXES, "conditions": _FRAME})
def draw_fsm(ax, conditions: pd.DataFrame) -> pd.DataFrame:
    """Fig. 3: the FSM's states and the conditions leading to each.

    Conditions on m are drawn red, on f green, on both black.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    conditions : pandas.DataFrame
        :func:`repro.arbitration.state_conditions`.

    Returns
    -------
    pandas.DataFrame
        The conditions drawn (``conditions`` itself).

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()   # no pyplot: nothing to close
    >>> from repro.arbitration import state_conditions
    >>> drawn = draw_fsm(ax, state_conditions())
    >>> sorted(drawn.level.unique().tolist())
    [0.0, 0.1, 0.3, 0.5, 0.6, 0.9]
    """
    colours = {"m": "tab:red", "f": "tab:green", "mf": "black", "": "black"}
    levels = sorted((lv for lv in STATES.values() if lv > 0), reverse=True)
    xs = {lv: 0.1 + 0.8 * i / (len(levels) - 1) for i, lv in enumerate(levels)}
    ax.set_axis_off()
    ax.set_xlim(-0.02, 1.02)
    ax.set_ylim(0.12, 1)
    ax.grid(False)
    top = conditions[conditions["mode"] == "none"].iloc[0]
    _box(ax, 0.5, 0.88, f"initial\na = {top.level:g}", "0.9")
    ax.text(0.5, 0.96, top.condition, ha="center", fontsize=8)
    for level in levels:
        x, y = xs[level], 0.55
        state = conditions[conditions.level == level].state.iloc[0]
        _box(
            ax,
            x,
            y,
            f"a = {level:g}\n{state.replace(' (', chr(10) + '(')}",
            "#fde9d9" if level >= 0.6 else "#e2efda",
        )
        arrow = dict(arrowstyle="->", lw=1, color="0.3", shrinkA=0, shrinkB=0)
        ax.annotate("", xy=(x, y + 0.055), xytext=(0.5, 0.83), arrowprops=arrow)
        rows = conditions[(conditions.level == level) & (conditions["mode"] != "hysteresis")]
        for i, row in enumerate(rows.itertuples()):
            ax.text(
                x,
                y - 0.09 - 0.045 * i,
                row.condition,
                ha="center",
                va="top",
                fontsize=7.5,
                color=colours[row.metrics],
            )
    hyst = conditions[conditions["mode"] == "hysteresis"].iloc[0]
    x9 = xs[0.9]
    loop = dict(arrowstyle="->", lw=1.2, color="tab:green", connectionstyle="arc3,rad=-1.6")
    ax.annotate("", xy=(x9 - 0.085, 0.58), xytext=(x9 - 0.085, 0.52), arrowprops=loop)
    text = "hysteresis loop: " + hyst.condition.replace(": ", ":\n")
    ax.text(x9, 0.25, text, ha="center", va="top", fontsize=7.5, color="tab:green")
    intervals = "intervals (m and f)\nlow [0, 0.3)\nmiddle [0.3, 0.7)\nhigh [0.7, 1]"
    ax.text(0.99, 0.99, intervals, ha="right", va="top", fontsize=8, bbox=dict(fc="white", ec="0.6"))
    modes = "multi-metric: 0.9, 0.6, 0.3, 0.1\nsingle-metric: 0.9, 0.5, 0.1"
    ax.text(0.01, 0.99, modes, ha="left", va="top", fontsize=8)
    return conditions


@validate_params({"axes": Collection(), "shown": _FRAME})
def draw_pre_experiment(axes, shown: pd.DataFrame) -> pd.DataFrame:
    """Fig. 6: one panel per (column, row) of the pre-experiment, m, f and a against time (s).

    The middle interval is shaded.

    Parameters
    ----------
    axes : array_like of matplotlib.axes.Axes
        A 4 x 2 array.
    shown : pandas.DataFrame
        :func:`repro.experiments.arbitration.pre_experiment_frame`.

    Returns
    -------
    pandas.DataFrame
        The rows drawn (``shown``).

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.arbitration import pre_experiment
    >>> from repro.experiments.arbitration import pre_experiment_frame
    >>> axes = Figure().subplots(4, 2)
    >>> shown = pre_experiment_frame(pre_experiment(ramp_s=2.0, hold_s=1.0))
    >>> list(draw_pre_experiment(axes, shown).columns)
    ['row', 'column', 'panel', 't_s', 'm', 'f', 'a', 'level']
    """
    axes = np.asarray(axes)
    if axes.shape != (4, 2):
        raise ValueError(f"axes must be a 4 x 2 array of axes, got shape {axes.shape}")
    for (column, row), panel in shown.groupby(["column", "row"]):
        ax = axes[row, column]
        ax.axhspan(0.3, 0.7, color="0.92", lw=0)
        ax.plot(panel.t_s, panel.m, color=COLOURS["m"], lw=1, label="m")
        ax.plot(panel.t_s, panel.f, color=COLOURS["f"], lw=1, label="f")
        ax.plot(panel.t_s, panel.a, color=COLOURS["a"], lw=1.6, label="a")
        ax.set_title(f"({column},{row}) {PRE_EXPERIMENT_TITLES[(column, row)]}")
        ax.set_ylim(-0.05, 1.05)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    for ax in axes[:, 0]:
        ax.set_ylabel("value")
    axes[0, 0].legend(loc="upper right", ncol=3)
    return shown


@validate_params({"ax": AXES, "loops": _FRAME})
def draw_loop_entries(ax, loops: pd.DataFrame) -> pd.DataFrame:
    """App. Fig. 8: entries into the high state per fatigue loop, one group of bars per variant.

    A loop that peaked at the intermediate state shows as an empty bar at 0; loops cut by the end
    of the run are hatched.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    loops : pandas.DataFrame
        :func:`repro.experiments.arbitration.loops_frame`.

    Returns
    -------
    pandas.DataFrame
        The bars drawn: ``variant``, ``loop``, ``high_entries``, ``complete``.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()   # no pyplot: nothing to close
    >>> import pandas as pd
    >>> loops = pd.DataFrame({"variant": ["a", "a", "b"], "loop": [1, 2, 1],
    ...                       "high_entries": [1, 0, 2], "complete": [True, False, True]})
    >>> draw_loop_entries(ax, loops).shape
    (3, 4)
    """
    if not isinstance(loops, pd.DataFrame) or not {"variant", "loop", "high_entries", "complete"} <= set(
        loops
    ):
        raise TypeError("loops must be the DataFrame of repro.experiments.arbitration.loops_frame")
    variants = list(dict.fromkeys(loops["variant"]))
    width = 0.8 / max(1, len(variants))
    for k, name in enumerate(variants):
        rows = loops[loops["variant"] == name]
        x = rows["loop"].to_numpy() + (k - (len(variants) - 1) / 2) * width
        bars = ax.bar(x, rows["high_entries"], width, label=name, color=f"C{k}", edgecolor=f"C{k}")
        for bar, complete in zip(bars, rows["complete"]):
            if not complete:
                bar.set_hatch("//")
                bar.set_edgecolor("0.2")
                bar.set_alpha(0.6)
        ax.plot(x, np.zeros(len(x)), "|", color=f"C{k}", ms=8)
    ax.set_xlabel("fatigue loop (a leaves 0.1 and returns to it)")
    ax.set_ylabel("entries into the high state")
    top = int(loops["high_entries"].max()) if len(loops) else 1
    ax.set_ylim(0, max(1, top) + 0.6)
    ax.legend(loc="upper right", fontsize=8)
    return loops[["variant", "loop", "high_entries", "complete"]].reset_index(drop=True)


@validate_params({"ax": AXES, "regions": _FRAME, "value": Instance(str), "title": Instance(str)})
def draw_loop_regions(
    ax, regions: pd.DataFrame, *, value: str = "share_matching", title: str = ""
) -> pd.DataFrame:
    """App. Fig. 8: a heat map over A_th (x) x effort factor (y) of ``value``, each cell labelled.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    regions : pandas.DataFrame
        :func:`repro.experiments.fatigue_loops.loop_regions` (or the noise-free grid), with
        ``activation_threshold``, ``effort_adaptation`` and ``value``.
    value : str, default "share_matching"
        The column shown, in [0, 1] (the share of seeds matching the paper's account of Fig. 11;
        ``matches_paper`` as 0/1 for the noise-free grid).
    title : str, default ""
        The axes' title.

    Returns
    -------
    pandas.DataFrame
        The cells drawn: ``activation_threshold``, ``effort_adaptation`` and ``value``.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()   # no pyplot: nothing to close
    >>> import pandas as pd
    >>> regions = pd.DataFrame({"activation_threshold": [0.03, 0.05, 0.03, 0.05],
    ...                         "effort_adaptation": [0.6, 0.6, 1.0, 1.0],
    ...                         "share_matching": [0.2, 0.7, 0.0, 0.1]})
    >>> cells = draw_loop_regions(ax, regions)
    >>> list(cells.columns), len(cells)
    (['activation_threshold', 'effort_adaptation', 'share_matching'], 4)
    """
    need = {"activation_threshold", "effort_adaptation", value}
    if not isinstance(regions, pd.DataFrame) or not need <= set(regions.columns):
        raise TypeError(f"regions must be a DataFrame with the columns {sorted(need)}")
    grid = regions.pivot_table(index="effort_adaptation", columns="activation_threshold", values=value)
    image = ax.imshow(
        grid.to_numpy(dtype=float), origin="lower", aspect="auto", vmin=0, vmax=1, cmap="viridis"
    )
    ax.set_xticks(range(grid.shape[1]), [f"{v:g}" for v in grid.columns])
    ax.set_yticks(range(grid.shape[0]), [f"{v:g}" for v in grid.index])
    dense = grid.shape[1] > 6  # a fine grid: label only the cells that are not 0, or the labels overlap
    for (i, j), v in np.ndenumerate(grid.to_numpy(dtype=float)):
        if np.isfinite(v) and not (dense and v == 0):
            ax.text(j, i, f"{v:.2f}", ha="center", va="center", fontsize=7, color="k" if v > 0.5 else "w")
    ax.set(xlabel="activation threshold A_th", ylabel="effort factor per rest", title=title)
    ax.figure.colorbar(image, ax=ax, shrink=0.8)
    cells = grid.reset_index().melt(
        id_vars="effort_adaptation", var_name="activation_threshold", value_name=value
    )
    return cells.dropna()[["activation_threshold", "effort_adaptation", value]].reset_index(drop=True)


@validate_params({"ax": AXES, "grid": _FRAME, "summary": _FRAME, "paper_s": DURATION_S})
def draw_rest_vs_rate(ax, grid: pd.DataFrame, summary: pd.DataFrame, *, paper_s: float = 5.0) -> pd.DataFrame:
    """App. Fig. 8: the rest carried into the high pose (Fig. 10's schedule) against R.

    One dot per seed and the median, with the paper's 5 s +/- 50 % shaded.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    grid : pandas.DataFrame
        :func:`repro.experiments.fatigue_loops.rest_grid` (``recovery_rate``, ``rest_s``).
    summary : pandas.DataFrame
        :func:`repro.experiments.fatigue_loops.rest_summary` (``median_rest_s``).
    paper_s : float, default 5.0
        The paper's rest, s.

    Returns
    -------
    pandas.DataFrame
        The medians drawn: ``recovery_rate``, ``median_rest_s``.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()   # no pyplot: nothing to close
    >>> import pandas as pd
    >>> from repro.experiments.fatigue_loops import rest_summary
    >>> grid = pd.DataFrame({"seed": [0, 1, 0, 1], "recovery_rate": [0.2, 0.2, 0.3, 0.3],
    ...                      "rest_s": [5.1, 5.3, 2.0, 2.4], "f_at_change": [0.46, 0.47, 0.38, 0.39]})
    >>> draw_rest_vs_rate(ax, grid, rest_summary(grid)).to_dict("list")
    {'recovery_rate': [0.2, 0.3], 'median_rest_s': [5.2, 2.2]}
    """
    if not {"recovery_rate", "rest_s"} <= set(grid.columns) or "median_rest_s" not in summary.columns:
        raise TypeError("grid and summary must be rest_grid and rest_summary tables")
    ax.axhspan(paper_s / 2, 1.5 * paper_s, color="tab:green", alpha=0.15, label="paper: 5 s +/- 50 %")
    ax.plot(grid.recovery_rate, grid.rest_s, ".", color="0.5", ms=4, label="one seed")
    ax.plot(summary.recovery_rate, summary.median_rest_s, "o-", color="tab:red", label="median")
    ax.set(
        xlabel="recovery rate R",
        ylabel="a = 0.9 after the change to D_HMP (s)",
        title="rest carried into the high pose (Fig. 10's schedule)",
    )
    ax.legend(fontsize=7)
    return summary[["recovery_rate", "median_rest_s"]].reset_index(drop=True)
