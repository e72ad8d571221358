"""Paper 2 EMG chain: linear envelope, activation (Eq. 11), and a streaming envelope filter.

Paper 2 (``arbitration``), Sec. II-D and Appendix C.2: the raw EMG is high-pass filtered
(2nd-order Butterworth, 20 Hz), full-wave rectified and low-pass filtered (2nd-order Butterworth)
into the linear envelope ``EMG_i(t)``; divided by the muscle's MVC it is the activation
``A_i(t)`` of Eq. (11), clipped to [0, 1].

The low-pass cut-off: Sec. II-D says 1 Hz, Appendix C.2 says 2 Hz.  We default to the appendix's
2 Hz (it describes the code that ran online) and expose it as ``lowpass_hz``.

Every filter here is *causal* (``scipy.signal.sosfilt`` from rest, zero initial state), because
the paper computes the envelope online; the batch :func:`linear_envelope` and the streaming
:class:`StreamingEnvelope` give the same numbers on the same samples (tested to 1e-12).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal

from repro import limits
from repro._checks import (
    as_bounded_float,
    as_float_array,
    as_int,
    as_positive_float,
    check_max_abs,
    check_sampling_rate,
)
from repro._constraints import (
    FILTER_ORDER,
    FREQUENCY_HZ,
    RATE_HZ,
    Array,
    Interval,
    check_declared,
    declare_params,
    validate_params,
)

__all__ = [
    "EnvelopeFilters",
    "envelope_filters",
    "linear_envelope",
    "activation",
    "StreamingEnvelope",
    "MAX_ABS_SAMPLE",
    "remove_offset",
]

#: Largest ``abs(sample)`` the envelope chain accepts, in the input's unit.  The filters' gains are of
#: order one, so below this the states, outputs and their squares stay far from overflow (1e308 is
#: finite but its filtered transient is not); no amplifier's output comes near it in any unit.
MAX_ABS_SAMPLE = limits.MAX_MAGNITUDE

_MAX_VALUES = limits.MAX_ARRAY_VALUES


@dataclass(frozen=True)
class EnvelopeFilters:
    """Second-order sections of the envelope chain (``scipy.signal`` ``sos`` arrays).

    Attributes
    ----------
    fs : sampling rate, Hz.
    highpass : (n_sections, 6) Butterworth high-pass applied to the raw EMG.
    lowpass : (n_sections, 6) Butterworth low-pass applied to the rectified signal.
    highpass_hz, lowpass_hz : cut-off frequencies, Hz.
    order : filter order of each of the two filters.

    Examples
    --------
    >>> from repro.emg import envelope_filters
    >>> f = envelope_filters(1500.0)
    >>> f.highpass.shape, f.lowpass.shape, f.highpass_hz, f.lowpass_hz, f.order
    ((1, 6), (1, 6), 20.0, 2.0, 2)
    """

    fs: float
    highpass: np.ndarray
    lowpass: np.ndarray
    highpass_hz: float
    lowpass_hz: float
    order: int


@validate_params(
    {"fs": RATE_HZ, "highpass_hz": FREQUENCY_HZ, "lowpass_hz": FREQUENCY_HZ, "order": FILTER_ORDER}
)
def envelope_filters(fs, highpass_hz=20.0, lowpass_hz=2.0, order=2) -> EnvelopeFilters:
    """Design the envelope chain's Butterworth filters (paper 2, Sec. II-D, App. C.2).

    Parameters
    ----------
    fs : sampling rate, Hz; its Nyquist frequency must exceed both cut-offs.
    highpass_hz : high-pass cut-off, Hz (paper: 20 Hz).
    lowpass_hz : low-pass cut-off of the rectified signal, Hz (paper: 1 Hz in Sec. II-D, 2 Hz in
        App. C.2; default 2 Hz).
    order : Butterworth order of each filter (paper: 2).

    Examples
    --------
    >>> from repro.emg import envelope_filters
    >>> f = envelope_filters(1500.0, highpass_hz=20.0, lowpass_hz=1.0, order=2)
    >>> f.fs, f.highpass.shape
    (1500.0, (1, 6))
    >>> envelope_filters(30.0)
    Traceback (most recent call last):
        ...
    ValueError: fs=30 Hz is too low: its Nyquist frequency 15 Hz must exceed highpass_hz=20 Hz
    """
    # positive and not so tiny that the filter design's normalised cut-off underflows to 0
    highpass_hz = as_bounded_float(as_positive_float(highpass_hz, "highpass_hz"), "highpass_hz", nonzero=True)
    lowpass_hz = as_bounded_float(as_positive_float(lowpass_hz, "lowpass_hz"), "lowpass_hz", nonzero=True)
    order = as_int(order, "order", minimum=1)
    above, name = max((highpass_hz, "highpass_hz"), (lowpass_hz, "lowpass_hz"))
    fs = check_sampling_rate(fs, "fs", above_hz=above, above_name=name)
    hp = signal.butter(order, highpass_hz, btype="highpass", fs=fs, output="sos")
    lp = signal.butter(order, lowpass_hz, btype="lowpass", fs=fs, output="sos")
    return EnvelopeFilters(fs, hp, lp, highpass_hz, lowpass_hz, order)


def _as_samples(x) -> tuple[np.ndarray, bool]:
    """``x`` as a (samples, channels) float array; returns (2-D array, was_1d).

    Only for arrays the declaration ``Array((1, 2))`` has checked (finite, every ``|value|`` at
    most :data:`repro.limits.MAX_MAGNITUDE`, which is :data:`MAX_ABS_SAMPLE`): no second pass over
    the samples, no copy of a float64 array.
    """
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 1:
        return arr[:, None], True
    return arr, False


@validate_params(
    {
        "x": Array((1, 2)),
        "fs": RATE_HZ,
        "highpass_hz": FREQUENCY_HZ,
        "lowpass_hz": FREQUENCY_HZ,
        "order": FILTER_ORDER,
    }
)
def linear_envelope(x, fs, highpass_hz=20.0, lowpass_hz=2.0, order=2) -> np.ndarray:
    """Causal linear envelope of raw EMG: high-pass, full-wave rectification, low-pass.

    Paper 2, Sec. II-D (input to Eq. 11) and App. C.2.

    Parameters
    ----------
    x : array_like
        (samples,) or (samples, channels) raw EMG, any unit (the paper: mV).
    fs : float
        Sampling rate, Hz (paper: 1500 Hz).
    highpass_hz : float, default 20.0
        High-pass cut-off, Hz (see :func:`envelope_filters`).
    lowpass_hz : float, default 2.0
        Low-pass cut-off of the rectified signal, Hz.
    order : int, default 2
        Butterworth order of each filter.

    Returns
    -------
    Envelope with the shape of ``x``, same unit; filters start from rest (zero state).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import linear_envelope
    >>> rng = np.random.default_rng(0)
    >>> emg = 0.2 * rng.standard_normal(6000)  # 4 s of white "EMG" at 1500 Hz, mV
    >>> env = linear_envelope(emg, 1500.0)
    >>> env.shape
    (6000,)
    >>> print(f"{env[3000:].mean():.3f} mV, near E|x| = {0.2 * np.sqrt(2 / np.pi):.3f} mV of the noise")
    0.157 mV, near E|x| = 0.160 mV of the noise
    """
    filt = envelope_filters(fs, highpass_hz, lowpass_hz, order)
    arr, was_1d = _as_samples(x)
    high = signal.sosfilt(filt.highpass, arr, axis=0)
    env = signal.sosfilt(filt.lowpass, np.abs(high, out=high), axis=0)  # rectified in place
    return env[:, 0] if was_1d else env


@validate_params(
    {
        "envelope": [Array((0, 1, 2)), Interval(float, -1e150, 1e150)],
        "mvc": [Interval(float, 0.0, 1e150, closed="right"), Array(1)],
    }
)
def activation(envelope, mvc) -> np.ndarray:
    """Muscle activation A = EMG / MVC clipped to [0, 1] (paper 2, Eq. 11).

    Parameters
    ----------
    envelope : linear envelope, (samples,) or (samples, channels) or a scalar, same unit as ``mvc``.
    mvc : maximum voluntary contraction, > 0: a scalar or one value per channel (channels,).

    Returns
    -------
    Activation in [0, 1], shaped like ``envelope`` (a float for a scalar envelope).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import activation
    >>> activation(np.array([0.0, 0.05, 0.17, 0.3]), mvc=0.17).round(3)
    array([0.   , 0.294, 1.   , 1.   ])
    >>> activation(0.085, 0.17)
    0.5
    """
    env = np.asarray(envelope, dtype=float)  # both checked by the declaration
    mvc_arr = np.asarray(mvc, dtype=float)
    if np.any(mvc_arr <= 0):
        raise ValueError(f"mvc must be > 0, got {mvc!r}")
    if mvc_arr.ndim == 1 and (env.ndim == 0 or env.shape[-1] != mvc_arr.shape[0]):
        raise ValueError(f"mvc has {mvc_arr.shape[0]} channel value(s) but envelope has shape {env.shape}")
    out = np.clip(env / mvc_arr, 0.0, 1.0)
    return float(out) if out.ndim == 0 else out


@validate_params({"x": Array((1, 2))})
def remove_offset(x) -> np.ndarray:
    """Subtract each channel's mean: the DC offset of an electrode or amplifier.

    The causal high-pass of :func:`linear_envelope` starts from rest, so an offset present from the
    first sample enters as a step whose transient the envelope reads as a contraction; removing the
    offset first (as EMG practice does on recorded trials) makes the envelope of ``x + c`` equal
    the envelope of ``x`` for any constant ``c``.

    Parameters
    ----------
    x : (samples,) or (samples, channels) raw EMG, any unit.

    Returns
    -------
    ``x`` minus its mean along axis 0, same shape and unit.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import remove_offset
    >>> remove_offset(np.array([[1.0, 10.0], [3.0, 14.0]]))
    array([[-1., -2.],
           [ 1.,  2.]])
    """
    arr, was_1d = _as_samples(x)
    out = arr - arr.mean(axis=0)
    return out[:, 0] if was_1d else out


_KERNEL = None


def _kernel():
    """The compiled chunk recursion (:mod:`repro.emg._kernel`), imported at the first chunk."""
    global _KERNEL
    if _KERNEL is None:
        from repro.emg._kernel import envelope_block  # noqa: PLC0415 -- keeps numba out of import repro

        _KERNEL = envelope_block
    return _KERNEL


class StreamingEnvelope:
    """Online linear envelope that keeps the filter state between calls (paper 2, App. C.2).

    Feed samples or chunks in time order with :meth:`process`; the concatenated outputs equal
    :func:`linear_envelope` of the concatenated inputs (the same causal filters from rest), for
    any chunking.  A chunk is one compiled call (:mod:`repro.emg._kernel`, ``sosfilt``'s
    recursion): 1-2.5 us for one 200 Hz control period of 1500 Hz EMG (7-8 samples), as measured
    on this repository's 2-core machine.

    Parameters
    ----------
    fs : sampling rate, Hz (paper: 1500 Hz).
    n_channels : number of EMG channels (muscles).
    highpass_hz, lowpass_hz, order : see :func:`envelope_filters`.
    mvc : optional MVC per channel (scalar or (n_channels,)); needed only by
        :meth:`process_activation`.

    Attributes
    ----------
    last : (n_channels,) the most recent envelope value (zeros before the first sample).
    n_seen : number of samples processed since construction or :meth:`reset`.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import StreamingEnvelope, linear_envelope
    >>> emg = 0.1 * np.random.default_rng(0).standard_normal((1500, 2))
    >>> stream = StreamingEnvelope(1500.0, n_channels=2, mvc=[0.1, 0.2])
    >>> online = np.vstack([stream.process(emg[i : i + 8]) for i in range(0, 1500, 8)])
    >>> bool(np.allclose(online, linear_envelope(emg, 1500.0)))
    True
    >>> stream.n_seen, stream.last.shape
    (1500, (2,))
    >>> stream.process_activation(emg[:8]).shape
    (8, 2)
    """

    @validate_params(
        {
            "fs": RATE_HZ,
            "n_channels": Interval(int, 1, limits.MAX_CHANNELS),
            "highpass_hz": FREQUENCY_HZ,
            "lowpass_hz": FREQUENCY_HZ,
            "order": FILTER_ORDER,
            "mvc": [Interval(float, 0.0, 1e150, closed="right"), Array(1), None],
        }
    )
    def __init__(self, fs, n_channels=1, highpass_hz=20.0, lowpass_hz=2.0, order=2, mvc=None):
        self.filters = envelope_filters(fs, highpass_hz, lowpass_hz, order)
        self.fs = self.filters.fs
        self.n_channels = as_int(n_channels, "n_channels", minimum=1)
        self.mvc = None
        if mvc is not None:
            m = as_float_array(mvc, "mvc", ndim=(0, 1))
            if np.any(m <= 0):
                raise ValueError(f"mvc must be > 0, got {mvc!r}")
            m = (
                np.broadcast_to(m, (self.n_channels,)).astype(float)
                if m.ndim == 0 or m.size == self.n_channels
                else None
            )
            if m is None:
                raise ValueError(f"mvc must be a scalar or have {self.n_channels} values")
            self.mvc = np.array(m)
        self._inv_mvc = None if self.mvc is None else 1.0 / self.mvc
        self._workspace()
        self.last = np.zeros(self.n_channels)
        self.n_seen = 0

    def _workspace(self) -> None:
        """The compiled call's one array (:func:`repro.emg._kernel.envelope_block`): both filters'
        sections (high-pass first), their states (``_z``, a view shaped as sosfilt's zi: sections,
        2, channels) and the scales 1 / mvc; ``_work_envelope`` is the same without the scales."""
        sos = np.vstack((self.filters.highpass, self.filters.lowpass))
        self._n_sos, self._n_high, ch = sos.shape[0], self.filters.highpass.shape[0], self.n_channels
        k = self._n_sos * 6 + self._n_sos * 2 * ch
        self._work = np.zeros(k + (0 if self.mvc is None else ch))
        self._work[: self._n_sos * 6] = sos.ravel()
        self._z = self._work[self._n_sos * 6 : k].reshape(self._n_sos, 2, ch)
        if self.mvc is not None:
            self._work[k:] = self._inv_mvc
        self._work_envelope = self._work[:k]

    def _run(self, x: np.ndarray, activation: bool = False) -> np.ndarray | None:
        """Both filters (and, with ``activation``, Eq. 11) on one (samples, channels) chunk of
        float64 samples, advancing the states, :attr:`last` and :attr:`n_seen`; None, with nothing
        moved, when a sample is NaN or beyond :data:`MAX_ABS_SAMPLE`."""
        n = x.shape[0]
        out = np.empty((n + 1, self.n_channels))
        work = self._work if activation else self._work_envelope
        if _kernel()(x, work, self._n_high, self._n_sos, MAX_ABS_SAMPLE, out) >= 0:
            return None
        self.last = out[n]
        self.n_seen += n
        return out[:n]

    def _checked_run(self, x: np.ndarray, activation: bool = False) -> np.ndarray:
        y = self._run(x, activation)
        if y is None:  # the shared check words the error (a NaN, or a sample beyond the bound)
            check_max_abs(x, "chunk", MAX_ABS_SAMPLE)
            raise ValueError(f"chunk holds NaN or |values| > {MAX_ABS_SAMPLE:g}")  # never silent
        return y

    def _chunk(self, chunk) -> tuple[np.ndarray, str]:
        # NaN/inf and huge values are refused below with the message that explains the state; a
        # float64 array (every call of a streaming loop) needs no conversion
        if isinstance(chunk, np.ndarray) and chunk.dtype == np.float64 and chunk.size <= _MAX_VALUES:
            x = chunk
        else:  # text, booleans, sizes beyond the bound: refused by the declaration, unread
            check_declared(StreamingEnvelope.process, chunk=chunk)
            x = as_float_array(chunk, "chunk", min_samples=0, finite=False)
        if x.ndim == 0:
            if self.n_channels != 1:
                raise ValueError(f"a scalar chunk needs n_channels=1, this filter has {self.n_channels}")
            kind = "scalar"
            x = x.reshape(1, 1)
        elif x.ndim == 1:
            if self.n_channels == 1:
                kind, x = "1d", x[:, None]
            elif x.shape[0] == self.n_channels:
                kind, x = "frame", x[None, :]  # one sample of every channel
            else:
                raise ValueError(f"chunk of shape {x.shape} does not match n_channels={self.n_channels}")
        elif x.ndim == 2:
            if x.shape[1] != self.n_channels:
                raise ValueError(f"chunk has {x.shape[1]} channels, expected {self.n_channels}")
            kind = "2d"
        else:
            raise ValueError(
                f"chunk must be a scalar, (samples,) or (samples, channels), got shape {x.shape}"
            )
        if x.shape[0] == 0:
            raise ValueError("chunk is empty")
        # a NaN, or a finite sample whose filtering overflows, would poison the state and so every
        # later output: the compiled recursion checks every sample before it moves a state
        return x, kind

    @staticmethod
    def _shape(y: np.ndarray, kind: str):
        if kind == "scalar":
            return float(y[0, 0])
        if kind == "1d":
            return y[:, 0]
        if kind == "frame":
            return y[0]
        return y

    @declare_params({"chunk": [Array((0, 1, 2)), Interval(float, -MAX_ABS_SAMPLE, MAX_ABS_SAMPLE)]})
    def process(self, chunk):
        """Filter the next samples; returns their envelope, shaped like ``chunk``.

        ``chunk`` : a scalar (one channel), (samples,) for one channel, (n_channels,) for one
        sample of each channel, or (samples, n_channels).
        """
        x, kind = self._chunk(chunk)
        return self._shape(self._checked_run(x), kind)

    @declare_params({"chunk": [Array((0, 1, 2)), Interval(float, -MAX_ABS_SAMPLE, MAX_ABS_SAMPLE)]})
    def process_activation(self, chunk):
        """Like :meth:`process` but returns the activation (Eq. 11) using the ``mvc`` given.

        ``chunk`` : as for :meth:`process` (raw EMG, the unit of ``mvc``); returns values in [0, 1].
        """
        if self.mvc is None:
            raise ValueError("this StreamingEnvelope has no mvc: pass mvc= to the constructor")
        if (
            type(chunk) is np.ndarray
            and chunk.dtype == np.float64
            and chunk.ndim == 2
            and chunk.shape[1] == self.n_channels
            and 0 < chunk.shape[0]
            and chunk.size <= _MAX_VALUES
        ):  # a (samples, channels) float block, a multi-muscle loop's every call
            y = self._run(chunk, True)
            if y is not None:
                return y
        x, kind = self._chunk(chunk)
        return self._shape(self._checked_run(x, True), kind)

    def _activation_1d(self, x: np.ndarray) -> np.ndarray | None:
        """:meth:`process_activation` on one channel's (samples,) float64 chunk of at least one
        sample, with an ``mvc`` given (the EMG chain's per-block path): the same numbers, or None,
        with nothing moved, when a sample is NaN or beyond :data:`MAX_ABS_SAMPLE`."""
        y = self._run(x[:, None], True)
        return None if y is None else y[:, 0]

    def reset(self) -> None:
        """Return the filters to rest (as before the first sample)."""
        self._z[:] = 0.0
        self.last = np.zeros(self.n_channels)
        self.n_seen = 0
