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
from repro._checks import as_float_array, as_int, as_positive_float, signal_and_rate
from repro.emg.features import aie_aif, band_limits, energy_separation, hilbert_am_fm, subbands
from repro.fatigue.onset import (
    OnsetResult,
    OnsetWarning,
    TrialWeights,
    fatigue_onset,
    feature_by_trial,
    trial_weights,
)
from repro.io import read_myo_session
from repro.synthetic.semg import BICEPS_CHANNEL, MYO_RATE_HZ, SemgParams, semg_session, semg_trial
from repro.synthetic.session import latent_fatigue, make_session

#: Paper 1's AIE per band (< 10, 10-50, > 50 Hz) of its subject's biceps (Fig. 1), counts.
PAPER_BAND_AIE: tuple[float, ...] = (39.55, 22.29, 16.81)
#: Paper 1's AIF per band (Fig. 2), Hz.
PAPER_BAND_AIF: tuple[float, ...] = (4.57, 31.36, 62.95)
#: Band names of the notebooks' ``band`` parameter -> index of :func:`repro.emg.subbands`.
BAND_INDEX = {"low": 0, "mid": 1, "high": 2}
#: The MYO gesture whose contractions Figs. 1 and 2 show (7: fist).
FIST = 7


def _flag(value, name: str) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {type(value).__name__}")
    return bool(value)


def _choice(value, name: str, allowed) -> str:
    if not isinstance(value, str) or value not in allowed:
        raise ValueError(f"{name} must be one of {list(allowed)}, got {value!r}")
    return value


def band_index(band) -> int:
    """Index of a band of :func:`repro.emg.subbands` given by name ("low", "mid", "high") or index (0, 1, 2)."""
    if isinstance(band, str):
        return BAND_INDEX[_choice(band, "band", tuple(BAND_INDEX))]
    return as_int(band, "band", minimum=0)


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
