"""The synthetic human's and demonstrations' boundary (issue 22): counts, durations and samples
bounded by repro.limits (refused before any work), frames indexed without wrap-around, bands
ordered and below Nyquist, configs validated.  Each refusal is one line naming its parameter."""

from __future__ import annotations

import math

import numpy as np
import pytest

from repro import limits
from repro.synthetic.cache import write_all
from repro.synthetic.demonstrations import make_demonstrations, reference_joint_path, tremor_band_power
from repro.synthetic.human import (
    MusclePreset,
    Pose,
    endurance_session,
    hold_profile,
    mvc_session,
    skeleton_stream,
    synthesize_emg,
)
from repro.synthetic.session import make_session


def _refused(kind, name, call):
    with pytest.raises(kind) as info:
        call()
    text = str(info.value)
    assert "\n" not in text and (f"{name}=" in text or f"{name}[" in text or f"{name} " in text), text
    return text


def test_counts_and_durations_of_the_calibration_sessions_are_bounded():
    assert str(limits.MAX_TRIALS) in _refused(ValueError, "n_trials", lambda: mvc_session(n_trials=10**6))
    _refused(TypeError, "n_trials", lambda: mvc_session(n_trials=3.0))
    _refused(ValueError, "trial_s", lambda: mvc_session(trial_s=1e9))
    # each in bounds, their product beyond the memory budget: refused before allocating
    text = _refused(ValueError, "n_trials", lambda: mvc_session(n_trials=limits.MAX_TRIALS, trial_s=3600.0))
    assert "GiB" in text
    _refused(ValueError, "effort", lambda: mvc_session(effort=(1.0, 0.5)))
    _refused(ValueError, "n_takes", lambda: endurance_session(n_takes=10**6))
    _refused(ValueError, "t_end_s", lambda: endurance_session(t_end_s=1e9))
    _refused(ValueError, "target", lambda: endurance_session(target=0.0))
    _refused(ValueError, "spread", lambda: endurance_session(n_takes=50, spread=0.9, t_end_s=5.0))


def test_hold_profile_bounds_its_segments_and_samples():
    _refused(ValueError, "segments[0] duration", lambda: hold_profile([(1e9, 0.5)]))
    _refused(ValueError, "segments[1] level", lambda: hold_profile([(1.0, 0.5), (1.0, math.nan)]))
    text = _refused(ValueError, "segments' total duration", lambda: hold_profile([(3000.0, 0.5)]))
    assert "samples" in text
    _refused(ValueError, "segments", lambda: hold_profile([]))
    _refused(TypeError, "segments", lambda: hold_profile("1.0, 0.5"))
    _refused(ValueError, "ramp_s", lambda: hold_profile([(1.0, 0.5)], ramp_s=-1.0))


def test_skeleton_frames_are_indexed_without_wrap_around():
    sk = skeleton_stream([("HMP", 2.0)], seed=0)
    _refused(ValueError, "k", lambda: sk.frame(-1))
    _refused(TypeError, "k", lambda: sk.frame(1.0))
    assert "n_frames=60" in _refused(ValueError, "k", lambda: sk.frame(sk.n_frames))
    np.testing.assert_array_equal(sk.frame(np.int64(59))["wrist_right"], sk.joints["wrist_right"][59])


def test_skeleton_stream_bounds_its_schedule():
    _refused(ValueError, "schedule[0] duration", lambda: skeleton_stream([("HMP", 1e9)]))
    _refused(ValueError, "schedule's total duration", lambda: skeleton_stream([("HMP", 3000.0)], fs=1e6))
    _refused(ValueError, "dropout_rate", lambda: skeleton_stream([("HMP", 1.0)], dropout_rate=1.5))
    _refused(ValueError, "upper_arm_m", lambda: skeleton_stream([("HMP", 1.0)], upper_arm_m=math.nan))


def test_bands_are_ordered_and_below_nyquist():
    x = np.random.default_rng(0).standard_normal((500, 2))
    _refused(ValueError, "band", lambda: tremor_band_power(x, 50.0, band=(12.0, 8.0)))
    _refused(ValueError, "band", lambda: tremor_band_power(x, 50.0, band=(8.0, 30.0)))
    _refused(ValueError, "band", lambda: tremor_band_power(x, 50.0, band=(-1.0, 8.0)))
    assert tremor_band_power(x, 50.0, band=(8.0, 12.0)).shape == (2,)


def test_emg_and_configs_are_checked():
    _refused(ValueError, "activation", lambda: synthesize_emg([0.1, math.nan]))
    _refused(TypeError, "seed", lambda: synthesize_emg([0.1, 0.2], seed="0"))
    _refused(ValueError, "mvc", lambda: MusclePreset("biceps", math.nan, 40.0, "ours"))
    _refused(TypeError, "name", lambda: MusclePreset(None, 0.1, 40.0, "ours"))
    _refused(ValueError, "q", lambda: Pose("T", (0.0, 0.0, math.inf, 0.0), 0.0, "ours"))


def test_demonstrations_bound_the_samples_their_reference_ik_solves():
    session = make_session(0, n_trials=4)
    assert "fs=" in _refused(ValueError, "base_duration_s", lambda: make_demonstrations(session, fs=1e5))
    _refused(ValueError, "duration_s", lambda: reference_joint_path(duration_s=3000.0, fs=50.0))
    _refused(ValueError, "tremor_m", lambda: make_demonstrations(session, tremor_m=(0.0, 1.0)))
    _refused(TypeError, "seed", lambda: write_all(".", seed=1.5))
