"""Paper 1, Fig. 2: the instantaneous frequencies (DESA-1, Hilbert) of the example signals' subbands
and their dominant frequency (AIF), the whole-contraction AIF per band against the paper's, and
their claims rows."""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._checks import as_float_array, signal_and_rate
from repro._constraints import DURATION_S, RATE_HZ, SIGNAL, Instance, validate_params
from repro.emg.features import band_limits, energy_separation, hilbert_am_fm, subbands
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
    PAPER_BAND_AIF,
    ExampleSignal,
    _example_signal,
    band_summary,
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
    >>> from repro.experiments.fatigue_learning import example_signals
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


@validate_params({"signal": EXAMPLE_SIGNAL})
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


#: Relative distance within which our dominant frequency per band is read as the paper's (Fig. 2).
AIF_RELATIVE = 0.2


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
