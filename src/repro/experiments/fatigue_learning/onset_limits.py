"""Paper 1, App. 3: where the cubic's inflection finds the onset of fatigue: the feature's noise
ratio, the onset-error grid, its summary and reliable onsets, and the onset limits' claims rows."""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_float_array, as_int, as_positive_float
from repro._constraints import SEED, Boolean, Instance, Interval, Vector, validate_params
from repro.experiments.fatigue_learning._common import _claim
from repro.experiments.fatigue_learning.onset import (
    ANALYSIS,
    ONSET_TOLERANCE_TRIALS,
    TRIALS,
    OnsetAnalysis,
    OnsetTrials,
)
from repro.experiments.selection import _flag
from repro.fatigue.onset import fatigue_onset
from repro.synthetic.session import latent_fatigue

#: The share of the session from which the synthetic true onset is drawn (App. 3).
DEFAULT_ONSET_RANGE = (0.4, 0.65)


@validate_params({"analysis": ANALYSIS, "trials": TRIALS})
def feature_noise_ratio(analysis: OnsetAnalysis, trials: OnsetTrials) -> float:
    """Spread of the windowed feature in units of its fatigue rise, measured on a synthetic session.

    The windows' values are regressed on the trial's latent fatigue F (``value = a + b F + e``);
    the ratio is ``sd(e) / b``: the ``noise`` axis of :func:`onset_error_grid` on which this
    session sits.

    Parameters
    ----------
    analysis : OnsetAnalysis
        :func:`onset_analysis` of ``trials``.
    trials : OnsetTrials
        Synthetic :func:`onset_trials` (with a truth).

    Returns
    -------
    float
        Dimensionless.

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import onset_analysis, onset_trials
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s each
    >>> analysis = onset_analysis(trials)
    >>> round(feature_noise_ratio(analysis, trials), 2)
    0.5
    """
    if trials.truth is None:
        raise ValueError("trials has no truth (real data): the noise ratio needs the latent fatigue")
    fatigue = trials.truth.set_index("trial").fatigue
    f = fatigue.reindex(analysis.feature.trial).to_numpy()
    v = analysis.feature.value.to_numpy()
    slope, intercept = np.polyfit(f, v, 1)
    if not slope > 0:
        raise ValueError("the feature does not rise with the latent fatigue: no rise to compare to")
    return float(np.std(v - (intercept + slope * f), ddof=2) / slope)


#: Most cells of the onset-error grid (onsets x widths x noises): App. 3's has 168.
MAX_GRID_CELLS = 10_000
#: Most runs of one grid (cells x n_seeds): App. 3's full grid has 3,360 (about 10 s); 100,000
#: take about two minutes.
MAX_GRID_RUNS = 100_000
#: Most windows of one run's session (n_trials x windows_per_trial; the paper's: 300).
MAX_GRID_WINDOWS = 100_000
_GRID_AXIS = Vector(None, 0.0, 1e6, max_length=MAX_GRID_CELLS)


def _check_grid_work(cells: int, n_seeds: int, n_trials: int, windows: int) -> None:
    """Refuse a grid whose runs or windows exceed :data:`MAX_GRID_RUNS`, :data:`MAX_GRID_WINDOWS`."""
    if cells * n_seeds > MAX_GRID_RUNS:
        raise ValueError(
            f"onset_error_grid: n_seeds={n_seeds} is not allowed for {cells} cells; it must keep "
            f"cells x n_seeds <= {MAX_GRID_RUNS}"
        )
    if n_trials * windows > MAX_GRID_WINDOWS:
        raise ValueError(
            f"onset_error_grid: windows_per_trial={windows} is not allowed with n_trials={n_trials}; "
            f"it must keep n_trials x windows_per_trial <= {MAX_GRID_WINDOWS}"
        )


def _example_runs() -> pd.DataFrame:
    """A two-cell :func:`onset_error_grid` (for the parameter test)."""
    return onset_error_grid([10.0, 15.0], [2.0], [0.5], n_seeds=2)


def _example_summary() -> pd.DataFrame:
    return onset_error_summary(_example_runs())


