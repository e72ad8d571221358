"""The clean reference path of the teaching task (repro.synthetic.demonstrations.reference)."""

from __future__ import annotations

import numpy as np
import pytest

from repro.sim.scene import TaskScene
from repro.synthetic.demonstrations import reference_path

FS = 50.0


def test_reference_path_is_smooth_and_starts_and_ends_at_rest():
    ref = reference_path(TaskScene(), 20.0, FS)
    scene = TaskScene()
    np.testing.assert_allclose(ref.tip[0], scene.rest_position, atol=1e-12)
    np.testing.assert_allclose(ref.tip[-1], scene.rest_position, atol=1e-12)
    vel = np.diff(ref.tip, axis=0) * FS
    acc = np.diff(vel, axis=0) * FS
    assert np.linalg.norm(vel, axis=1).max() < 0.3  # m/s: a calm hand
    assert np.linalg.norm(acc, axis=1).max() < 1.0  # m/s^2: no jumps in velocity
    assert list(ref.events.event) == [
        "rest_start",
        "leave_rest",
        "poke_A",
        "poke_B",
        "poke_C",
        "reach_rest",
        "rest_end",
    ]


def test_bad_input_is_rejected():
    with pytest.raises(ValueError, match="duration_s"):
        reference_path(TaskScene(), duration_s=2.0)
