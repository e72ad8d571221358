"""Synthetic human of paper 2: presets, skeleton stream, EMG scaling, calibration sessions."""

import numpy as np
import pytest

from repro.emg import linear_envelope
from repro.synthetic import human
from repro.synthetic.human import (
    POSES,
    RECOVERY_RATES,
    endurance_session,
    hold_profile,
    muscle_preset,
    mvc_session,
    pose,
    skeleton_stream,
    synthesize_emg,
)


def test_paper_presets():
    assert muscle_preset("latissimus dorsi").mvc == 0.09
    assert muscle_preset("Latissimus-Dorsi").t_end_s == 40.0
    assert (muscle_preset("triceps").mvc, muscle_preset("triceps").t_end_s) == (0.17, 94.6)
    assert RECOVERY_RATES == (0.1, 0.5)
    assert muscle_preset("triceps").capacity == pytest.approx(5.71965, abs=1e-5)


def test_unknown_names_list_the_known_ones():
    with pytest.raises(ValueError, match="known muscles: anterior_deltoid, latissimus_dorsi, triceps"):
        muscle_preset("biceps")
    with pytest.raises(ValueError, match="known poses: HMP, MMP, LMP"):
        pose("T-pose")
    with pytest.raises(ValueError, match="unknown muscle"):
        synthesize_emg(np.zeros(100), 1500.0, "biceps")
    with pytest.raises(ValueError, match="unknown pose"):
        skeleton_stream([("squat", 1.0)])


def test_emg_is_deterministic_and_scaled_by_mvc():
    a = hold_profile([(2, 0.0), (6, 0.6)], 1500.0)
    r1 = synthesize_emg(a, 1500.0, "latissimus_dorsi", seed=7)
    r2 = synthesize_emg(a, 1500.0, "latissimus_dorsi", seed=7)
    np.testing.assert_array_equal(r1.emg, r2.emg)
    assert not np.array_equal(r1.emg, synthesize_emg(a, 1500.0, "latissimus_dorsi", seed=8).emg)
    np.testing.assert_array_equal(r1.activation, a)
    assert np.all(r1.emg[:100] == 0)  # zero activation, no sensor noise: silent
    env = linear_envelope(r1.emg, 1500.0)
    # expected envelope of a steady contraction = A * MVC (within the envelope's ripple)
    assert env[int(4 * 1500) :].mean() == pytest.approx(0.6 * 0.09, rel=0.05)
    multi = synthesize_emg(np.column_stack([a, a]), 1500.0, ["triceps", "anterior deltoid"], seed=1)
    assert multi.emg.shape == (a.size, 2) and multi.muscles == ("triceps", "anterior_deltoid")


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


def test_calibration_sessions_truth():
    ses = mvc_session("triceps", seed=0)
    assert len(ses.trials) == 3 and all(t.size == 4500 for t in ses.trials)
    assert ses.mvc == 0.17
    end = endurance_session("triceps", n_takes=3, seed=0)
    assert len(end.takes) == 3 and end.hold_s.shape == (3,)
    assert end.t_end_s == pytest.approx(94.6, abs=1.5)


def test_write_cache(tmp_path):
    paths = human.write_cache(tmp_path, seed=0)
    assert all(p.exists() and p.stat().st_size > 0 for p in paths)
    again = human.write_cache(tmp_path / "again", seed=0)
    assert [p.read_bytes() for p in paths] == [p.read_bytes() for p in again]


def test_bad_input():
    with pytest.raises(ValueError, match="activation"):
        synthesize_emg(np.array([0.5, 1.5]), 1500.0)
    with pytest.raises(ValueError, match="fs"):
        synthesize_emg(np.zeros(10), 500.0)  # Nyquist 250 Hz below the 450 Hz EMG band
    with pytest.raises(ValueError, match="mvc"):
        synthesize_emg(np.zeros(10), 1500.0, mvc=0.0)
    with pytest.raises(TypeError, match="schedule"):
        skeleton_stream("HMP")
    with pytest.raises(ValueError, match="level"):
        hold_profile([(1.0, 2.0)])


def test_overflowing_generator_knobs_are_refused():
    with pytest.raises(ValueError, match="mvc"):
        human.synthesize_emg(np.full(3000, 0.5), mvc=1e308)  # used to give inf EMG
    with pytest.raises(ValueError, match="shoulder_kinect"):
        human.skeleton_stream([("MMP", 1)], shoulder_kinect=(1e308, 1e308, 1e308))
