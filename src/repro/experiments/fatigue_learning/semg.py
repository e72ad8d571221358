"""Paper 1, Sec. 2: the sEMG that Figs. 1-2 show (the example signals, real MYO and synthetic), the
whole-contraction AIE/AIF per band, how much each band rises over a session, and its claims row.
Fig. 1 is :mod:`~repro.experiments.fatigue_learning.subbands`, Fig. 2
:mod:`~repro.experiments.fatigue_learning.frequency`."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int, as_positive_float
from repro._constraints import (
    DURATION_S,
    PATH,
    RATE_HZ,
    SEED,
    Boolean,
    Collection,
    Instance,
    Interval,
    Options,
    validate_params,
)
from repro.emg.features import aie_aif
from repro.experiments.fatigue_learning._common import _claim, _session_folder
from repro.experiments.fatigue_learning.onset import TRIALS, OnsetTrials
from repro.experiments.selection import BAND_INDEX, CHANNEL, WINDOW_S, _choice, _flag
from repro.fatigue.onset import feature_by_trial
from repro.io import read_myo_session
from repro.synthetic.semg import BICEPS_CHANNEL, MYO_RATE_HZ, semg_trial
from repro.synthetic.session import make_session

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
    label : str
        Column title (``"real MYO (fist)"``, ``"synthetic (trial 1)"``).
    x : numpy.ndarray
        (samples,) the channel, counts.
    fs : float
        Sampling rate, Hz.
    start_s : float
        Start of the shown segment within ``x``, s.
    contractions : tuple of numpy.ndarray
        (samples, channels) arrays, all channels, over which the band summaries (AIE/AIF per 2 s
        window) are averaged.
    channel : int
        0-based channel of ``x`` within ``contractions``.

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import example_signals
    >>> sig = example_signals("synthetic", quick=True)[0]   # 8 s of synthetic trial 1, 200 Hz
    >>> sig.label, sig.fs, sig.start_s, sig.x.shape, sig.contractions[0].shape
    ('synthetic (trial 1)', 200.0, 3.0, (1600,), (1600, 8))
    """

    label: str
    x: np.ndarray
    fs: float
    start_s: float
    contractions: tuple
    channel: int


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


