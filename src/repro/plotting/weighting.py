"""Plots of paper 1's weighting-sensitivity grid (:mod:`repro.experiments.weighting`): heat maps of
the median ratio weighted/equal and of the share of seeds below 1, the GMR floor per K and the
literal claim."""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._constraints import Instance, validate_params
from repro.experiments.weighting_report import _example_grid
from repro.plotting.core import _axes_param, sidecar_frame

__all__ = ["draw_weighting"]

_SCHEMES = ("paper", "factor", "oracle")


def _heat_map(ax, table: pd.DataFrame, x: str, y: str, value: str, *, vmin: float, vmax: float, cmap: str):
    """Draw ``table[value]`` on the grid ``y`` (rows) x ``x`` (columns) of ``ax``, each cell annotated;
    returns the image.  Missing cells stay blank."""
    grid = table.pivot_table(index=y, columns=x, values=value, aggfunc="first")
    image = ax.imshow(grid.to_numpy(float), origin="lower", aspect="auto", vmin=vmin, vmax=vmax, cmap=cmap)
    ax.set_xticks(range(grid.shape[1]), [str(c) for c in grid.columns])
    ax.set_yticks(range(grid.shape[0]), [f"{r:g}" for r in grid.index])
    ax.grid(False)
    for (i, j), v in np.ndenumerate(grid.to_numpy(float)):
        if np.isfinite(v):
            ax.text(
                j, i, f"{v:.2f}", ha="center", va="center", fontsize=7, bbox=dict(fc="w", alpha=0.6, lw=0)
            )
    return image


def _maps(axes, summary: pd.DataFrame, value: str, vmin, vmax, cmap) -> object:
    """One row per systematic setting: the pipeline's severity x K per scheme, then the average's
    severity x scheme."""
    image = None
    for r, systematic in enumerate((False, True)):
        part = summary[summary.systematic == systematic]
        for c, scheme in enumerate(_SCHEMES):
            sel = part[(part.method == "pipeline") & (part.scheme == scheme)]
            image = _heat_map(
                axes[r, c], sel, "n_components", "severity", value, vmin=vmin, vmax=vmax, cmap=cmap
            )
            axes[r, c].set_title(f"pipeline, {scheme}, {'with' if systematic else 'no'} systematic")
            axes[r, c].set_xlabel("K")
        avg = part[part.method == "average"]
        _heat_map(axes[r, 3], avg, "scheme", "severity", value, vmin=vmin, vmax=vmax, cmap=cmap)
        axes[r, 3].set_title(f"no model, {'with' if systematic else 'no'} systematic")
        axes[r, 0].set_ylabel("severity")
    return image


def _draw_last_row(row, summary: pd.DataFrame, floor: pd.DataFrame, dilution) -> None:
    """Row 5: the learner's floor per K, the literal ratio and the joint ratio per severity, the
    dilution model's residuals."""
    ax = row[0]
    ax.semilogy(floor.n_components, 1e3 * floor.pen_rmse_m, ".", color="0.6", label="one seed")
    med = floor.groupby("n_components").pen_rmse_m.median()
    ax.semilogy(med.index, 1e3 * med.to_numpy(), "o-", label="median")
    ax.set(xlabel="K", ylabel="learner floor, pen RMSE (mm)", title="learner floor: the seed's clean trials")
    ax.set_xscale("log", base=2)
    ax.legend(fontsize=7)
    ax = row[1]
    lit = summary[(summary.method == "pipeline") & (summary.scheme == "paper")]
    for (systematic, k), part in lit.groupby(["systematic", "n_components"]):
        ax.plot(
            part.severity,
            part.median_ratio_literal,
            "o-",
            label=f"K={k}, {'with' if systematic else 'no'} sys.",
        )
    ax.axhline(1, color="k", lw=0.8)
    ax.set(xlabel="severity", ylabel="median literal ratio", title="closer to the high-weight trials (< 1)")
    ax.legend(fontsize=7)
    ax = row[2]
    jt = summary[(summary.method == "pipeline") & (summary.scheme == "paper")]
    for (systematic, k), part in jt.groupby(["systematic", "n_components"]):
        ax.plot(
            part.severity,
            part.median_ratio_joint,
            "o-",
            label=f"K={k}, {'with' if systematic else 'no'} sys.",
        )
    ax.axhline(1, color="k", lw=0.8)
    ax.set(xlabel="severity", ylabel="median joint ratio (S0-W2)", title="second metric, preset weights")
    ax.legend(fontsize=7)
    ax = row[3]
    if dilution is not None and len(dilution):
        for k, part in dilution[~dilution.systematic].groupby("n_components"):
            ax.plot(part.predicted, part.observed, ".", ms=4, label=f"K={k}")
        lo = float(min(dilution.predicted.min(), dilution.observed.min()))
        ax.plot([lo, 1.1], [lo, 1.1], "k-", lw=0.8)
        ax.set(
            xlabel="quadrature dilution, predicted",
            ylabel="pipeline ratio, observed",
            title="per seed: sqrt(L^2 + r^2 E^2) / sqrt(L^2 + E^2)",
        )
        ax.legend(fontsize=7)
    else:
        ax.axis("off")


