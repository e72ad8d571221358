"""Paper 2 fatigue model (Peternel et al., cited as [18]): capacity and dynamics (calibration:
:mod:`repro.fatigue.calibration`).

Paper 2 (``arbitration``), Sec. II-D, Eq. (10)-(12), Appendix C.3.

Eq. (10), for one muscle with activation ``A(t)`` in [0, 1] and fatigue index ``V(t)`` in [0, 1]::

    dV/dt = (1 - V) A / C_F     if A >= A_th     (fatigue)
    dV/dt = -V R / C_F          if A <  A_th     (recovery)

Eq. (12): ``C_F = -G_ref T_end / log(1 - 0.993)`` with ``G_ref = 0.3`` (a 0.3 MVC reference
effort held for the endurance time ``T_end``).

Integration is exact for an activation held constant over each step of h seconds (zero-order hold;
h = 1/fs for a sampled signal, 1/rate_hz for a loop):
``V -> 1 - (1 - V) exp(-A h / C_F)`` when ``A >= A_th``, ``V -> V exp(-R h / C_F)`` otherwise,
so ``V`` stays in [0, 1] at any rate (30 Hz Kinect frames or 1500 Hz EMG samples alike).

The activation threshold ``A_th`` is not given in the paper.  Our default is ``0.05`` (5 % MVC):
above the envelope of a relaxed muscle (about 1-3 % MVC) and below any deliberate effort; it is a
parameter of :class:`FatigueModel`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from repro import limits
from repro._checks import as_float_array, as_positive_float, as_unit_interval, check_sampling_rate
from repro._constraints import (
    DURATION_S,
    RATE_HZ,
    Array,
    Interval,
    Vector,
    declare_params,
    validate_params,
    validated_fields,
)

__all__ = [
    "DEFAULT_THRESHOLD",
    "fatigue_capacity",
    "FatigueModel",
]

#: Default activation threshold A_th of Eq. (10) (not given in the paper; our choice, see module doc).
DEFAULT_THRESHOLD = 0.05
_MIN_RATE_HZ, _MAX_RATE_HZ = limits.MIN_RATE_HZ, limits.MAX_RATE_HZ  # the loop's fast-path bounds


#: A fraction of MVC (an activation, a threshold).
_FRACTION = Interval(float, 0.0, 1.0)
#: A recovery rate R of Eq. (10) (the paper uses 0.1 and 0.5; beyond 100 recovery is instant).
_RECOVERY = Interval(float, 0.0, 100.0)
#: A positive scale (an MVC in the envelope's unit, a capacity in s).
_POSITIVE = Interval(float, 0.0, limits.MAX_MAGNITUDE, closed="neither")


@validate_params(
    {
        "t_end_s": DURATION_S,
        "g_ref": Interval(float, 0.0, 1.0, closed="right"),
        "v_max": Interval(float, 0.0, 1.0, closed="neither"),
    }
)
def fatigue_capacity(t_end_s, g_ref=0.3, v_max=0.993) -> float:
    """Fatigue-related capacity ``C_F = -G_ref T_end / log(1 - v_max)`` in s (paper 2, Eq. 12).

    Parameters
    ----------
    t_end_s : float
        Endurance time at the reference effort, s (paper: 40 s latissimus dorsi, 94.6 s triceps).
    g_ref : float, default 0.3
        Reference effort as a fraction of MVC (paper: 0.3), in (0, 1].
    v_max : float, default 0.993
        Fatigue index reached after ``t_end_s`` at ``g_ref`` (paper: 0.993), in (0, 1).

    Returns
    -------
    float
        C_F, s.

    Examples
    --------
    >>> from repro.fatigue import fatigue_capacity
    >>> round(fatigue_capacity(94.6), 4), round(fatigue_capacity(40.0), 4)  # triceps, latissimus
    (5.7196, 2.4185)
    """
    t_end_s = as_positive_float(t_end_s, "t_end_s")
    g_ref = as_positive_float(g_ref, "g_ref")
    if g_ref > 1:
        raise ValueError(f"g_ref must lie in (0, 1], got {g_ref!r}")
    v_max = as_unit_interval(v_max, "v_max")
    if not 0.0 < v_max < 1.0:
        raise ValueError(f"v_max must lie strictly between 0 and 1, got {v_max!r}")
    if 1.0 - v_max == 1.0:
        raise ValueError(f"v_max={v_max!r} is too small: 1 - v_max rounds to 1 and C_F would be infinite")
    return -g_ref * t_end_s / math.log(1.0 - v_max)


def _activation_array(a, name="activation") -> np.ndarray:
    arr = as_float_array(a, name)
    if np.any(arr < 0) or np.any(arr > 1):
        raise ValueError(
            f"{name} must lie in [0, 1] (Eq. 11 clips it), got values in [{arr.min():g}, {arr.max():g}]"
        )
    return arr


_KERNEL = None


def _fatigue_kernel():
    """The compiled step (:mod:`repro.fatigue._kernel`), imported at its first use."""
    global _KERNEL
    if _KERNEL is None:
        from repro.fatigue._kernel import fatigue_step  # noqa: PLC0415 -- keeps numba out of import repro

        _KERNEL = fatigue_step
    return _KERNEL


@validated_fields(
    {
        "capacity": _POSITIVE,
        "recovery_rate": _RECOVERY,
        "activation_threshold": _FRACTION,
        "state": [_FRACTION, Array(1, max_size=limits.MAX_CHANNELS)],
    }
)
@dataclass
class FatigueModel:
    """The fatigue/recovery model of Eq. (10), batch and streaming.

    Parameters
    ----------
    capacity : float
        Fatigue-related capacity C_F, s (Eq. 12, see :func:`fatigue_capacity`).
    recovery_rate : float, default 0.1
        Recovery rate R (paper: 0.1 or 0.5), >= 0, dimensionless like A.
    activation_threshold : float, default :data:`DEFAULT_THRESHOLD` (0.05)
        Activation threshold A_th in [0, 1].

    Attributes
    ----------
    state : float or ndarray, shape (channels,)
        Current fatigue index V of the streaming model (set by :meth:`reset`, advanced by
        :meth:`update` and :meth:`update_chunk`).

    Examples
    --------
    Holding the reference effort (0.3 MVC) for the endurance time brings V to 0.993 (Eq. 12),
    and rest brings it back down at the rate R:

    >>> import numpy as np
    >>> from repro.fatigue import FatigueModel
    >>> model = FatigueModel.from_endurance(40.0, recovery_rate=0.5)
    >>> round(model.capacity, 4)
    2.4185
    >>> v = model.simulate(np.full(4000, 0.3), fs=100.0)  # 40 s at 0.3 MVC
    >>> round(float(v[-1]), 3)
    0.993
    >>> rest = model.simulate(np.zeros(1000), fs=100.0, v0=v[-1])  # then 10 s of rest
    >>> round(float(rest[-1]), 3)
    0.126

    The streaming form gives the same numbers, one control period at a time:

    >>> model.reset()
    >>> for _ in range(200):  # 1 s at 200 Hz
    ...     value = model.update(0.3, rate_hz=200.0)
    >>> round(value, 4), round(float(model.simulate(np.full(100, 0.3), fs=100.0)[-1]), 4)
    (0.1167, 0.1167)
    """

    capacity: float
    recovery_rate: float = 0.1
    activation_threshold: float = DEFAULT_THRESHOLD
    state: object = field(default=0.0, repr=False)

    def __post_init__(self):
        self.capacity = as_positive_float(self.capacity, "capacity")
        self.recovery_rate = as_positive_float(self.recovery_rate, "recovery_rate", allow_zero=True)
        self.activation_threshold = as_unit_interval(self.activation_threshold, "activation_threshold")
        self.reset(self.state)

    @classmethod
    def from_endurance(cls, t_end_s, recovery_rate=0.1, activation_threshold=DEFAULT_THRESHOLD, g_ref=0.3):
        """Model with ``C_F`` from an endurance time (Eq. 12).

        Parameters
        ----------
        t_end_s : float
            Endurance time at ``g_ref`` MVC, s.
        recovery_rate : float, default 0.1
            R (paper: 0.1 or 0.5).
        activation_threshold : float, default :data:`DEFAULT_THRESHOLD` (0.05)
            A_th in [0, 1].
        g_ref : float, default 0.3
            Reference effort, fraction of MVC (paper: 0.3).

        Examples
        --------
        >>> from repro.fatigue import FatigueModel
        >>> round(FatigueModel.from_endurance(94.6).capacity, 4)
        5.7196
        """
        return cls(fatigue_capacity(t_end_s, g_ref), recovery_rate, activation_threshold)

    @validate_params(
        {"v0": [Interval(float, 0.0, 1.0), Vector(None, 0.0, 1.0, max_length=limits.MAX_CHANNELS)]}
    )
    def reset(self, v0=0.0) -> None:
        """Set the streaming state to ``v0`` (a value or one per channel, in [0, 1])."""
        v = as_float_array(v0, "v0", ndim=(0, 1))
        if np.any(v < 0) or np.any(v > 1):
            raise ValueError(f"v0 must lie in [0, 1], got {v0!r}")
        self.state = float(v) if v.ndim == 0 else v.copy()

    @validate_params(
        {
            "activation": [Interval(float, 0.0, 1.0), Vector(None, 0.0, 1.0, max_length=limits.MAX_CHANNELS)],
            "rate_hz": RATE_HZ,
        }
    )
    def step_factors(self, activation, *, rate_hz):
        """Per-step factors ``(a, fatiguing)`` of Eq. (10)'s exact step at ``rate_hz`` (Hz).

        ``V' = 1 - (1 - V) a`` where ``fatiguing`` (A >= A_th), else ``V' = V a``.

        Parameters
        ----------
        activation : float or array_like
            A in [0, 1].
        rate_hz : float
            Steps per second, Hz (> 0); each step lasts ``1 / rate_hz``.

        Returns
        -------
        a : ndarray
            The per-step factor, shaped like ``activation``.
        fatiguing : ndarray of bool
            Where A >= A_th.
        """
        rate_hz = check_sampling_rate(rate_hz, "rate_hz")
        return self._factors(_activation_array(activation), 1.0 / rate_hz)

    def _factors(self, activation, dt: float):
        fatiguing = activation >= self.activation_threshold
        rate = np.where(fatiguing, activation, self.recovery_rate)
        return np.exp(-rate * (dt / self.capacity)), fatiguing

    @declare_params(
        {
            "activation": [Interval(float, 0.0, 1.0), Vector(None, 0.0, 1.0, max_length=limits.MAX_CHANNELS)],
            "rate_hz": RATE_HZ,
        }
    )
    def update(self, activation, *, rate_hz):
        """Advance the streaming state by one loop period ``1 / rate_hz`` with ``activation`` held.

        Eq. (10), exact step.  ``rate_hz`` is keyword-only: it is a rate, not a time step, and a
        time step passed in its place must fail loudly rather than mean a period of 1/dt seconds.

        Parameters
        ----------
        activation : float or ndarray, shape (channels,)
            A in [0, 1], one value or one per channel.
        rate_hz : float
            The loop's update rate, Hz (> 0), e.g. 200 for the paper's control loop; a loop whose
            periods vary passes the rate of each period (samples per second / samples).

        Returns
        -------
        float or ndarray, shape (channels,)
            V after the step.
        """
        if not (isinstance(rate_hz, float) and _MIN_RATE_HZ <= rate_hz <= _MAX_RATE_HZ):
            rate_hz = check_sampling_rate(rate_hz, "rate_hz")
        v = self.state
        if type(activation) is np.ndarray and type(v) is np.ndarray and activation.shape == v.shape:
            # one V per channel (a multi-muscle loop), before the scalar dispatch
            if activation.dtype == np.float64 and activation.ndim == 1:
                out = self._channels_step(activation, v, 1.0 / rate_hz)
                if out is not None:
                    return out
        return self._step(activation, 1.0 / rate_hz)  # anything else, and the errors

    def _channels_step(self, activation: np.ndarray, v: np.ndarray, dt: float) -> np.ndarray | None:
        """Eq. (10)'s exact step for a float64 (channels,) activation from V ``v`` ((channels,)
        or (1,) for one V for all): one compiled call (:mod:`repro.fatigue._kernel`), which also
        checks A; the new V (a copy of the state), or None, with nothing moved, for an A outside
        [0, 1] or NaN."""
        c = self.capacity
        out = np.empty(activation.shape[0])
        rk = math.exp(-self.recovery_rate * dt / c)  # as the scalar step rounds it
        if _fatigue_kernel()(activation, v, self.activation_threshold, dt, c, rk, out) >= 0:
            return None
        self.state = out
        return out.copy()

    def _step(self, activation, dt: float):
        v = self.state
        if isinstance(activation, float) and isinstance(v, float):
            # Scalar fast path (about 1 us; the 200 Hz loop calls this often), same checks.
            if not 0.0 <= activation <= 1.0:
                raise ValueError(f"activation must lie in [0, 1] (Eq. 11 clips it), got {activation!r}")
            if activation >= self.activation_threshold:
                v = 1.0 - (1.0 - v) * math.exp(-activation * dt / self.capacity)
            else:
                v = v * math.exp(-self.recovery_rate * dt / self.capacity)
            self.state = v
            return v
        return self._update_array(activation, dt)

    def _update_array(self, activation, dt: float):
        v = self.state
        if isinstance(activation, (str, bytes, bool, np.bool_)) or activation is None:
            raise TypeError(
                f"FatigueModel.update: activation={activation!r:.60} is not allowed; it must be a "
                "number or an array of numbers in [0, 1]"
            )
        if (
            type(activation) is np.ndarray
            and activation.dtype == np.float64
            and activation.ndim == 1
            and (isinstance(v, float) or (type(v) is np.ndarray and v.shape == activation.shape))
        ):
            out = self._channels_step(activation, np.array([v]) if isinstance(v, float) else v, dt)
            if out is None:
                raise ValueError("activation must lie in [0, 1] (Eq. 11 clips it) and be finite")
            return out
        if isinstance(activation, np.ndarray) and activation.dtype == np.float64:
            a = activation
            # NaN fails both comparisons, so this also rejects NaN.
            if not ((a >= 0.0).all() and (a <= 1.0).all()):
                raise ValueError("activation must lie in [0, 1] (Eq. 11 clips it) and be finite")
        else:
            a = _activation_array(activation)
        if a.ndim == 0 and np.ndim(v) == 0:
            return self._step(float(a), dt)
        fatiguing = a >= self.activation_threshold
        factor = np.exp(np.where(fatiguing, a, self.recovery_rate) * (-dt / self.capacity))
        v = np.where(fatiguing, 1.0 - (1.0 - v) * factor, v * factor)
        self.state = v
        return v.copy()

    @validate_params({"activation": Array((1, 2)), "fs": RATE_HZ})
    def update_chunk(self, activation, fs):
        """Advance the streaming state over a chunk sampled at ``fs``; returns V after each sample.

        Parameters
        ----------
        activation : array_like, shape (samples,) or (samples, channels)
            A in [0, 1]; each sample is held for ``1 / fs``.
        fs : float
            Sampling rate, Hz.

        Returns
        -------
        ndarray
            V after each sample, shaped like ``activation``.
        """
        fs = check_sampling_rate(fs, "fs")
        a = _activation_array(activation)
        if a.ndim == 0 or a.ndim > 2:
            raise ValueError(f"activation must be (samples,) or (samples, channels), got shape {a.shape}")
        out = self._integrate(a, 1.0 / fs, self.state)
        self.state = float(out[-1]) if out.ndim == 1 else out[-1].copy()
        return out

    def _chunk_1d(self, a: np.ndarray, dt: float) -> np.ndarray:
        """:meth:`update_chunk` for one channel with a float state, on an activation already known
        to be a (samples,) float array in [0, 1] sampled every ``dt`` s (the EMG chain's per-block
        path: its rate is fixed and its activation is clipped).  The same numbers, step for step."""
        fatiguing = a >= self.activation_threshold
        factor = np.exp(-np.where(fatiguing, a, self.recovery_rate) * (dt / self.capacity))
        v = self.state
        out = []
        append = out.append
        for f, g in zip(factor.tolist(), fatiguing.tolist()):
            v = 1.0 - (1.0 - v) * f if g else v * f
            append(v)
        self.state = v
        return np.array(out)

    @validate_params(
        {
            "activation": Array((1, 2)),
            "fs": RATE_HZ,
            "v0": [Interval(float, 0.0, 1.0), Vector(None, 0.0, 1.0, max_length=limits.MAX_CHANNELS)],
        }
    )
    def simulate(self, activation, fs, v0=0.0) -> np.ndarray:
        """Batch solution of Eq. (10) for an activation signal (does not touch :attr:`state`).

        Parameters
        ----------
        activation : array_like, shape (samples,) or (samples, channels)
            Activation in [0, 1], sampled at ``fs`` and held constant over each sample period.
        fs : float
            Sampling rate, Hz.
        v0 : float or array_like, shape (channels,), default 0.0
            Fatigue before the first sample, in [0, 1] (a value or one per channel).

        Returns
        -------
        ndarray
            V with the shape of ``activation``: ``V[k]`` is the fatigue at the end of sample
            ``k``, i.e. at time ``(k + 1) / fs``.
        """
        fs = check_sampling_rate(fs, "fs")
        a = _activation_array(activation)
        if a.ndim == 0 or a.ndim > 2:
            raise ValueError(f"activation must be (samples,) or (samples, channels), got shape {a.shape}")
        v = as_float_array(v0, "v0", ndim=(0, 1))
        if np.any(v < 0) or np.any(v > 1):
            raise ValueError(f"v0 must lie in [0, 1], got {v0!r}")
        return self._integrate(a, 1.0 / fs, v)

    def _integrate(self, a: np.ndarray, dt: float, v0) -> np.ndarray:
        factor, fatiguing = self._factors(a, dt)
        f2 = factor.reshape(a.shape[0], -1)
        g2 = fatiguing.reshape(a.shape[0], -1)
        v = np.broadcast_to(np.asarray(v0, dtype=float), (f2.shape[1],)).astype(float)
        out = np.empty_like(f2)
        # The exact per-step recursion is sequential; a loop over Python floats per channel is
        # the fastest exact form without a compiler (about 0.1 us per step).
        for c in range(f2.shape[1]):
            vc = float(v[c])
            fc = f2[:, c].tolist()
            gc = g2[:, c].tolist()
            col = [0.0] * len(fc)
            for k in range(len(fc)):
                vc = 1.0 - (1.0 - vc) * fc[k] if gc[k] else vc * fc[k]
                col[k] = vc
            out[:, c] = col
        return out.reshape(a.shape)
