"""The streaming envelope's per-sample recursion, compiled (numba) on first use.

One call runs a chunk through high-pass -> rectification -> low-pass (-> activation) with the
filter states carried in place.  Each second-order section is the transposed direct form II
recursion of ``scipy.signal.sosfilt``, in the same operation order, so the outputs equal
``sosfilt`` on the concatenated samples for any chunking (number for number on this machine's
numpy/scipy wheels; tested to 1e-12 anywhere).  A chunk costs one compiled call (0.9-2.5 us measured for
the 200 Hz loop's 8 samples x 8 channels), where a chain of numpy calls costs about ten: the
streaming goal of ``make bench`` (1000x real time in 8-sample chunks) needs it.

numba compiles the function at its first call in a process (about 0.7 s) and caches the machine
code next to this file (``__pycache__``, or numba's user cache if that is read-only), so later
processes load it in about 0.1 s.  The streaming envelope imports this module at its first chunk,
so ``import repro`` does not import numba.
"""

from __future__ import annotations

from numba import njit

__all__: list[str] = []


@njit(cache=True, nogil=True, inline="always")
def _sections(v, sos, z, c, first, stop):
    """``v`` through sections ``first`` to ``stop - 1`` of ``sos`` for channel ``c``; states ``z``
    (sections, 2, channels), sosfilt's ``zi``."""
    for s in range(first, stop):
        y = sos[s, 0] * v + z[s, 0, c]
        z[s, 0, c] = sos[s, 1] * v - sos[s, 4] * y + z[s, 1, c]
        z[s, 1, c] = sos[s, 2] * v - sos[s, 5] * y
        v = y
    return v


@njit(cache=True, nogil=True)
def envelope_block(x, work, n_high, n_sos, limit, out):
    """Envelope (``work`` without scales) or clipped activation (scales given) of a chunk.

    ``x`` (samples, channels) raw samples.  ``work`` (1-D) holds, in this order, the sections'
    coefficients (``n_sos`` x 6: the high-pass's first ``n_high``, then the low-pass's), their
    states (``n_sos`` x 2 x channels, sosfilt's ``zi``, advanced in place) and optionally one
    scale (1 / MVC) per channel: one array, so a call unboxes three arrays, not six.  ``out``
    (samples + 1, channels) receives the result and, in its last row, the last sample's
    envelope.  Returns -1, or the index of the first sample with ``abs(x) > limit`` or NaN, in
    which case nothing was written and no state moved.
    """
    n, ch = x.shape
    for i in range(n):
        for c in range(ch):
            if not abs(x[i, c]) <= limit:
                return i
    sos = work[: n_sos * 6].reshape((n_sos, 6))
    z = work[n_sos * 6 : n_sos * 6 + n_sos * 2 * ch].reshape((n_sos, 2, ch))
    scale = work[n_sos * 6 + n_sos * 2 * ch :]
    activation = scale.shape[0] > 0
    for i in range(n):
        for c in range(ch):
            e = _sections(abs(_sections(x[i, c], sos, z, c, 0, n_high)), sos, z, c, n_high, n_sos)
            if i == n - 1:
                out[n, c] = e
            if activation:
                e = min(max(e * scale[c], 0.0), 1.0)
            out[i, c] = e
    return -1
