"""Paper 1, Fig. 6 and App. 3: the per-trial sEMG, the windowed AIE, its cubic and the onset of
fatigue, the six selected trials, the onset-error grid and reliable onsets, and their claims rows."""

from __future__ import annotations

import functools
import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_float_array, as_int, as_positive_float
from repro._constraints import (
    PATH,
    SEED,
    Boolean,
    Instance,
    Interval,
    Options,
    Vector,
    validate_params,
)
from repro.experiments.fatigue_learning._common import _claim, _session_folder
from repro.experiments.selection import BAND, CHANNEL, SEVERITY, WINDOW_S, _choice, _flag, band_index
from repro.fatigue.onset import (
    OnsetResult,
    OnsetWarning,
    TrialWeights,
    fatigue_onset,
    feature_by_trial,
    trial_weights,
)
from repro.io import read_myo_session
from repro.synthetic.semg import SemgParams, semg_session
from repro.synthetic.session import latent_fatigue


@dataclass(frozen=True)
class OnsetTrials:
    """The trials of Fig. 6: one sEMG recording per trial and, for synthetic data, the truth.

    Attributes
    ----------
    recordings : tuple of numpy.ndarray
        (samples, channels) arrays, one per trial, chronological, counts.
    fs : float
        Sampling rate, Hz.
    trials : numpy.ndarray
        (n_trials,) 1-based trial numbers.
    source : str
        ``"real"`` or ``"synthetic"``.
    truth : pandas.DataFrame or None
        Per-trial truth (:func:`repro.synthetic.semg.spectral_truth`), None for real data.
    true_onset : float
        The true onset of fatigue, trials (NaN for real data).

    Examples
    --------
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s each
    >>> trials.source, trials.fs, len(trials.recordings), trials.recordings[0].shape
    ('synthetic', 200.0, 30, (2000, 8))
    """

    recordings: tuple
    fs: float
    trials: np.ndarray
    source: str
    truth: pd.DataFrame | None
    true_onset: float


@validate_params(
    {
        "data_source": Options(("real", "synthetic")),
        "session_dir": [PATH, None],
        "seed": SEED,
        "severity": SEVERITY,
        "quick": Boolean(),
    }
)
def onset_trials(
    data_source: str = "synthetic",
    *,
    session_dir=None,
    seed: int = 0,
    severity: float = 1.0,
    quick: bool = False,
) -> OnsetTrials:
    """The per-trial sEMG that Fig. 6's cubic is fitted to (paper 1, Sec. 5.3).

    Parameters
    ----------
    data_source : {"synthetic", "real"}, default "synthetic"
        ``"synthetic"``: a 30-trial session of :func:`repro.synthetic.semg.semg_session` (known
        onset); ``"real"``: every ``<n>.txt`` of the MYO folder ``session_dir`` as one trial, in
        numeric order (a gesture recording without fatigue).
    session_dir : str or pathlib.Path, optional
        The folder for ``"real"`` (None or ``""``: the shipped session).
    seed : int, default 0
        Seed of the synthetic session.
    severity : float, default 1.0
        Scale of the synthetic fatigue effects (spectral compression, rms rise, low-band share;
        1 = the model's defaults, 0 = no fatigue in the sEMG).
    quick : bool, default False
        Keep the first 10 s of each trial.

    Returns
    -------
    OnsetTrials

    Examples
    --------
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s each
    >>> trials.trials[:3].tolist(), round(trials.true_onset, 2)
    ([1, 2, 3], 15.9)
    """
    _choice(data_source, "data_source", ("real", "synthetic"))
    keep_s = 10.0 if _flag(quick, "quick") else None
    if data_source == "real":
        session = read_myo_session(_session_folder(session_dir))
        recs = [r.emg if keep_s is None else r.emg[: int(round(keep_s * r.fs))] for r in session.values()]
        fs = next(iter(session.values())).fs
        return OnsetTrials(tuple(recs), fs, np.arange(1, len(recs) + 1), "real", None, float("nan"))
    severity = as_positive_float(severity, "severity", allow_zero=True)
    base = SemgParams()
    params = SemgParams(
        kappa=min(base.kappa * severity, 0.9), rho=base.rho * severity, eta=base.eta * severity
    )
    data = semg_session(as_int(seed, "seed", minimum=0), max_duration_s=keep_s, params=params)
    return OnsetTrials(
        data.recordings, data.fs, data.trials, "synthetic", data.truth, float(data.onset_trial)
    )


