"""Dynamic time warping (paper 1, Sec. 5.3, Fig. 7): exact DTW of multivariate series and the
alignment of several demonstrations onto one reference time base.

Distance definition (ours, identical to ``dtaidistance``'s, which computes it in C): with the local
cost ``c(i, j) = ||a_i - b_j||^2`` (squared Euclidean over the joints, "dependent" DTW), the
accumulated cost ``D(i, j) = c(i, j) + min(D(i-1, j), D(i, j-1), D(i-1, j-1))`` and the distance is
``sqrt(D(n-1, m-1))``, i.e. the square root of the summed squared Euclidean costs along the optimal
path.  The path is a (L, 2) int array of ``(i, j)`` index pairs from (0, 0) to (n-1, m-1), monotone
with unit steps.

Sakoe-Chiba band (``window=w``, dtaidistance's convention): cell (i, j) is allowed when
``i - j < max(0, n - m) + w`` and ``j - i < max(0, m - n) + w``.  A band that is too narrow
silently returns a larger cost than the exact DTW; :class:`DTWResult.touches_band` flags a path
that runs along the band's edge, which is the symptom (the exact path would likely leave the band).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from dtaidistance import dtw as _dtw
from dtaidistance import dtw_ndim as _dtw_ndim

from repro import limits
from repro._checks import as_float_array, as_index_pairs, as_int
from repro._constraints import Array, Instance, Interval, validate_params

_WINDOW = [Interval(int, 0, limits.MAX_SAMPLES), None]


def _demonstrations():
    return [np.linspace(0.0, 1.0, 40)[:, None] * k for k in (1.0, 2.0, 3.0)]


_DEMONSTRATIONS = Instance(list, tuple, example=_demonstrations)

__all__ = ["DTWResult", "Alignment", "dtw", "warp_to_reference", "align_demonstrations"]


@dataclass(frozen=True)
class DTWResult:
    """Result of :func:`dtw`.

    Attributes
    ----------
    distance : sqrt of the summed squared Euclidean costs along the optimal path (see module doc).
    path : (L, 2) int array of index pairs (i into ``a``, j into ``b``).
    window : the Sakoe-Chiba half-width used, or ``None`` for exact (unconstrained) DTW.
    touches_band : True when the path has a cell on the edge of the band (only possible with a
        window that actually constrains the matrix); the distance may then exceed the exact one.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.align import dtw
    >>> res = dtw([0.0, 1.0, 2.0, 3.0], [0.0, 0.0, 1.0, 2.0, 3.0])
    >>> res.distance, res.path.tolist(), res.window, res.touches_band
    (0.0, [[0, 0], [0, 1], [1, 2], [2, 3], [3, 4]], None, False)
    """

    distance: float
    path: np.ndarray
    window: int | None
    touches_band: bool


def _as_series(x, name: str) -> np.ndarray:
    arr = as_float_array(x, name, ndim=(1, 2), min_samples=1)
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.shape[1] == 0:
        raise ValueError(f"{name} has no channels (shape {arr.shape})")
    return np.ascontiguousarray(arr)


def _band_edges(n: int, m: int, window: int) -> tuple[int, int]:
    """Largest allowed i - j and j - i inside the band (dtaidistance's convention)."""
    return max(0, n - m) + window - 1, max(0, m - n) + window - 1


@validate_params({"a": Array((1, 2)), "b": Array((1, 2)), "window": _WINDOW})
def dtw(a, b, window=None) -> DTWResult:
    """Exact (or band-constrained) multivariate DTW between two series, via dtaidistance's C code.

    Parameters
    ----------
    a : array_like, shape (n,) or (n, d)
        Samples x channels (e.g. joint angles, rad).
    b : array_like, shape (m,) or (m, d)
        The same number of channels as ``a``.
    window : int or None, default None
        None for exact DTW, or a Sakoe-Chiba half-width in samples (>= 1).

    Returns
    -------
    DTWResult with ``distance`` (same units as the series), ``path`` and ``touches_band``.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.align import dtw
    >>> t = np.linspace(0.0, 1.0, 50)
    >>> a = np.column_stack([np.sin(2 * np.pi * t), np.cos(2 * np.pi * t)])  # two joints, rad
    >>> b = np.column_stack([np.sin(2 * np.pi * t**1.5), np.cos(2 * np.pi * t**1.5)])  # the same, warped
    >>> print(f"DTW {dtw(a, b).distance:.3f} rad, no warping {np.sqrt(((a - b) ** 2).sum()):.3f} rad")
    DTW 0.311 rad, no warping 4.668 rad
    >>> dtw(a, b, window=5).path.shape[1]
    2
    >>> dtw(a, b[:, :1])
    Traceback (most recent call last):
        ...
    ValueError: a and b must have the same number of channels, got 2 and 1
    """
    a = _as_series(a, "a")
    b = _as_series(b, "b")
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"a and b must have the same number of channels, got {a.shape[1]} and {b.shape[1]}")
    n, m = a.shape[0], b.shape[0]
    kwargs = {}
    if window is not None:
        window = as_int(window, "window", minimum=1)
        kwargs["window"] = window
    # use_c=True always: the pure-Python default is ~500x slower.
    if a.shape[1] == 1:
        path, dist = _dtw.warping_path(a[:, 0], b[:, 0], include_distance=True, use_c=True, **kwargs)
    else:
        path, dist = _dtw_ndim.warping_path(a, b, include_distance=True, use_c=True, **kwargs)
    path = np.asarray(path, dtype=np.int64).reshape(-1, 2)
    touches = False
    if window is not None:
        lo, hi = _band_edges(n, m, window)
        diff = path[:, 0] - path[:, 1]
        # An edge constrains only if the diagonal just outside it exists in the matrix.
        if lo + 1 <= n - 1 and np.any(diff == lo):
            touches = True
        if hi + 1 <= m - 1 and np.any(-diff == hi):
            touches = True
    return DTWResult(distance=float(dist), path=path, window=window, touches_band=touches)


