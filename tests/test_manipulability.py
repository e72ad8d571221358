"""Human arm force manipulability (paper 2, Sec. II-C, Eq. 5-9, App. B): round trips and truths."""

import numpy as np
import pytest

from repro.manipulability import (
    DEFAULT_FLOOR,
    DEFAULT_SLOPE,
    LMP_Q,
    MMP_Q,
    MODEL_CENTER,
    PAPER_CENTER,
    ManipulabilityEstimator,
    arm_jacobian,
    arm_joint_angles,
    arm_positions,
    calibration_sweep,
    directional_manipulability,
    directional_terms,
    force_manipulability,
    kinect_chain_raw,
    kinect_to_robot,
    kinect_to_robot_transform,
    manipulability_from_positions,
    normalize_manipulability,
    pose_chain,
    sigmoid_calibration,
    skeleton_manipulability,
    torso_yaw,
)
from repro.synthetic.human import POSES, skeleton_stream

RNG = np.random.default_rng(0)
# random configurations away from the model's singularities (straight elbow, q2 = +-90 deg)
Q = np.column_stack(
    [
        RNG.uniform(-0.5, 2.0, 200),
        RNG.uniform(-1.2, 1.2, 200),
        RNG.uniform(-2.5, 2.5, 200),
        RNG.uniform(0.2, 2.6, 200),
    ]
)


def test_forward_kinematics_lengths_and_rest_pose():
    e, w = arm_positions(Q, 0.31, 0.26)
    np.testing.assert_allclose(np.linalg.norm(e, axis=1), 0.31, atol=1e-14)
    np.testing.assert_allclose(np.linalg.norm(w - e, axis=1), 0.26, atol=1e-14)
    e0, w0 = arm_positions([0, 0, 0, 0], 0.3, 0.25)
    np.testing.assert_allclose(w0, [0, 0, -0.55], atol=1e-15)
    _, w1 = arm_positions([np.pi / 2, 0, 0, 0], 0.3, 0.25)  # flexion raises the arm forwards
    np.testing.assert_allclose(w1, [0.55, 0, 0], atol=1e-15)


def test_joint_angles_positions_round_trip():
    e, w = arm_positions(Q)
    q = arm_joint_angles(np.zeros_like(e), e, w)
    np.testing.assert_allclose(q, Q, rtol=0, atol=1e-9)
    # any shoulder position: translation invariance
    s = RNG.normal(size=(200, 3))
    np.testing.assert_allclose(arm_joint_angles(s, s + e, s + w), Q, atol=1e-9)


def test_jacobian_against_finite_differences():
    J = arm_jacobian(Q, 0.3, 0.25)
    h = 1e-6
    fd = np.empty_like(J)
    for k in range(4):
        dq = np.zeros(4)
        dq[k] = h
        fd[:, :, k] = (arm_positions(Q + dq)[1] - arm_positions(Q - dq)[1]) / (2 * h)
    assert np.abs(J - fd).max() < 1e-6
    assert arm_jacobian(Q[0]).shape == (3, 4)