@validate_params(
    {
        "axes": _axes_param(20),
        "summary": Instance(pd.DataFrame, example=lambda: _example_grid()[4]),
        "floor": Instance(pd.DataFrame, example=lambda: _example_grid()[1]),
        "title": Instance(str),
        "dilution": [Instance(pd.DataFrame), None],
    }
)
def draw_weighting(
    axes, summary: pd.DataFrame, floor: pd.DataFrame, *, title: str, dilution: pd.DataFrame | None = None
) -> pd.DataFrame:
    """The grid's figure on a 5 x 4 grid of axes.

    Median pen ratio (rows 1-2), share of seeds below 1 (rows 3-4), the learner's floor per K
    (median over seeds, each seed a dot), the literal claim and the joint ratio per severity, and
    the quadrature dilution model's residuals (row 5), with colour bars and ``title`` (the data's
    origin) on the axes' figure.

    Parameters
    ----------
    axes : array_like of matplotlib.axes.Axes
        A 5 x 4 grid.
    summary : pandas.DataFrame
        :func:`repro.experiments.weighting.weighting_summary`.
    floor : pandas.DataFrame
        The learner's floor per seed and K (:func:`repro.experiments.weighting.learner_floor_grid`).
    title : str
        The figure's title.
    dilution : pandas.DataFrame, optional
        :func:`repro.experiments.weighting_report.dilution_table` (None: row 5's last axes is off).

    Returns
    -------
    pandas.DataFrame
        The tables drawn, long (``panel``: ``summary``, ``floor`` and, when given, ``dilution``).

    Examples
    --------
    >>> import pandas as pd
    >>> from matplotlib.figure import Figure
    >>> from repro import paths
    >>> from repro.experiments.weighting import weighting_summary
    >>> rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")   # the stored grid
    >>> floor = pd.read_csv(paths.DATA / "sweeps" / "weighting_floor.csv")
    >>> axes = Figure(figsize=(16, 18)).subplots(5, 4)
    >>> summary = weighting_summary(rows[rows.seed < 3])   # rows 1-4 draw one cell per setting
    >>> drawn = draw_weighting(axes, summary, floor[floor.seed < 3], title="three seeds of the stored grid")
    >>> drawn.panel.unique().tolist(), summary.shape
    (['summary', 'floor'], (96, 12))
    """
    if len(np.ravel(np.asarray(axes, dtype=object))) != 20:
        raise TypeError(f"axes must be a 5 x 4 grid of matplotlib axes, got {axes!r}")
    if not isinstance(summary, pd.DataFrame) or not isinstance(floor, pd.DataFrame):
        raise TypeError("summary and floor must be DataFrames (weighting_summary, learner_floor_grid)")
    axes = np.reshape(np.asarray(axes, dtype=object), (5, 4))
    fig = axes[0, 0].figure
    im = _maps(axes[:2], summary, "median_ratio_pen", 0.4, 1.6, "RdBu_r")
    fig.colorbar(im, ax=axes[:2].ravel().tolist(), label="median pen-path ratio weighted/equal")
    im = _maps(axes[2:4], summary, "share_pen_below_1", 0.0, 1.0, "viridis")
    fig.colorbar(im, ax=axes[2:4].ravel().tolist(), label="share of seeds with ratio < 1")
    _draw_last_row(axes[4], summary, floor, dilution)
    fig.suptitle(title)
    drawn = {"summary": summary, "floor": floor}
    return sidecar_frame(drawn if dilution is None else {**drawn, "dilution": dilution})