@validate_params(
    {
        "series": Array((1, 2)),
        "path": Array(2, columns=2),
        "n_reference": Interval(int, 1, limits.MAX_SAMPLES),
    }
)
def warp_to_reference(series, path, n_reference: int) -> np.ndarray:
    """Resample ``series`` onto the reference time base along a DTW path.

    Each reference index ``i`` gets the mean of the samples of ``series`` matched to it by ``path``
    (pairs ``(i_reference, j_series)``), so the output has exactly ``n_reference`` samples.

    Parameters
    ----------
    series : (m,) or (m, d) array.
    path : (L, 2) int array from :func:`dtw` (reference first, series second).
    n_reference : number of reference samples.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.align import dtw, warp_to_reference
    >>> ref = np.array([0.0, 1.0, 2.0, 3.0])
    >>> slow = np.array([0.0, 0.0, 1.0, 1.0, 2.0, 3.0])
    >>> warp_to_reference(slow, dtw(ref, slow).path, len(ref))
    array([0., 1., 2., 3.])
    """
    x = _as_series(series, "series")
    p = as_index_pairs(path, "path")
    n_reference = as_int(n_reference, "n_reference", minimum=1)
    if p[:, 1].min() < 0 or p[:, 1].max() >= x.shape[0]:
        # a negative index would silently wrap around to the end of the series
        raise ValueError(f"path's series indices must lie in 0..{x.shape[0] - 1}")
    if p[:, 0].min() < 0 or p[:, 0].max() != n_reference - 1:
        raise ValueError(f"path's reference indices must lie in 0..{n_reference - 1} and reach its end")
    sums = np.zeros((n_reference, x.shape[1]))
    np.add.at(sums, p[:, 0], x[p[:, 1]])
    counts = np.bincount(p[:, 0], minlength=n_reference)
    if np.any(counts == 0):
        raise ValueError("path skips reference indices; it is not a DTW path")
    out = sums / counts[:, None]
    return out if np.ndim(series) == 2 else out[:, 0]


@dataclass(frozen=True)
class Alignment:
    """Demonstrations aligned onto one reference time base (:func:`align_demonstrations`).

    Attributes
    ----------
    aligned : (n_demos, n_reference, d) array, every demonstration resampled onto the reference.
    reference : index of the reference demonstration in the input list.
    results : one :class:`DTWResult` per demonstration (reference first in each pair).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.align import align_demonstrations
    >>> t = np.linspace(0.0, 1.0, 40)
    >>> demos = [np.column_stack([np.sin(np.pi * t**p), t**p]) for p in (1.0, 1.3, 0.8)]
    >>> al = align_demonstrations(demos, reference=0)
    >>> al.aligned.shape, al.reference, len(al.results)
    ((3, 40, 2), 0, 3)
    >>> np.round(al.distances, 3), al.any_touches_band
    (array([0.   , 0.138, 0.148]), False)
    """

    aligned: np.ndarray
    reference: int
    results: tuple

    @property
    def distances(self) -> np.ndarray:
        return np.array([r.distance for r in self.results])

    @property
    def any_touches_band(self) -> bool:
        return any(r.touches_band for r in self.results)


@validate_params(
    {"demonstrations": _DEMONSTRATIONS, "reference": Interval(int, 0, limits.MAX_TRIALS), "window": _WINDOW}
)
def align_demonstrations(demonstrations, reference: int = 0, window=None) -> Alignment:
    """DTW-align several multivariate demonstrations onto the time base of one of them.

    All channels share one warping (dependent DTW), so the joints of a demonstration stay
    synchronous.

    Parameters
    ----------
    demonstrations : sequence of array_like, each shape (n_i, d)
        Samples x joints; lengths may differ.
    reference : int, default 0
        Index of the demonstration whose time base is used.
    window : int or None, default None
        Sakoe-Chiba half-width passed to :func:`dtw` (None: exact).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.align import align_demonstrations
    >>> t = np.linspace(0.0, 1.0, 60)
    >>> demos = [np.column_stack([np.sin(np.pi * t**p), np.cos(np.pi * t**p)]) for p in (1.0, 1.4, 0.7)]
    >>> al = align_demonstrations(demos, window=20)
    >>> al.aligned.shape
    (3, 60, 2)
    >>> print(f"largest aligned error {np.abs(al.aligned - al.aligned[0]).max():.2f} rad")
    largest aligned error 0.07 rad
    """
    if isinstance(demonstrations, np.ndarray) and demonstrations.ndim == 3:
        demonstrations = list(demonstrations)
    if not isinstance(demonstrations, (list, tuple)) or len(demonstrations) == 0:
        raise ValueError("demonstrations must be a non-empty sequence of (samples, joints) arrays")
    demos = [_as_series(d, f"demonstrations[{i}]") for i, d in enumerate(demonstrations)]
    d0 = demos[0].shape[1]
    for i, d in enumerate(demos):
        if d.shape[1] != d0:
            raise ValueError(f"demonstrations[{i}] has {d.shape[1]} joints, demonstrations[0] has {d0}")
    reference = as_int(reference, "reference", minimum=0)
    if reference >= len(demos):
        raise ValueError(f"reference must be < {len(demos)}, got {reference}")
    ref = demos[reference]
    results = tuple(dtw(ref, d, window=window) for d in demos)
    aligned = np.stack([warp_to_reference(d, r.path, ref.shape[0]) for d, r in zip(demos, results)])
    return Alignment(aligned=aligned, reference=reference, results=results)