@validate_params(
    {
        "onsets": [_GRID_AXIS, Interval(float, 0.0, 1e6)],
        "widths": [_GRID_AXIS, Interval(float, 0.0, 1e6)],
        "noises": [_GRID_AXIS, Interval(float, 0.0, 1e6)],
        "n_seeds": Interval(int, 1, limits.MAX_SEEDS),
        "n_trials": Interval(int, 5, limits.MAX_TRIALS),
        "windows_per_trial": Interval(int, 1, limits.MAX_TRIALS),
        "seed": SEED,
    }
)
def onset_error_grid(
    onsets,
    widths,
    noises,
    *,
    n_seeds: int = 20,
    n_trials: int = 30,
    windows_per_trial: int = 10,
    seed: int = 0,
) -> pd.DataFrame:
    """Estimation error of the cubic-inflection onset against the truth over a grid (paper 1, Sec. 5.3).

    Feature model (ours): trial i of ``n_trials`` has the session's logistic latent fatigue
    ``F_i = 1 / (1 + exp(-(i - onset) / width))`` (:func:`repro.synthetic.session.latent_fatigue`)
    and ``windows_per_trial`` window values ``F_i + noise z``, ``z ~ N(0, 1)``: ``noise`` is the
    spread of one window in units of the whole fatigue rise of the feature.  Each run fits the
    cubic (:func:`repro.fatigue.fatigue_onset`) and records its inflection and trust flags.

    Parameters
    ----------
    onsets : iterable of float
        True onsets, trials (within 1..n_trials).
    widths : iterable of float
        Logistic widths, trials (> 0).
    noises : iterable of float
        Window spread / fatigue rise (>= 0).
    n_seeds : int, default 20
        Runs per cell.
    n_trials : int, default 30
        Trials per session.
    windows_per_trial : int, default 10
        Feature windows per trial.
    seed : int, default 0
        Base seed; run r of cell (a, b, c) draws from ``SeedSequence(seed, spawn_key=(a, b, c, r))``.

    Returns
    -------
    pandas.DataFrame
        One row per run: ``true_onset_trial``, ``width_trials``, ``noise``, ``run``,
        ``onset_trial`` (NaN when no inflection exists), ``error_trials`` (estimate - truth),
        ``ok``, ``trusted``.

    Examples
    --------
    >>> runs = onset_error_grid([15.0], [2.0], [0.5], n_seeds=3)
    >>> len(runs), bool(runs.trusted.all()), bool((runs.error_trials.abs() < 1.5).all())
    (3, True, True)
    """
    names = ("onsets", "widths", "noises")
    grid = [
        np.atleast_1d(as_float_array(v, name, min_samples=0))
        for name, v in zip(names, (onsets, widths, noises))
    ]
    for name, values in zip(names, grid):
        if values.ndim != 1 or values.size == 0 or not np.all(np.isfinite(values)):
            raise ValueError(f"{name} must be a non-empty 1-D sequence of finite numbers")
    n_seeds = as_int(n_seeds, "n_seeds", minimum=1)
    n_trials = as_int(n_trials, "n_trials", minimum=5)
    windows = as_int(windows_per_trial, "windows_per_trial", minimum=1)
    seed = as_int(seed, "seed", minimum=0)
    _check_grid_work(grid[0].size * grid[1].size * grid[2].size, n_seeds, n_trials, windows)
    if np.any(grid[0] < 1) or np.any(grid[0] > n_trials):
        raise ValueError(f"onsets must lie within 1..{n_trials} trials")
    if np.any(grid[1] <= 0) or np.any(grid[2] < 0):
        raise ValueError("widths must be > 0 and noises >= 0")
    trial = np.repeat(np.arange(1, n_trials + 1), windows)
    rows = []
    for a, onset in enumerate(grid[0]):
        for b, width in enumerate(grid[1]):
            fatigue = np.repeat(latent_fatigue(np.arange(1, n_trials + 1), onset, width), windows)
            for c, noise in enumerate(grid[2]):
                for r in range(n_seeds):
                    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(a, b, c, r)))
                    fit = fatigue_onset(trial, fatigue + noise * rng.standard_normal(trial.size), warn=False)
                    rows.append((onset, width, noise, r, fit.onset, fit.onset - onset, fit.ok, fit.trusted))
    cols = [
        "true_onset_trial",
        "width_trials",
        "noise",
        "run",
        "onset_trial",
        "error_trials",
        "ok",
        "trusted",
    ]
    return pd.DataFrame(rows, columns=cols)


