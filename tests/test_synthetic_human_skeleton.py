"""Poses and the Kinect-like skeleton stream (repro.synthetic.human.skeleton)."""

import numpy as np
import pytest

from repro.synthetic.human import POSES, pose, skeleton_stream


def test_skeleton_stream_geometry_noise_and_dropouts():
    sk = skeleton_stream([("HMP", 3), ("MMP", 3)], seed=2, noise_m=0.0, dropout_rate=0.0, tremor_rad=0.0)
    assert sk.fs == 30.0 and sk.n_frames == 180
    j = sk.joints
    lu = np.linalg.norm(j["elbow_right"] - j["shoulder_right"], axis=1)
    lf = np.linalg.norm(j["wrist_right"] - j["elbow_right"], axis=1)
    np.testing.assert_allclose(lu, 0.30, atol=1e-12)
    np.testing.assert_allclose(lf, 0.25, atol=1e-12)
    np.testing.assert_allclose(j["shoulder_right"], np.broadcast_to(sk.shoulder_kinect, (180, 3)), atol=1e-12)
    assert set(sk.pose[:40]) == {"HMP"} and sk.pose[95] == "HMP->MMP" and sk.pose[-1] == "MMP"
    np.testing.assert_allclose(sk.q_true[-1], POSES["MMP"].q, atol=1e-12)
    noisy = skeleton_stream([("HMP", 20)], seed=3, dropout_rate=0.02)
    assert 0.01 < noisy.dropout.mean() < 0.2
    assert np.isnan(noisy.joints["wrist_right"][noisy.dropout]).all()
    assert np.isfinite(noisy.joints["wrist_right"][~noisy.dropout]).all()
    resid = noisy.joints["shoulder_right"][~noisy.dropout] - noisy.shoulder_kinect
    assert resid.std() == pytest.approx(0.003, rel=0.15)


def test_unknown_poses_list_the_known_ones():
    with pytest.raises(ValueError, match="known poses: HMP, MMP, LMP"):
        pose("T-pose")
    with pytest.raises(ValueError, match="unknown pose"):
        skeleton_stream([("squat", 1.0)])


def test_bad_input():
    with pytest.raises(TypeError, match="schedule"):
        skeleton_stream("HMP")
    with pytest.raises(ValueError, match="shoulder_kinect"):
        skeleton_stream([("MMP", 1)], shoulder_kinect=(1e308, 1e308, 1e308))
