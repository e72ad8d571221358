"""Paper 2's loop and rest plots (Fig. 11, App. Fig. 8): the high-state entries per loop, the regions
of the A_th x effort-factor grid and the rest carried into the high pose against R.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._constraints import (
    DURATION_S,
    Instance,
    validate_params,
)
from repro.plotting.arbitration._common import _FRAME, AXES

__all__ = ["draw_loop_entries", "draw_loop_regions", "draw_rest_vs_rate"]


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