@dataclass(frozen=True)
class OnsetAnalysis:
    """Fig. 6's chain: the windowed feature, the cubic and its onset, the selected trials.

    Attributes
    ----------
    feature : pandas.DataFrame
        :func:`repro.fatigue.feature_by_trial` (``trial``, ``t_start``, ``value``,
        ``invalid_fraction``).
    onset : OnsetResult
        The cubic and its inflection (:class:`repro.fatigue.OnsetResult`, with its trust flags).
    weights : TrialWeights or None
        Our fatigue factors of the six selected trials; None when the onset is unusable.
    paper : TrialWeights or None
        The same trials with the paper's preset weights; None when the onset is unusable.
    channel : int
        The feature's 0-based channel.
    band : int
        The feature's band index (0 = low).
    window_s : float
        The feature's window, s.

    Examples
    --------
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s each
    >>> analysis = onset_analysis(trials)
    >>> analysis.channel, analysis.band, analysis.window_s, analysis.paper.weights.tolist()
    (1, 0, 2.0, [0.9, 0.8, 0.7, 0.4, 0.3, 0.2])
    """

    feature: pd.DataFrame
    onset: OnsetResult
    weights: TrialWeights | None
    paper: TrialWeights | None
    channel: int
    band: int
    window_s: float


@functools.cache
def _example_trials() -> OnsetTrials:
    """A cheap valid :class:`OnsetTrials` (quick synthetic session) for the parameter test."""
    return onset_trials(quick=True)


@functools.cache
def _example_analysis() -> OnsetAnalysis:
    """:func:`onset_analysis` of :func:`_example_trials` (for the parameter test)."""
    return onset_analysis(_example_trials())


#: The trials and analysis parameters of Fig. 6's calls.
TRIALS = Instance(OnsetTrials, example=_example_trials)
ANALYSIS = Instance(OnsetAnalysis, example=_example_analysis)
_PAIR = {"analysis": ANALYSIS, "trials": TRIALS}


@validate_params(
    {
        "trials": TRIALS,
        "channel": CHANNEL,
        "band": BAND,
        "window_s": WINDOW_S,
        "method": Options(("desa1", "desa2", "hilbert")),
    }
)
def onset_analysis(
    trials: OnsetTrials, *, channel: int = 1, band="low", window_s: float = 2.0, method: str = "desa1"
) -> OnsetAnalysis:
    """Windowed AIE of one channel and band per trial, its cubic, the onset and the six weighted trials.

    Paper 1, Sec. 5.3 (Fig. 6).  Trust warnings of the onset and weights are issued once, by
    :func:`repro.fatigue.fatigue_onset` (the result carries the flags).

    Parameters
    ----------
    trials : OnsetTrials
        As :func:`onset_trials` returns.
    channel : int, default 1
        0-based channel (the MYO's second channel, the biceps in paper 1).
    band : str or int, default "low"
        ``"low"`` (< 10 Hz, the paper's), ``"mid"``, ``"high"``, or its index.
    window_s : float, default 2.0
        Feature window, s (paper: 2).
    method : str, default "desa1"
        Estimator of :func:`repro.emg.aie_aif`.

    Returns
    -------
    OnsetAnalysis

    Examples
    --------
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s each
    >>> analysis = onset_analysis(trials)
    >>> round(analysis.onset.onset, 2), analysis.weights.trials.tolist()   # truth: 15.90
    (15.48, [1, 8, 15, 16, 23, 30])
    """
    if not isinstance(trials, OnsetTrials):
        raise TypeError(f"trials must be OnsetTrials (onset_trials), got {type(trials).__name__}")
    b = band_index(band)
    feature = feature_by_trial(
        trials.recordings,
        trials.fs,
        channel=channel,
        band=b,
        window_s=window_s,
        method=method,
        trials=[int(t) for t in trials.trials],
    )
    onset = fatigue_onset(feature.trial, feature.value)
    weights = paper = None
    if onset.ok and _enough_trials(onset):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", OnsetWarning)
            weights = trial_weights(onset)
            paper = trial_weights(onset, preset="paper")
        if weights.collapsed:
            warnings.warn("trial weights collapse in one step", OnsetWarning, stacklevel=2)
    return OnsetAnalysis(feature, onset, weights, paper, int(channel), b, float(window_s))


