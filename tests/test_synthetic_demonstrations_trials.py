"""Synthetic demonstrations (repro.synthetic.demonstrations.trials) against their ground truth.

The clean reference replayed on Baxter pokes each circle within 1 cm and never
penetrates the obstacle; IK error < 1 mm along the whole path; same seed -> identical, other
seed -> different; fatigue measurably increases tremor power (8-12 Hz) and path deviation.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.signal import periodogram
from scipy.stats import spearmanr

from repro.sim.baxter import Baxter
from repro.sim.scene import TaskScene, poke_errors
from repro.synthetic.demonstrations import (
    make_demonstrations,
    path_deviation,
    tremor_band_power,
)
from repro.synthetic.session import make_session

FS = 50.0


@pytest.fixture(scope="module")
def demos():
    return make_demonstrations(make_session(0), fs=FS)


@pytest.fixture(scope="module")
def robot():
    with Baxter(scene=TaskScene()) as b:
        yield b


def test_reference_replay_pokes_each_circle_within_1_cm(demos, robot):
    tip = robot.replay(demos.reference_joints)
    pe = poke_errors(tip, demos.scene)
    assert pe.distance_m.max() < 0.01
    assert pe.distance_m.max() < 1e-4  # in fact the IK tolerance
    # ... in the task order, and at the reference's poke events.
    assert np.all(np.diff(pe["sample"]) > 0)
    events = demos.reference_events.set_index("event").time_s
    for name in "ABC":
        k = int(np.argmin(np.abs(demos.reference_times - events[f"poke_{name}"])))
        assert np.linalg.norm(tip[k] - demos.scene.circle_centers[name]) < 1e-4


def test_reference_never_penetrates_the_obstacle_or_the_table(demos, robot):
    cl = robot.obstacle_clearance(demos.reference_joints)
    assert cl.pen_m.min() > -1e-4  # touches only the rest place (distance ~ 0)
    assert cl.arm_m.min() > 0.02  # the arm's links keep clear of O
    assert cl.tip_height_m.min() > -1e-4  # touches the table only when poking
    # The pen touches O only at the rest place, at the start and the end: one second after
    # leaving it and until one second before returning, it keeps more than 2 cm away.
    events = demos.reference_events.set_index("event").time_s
    t = demos.reference_times
    middle = (t > events["leave_rest"] + 1.0) & (t < events["reach_rest"] - 1.0)
    assert cl.pen_m[middle].min() > 0.02
    assert cl.pen_m[0] == pytest.approx(0.0, abs=1e-4) and cl.pen_m[-1] == pytest.approx(0.0, abs=1e-4)


def test_reference_ik_error_below_1_mm_along_the_whole_path(demos, robot):
    tip = robot.tip_path(demos.reference_joints)
    err = np.linalg.norm(tip - demos.reference_tip, axis=1)
    assert err.max() < 1e-3
    assert err.max() < 1e-4
    assert demos.params["reference_ik_max_error_m"] < 1e-4
    # Pen straight down everywhere, inside the joint limits, no branch jumps.
    axes = np.array([robot.pen_axis(q) for q in demos.reference_joints[::25]])
    np.testing.assert_allclose(axes, np.tile([0, 0, -1.0], (len(axes), 1)), atol=1e-3)
    assert np.all(demos.reference_joints > robot.lower) and np.all(demos.reference_joints < robot.upper)
    assert np.abs(np.diff(demos.reference_joints, axis=0)).max() < 0.05
    # Same tip at start and end -> same joints (the redundancy is resolved the same way).
    np.testing.assert_allclose(demos.reference_joints[0], demos.reference_joints[-1], atol=1e-4)


def test_trials_follow_the_session(demos):
    session = make_session(0)
    assert demos.n_trials == 30
    np.testing.assert_array_equal(demos.fatigue, session.fatigue)
    for q, t, tip, phase, _f, dur in zip(
        demos.joints, demos.times, demos.tip, demos.phase_s, demos.fatigue, session.durations_s
    ):
        n = int(round(dur * FS)) + 1
        assert q.shape == (n, 7) and t.shape == (n,) and tip.shape == (n, 3) and phase.shape == (n,)
        np.testing.assert_allclose(np.diff(t), 1 / FS)
        assert np.all(np.diff(phase) > 0)  # the time warp never runs backwards
        assert phase[0] == 0 and phase[-1] == pytest.approx(demos.reference_times[-1])
    assert demos.joint_names == (
        "right_s0",
        "right_s1",
        "right_e0",
        "right_e1",
        "right_w0",
        "right_w1",
        "right_w2",
    )


def test_every_trial_is_kinematically_consistent_and_does_the_task(demos, robot):
    scene = demos.scene
    for q, tip, phase, dev, trem in zip(
        demos.joints, demos.tip, demos.phase_s, demos.deviation, demos.tremor
    ):
        # The recorded tip is the replay of the joints, and follows reference + offsets (truth).
        np.testing.assert_allclose(robot.replay(q[::10]), tip[::10], atol=1e-7)
        ref = np.column_stack(
            [np.interp(phase, demos.reference_times, demos.reference_tip[:, k]) for k in range(3)]
        )
        assert np.linalg.norm(tip - (ref + dev + trem), axis=1).max() < 1e-3
        # Same start and end place; pokes A, B and C inside the circles; no penetration.
        assert np.linalg.norm(tip[0] - scene.rest_position) < 1e-3
        assert np.linalg.norm(tip[-1] - scene.rest_position) < 1e-3
        assert poke_errors(tip, scene).distance_m.max() < 0.01
        assert scene.obstacle_signed_distance(tip).min() > -1e-4
        assert scene.height_above_table(tip).min() > -1e-4
        assert np.all(q >= robot.lower) and np.all(q <= robot.upper)


def test_fatigued_trials_keep_the_arm_clear_of_the_obstacle(demos, robot):
    worst = int(np.argmax(demos.deviation_rms_m))
    cl = robot.obstacle_clearance(demos.joints[worst][::3])
    assert cl.min_m > -1e-4


def test_same_seed_identical_other_seed_different():
    a = make_demonstrations(make_session(3, n_trials=5), fs=FS)
    b = make_demonstrations(make_session(3, n_trials=5), fs=FS)
    c = make_demonstrations(make_session(4, n_trials=5), fs=FS)
    for qa, qb in zip(a.joints, b.joints):
        np.testing.assert_array_equal(qa, qb)
    assert any(qa.shape != qc.shape or not np.allclose(qa, qc) for qa, qc in zip(a.joints, c.joints))
    np.testing.assert_array_equal(a.reference_joints, c.reference_joints)  # the truth is shared


def test_fatigue_increases_tremor_power_in_the_8_12_hz_band(demos):
    power_tip = np.array([tremor_band_power(t, FS).sum() for t in demos.tip])
    power_joints = np.array([tremor_band_power(q, FS).sum() for q in demos.joints])
    assert spearmanr(demos.fatigue, power_tip)[0] > 0.9
    assert spearmanr(demos.fatigue, power_joints)[0] > 0.9
    order = np.argsort(demos.fatigue)
    assert power_tip[order[-5:]].mean() > 20 * power_tip[order[:5]].mean()
    # The band power recovers the true tremor amplitude (RMS per axis) within 20 %.
    estimate = np.sqrt(power_tip / 3)
    np.testing.assert_allclose(estimate / demos.tremor_rms_m, 1.0, atol=0.2)


def test_fatigue_increases_path_deviation(demos):
    dev = np.array([path_deviation(t, demos.reference_tip).mean() for t in demos.tip])
    assert spearmanr(demos.fatigue, dev)[0] > 0.8
    assert spearmanr(demos.deviation_rms_m, dev)[0] > 0.8
    order = np.argsort(demos.fatigue)
    assert dev[order[-5:]].mean() > 3 * dev[order[:5]].mean()


def test_fatigue_makes_timing_slower_and_more_uneven(demos):
    uneven = np.array(
        [
            np.sqrt(np.mean((ph - t * demos.reference_times[-1] / t[-1]) ** 2))
            for ph, t in zip(demos.phase_s, demos.times)
        ]
    )
    assert spearmanr(demos.fatigue, uneven)[0] > 0.5
    assert spearmanr(demos.fatigue, [t[-1] for t in demos.times])[0] > 0.5


def test_tremor_is_in_the_physiological_band(demos):
    trem = demos.tremor[-1]
    f, pxx = periodogram(trem, fs=FS, axis=0)
    in_band = pxx[(f >= 7.5) & (f <= 12.5)].sum() / pxx.sum()
    assert in_band > 0.9


def test_bad_input_is_rejected():
    session = make_session(0, n_trials=4)
    with pytest.raises(TypeError, match="session"):
        make_demonstrations("session")
    with pytest.raises(ValueError, match="fs"):
        make_demonstrations(session, fs=20.0)  # Nyquist below the tremor band
    with pytest.raises(ValueError, match="tremor_m"):
        make_demonstrations(session, tremor_m=(-1e-4, 1e-3))


# --------------------------------------------------------------- systematic error, trial subsets
#: SHA-256 of session 0's joints (rounded to 1e-9 rad) with the defaults: the systematic error and
#: the trial subsets must leave them bit-identical.  (Updated once when the pen tip's forward
#: kinematics moved from PyBullet's single-precision link frame to double precision, which moves
#: the joints by up to 2.2e-7 rad through the Newton correction.)
_DEFAULT_JOINTS_SHA256 = "fdb3491a3c22add6092bf4f2d9a5a6c30a4951ec70914955fca2aaf0f3ea29a0"


def test_default_output_is_unchanged_by_the_new_options(demos):
    import hashlib

    digest = hashlib.sha256()
    for q in demos.joints:
        digest.update(np.round(q, 9).tobytes())
    assert digest.hexdigest() == _DEFAULT_JOINTS_SHA256
    assert all(not np.any(s) for s in demos.systematic)
    assert "systematic" not in demos.params and "trials" not in demos.params


def test_a_subset_of_trials_is_the_same_as_in_the_full_session(demos):
    sub = make_demonstrations(make_session(0), fs=FS, trials=[23, 1, 8])
    for k, t in enumerate([23, 1, 8]):
        assert np.array_equal(sub.joints[k], demos.joints[t - 1])
        assert np.array_equal(sub.deviation[k], demos.deviation[t - 1])
    assert sub.params["trials"] == (23, 1, 8)


@pytest.fixture(scope="module")
def tired_pair():
    """The two most fatigued trials of session 0, without and with the systematic error (severity 1)."""
    session = make_session(0)
    trials = [29, 30]
    off = make_demonstrations(session, fs=FS, trials=trials)
    on = make_demonstrations(session, fs=FS, trials=trials, systematic=1.0)
    return session, trials, off, on


def test_systematic_error_moves_the_pen_by_its_truth(tired_pair):
    _, _, off, on = tired_pair
    for k in range(2):
        # the random components are drawn exactly as without it: the tip moves by the truth alone
        assert np.array_equal(on.deviation[k], off.deviation[k])
        moved = on.tip[k] - off.tip[k]
        assert np.max(np.linalg.norm(moved - on.systematic[k], axis=1)) < 1e-3


def test_systematic_error_sags_the_lifted_segments_and_shortens_the_pokes(tired_pair):
    from repro.synthetic.demonstrations import SAG_M, UNDERSHOOT_M

    session, trials, _, on = tired_pair
    scene = on.scene
    for k, t in enumerate(trials):
        f = session.fatigue[t - 1]
        sys_k, tip = on.systematic[k], on.tip[k]
        # sag: down (never up), as deep as SAG_M * F where the pen is lifted well above the table
        assert np.all(sys_k[:, 2] <= 0)
        assert -sys_k[:, 2].min() == pytest.approx(SAG_M * f, rel=0.1)
        # shortfall: horizontal, at most UNDERSHOOT_M * F, pointing towards O where the pen touches
        horizontal = np.linalg.norm(sys_k[:, :2], axis=1)
        assert horizontal.max() == pytest.approx(UNDERSHOOT_M * f, rel=0.1)
        big = horizontal > 0.5 * horizontal.max()
        towards = np.asarray(scene.obstacle_xy) - tip[big, :2]
        assert np.all(np.sum(towards * sys_k[big, :2], axis=1) > 0)
        # the systematic error does not average out over a trial (mean sag clearly below zero)
        assert sys_k[:, 2].mean() < -0.2 * SAG_M * f


def test_systematic_and_trials_bad_input_is_rejected():
    session = make_session(0)
    with pytest.raises(ValueError, match="systematic"):
        make_demonstrations(session, systematic=-1.0)
    with pytest.raises(ValueError, match="systematic"):
        make_demonstrations(session, systematic=float("nan"))
    for bad in ([0], [31], [2, 2], [], [1.5]):
        with pytest.raises(ValueError, match="trials"):
            make_demonstrations(session, trials=bad)
