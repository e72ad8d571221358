"""Paper 1, Figs. 1-2 and Sec. 2: example sEMG signals, their subbands, envelopes and instantaneous
frequencies, the whole-contraction AIE/AIF per band against the paper's, and their claims rows."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_float_array, as_int, as_positive_float, signal_and_rate
from repro._constraints import (
    DURATION_S,
    PATH,
    RATE_HZ,
    SEED,
    SIGNAL,
    Boolean,
    Collection,
    Instance,
    Interval,
    Options,
    validate_params,
)
from repro.emg.features import aie_aif, band_limits, energy_separation, hilbert_am_fm, subbands
from repro.experiments.fatigue_learning._common import _BAND_NAMES, _claim, _session_folder, _table_column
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


_START_S = Interval(float, 0.0, limits.MAX_DURATION_S)


@validate_params(
    {
        "x": SIGNAL,
        "fs": [RATE_HZ, None],
        "start_s": _START_S,
        "segment_s": DURATION_S,
        "label": Instance(str),
        "method": Options(("desa1", "desa2")),
    }
)
def band_segment(
    x, fs=None, *, start_s: float, segment_s: float = 2.0, label: str = "", method: str = "desa1"
) -> pd.DataFrame:
    """Subbands, their envelope and the segment's AIE in one window of one channel (paper 1, Fig. 1).

    The whole signal is filtered first (mean removed) and the window cut afterwards, so the window
    holds no filter transient.  The AIE here is the mean envelope of *this segment* only, not the
    whole-contraction average of :func:`band_summary`.

    Parameters
    ----------
    x : array_like
        (samples,) one channel, counts.
    fs : float
        Sampling rate, Hz (required for an array).
    start_s : float
        Start of the window, s.
    segment_s : float, default 2.0
        Length of the window, s.
    label : str, default ""
        The ``source`` column's value.
    method : {"desa1", "desa2"}, default "desa1"
        Energy separation variant (:func:`repro.emg.energy_separation`).

    Returns
    -------
    pandas.DataFrame
        ``source``, ``band`` (-1 = the raw signal, 0, 1, 2), ``t_s``, ``x_counts``,
        ``envelope_counts`` (NaN where masked, and for the raw signal), ``aie_counts`` (NaN for the
        raw signal).

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import example_signals
    >>> sig = example_signals("synthetic", quick=True)[0]   # 8 s of synthetic trial 1, 200 Hz
    >>> seg = band_segment(sig.x, sig.fs, start_s=sig.start_s)
    >>> seg.shape, sorted(seg.band.unique().tolist())   # 400 samples x (raw + 3 bands)
    ((1600, 6), [-1, 0, 1, 2])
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