@validate_params({"runs": Instance(pd.DataFrame, example=_example_runs)})
def onset_error_summary(runs: pd.DataFrame) -> pd.DataFrame:
    """Per grid cell of :func:`onset_error_grid`: median ``abs(error)``, share trusted, share usable.

    Parameters
    ----------
    runs : pandas.DataFrame
        As :func:`onset_error_grid` returns.

    Returns
    -------
    pandas.DataFrame
        ``true_onset_trial``, ``width_trials``, ``noise``, ``median_abs_error_trials`` (over the
        runs with an inflection; NaN if none has one), ``median_abs_error_trusted_trials`` (over
        the trusted runs only; NaN if none is trusted), ``share_trusted``, ``share_ok``, ``runs``.

    Examples
    --------
    >>> axes = onset_grid_axes(quick=True)   # 3 onsets x 1 width x 1 noise, 3 runs a cell
    >>> runs = onset_error_grid(axes["onsets"], axes["widths"], axes["noises"], n_seeds=axes["n_seeds"])
    >>> summary = onset_error_summary(runs)
    >>> summary[["true_onset_trial", "share_trusted"]].values.tolist()   # only mid-session is found
    [[5.0, 0.0], [15.0, 1.0], [25.0, 0.0]]
    """
    keys = ["true_onset_trial", "width_trials", "noise"]
    missing = sorted(set(keys + ["error_trials", "ok", "trusted"]) - set(runs.columns))
    if missing:
        raise ValueError(f"runs lacks column(s) {missing}: pass the result of onset_error_grid")
    abs_error = runs.error_trials.abs()
    grouped = runs.assign(abs_error=abs_error, trusted_error=abs_error.where(runs.trusted)).groupby(keys)
    return pd.DataFrame(
        {
            "median_abs_error_trials": grouped.abs_error.median(),
            "median_abs_error_trusted_trials": grouped.trusted_error.median(),
            "share_trusted": grouped.trusted.mean(),
            "share_ok": grouped.ok.mean(),
            "runs": grouped.size(),
        }
    ).reset_index()


@validate_params({"quick": Boolean()})
def onset_grid_axes(quick: bool = False) -> dict[str, object]:
    """The grid of App. 3 (onset limits): true onsets, widths, noise levels and runs per cell.

    Full: onsets every 2 trials over the whole 30-trial session, widths 1-6 trials, noise 0.1-1
    (window spread / fatigue rise), 20 runs a cell; quick: a 3 x 1 x 1 grid of 3 runs.

    Parameters
    ----------
    quick : bool, default False
        The quick grid.

    Returns
    -------
    dict
        ``onsets``, ``widths``, ``noises`` (lists) and ``n_seeds`` (int), for :func:`onset_error_grid`.

    Examples
    --------
    >>> onset_grid_axes(quick=True)
    {'onsets': [5.0, 15.0, 25.0], 'widths': [2.0], 'noises': [0.5], 'n_seeds': 3}
    """
    if _flag(quick, "quick"):
        return dict(onsets=[5.0, 15.0, 25.0], widths=[2.0], noises=[0.5], n_seeds=3)
    return dict(
        onsets=np.arange(2.0, 30.0, 2.0).tolist(),
        widths=[1.0, 2.0, 4.0, 6.0],
        noises=[0.1, 0.5, 1.0],
        n_seeds=20,
    )


_SUMMARY = Instance(pd.DataFrame, example=_example_summary)


@validate_params(
    {
        "summary": _SUMMARY,
        "width": Interval(float, 0.0, 1e6, closed="right"),
        "noise": Interval(float, 0.0, 1e6),
        "max_error_trials": Interval(float, 0.0, None),
        "min_share_trusted": Interval(float, 0.0, 1.0),
    }
)
def reliable_onsets(
    summary: pd.DataFrame,
    *,
    width: float,
    noise: float,
    max_error_trials: float = 1.5,
    min_share_trusted: float = 0.9,
) -> np.ndarray:
    """True onsets (trials) of one width and noise where the cubic's inflection is reliable.

    Reliable: median ``abs(error)`` <= ``max_error_trials`` and at least ``min_share_trusted`` of
    the runs trusted.

    Parameters
    ----------
    summary : pandas.DataFrame
        As :func:`onset_error_summary` returns.
    width : float
        Transition width, trials (a value of the grid).
    noise : float
        Noise, spread / rise (a value of the grid).
    max_error_trials : float, default 1.5
        Largest median absolute error, trials.
    min_share_trusted : float, default 0.9
        Smallest share of trusted runs.

    Returns
    -------
    numpy.ndarray
        The sorted onsets that pass, trials.

    Examples
    --------
    >>> axes = onset_grid_axes(quick=True)   # 3 onsets x 1 width x 1 noise, 3 runs a cell
    >>> runs = onset_error_grid(axes["onsets"], axes["widths"], axes["noises"], n_seeds=axes["n_seeds"])
    >>> summary = onset_error_summary(runs)
    >>> reliable_onsets(summary, width=2.0, noise=0.5).tolist()
    [15.0]
    """
    width = as_positive_float(width, "width")
    noise = as_positive_float(noise, "noise", allow_zero=True)
    cells = summary[np.isclose(summary.width_trials, width) & np.isclose(summary.noise, noise)]
    if cells.empty:
        raise ValueError(f"summary has no cell with width={width!r} and noise={noise!r}")
    good = (cells.median_abs_error_trials <= max_error_trials) & (cells.share_trusted >= min_share_trusted)
    return np.sort(cells.true_onset_trial[good].to_numpy())


