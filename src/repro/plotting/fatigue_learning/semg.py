"""Paper 1, Figs. 1-2: the example signals' subbands with their envelopes and AIE, and their
instantaneous frequencies with the AIF (:mod:`repro.experiments.fatigue_learning.subbands`,
:mod:`repro.experiments.fatigue_learning.frequency`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._constraints import RATE_HZ, Instance, validate_params
from repro.emg.features import band_limits
from repro.experiments.fatigue_learning.frequency import example_frequencies
from repro.experiments.fatigue_learning.semg import _example_signal
from repro.experiments.fatigue_learning.subbands import example_bands
from repro.plotting.core import _axes_param
from repro.plotting.fatigue_learning._common import _check_axes

_BAND_TITLES = {-1: "raw sEMG (mean removed)", 0: "band 0-10 Hz", 1: "band 10-50 Hz", 2: "band 50-100 Hz"}


def _sources(table, columns: set, name: str) -> list:
    if not isinstance(table, pd.DataFrame) or table.empty:
        raise TypeError(f"{name} must be a non-empty DataFrame")
    missing = sorted(columns - set(table.columns))
    if missing:
        raise ValueError(f"{name} lacks the column(s) {missing}")
    return list(dict.fromkeys(table.source))


@validate_params(
    {
        "axes": _axes_param(4),
        "bands": Instance(pd.DataFrame, example=lambda: example_bands([_example_signal()])),
    }
)
def draw_subbands(axes, bands: pd.DataFrame) -> pd.DataFrame:
    """Paper 1, Fig. 1: raw segment, subbands, DESA-1 envelope and the segment's AIE.

    One column of axes per source.

    Parameters
    ----------
    axes : array_like of matplotlib.axes.Axes
        A 4 x n grid (rows: raw, bands 0-2; one column per source of ``bands``).
    bands : pandas.DataFrame
        :func:`repro.experiments.fatigue_learning.example_bands` (one or more sources).

    Returns
    -------
    pandas.DataFrame
        ``bands``: every row is drawn.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import example_bands, example_signals
    >>> bands = example_bands(example_signals("synthetic", quick=True))   # 2 s of synthetic sEMG
    >>> list(draw_subbands(Figure().subplots(4, 1), bands).columns)
    ['source', 'band', 't_s', 'x_counts', 'envelope_counts', 'aie_counts']
    """
    sources = _sources(bands, {"source", "band", "t_s", "x_counts", "envelope_counts", "aie_counts"}, "bands")
    grid = np.reshape(np.array(_check_axes(axes, 4 * len(sources)), dtype=object), (4, len(sources)))
    for col, source in enumerate(sources):
        panel = bands[bands.source == source]
        for row, band in enumerate([-1, 0, 1, 2]):
            ax = grid[row, col]
            p = panel[panel.band == band]
            ax.plot(p.t_s, p.x_counts, color="tab:blue", lw=0.8)
            if band >= 0:
                aie = p.aie_counts.iloc[0]
                ax.plot(p.t_s, p.envelope_counts, color="m", ls="--", lw=1, label="envelope (DESA-1)")
                ax.axhline(aie, color="g", ls="-.", lw=1.4, label=f"AIE of this 2 s = {aie:.2f}")
                ax.legend(loc="upper right", ncol=2)
                # y range from the signal and the envelope's 99th percentile: rare DESA spikes run off-axis
                top = 1.35 * max(p.x_counts.abs().max(), np.nanpercentile(p.envelope_counts, 99))
                ax.set_ylim(-top, top)
            ax.set_title(f"{source}: {_BAND_TITLES[band]}")
            ax.set_ylabel("counts")
    for ax in grid[-1]:
        ax.set_xlabel("time (s)")
    return bands


@validate_params(
    {
        "axes": _axes_param(3),
        "freqs": Instance(pd.DataFrame, example=lambda: example_frequencies([_example_signal()])),
        "fs": RATE_HZ,
    }
)
def draw_frequency(axes, freqs: pd.DataFrame, fs: float = 200.0) -> pd.DataFrame:
    """Paper 1, Fig. 2: instantaneous frequency (DESA-1, Hilbert) and the segment's AIF per subband.

    Parameters
    ----------
    axes : array_like of matplotlib.axes.Axes
        A 3 x n grid (rows: bands 0-2; one column per source of ``freqs``).
    freqs : pandas.DataFrame
        :func:`repro.experiments.fatigue_learning.example_frequencies`.
    fs : float, default 200.0
        Sampling rate, Hz (the shaded band limits and the y range).

    Returns
    -------
    pandas.DataFrame
        ``freqs``: every row is drawn.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import example_frequencies, example_signals
    >>> freqs = example_frequencies(example_signals("synthetic", quick=True))
    >>> list(draw_frequency(Figure().subplots(3, 1), freqs).columns[3:6])
    ['f_desa1_hz', 'f_hilbert_hz', 'aif_hz']
    """
    columns = {"source", "band", "t_s", "f_desa1_hz", "f_hilbert_hz", "aif_hz", "invalid_fraction"}
    sources = _sources(freqs, columns, "freqs")
    grid = np.reshape(np.array(_check_axes(axes, 3 * len(sources)), dtype=object), (3, len(sources)))
    limits = band_limits(fs)
    for col, source in enumerate(sources):
        panel = freqs[freqs.source == source]
        for b in range(3):
            ax = grid[b, col]
            p = panel[panel.band == b]
            lo, hi = limits[b]
            aif = p.aif_hz.iloc[0]
            ax.axhspan(lo, hi, color="0.93", lw=0)
            ax.plot(p.t_s, p.f_hilbert_hz, color="0.6", lw=0.7, label="Hilbert")
            ax.plot(p.t_s, p.f_desa1_hz, color="tab:blue", lw=0.9, label="DESA-1")
            ax.axhline(aif, color="g", ls="-.", lw=1.4, label=f"AIF of this 2 s = {aif:.2f} Hz")
            ax.set_ylim(-5, fs / 2 + 5)
            ax.set_title(f"{source}: band {lo:g}-{hi:g} Hz ({100 * p.invalid_fraction.iloc[0]:.0f} % masked)")
            ax.set_ylabel("frequency (Hz)")
            ax.legend(loc="upper right", ncol=3)
    for ax in grid[-1]:
        ax.set_xlabel("time (s)")
    return freqs
