"""Paper 1, Fig. 6 and App. 3: the windowed AIE over trials with its cubic, the onset and the
selected trials; where the cubic's inflection fails (:mod:`repro.experiments.fatigue_learning.onset`,
:mod:`repro.experiments.fatigue_learning.onset_limits`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._constraints import Instance, Interval, validate_params
from repro.experiments.fatigue_learning.onset import (
    ANALYSIS,
    TRIALS,
    OnsetAnalysis,
    OnsetTrials,
    onset_sidecar,
)
from repro.experiments.fatigue_learning.onset_limits import _example_summary
from repro.plotting.core import _axes_param, sidecar_frame
from repro.plotting.fatigue_learning._common import _check_axes


def _draw_feature(ax, analysis: OnsetAnalysis, trials: OnsetTrials) -> None:
    feature, onset = analysis.feature, analysis.onset
    means = feature.groupby("trial").value.mean()
    fine = np.linspace(onset.trials[0], onset.trials[-1], 300)
    jitter = feature.t_start / feature.groupby("trial").t_start.transform("max").clip(lower=1) * 0.6 - 0.3
    ax.scatter(
        feature.trial + jitter, feature.value, s=5, color="0.7", label=f"AIE, {analysis.window_s:g} s windows"
    )
    ax.plot(means.index, means.values, "o", color="tab:blue", ms=4, label="per-trial mean")
    ax.plot(fine, onset.polynomial(fine), color="k", lw=1.8, label="cubic fit")
    if np.isfinite(onset.onset):
        trust = "" if onset.trusted else ", NOT trusted"
        ax.axvline(
            onset.onset, color="tab:red", lw=1.4, label=f"OF (cubic inflection) = {onset.onset:.1f}{trust}"
        )
    if np.isfinite(trials.true_onset):
        ax.axvline(
            trials.true_onset, color="tab:red", ls=":", lw=1.4, label=f"true onset = {trials.true_onset:.1f}"
        )


def _draw_selection(ax, analysis: OnsetAnalysis) -> None:
    if analysis.weights is None:
        return
    selected = analysis.weights.as_frame().assign(paper_weight=analysis.paper.weights)
    for i, r in selected.reset_index(drop=True).iterrows():
        y = analysis.onset.polynomial(r.trial)
        ax.plot(r.trial, y, "D", color="tab:orange", ms=7, zorder=5)
        ax.annotate(
            f"{r.weight:.2f}\n({r.paper_weight:.1f})",
            (r.trial, y),
            textcoords="offset points",
            xytext=(0, 10) if i % 2 == 0 else (0, -30),
            ha="center",
            fontsize=7,
        )


def _draw_weights(bx, analysis: OnsetAnalysis, trials: OnsetTrials) -> None:
    if analysis.weights is not None:
        bx.plot(
            analysis.onset.trials,
            analysis.weights.factors,
            "o-",
            color="tab:green",
            ms=3,
            label="fatigue factor (ours)",
        )
    if trials.truth is not None:
        bx.plot(
            trials.truth.trial,
            1 - trials.truth.fatigue,
            color="k",
            ls="--",
            lw=1,
            label="1 - latent fatigue (truth)",
        )
    if analysis.paper is not None:
        bx.plot(
            analysis.paper.trials,
            analysis.paper.weights,
            "D",
            color="tab:orange",
            label="paper preset weights",
        )
    if np.isfinite(analysis.onset.onset):
        bx.axvline(analysis.onset.onset, color="tab:red", lw=1.4)
    bx.set_xlabel("trial")
    bx.set_ylabel("weight")
    bx.set_ylim(0, 1.1)
    if bx.get_legend_handles_labels()[0]:
        bx.legend(loc="lower left")


@validate_params({"axes": _axes_param(2), "analysis": ANALYSIS, "trials": TRIALS})
def draw_onset(axes, analysis: OnsetAnalysis, trials: OnsetTrials) -> pd.DataFrame:
    """Paper 1, Fig. 6: windowed AIE over trials, its cubic, the onset, the selected trials and weights.

    Parameters
    ----------
    axes : array_like of matplotlib.axes.Axes
        Two axes (the feature with its cubic above, the weights per trial below).
    analysis : OnsetAnalysis
        :func:`repro.experiments.fatigue_learning.onset_analysis`.
    trials : OnsetTrials
        The :func:`repro.experiments.fatigue_learning.onset_trials` it was computed from (the
        truth is drawn when it has one).

    Returns
    -------
    pandas.DataFrame
        The drawn numbers, long: the panels of
        :func:`repro.experiments.fatigue_learning.onset_sidecar` (``windows``, ``fit`` and, when
        usable, ``selected``) under a leading ``panel`` column.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import onset_analysis, onset_trials
    >>> trials = onset_trials(quick=True)
    >>> drawn = draw_onset(Figure().subplots(2, 1), onset_analysis(trials), trials)
    >>> drawn.panel.unique().tolist()
    ['windows', 'fit', 'selected']
    """
    if not isinstance(analysis, OnsetAnalysis) or not isinstance(trials, OnsetTrials):
        raise TypeError("analysis and trials must be OnsetAnalysis (onset_analysis) and OnsetTrials")
    ax, bx = _check_axes(axes, 2)
    _draw_feature(ax, analysis, trials)
    _draw_selection(ax, analysis)
    band = ("0-10", "10-50", "50-100")[analysis.band] if analysis.band < 3 else str(analysis.band)
    ax.set_ylabel(f"AIE band {band} Hz, channel {analysis.channel + 1} (counts)")
    top = np.percentile(analysis.feature.value, 99.5)
    ax.set_ylim(0, 1.25 * top)
    ax.legend(loc="upper left", ncol=2)
    ax.set_title("selected trials (diamonds): our factor (paper's preset weight)")
    _draw_weights(bx, analysis, trials)
    return sidecar_frame(onset_sidecar(analysis, trials))


_LIMIT_SPECS = (
    ("median_abs_error_trials", "median |error| (trials)", "magma_r", 0, 10),
    ("share_trusted", "share trusted", "viridis", 0, 1),
    ("median_abs_error_trusted_trials", "median |error|, trusted runs", "magma_r", 0, 10),
)


@validate_params(
    {
        "axes": _axes_param(3),
        "summary": Instance(pd.DataFrame, example=_example_summary),
        "noise_mark": [Interval(float, 0.0, None), None],
    }
)
def draw_onset_limits(axes, summary: pd.DataFrame, *, noise_mark: float | None = None) -> pd.DataFrame:
    """Where the cubic-inflection onset fails (App. 3): heat maps of median ``abs(error)`` and share trusted.

    Rows: median ``abs(error)`` of all runs (trials), share of runs flagged trusted, median
    ``abs(error)`` of the trusted runs only (blank where none is); columns: one per noise level;
    axes: true onset (x) by transition width (y).  Each row gets a colour bar on the axes' figure.

    Parameters
    ----------
    axes : array_like of matplotlib.axes.Axes
        A 3 x n grid, n the number of noise levels of ``summary``.
    summary : pandas.DataFrame
        :func:`repro.experiments.fatigue_learning.onset_error_summary`.
    noise_mark : float, optional
        The noise ratio of the default synthetic session, named in the figure's title if given.

    Returns
    -------
    pandas.DataFrame
        ``summary``: one drawn cell per row.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import onset_error_grid, onset_error_summary
    >>> summary = onset_error_summary(onset_error_grid([5.0, 15.0, 25.0], [2.0], [0.5], n_seeds=3))
    >>> len(draw_onset_limits(Figure().subplots(3, 1), summary, noise_mark=0.5))
    3
    """
    columns = {"noise", "width_trials", "true_onset_trial", *(spec[0] for spec in _LIMIT_SPECS)}
    if not isinstance(summary, pd.DataFrame) or summary.empty:
        raise TypeError("summary must be a non-empty DataFrame (onset_error_summary)")
    missing = sorted(columns - set(summary.columns))
    if missing:
        raise ValueError(f"summary lacks the column(s) {missing}: pass onset_error_summary")
    noises = np.sort(summary.noise.unique())
    grid = np.reshape(np.array(_check_axes(axes, 3 * noises.size), dtype=object), (3, noises.size))
    fig = grid[0, 0].figure
    for row, (column, label, cmap, vmin, vmax) in enumerate(_LIMIT_SPECS):
        for col, noise in enumerate(noises):
            ax = grid[row, col]
            table = summary[summary.noise == noise].pivot(
                index="width_trials", columns="true_onset_trial", values=column
            )
            x, y = table.columns.to_numpy(float), table.index.to_numpy(float)
            mesh = ax.pcolormesh(
                np.arange(x.size + 1),
                np.arange(y.size + 1),
                table.to_numpy(float),
                cmap=cmap,
                vmin=vmin,
                vmax=vmax,
            )
            ax.set_xticks(np.arange(x.size) + 0.5, [f"{v:g}" for v in x], fontsize=7)
            ax.set_yticks(np.arange(y.size) + 0.5, [f"{v:g}" for v in y])
            ax.grid(False)
            ax.set_title(f"{label}, noise {noise:g}")
            if row == len(_LIMIT_SPECS) - 1:
                ax.set_xlabel("true onset (trial)")
            if col == 0:
                ax.set_ylabel("width (trials)")
        fig.colorbar(mesh, ax=grid[row].tolist(), label=label)
    if noise_mark is not None:
        fig.suptitle(f"noise: window spread / fatigue rise (the default synthetic session: {noise_mark:.2f})")
    return summary
