"""Raw EMG of paper 2's synthetic person: band-limited noise modulated by a true activation.

1500 Hz Gaussian noise band-limited to 30-450 Hz, amplitude-modulated by an activation profile, in
mV, scaled so that the expected linear envelope (the paper's chain, :func:`repro.emg.linear_envelope`)
of a steady contraction at activation A is ``A * MVC``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal

from repro._checks import (
    as_float_array,
    as_positive_float,
    as_unit_interval,
    check_max_abs,
    check_sampling_rate,
)
from repro.emg.envelope import MAX_ABS_SAMPLE
from repro.synthetic.human._common import _rng
from repro.synthetic.human.muscles import muscle_preset

__all__ = ["EmgRecording", "synthesize_emg", "hold_profile"]


_BAND_HZ = (30.0, 450.0)


def _noise_scale(fs: float, band_sos: np.ndarray, highpass_hz: float = 20.0, order: int = 2) -> float:
    """Gain making E|highpass(bandpass(w))| = 1 for unit white Gaussian w (the envelope's mean)."""
    hp = signal.butter(order, highpass_hz, btype="highpass", fs=fs, output="sos")
    w, h1 = signal.sosfreqz(band_sos, worN=1 << 15, fs=fs)
    _, h2 = signal.sosfreqz(hp, worN=1 << 15, fs=fs)
    var = np.trapezoid(np.abs(h1 * h2) ** 2, w) * 2.0 / fs  # one-sided integral of a unit PSD
    return 1.0 / (np.sqrt(2.0 / np.pi) * np.sqrt(var))


@dataclass(frozen=True)
class EmgRecording:
    """Synthetic EMG and its truth.

    Attributes
    ----------
    fs : sampling rate, Hz.
    emg : (samples,) or (samples, channels) raw EMG, mV.
    activation : same shape, the true activation in [0, 1] that modulates it.
    mvc : scalar or (channels,) the muscles' MVC, mV (expected envelope at activation 1).
    muscles : tuple of muscle names, one per channel.

    Examples
    --------
    >>> from repro.synthetic.human import hold_profile, synthesize_emg
    >>> rec = synthesize_emg(hold_profile([(1.0, 0.0), (1.0, 0.5)]), muscle="triceps", seed=0)
    >>> rec.fs, rec.emg.shape, rec.mvc, rec.muscles, round(float(rec.t[-1]), 4)
    (1500.0, (3000,), 0.17, ('triceps',), 1.9993)
    """

    fs: float
    emg: np.ndarray
    activation: np.ndarray
    mvc: object
    muscles: tuple

    @property
    def t(self) -> np.ndarray:
        """(samples,) time of each sample, s."""
        return np.arange(self.emg.shape[0]) / self.fs


def synthesize_emg(
    activation, fs=1500.0, muscle="triceps", *, mvc=None, seed=0, noise_mv=0.0
) -> EmgRecording:
    """Raw EMG for an activation profile: band-limited noise modulated by activation (mV).

    ``emg = mvc * A(t) * n(t) + noise``, with ``n`` Gaussian noise band-limited to 30-450 Hz and
    scaled so that the paper's envelope of a steady contraction at activation A has mean ``A * mvc``.

    Parameters
    ----------
    activation : array_like, shape (samples,) or (samples, channels)
        True activation in [0, 1], sampled at ``fs``.
    fs : float, default 1500.0
        Sampling rate, Hz (paper: 1500 Hz); its Nyquist frequency must exceed 450 Hz.
    muscle : str or sequence of str, default "triceps"
        A muscle name of :data:`MUSCLES`, or one name per channel.
    mvc : float or array_like, optional
        Override the preset MVC, mV (scalar or one per channel).
    seed : int, default 0
        Random seed.
    noise_mv : float, default 0.0
        Standard deviation of additive white sensor noise, mV.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import linear_envelope
    >>> from repro.synthetic.human import hold_profile, synthesize_emg
    >>> a = hold_profile([(1.0, 0.0), (5.0, 0.6)], fs=1500.0)
    >>> rec = synthesize_emg(a, 1500.0, "latissimus_dorsi", seed=7)
    >>> env = linear_envelope(rec.emg, 1500.0)
    >>> print(f"steady envelope {env[4 * 1500:].mean():.4f} mV, A * MVC = {0.6 * 0.09:.4f} mV")
    steady envelope 0.0550 mV, A * MVC = 0.0540 mV
    >>> synthesize_emg(a, 500.0)
    Traceback (most recent call last):
        ...
    ValueError: fs=500 Hz is too low: its Nyquist frequency 250 Hz must exceed 450 Hz
    """
    fs = check_sampling_rate(fs, "fs", above_hz=_BAND_HZ[1])
    a = as_float_array(activation, "activation", ndim=(1, 2))
    if np.any(a < 0) or np.any(a > 1):
        raise ValueError("activation must lie in [0, 1]")
    a2 = a[:, None] if a.ndim == 1 else a
    k = a2.shape[1]
    names = (muscle,) if isinstance(muscle, str) else tuple(muscle)
    if len(names) != k:
        raise ValueError(f"{len(names)} muscle name(s) for {k} activation channel(s)")
    presets = [muscle_preset(nm) for nm in names]
    if mvc is None:
        mvc = np.array([p.mvc for p in presets])
    else:
        mvc = np.broadcast_to(as_float_array(mvc, "mvc", ndim=(0, 1)), (k,)).astype(float)
        if np.any(mvc <= 0):
            raise ValueError(f"mvc must be > 0, got {mvc!r}")
        # the carrier's peaks are a few times mvc: keep the EMG inside what the envelope accepts
        check_max_abs(mvc, "mvc", MAX_ABS_SAMPLE / 100.0)
    noise_mv = as_positive_float(noise_mv, "noise_mv", allow_zero=True)
    rng = _rng(seed, "emg", *[p.name for p in presets])
    band = signal.butter(4, _BAND_HZ, btype="bandpass", fs=fs, output="sos")
    n = signal.sosfilt(band, rng.standard_normal(a2.shape), axis=0) * _noise_scale(fs, band)
    emg = mvc * a2 * n
    if noise_mv > 0:
        emg = emg + rng.normal(0.0, noise_mv, emg.shape)
    if a.ndim == 1:
        return EmgRecording(fs, emg[:, 0], a.copy(), float(mvc[0]), (presets[0].name,))
    return EmgRecording(fs, emg, a.copy(), mvc, tuple(p.name for p in presets))


def hold_profile(segments, fs=1500.0, ramp_s=0.3) -> np.ndarray:
    """Piecewise-constant activation with cosine ramps between levels.

    Parameters
    ----------
    segments : sequence of (float, float)
        ``(duration_s, level)`` pairs; level in [0, 1].  The profile starts at the first level; each
        change ramps over ``ramp_s`` at the start of the new segment.
    fs : float, default 1500.0
        Sampling rate, Hz.
    ramp_s : float, default 0.3
        Ramp duration, s (0: steps).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.human import hold_profile
    >>> a = hold_profile([(0.5, 0.0), (0.5, 1.0)], fs=10.0, ramp_s=0.2)
    >>> a
    array([0. , 0. , 0. , 0. , 0. , 0. , 0.5, 1. , 1. , 1. ])
    """
    fs = check_sampling_rate(fs, "fs")
    ramp_s = as_positive_float(ramp_s, "ramp_s", allow_zero=True)
    durs, levels = [], []
    for i, item in enumerate(segments):
        try:
            d, lv = item
        except (TypeError, ValueError):
            raise TypeError(f"segments[{i}] must be a (duration_s, level) pair, got {item!r}") from None
        durs.append(as_positive_float(d, f"segments[{i}] duration"))
        levels.append(as_unit_interval(lv, f"segments[{i}] level"))
    if not durs:
        raise ValueError("segments must not be empty")
    n = int(round(sum(durs) * fs))
    t = np.arange(n) / fs
    bounds = np.cumsum([0.0] + durs)
    seg = np.clip(np.searchsorted(bounds, t, side="right") - 1, 0, len(durs) - 1)
    lv = np.asarray(levels)
    out = lv[seg].copy()
    if ramp_s > 0:
        for i in range(1, len(durs)):
            inside = (t >= bounds[i]) & (t < bounds[i] + min(ramp_s, durs[i]))
            w = 0.5 - 0.5 * np.cos(np.pi * (t[inside] - bounds[i]) / ramp_s)
            out[inside] = lv[i - 1] + (lv[i] - lv[i - 1]) * w
    return out
