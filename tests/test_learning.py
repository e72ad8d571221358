"""The learning pipeline (repro.learning): known curves, weighted means, bad input, one session."""

from __future__ import annotations

import numpy as np
import pytest

from repro.learning import (
    PAPER_WEIGHTS,
    aligned_errors,
    aligned_rmse,
    compare_weighting,
    learn_trajectory,
    session_claim,
)

DT = 0.02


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
    learned = learn_trajectory(demos, PAPER_WEIGHTS, DT)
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
        learned = learn_trajectory(demos, weights, DT, reference=0, align=False)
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
    cmp = compare_weighting(demos, PAPER_WEIGHTS, DT, clean)
    assert cmp.ratio_joint < 0.9
    assert np.isnan(cmp.ratio_pen) and list(cmp.errors.model) == ["weighted", "equal"]


def test_bad_input_raises():
    good = warped_copies(2)
    with pytest.raises(ValueError, match="joints"):
        learn_trajectory([good[0], good[1][:, :2]], [1, 1], DT)
    bad = good[0].copy()
    bad[5, 1] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        learn_trajectory([bad, good[1]], [1, 1], DT)
    with pytest.raises(ValueError, match=">= 0"):
        learn_trajectory(good, [1, -1], DT)
    with pytest.raises(ValueError, match="NaN"):
        learn_trajectory(good, [1, np.nan], DT)
    with pytest.raises(ValueError, match="all zero"):
        learn_trajectory(good, [0, 0], DT)
    with pytest.raises(ValueError, match="entries"):
        learn_trajectory(good, [1, 1, 1], DT)
    with pytest.raises(ValueError, match="fewer than"):
        learn_trajectory([g[:5] for g in good], [1, 1], DT, lowpass_hz=None)
    with pytest.raises(ValueError, match="non-empty"):
        learn_trajectory([], [], DT)
    with pytest.raises(ValueError, match="at least 3"):
        learn_trajectory([np.empty((0, 3))], [1], DT)
    with pytest.raises(ValueError, match="equal length"):
        learn_trajectory(good, [1, 1], DT, align=False)
    with pytest.raises(ValueError, match="Nyquist"):
        learn_trajectory(good, [1, 1], DT, lowpass_hz=30.0)


@pytest.fixture(scope="module")
def claim():
    # 25 Hz recording (the notebooks' quick mode) keeps this under ~10 s; same pipeline as 50 Hz.
    return session_claim(0, rate_hz=25.0)


def test_session_claim_on_baxter(claim):
    # The learned task, replayed on Baxter, pokes A, B and C within 2 cm and does not hit O.
    weighted = claim.pokes[claim.pokes.model == "weighted"]
    assert list(weighted.circle) == ["A", "B", "C"]
    assert weighted.distance_m.max() < 0.02  # measured 1.9 mm
    cl = claim.clearance.set_index("model")
    assert not cl.hits_obstacle["weighted"]
    assert cl.arm_min_m["weighted"] > 0.01  # measured 4.1 cm
    assert cl.pen_min_m["weighted"] > 0.005  # measured 1.8 cm away from the rest place
    assert cl.rest_penetration_m["weighted"] < 0.01  # measured 3.6 mm pressed into O's top at rest
    # six trials, three each side of the onset, with the paper's weights
    assert np.all(claim.trials[:3] < claim.onset) and np.all(claim.trials[3:] > claim.onset)
    np.testing.assert_allclose(claim.weights, PAPER_WEIGHTS)
    # the replayed pen path is the forward kinematics of the learned joints
    assert claim.tips["weighted"].shape == (claim.comparison.weighted.joints.shape[0], 3)


def test_session_claim_errors_on_the_default_seed(claim):
    # Measured on seed 0 at 25 Hz: joint RMSE 0.0228 rad weighted vs 0.0264 equal (ratio 0.86);
    # pen 8.1 mm vs 8.6 mm (0.94; at 50 Hz 1.05): the 16-component GMR's own error (6 mm on the
    # clean reference) is as large as the fatigue effect on the pen path -- see the Fig. 10 notebook.
    assert claim.comparison.ratio_joint < 0.95
    errors = claim.comparison.errors.set_index("model")
    assert errors.pen_rmse_m.max() < 0.012
    assert errors.joint_rmse_rad.max() < 0.04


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


def test_select_trials_estimates_the_onset_from_semg_and_splits_three_and_three():
    from repro.learning import select_trials
    from repro.synthetic.session import make_session

    session = make_session(0)
    measured = select_trials(session)
    truth = select_trials(session, onset_from="truth")
    assert abs(measured.onset - session.onset_trial) < 2.0  # the Fig. 6 chain on synthetic sEMG
    for sel in (measured, truth):
        assert len(sel.trials) == 6
        assert (sel.trials < sel.onset).sum() == 3 and (sel.trials > sel.onset).sum() == 3
        np.testing.assert_array_equal(sel.weights, PAPER_WEIGHTS)
    factors = select_trials(session, weights="factors")
    assert np.all(np.diff(factors.weights) <= 0) and factors.weights.max() <= 1
    with pytest.raises(ValueError, match="onset_from"):
        select_trials(session, onset_from="guess")
    with pytest.raises(ValueError, match="weights"):
        select_trials(session, weights="equal")