def _enough_trials(onset: OnsetResult, n: int = 3) -> bool:
    return bool((onset.trials < onset.onset).sum() >= n and (onset.trials > onset.onset).sum() >= n)


@validate_params(_PAIR)
def onset_sidecar(analysis: OnsetAnalysis, trials: OnsetTrials) -> dict[str, pd.DataFrame]:
    """Fig. 6's sidecar panels: ``windows``, ``fit`` (per trial) and ``selected`` (when usable).

    Units are in the column names; the truth columns are NaN for real data.

    Parameters
    ----------
    analysis : OnsetAnalysis
        :func:`onset_analysis` of ``trials``.
    trials : OnsetTrials
        As :func:`onset_trials` returns.

    Returns
    -------
    dict of str to pandas.DataFrame
        ``windows`` (``trial``, ``t_start_s``, ``aie_counts``, ``invalid_fraction``), ``fit``
        (per trial: ``fitted_counts``, ``factor``, ``truth_fatigue``, ``onset_trial``,
        ``true_onset_trial``) and ``selected`` (``trial``, ``weight``, ``factor``,
        ``before_onset``, ``paper_weight``).

    Examples
    --------
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s each
    >>> analysis = onset_analysis(trials)
    >>> {name: frame.shape for name, frame in onset_sidecar(analysis, trials).items()}
    {'windows': (150, 4), 'fit': (30, 6), 'selected': (6, 5)}
    """
    onset = analysis.onset
    n = onset.trials.size
    truth = (
        trials.truth.set_index("trial").fatigue.reindex(onset.trials).to_numpy()
        if trials.truth is not None
        else np.full(n, np.nan)
    )
    factors = analysis.weights.factors if analysis.weights is not None else np.full(n, np.nan)
    out = {
        "windows": analysis.feature[["trial", "t_start", "value", "invalid_fraction"]].rename(
            columns={"t_start": "t_start_s", "value": "aie_counts"}
        ),
        "fit": pd.DataFrame(
            {
                "trial": onset.trials,
                "fitted_counts": onset.fitted,
                "factor": factors,
                "truth_fatigue": truth,
                "onset_trial": onset.onset,
                "true_onset_trial": trials.true_onset,
            }
        ),
    }
    if analysis.weights is not None:
        out["selected"] = (
            analysis.weights.as_frame()
            .assign(paper_weight=analysis.paper.weights)
            .astype({"before_onset": int})
        )
    return out


@validate_params(_PAIR)
def onset_summary(analysis: OnsetAnalysis, trials: OnsetTrials) -> dict[str, object]:
    """The headline numbers of Fig. 6: estimated and true onset, error, trust flags, fit quality.

    Parameters
    ----------
    analysis : OnsetAnalysis
        :func:`onset_analysis` of ``trials``.
    trials : OnsetTrials
        As :func:`onset_trials` returns.

    Returns
    -------
    dict
        ``onset_trial``, ``true_onset_trial`` and ``error_trials`` (NaN for real data),
        ``trusted``, ``r_squared``, ``p_value``, ``reasons`` (joined by "; "),
        ``weights_collapsed``, ``masked_share`` (mean masked share of the feature's windows).

    Examples
    --------
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s each
    >>> analysis = onset_analysis(trials)
    >>> s = onset_summary(analysis, trials)
    >>> round(s["error_trials"], 2), s["trusted"], s["reasons"]
    (-0.41, True, '')
    """
    onset = analysis.onset
    return {
        "onset_trial": onset.onset,
        "true_onset_trial": trials.true_onset,
        "error_trials": onset.onset - trials.true_onset,
        "trusted": onset.trusted,
        "r_squared": onset.r_squared,
        "p_value": onset.p_value,
        "reasons": "; ".join(onset.reasons),
        "weights_collapsed": bool(analysis.weights is not None and analysis.weights.collapsed),
        "masked_share": float(analysis.feature.invalid_fraction.mean()),
    }


