"""Paper 1, Fig. 1: the subbands of the example signals, their envelopes and the segment's AIE, the
whole-contraction AIE per band against the paper's, and their claims rows."""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._checks import as_float_array, signal_and_rate
from repro._constraints import DURATION_S, RATE_HZ, SIGNAL, Instance, Options, validate_params
from repro.emg.features import band_limits, energy_separation, subbands
from repro.experiments.fatigue_learning._common import (
    _BAND_NAMES,
    _SIGNALS,
    _START_S,
    _claim,
    _segment_cut,
    _table_column,
)
from repro.experiments.fatigue_learning.semg import (
    EXAMPLE_SIGNAL,
    PAPER_BAND_AIE,
    PAPER_BAND_AIF,
    ExampleSignal,
    _example_signal,
    band_summary,
)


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
    >>> from repro.experiments.fatigue_learning import example_signals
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


@validate_params({"signal": EXAMPLE_SIGNAL})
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
    >>> from repro.experiments.fatigue_learning import example_signals
    >>> table = segment_aie(example_bands(example_signals("synthetic", quick=True)))
    >>> table.index.tolist(), table.columns.tolist()
    (['synthetic (trial 1)'], [0, 1, 2])
    """
    sel = bands[bands.band >= 0]
    return sel.groupby(["source", "band"], sort=False).aie_counts.first().unstack("band")


#: Factor within which our AIE per band is read as "of the paper's size" (Fig. 1).
AIE_FACTOR = 2.0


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
