"""The learning method (repro.learning): known curves, weighted means, weight scale, bad input."""

from __future__ import annotations

import numpy as np
import pytest

from repro.learning import (
    PAPER_WEIGHTS,
    aligned_errors,
    aligned_rmse,
    compare_weighting,
    learn_trajectory,
)

FS = 50.0  # Hz


def task_curve(u):
    """A 3-joint movement that starts and ends at rest at the same place (like the paper's task)."""
    env = np.sin(np.pi * u) ** 2
    return np.column_stack(
        [0.2 + 0.4 * env * np.sin(4 * np.pi * u), -0.5 + 0.3 * env, 0.1 * env * np.cos(2 * np.pi * u)]
    )


def warped_copies(n_copies=6, seed=0, n=600):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n_copies):
        m = int(n * rng.uniform(0.9, 1.3))
        u = np.linspace(0, 1, m)
        a = rng.normal(0, 0.15)
        out.append(task_curve(u + a * np.sin(np.pi * u) / np.pi))  # same path, other timing
    return out


def test_pipeline_reproduces_a_known_curve_from_warped_copies():
    demos = warped_copies()
    learned = learn_trajectory(demos, PAPER_WEIGHTS, FS)
    truth = task_curve(np.linspace(0, 1, 600))
    err = aligned_rmse(learned.joints, truth)
    assert err < 0.01  # rad, on a 0.8 rad movement (measured 2e-3)
    assert learned.joints.shape == learned.aligned.shape[1:]
    assert learned.aligned.shape[0] == 6 and len(learned.models) == 3
    # the reference time base is the demonstration with the largest weight
    assert learned.alignment.reference == 0 and learned.t.size == demos[0].shape[0]
    # start and goal are kept (the task returns to its start)
    np.testing.assert_allclose(learned.joints[0], truth[0], atol=1e-4)
    np.testing.assert_allclose(learned.joints[-1], truth[-1], atol=5e-3)


def test_weighted_pipeline_follows_the_weighted_mean_of_offset_copies():
    # Six copies of the curve offset by 0..5 x 0.02 rad on joint 0 during the movement: the learned
    # offset follows the weighted mean 1.697 x 0.02; equal weights give 2.5 x 0.02.
    u = np.linspace(0, 1, 500)
    bump = np.sin(np.pi * u) ** 2
    demos = [task_curve(u) + np.outer(bump, [0.02 * i, 0, 0]) for i in range(6)]
    expected = np.dot(PAPER_WEIGHTS, np.arange(6)) / np.sum(PAPER_WEIGHTS)
    mid = slice(150, 350)
    for weights, target in ((PAPER_WEIGHTS, expected), (np.ones(6), 2.5)):
        learned = learn_trajectory(demos, weights, FS, reference=0, align=False)
        offset = (learned.joints[mid, 0] - task_curve(u)[mid, 0]) / (0.02 * bump[mid])
        assert np.median(offset) == pytest.approx(target, abs=0.15)


def test_compare_weighting_prefers_the_less_noisy_demonstrations():
    rng = np.random.default_rng(1)
    u = np.linspace(0, 1, 500)
    clean = task_curve(u)
    noise_rms = np.array([0.002, 0.004, 0.006, 0.03, 0.04, 0.05])  # fatigue: larger smooth deviations
    demos = []
    for r in noise_rms:
        dev = np.cumsum(rng.standard_normal((u.size, 3)), axis=0)
        dev -= np.linspace(dev[0], dev[-1], u.size)
        dev *= r / dev.std() * np.sin(np.pi * u)[:, None]
        demos.append(clean + dev)
    cmp = compare_weighting(demos, PAPER_WEIGHTS, FS, clean)
    assert cmp.ratio_joint < 0.9
    assert np.isnan(cmp.ratio_pen) and list(cmp.errors.model) == ["weighted", "equal"]


def test_bad_input_raises():
    good = warped_copies(2)
    with pytest.raises(ValueError, match="joints"):
        learn_trajectory([good[0], good[1][:, :2]], [1, 1], FS)
    bad = good[0].copy()
    bad[5, 1] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        learn_trajectory([bad, good[1]], [1, 1], FS)
    with pytest.raises(ValueError, match=r">= 0|in \[0"):
        learn_trajectory(good, [1, -1], FS)
    with pytest.raises(ValueError, match="NaN"):
        learn_trajectory(good, [1, np.nan], FS)
    with pytest.raises(ValueError, match="all zero"):
        learn_trajectory(good, [0, 0], FS)
    with pytest.raises(ValueError, match="entries"):
        learn_trajectory(good, [1, 1, 1], FS)
    with pytest.raises(ValueError, match="fewer than"):
        learn_trajectory([g[:5] for g in good], [1, 1], FS, lowpass_hz=None)
    with pytest.raises(ValueError, match=r"non-empty|weights=\[\] is not allowed"):
        learn_trajectory([], [], FS)
    with pytest.raises(ValueError, match="at least 3"):
        learn_trajectory([np.empty((0, 3))], [1], FS)
    with pytest.raises(ValueError, match="equal length"):
        learn_trajectory(good, [1, 1], FS, align=False)
    with pytest.raises(ValueError, match="Nyquist"):
        learn_trajectory(good, [1, 1], FS, lowpass_hz=30.0)


def test_aligned_errors_share_one_warping():
    u = np.linspace(0, 1, 300)
    truth = task_curve(u)
    shifted = task_curve(np.linspace(0, 1, 350) ** 1.2) + np.array([0.01, 0.0, -0.02])
    per_joint = aligned_errors(shifted, truth)
    assert per_joint.shape == (3,)
    assert np.sqrt(np.sum(per_joint**2)) == pytest.approx(aligned_rmse(shifted, truth), rel=1e-12)
    assert per_joint[0] == pytest.approx(0.01, abs=0.004) and per_joint[2] == pytest.approx(0.02, abs=0.004)
    with pytest.raises(ValueError, match="channels"):
        aligned_errors(shifted[:, :2], truth)


def test_learned_trajectory_does_not_depend_on_the_weights_scale():
    # The W-GMM's guard on N_k used to be absolute: weights x 1e-20 moved the result by 2 rad.
    demos = warped_copies(seed=3)
    ref = learn_trajectory(demos, PAPER_WEIGHTS, FS)
    for scale in (1e-20, 1e-10, 1e10, 1e20):
        other = learn_trajectory(demos, np.asarray(PAPER_WEIGHTS) * scale, FS)
        assert np.max(np.abs(other.joints - ref.joints)) < 1e-6
        np.testing.assert_allclose(other.forcing, ref.forcing, rtol=1e-6, atol=1e-6)


def test_fs_is_the_sampling_rate():
    demos = warped_copies(n_copies=3, n=300)
    learned = learn_trajectory(demos, [1, 1, 1], FS)
    assert learned.fs == FS
    assert learned.t[1] == pytest.approx(1 / FS)
    assert learned.t[-1] == pytest.approx((len(learned.t) - 1) / FS)
    with pytest.raises(ValueError, match="fs"):
        learn_trajectory(demos, [1, 1, 1], 0.0)
    with pytest.raises(TypeError, match="fs"):
        learn_trajectory(demos, [1, 1, 1], "50")