def test_force_manipulability_matches_inverse_and_svd():
    J = arm_jacobian(Q[:20])
    fm = force_manipulability(J)
    inv = np.linalg.inv(J @ J.transpose(0, 2, 1))
    np.testing.assert_allclose(fm.matrix, inv, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(fm.singular_values, np.linalg.svd(inv)[1], rtol=1e-9)
    assert np.all(np.diff(fm.singular_values, axis=1) <= 0)
    # Eq. (8): the columns of U S^(1/2) have lengths sqrt(sigma_i)
    np.testing.assert_allclose(
        np.linalg.norm(fm.projections, axis=1), np.sqrt(fm.singular_values), rtol=1e-12
    )


def test_directional_value_is_sign_robust_and_matches_eq9():
    J = arm_jacobian(Q[:50])
    fm = force_manipulability(J)
    eq9 = np.sum(np.abs(fm.axes[:, 2, :]) * np.sqrt(fm.singular_values), axis=1)
    # without the floor Eq. (9) exactly; the floor only lowers terms with s_i < floor
    np.testing.assert_allclose(directional_manipulability(J, floor=1e-9), eq9, rtol=1e-10)
    assert np.all(directional_manipulability(J) <= eq9 + 1e-12)
    # flipping the sign of a singular vector (U -> U D) leaves m unchanged: rebuild J = U D S V^T
    u, s, vt = np.linalg.svd(J, full_matrices=False)
    flip = np.array([1.0, -1.0, 1.0])
    J2 = (u * flip) @ (s[:, :, None] * (flip[:, None] * vt))
    np.testing.assert_allclose(J2, J, atol=1e-14)
    np.testing.assert_allclose(
        directional_manipulability(u * flip @ (s[:, :, None] * vt)), directional_manipulability(J), rtol=1e-12
    )
    # any unit direction; the task direction is normalised
    np.testing.assert_allclose(directional_manipulability(J, (0, 0, 5.0)), directional_manipulability(J))
    assert np.all(directional_manipulability(J, (1, 0, 0)) > 0)


def test_straight_elbow_singularity_is_finite_and_continuous():
    J0 = arm_jacobian(LMP_Q)
    with pytest.raises(ValueError, match="singular"):
        force_manipulability(J0)
    m0 = directional_manipulability(J0)
    assert np.isfinite(m0)
    for eps in (1e-6, 1e-7, -1e-6):
        q = np.array(LMP_Q) + np.array([0, 0, 0, abs(eps)])
        assert directional_manipulability(arm_jacobian(q)) == pytest.approx(m0, abs=1e-5)
        q = np.array(LMP_Q) + np.array([eps, eps, 0, 1e-6])  # tilted out of the horizontal plane
        m = directional_manipulability(arm_jacobian(q))
        assert np.isfinite(m) and abs(m - m0) < 1e-4
    # straight and vertical (HMP): the force ellipsoid's long axis is z; the floor bounds it
    assert directional_manipulability(arm_jacobian([0, 0, 0, 0])) == pytest.approx(
        1 / DEFAULT_FLOOR + 0, rel=1e-9
    )


def test_known_poses_are_ordered_as_the_paper_reports():
    m = {name: directional_manipulability(arm_jacobian(p.q)) for name, p in POSES.items()}
    assert m["HMP"] > m["MMP"] > m["LMP"]
    assert m["D_HMP"] > m["D_MMP"] > m["D_LMP"]
    assert m["D_MMP_SIDEWAYS"] == pytest.approx(m["D_MMP"])


def test_sigmoid_normalisation():
    assert normalize_manipulability(PAPER_CENTER) == pytest.approx(0.5)
    x = np.linspace(-5, 10, 31)
    np.testing.assert_allclose(
        normalize_manipulability(x, 1.0, 2.0), 1 / (1 + np.exp(-2.0 * (x - 1.0))), rtol=1e-10, atol=1e-15
    )
    assert normalize_manipulability(1e6) == 1.0 and normalize_manipulability(-1e6) == 0.0


def test_kinect_frame_change_eq1():
    sh = np.array([0.15, 0.45, 1.7])
    T = kinect_to_robot_transform(sh)
    np.testing.assert_allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-15)
    assert np.linalg.det(T[:3, :3]) == pytest.approx(1.0)
    np.testing.assert_allclose(T @ np.r_[sh, 1.0], [0, 0, 0, 1], atol=1e-15)  # shoulder -> origin
    np.testing.assert_allclose(
        kinect_to_robot(sh + [0, 0.3, 0], sh), [0, 0, 0.3], atol=1e-15
    )  # camera up = z
    pts = RNG.normal(size=(10, 3))
    np.testing.assert_allclose(kinect_to_robot(pts, sh), (pts @ T[:3, :3].T) + T[:3, 3], atol=1e-15)


