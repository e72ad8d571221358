"""Paper 1's experiment as the paper runs it: the sEMG chain to the onset of fatigue and the six
selected trials, then DTW, W-GMM/GMR and DMP on Baxter; the figure rows and the measured claims.
"""

from __future__ import annotations

# --- sEMG features and the onset of fatigue (Figs. 1, 2, 6) -------------------------------------
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from repro import paths
from repro._checks import as_float_array, as_int, as_positive_float, check_sampling_rate, signal_and_rate
from repro.align import align_demonstrations, dtw, warp_to_reference
from repro.emg.features import aie_aif, band_limits, energy_separation, hilbert_am_fm, subbands
from repro.experiments.claims import panels_with_claims  # noqa: F401  (re-exported for the notebooks)
from repro.experiments.selection import (  # noqa: F401  (re-exported for the notebooks)
    BAND_INDEX,
    SCHEMES,
    _choice,
    _flag,
    _session,
    band_index,
    select_trials,
)
from repro.fatigue.onset import (
    OnsetResult,
    OnsetWarning,
    TrialWeights,
    fatigue_onset,
    feature_by_trial,
    trial_weights,
)
from repro.io import read_myo_session
from repro.learning import (
    LearnedTrajectory,
    WeightingComparison,
    aligned_errors,
    aligned_rmse,
    compare_weighting,
    learn_trajectory,
)
from repro.mixture import literal_responsibilities
from repro.sim.baxter import Baxter
from repro.sim.scene import CIRCLES, TaskScene, poke_errors
from repro.synthetic.demonstrations import (
    Demonstrations,
    make_demonstrations,
    path_deviation,
    reference_path,
    tremor_band_power,
)
from repro.synthetic.semg import BICEPS_CHANNEL, MYO_RATE_HZ, SemgParams, semg_session, semg_trial
from repro.synthetic.session import TeachingSession, latent_fatigue, make_session

#: Paper 1's AIE per band (< 10, 10-50, > 50 Hz) of its subject's biceps (Fig. 1), counts.
PAPER_BAND_AIE: tuple[float, ...] = (39.55, 22.29, 16.81)
#: Paper 1's AIF per band (Fig. 2), Hz.
PAPER_BAND_AIF: tuple[float, ...] = (4.57, 31.36, 62.95)
#: The MYO gesture whose contractions Figs. 1 and 2 show (7: fist).
FIST = 7


@dataclass(frozen=True)
class ExampleSignal:
    """One column of Figs. 1 and 2: a channel of sEMG, where its 2 s segment starts, its contractions.

    Attributes
    ----------
    label : column title ("real MYO (fist)", "synthetic (trial 1)").
    x : (samples,) the channel, counts.
    fs : sampling rate, Hz.
    start_s : start of the shown segment within ``x``, s.
    contractions : tuple of (samples, channels) arrays, all channels, over which the band
        summaries (AIE/AIF per 2 s window) are averaged.
    channel : 0-based channel of ``x`` within ``contractions``.
    """

    label: str
    x: np.ndarray
    fs: float
    start_s: float
    contractions: tuple
    channel: int


def _session_folder(session_dir) -> Path:
    if session_dir is None or (isinstance(session_dir, str) and not session_dir):
        return paths.MYO_SESSION
    if not isinstance(session_dir, (str, Path)):
        raise TypeError(f"session_dir must be a folder path (str or Path), got {type(session_dir).__name__}")
    return Path(session_dir).expanduser()


def _real_example(session_dir, channel: int, quick: bool) -> ExampleSignal:
    folder = _session_folder(session_dir)
    session = read_myo_session(folder)
    if FIST not in session:
        raise ValueError(f"session_dir {folder} holds no {FIST}.txt (the fist gesture) for Figs. 1-2")
    rec = session[FIST]
    segments = rec.segments(FIST)
    if not segments:
        raise ValueError(f"{rec.path} holds no sample labelled {FIST} (fist)")
    if channel >= rec.emg.shape[1]:
        raise ValueError(f"channel={channel} but {rec.path} has {rec.emg.shape[1]} channels")
    segments = segments[:1] if quick else segments
    # 1 s into the first fist contraction: the label leads the muscle by about 0.3 s
    return ExampleSignal(
        label="real MYO (fist)",
        x=rec.emg[segments[0], channel].astype(float),
        fs=rec.fs,
        start_s=1.0,
        contractions=tuple(rec.emg[s].astype(float) for s in segments),
        channel=channel,
    )


def _synthetic_example(seed: int, segment_s: float, quick: bool) -> ExampleSignal:
    fs = MYO_RATE_HZ
    rec = semg_trial(make_session(seed), 1, fs)
    if quick:
        rec = rec[: int(round(8.0 * fs))]
    x = rec[:, BICEPS_CHANNEL].astype(float)
    # the segment_s around the middle activation burst of the trial
    start = max(0.0, len(x) / fs / 2 - segment_s / 2)
    return ExampleSignal(
        label="synthetic (trial 1)",
        x=x,
        fs=fs,
        start_s=start,
        contractions=(rec.astype(float),),
        channel=BICEPS_CHANNEL,
    )


def example_signals(
    data_source: str = "real",
    *,
    session_dir=None,
    seed: int = 0,
    channel: int = 1,
    segment_s: float = 2.0,
    quick: bool = False,
) -> list[ExampleSignal]:
    """The columns of Figs. 1 and 2 (paper 1, Sec. 2): real MYO and/or synthetic sEMG.

    Parameters
    ----------
    data_source : "real" -- the fist contractions (``7.txt``) of the MYO session in ``session_dir``,
        beside the synthetic model for comparison; "synthetic" -- the model only.
    session_dir : a myo-readings session folder (None or "" = the shipped one, ``repro.paths.MYO_SESSION``).
    seed : seed of the synthetic session (its trial 1, biceps channel).
    channel : 0-based channel of the real recording (1: the MYO's second channel).
    segment_s : length of the shown segment, s.
    quick : the first contraction only, and 8 s of the synthetic trial.
    """
    _choice(data_source, "data_source", ("real", "synthetic"))
    channel = as_int(channel, "channel", minimum=0)
    segment_s = as_positive_float(segment_s, "segment_s")
    quick = _flag(quick, "quick")
    synthetic = _synthetic_example(as_int(seed, "seed", minimum=0), segment_s, quick)
    if data_source == "synthetic":
        return [synthetic]
    return [_real_example(session_dir, channel, quick), synthetic]


def _segment_cut(n: int, fs: float, start_s, segment_s) -> slice:
    start_s = as_positive_float(start_s, "start_s", allow_zero=True)
    segment_s = as_positive_float(segment_s, "segment_s")
    if (start_s + segment_s) * fs > n + 0.5:
        raise ValueError(
            f"the segment {start_s:g}..{start_s + segment_s:g} s lies outside the signal ({n / fs:.3g} s)"
        )
    i0, length = int(round(start_s * fs)), int(round(segment_s * fs))
    if length < 5:
        raise ValueError(f"segment_s={segment_s:g} s is only {length} samples at fs={fs:g} Hz; need >= 5")
    if i0 + length > n:
        raise ValueError(
            f"the segment {start_s:g}..{start_s + segment_s:g} s lies outside the signal ({n / fs:.3g} s)"
        )
    return slice(i0, i0 + length)


def band_segment(
    x, fs=None, *, start_s: float, segment_s: float = 2.0, label: str = "", method: str = "desa1"
) -> pd.DataFrame:
    """Subbands, their envelope and the segment's AIE in one window of one channel (paper 1, Fig. 1).

    The whole signal is filtered first (mean removed) and the window cut afterwards, so the window
    holds no filter transient.  The AIE here is the mean envelope of *this segment* only, not the
    whole-contraction average of :func:`band_summary`.

    Parameters
    ----------
    x : (samples,) one channel, counts.
    fs : sampling rate, Hz.
    start_s, segment_s : start and length of the window, s.
    label : the ``source`` column's value.
    method : "desa1" or "desa2" (:func:`repro.emg.energy_separation`).

    Returns
    -------
    DataFrame ``source``, ``band`` (-1 = the raw signal, 0, 1, 2), ``t_s``, ``x_counts``,
    ``envelope_counts`` (NaN where masked, and for the raw signal), ``aie_counts`` (NaN for the raw).
    """
    x, fs = signal_and_rate(x, fs)
    x = as_float_array(x, "x", ndim=1, min_samples=5)
    centred = x - x.mean()
    bands = subbands(centred, fs)
    cut = _segment_cut(len(x), fs, start_s, segment_s)
    t = np.arange(cut.stop - cut.start) / fs
    rows = [_band_rows(label, -1, t, centred[cut], np.full(t.size, np.nan), np.nan)]
    for b, xb in enumerate(bands):
        env = energy_separation(xb, fs, method).amplitude[cut]
        rows.append(_band_rows(label, b, t, xb[cut], env, np.nanmean(env)))
    return pd.concat(rows, ignore_index=True)


def _band_rows(label, band, t, x, env, aie) -> pd.DataFrame:
    return pd.DataFrame(
        {"source": label, "band": band, "t_s": t, "x_counts": x, "envelope_counts": env, "aie_counts": aie}
    )


def frequency_segment(x, fs=None, *, start_s: float, segment_s: float = 2.0, label: str = "") -> pd.DataFrame:
    """Instantaneous (DESA-1, Hilbert) and dominant frequency of each subband in one window (Fig. 2).

    Parameters as in :func:`band_segment`.  The AIF here is the mean DESA-1 frequency of this
    segment's valid samples.

    Returns
    -------
    DataFrame ``source``, ``band`` (0, 1, 2), ``t_s``, ``f_desa1_hz`` (NaN where masked),
    ``f_hilbert_hz``, ``aif_hz``, ``invalid_fraction`` (of the segment's DESA-1 samples).
    """
    x, fs = signal_and_rate(x, fs)
    x = as_float_array(x, "x", ndim=1, min_samples=5)
    bands = subbands(x - x.mean(), fs)
    cut = _segment_cut(len(x), fs, start_s, segment_s)
    t = np.arange(cut.stop - cut.start) / fs
    rows = []
    for b, xb in enumerate(bands):
        desa = energy_separation(xb, fs, "desa1")
        f = desa.frequency[cut]
        rows.append(
            pd.DataFrame(
                {
                    "source": label,
                    "band": b,
                    "t_s": t,
                    "f_desa1_hz": f,
                    "f_hilbert_hz": hilbert_am_fm(xb, fs).frequency[cut],
                    "aif_hz": np.nanmean(f),
                    "invalid_fraction": 1 - desa.valid[cut].mean(),
                }
            )
        )
    return pd.concat(rows, ignore_index=True)