@validate_params(
    {
        "data_source": Options(("real", "synthetic")),
        "session_dir": [PATH, None],
        "seed": SEED,
        "channel": CHANNEL,
        "segment_s": DURATION_S,
        "quick": Boolean(),
    }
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
    data_source : {"real", "synthetic"}, default "real"
        ``"real"``: the fist contractions (``7.txt``) of the MYO session in ``session_dir``, beside
        the synthetic model for comparison; ``"synthetic"``: the model only.
    session_dir : str or pathlib.Path, optional
        A myo-readings session folder (None or ``""``: the shipped one, ``repro.paths.MYO_SESSION``).
    seed : int, default 0
        Seed of the synthetic session (its trial 1, biceps channel).
    channel : int, default 1
        0-based channel of the real recording (the MYO's second channel).
    segment_s : float, default 2.0
        Length of the shown segment, s.
    quick : bool, default False
        The first contraction only, and 8 s of the synthetic trial.

    Returns
    -------
    list of ExampleSignal
        The real column first (for ``"real"``), then the synthetic one.

    Examples
    --------
    >>> [s.label for s in example_signals("real", quick=True)]  # doctest: +SKIP
    ['real MYO (fist)', 'synthetic (trial 1)']
    >>> [s.label for s in example_signals("synthetic", quick=True)]
    ['synthetic (trial 1)']
    """
    _choice(data_source, "data_source", ("real", "synthetic"))
    channel = as_int(channel, "channel", minimum=0)
    segment_s = as_positive_float(segment_s, "segment_s")
    quick = _flag(quick, "quick")
    synthetic = _synthetic_example(as_int(seed, "seed", minimum=0), segment_s, quick)
    if data_source == "synthetic":
        return [synthetic]
    return [_real_example(session_dir, channel, quick), synthetic]


@functools.cache
def _example_signal() -> ExampleSignal:
    """A cheap valid :class:`ExampleSignal` (8 s of synthetic trial 1) for the parameter test."""
    return _synthetic_example(0, 2.0, True)


@validate_params(
    {
        "contractions": Collection(),
        "fs": [RATE_HZ, None],
        "channel": [CHANNEL, None],
        "method": Options(("desa1", "desa2", "hilbert")),
    }
)
def band_summary(contractions, fs=None, *, channel: int | None = None, method: str = "desa1") -> pd.DataFrame:
    """AIE, AIF and masked share per band, averaged over the 2 s windows of whole contractions.

    Paper 1, Sec. 2 (the values of its Figs. 1-2 text).  These are whole-contraction means, not the
    values of one 2 s segment (:func:`band_segment`).

    Parameters
    ----------
    contractions : sequence of array_like or Recording
        (samples, channels) arrays (or recordings), at least 2 s each.
    fs : float, optional
        Sampling rate, Hz (taken from recordings when omitted).
    channel : int, optional
        One 0-based channel; None: the mean over all channels.
    method : {"desa1", "desa2", "hilbert"}, default "desa1"
        Frequency estimator.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``band`` (0, 1, 2) with ``aie`` (counts), ``aif`` (Hz) and ``invalid_fraction``.

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import example_signals
    >>> sig = example_signals("synthetic", quick=True)[0]   # 8 s of synthetic trial 1, 200 Hz
    >>> summary = band_summary(sig.contractions, sig.fs, channel=sig.channel)
    >>> list(summary.columns), bool(summary.aif.is_monotonic_increasing)
    (['aie', 'aif', 'invalid_fraction'], True)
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


#: An example signal of Figs. 1-2 as a parameter.
EXAMPLE_SIGNAL = Instance(ExampleSignal, example=_example_signal)


@validate_params(
    {
        "trials": TRIALS,
        "channel": CHANNEL,
        "window_s": WINDOW_S,
        "n_edge": Interval(int, 1, limits.MAX_TRIALS),
    }
)
def band_rise(
    trials: OnsetTrials, *, channel: int = 1, window_s: float = 2.0, n_edge: int = 5
) -> pd.DataFrame:
    """Per subband: how much its amplitude grows over the session (Sec. 2).

    Parameters
    ----------
    trials : OnsetTrials
        As :func:`onset_trials` returns.
    channel : int, default 1
        0-based channel.
    window_s : float, default 2.0
        Feature window, s.
    n_edge : int, default 5
        Trials averaged at each end of the session.

    Returns
    -------
    pandas.DataFrame
        ``band`` (low, mid, high) and ``rise``: the mean windowed AIE of the last ``n_edge`` trials
        over that of the first ``n_edge``.

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import onset_trials
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s
    >>> rise = band_rise(trials)  # doctest: +SKIP
    >>> rise.round(2).to_dict("list")  # doctest: +SKIP
    {'band': ['low', 'mid', 'high'], 'rise': [2.24, 1.49, 1.22]}
    >>> len(trials.recordings), trials.recordings[0].shape
    (30, (2000, 8))
    """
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


@validate_params({"trials": TRIALS, "channel": CHANNEL, "window_s": WINDOW_S})
def band_claims(trials: OnsetTrials, *, channel: int = 1, window_s: float = 2.0) -> list:
    """Sec. 2, "lower frequency sEMG signals have been found more prominent in identifying muscle fatigue".

    The low band's AIE rise over the larger of the other two bands' (:func:`band_rise`):
    ``consistency`` on synthetic data, whose generator puts most of the fatigue there; ``not
    comparable`` on the real MYO session, which holds gestures, not a fatiguing task.

    Parameters
    ----------
    trials : OnsetTrials
        As :func:`onset_trials` returns.
    channel : int, default 1
        0-based channel.
    window_s : float, default 2.0
        Feature window, s.

    Returns
    -------
    list of Claim
        One row.

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import onset_trials
    >>> trials = onset_trials(quick=True)   # 30 synthetic trials, their first 10 s
    >>> [(c.kind, c.status) for c in band_claims(trials)]  # doctest: +SKIP
    [('consistency', 'holds')]
    >>> trials.source, round(trials.true_onset, 1)   # trials
    ('synthetic', 15.9)
    """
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
