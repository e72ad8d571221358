"""Paper 1, Fig. 6: the per-trial sEMG, the windowed AIE, its cubic and the onset of fatigue, the
six selected trials, the sidecar, summary and report, and their claims rows (App. 3, where the onset
can be trusted, is :mod:`~repro.experiments.fatigue_learning.onset_limits`)."""

from __future__ import annotations

import functools
import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro._checks import as_int, as_positive_float
from repro._constraints import PATH, SEED, Boolean, Instance, Options, validate_params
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


#: Onset error (trials) within which the estimate is read as the truth (Fig. 6, App. 3).
ONSET_TOLERANCE_TRIALS = 1.5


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