@validate_params(
    {"x": SIGNAL, "fs": [RATE_HZ, None], "start_s": _START_S, "segment_s": DURATION_S, "label": Instance(str)}
)
def frequency_segment(x, fs=None, *, start_s: float, segment_s: float = 2.0, label: str = "") -> pd.DataFrame:
    """Instantaneous (DESA-1, Hilbert) and dominant frequency of each subband in one window (Fig. 2).

    The AIF here is the mean DESA-1 frequency of this segment's valid samples.

    Parameters
    ----------
    x : array_like
        (samples,) one channel, counts.
    fs : float
        Sampling rate, Hz.
    start_s : float
        Start of the window, s.
    segment_s : float, default 2.0
        Length of the window, s.
    label : str, default ""
        The ``source`` column's value.

    Returns
    -------
    pandas.DataFrame
        ``source``, ``band`` (0, 1, 2), ``t_s``, ``f_desa1_hz`` (NaN where masked),
        ``f_hilbert_hz``, ``aif_hz``, ``invalid_fraction`` (of the segment's DESA-1 samples).

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import example_signals
    >>> sig = example_signals("synthetic", quick=True)[0]   # 8 s of synthetic trial 1, 200 Hz
    >>> freq = frequency_segment(sig.x, sig.fs, start_s=sig.start_s)
    >>> freq.shape, list(freq.columns[3:6])
    ((1200, 7), ['f_desa1_hz', 'f_hilbert_hz', 'aif_hz'])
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


@functools.cache
def _example_signal() -> ExampleSignal:
    """A cheap valid :class:`ExampleSignal` (8 s of synthetic trial 1) for the parameter test."""
    return _synthetic_example(0, 2.0, True)


_SIGNALS = Collection()


@validate_params({"signals": _SIGNALS, "segment_s": DURATION_S, "method": Options(("desa1", "desa2"))})
def example_bands(signals, *, segment_s: float = 2.0, method: str = "desa1") -> pd.DataFrame:
    """:func:`band_segment` of every :class:`ExampleSignal` (paper 1, Fig. 1's sidecar), in order.

    Parameters
    ----------
    signals : list of ExampleSignal
        As :func:`example_signals` returns.
    segment_s : float, default 2.0
        Length of each shown segment, s.
    method : {"desa1", "desa2"}, default "desa1"
        Energy separation variant.

    Returns
    -------
    pandas.DataFrame
        The :func:`band_segment` rows of each signal, ``source`` its label.

    Examples
    --------
    >>> signals = example_signals("synthetic", quick=True)
    >>> example_bands(signals).source.unique().tolist()
    ['synthetic (trial 1)']
    """
    return pd.concat(
        [
            band_segment(s.x, s.fs, start_s=s.start_s, segment_s=segment_s, label=s.label, method=method)
            for s in signals
        ],
        ignore_index=True,
    )


@validate_params({"signals": _SIGNALS, "segment_s": DURATION_S})
def example_frequencies(signals, *, segment_s: float = 2.0) -> pd.DataFrame:
    """:func:`frequency_segment` of every :class:`ExampleSignal` (paper 1, Fig. 2's sidecar), in order.

    Parameters
    ----------
    signals : list of ExampleSignal
        As :func:`example_signals` returns.
    segment_s : float, default 2.0
        Length of each shown segment, s.

    Returns
    -------
    pandas.DataFrame
        The :func:`frequency_segment` rows of each signal, ``source`` its label.

    Examples
    --------
    >>> example_frequencies(example_signals("synthetic", quick=True)).shape
    (1200, 7)
    """
    return pd.concat(
        [
            frequency_segment(s.x, s.fs, start_s=s.start_s, segment_s=segment_s, label=s.label)
            for s in signals
        ],
        ignore_index=True,
    )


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


_SIGNAL = Instance(ExampleSignal, example=_example_signal)


@validate_params({"signal": _SIGNAL})
def aie_comparison(signal: ExampleSignal) -> pd.DataFrame:
    """Fig. 1's table: whole-contraction AIE/AIF per band beside the paper's (DESA-1; Hilbert AIF).

    Paper 1, Sec. 2.  The signal's ``contractions`` are averaged (every 2 s window of every
    contraction) on its ``channel`` and over all channels.

    Parameters
    ----------
    signal : ExampleSignal
        One column of :func:`example_signals`.

    Returns
    -------
    pandas.DataFrame
        Columns ``band (Hz)``, ``paper AIE``, ``ours AIE ch2`` (the signal's channel), ``ours AIE
        all ch``, ``paper AIF (Hz)``, ``ours AIF ch2 (Hz)``, ``ours AIF Hilbert ch2 (Hz)``,
        ``invalid share ch2``; one row per band.

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import example_signals
    >>> sig = example_signals("synthetic", quick=True)[0]   # 8 s of synthetic trial 1, 200 Hz
    >>> table = aie_comparison(sig)
    >>> table["band (Hz)"].tolist(), table["paper AIE"].tolist()
    (['0-10', '10-50', '50-100'], [39.55, 22.29, 16.81])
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


@validate_params({"signal": _SIGNAL})
def aif_comparison(signal: ExampleSignal) -> pd.DataFrame:
    """Fig. 2's table: whole-contraction AIF per band (DESA-1, Hilbert) beside the paper's, Hz.

    Parameters
    ----------
    signal : ExampleSignal
        One column of :func:`example_signals` (its ``contractions`` on its ``channel``).

    Returns
    -------
    pandas.DataFrame
        Columns ``band (Hz)``, ``paper AIF (Hz)``, ``ours DESA-1 (Hz)``, ``ours Hilbert (Hz)``,
        ``DESA-1 masked share``; one row per band.

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import example_signals
    >>> sig = example_signals("synthetic", quick=True)[0]   # 8 s of synthetic trial 1, 200 Hz
    >>> aif_comparison(sig)["paper AIF (Hz)"].tolist()
    [4.57, 31.36, 62.95]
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


@validate_params({"bands": Instance(pd.DataFrame, example=lambda: example_bands([_example_signal()]))})
def segment_aie(bands: pd.DataFrame) -> pd.DataFrame:
    """The segment's AIE (counts) per source and band (what Fig. 1's legends show).

    Parameters
    ----------
    bands : pandas.DataFrame
        As :func:`example_bands` returns.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``source``, one column per band (0, 1, 2).

    Examples
    --------
    >>> table = segment_aie(example_bands(example_signals("synthetic", quick=True)))
    >>> table.index.tolist(), table.columns.tolist()
    (['synthetic (trial 1)'], [0, 1, 2])
    """
    sel = bands[bands.band >= 0]
    return sel.groupby(["source", "band"], sort=False).aie_counts.first().unstack("band")


#: Factor within which our AIE per band is read as "of the paper's size" (Fig. 1).
AIE_FACTOR = 2.0
#: Relative distance within which our dominant frequency per band is read as the paper's (Fig. 2).
AIF_RELATIVE = 0.2


@validate_params(
    {
        "comparison": Instance(pd.DataFrame, example=lambda: aie_comparison(_example_signal())),
        "label": Instance(str),
    }
)
def subband_claims(comparison: pd.DataFrame, label: str = "ours") -> list:
    """Fig. 1's AIE per band, the paper's against ours.

    ``not comparable``: the paper's biceps recording is not public; ours is the MYO forearm data or
    the synthetic model.  Each row tests whether ours is of the paper's size: within a factor
    :data:`AIE_FACTOR`.

    Parameters
    ----------
    comparison : pandas.DataFrame
        :func:`aie_comparison` (its ``ours AIE ch2`` column, counts, DESA-1).
    label : str, default "ours"
        The recording, written into each row's claim.

    Returns
    -------
    list of Claim
        One row per band.

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import example_signals
    >>> sig = example_signals("synthetic", quick=True)[0]   # 8 s of synthetic trial 1, 200 Hz
    >>> [c.kind for c in subband_claims(aie_comparison(sig), "synthetic")]
    ['not comparable', 'not comparable', 'not comparable']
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


@validate_params(
    {
        "summary": Instance(pd.DataFrame, example=lambda: aif_comparison(_example_signal())),
        "label": Instance(str),
    }
)
def frequency_claims(summary: pd.DataFrame, label: str = "ours") -> list:
    """Fig. 2's dominant frequency (AIF) per band, the paper's against ours (``not comparable``).

    Each row tests ours within :data:`AIF_RELATIVE` (relative) of the paper's value.

    Parameters
    ----------
    summary : pandas.DataFrame
        :func:`aif_comparison` (its ``ours DESA-1 (Hz)`` column).
    label : str, default "ours"
        The recording, written into each row's claim.

    Returns
    -------
    list of Claim
        One row per band.

    Examples
    --------
    >>> from repro.experiments.fatigue_learning import example_signals
    >>> sig = example_signals("synthetic", quick=True)[0]   # 8 s of synthetic trial 1, 200 Hz
    >>> rows = frequency_claims(aif_comparison(sig), "synthetic")
    >>> len(rows), rows[0].figure
    (3, 'Fig. 2')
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