def test_skeleton_chain_holds_dropouts_and_orders_poses():
    sched = [("HMP", 12), ("MMP", 12), ("LMP", 12), ("D_MMP_SIDEWAYS", 12)]
    sk = skeleton_stream(sched, seed=4, dropout_rate=0.03)
    assert sk.dropout.any()
    j = sk.joints
    df = skeleton_manipulability(
        j["shoulder_right"], j["elbow_right"], j["wrist_right"], j["shoulder_left"], window=60
    )
    assert not df[["m_raw", "m_norm", "m"]].isna().any().any()
    assert (df["held"].to_numpy() == sk.dropout).all()
    # held frames repeat the previous frame's raw value
    k = np.flatnonzero(sk.dropout & (np.arange(sk.n_frames) > 0))
    np.testing.assert_array_equal(df["m_raw"].to_numpy()[k], df["m_raw"].to_numpy()[k - 1])
    steady = df[np.char.find(sk.pose.astype(str), "->") < 0].assign(
        pose=sk.pose[np.char.find(sk.pose.astype(str), "->") < 0]
    )
    med = steady.groupby("pose")["m_norm"].median()
    assert med["HMP"] > 0.7 and 0.3 < med["MMP"] < 0.7 and med["LMP"] < 0.3
    assert med["D_MMP_SIDEWAYS"] == pytest.approx(med["MMP"], abs=0.1)  # turning about z changes nothing
    # joint angles recovered from the noisy stream (3 mm noise) within a few degrees where observable
    bent = (sk.pose == "MMP") & ~sk.dropout
    err = np.abs(df[["q1", "q2", "q3", "q4"]].to_numpy()[bent] - sk.q_true[bent])
    assert np.median(err) < np.deg2rad(3)


def test_streaming_estimator_equals_batch():
    sk = skeleton_stream([("MMP", 5), ("LMP", 5), ("HMP", 3)], seed=5, dropout_rate=0.05)
    j = sk.joints
    df = skeleton_manipulability(
        j["shoulder_right"], j["elbow_right"], j["wrist_right"], j["shoulder_left"], window=300
    )
    est = ManipulabilityEstimator()
    first = int(np.argmax(~sk.dropout))
    out = [
        est.update(j["shoulder_right"][k], j["elbow_right"][k], j["wrist_right"][k], j["shoulder_left"][k])
        for k in range(sk.n_frames)
    ]
    assert all(o.m is None for o in out[:first])
    got = np.array([o.m_norm for o in out[first:]])
    np.testing.assert_allclose(got, df["m_norm"].to_numpy()[first:], atol=1e-12)
    if first == 0:
        np.testing.assert_allclose([o.m for o in out], df["m"].to_numpy(), atol=1e-12)
    # without the left shoulder (torso aligned with the robot frame) and with fixed lengths
    df2 = skeleton_manipulability(
        j["shoulder_right"], j["elbow_right"], j["wrist_right"], upper_arm_m=0.3, forearm_m=0.25
    )
    est2 = ManipulabilityEstimator(upper_arm_m=0.3, forearm_m=0.25)
    raw2 = [
        est2.update(j["shoulder_right"][k], j["elbow_right"][k], j["wrist_right"][k]).m_raw
        for k in range(sk.n_frames)
    ]
    np.testing.assert_allclose(raw2[first:], df2["m_raw"].to_numpy()[first:], rtol=1e-12)


def test_compiled_frame_chain_equals_the_batch_chain_frame_by_frame():
    """The streaming estimator's compiled per-frame chain (repro.manipulability._frame) against the
    vectorised batch chain, an independent implementation of App. B: raw m and the angles agree to
    1e-12 on a session with straight elbows (LMP), a turning torso and noise; the held humeral
    rotation carries over; a degenerate frame gets the batch chain's own error."""
    sk = skeleton_stream([("LMP", 4), ("MMP", 4), ("HMP", 4)], seed=2, dropout_rate=0.0)
    j = sk.joints
    q_ref, m_ref = kinect_chain_raw(
        j["shoulder_right"], j["elbow_right"], j["wrist_right"], j["shoulder_left"]
    )
    est = ManipulabilityEstimator()
    raw, q3 = [], []
    for k in range(sk.n_frames):
        raw.append(
            est.update(
                j["shoulder_right"][k], j["elbow_right"][k], j["wrist_right"][k], j["shoulder_left"][k]
            ).m_raw
        )
        q3.append(est._q3)
    np.testing.assert_allclose(raw, m_ref, rtol=1e-12)
    np.testing.assert_allclose(q3, q_ref[:, 2], rtol=0, atol=1e-12)
    shoulder = j["shoulder_right"][0]
    with pytest.raises(ValueError, match="zero-length limb"):
        est.update(shoulder, shoulder, j["wrist_right"][0])
    with pytest.raises(ValueError, match="shoulders coincide"):
        est.update(shoulder, j["elbow_right"][0], j["wrist_right"][0], shoulder + [0.0, 0.1, 0.0])


