"""Eq. (10)'s exact step for many channels, compiled (numba) on first use.

:meth:`repro.fatigue.model.FatigueModel.update` with one activation per channel costs one
compiled call (0.8-1.0 us measured at 8 channels) instead of a dozen small numpy calls; the 200 Hz loop
of ``make bench`` needs it for its 1000x real-time goal.  ``exp`` is the C library's, as
``math.exp`` is, so the numbers equal the scalar path's.  Compiled at the first call in a process
and cached next to this file (see :mod:`repro.emg._kernel`).
"""

from __future__ import annotations

import math

from numba import njit

__all__: list[str] = []


@njit(cache=True, nogil=True)
def fatigue_step(a, v, threshold, dt, capacity, recovery_factor, out):
    """Eq. (10), exact step for one period, per channel: ``out`` = V after it.

    ``a`` activations, ``v`` V before (same length, or one value for all), ``dt`` the period (s),
    ``capacity`` C and ``recovery_factor`` = exp(-R dt / C), each rounded as the scalar step
    rounds them.  Returns -1, or the index of the first activation outside [0, 1] (NaN
    included), in which case ``out`` is untouched.
    """

    n = a.shape[0]
    for i in range(n):
        if not 0.0 <= a[i] <= 1.0:
            return i
    for i in range(n):
        vi = v[i] if v.shape[0] == n else v[0]
        if a[i] >= threshold:
            out[i] = 1.0 - (1.0 - vi) * math.exp(-a[i] * dt / capacity)
        else:
            out[i] = vi * recovery_factor
    return -1
