"""Paper 1 sEMG fatigue features (subbands, energy separation, AIE/AIF, median/mean frequency).

Wang et al., Sec. 2: the sEMG of each channel is split into three subbands (< 10 Hz, 10-50 Hz,
> 50 Hz at the MYO's 200 Hz); each subband is modelled as one AM-FM component (Eq. 1)

    x(n) = A(n) cos(Theta(n)) + eta(n),   Omega(n) = Theta(n) - Theta(n - 1)  [rad/sample],

whose instantaneous amplitude A(n) and frequency f(n) = Omega(n) fs / (2 pi) are estimated by the
energy separation algorithms of Maragos, Kaiser & Quatieri (1993, IEEE Trans. Signal Process. 41(10)),
built on the Teager-Kaiser energy Psi[x](n) = x(n)^2 - x(n-1) x(n+1).  Their means over short
windows are the paper's AIE (average instantaneous amplitude, "envelope") and AIF (average
instantaneous frequency, "dominant frequency").

Invalid samples.  DESA needs Psi[x](n) > 0 and an arccos argument strictly inside (-1, 1); on noisy
or broadband data both fail on a fraction of samples (9-32 % of samples of real MYO subbands).  We
never clip such samples into Omega = 0 or pi: they are masked (``valid`` False, amplitude and
frequency NaN), window means use the valid samples only, and every window reports its
``invalid_fraction``.

Arrays are shaped (samples,) or (samples, channels); the sampling rate ``fs`` (Hz) is always explicit.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pandas as pd
from scipy import signal

from repro._checks import (
    as_float_array,
    as_float_sequence,
    as_int,
    as_positive_float,
    check_sampling_rate,
    signal_and_rate,
)
from repro._constraints import (
    DURATION_S,
    EDGES_HZ,
    FILTER_ORDER,
    RATE_HZ,
    SIGNAL,
    Options,
    validate_params,
)

__all__ = [
    "AmFm",
    "subbands",
    "band_limits",
    "teager_kaiser",
    "energy_separation",
    "hilbert_am_fm",
    "aie_aif",
]

_METHODS = ("desa1", "desa2", "hilbert")


# --------------------------------------------------------------------------------------------
# subbands
# --------------------------------------------------------------------------------------------


def _check_edges(edges, fs: float) -> tuple[float, ...]:
    values = as_float_sequence(edges, "edges")
    if values[0] <= 0 or any(b <= a for a, b in zip(values, values[1:])):
        raise ValueError(f"edges must be positive, finite and strictly increasing (Hz), got {edges!r}")
    check_sampling_rate(fs, "fs", above_hz=values[-1], above_name="the last band edge in edges")
    # a Butterworth design needs its cut-offs well above 0 in units of Nyquist (else singular)
    if values[0] / (fs / 2.0) < 1e-6:
        raise ValueError(
            f"fs={fs:g} Hz is too high for the band edge edges[0]={values[0]:g} Hz (below 1e-6 of Nyquist)"
        )
    return values


@validate_params({"fs": RATE_HZ, "edges": EDGES_HZ})
def band_limits(fs, edges=(10.0, 50.0)) -> list[tuple[float, float]]:
    """The (low, high) limits in Hz of each band of :func:`subbands`: [0, e1), [e1, e2), ..., [ek, fs/2].

    Paper 1, Sec. 2 (bands < 10, 10-50, > 50 Hz at 200 Hz).

    Parameters
    ----------
    fs : sampling rate, Hz.
    edges : increasing band edges, Hz, below fs / 2.

    Examples
    --------
    >>> from repro.emg import band_limits
    >>> band_limits(200.0)
    [(0.0, 10.0), (10.0, 50.0), (50.0, 100.0)]
    """
    fs = check_sampling_rate(fs)
    e = _check_edges(edges, fs)
    bounds = (0.0, *e, fs / 2.0)
    return [(bounds[i], bounds[i + 1]) for i in range(len(bounds) - 1)]


@lru_cache(maxsize=64)
def _band_filters(fs: float, edges: tuple[float, ...], order: int) -> tuple[np.ndarray, ...]:
    # Designed once per (rate, edges, order): a session filters 30 trials with the same bank.
    sos = [signal.butter(order, edges[0], btype="lowpass", fs=fs, output="sos")]
    for lo, hi in zip(edges, edges[1:]):
        sos.append(signal.butter(order, [lo, hi], btype="bandpass", fs=fs, output="sos"))
    sos.append(signal.butter(order, edges[-1], btype="highpass", fs=fs, output="sos"))
    return tuple(sos)  # shared between calls: callers only read them


def _padlen(sos: np.ndarray) -> int:
    # scipy.signal.sosfiltfilt's default padding, so we can reject short signals with a clear message
    return 3 * (2 * len(sos) + 1 - min(int((sos[:, 2] == 0).sum()), int((sos[:, 5] == 0).sum())))


@validate_params(
    {
        "x": SIGNAL,
        "fs": [RATE_HZ, None],
        "edges": EDGES_HZ,
        "order": FILTER_ORDER,
    }
)
def subbands(x, fs=None, edges=(10.0, 50.0), order: int = 4) -> np.ndarray:
    """Split ``x`` into frequency subbands with zero-phase Butterworth filters (paper 1, Sec. 2).

    Bands are [0, edges[0]) (low-pass), [edges[i], edges[i+1]) (band-pass) and [edges[-1], fs/2]
    (high-pass): with the defaults at 200 Hz the paper's < 10 Hz, 10-50 Hz and > 50 Hz.  Each
    filter is a Butterworth of ``order`` in second-order sections, run forward and backward
    (``scipy.signal.sosfiltfilt``), so the bands are not delayed against each other.

    Parameters
    ----------
    x : array_like or Recording
        (samples,) or (samples, channels) signal, or a recording (``.emg``, ``.fs``).
    fs : float, optional
        Sampling rate, Hz; its Nyquist frequency must exceed the last edge (taken from a recording
        when omitted).
    edges : sequence of float, default (10.0, 50.0)
        Increasing band edges, Hz.
    order : int, default 4
        Butterworth order of each filter (a band-pass has twice as many poles).

    Returns
    -------
    (n_bands, *x.shape) array, band 0 the lowest: ``low, mid, high = subbands(x, fs)``.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import subbands
    >>> t = np.arange(400) / 200.0
    >>> x = np.sin(2 * np.pi * 5 * t) + np.sin(2 * np.pi * 30 * t) + np.sin(2 * np.pi * 70 * t)
    >>> low, mid, high = subbands(x, fs=200.0)
    >>> low.shape
    (400,)
    >>> print(np.round([b[100:300].std() * np.sqrt(2) for b in (low, mid, high)], 2))
    [1. 1. 1.]
    """
    x, fs = signal_and_rate(x, fs)
    e = _check_edges(edges, fs)
    order = as_int(order, "order", minimum=1)
    x = as_float_array(x, "x", ndim=(1, 2), min_samples=1)
    filters = _band_filters(fs, e, order)
    need = max(_padlen(s) for s in filters) + 1
    if x.shape[0] < need:
        raise ValueError(
            f"x has {x.shape[0]} samples, shorter than the filters' padding: "
            f"need at least {need} samples ({need / fs:.3g} s at fs={fs:g} Hz)"
        )
    return np.stack([signal.sosfiltfilt(s, x, axis=0) for s in filters])


# --------------------------------------------------------------------------------------------
# energy operator and energy separation
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class AmFm:
    """Instantaneous amplitude and frequency of a signal, shaped like the signal.

    Attributes
    ----------
    amplitude : instantaneous amplitude A(n), in the signal's units; NaN where not ``valid``.
    frequency : instantaneous frequency, Hz; NaN where not ``valid``.
    valid : bool mask of the samples where the estimator is defined (see the module docstring).
    method : "desa1", "desa2" or "hilbert".
    fs : sampling rate, Hz.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import energy_separation
    >>> x = 2.0 * np.cos(2 * np.pi * 30 * np.arange(200) / 200.0)
    >>> am = energy_separation(x, fs=200.0)
    >>> print(f"{np.nanmedian(am.amplitude):.3f} {np.nanmedian(am.frequency):.3f} Hz, {am.method}")
    2.000 30.000 Hz, desa1
    >>> print(f"invalid: {am.invalid_fraction:.3f}")
    invalid: 0.020
    """

    amplitude: np.ndarray
    frequency: np.ndarray
    valid: np.ndarray
    method: str
    fs: float

    @property
    def invalid_fraction(self) -> float:
        """Fraction of samples that are masked (0 when every sample is valid)."""
        return float(1.0 - np.count_nonzero(self.valid) / self.valid.size)


@validate_params({"x": SIGNAL})
def teager_kaiser(x) -> np.ndarray:
    """Teager-Kaiser energy Psi[x](n) = x(n)^2 - x(n-1) x(n+1) (Kaiser 1990; Maragos et al. 1993).

    For A cos(Omega n + phi) it equals A^2 sin^2(Omega) exactly.  The first and last samples,
    where the operator needs a missing neighbour, repeat their neighbour's value.

    Parameters
    ----------
    x : (samples,) or (samples, channels), at least 3 samples, or a recording (``.emg``, ``.fs``).

    Returns
    -------
    array shaped like ``x``.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import teager_kaiser
    >>> x = 2.0 * np.cos(0.3 * np.arange(50))
    >>> psi = teager_kaiser(x)
    >>> print(f"{psi[25]:.4f} = A^2 sin^2(Omega) = {4 * np.sin(0.3) ** 2:.4f}")
    0.3493 = A^2 sin^2(Omega) = 0.3493
    """
    if hasattr(x, "emg") and hasattr(x, "fs"):
        x, _ = signal_and_rate(x, None)
    x = as_float_array(x, "x", ndim=(1, 2), min_samples=3)
    psi = np.empty_like(x)
    psi[1:-1] = x[1:-1] ** 2 - x[:-2] * x[2:]
    psi[0] = psi[1]
    psi[-1] = psi[-2]
    return psi


def _psi_interior(x: np.ndarray) -> np.ndarray:
    """Psi at samples 1..N-2 (length N-2 along axis 0)."""
    return x[1:-1] ** 2 - x[:-2] * x[2:]


@validate_params({"x": SIGNAL, "fs": [RATE_HZ, None], "method": Options(("desa1", "desa2"))})
def energy_separation(x, fs=None, method: str = "desa1") -> AmFm:
    """Instantaneous amplitude and frequency by the discrete energy separation algorithm.

    Paper 1, Eq. (1): ``x(n) = A(n) cos(Theta(n))``; the estimators are those of Maragos, Kaiser &
    Quatieri (1993).  DESA-1, with the backward difference y(n) = x(n) - x(n-1):

        G(n) = 1 - (Psi[y](n) + Psi[y](n+1)) / (4 Psi[x](n)),
        Omega(n) = arccos G(n),   abs(A(n)) = sqrt(Psi[x](n) / (1 - G(n)^2));

    exact for a pure tone at any Omega in (0, pi), i.e. up to fs/2.
    DESA-2, with the symmetric difference z(n) = x(n+1) - x(n-1):

        Omega(n) = arccos(1 - Psi[z](n) / (2 Psi[x](n))) / 2,   abs(A(n)) = 2 Psi[x](n) / sqrt(Psi[z](n));

    exact only below fs/4: at 200 Hz a 70 Hz tone reads 30 Hz, so DESA-2 cannot measure the
    > 50 Hz band of the MYO.

    Masking rule: a sample is valid when Psi[x](n) > 0 and the arccos argument lies strictly inside
    (-1, 1) for DESA-1 (both Psi[z](n) > 0 and the argument >= -1 for DESA-2), and when the operator's
    neighbours exist (DESA-1/2 need two samples on each side: the first two and the last two or
    three samples are invalid).  Invalid samples are NaN in ``amplitude`` and ``frequency``.

    Parameters
    ----------
    x : array_like or Recording
        (samples,) or (samples, channels) narrow-band signal (e.g. one output of :func:`subbands`),
        at least 5 samples; or a recording (``.emg``, ``.fs``).
    fs : float, optional
        Sampling rate, Hz (taken from a recording when omitted).
    method : {"desa1", "desa2"}, default "desa1"
        The energy separation algorithm.

    Returns
    -------
    :class:`AmFm` with arrays shaped like ``x``.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import energy_separation
    >>> t = np.arange(400) / 200.0
    >>> x = 0.5 * np.cos(2 * np.pi * 70 * t)
    >>> am = energy_separation(x, fs=200.0, method="desa1")
    >>> print(f"A = {np.nanmedian(am.amplitude):.3f}, f = {np.nanmedian(am.frequency):.2f} Hz")
    A = 0.500, f = 70.00 Hz
    >>> desa2 = energy_separation(x, fs=200.0, method="desa2")
    >>> print(f"DESA-2 above fs/4: f = {np.nanmedian(desa2.frequency):.2f} Hz")
    DESA-2 above fs/4: f = 30.00 Hz
    """
    x, fs = signal_and_rate(x, fs)
    if not isinstance(method, str) or method not in ("desa1", "desa2"):
        raise ValueError(f"method must be 'desa1' or 'desa2', got {method!r}")
    x = as_float_array(x, "x", ndim=(1, 2), min_samples=5)
    n = x.shape[0]
    psi_x = np.full(x.shape, np.nan)
    psi_x[1:-1] = _psi_interior(x)
    with np.errstate(divide="ignore", invalid="ignore"):
        if method == "desa1":
            y = np.diff(x, axis=0)  # y[k] = x(k+1) - x(k), i.e. y(n) at n = k + 1
            psi_y = _psi_interior(y)  # Psi[y](n) for n = 2..N-2
            s = np.full(x.shape, np.nan)
            s[2 : n - 2] = psi_y[:-1] + psi_y[1:]  # Psi[y](n) + Psi[y](n+1), n = 2..N-3
            cos_arg = 1.0 - s / (4.0 * psi_x)
            valid = (psi_x > 0) & (np.abs(cos_arg) < 1.0)
            omega = np.where(valid, np.arccos(np.where(valid, cos_arg, 0.0)), np.nan)
            amp = np.where(valid, np.sqrt(psi_x / (1.0 - cos_arg**2)), np.nan)
        else:
            z = np.full(x.shape, np.nan)
            z[1:-1] = x[2:] - x[:-2]
            psi_z = np.full(x.shape, np.nan)
            psi_z[2:-2] = _psi_interior(z[1:-1])
            cos_arg = 1.0 - psi_z / (2.0 * psi_x)
            valid = (psi_x > 0) & (psi_z > 0) & (cos_arg >= -1.0)
            omega = np.where(valid, 0.5 * np.arccos(np.where(valid, cos_arg, 0.0)), np.nan)
            amp = np.where(valid, 2.0 * psi_x / np.sqrt(np.where(valid, psi_z, 1.0)), np.nan)
    valid = valid & np.isfinite(amp)
    amp = np.where(valid, amp, np.nan)
    freq = np.where(valid, omega * fs / (2.0 * np.pi), np.nan)
    return AmFm(amplitude=amp, frequency=freq, valid=valid, method=method, fs=fs)


@validate_params({"x": SIGNAL, "fs": [RATE_HZ, None]})
def hilbert_am_fm(x, fs=None) -> AmFm:
    """Instantaneous amplitude and frequency from the analytic signal (the alternative estimator).

    ``A(n) = abs(x(n) + j H{x}(n))`` and ``f(n) = (fs / 2 pi) dphi/dn``, with the unwrapped phase
    phi of the analytic signal (``scipy.signal.hilbert``) differentiated by central differences
    (``numpy.gradient``).  Every sample is valid; f(n) can be negative where the phase runs backwards
    (broadband noise), which is a property of the estimator, not an error.

    Parameters
    ----------
    x : (samples,) or (samples, channels), at least 3 samples, or a recording (``.emg``, ``.fs``).
    fs : sampling rate, Hz (taken from a recording when omitted).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import hilbert_am_fm
    >>> t = np.arange(400) / 200.0
    >>> am = hilbert_am_fm(1.5 * np.cos(2 * np.pi * 20 * t), fs=200.0)
    >>> print(f"A = {np.median(am.amplitude):.3f}, f = {np.median(am.frequency):.2f} Hz, valid: {am.valid.all()}")
    A = 1.500, f = 20.00 Hz, valid: True
    """
    x, fs = signal_and_rate(x, fs)
    x = as_float_array(x, "x", ndim=(1, 2), min_samples=3)
    analytic = signal.hilbert(x, axis=0)
    phase = np.unwrap(np.angle(analytic), axis=0)
    freq = np.gradient(phase, axis=0) * fs / (2.0 * np.pi)
    return AmFm(
        amplitude=np.abs(analytic),
        frequency=freq,
        valid=np.ones(x.shape, dtype=bool),
        method="hilbert",
        fs=fs,
    )


def _estimate(x: np.ndarray, fs: float, method: str) -> AmFm:
    if method == "hilbert":
        return hilbert_am_fm(x, fs)
    return energy_separation(x, fs, method)


# --------------------------------------------------------------------------------------------
# windowed features
# --------------------------------------------------------------------------------------------


def _window_length(window_s, fs: float, n: int, name: str = "window_s") -> int:
    window_s = as_positive_float(window_s, name)
    samples = window_s * fs
    if samples >= n + 0.5:  # round(samples) > n, without overflowing on a huge window
        raise ValueError(
            f"x has {n} samples ({n / fs:.3g} s at fs={fs:g} Hz), shorter than one window "
            f"({name}={window_s:g} s)"
        )
    length = int(round(samples))
    if length < 5:
        raise ValueError(f"{name}={window_s:g} s is only {length} samples at fs={fs:g} Hz; need >= 5")
    if length > n:
        raise ValueError(
            f"x has {n} samples ({n / fs:.3g} s at fs={fs:g} Hz), shorter than one window "
            f"({name}={window_s:g} s = {length} samples)"
        )
    return length


@validate_params(
    {
        "x": SIGNAL,
        "fs": [RATE_HZ, None],
        "window_s": DURATION_S,
        "method": Options(_METHODS),
        "edges": EDGES_HZ,
        "order": FILTER_ORDER,
    }
)
def aie_aif(
    x, fs=None, window_s: float = 2.0, method: str = "desa1", edges=(10.0, 50.0), order: int = 4
) -> pd.DataFrame:
    """Average instantaneous amplitude (AIE) and frequency (AIF) per window, band and channel.

    Paper 1, Sec. 2 and 5.3: subbands (:func:`subbands`), their instantaneous amplitude and
    frequency (:func:`energy_separation`, or :func:`hilbert_am_fm` with ``method="hilbert"``), and
    the means over consecutive non-overlapping windows of ``window_s`` (the paper: 2 s).  Means use
    the valid samples only; a window without one valid sample has NaN ``aie``/``aif`` and
    ``invalid_fraction`` 1.  Each channel's mean is removed first: the MYO's DC offset (about -0.7
    counts) is not muscle activity and would otherwise sit in the [0, 10) Hz band.  A trailing
    partial window is dropped.

    Parameters
    ----------
    x : array_like or Recording
        (samples,) or (samples, channels) sEMG, or a recording (``.emg``, ``.fs``, e.g.
        ``repro.io.MyoRecording``).
    fs : float, optional
        Sampling rate, Hz (MYO: 200); taken from a recording when omitted.
    window_s : float, default 2.0
        Window length, s (the paper: 2 s).
    method : {"desa1", "desa2", "hilbert"}, default "desa1"
        Estimator of the instantaneous amplitude and frequency.
    edges : sequence of float, default (10.0, 50.0)
        Band edges, Hz, as in :func:`subbands`.
    order : int, default 4
        Butterworth order of each band filter, as in :func:`subbands`.

    Returns
    -------
    DataFrame with one row per (window, band, channel): ``t_start`` (s, from the first sample),
    ``band`` (0, 1, 2 from low to high), ``channel`` (0-based column of ``x``), ``aie``, ``aif`` (Hz),
    ``invalid_fraction``.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import aie_aif
    >>> rng = np.random.default_rng(0)
    >>> x = rng.normal(0.0, 10.0, (1200, 2))  # 6 s of 2-channel MYO-like counts at 200 Hz
    >>> df = aie_aif(x, fs=200.0, window_s=2.0)
    >>> df.shape
    (18, 6)
    >>> list(df.columns)
    ['t_start', 'band', 'channel', 'aie', 'aif', 'invalid_fraction']
    >>> print(df.groupby("band").aif.mean().round(1).to_string())
    band
    0     8.2
    1    35.7
    2    63.9
    """
    x, fs = signal_and_rate(x, fs)
    if not isinstance(method, str) or method not in _METHODS:
        raise ValueError(f"method must be one of {_METHODS}, got {method!r}")
    x = as_float_array(x, "x", ndim=(1, 2), min_samples=1)
    x2 = x.reshape(x.shape[0], -1)
    n, n_ch = x2.shape
    length = _window_length(window_s, fs, n)
    bands = subbands(x2 - x2.mean(axis=0), fs, edges, order)
    n_win = n // length
    used = n_win * length
    rows_aie, rows_aif, rows_inv = [], [], []
    for band in bands:
        est = _estimate(band, fs, method)
        valid = est.valid[:used].reshape(n_win, length, n_ch)
        count = valid.sum(axis=1)
        amp = np.where(valid, est.amplitude[:used].reshape(n_win, length, n_ch), 0.0).sum(axis=1)
        frq = np.where(valid, est.frequency[:used].reshape(n_win, length, n_ch), 0.0).sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            rows_aie.append(np.where(count > 0, amp / count, np.nan))
            rows_aif.append(np.where(count > 0, frq / count, np.nan))
        rows_inv.append(1.0 - count / length)
    # axes (window, band, channel), flattened in that order
    aie = np.stack(rows_aie, axis=1)
    aif = np.stack(rows_aif, axis=1)
    inv = np.stack(rows_inv, axis=1)
    w, b, c = np.meshgrid(np.arange(n_win), np.arange(len(bands)), np.arange(n_ch), indexing="ij")
    return pd.DataFrame(
        {
            "t_start": (w * length / fs).ravel(),
            "band": b.ravel(),
            "channel": c.ravel(),
            "aie": aie.ravel(),
            "aif": aif.ravel(),
            "invalid_fraction": inv.ravel(),
        }
    )