@validate_params(
    {
        "summary": _SUMMARY,
        "width": Interval(float, 0.0, 1e6, closed="right"),
        "noise": Interval(float, 0.0, 1e6),
        "n_trials": Interval(int, 2, limits.MAX_TRIALS),
        "quick": Boolean(),
    }
)
def onset_limits_claims(
    summary: pd.DataFrame, *, width: float, noise: float, n_trials: int = 30, quick: bool = False
) -> list:
    """App. 3: the range of true onsets over which the cubic's inflection is reliable.

    The range (:func:`reliable_onsets`) is set against the range from which the synthetic onset is
    drawn.  ``measured``: the grid of :func:`onset_error_grid` could have shown a narrower range.
    With no reliable onset, the lowest is written as 1 and the highest as 0 (both rows fail).

    Parameters
    ----------
    summary : pandas.DataFrame
        As :func:`onset_error_summary` returns.
    width : float
        Transition width of the session judged, trials (the grid's nearest is used).
    noise : float
        Noise of the session judged, spread / rise (the grid's nearest is used).
    n_trials : int, default 30
        Trials of the session.
    quick : bool, default False
        The grid is the quick one (written into the rows).

    Returns
    -------
    list of Claim
        Two rows: the lowest and the highest reliable onset.

    Examples
    --------
    >>> axes = onset_grid_axes(quick=True)   # 3 onsets x 1 width x 1 noise, 3 runs a cell
    >>> runs = onset_error_grid(axes["onsets"], axes["widths"], axes["noises"], n_seeds=axes["n_seeds"])
    >>> summary = onset_error_summary(runs)
    >>> len(onset_limits_claims(summary, width=2.0, noise=0.5, quick=True))
    2
    """
    n_trials = as_int(n_trials, "n_trials", minimum=2)
    if not isinstance(summary, pd.DataFrame) or summary.empty:
        raise ValueError("summary must be a non-empty onset_error_summary")
    width = _nearest(summary.width_trials, as_positive_float(width, "width"))
    noise = _nearest(summary.noise, as_positive_float(noise, "noise", allow_zero=True))
    ok = reliable_onsets(summary, width=width, noise=noise, max_error_trials=ONSET_TOLERANCE_TRIALS)
    lowest, highest = (ok.min() / n_trials, ok.max() / n_trials) if ok.size else (1.0, 0.0)
    runs = int(summary.runs.max()) if "runs" in summary.columns and len(summary) else 0
    onsets = summary.true_onset_trial.nunique()
    grid = f"width {width:g} trials, noise {noise:g}, {onsets} true onsets x {runs} runs" + (
        " (quick grid)" if _flag(quick, "quick") else ""
    )
    reliable = f"|error| <= {ONSET_TOLERANCE_TRIALS:g} trials (median) and >= 90 % trusted"
    lo, hi = DEFAULT_ONSET_RANGE
    return [
        _claim(
            "App. 3",
            f"lowest reliable true onset (share of the session), {reliable}, {grid}",
            "",
            lowest,
            f"<= {lo:g}",
            "finding",
            "could fail: the cubic's inflection drifts toward the middle for onsets near the session's ends",
            f"goal: reliable over the generator's draw range [{lo:g}, {hi:g}]",
        ),
        _claim(
            "App. 3",
            f"highest reliable true onset (share of the session), {reliable}, {grid}",
            "",
            highest,
            f">= {hi:g}",
            "finding",
            "could fail: the cubic's inflection drifts toward the middle for onsets near the session's ends",
            f"goal: reliable over the generator's draw range [{lo:g}, {hi:g}]",
        ),
    ]


def _nearest(levels: pd.Series, value: float) -> float:
    levels = np.unique(levels.to_numpy(dtype=float))
    return float(levels[np.argmin(np.abs(levels - value))])
