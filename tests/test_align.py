"""DTW (repro.align) against a plain O(nm) dynamic program, band-edge reporting, alignment."""

from __future__ import annotations

import numpy as np
import pytest

from repro.align import align_demonstrations, dtw, warp_to_reference


def reference_dtw(a, b, window=None):
    """Textbook DTW: squared Euclidean local cost, sqrt of the accumulated cost; band as dtaidistance."""
    a = np.atleast_2d(np.asarray(a, float).T).T
    b = np.atleast_2d(np.asarray(b, float).T).T
    n, m = len(a), len(b)
    D = np.full((n + 1, m + 1), np.inf)
    D[0, 0] = 0.0
    for i in range(n):
        for j in range(m):
            if window is not None and not (i - j < max(0, n - m) + window and j - i < max(0, m - n) + window):
                continue
            cost = float(np.sum((a[i] - b[j]) ** 2))
            D[i + 1, j + 1] = cost + min(D[i, j + 1], D[i + 1, j], D[i, j])
    # Backtrack (diagonal first on ties, as dtaidistance does).
    path = [(n - 1, m - 1)]
    i, j = n, m
    while (i, j) != (1, 1):
        steps = [(D[i - 1, j - 1], (i - 1, j - 1)), (D[i - 1, j], (i - 1, j)), (D[i, j - 1], (i, j - 1))]
        _, (i, j) = min(steps, key=lambda s: s[0])
        path.append((i - 1, j - 1))
    return np.sqrt(D[n, m]), np.array(path[::-1])


def path_cost(a, b, path):
    a = np.atleast_2d(np.asarray(a, float).T).T
    b = np.atleast_2d(np.asarray(b, float).T).T
    return np.sqrt(np.sum((a[path[:, 0]] - b[path[:, 1]]) ** 2))


@pytest.mark.parametrize("shape", [(17, 23, 1), (30, 21, 3), (25, 25, 7)])
def test_dtw_matches_plain_dynamic_program(shape):
    n, m, d = shape
    rng = np.random.default_rng(n * m + d)
    a = np.cumsum(rng.standard_normal((n, d)), axis=0)
    b = np.cumsum(rng.standard_normal((m, d)), axis=0)
    if d == 1:
        a, b = a[:, 0], b[:, 0]
    ours = dtw(a, b)
    dist, path = reference_dtw(a, b)
    assert ours.distance == pytest.approx(dist, rel=1e-12)
    np.testing.assert_array_equal(ours.path, path)
    assert path_cost(a, b, ours.path) == pytest.approx(ours.distance, rel=1e-12)
    assert not ours.touches_band and ours.window is None


def test_banded_dtw_matches_program_and_flags_the_edge():
    t = np.linspace(0, 1, 60)
    a = np.sin(2 * np.pi * t)
    b = np.sin(2 * np.pi * np.clip(t - 0.25, 0, 1))  # a 15-sample lag: needs a wide band
    exact = dtw(a, b)
    narrow = dtw(a, b, window=3)
    dist, _ = reference_dtw(a, b, window=3)
    assert narrow.distance == pytest.approx(dist, rel=1e-12)
    assert narrow.distance > 1.5 * exact.distance  # the too-narrow band inflates the cost ...
    assert narrow.touches_band  # ... and says so
    wide = dtw(a, b, window=30)
    assert wide.distance == pytest.approx(exact.distance, rel=1e-12)
    assert not wide.touches_band


def test_path_is_a_valid_warping_path():
    rng = np.random.default_rng(3)
    r = dtw(rng.standard_normal((40, 2)), rng.standard_normal((55, 2)))
    assert tuple(r.path[0]) == (0, 0) and tuple(r.path[-1]) == (39, 54)
    steps = np.diff(r.path, axis=0)
    assert np.all((steps >= 0) & (steps <= 1)) and np.all(steps.sum(axis=1) >= 1)


def test_alignment_recovers_a_known_time_warp():
    t_ref = np.linspace(0, 1, 200)
    curve = lambda u: np.column_stack([np.sin(3 * np.pi * u), np.cos(2 * np.pi * u) * u])  # noqa: E731
    reference = curve(t_ref)
    t_slow = np.linspace(0, 1, 310)
    warped = curve(t_slow**1.4)  # same path, different timing and length
    al = align_demonstrations([reference, warped], reference=0)
    assert al.aligned.shape == (2, 200, 2)
    np.testing.assert_allclose(al.aligned[0], reference)
    # After DTW the warped demonstration lies on the reference time base (error ~ one sample step).
    assert np.max(np.abs(al.aligned[1] - reference)) < 0.06
    assert np.max(np.abs(warped[:200] - reference)) > 0.5  # without alignment it does not
    assert al.distances[0] == 0.0


def test_warp_to_reference_averages_matched_samples():
    path = np.array([[0, 0], [0, 1], [1, 2], [2, 3], [2, 4]])
    out = warp_to_reference(np.array([0.0, 2.0, 5.0, 6.0, 8.0]), path, 3)
    np.testing.assert_allclose(out, [1.0, 5.0, 7.0])


def test_bad_input_raises():
    with pytest.raises(ValueError, match="channels"):
        dtw(np.zeros((5, 2)), np.zeros((5, 3)))
    with pytest.raises(ValueError, match="NaN"):
        dtw([0.0, np.nan, 1.0], [0.0, 1.0])
    with pytest.raises(ValueError, match="at least 1|fewer than 1"):
        dtw([], [1.0])
    with pytest.raises(ValueError, match="window"):
        dtw([0.0, 1.0], [0.0, 1.0], window=0)
    with pytest.raises(ValueError, match="joints"):
        align_demonstrations([np.zeros((5, 7)), np.zeros((6, 6))])
    with pytest.raises(ValueError, match="non-empty"):
        align_demonstrations([])


def test_warp_to_reference_refuses_indices_outside_the_series():
    series = np.array([0.0, 2.0, 5.0, 6.0, 8.0])
    # A negative series index used to wrap around to the end of the series.
    with pytest.raises(ValueError, match="series indices"):
        warp_to_reference(series, np.array([[0, 0], [1, -1], [2, 4]]), 3)
    with pytest.raises(ValueError, match="series indices"):
        warp_to_reference(series, np.array([[0, 0], [1, 5], [2, 4]]), 3)
    with pytest.raises(ValueError, match="reference indices"):
        warp_to_reference(series, np.array([[-1, 0], [0, 1], [1, 2], [2, 4]]), 3)
    with pytest.raises(TypeError, match="integer"):
        warp_to_reference(series, np.array([[0, 0], [1, 1.5], [2, 4]]), 3)
    with pytest.raises(TypeError, match="path"):
        warp_to_reference(series, "path", 3)
    with pytest.raises(ValueError, match="path"):
        warp_to_reference(series, np.zeros((0, 2), dtype=int), 3)