def test_torso_yaw():
    assert torso_yaw([0, 0, 0], [0, 0.36, 0]) == pytest.approx(0.0)
    assert torso_yaw([0, 0, 0], [-0.36, 0, 0]) == pytest.approx(np.pi / 2)
    e, w = arm_positions(MMP_Q)
    rz = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]])
    m0 = manipulability_from_positions(np.zeros(3), e, w, left_shoulder=[0, 0.36, 0])
    m1 = manipulability_from_positions(np.zeros(3), rz @ e, rz @ w, left_shoulder=rz @ [0, 0.36, 0])
    assert m1 == pytest.approx(m0, rel=1e-9)


def test_bad_input():
    with pytest.raises(ValueError, match="zero-length limb"):
        arm_joint_angles([0, 0, 0], [0, 0, 0], [0, 0, -0.3])
    with pytest.raises(ValueError, match="upper_arm_m"):
        arm_jacobian([0, 0, 0, 1], 0.0, 0.25)
    with pytest.raises(ValueError, match="forearm_m"):
        arm_positions([0, 0, 0, 1], 0.3, -0.1)
    with pytest.raises(ValueError, match="elbow contains"):
        arm_joint_angles([0, 0, 0], [np.nan, 0, -0.3], [0, 0, -0.5])
    with pytest.raises(ValueError, match="J J\\^T is singular"):
        force_manipulability(arm_jacobian([0, 0, 0, 0]))
    with pytest.raises(ValueError, match="direction"):
        directional_manipulability(arm_jacobian(MMP_Q), (0, 0, 0))
    with pytest.raises(ValueError, match="q must hold 4"):
        arm_jacobian([0, 0, 0])
    with pytest.raises(ValueError, match="no valid skeleton frame"):
        nan = np.full((5, 3), np.nan)
        skeleton_manipulability(nan, nan, nan)


def test_calibration_consistency():
    """Consistency (holds by construction): the sigmoid's centre and slope are a calibration."""
    cal = sigmoid_calibration()
    assert cal.center == MODEL_CENTER
    assert round(cal.slope) == DEFAULT_SLOPE  # the default is the calibrated 3.97 rounded
    assert normalize_manipulability(cal.m_low, cal.center, cal.slope) == pytest.approx(0.05)
    # the high pose's raw m is the floored singular value along the arm: 1 / floor exactly
    hmp = calibration_sweep({"HMP": POSES["HMP"]}, floors=[0.05, 0.1, 0.2])
    np.testing.assert_allclose(hmp["m_raw"], [20.0, 10.0, 5.0], rtol=1e-12)


def _m_norm(q):
    return normalize_manipulability(directional_manipulability(arm_jacobian(q)), MODEL_CENTER)


def test_poses_not_used_for_the_calibration_fall_in_their_intervals():
    """Measured: only MMP and LMP set the calibration; every other pose could land anywhere."""
    n = {name: _m_norm(p.q) for name, p in POSES.items()}
    assert n["D_LMP"] < 0.3 and n["D_HMP"] > 0.7
    assert n["HMP"] > 0.7
    # the sideways medium pose through the whole Kinect chain (torso turned 90 deg, 3 mm noise)
    sk = skeleton_stream([("D_MMP_SIDEWAYS", 10)], seed=7, dropout_rate=0.0)
    j = sk.joints
    df = skeleton_manipulability(j["shoulder_right"], j["elbow_right"], j["wrist_right"], j["shoulder_left"])
    assert 0.3 <= np.median(df["m_norm"]) < 0.7