def example_bands(signals, *, segment_s: float = 2.0, method: str = "desa1") -> pd.DataFrame:
    """:func:`band_segment` of every :class:`ExampleSignal` (paper 1, Fig. 1's sidecar), in order.

    Parameters
    ----------
    signals : :func:`example_signals`.
    segment_s : length of each shown segment, s.
    method : "desa1" or "desa2".
    """
    return pd.concat(
        [
            band_segment(s.x, s.fs, start_s=s.start_s, segment_s=segment_s, label=s.label, method=method)
            for s in signals
        ],
        ignore_index=True,
    )


def example_frequencies(signals, *, segment_s: float = 2.0) -> pd.DataFrame:
    """:func:`frequency_segment` of every :class:`ExampleSignal` (paper 1, Fig. 2's sidecar), in order.

    Parameters
    ----------
    signals : :func:`example_signals`.
    segment_s : length of each shown segment, s.
    """
    return pd.concat(
        [
            frequency_segment(s.x, s.fs, start_s=s.start_s, segment_s=segment_s, label=s.label)
            for s in signals
        ],
        ignore_index=True,
    )


def band_summary(contractions, fs=None, *, channel: int | None = None, method: str = "desa1") -> pd.DataFrame:
    """AIE, AIF and masked share per band, averaged over the 2 s windows of whole contractions.

    Paper 1, Sec. 2 (the values of its Figs. 1-2 text).  These are whole-contraction means, not the
    values of one 2 s segment (:func:`band_segment`).

    Parameters
    ----------
    contractions : sequence of (samples, channels) arrays (or recordings), at least 2 s each.
    fs : sampling rate, Hz (taken from recordings when omitted).
    channel : one 0-based channel, or None for the mean over all channels.
    method : "desa1", "desa2" or "hilbert".

    Returns
    -------
    DataFrame indexed by ``band`` with ``aie``, ``aif`` (Hz) and ``invalid_fraction``.
    """
    if isinstance(contractions, (str, bytes, np.ndarray)) or not hasattr(contractions, "__len__"):
        raise TypeError(f"contractions must be a sequence of recordings, got {type(contractions).__name__}")
    if len(contractions) == 0:
        raise ValueError("contractions must hold at least one recording")
    table = pd.concat([aie_aif(c, fs, window_s=2.0, method=method) for c in contractions], ignore_index=True)
    if channel is not None:
        channel = as_int(channel, "channel", minimum=0)
        if channel > table.channel.max():
            raise ValueError(
                f"channel={channel} but the contractions have {table.channel.max() + 1} channels"
            )
        table = table[table.channel == channel]
    return table.groupby("band")[["aie", "aif", "invalid_fraction"]].mean()


def aie_comparison(signal: ExampleSignal) -> pd.DataFrame:
    """Fig. 1's table: whole-contraction AIE/AIF per band beside the paper's (DESA-1; Hilbert AIF).

    Paper 1, Sec. 2.  ``signal`` is an :class:`ExampleSignal`; its ``contractions`` are averaged
    (every 2 s window of every contraction) on its ``channel`` and over all channels.
    Columns: ``band (Hz)``, ``paper AIE``, ``ours AIE ch2`` (the signal's channel), ``ours AIE all ch``,
    ``paper AIF (Hz)``, ``ours AIF ch2 (Hz)``, ``ours AIF Hilbert ch2 (Hz)``, ``invalid share ch2``.
    """
    ch = band_summary(signal.contractions, signal.fs, channel=signal.channel)
    allch = band_summary(signal.contractions, signal.fs)
    hil = band_summary(signal.contractions, signal.fs, channel=signal.channel, method="hilbert")
    return pd.DataFrame(
        {
            "band (Hz)": [f"{lo:g}-{hi:g}" for lo, hi in band_limits(signal.fs)],
            "paper AIE": PAPER_BAND_AIE,
            "ours AIE ch2": ch.aie.round(2).to_numpy(),
            "ours AIE all ch": allch.aie.round(2).to_numpy(),
            "paper AIF (Hz)": PAPER_BAND_AIF,
            "ours AIF ch2 (Hz)": ch.aif.round(2).to_numpy(),
            "ours AIF Hilbert ch2 (Hz)": hil.aif.round(2).to_numpy(),
            "invalid share ch2": ch.invalid_fraction.round(3).to_numpy(),
        }
    )


def aif_comparison(signal: ExampleSignal) -> pd.DataFrame:
    """Fig. 2's table: whole-contraction AIF per band (DESA-1, Hilbert) beside the paper's, Hz.

    Paper 1, Sec. 2.  ``signal`` is an :class:`ExampleSignal` (its ``contractions`` on its ``channel``).
    Columns: ``band (Hz)``, ``paper AIF (Hz)``, ``ours DESA-1 (Hz)``, ``ours Hilbert (Hz)``,
    ``DESA-1 masked share``.
    """
    desa = band_summary(signal.contractions, signal.fs, channel=signal.channel)
    hil = band_summary(signal.contractions, signal.fs, channel=signal.channel, method="hilbert")
    return pd.DataFrame(
        {
            "band (Hz)": [f"{lo:g}-{hi:g}" for lo, hi in band_limits(signal.fs)],
            "paper AIF (Hz)": PAPER_BAND_AIF,
            "ours DESA-1 (Hz)": desa.aif.round(2).to_numpy(),
            "ours Hilbert (Hz)": hil.aif.round(2).to_numpy(),
            "DESA-1 masked share": desa.invalid_fraction.round(3).to_numpy(),
        }
    )


def segment_aie(bands: pd.DataFrame) -> pd.DataFrame:
    """The segment's AIE (counts) per source and band (what Fig. 1's legends show).

    Parameters
    ----------
    bands : :func:`example_bands`.

    Returns
    -------
    DataFrame indexed by ``source``, one column per band (0, 1, 2).
    """
    sel = bands[bands.band >= 0]
    return sel.groupby(["source", "band"], sort=False).aie_counts.first().unstack("band")


