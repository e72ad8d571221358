"""Paper 2's FSM drawn: the diagram of Fig. 3 (from :func:`repro.arbitration.state_conditions`) and
the pre-experiment panels of Fig. 6 (:func:`repro.arbitration.pre_experiment`).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.patches import FancyBboxPatch

from repro._constraints import (
    Collection,
    validate_params,
)
from repro.arbitration import STATES
from repro.plotting.arbitration._common import _FRAME, AXES, COLOURS

__all__ = ["PRE_EXPERIMENT_TITLES", "draw_fsm", "draw_pre_experiment"]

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