@validate_params(_PAIR)
def onset_report(analysis: OnsetAnalysis, trials: OnsetTrials) -> str:
    """Fig. 6's printed summary: the onset (against the truth when known), the cubic, the trust flags.

    Parameters
    ----------
    analysis : OnsetAnalysis
        :func:`onset_analysis` of ``trials``.
    trials : OnsetTrials
        As :func:`onset_trials` returns.

    Returns
    -------
    str
        The lines joined by newlines.

    Examples
    --------
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s each
    >>> analysis = onset_analysis(trials)
    >>> print(onset_report(analysis, trials).splitlines()[0][:66])
    onset of fatigue: estimated 15.48, true 15.90 (error -0.41 trials)
    """
    s = onset_summary(analysis, trials)
    onset = analysis.onset
    truth = (
        f", true {s['true_onset_trial']:.2f} (error {s['error_trials']:+.2f} trials)"
        if np.isfinite(s["true_onset_trial"])
        else " (real data: no true onset)"
    )
    lines = [
        f"onset of fatigue: estimated {s['onset_trial']:.2f}{truth}; cubic coefficients c0..c3 = "
        f"{np.round(onset.coefficients, 5).tolist()}; mean masked share {s['masked_share']:.3f}",
        f"trusted: {s['trusted']} (R^2 = {s['r_squared']:.3f}, F-test p = {s['p_value']:.2g}, "
        f"rising = {onset.rising}, inside the trials = {onset.in_range})",
        *[f"  not trusted: {r}" for r in onset.reasons],
    ]
    if analysis.weights is None:
        lines.append("  no trials selected: the onset leaves fewer than 3 trials on a side")
    elif s["weights_collapsed"]:
        lines.append("  our fatigue factors collapse in one step: they do not grade the trials")
    return "\n".join(lines)


@validate_params(_PAIR)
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


#: Onset error (trials) within which the estimate is read as the truth (Fig. 6, App. 3).
ONSET_TOLERANCE_TRIALS = 1.5
#: The share of the session from which the synthetic true onset is drawn (App. 3).
DEFAULT_ONSET_RANGE = (0.4, 0.65)


@validate_params({**_PAIR, "quick": Boolean()})
def onset_claims(analysis: OnsetAnalysis, trials: OnsetTrials, *, quick: bool = False) -> list:
    """Fig. 6: the onset against the truth (synthetic data) and the onset's trust flags.

    On synthetic data every row is ``consistency``: the session's onset was placed mid-session by
    design, so that the cubic's inflection can find it (App. 3 shows where it cannot).  On real
    data there is no truth; the trust flags are then ``measured``.

    Parameters
    ----------
    analysis : OnsetAnalysis
        :func:`onset_analysis` of ``trials``.
    trials : OnsetTrials
        As :func:`onset_trials` returns.
    quick : bool, default False
        The trials were cut to their first 10 s (written into the rows).

    Returns
    -------
    list of Claim

    Examples
    --------
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s each
    >>> analysis = onset_analysis(trials)
    >>> [(c.kind, c.status) for c in onset_claims(analysis, trials, quick=True)][:2]
    [('consistency', 'holds'), ('consistency', 'holds')]
    """
    if not isinstance(analysis, OnsetAnalysis) or not isinstance(trials, OnsetTrials):
        raise TypeError("analysis and trials must be OnsetAnalysis and OnsetTrials")
    onset = analysis.onset
    synthetic = trials.source == "synthetic"
    kind = "consistency" if synthetic else "measured"
    where = f"{trials.source} session of {len(trials.trials)} trials" + (
        ", quick: first 10 s of each trial" if _flag(quick, "quick") else ""
    )
    rows = []
    if synthetic:
        error = (
            abs(onset.onset - trials.true_onset) if np.isfinite(onset.onset) else float(len(trials.trials))
        )
        rows.append(
            _claim(
                "Fig. 6",
                f"|estimated - true onset| (trials), flex point of the cubic, {where}",
                "onset of fatigue = flex point of the cubic fitted to the AIE of 30 trials",
                error,
                f"<= {ONSET_TOLERANCE_TRIALS:g}",
                kind,
                "holds by: the generator draws the onset mid-session (repro.synthetic.session), where the "
                "cubic's inflection finds it; App. 3 shows where it does not",
                f"model: the onset is found within {ONSET_TOLERANCE_TRIALS:g} trials in App. 3's reliable range",
            )
        )
    flags = (
        (
            "the onset can be trusted (1 = inside the trials, rising, trend above the spread)",
            onset.trusted,
            "== 1",
        ),
        ("the cubic rises through its flex point (1 = yes)", onset.rising, "== 1"),
        (
            "the six trial weights do not collapse in one step (1 = they do)",
            analysis.weights is not None and analysis.weights.collapsed,
            "== 0",
        ),
    )
    because = (
        "holds by: the synthetic session's onset lies in App. 3's reliable range"
        if synthetic
        else "could fail: the AIE of a real session need not follow a rising cubic"
    )
    paper = "onset of fatigue = flex point of the cubic fitted to the AIE of 30 trials (Sec. 5.3)"
    source = "paper: 'We define an Onset of Fatigue (OF) index as the flex point of the cubic function'"
    for text, value, tolerance in flags:
        rows.append(
            _claim("Fig. 6", f"{text}, {where}", paper, float(bool(value)), tolerance, kind, because, source)
        )
    return rows


