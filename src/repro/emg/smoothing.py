"""Generic causal smoothing of sampled signals: a moving average, batch and streaming.

It sits in the signals layer (beside the EMG envelope filters, which are causal streaming filters
too) because nothing in it is specific to a metric: paper 2 smooths the normalised manipulability
with it (App. B), and any other sampled signal can use it.
"""

from __future__ import annotations

import math

import numpy as np

from repro import limits
from repro._checks import as_float_array, as_int
from repro._constraints import Array, Interval, check_declared, declare_params, validate_params

_WINDOW = Interval(int, 1, limits.MAX_SAMPLES)

__all__ = ["moving_average", "MovingAverage"]


@validate_params({"x": Array((1, 2)), "window": _WINDOW})
def moving_average(x, window=300) -> np.ndarray:
    """Causal moving average over the last ``window`` samples along axis 0.

    Paper 2, App. B smooths the normalised manipulability over 300 values with it.

    Parameters
    ----------
    x : (samples,) or (samples, channels) finite values, any unit.
    window : number of samples averaged (>= 1); the first ``window - 1`` outputs average the
        samples seen so far.

    Returns
    -------
    Array shaped like ``x``, same unit.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import moving_average
    >>> moving_average(np.array([1.0, 2.0, 3.0, 4.0, 5.0]), window=2)
    array([1. , 1.5, 2.5, 3.5, 4.5])
    """
    arr = as_float_array(x, "x", ndim=(1, 2))
    window = as_int(window, "window", minimum=1)
    with np.errstate(over="ignore"):  # overflow is reported below, naming the argument
        c = np.cumsum(arr, axis=0)
    if not np.isfinite(c[-1]).all():
        raise ValueError("x is too large to average: its running sum overflows")
    out = c.copy()
    out[window:] = c[window:] - c[:-window]
    counts = np.minimum(np.arange(1, len(arr) + 1), window).astype(float)
    return out / (counts if arr.ndim == 1 else counts[:, None])


class MovingAverage:
    """Streaming form of :func:`moving_average` (same numbers, sample by sample).

    Parameters
    ----------
    window : number of samples averaged (>= 1).

    Examples
    --------
    >>> from repro.emg import MovingAverage
    >>> avg = MovingAverage(window=2)
    >>> [round(float(avg.update(v)), 2) for v in (1.0, 2.0, 3.0, 4.0, 5.0)]
    [1.0, 1.5, 2.5, 3.5, 4.5]
    """

    @validate_params({"window": _WINDOW})
    def __init__(self, window=300):
        self.window = as_int(window, "window", minimum=1)
        self._buf = np.zeros(self.window)
        self._n = 0
        self._sum = 0.0

    @declare_params({"x": Interval(float, -limits.MAX_MAGNITUDE, limits.MAX_MAGNITUDE)})
    def update(self, x: float) -> float:
        """Add one value ``x`` (finite, any unit); returns the mean of the last ``window`` values."""
        if type(x) is not float or not -limits.MAX_MAGNITUDE <= x <= limits.MAX_MAGNITUDE:
            check_declared(MovingAverage.update, x=x)
            x = float(x)
        i = self._n % self.window
        total = self._sum - self._buf[i] if self._n >= self.window else self._sum
        total += x
        if not math.isfinite(total):
            # checked before the state changes: an overflowed sum would poison every later mean
            raise ValueError(f"x={x!r} is too large to average: the running sum overflows")
        self._buf[i] = x
        self._sum = total
        self._n += 1
        if self._n % (64 * self.window) == 0:
            self._sum = float(self._buf.sum())  # bound the round-off of the running sum
        return self._sum / min(self._n, self.window)

    def reset(self) -> None:
        """Forget every sample (as after construction)."""
        self._buf[:] = 0.0
        self._n = 0
        self._sum = 0.0
