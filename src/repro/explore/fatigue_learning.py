"""Callbacks of the paper 1 explorer (``notebooks/fatigue_learning_explore_onset_and_weights.py``).

Each takes the knobs as keyword arguments and returns an :class:`ExplorerView`: a matplotlib Figure
and the numbers it drew, so tests drive every control without a front end; :data:`ONSET_KNOBS` and
:data:`WEIGHTING_KNOBS` are their knob tables for :func:`repro.explore.explorer`, the widget layer
both explorers share.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro._checks import as_int, as_positive_float
from repro._constraints import RATE_HZ, SEED, Boolean, Options, validate_params
from repro.experiments.fatigue_learning import onset_analysis, onset_sidecar, onset_summary, onset_trials
from repro.experiments.fatigue_learning.learning import COMPONENTS
from repro.experiments.selection import BAND, CHANNEL, SEVERITY, WINDOW_S
from repro.explore._widgets import Choice, Slider
from repro.fatigue.onset import OnsetWarning
from repro.plotting import figure_grid
from repro.plotting.fatigue_learning import draw_onset

__all__ = ["ExplorerView", "SCHEMES", "ONSET_KNOBS", "WEIGHTING_KNOBS", "onset_view", "weighting_view"]

#: Weighting schemes of the learning view: the paper's preset, our fatigue factors, equal weights.
SCHEMES = ("paper", "factor", "equal")

#: Knob tables of :func:`repro.explore.explorer` (the defaults are the functions' own).
ONSET_KNOBS = {
    "seed": Slider(0, 50, 1, 0),
    "severity": Slider(0.0, 3.0, 0.25, 1.0),
    "channel": Slider(0, 7, 1, 1),
    "band": Choice(("low", "mid", "high"), "low"),
    "window_s": Slider(0.5, 5.0, 0.5, 2.0),
}
WEIGHTING_KNOBS = {
    "seed": Slider(0, 50, 1, 0),
    "severity": Slider(0.0, 3.0, 0.25, 1.0),
    "n_components": Slider(1, 64, 1, 16),
    "scheme": Choice(SCHEMES, "paper"),
}


@dataclass(frozen=True)
class ExplorerView:
    """What one explorer control draws.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure.
    data : dict
        The plotted numbers, panel name -> DataFrame (a sidecar for ``save_figure``).
    summary : dict
        The headline numbers printed beside the figure (name -> float, bool or str).

    Examples
    --------
    >>> view = onset_view(quick=True)
    >>> {name: frame.shape for name, frame in view.data.items()}
    {'windows': (150, 4), 'fit': (30, 6), 'selected': (6, 5)}
    """

    figure: object
    data: dict
    summary: dict = field(default_factory=dict)


@validate_params(
    {
        "seed": SEED,
        "severity": SEVERITY,
        "channel": CHANNEL,
        "band": BAND,
        "window_s": WINDOW_S,
        "quick": Boolean(),
    }
)
def onset_view(
    *,
    seed: int = 0,
    severity: float = 1.0,
    channel: int = 1,
    band: str = "low",
    window_s: float = 2.0,
    quick: bool = False,
) -> ExplorerView:
    """Session seed, fatigue severity, channel, band, window -> AIE trend, cubic and onset (Fig. 6).

    Parameters
    ----------
    seed : int, default 0
        Synthetic session seed.
    severity : float, default 1.0
        Scale of the sEMG fatigue effects (0: none; 1: the generator's defaults).
    channel : int, default 1
        0-based MYO channel (the biceps).
    band : {"low", "mid", "high"}, default "low"
        < 10 Hz, 10-50 Hz or > 50 Hz.
    window_s : float, default 2.0
        Feature window, s.
    quick : bool, default False
        The first 10 s of each trial.

    Returns
    -------
    ExplorerView
        ``data``: the sidecar panels of :func:`repro.experiments.fatigue_learning.onset_sidecar`;
        ``summary``: :func:`repro.experiments.fatigue_learning.onset_summary`.

    Examples
    --------
    >>> view = onset_view(quick=True)
    >>> round(view.summary["onset_trial"], 2), view.summary["trusted"]
    (15.48, True)
    """
    trials = onset_trials("synthetic", seed=seed, severity=severity, quick=quick)
    with warnings.catch_warnings():
        # the flags are shown in the figure and the summary; a warning per slider move is noise
        warnings.simplefilter("ignore", OnsetWarning)
        analysis = onset_analysis(trials, channel=channel, band=band, window_s=window_s)
    fig, axes = figure_grid((2, 1), figsize=(8, 7), sharex=True, height_ratios=[3, 2])
    draw_onset(axes, analysis, trials)
    return ExplorerView(fig, onset_sidecar(analysis, trials), onset_summary(analysis, trials))


def _demonstrations(seed: int, severity: float, fs: float):
    from repro.synthetic.demonstrations import make_demonstrations  # noqa: PLC0415 (PyBullet: slow to import)
    from repro.synthetic.session import make_session  # noqa: PLC0415

    # the generator's defaults, (at F = 0, increase at F = 1): severity scales the increase
    scaled = {
        "tremor_m": (1e-4, 1.5e-3 * severity),
        "deviation_m": (2e-3, 1.2e-2 * severity),
        "warp": (0.05, 0.25 * severity),
        "twist_rad": (0.02, 0.08 * severity),
    }
    return make_demonstrations(make_session(seed), fs=fs, **scaled)


def _selection(seed: int, scheme: str):
    trials = onset_trials("synthetic", seed=seed)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", OnsetWarning)
        analysis = onset_analysis(trials)
    if analysis.weights is None:
        raise ValueError(f"session {seed}: the onset leaves fewer than 3 trials on a side; no selection")
    chosen = analysis.weights.trials.astype(int)
    weights = {
        "paper": analysis.paper.weights,
        "factor": analysis.weights.weights,
        "equal": np.ones(chosen.size),
    }[scheme]
    return chosen, np.asarray(weights, dtype=float)


@validate_params(
    {
        "seed": SEED,
        "severity": SEVERITY,
        "n_components": COMPONENTS,
        "scheme": Options(SCHEMES),
        "fs": RATE_HZ,
    }
)
def weighting_view(
    *,
    seed: int = 0,
    severity: float = 1.0,
    n_components: int = 16,
    scheme: str = "paper",
    fs: float = 25.0,
) -> ExplorerView:
    """K, weighting scheme, severity -> learned vs reference pen path and the weighted/equal error ratio.

    Paper 1, Sec. 5.3 and Fig. 10: the six trials around the sEMG onset of session ``seed`` are
    learned (DTW, W-GMM/GMR with ``n_components`` per joint, DMP) with the scheme's weights and
    with equal weights; both pen paths (Baxter's forward kinematics) are compared to the clean
    reference.

    Parameters
    ----------
    seed : int, default 0
        Session seed.
    severity : float, default 1.0
        Scale of the demonstrations' fatigue effects (tremor, path deviation, time warp, W3 turn;
        1 = the generator's defaults).
    n_components : int, default 16
        Gaussian components per joint (K; paper: 16).
    scheme : {"paper", "factor", "equal"}, default "paper"
        ``"paper"`` (0.9 ... 0.2), ``"factor"`` (our fatigue factors) or ``"equal"``.
    fs : float, default 25.0
        Sampling rate of the demonstrations' joint recordings, Hz (> 24 Hz: the tremor).

    Returns
    -------
    ExplorerView
        ``data["paths"]``: ``model``, ``x_m``, ``y_m``, ``z_m`` per sample.

    Examples
    --------
    >>> view = weighting_view(n_components=8)  # doctest: +SKIP
    >>> view.data["paths"].model.unique().tolist()[0]  # doctest: +SKIP
    'reference'
    >>> from repro.explore.fatigue_learning import WEIGHTING_KNOBS
    >>> sorted(WEIGHTING_KNOBS)
    ['n_components', 'scheme', 'seed', 'severity']
    """
    from repro.learning import compare_weighting  # noqa: PLC0415
    from repro.sim.baxter import Baxter  # noqa: PLC0415

    seed = as_int(seed, "seed", minimum=0)
    severity = as_positive_float(severity, "severity", allow_zero=True)
    n_components = as_int(n_components, "n_components", minimum=1)
    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {list(SCHEMES)}, got {scheme!r}")
    fs = as_positive_float(fs, "fs")
    demos = _demonstrations(seed, severity, fs)
    chosen, weights = _selection(seed, scheme)
    with Baxter(pen_offset=demos.pen_offset) as robot:
        comparison = compare_weighting(
            [demos.joints[t - 1] for t in chosen],
            weights,
            fs=fs,
            clean_reference=demos.reference_joints,
            tip_path=robot.tip_path,
            n_components=n_components,
        )
        paths = {
            "reference": demos.reference_tip,
            "weighted": robot.tip_path(comparison.weighted.joints),
            "equal": robot.tip_path(comparison.equal.joints),
        }
    data = {
        "paths": pd.concat(
            [
                pd.DataFrame({"model": m, "x_m": p[:, 0], "y_m": p[:, 1], "z_m": p[:, 2]})
                for m, p in paths.items()
            ],
            ignore_index=True,
        ),
        "errors": comparison.errors,
        "selection": pd.DataFrame({"trial": chosen, "weight": weights}),
    }
    summary = {"ratio_pen": comparison.ratio_pen, "ratio_joint": comparison.ratio_joint}
    return ExplorerView(_paths_figure(paths, comparison, scheme, n_components), data, summary)


def _paths_figure(paths, comparison, scheme: str, n_components: int):
    fig, ax = plt.subplots(figsize=(6, 5))
    styles = {"reference": ("k", "--"), "weighted": ("tab:red", "-"), "equal": ("tab:blue", "-")}
    for name, p in paths.items():
        color, ls = styles[name]
        ax.plot(p[:, 0], p[:, 1], color=color, ls=ls, lw=1.2, label=name)
    pen = comparison.errors.set_index("model").pen_rmse_m
    ax.set_title(
        f"scheme {scheme}, K = {n_components}: pen RMSE weighted {1e3 * pen['weighted']:.1f} mm, "
        f"equal {1e3 * pen['equal']:.1f} mm (ratio {comparison.ratio_pen:.2f})",
        fontsize=8,
    )
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best")
    fig.tight_layout()
    return fig
