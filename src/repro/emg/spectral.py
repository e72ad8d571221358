"""Spectral fatigue indices of sEMG: the median and mean frequency over sliding windows.

The classic fatigue markers (the spectrum shifts to lower frequencies as a muscle fatigues) that
paper 1 compares its AIF against: Welch spectra (``scipy.signal.welch``) of each window, and the
frequency that halves the power (median) or its power-weighted mean.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal

from repro import limits
from repro._checks import (
    as_float_array,
    as_int,
    signal_and_rate,
)
from repro._constraints import (
    DURATION_S,
    RATE_HZ,
    SIGNAL,
    Interval,
    validate_params,
)
from repro.emg.features import _window_length

__all__ = ["SpectralTrack", "median_frequency", "mean_frequency"]

_SPECTRAL = {
    "x": SIGNAL,
    "fs": [RATE_HZ, None],
    "window_s": DURATION_S,
    "step_s": [DURATION_S, None],
    "nperseg": [Interval(int, 2, limits.MAX_SAMPLES), None],
}


@dataclass(frozen=True)
class SpectralTrack:
    """A spectral statistic per window.

    Attributes
    ----------
    t_start : (n_windows,) window start times, s.
    frequency : (n_windows,) for a 1-D signal or (n_windows, channels), Hz.
    statistic : "median" or "mean".

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import median_frequency
    >>> x = np.random.default_rng(1).standard_normal((2000, 3))
    >>> track = median_frequency(x, fs=1000.0, window_s=0.5)
    >>> track.statistic, track.t_start.shape, track.frequency.shape
    ('median', (4,), (4, 3))
    """

    t_start: np.ndarray
    frequency: np.ndarray
    statistic: str


def _window_spectra(x, fs, window_s, step_s, nperseg):
    x, fs = signal_and_rate(x, fs)
    x = as_float_array(x, "x", ndim=(1, 2), min_samples=1)
    one_d = x.ndim == 1
    x2 = x.reshape(x.shape[0], -1)
    length = _window_length(window_s, fs, x2.shape[0])
    step = length if step_s is None else _window_length(step_s, fs, x2.shape[0], "step_s")
    seg = min(256, length) if nperseg is None else as_int(nperseg, "nperseg", minimum=8)
    if seg > length:
        raise ValueError(f"nperseg={seg} exceeds the window length ({length} samples)")
    # (n_windows, channels, window) view: one Welch call estimates every window of every channel
    windows = np.lib.stride_tricks.sliding_window_view(x2, length, axis=0)[::step]
    f, pxx = signal.welch(windows, fs=fs, nperseg=seg, axis=-1)
    total = pxx.sum(axis=-1)
    if np.any(total <= 0):
        w, c = np.argwhere(total <= 0)[0]
        raise ValueError(
            f"x has no power in window {w} (t = {w * step / fs:g} s) of channel {c}: "
            "its median/mean frequency is undefined"
        )
    t_start = np.arange(windows.shape[0]) * step / fs
    return one_d, f, pxx, total, t_start


@validate_params(_SPECTRAL)
def median_frequency(
    x, fs=None, window_s: float = 1.0, step_s: float | None = None, nperseg: int | None = None
) -> SpectralTrack:
    """Median frequency of the power spectrum in each window (half the power lies below it).

    The Welch spectrum (``scipy.signal.welch``, Hann, 50 % overlap, mean removed) of every window
    of every channel is computed in one vectorised call; the median frequency interpolates the
    cumulative power linearly between frequency bins.  Muscle fatigue lowers it (De Luca 1984).

    Parameters
    ----------
    x : (samples,) or (samples, channels), or a recording (``.emg``, ``.fs``).
    fs : sampling rate, Hz (taken from a recording when omitted).
    window_s : window length, s.
    step_s : hop between window starts, s (default: ``window_s``, non-overlapping).
    nperseg : Welch segment length in samples (default: min(256, window)).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import median_frequency
    >>> t = np.arange(2000) / 1000.0
    >>> x = np.sin(2 * np.pi * 80 * t) + 0.01 * np.random.default_rng(2).standard_normal(t.size)
    >>> track = median_frequency(x, fs=1000.0, window_s=0.5)
    >>> print(track.t_start, np.round(track.frequency))
    [0.  0.5 1.  1.5] [78. 78. 78. 78.]
    """
    one_d, f, pxx, total, t_start = _window_spectra(x, fs, window_s, step_s, nperseg)
    cum = np.cumsum(pxx, axis=-1)
    half = total[..., None] / 2.0
    k = np.argmax(cum >= half, axis=-1)  # first bin where half the power is reached
    k_prev = np.maximum(k - 1, 0)
    c_hi = np.take_along_axis(cum, k[..., None], axis=-1)[..., 0]
    c_lo = np.where(k > 0, np.take_along_axis(cum, k_prev[..., None], axis=-1)[..., 0], 0.0)
    f_lo = np.where(k > 0, f[k_prev], f[0])
    frac = (half[..., 0] - c_lo) / np.where(c_hi > c_lo, c_hi - c_lo, 1.0)
    med = f_lo + frac * (f[k] - f_lo)
    return SpectralTrack(t_start=t_start, frequency=med[:, 0] if one_d else med, statistic="median")


@validate_params(_SPECTRAL)
def mean_frequency(
    x, fs=None, window_s: float = 1.0, step_s: float | None = None, nperseg: int | None = None
) -> SpectralTrack:
    """Mean (centroid) frequency sum(f P(f)) / sum(P(f)) of the Welch spectrum in each window.

    One vectorised ``scipy.signal.welch`` call over all windows and channels; parameters as in
    :func:`median_frequency`.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import mean_frequency
    >>> t = np.arange(2000) / 1000.0
    >>> x = np.sin(2 * np.pi * 50 * t) + np.sin(2 * np.pi * 150 * t)
    >>> print(np.round(mean_frequency(x, fs=1000.0, window_s=1.0).frequency))
    [100. 100.]
    """
    one_d, f, pxx, total, t_start = _window_spectra(x, fs, window_s, step_s, nperseg)
    mnf = (pxx * f).sum(axis=-1) / total
    return SpectralTrack(t_start=t_start, frequency=mnf[:, 0] if one_d else mnf, statistic="mean")
