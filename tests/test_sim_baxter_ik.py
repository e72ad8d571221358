"""Baxter's inverse kinematics (repro.sim.baxter.ik): accuracy, continuity, redundancy resolution."""

from __future__ import annotations

import numpy as np
import pytest
from _baxter import random_configs

from repro.sim.baxter import Baxter
from repro.sim.scene import TaskScene

SCENE = TaskScene()


@pytest.fixture(scope="module")
def robot():
    with Baxter(scene=SCENE) as b:
        yield b


def test_ik_reaches_random_reachable_targets_below_a_tenth_of_a_millimetre(robot):
    for q in random_configs(robot, 6, seed=4):
        target, axis = robot.tip_position(q), robot.pen_axis(q)
        sol = robot.inverse_kinematics(target, axis=axis)
        assert sol.converged, sol
        assert np.linalg.norm(robot.tip_position(sol.joints) - target) < 1e-4
        assert np.all(sol.joints >= robot.lower) and np.all(sol.joints <= robot.upper)
        assert sol.axis_error_rad < 1e-3


@pytest.mark.parametrize("name", ["A", "B", "C", "rest"])
def test_ik_places_the_vertical_pen_on_every_task_point(robot, name):
    target = SCENE.rest_position if name == "rest" else SCENE.circle_centers[name]
    sol = robot.inverse_kinematics(target)
    assert sol.converged and sol.error_m < 1e-4
    np.testing.assert_allclose(robot.pen_axis(sol.joints), [0, 0, -1], atol=1e-3)


def test_ik_path_is_continuous(robot):
    a, b = SCENE.circle_centers["A"], SCENE.circle_centers["B"]
    targets = a + np.linspace(0, 1, 60)[:, None] * (b - a) + [0, 0, 0.05]
    ik = robot.inverse_kinematics_path(targets)
    assert ik.converged and ik.error_m.max() < 1e-4
    assert np.abs(np.diff(ik.joints, axis=0)).max() < 0.05  # rad per 3 mm step: no branch jumps


def test_settled_ik_resolves_the_redundancy_independently_of_the_seed(robot):
    target = SCENE.circle_centers["B"] + [0, 0, 0.05]
    base = robot.inverse_kinematics(target)
    for k in range(3):
        nudged = base.joints + 0.05 * np.random.default_rng(k).standard_normal(7)
        sol = robot.inverse_kinematics(target, seed=nudged)
        assert sol.converged
        np.testing.assert_allclose(sol.joints, base.joints, atol=1e-4)
    # A per-call rest pose moves the solution along the null space only (the tip stays put).
    turned = robot.inverse_kinematics(
        target, seed=base.joints, rest_pose=robot.rest_pose + [0, 0, 0, 0, 0, 0, 0.3]
    )
    assert turned.converged and abs(turned.joints[6] - base.joints[6]) > 0.2
    assert np.linalg.norm(robot.tip_position(turned.joints) - target) < 1e-4


def test_bad_input_is_rejected(robot):
    with pytest.raises(ValueError, match="target"):
        robot.inverse_kinematics([0.5, 0.0])
    with pytest.raises(ValueError, match="NaN"):
        robot.inverse_kinematics([0.5, np.nan, 0.0])