#: Paper 1's weights of the six selected trials (Sec. 5.3).
PAPER_WEIGHTS = (0.9, 0.8, 0.7, 0.4, 0.3, 0.2)


@validate_params(_PAIR)
def selection_claims(analysis: OnsetAnalysis, trials: OnsetTrials) -> list:
    """Sec. 5.3: the six selected trials and their weights.

    Three trials before and three after the onset (``consistency``: our selection rule) and the
    computed fatigue factors against the paper's "calculated and normalized" weights 0.9 ... 0.2
    (``measured``: our factors come from the cubic of our AIE).  Empty when the onset is unusable.

    Parameters
    ----------
    analysis : OnsetAnalysis
        :func:`onset_analysis` of ``trials``.
    trials : OnsetTrials
        As :func:`onset_trials` returns.

    Returns
    -------
    list of Claim

    Examples
    --------
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s each
    >>> analysis = onset_analysis(trials)
    >>> [(c.kind, c.status) for c in selection_claims(analysis, trials)]
    [('consistency', 'holds'), ('measured', 'fails')]
    """
    if not isinstance(analysis, OnsetAnalysis) or not isinstance(trials, OnsetTrials):
        raise TypeError("analysis and trials must be OnsetAnalysis and OnsetTrials")
    sel = analysis.weights
    if sel is None:
        return []
    before = int(np.sum(np.asarray(sel.trials, float) < sel.onset))
    where = f"{trials.source} session of {len(trials.trials)} trials"
    gap = float(np.max(np.abs(np.asarray(sel.weights, float) - np.asarray(PAPER_WEIGHTS))))
    return [
        _claim(
            "Sec. 5.3",
            f"selected trials before the onset (of six), {where}",
            "three of them are from demonstrations before the OF, while the others are from trials after",
            float(before),
            "== 3",
            "consistency",
            "holds by: our selection rule (repro.fatigue.trial_weights) takes three on each side",
            "paper: 'three of them are from demonstrations before the OF'",
        ),
        _claim(
            "Sec. 5.3",
            f"largest |our fatigue factor - the paper's weight| over the six trials, {where}",
            "weights calculated and normalized to be 0.9, 0.8, 0.7, 0.4, 0.3 and 0.2",
            gap,
            "<= 0.05",
            "measured",
            "could fail: our factors come from the cubic fitted to our AIE, not from the paper's numbers",
            "paper: 'are calculated and normalized to be 0.9, 0.8, 0.7, 0.4, 0.3, and 0.2' (to one decimal)",
        ),
    ]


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