@dataclass(frozen=True)
class OnsetTrials:
    """The trials of Fig. 6: one sEMG recording per trial and, for synthetic data, the truth.

    Attributes
    ----------
    recordings : tuple of (samples, channels) arrays, one per trial, chronological.
    fs : sampling rate, Hz.
    trials : (n_trials,) 1-based trial numbers.
    source : "real" or "synthetic".
    truth : per-trial truth (:func:`repro.synthetic.semg.spectral_truth`), None for real data.
    true_onset : the true onset of fatigue, trials (NaN for real data).
    """

    recordings: tuple
    fs: float
    trials: np.ndarray
    source: str
    truth: pd.DataFrame | None
    true_onset: float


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
    data_source : "synthetic" -- a 30-trial session of :func:`repro.synthetic.semg.semg_session`
        (known onset); "real" -- every ``<n>.txt`` of the MYO folder ``session_dir`` as one trial,
        in numeric order (None or "" = the shipped session, a gesture recording without fatigue).
    session_dir : the folder for ``"real"``.
    seed : seed of the synthetic session.
    severity : scale of the synthetic fatigue effects (spectral compression, rms rise, low-band
        share; 1 = the model's defaults, 0 = no fatigue in the sEMG).
    quick : the first 10 s of each trial.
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
    feature : :func:`repro.fatigue.feature_by_trial` (``trial``, ``t_start``, ``value``, ``invalid_fraction``).
    onset : the :class:`repro.fatigue.OnsetResult` (with its trust flags).
    weights : our fatigue factors of the six selected trials, None when the onset is unusable.
    paper : the same trials with the paper's preset weights, None when the onset is unusable.
    channel, band, window_s : the feature's channel (0-based), band index and window (s).
    """

    feature: pd.DataFrame
    onset: OnsetResult
    weights: TrialWeights | None
    paper: TrialWeights | None
    channel: int
    band: int
    window_s: float


def onset_analysis(
    trials: OnsetTrials, *, channel: int = 1, band="low", window_s: float = 2.0, method: str = "desa1"
) -> OnsetAnalysis:
    """Windowed AIE of one channel and band per trial, its cubic, the onset and the six weighted trials.

    Paper 1, Sec. 5.3 (Fig. 6).  Trust warnings of the onset and weights are issued once, by
    :func:`repro.fatigue.fatigue_onset` (the result carries the flags).

    Parameters
    ----------
    trials : :func:`onset_trials`.
    channel : 0-based channel (1: the MYO's second channel, the biceps in paper 1).
    band : "low" (< 10 Hz, the paper's), "mid", "high", or its index.
    window_s : feature window, s (paper: 2).
    method : estimator of :func:`repro.emg.aie_aif`.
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


def onset_sidecar(analysis: OnsetAnalysis, trials: OnsetTrials) -> dict[str, pd.DataFrame]:
    """Fig. 6's sidecar panels: ``windows``, ``fit`` (per trial) and ``selected`` (when usable).

    Parameters
    ----------
    analysis : :func:`onset_analysis` of ``trials``.
    trials : :func:`onset_trials`.

    Units in the column names; the truth columns are NaN for real data.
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


def onset_summary(analysis: OnsetAnalysis, trials: OnsetTrials) -> dict[str, object]:
    """The headline numbers of Fig. 6: estimated and true onset, error, trust flags, fit quality.

    ``analysis`` is :func:`onset_analysis` of ``trials`` (:func:`onset_trials`).

    Keys: ``onset_trial``, ``true_onset_trial`` (NaN for real data), ``error_trials`` (NaN for real
    data), ``trusted``, ``r_squared``, ``p_value``, ``reasons`` (joined by "; "),
    ``weights_collapsed``, ``masked_share`` (mean masked share of the feature's windows).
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


def onset_report(analysis: OnsetAnalysis, trials: OnsetTrials) -> str:
    """Fig. 6's printed summary: the onset (against the truth when known), the cubic, the trust flags.

    Parameters as in :func:`onset_summary`; returns the lines joined by newlines.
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


def feature_noise_ratio(analysis: OnsetAnalysis, trials: OnsetTrials) -> float:
    """Spread of the windowed feature in units of its fatigue rise, measured on a synthetic session.

    The windows' values are regressed on the trial's latent fatigue F (value = a + b F + e); the
    ratio is sd(e) / b: the ``noise`` axis of :func:`onset_error_grid` on which this session sits.

    Parameters
    ----------
    analysis : :func:`onset_analysis` of ``trials``.
    trials : synthetic :func:`onset_trials` (with a truth).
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
    F_i = 1 / (1 + exp(-(i - onset) / width)) (:func:`repro.synthetic.session.latent_fatigue`) and
    ``windows_per_trial`` window values F_i + noise z, z ~ N(0, 1): ``noise`` is the spread of one
    window in units of the whole fatigue rise of the feature.  Each run fits the cubic
    (:func:`repro.fatigue.fatigue_onset`) and records its inflection and trust flags.

    Parameters
    ----------
    onsets : true onsets, trials (within 1..n_trials).
    widths : logistic widths, trials (> 0).
    noises : window spread / fatigue rise (>= 0).
    n_seeds : runs per cell.
    n_trials, windows_per_trial : session size.
    seed : base seed; run r of cell (a, b, c) draws from ``SeedSequence(seed, spawn_key=(a, b, c, r))``.

    Returns
    -------
    DataFrame, one row per run: ``true_onset_trial``, ``width_trials``, ``noise``, ``run``,
    ``onset_trial`` (NaN when no inflection exists), ``error_trials`` (estimate - truth), ``ok``,
    ``trusted``.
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


def onset_error_summary(runs: pd.DataFrame) -> pd.DataFrame:
    """Per grid cell of :func:`onset_error_grid`: median |error|, share trusted, share usable.

    Returns
    -------
    DataFrame ``true_onset_trial``, ``width_trials``, ``noise``, ``median_abs_error_trials`` (over
    the runs with an inflection; NaN if none has one), ``median_abs_error_trusted_trials`` (over the
    trusted runs only; NaN if none is trusted), ``share_trusted``, ``share_ok``, ``runs``.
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


def onset_grid_axes(quick: bool = False) -> dict[str, object]:
    """The grid of App. 3 (onset limits): true onsets, widths, noise levels and runs per cell.

    Full: onsets every 2 trials over the whole 30-trial session, widths 1-6 trials, noise 0.1-1
    (window spread / fatigue rise), 20 runs a cell; quick: a 3 x 1 x 1 grid of 3 runs.
    """
    if _flag(quick, "quick"):
        return dict(onsets=[5.0, 15.0, 25.0], widths=[2.0], noises=[0.5], n_seeds=3)
    return dict(
        onsets=np.arange(2.0, 30.0, 2.0).tolist(),
        widths=[1.0, 2.0, 4.0, 6.0],
        noises=[0.1, 0.5, 1.0],
        n_seeds=20,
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

    Reliable: median |error| <= ``max_error_trials`` and at least ``min_share_trusted`` of the runs
    trusted, in :func:`onset_error_summary` ``summary``.  Returns the sorted onsets that pass.
    """
    width = as_positive_float(width, "width")
    noise = as_positive_float(noise, "noise", allow_zero=True)
    cells = summary[np.isclose(summary.width_trials, width) & np.isclose(summary.noise, noise)]
    if cells.empty:
        raise ValueError(f"summary has no cell with width={width!r} and noise={noise!r}")
    good = (cells.median_abs_error_trials <= max_error_trials) & (cells.share_trusted >= min_share_trusted)
    return np.sort(cells.true_onset_trial[good].to_numpy())


# --- robot learning: trial selection, the pipeline, the claims (Figs. 7-10, App. 1) -------------
#: Pen penetration (m) into the obstacle tolerated away from the rest place (contact noise).
CONTACT_TOLERANCE_M = 0.001
#: Radius (m) around the rest place (centre of O's top) inside which the pen touching O is the task.
REST_ZONE_M = 0.02


@dataclass(frozen=True)
class SessionLearning:
    """One synthetic session learned with its selected trials' weights and with equal weights.

    Attributes
    ----------
    session, demonstrations : the teaching session and its :class:`Demonstrations`.
    selection : :class:`repro.fatigue.onset.TrialWeights` of :func:`select_trials`.
    trials : (6,) selected trial numbers (1-based).
    weighted, equal : :class:`repro.learning.LearnedTrajectory` with the scheme's and equal weights
        (same reference demonstration).
    clean_on_learned : (n, 7) the clean reference joints (rad) DTW-warped onto the learned clock.
    """

    session: object
    demonstrations: Demonstrations
    selection: TrialWeights
    trials: np.ndarray
    weighted: LearnedTrajectory
    equal: LearnedTrajectory
    clean_on_learned: np.ndarray


def learn_session(
    seed: int = 0,
    *,
    fs: float = 50.0,
    scheme: str = "paper",
    n_components: int = 16,
    channel: int = BICEPS_CHANNEL,
    band: str = "low",
    window_s: float = 2.0,
    session: TeachingSession | None = None,
    cache: bool = True,
) -> SessionLearning:
    """Paper 1's pipeline on synthetic session ``seed`` (Figs. 8, 9): select, DTW, W-GMM/GMR, DMP.

    ``fs`` is the joint-recording rate (Hz), ``n_components`` the GMM's K (Eq. 6); ``scheme``,
    ``channel``, ``band``, ``window_s`` as for :func:`select_trials`; ``session`` replaces
    ``make_session(seed)`` (e.g. a session of another fatigue severity).  With ``cache`` (the
    default) the result is computed once per arguments and library source and kept under
    ``build/cache/`` (:func:`repro.runner.cached`), so Figs. 8 and 9 share one run.
    """
    kwargs = dict(
        fs=fs, scheme=scheme, n_components=n_components, channel=channel, band=band, window_s=window_s
    )
    if not _flag(cache, "cache"):
        return _learn_session(seed, session=session, **kwargs)
    from repro.runner import cached  # noqa: PLC0415 (joblib only when a session is learned)

    return cached(_learn_session, seed, session=session, **kwargs)


def _learn_session(seed, *, fs, scheme, n_components, channel, band, window_s, session) -> SessionLearning:
    session = _session(seed, session)
    fs = check_sampling_rate(fs)
    demos = make_demonstrations(session, fs=fs)
    selection = select_trials(session, scheme=scheme, channel=channel, band=band, window_s=window_s)
    trials = selection.trials.astype(int)
    chosen = [demos.joints[t - 1] for t in trials]
    weighted = learn_trajectory(chosen, selection.weights, fs, n_components=n_components)
    equal = learn_trajectory(
        chosen, np.ones(len(trials)), fs, reference=weighted.alignment.reference, n_components=n_components
    )
    path = dtw(weighted.joints, demos.reference_joints).path
    clean = warp_to_reference(demos.reference_joints, path, len(weighted.t))
    return SessionLearning(session, demos, selection, trials, weighted, equal, clean)


@dataclass(frozen=True)
class DTWExample:
    """Three selected demonstrations before and after DTW (Fig. 7): ``trials`` (3,), ``raw`` (their
    (n_i, 7) joints, rad), ``alignment`` (onto the first), ``data`` (the figure's rows) and ``table``
    (trial, fatigue, samples, DTW distance in rad, whether a band constrained the path)."""

    trials: np.ndarray
    raw: list
    alignment: object
    data: pd.DataFrame
    table: pd.DataFrame
    phase_s: tuple = ()  # the generator's truth: each shown trial's reference time per sample, s


def dtw_example(
    seed: int = 0,
    *,
    fs: float = 50.0,
    joint: str = "S0",
    channel: int = BICEPS_CHANNEL,
    band: str = "low",
    window_s: float = 2.0,
) -> DTWExample:
    """Three of the six selected trials of session ``seed`` (at random from the seed, at least one on
    each side of the onset), exact multivariate DTW onto the first (paper 1 Sec. 5.3, Fig. 7).

    ``fs`` joint-recording rate, Hz; ``joint`` the paper's joint name drawn; the onset knobs as for
    :func:`select_trials`.
    """
    session = make_session(as_int(seed, "seed", minimum=0))
    demos = make_demonstrations(session, fs=check_sampling_rate(fs))
    selection = select_trials(session, channel=channel, band=band, window_s=window_s)
    if joint not in demos.paper_joint_names:
        raise ValueError(f"joint must be one of {list(demos.paper_joint_names)}, got {joint!r}")
    rng = np.random.default_rng(seed)
    chosen = selection.trials.astype(int)
    first = [rng.choice(chosen[:3]), rng.choice(chosen[3:])]
    shown = np.sort([*first, rng.choice([t for t in chosen if t not in first])])
    raw = [demos.joints[t - 1] for t in shown]
    alignment = align_demonstrations(raw, reference=0)
    j = demos.paper_joint_names.index(joint)
    rows = []
    for k, trial in enumerate(shown):
        t_raw = demos.times[trial - 1]
        rows.append(
            pd.DataFrame({"panel": "a_raw", "trial": trial, "t_s": t_raw, f"{joint}_rad": raw[k][:, j]})
        )
        t_ref = np.arange(alignment.aligned.shape[1]) / fs
        rows.append(
            pd.DataFrame(
                {"panel": "b_dtw", "trial": trial, "t_s": t_ref, f"{joint}_rad": alignment.aligned[k, :, j]}
            )
        )
    table = pd.DataFrame(
        {
            "trial": shown,
            "fatigue": session.fatigue[shown - 1],
            "samples": [len(r) for r in raw],
            "dtw_distance_rad": alignment.distances,
            "touches_band": [r.touches_band for r in alignment.results],
        }
    )
    phase = tuple(np.asarray(demos.phase_s[t - 1], dtype=float) for t in shown)
    return DTWExample(shown, raw, alignment, pd.concat(rows, ignore_index=True), table, phase)


def timing_errors(example: DTWExample) -> pd.DataFrame:
    """How far the shown trials are from the reference trial (the first) in the generator's true
    time (its reference clock ``phase_s``, s), per trial: on the raw clock (same sample index, over
    the shorter trial), after linear time normalisation (both stretched to the reference's length)
    and along the DTW path (mean |tau_ref(i) - tau_k(j)| over the path's pairs)."""
    if not isinstance(example, DTWExample) or len(example.phase_s) != len(example.trials):
        raise TypeError("example must be a DTWExample of dtw_example (with its phase_s truth)")
    ref = example.phase_s[0]
    rows = []
    for k in range(1, len(example.trials)):
        tau = example.phase_s[k]
        n = min(len(ref), len(tau))
        linear = np.interp(np.linspace(0, 1, len(ref)), np.linspace(0, 1, len(tau)), tau)
        path = example.alignment.results[k].path
        rows.append(
            dict(
                trial=int(example.trials[k]),
                raw_s=float(np.mean(np.abs(ref[:n] - tau[:n]))),
                linear_s=float(np.mean(np.abs(ref - linear))),
                dtw_s=float(np.mean(np.abs(ref[path[:, 0]] - tau[path[:, 1]]))),
            )
        )
    return pd.DataFrame(rows, columns=["trial", "raw_s", "linear_s", "dtw_s"])


#: Fig. 7's goal, stated before the numbers: DTW removes at least half of the timing error.
DTW_GOAL = 0.5


def dtw_claims(example: DTWExample) -> list:
    """Fig. 7: DTW aligns trials of different durations, measured against the generator's true
    warp (:func:`timing_errors`): the worst DTW / raw-clock error ratio (``measured``) and DTW
    against linear time normalisation (``finding``)."""
    errors = timing_errors(example)
    trials = ", ".join(str(int(t)) for t in example.trials)
    return [
        _claim(
            "Fig. 7",
            f"worst timing error after DTW / on the raw clock, trials {trials} onto the first",
            "DTW is applied to align the data along the timeline (Sec. 5.3)",
            float((errors.dtw_s / errors.raw_s).max()),
            f"<= {DTW_GOAL:g}",
            "measured",
            "could fail: a joint-space DTW can match samples that are close in angle but not in time",
            f"goal: DTW removes at least half of the timing error (ratio <= {DTW_GOAL:g})",
        ),
        _claim(
            "Fig. 7",
            f"worst timing error after DTW / after linear time normalisation, trials {trials}",
            "",
            float((errors.dtw_s / errors.linear_s).max()),
            "< 1",
            "finding",
            "could fail: the trials' warps are smooth, so stretching them linearly may already align them",
            "goal: DTW aligns better than stretching the trials to one length (ratio < 1)",
        ),
    ]


def _joint_index(learning: SessionLearning, joint: str) -> int:
    names = learning.demonstrations.paper_joint_names
    if joint not in names:
        raise ValueError(f"joint must be one of {list(names)}, got {joint!r}")
    return names.index(joint)


def wgmm_figure_data(learning: SessionLearning, joint: str = "S0") -> pd.DataFrame:
    """Fig. 8's rows for one joint: (a) aligned training data (``x_t_s_or_phase`` = time, s;
    ``y_rad_or_f`` = angle, rad), (b) the {s, f} samples (phase, forcing term f, dimensionless) and
    the components (prior, mean, variances of phase and f, covariance), (c) the regenerated joint
    with the scheme's and with equal weights, and the clean reference on the learned clock (rad)."""
    j = _joint_index(learning, joint)
    w, t, model = learning.weighted, learning.weighted.t, learning.weighted.models[j]
    weights = learning.selection.weights
    frames = []
    for i, trial in enumerate(learning.trials):
        for panel, x, y in (
            ("a_training", t, w.aligned[i, :, j]),
            ("b_samples", w.s, w.forcing_targets[i, :, j]),
        ):
            frames.append(
                pd.DataFrame({"panel": panel, "trial": trial, "weight": weights[i], "x": x, "y": y})
            )
    frames.append(
        pd.DataFrame(
            {
                "panel": "b_components",
                "trial": 0,
                "weight": model.weights_,
                "x": model.means_[:, 0],
                "y": model.means_[:, 1],
                "var_s": model.covariances_[:, 0, 0],
                "var_f": model.covariances_[:, 1, 1],
                "cov_sf": model.covariances_[:, 0, 1],
            }
        )
    )
    for name, traj in (
        ("c_weighted", w.joints[:, j]),
        ("c_equal", learning.equal.joints[:, j]),
        ("c_clean_reference_dtw", learning.clean_on_learned[:, j]),
    ):
        frames.append(pd.DataFrame({"panel": name, "trial": 0, "weight": np.nan, "x": t, "y": traj}))
    data = pd.concat(frames, ignore_index=True)
    return data.rename(
        columns={
            "x": "x_t_s_or_phase",
            "y": "y_rad_or_f",
            "var_s": "var_phase",
            "var_f": "var_f",
            "cov_sf": "cov_phase_f",
        }
    )


def joint_errors(learning: SessionLearning) -> pd.DataFrame:
    """RMSE of each learned joint to the clean reference after one seven-joint DTW onto the
    reference's clock (rad), scheme's weights vs equal; the last row ``all (Euclidean)`` is the
    norm over the joints (the claim's number); ``ratio`` = weighted / equal (Figs. 8, 9)."""
    ref = learning.demonstrations.reference_joints
    err_w = aligned_errors(learning.weighted.joints, ref)
    err_e = aligned_errors(learning.equal.joints, ref)
    table = pd.DataFrame(
        {
            "joint": [*learning.demonstrations.paper_joint_names, "all (Euclidean)"],
            "weighted_rad": [*err_w, aligned_rmse(learning.weighted.joints, ref)],
            "equal_rad": [*err_e, aligned_rmse(learning.equal.joints, ref)],
        }
    )
    return table.assign(ratio=table.weighted_rad / table.equal_rad)


def literal_eq9_change(learning: SessionLearning, joint: str = "S0") -> float:
    """Largest change of any responsibility when Eq. (9) is read literally (MF_j multiplying its
    numerator and denominator) on one joint's {s, f} training samples: ~1e-16, the weights cancel."""
    j = _joint_index(learning, joint)
    w = learning.weighted
    X = np.column_stack([np.tile(w.s, len(learning.trials)), w.forcing_targets[:, :, j].reshape(-1)])
    model = w.models[j]
    sample_weight = np.repeat(learning.selection.weights, len(w.s))
    literal = literal_responsibilities(model, X, sample_weight)
    return float(np.max(np.abs(literal - model.predict_proba(X))))


def joints_figure_data(learning: SessionLearning) -> pd.DataFrame:
    """Fig. 9's rows: per joint and sample, time (s), the learned angle with the scheme's and with
    equal weights and the clean reference on the learned clock (rad)."""
    w = learning.weighted
    return pd.concat(
        [
            pd.DataFrame(
                {
                    "joint": name,
                    "t_s": w.t,
                    "weighted_rad": w.joints[:, j],
                    "equal_rad": learning.equal.joints[:, j],
                    "clean_reference_rad": learning.clean_on_learned[:, j],
                }
            )
            for j, name in enumerate(learning.demonstrations.paper_joint_names)
        ],
        ignore_index=True,
    )


@dataclass(frozen=True)
class SessionClaim:
    """The learning pipeline and its claim on one synthetic teaching session (:func:`session_claim`).

    Attributes
    ----------
    seed : session seed.    onset : onset of fatigue used to select the trials (trials).
    trials : (6,) selected trial numbers (1-based).    weights : (6,) their weights.
    demonstrations : the session's :class:`repro.synthetic.demonstrations.Demonstrations`.
    comparison : :class:`WeightingComparison` (weighted vs equal weights, joint and pen errors).
    tips : dict "weighted", "equal", "reference" -> (n, 3) pen-tip path (m) from Baxter's kinematics.
    pokes : DataFrame ``model``, ``circle``, ``distance_m`` (closest approach of the pen tip to
        the centre of A, B, C, from ``repro.sim.scene.poke_errors``), ...
    clearance : DataFrame ``model``, ``arm_min_m`` (smallest signed distance of any link to the
        obstacle), ``pen_min_m`` (of the pen, while the tip is more than :data:`REST_ZONE_M` from the
        rest place), ``rest_penetration_m`` (deepest pen penetration into O's top at the rest place,
        where the pen starts and ends by design: contact, not a collision) and ``hits_obstacle``
        (``arm_min_m < 0`` or ``pen_min_m < -CONTACT_TOLERANCE_M``).
    """

    seed: int
    onset: float
    trials: np.ndarray
    weights: np.ndarray
    demonstrations: Demonstrations
    comparison: WeightingComparison
    tips: dict
    pokes: pd.DataFrame
    clearance: pd.DataFrame

    def summary(self) -> dict:
        """One row of numbers: errors, ratios, worst poke, obstacle clearance of the weighted model."""
        e = self.comparison.errors.set_index("model")
        p = self.pokes.groupby("model").distance_m.max()
        cl = self.clearance.set_index("model")
        return dict(
            seed=self.seed,
            onset=self.onset,
            joint_rmse_weighted_rad=e.joint_rmse_rad["weighted"],
            joint_rmse_equal_rad=e.joint_rmse_rad["equal"],
            pen_rmse_weighted_m=e.pen_rmse_m["weighted"],
            pen_rmse_equal_m=e.pen_rmse_m["equal"],
            ratio_joint=self.comparison.ratio_joint,
            ratio_pen=self.comparison.ratio_pen,
            worst_poke_weighted_m=p.get("weighted", np.nan),
            worst_poke_equal_m=p.get("equal", np.nan),
            pen_clearance_weighted_m=cl.pen_min_m.get("weighted", np.nan),
            rest_penetration_weighted_m=cl.rest_penetration_m.get("weighted", np.nan),
            arm_clearance_weighted_m=cl.arm_min_m.get("weighted", np.nan),
            hits_obstacle_weighted=bool(cl.hits_obstacle.get("weighted", False)),
        )


_CLEARANCE_COLUMNS = ["model", "arm_min_m", "pen_min_m", "rest_penetration_m", "hits_obstacle"]


def _clearance(robot: Baxter, comparison: WeightingComparison, tips: dict, rest) -> pd.DataFrame:
    """Obstacle clearance of both learned trajectories (see :class:`SessionClaim`)."""
    rows = []
    for name in ("weighted", "equal"):
        cl = robot.obstacle_clearance(getattr(comparison, name).joints)
        at_rest = np.linalg.norm(tips[name] - rest, axis=1) < REST_ZONE_M
        pen_away = float(cl.pen_m[~at_rest].min()) if np.any(~at_rest) else np.inf
        rest_pen = float(max(0.0, -cl.pen_m[at_rest].min())) if np.any(at_rest) else 0.0
        rows.append(
            dict(
                model=name,
                arm_min_m=float(cl.arm_m.min()),
                pen_min_m=pen_away,
                rest_penetration_m=rest_pen,
                hits_obstacle=bool(cl.arm_m.min() < 0 or pen_away < -CONTACT_TOLERANCE_M),
            )
        )
    return pd.DataFrame(rows, columns=_CLEARANCE_COLUMNS)


def session_claim(
    seed: int = 0,
    *,
    fs: float = 50.0,
    scheme: str = "paper",
    demonstrations=None,
    check_obstacle: bool = True,
    onset_from: str = "semg",
    channel: int = BICEPS_CHANNEL,
    band: str = "low",
    window_s: float = 2.0,
    session: TeachingSession | None = None,
    selected_only: bool = False,
    **learn_kwargs,
) -> SessionClaim:
    """Run the pipeline on synthetic session ``seed`` and measure the paper's claim (Sec. 5.3).

    Trials are selected around the onset of fatigue by :func:`select_trials` (three before, three
    after, spread evenly); by default the onset is estimated from the session's synthetic sEMG as
    in paper 1 (AIE of band [0, 10) Hz on the biceps channel, 2 s windows, cubic inflection).

    Parameters
    ----------
    seed : session seed (``repro.synthetic.session.make_session``).
    fs : joint-recording rate of the demonstrations, Hz.
    scheme, onset_from, channel, band, window_s : as for :func:`select_trials`.
    demonstrations : an already generated ``Demonstrations`` of this session (skips generation).
    check_obstacle : also query the obstacle clearance along both learned trajectories.
    session : replaces ``make_session(seed)`` (e.g. a session of another fatigue severity).
    selected_only : generate only the six selected trials (each the same as in the full session),
        all the pipeline uses; ``demonstrations`` of the result then holds those six, in the order
        of ``trials``.  Ignored when ``demonstrations`` is given.
    learn_kwargs : passed to :func:`repro.learning.learn_trajectory` (e.g. ``n_components``).
    """
    session = _session(seed, session)
    selection = select_trials(
        session, onset_from=onset_from, scheme=scheme, channel=channel, band=band, window_s=window_s
    )
    trials = selection.trials.astype(int)
    demos, chosen = _claim_demonstrations(session, trials, fs, demonstrations, bool(selected_only))
    scene = demos.scene if check_obstacle else None
    with Baxter(pen_offset=demos.pen_offset, scene=scene) as robot:
        comparison = compare_weighting(
            chosen,
            selection.weights,
            demos.fs,
            demos.reference_joints,
            tip_path=robot.tip_path,
            **learn_kwargs,
        )
        tips = {
            "weighted": robot.replay(comparison.weighted.joints),
            "equal": robot.replay(comparison.equal.joints),
            "reference": demos.reference_tip,
        }
        pokes = pd.concat(
            [poke_errors(tips[m], demos.scene).assign(model=m) for m in tips], ignore_index=True
        )
        if check_obstacle:
            clearance = _clearance(robot, comparison, tips, demos.scene.rest_position)
        else:
            clearance = pd.DataFrame([], columns=_CLEARANCE_COLUMNS)
    return SessionClaim(
        seed=session.seed,
        onset=float(selection.onset),
        trials=trials,
        weights=np.asarray(selection.weights, dtype=float),
        demonstrations=demos,
        comparison=comparison,
        tips=tips,
        pokes=pokes[["model", *pokes.columns[:-1]]],
        clearance=clearance,
    )


def _claim_demonstrations(session, trials, fs, demonstrations, selected_only) -> tuple:
    """The demonstrations of :func:`session_claim` and the joints of its selected ``trials``."""
    if demonstrations is None and selected_only:
        demos = make_demonstrations(session, fs=fs, trials=trials)
        return demos, list(demos.joints)
    demos = make_demonstrations(session, fs=fs) if demonstrations is None else demonstrations
    if not isinstance(demos, Demonstrations):
        raise TypeError(f"demonstrations must be a Demonstrations, got {type(demos).__name__}")
    return demos, [demos.joints[t - 1] for t in trials]


def claim_summary(seed: int, **kwargs) -> dict:
    """:meth:`SessionClaim.summary` of :func:`session_claim` for one seed (one sweep point).

    Only the six selected trials are generated (``selected_only``, default here): the summary
    is the same as from the full session.
    """
    kwargs.setdefault("selected_only", True)
    return session_claim(seed, **kwargs).summary()


def claim_over_seeds(seeds, *, jobs: int | None = None, cache: bool = True, **kwargs) -> pd.DataFrame:
    """:func:`session_claim` on every seed; one :meth:`SessionClaim.summary` row per seed.

    The seeds run in parallel through :func:`repro.runner.sweep` (``jobs`` workers, default
    ``$REPRO_JOBS`` or all cores) and, with ``cache``, each seed's row is stored under
    ``build/cache/`` keyed by its arguments and the library source it runs.  ``kwargs`` go to
    :func:`session_claim`.
    """
    from repro.runner import sweep  # noqa: PLC0415 (joblib workers start only when a sweep runs)

    seeds = [as_int(s, "seeds", minimum=0) for s in seeds]
    if not seeds:
        raise ValueError("seeds must not be empty")
    rows = sweep(claim_summary, [{"seed": s, **kwargs} for s in seeds], jobs=jobs, cache=cache, desc="seeds")
    return pd.DataFrame(rows)


#: Columns of the sweep table of Fig. 10.
SWEEP_COLUMNS = [
    "seed",
    "onset",
    "joint_rmse_weighted_rad",
    "joint_rmse_equal_rad",
    "ratio_joint",
    "pen_rmse_weighted_m",
    "pen_rmse_equal_m",
    "ratio_pen",
    "worst_poke_weighted_m",
]


def sweep_summary(sweep: pd.DataFrame) -> pd.Series:
    """The claim over seeds in a few numbers: how many seeds, how many with ratio < 1 (joint and pen),
    the median ratios and the worst poke of the weighted model (m), from :func:`claim_over_seeds`."""
    if not isinstance(sweep, pd.DataFrame) or len(sweep) == 0:
        raise ValueError("sweep must be a non-empty DataFrame of claim_over_seeds")
    missing = {"ratio_joint", "ratio_pen", "worst_poke_weighted_m"} - set(sweep.columns)
    if missing:
        raise ValueError(f"sweep lacks the columns {sorted(missing)}")
    return pd.Series(
        {
            "seeds": len(sweep),
            "joint ratio < 1": int((sweep.ratio_joint < 1).sum()),
            "pen ratio < 1": int((sweep.ratio_pen < 1).sum()),
            "median joint ratio": float(sweep.ratio_joint.median()),
            "median pen ratio": float(sweep.ratio_pen.median()),
            "worst poke, weighted (m)": float(sweep.worst_poke_weighted_m.max()),
        }
    )


def gmr_floor(
    claim: SessionClaim, *, n_components: int = 16, more_components: int | None = None
) -> pd.DataFrame:
    """Why the pen-path ratio is close to 1 (Fig. 10): the error (joint, rad; pen, m) of the
    pipeline learned from six copies of the *clean* reference (the GMR-K floor), of the plain
    weighted and equal averages of the aligned trials (no model), and optionally of the claim
    repeated with ``more_components`` Gaussians (weighted and equal)."""
    n_components = as_int(n_components, "n_components", minimum=1)
    demos = claim.demonstrations
    ref, ref_tip = demos.reference_joints, demos.reference_tip
    floor = learn_trajectory([ref] * 6, np.ones(6), demos.fs, n_components=n_components)
    rows = []
    with Baxter(pen_offset=demos.pen_offset) as robot:
        rows.append(
            dict(
                what=f"GMR-{n_components} floor (learned from 6 x clean reference)",
                joint_rmse_rad=aligned_rmse(floor.joints, ref),
                pen_rmse_m=aligned_rmse(robot.tip_path(floor.joints), ref_tip),
            )
        )
        for name, learned in (("weighted", claim.comparison.weighted), ("equal", claim.comparison.equal)):
            w = learned.weights / learned.weights.sum()
            avg = np.einsum("i,inj->nj", w, learned.aligned)
            rows.append(
                dict(
                    what=f"plain {name} average of the aligned trials (no model)",
                    joint_rmse_rad=aligned_rmse(avg, ref),
                    pen_rmse_m=aligned_rmse(robot.tip_path(avg), ref_tip),
                )
            )
    if more_components is not None:
        k = as_int(more_components, "more_components", minimum=1)
        more = claim_summary(claim.seed, fs=demos.fs, n_components=k, check_obstacle=False)
        for name in ("weighted", "equal"):
            rows.append(
                dict(
                    what=f"{k} components: {name}",
                    joint_rmse_rad=more[f"joint_rmse_{name}_rad"],
                    pen_rmse_m=more[f"pen_rmse_{name}_m"],
                )
            )
    return pd.DataFrame(rows)


def pen_path_figure_data(claim: SessionClaim) -> pd.DataFrame:
    """Fig. 10's rows: the pen tip of every model per sample (m) and the centres of A, B, C."""
    scene = claim.demonstrations.scene
    frames = [
        pd.DataFrame(
            {
                "model": name,
                "sample": np.arange(len(tip)),
                "x_m": tip[:, 0],
                "y_m": tip[:, 1],
                "z_m": tip[:, 2],
            }
        )
        for name, tip in claim.tips.items()
    ]
    centres = np.array([scene.circle_centers[c] for c in CIRCLES])
    frames.append(
        pd.DataFrame(
            {
                "model": [f"circle_{c}" for c in CIRCLES],
                "sample": 0,
                "x_m": centres[:, 0],
                "y_m": centres[:, 1],
                "z_m": centres[:, 2],
            }
        )
    )
    return pd.concat(frames, ignore_index=True)


@dataclass(frozen=True)
class DemonstrationSummary:
    """What the truth says fatigue does, per trial (App. 1): ``table`` (trial 0 = the clean
    reference; duration s, true and measured 8-12 Hz tip tremor RMS m, true deviation RMS m, mean
    distance to the reference path m, closest approach to A, B, C m), and the per-trial
    ``tremor_rms_mm`` and ``mean_distance_mm`` the figure draws."""

    table: pd.DataFrame
    tremor_rms_mm: np.ndarray
    mean_distance_mm: np.ndarray


def demonstration_summary(demos: Demonstrations) -> DemonstrationSummary:
    """Per-trial tremor, deviation and pokes of synthetic demonstrations (App. 1), measured on the
    pen tip at the full recording rate (:func:`tremor_band_power`, :func:`path_deviation`)."""
    if not isinstance(demos, Demonstrations):
        raise TypeError(f"demos must be a Demonstrations, got {type(demos).__name__}")
    power = np.array([tremor_band_power(t, demos.fs).sum() for t in demos.tip])
    deviation = np.array([path_deviation(t, demos.reference_tip).mean() for t in demos.tip])
    pokes = [poke_errors(t, demos.scene) for t in demos.tip]
    ref_pokes = poke_errors(demos.reference_tip, demos.scene)
    trials = np.arange(1, demos.n_trials + 1)
    table = pd.DataFrame(
        {
            "trial": np.r_[0, trials],
            "duration_s": np.r_[demos.reference_times[-1], demos.durations_s],
            "tremor_rms_true_m": np.r_[0.0, demos.tremor_rms_m],
            "tremor_rms_measured_m": np.sqrt(
                np.r_[tremor_band_power(demos.reference_tip, demos.fs).sum(), power] / 3
            ),
            "deviation_rms_true_m": np.r_[0.0, demos.deviation_rms_m],
            "mean_path_distance_m": np.r_[0.0, deviation],
            **{f"poke_{c}_m": [p.distance_m[k] for p in [ref_pokes, *pokes]] for k, c in enumerate("ABC")},
        }
    )
    return DemonstrationSummary(table, np.sqrt(power / 3) * 1e3, deviation * 1e3)


def demonstration_traces(demos: Demonstrations, step: int) -> pd.DataFrame:
    """Every ``step``-th sample of every trial (trial 0 = the clean reference): trial, latent fatigue,
    time (s), the seven joint angles (``S0_rad`` ... rad) and the pen tip (m)."""
    if not isinstance(demos, Demonstrations):
        raise TypeError(f"demos must be a Demonstrations, got {type(demos).__name__}")
    step = as_int(step, "step", minimum=1)
    series = [*zip(demos.joints, demos.times, demos.tip, demos.fatigue)]
    series.append((demos.reference_joints, demos.reference_times, demos.reference_tip, 0.0))
    numbers = [*range(1, demos.n_trials + 1), 0]
    return pd.concat(
        [
            pd.DataFrame(
                {
                    "trial": trial,
                    "fatigue": f,
                    "t_s": t[::step],
                    **{f"{name}_rad": q[::step, k] for k, name in enumerate(demos.paper_joint_names)},
                    "tip_x_m": tip[::step, 0],
                    "tip_y_m": tip[::step, 1],
                    "tip_z_m": tip[::step, 2],
                }
            )
            for trial, (q, t, tip, f) in zip(numbers, series)
        ],
        ignore_index=True,
    )


def image_stats(render, *, foreground: bool = True) -> dict:
    """Mean red, green, blue (0-255) of a :class:`repro.sim.baxter.Render`, its camera parameters
    and, with ``foreground``, the fraction of pixels that differ from the top-left (background)
    pixel (Figs. 3, 5)."""
    image = getattr(render, "image", None)
    if not isinstance(image, np.ndarray) or image.ndim != 3 or image.shape[2] < 3:
        raise TypeError("render must be a Render with an (h, w, 3) image")
    img = as_float_array(image, "render.image", ndim=3)
    stats = dict(mean_red=img[..., 0].mean(), mean_green=img[..., 1].mean(), mean_blue=img[..., 2].mean())
    if foreground:
        stats["foreground_fraction"] = 1 - np.all(image == image[0, 0], axis=2).mean()
    return {**stats, **render.camera}


@dataclass(frozen=True)
class RenderedViews:
    """Two renders of Baxter and what they show (Figs. 3, 5).

    Attributes
    ----------
    renders : view name -> :class:`repro.sim.baxter.Render`, in drawing order.
    labels : point name -> (u, v) pixel position in the second view.
    path_px : (n, 2) pixels of the reference pen path in the second view (Fig. 5), or ``None``.
    rows : the figure's rows in long format: ``panel``, ``item``, ``quantity`` (with its unit),
        ``value``.
    """

    renders: dict
    labels: dict
    path_px: np.ndarray | None
    rows: pd.DataFrame


_LONG = ["panel", "item", "quantity", "value"]


def _camera_rows(renders: dict, foreground: bool) -> list:
    return [
        ("camera", view, key, float(val))
        for view, r in renders.items()
        for key, val in image_stats(r, foreground=foreground).items()
    ]


def _image_size(width, height) -> tuple[int, int]:
    return as_int(width, "width", minimum=1), as_int(height, "height", minimum=1)


def baxter_views(width: int = 720, height: int = 720) -> RenderedViews:
    """Baxter in the IK rest pose with the pen, rendered whole and around the right arm (Fig. 3).

    ``width``, ``height``: image size, px.  ``labels`` holds the seven joints (paper names) and the
    pen tip; the rows give each view's camera and image statistics, and per joint its angle (rad),
    link-frame position (m) and pixel position in the arm view.
    """
    width, height = _image_size(width, height)
    with Baxter(visual=True) as robot:
        robot.set_joints(robot.rest_pose)
        # PyBullet's yaw: 0 looks from the robot's right side (-y), 90 from its front (+x).
        full = robot.render(
            width=width, height=height, target=(0.15, -0.05, -0.30), distance=2.9, yaw=70, pitch=-12
        )
        arm = robot.render(
            width=width, height=height, target=(0.35, -0.40, 0.10), distance=1.5, yaw=20, pitch=-12
        )
        links, q, names = robot.link_positions(), robot.joints(), robot.paper_joint_names
    px = arm.pixels(np.array([links[n] for n in (*names, "tip")]))
    rows = _camera_rows({"robot": full, "arm": arm}, foreground=True)
    for k, name in enumerate(names):
        rows += [
            ("joints", name, "angle_rad", float(q[k])),
            ("joints", name, "u_px", float(px[k, 0])),
            ("joints", name, "v_px", float(px[k, 1])),
        ]
        rows += [("joints", name, f"{axis}_m", float(links[name][i])) for i, axis in enumerate("xyz")]
    rows += [("joints", "pen tip", f"{axis}_m", float(links["tip"][i])) for i, axis in enumerate("xyz")]
    labels = {name: tuple(uv) for name, uv in zip((*names, "pen tip"), px)}
    return RenderedViews({"robot": full, "arm": arm}, labels, None, pd.DataFrame(rows, columns=_LONG))


def scene_views(width: int = 800, height: int = 600) -> RenderedViews:
    """Baxter with the pen at rest on the obstacle O, the table and the circles, rendered wide and
    close, with the clean reference pen path (Fig. 5).

    ``width``, ``height``: image size, px.  ``labels`` holds O's top (the rest place), A, B, C; the
    rows give each view's camera and image statistics, the scene's points (m, px), the cylinders of
    O (m), the pen tip at rest with its IK error (m) and joint angles (rad), and the reference path
    (s, m, px).
    """
    width, height = _image_size(width, height)
    scene = TaskScene()
    path = reference_path(scene, duration_s=20.0, fs=50.0)
    with Baxter(visual=True, scene=scene) as robot:
        rest = robot.inverse_kinematics(scene.rest_position)
        robot.set_joints(rest.joints)
        wide = robot.render(
            width=width, height=height, target=(0.45, -0.30, -0.20), distance=2.3, yaw=110, pitch=-25
        )
        close = robot.render(
            width=width, height=height, target=(0.66, -0.38, -0.12), distance=0.95, yaw=110, pitch=-38
        )
        tip, names = robot.tip_position(), robot.paper_joint_names
    points = {"O": scene.rest_position, **scene.circle_centers}
    px_path = close.pixels(path.tip)
    px_points = close.pixels(np.array(list(points.values())))
    rows = _camera_rows({"wide": wide, "close": close}, foreground=False)
    for (name, xyz), (u, v) in zip(points.items(), px_points):
        rows += [("scene", name, f"{axis}_m", float(xyz[i])) for i, axis in enumerate("xyz")]
        rows += [("scene", name, "u_px", float(u)), ("scene", name, "v_px", float(v))]
    for i, (radius, z0, z1) in enumerate(scene.cylinders()):
        rows += [
            ("scene", f"cylinder {i + 1}", "radius_m", radius),
            ("scene", f"cylinder {i + 1}", "z_bottom_m", z0),
            ("scene", f"cylinder {i + 1}", "z_top_m", z1),
        ]
    rows += [("pen", "tip", f"{axis}_m", float(tip[i])) for i, axis in enumerate("xyz")]
    rows += [("pen", "tip", "ik_error_m", rest.error_m)]
    rows += [("pen", name, "angle_rad", float(a)) for name, a in zip(names, rest.joints)]
    track = pd.DataFrame(
        {"t_s": path.times, **{f"{a}_m": path.tip[:, i] for i, a in enumerate("xyz")}, "u_px": px_path[:, 0]}
    ).assign(v_px=px_path[:, 1])
    long_path = track.melt(id_vars="t_s", var_name="quantity", value_name="value")
    long_path = long_path.assign(panel="path", item="t=" + long_path.t_s.map("{:.2f}".format) + "s")
    data = pd.concat([pd.DataFrame(rows, columns=_LONG), long_path[_LONG]], ignore_index=True)
    labels = {name: tuple(uv) for name, uv in zip(points, px_points)}
    return RenderedViews({"wide": wide, "close": close}, labels, px_path, data)


# --- claims: paper 1's rows of figures/claims.csv (one function per figure) ---------------------
#: Factor within which our AIE per band is read as "of the paper's size" (Fig. 1).
AIE_FACTOR = 2.0
#: Relative distance within which our dominant frequency per band is read as the paper's (Fig. 2).
AIF_RELATIVE = 0.2
#: Onset error (trials) within which the estimate is read as the truth (Fig. 6, App. 3).
ONSET_TOLERANCE_TRIALS = 1.5
#: The share of the session from which the synthetic true onset is drawn (App. 3).
DEFAULT_ONSET_RANGE = (0.4, 0.65)
_BAND_NAMES = ("< 10 Hz", "10-50 Hz", "> 50 Hz")


def _claim(
    figure: str, claim: str, paper_value: str, ours, tolerance: str, kind: str, because: str, source: str
):
    from repro.experiments.claims import Claim  # noqa: PLC0415 (same layer, imported where used)

    return Claim(
        "fatigue_learning", figure, claim, paper_value, float(ours), tolerance, kind, because, source
    )


def _table_column(table, column: str, name: str) -> np.ndarray:
    if not isinstance(table, pd.DataFrame) or len(table) != len(_BAND_NAMES):
        raise TypeError(f"{name} must be a DataFrame with one row per band ({len(_BAND_NAMES)} rows)")
    if column not in table.columns:
        raise ValueError(f"{name} lacks the column {column!r}")
    values = as_float_array(table[column].to_numpy(), name)
    if not np.all(np.isfinite(values)):
        raise ValueError(f"{name}[{column!r}] must be finite")
    return values


def subband_claims(comparison: pd.DataFrame, label: str = "ours") -> list:
    """Fig. 1's AIE per band, the paper's against ours (``not comparable``: the paper's biceps
    recording is not public; ours is the MYO forearm data or the synthetic model).

    Parameters
    ----------
    comparison : :func:`aie_comparison` (its ``ours AIE ch2`` column, counts, DESA-1).
    label : the recording, written into each row's claim.

    Each row tests whether ours is of the paper's size: within a factor :data:`AIE_FACTOR`.
    """
    ours = _table_column(comparison, "ours AIE ch2", "comparison")
    rows = []
    for name, paper, value in zip(_BAND_NAMES, PAPER_BAND_AIE, ours):
        rows.append(
            _claim(
                "Fig. 1",
                f"AIE of the {name} band, whole contractions, channel 2, {label} (counts); "
                f"within a factor {AIE_FACTOR:g} of the paper's",
                f"{paper:g}",
                value,
                f"in [{paper / AIE_FACTOR:.4g}, {paper * AIE_FACTOR:.4g}]",
                "not comparable",
                f"needs: the paper's biceps recording (not public); ours is {label}",
                f"goal: AIE within a factor {AIE_FACTOR:g} of the paper's",
            )
        )
    return rows


def frequency_claims(summary: pd.DataFrame, label: str = "ours") -> list:
    """Fig. 2's dominant frequency (AIF) per band, the paper's against ours (``not comparable``).

    Parameters
    ----------
    summary : :func:`aif_comparison` (its ``ours DESA-1 (Hz)`` column).
    label : the recording, written into each row's claim.

    Each row tests ours within :data:`AIF_RELATIVE` (relative) of the paper's value.
    """
    ours = _table_column(summary, "ours DESA-1 (Hz)", "summary")
    rows = []
    for name, paper, value in zip(_BAND_NAMES, PAPER_BAND_AIF, ours):
        lo, hi = paper * (1 - AIF_RELATIVE), paper * (1 + AIF_RELATIVE)
        rows.append(
            _claim(
                "Fig. 2",
                f"dominant frequency of the {name} band, DESA-1, channel 2, {label} (Hz); "
                f"within {AIF_RELATIVE:.0%} of the paper's",
                f"{paper:g} Hz",
                value,
                f"in [{lo:.4g}, {hi:.4g}]",
                "not comparable",
                f"needs: the paper's biceps recording (not public); ours is {label}",
                f"goal: AIF within {AIF_RELATIVE:.0%} of the paper's",
            )
        )
    return rows


def onset_claims(analysis: OnsetAnalysis, trials: OnsetTrials, *, quick: bool = False) -> list:
    """Fig. 6: the onset against the truth (synthetic data) and the onset's trust flags.

    On synthetic data every row is ``consistency``: the session's onset was placed mid-session by
    design, so that the cubic's inflection can find it (App. 3 shows where it cannot).  On real
    data there is no truth; the trust flags are then ``measured``.

    Parameters
    ----------
    analysis : :func:`onset_analysis` of ``trials`` (:func:`onset_trials`).
    quick : the trials were cut to their first 10 s (written into the rows).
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


def band_rise(
    trials: OnsetTrials, *, channel: int = 1, window_s: float = 2.0, n_edge: int = 5
) -> pd.DataFrame:
    """Per subband: the mean windowed AIE of the last ``n_edge`` trials over that of the first
    ``n_edge`` (``rise``): how much each band's amplitude grows over the session (Sec. 2)."""
    if not isinstance(trials, OnsetTrials):
        raise TypeError(f"trials must be OnsetTrials (onset_trials), got {type(trials).__name__}")
    n_edge = as_int(n_edge, "n_edge", minimum=1)
    if 2 * n_edge > len(trials.trials):
        raise ValueError(f"n_edge={n_edge} needs at least {2 * n_edge} trials, got {len(trials.trials)}")
    rows = []
    for name, b in BAND_INDEX.items():
        feat = feature_by_trial(
            trials.recordings,
            trials.fs,
            channel=channel,
            band=b,
            window_s=window_s,
            trials=[int(t) for t in trials.trials],
        )
        per = feat.groupby("trial").value.mean()
        rows.append(dict(band=name, rise=float(per.iloc[-n_edge:].mean() / per.iloc[:n_edge].mean())))
    return pd.DataFrame(rows)


def band_claims(trials: OnsetTrials, *, channel: int = 1, window_s: float = 2.0) -> list:
    """Sec. 2, "lower frequency sEMG signals have been found more prominent in identifying muscle
    fatigue": the low band's AIE rise over the larger of the other two bands' (``consistency`` on
    synthetic data, whose generator puts most of the fatigue there; ``not comparable`` on the real
    MYO session, which holds gestures, not a fatiguing task)."""
    rise = band_rise(trials, channel=channel, window_s=window_s).set_index("band").rise
    synthetic = trials.source == "synthetic"
    return [
        _claim(
            "Sec. 2",
            f"rise of the low band's AIE (last 5 / first 5 trials) over the largest rise of the mid and high "
            f"bands, {trials.source} session",
            "lower frequency sEMG signals more prominent in identifying muscle fatigue",
            float(rise["low"] / max(rise["mid"], rise["high"])),
            "> 1",
            "consistency" if synthetic else "not comparable",
            "holds by: our sEMG generator raises the low band most with fatigue (repro.synthetic.semg)"
            if synthetic
            else "needs: a fatiguing recording; the MYO session holds gestures",
            "paper: 'Lower frequency sEMG signals have been found more prominent in identifying muscle fatigue'",
        )
    ]


#: Paper 1's weights of the six selected trials (Sec. 5.3).
PAPER_WEIGHTS = (0.9, 0.8, 0.7, 0.4, 0.3, 0.2)


def selection_claims(analysis: OnsetAnalysis, trials: OnsetTrials) -> list:
    """Sec. 5.3: three trials before and three after the onset (``consistency``: our selection
    rule) and the computed fatigue factors against the paper's "calculated and normalized" weights
    0.9 ... 0.2 (``measured``: our factors come from the cubic of our AIE).  Empty when the onset is
    unusable."""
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


def joint_claims(learning: SessionLearning) -> list:
    """Fig. 9: per joint, the weighted model's RMSE to the clean reference over the equal model's
    (``finding``: the paper shows the seven learned joints, it states no error)."""
    table = joint_errors(learning)
    rows = []
    for r in table.itertuples():
        if r.joint.startswith("all"):
            continue
        rows.append(
            _claim(
                "Fig. 9",
                f"joint {r.joint}: RMSE to the clean reference, weighted / equal model, seed {learning.session.seed}",
                "",
                float(r.ratio),
                "< 1",
                "finding",
                _BUILT_IN,
                _GOAL_SEED,
            )
        )
    return rows


def _sklearn_gap(learning: SessionLearning, joint: str, max_iter: int) -> float:
    """Largest relative parameter difference between our W-GMM with equal weights and sklearn's
    GaussianMixture, both run ``max_iter`` EM steps from the fitted model of ``joint``."""
    from sklearn.exceptions import ConvergenceWarning  # noqa: PLC0415
    from sklearn.mixture import GaussianMixture  # noqa: PLC0415

    from repro.mixture import WeightedGMM  # noqa: PLC0415

    j = _joint_index(learning, joint)
    w = learning.weighted
    X = np.column_stack([np.tile(w.s, len(learning.trials)), w.forcing_targets[:, :, j].reshape(-1)])
    start = w.models[j]
    init = {"weights": start.weights_, "means": start.means_, "covariances": start.covariances_}
    ours = WeightedGMM(len(start.weights_), init=init, max_iter=max_iter, tol=0.0).fit(
        X, sample_weight=np.ones(len(X))
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ConvergenceWarning)
        sk = GaussianMixture(
            len(start.weights_),
            covariance_type="full",
            reg_covar=ours.reg_covar,
            tol=0.0,
            max_iter=max_iter,
            weights_init=init["weights"],
            means_init=init["means"],
            precisions_init=np.linalg.inv(init["covariances"]),
        ).fit(X)
    pairs = ((ours.weights_, sk.weights_), (ours.means_, sk.means_), (ours.covariances_, sk.covariances_))
    # relative to each parameter's scale: the forcing targets' covariances reach ~1e7
    return float(max(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300) for a, b in pairs))


def high_weight_ratio(learning: SessionLearning) -> float:
    """RMSE (after DTW) of the weighted model's joints to the three highest-weight trials, over the
    same RMSE of the equal-weight model (rad/rad): below 1 when those trials "count more" (Sec. 5.3)."""
    order = np.argsort(-np.asarray(learning.selection.weights, dtype=float), kind="stable")[:3]
    aligned = learning.weighted.aligned

    def distance(model: LearnedTrajectory) -> float:
        return float(np.mean([aligned_rmse(model.joints, aligned[i]) for i in order]))

    return distance(learning.weighted) / distance(learning.equal)


def wgmm_claims(learning: SessionLearning, joint: str = "S0", *, max_iter: int = 20) -> list:
    """Fig. 8: Eq. (9) read literally, W-GMM with equal weights against sklearn, and the paper's
    statement that the trials with larger weights count more.

    Parameters
    ----------
    learning : :func:`learn_session`.
    joint : the joint checked (``"S0"`` ... ``"W3"``).
    max_iter : EM steps of the sklearn comparison, both from the same start.

    The first two rows are ``consistency`` (a property of the formula; two implementations of one
    EM); the third is ``measured``: DTW, the DMP and a 16-component GMR stand between the weights and
    the learned joints, so the weighted model need not end nearer the high-weight trials.
    """
    if not isinstance(learning, SessionLearning):
        raise TypeError(f"learning must be SessionLearning (learn_session), got {type(learning).__name__}")
    max_iter = as_int(max_iter, "max_iter", minimum=1)
    weights = ", ".join(f"{w:.2g}" for w in learning.selection.weights)
    return [
        _claim(
            "Fig. 8",
            f"largest change of a responsibility when Eq. (9) is read literally (MF_j in its numerator "
            f"and denominator), joint {joint}",
            "Eq. (9)",
            literal_eq9_change(learning, joint),
            "<= 1e-12",
            "consistency",
            "holds by: algebra: MF_j multiplies the numerator and every term of the denominator",
            "model: float rounding",
        ),
        _claim(
            "Fig. 8",
            f"largest parameter difference relative to its scale, our W-GMM with equal weights vs sklearn "
            f"GaussianMixture, "
            f"{max_iter} EM steps from one start, joint {joint}",
            "W-GMM reduces to the GMM with equal weights",
            _sklearn_gap(learning, joint, max_iter),
            "<= 1e-9",
            "consistency",
            "holds by: two implementations of one EM (ours and scikit-learn's) from one start",
            "model: float rounding over the EM steps",
        ),
        _claim(
            "Fig. 8",
            f"RMSE to the three highest-weight trials, weighted / equal model, all joints after DTW, "
            f"weights {weights}, seed {learning.session.seed}",
            "the training data with larger weights counts more in the training results",
            high_weight_ratio(learning),
            "< 1",
            "consistency",
            "holds by: any weighted fit is pulled toward its heavy data; it holds without fatigue too "
            "(App. 2's literal rows at severity 0)",
            "paper: 'the training data with larger weights counts more in the training results'",
        ),
        _claim(
            "Fig. 8",
            f"Gaussian components of the W-GMM of joint {joint}",
            "sixteen Gaussian components (Fig. 8(b))",
            float(len(learning.weighted.models[_joint_index(learning, joint)].weights_)),
            "== 16",
            "consistency",
            "holds by: our K parameter, set to the paper's 16 (learn_session's n_components)",
            "paper: 'encodes the joint distribution with sixteen Gaussian components'",
        ),
    ]


def pen_path_claims(
    claim: SessionClaim,
    sweep: pd.DataFrame | None = None,
    *,
    quick: bool = False,
    sweep_fs: float | None = None,
) -> list:
    """Fig. 10: the weighting claim on one seed and over seeds, the pokes and the obstacle.

    All ``measured``: the synthetic fatigue does not decide whether the weighted model ends nearer
    the clean reference (App. 2 shows when it does).

    Parameters
    ----------
    claim : :func:`session_claim` (its seed's ratios, pokes and clearance).
    sweep : :func:`claim_over_seeds` rows (None: no over-seeds rows).
    quick : the run is the quick one (written into the rows).
    sweep_fs : the sweep's recording rate, Hz, when it differs from the seed's (written into the rows).
    """
    if not isinstance(claim, SessionClaim):
        raise TypeError(f"claim must be SessionClaim (session_claim), got {type(claim).__name__}")
    mode = ", quick run" if _flag(quick, "quick") else ""
    s = claim.summary()
    paper = "the regenerated trajectory is much closer to the desirable condition where little fatigue exists"
    radius = claim.demonstrations.scene.circle_radius
    rows = [
        _claim(
            "Fig. 10",
            f"pen-path RMSE weighted / equal, seed {claim.seed}{mode}",
            paper,
            s["ratio_pen"],
            f"<= {SEED_RATIO_GOAL:g}",
            "finding",
            _BUILT_IN,
            _GOAL_DEFAULT_SEED,
        ),
        _claim(
            "Fig. 10",
            f"joint RMSE weighted / equal, seed {claim.seed}{mode}",
            paper,
            s["ratio_joint"],
            f"<= {SEED_RATIO_GOAL:g}",
            "finding",
            _BUILT_IN,
            _GOAL_DEFAULT_SEED,
        ),
        _claim(
            "Fig. 10",
            f"worst poke of the weighted model, distance to the circle's centre (m), seed {claim.seed}{mode}; "
            f"inside the circle of radius {radius:g} m",
            "Baxter successfully accomplishes the taught task",
            s["worst_poke_weighted_m"],
            f"< {radius:g}",
            "not comparable",
            _POKE_NEEDS,
            f"goal: every poke inside our scene's circle of radius {radius:g} m",
        ),
    ]
    if len(claim.clearance):
        rows.append(
            _claim(
                "Fig. 10",
                f"the weighted model hits the obstacle O (1 = yes), seed {claim.seed}{mode}",
                "Baxter successfully accomplishes the taught task",
                float(s["hits_obstacle_weighted"]),
                "== 0",
                "measured",
                "could fail: the learned path can cut through the obstacle between the pokes",
                "paper: 'the Baxter robot then successfully accomplishes the taught task'",
            )
        )
    if sweep is not None:
        at = "" if sweep_fs is None else f" at {as_positive_float(sweep_fs, 'sweep_fs'):g} Hz"
        rows += _sweep_claims(sweep, paper, at + mode, radius)
    return rows


#: Fig. 10's goals: the share of seeds whose weighted model is nearer the clean reference, and the
#: default seed's ratio weighted / equal.
SEED_SHARE_GOAL = 0.9
SEED_RATIO_GOAL = 0.8
_BUILT_IN = (
    "could fail: the generator makes later trials worse with the same fatigue factor that lowers "
    "their weights (the direction is built in); the learner's own error can hide it"
)
_GOAL_SEED = "goal: weighted / equal below 1"
_GOAL_DEFAULT_SEED = f"goal: ratio <= {SEED_RATIO_GOAL:g} on the default seed"
_GOAL_SHARE = f"goal: at least 18 of 20 seeds below 1 (share >= {SEED_SHARE_GOAL:g})"
_POKE_NEEDS = "needs: the size of the paper's circles (not stated); ours are our scene's"


def _sweep_claims(sweep: pd.DataFrame, paper: str, mode: str, radius: float) -> list:
    summary = sweep_summary(sweep)
    n = int(summary["seeds"])
    seeds = f"over {n} seed{'s' if n != 1 else ''}{mode}"
    rows = []
    for what, column in (("pen-path", "ratio_pen"), ("joint", "ratio_joint")):
        rows.append(
            _claim(
                "Fig. 10",
                f"median {what} RMSE ratio weighted / equal, {seeds}",
                paper,
                float(sweep[column].median()),
                "< 1",
                "finding",
                _BUILT_IN,
                _GOAL_SEED,
            )
        )
        rows.append(
            _claim(
                "Fig. 10",
                f"share of seeds with {what} RMSE ratio weighted / equal < 1, {seeds}",
                paper,
                float((sweep[column] < 1).mean()),
                f">= {SEED_SHARE_GOAL:g}",
                "finding",
                _BUILT_IN,
                _GOAL_SHARE,
            )
        )
    rows.append(
        _claim(
            "Fig. 10",
            f"worst poke of the weighted model (m), {seeds}",
            "Baxter successfully accomplishes the taught task",
            float(summary["worst poke, weighted (m)"]),
            f"< {radius:g}",
            "not comparable",
            _POKE_NEEDS,
            f"goal: every poke inside our scene's circle of radius {radius:g} m",
        )
    )
    return rows


def onset_limits_claims(
    summary: pd.DataFrame, *, width: float, noise: float, n_trials: int = 30, quick: bool = False
) -> list:
    """App. 3: the range of true onsets over which the cubic's inflection is reliable
    (:func:`reliable_onsets`), against the range from which the synthetic onset is drawn.

    ``measured``: the grid of :func:`onset_error_grid` could have shown a narrower range.  With no
    reliable onset, the lowest is written as 1 and the highest as 0 (both rows fail).

    Parameters
    ----------
    summary : :func:`onset_error_summary`.
    width, noise : transition width (trials) and noise (spread / rise) of the session judged; the
        grid's nearest width and noise are used (and written into the rows).
    n_trials : trials of the session.
    quick : the grid is the quick one (written into the rows).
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