@pytest.mark.parametrize("start, end", [("LMP", "MMP"), ("D_LMP", "D_MMP")])
def test_poses_in_between_are_ordered(start, end):
    """Measured: bending the elbow from the low to the medium pose raises m monotonically."""
    qa, qb = np.array(POSES[start].q), np.array(POSES[end].q)
    path = [_m_norm(qa + (qb - qa) * w) for w in np.linspace(0.0, 1.0, 21)]
    assert np.all(np.diff(path) > 0)
    # the intermediate poses leave the low interval only in the last part of the way
    assert path[10] < 0.3 and path[-1] >= 0.3


def test_calibration_sweep_over_floor_and_slope():
    df = calibration_sweep(POSES, floors=np.linspace(0.05, 0.2, 4))
    assert len(df) == 4 * len(POSES)
    lmp = df[df.pose == "LMP"]
    np.testing.assert_allclose(lmp["m_norm"], 0.05, rtol=1e-9)  # recalibrated at every floor
    # fixed calibration: the slope moves the low pose, the centre keeps the medium pose at 0.5
    by_slope = calibration_sweep(POSES, slopes=[1.0, 2.0, 4.0, 8.0], recalibrate=False)
    low = by_slope[by_slope.pose == "LMP"].m_norm.to_numpy()
    assert np.all(np.diff(low) < 0) and low[0] > 0.3  # a shallow sigmoid takes LMP out of "low"
    np.testing.assert_allclose(by_slope[by_slope.pose == "MMP"].m_norm, 0.5)
    assert set(by_slope["slope"]) == {1.0, 2.0, 4.0, 8.0}
    with pytest.raises(TypeError, match="poses"):
        calibration_sweep([POSES["MMP"].q])
    with pytest.raises(ValueError, match="floors"):
        calibration_sweep(POSES, floors=[0.0])
    with pytest.raises(ValueError, match="low_value"):
        sigmoid_calibration(low_value=0.6)
    with pytest.raises(ValueError, match="medium pose"):
        sigmoid_calibration(LMP_Q, MMP_Q)


def test_directional_terms_and_pose_chain():
    J = arm_jacobian(Q[:10])
    t = directional_terms(J)
    np.testing.assert_allclose(t.terms.sum(axis=1), directional_manipulability(J), rtol=1e-14)
    np.testing.assert_allclose(t.sqrt_sigma, 1.0 / np.maximum(t.singular_values, DEFAULT_FLOOR))
    np.testing.assert_allclose(t.terms, np.abs(t.axes[:, 2, :]) * t.sqrt_sigma, rtol=1e-12)
    for q in (Q[0], MMP_Q, LMP_Q):
        c = pose_chain(q, name="x")
        np.testing.assert_allclose(c.q, q, atol=1e-9)  # positions -> angles round trip
        assert c.m_raw == pytest.approx(directional_manipulability(arm_jacobian(q)), rel=1e-9)
        assert c.m_norm == pytest.approx(normalize_manipulability(c.m_raw, MODEL_CENTER))
        frame = c.frame()
        assert len(frame) == 3 and frame["term_rad_per_m"].sum() == pytest.approx(c.m_raw)
    with pytest.raises(ValueError, match="q must hold 4"):
        pose_chain([0.0, 0.0, 0.0])


def test_huge_or_infinite_positions_are_refused_naming_the_argument():
    sh = np.full(3, 1e308)
    with pytest.raises(ValueError, match=r"shoulder_kinect( holds| has values up to|=.*beyond 1e\+150)"):
        kinect_to_robot(np.zeros(3), sh)  # used to give inf
    with pytest.raises(ValueError, match=r"points( holds|=.*infinite)"):
        kinect_to_robot([np.inf, 0.0, 0.0], np.zeros(3))  # NaN marks a dropout, inf is no position
    with pytest.raises(ValueError, match=r"elbow( holds| has values up to|=.*beyond 1e\+150)"):
        manipulability_from_positions([0, 0, 0], [1e200, 0, -1e200], [1e200, 1e200, 0])  # was "J contains"
    assert np.isnan(kinect_to_robot([np.nan, 0.0, 0.0], np.zeros(3))).any()  # dropouts still pass
