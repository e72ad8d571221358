"""Baxter's boundary (issue 22): renders capped, IK bounded and refusing unreachable targets, joint
values finite, real and within the URDF's limits plus repro.limits' margins, PyBullet's errors
re-raised naming the input.  Each refusal is one line naming its parameter."""

from __future__ import annotations

import math

import numpy as np
import pytest
from _baxter import random_configs

from repro import limits
from repro.sim.baxter import MAX_PATH_SAMPLES, Baxter
from repro.sim.scene import TaskScene


@pytest.fixture(scope="module")
def robot():
    with Baxter(scene=TaskScene()) as b:
        yield b


def _refused(kind, name, call):
    with pytest.raises(kind) as info:
        call()
    text = str(info.value)
    assert "\n" not in text and (f"{name}=" in text or f"{name}[" in text), text
    return text


def test_render_size_is_capped_by_the_shared_limit(robot):
    side = limits.MAX_IMAGE_SIDE
    text = _refused(ValueError, "width", lambda: robot.render(width=20000, height=20000))
    assert f"[16, {side}]" in text and text.startswith("Baxter.render:")
    _refused(ValueError, "height", lambda: robot.render(width=64, height=side + 1))
    _refused(TypeError, "width", lambda: robot.render(width=64.0))
    assert robot.render(width=32, height=16).image.shape == (16, 32, 3)


@pytest.mark.parametrize("light", [(math.nan, 0.0, 1.0), (math.inf, 0.0, 1.0), (0.0, 0.0, 0.0), (1.0, 2.0)])
def test_render_refuses_a_light_direction_that_is_not_a_finite_non_zero_vector(robot, light):
    _refused(ValueError, "light_direction", lambda: robot.render(width=32, height=32, light_direction=light))


def test_render_refuses_bad_cameras(robot):
    _refused(ValueError, "fov", lambda: robot.render(width=32, height=32, fov=180.0))
    _refused(ValueError, "distance", lambda: robot.render(width=32, height=32, distance=0.0))
    _refused(ValueError, "yaw", lambda: robot.render(width=32, height=32, yaw=math.nan))


def test_ik_iterations_are_bounded_and_unreachable_targets_refused(robot):
    text = _refused(
        ValueError, "max_iterations", lambda: robot.inverse_kinematics((5, 5, 5), max_iterations=10**9)
    )
    assert str(limits.MAX_IK_ITERATIONS) in text
    text = _refused(ValueError, "target", lambda: robot.inverse_kinematics((5, 5, 5)))
    assert "reach" in text
    targets = np.array([[0.7, -0.3, 0.1], [5.0, 5.0, 5.0]])
    text = _refused(ValueError, "targets", lambda: robot.inverse_kinematics_path(targets))
    assert "targets[1]" in text
    _refused(TypeError, "settle", lambda: robot.inverse_kinematics((0.7, -0.3, 0.1), settle=1))
    _refused(ValueError, "tolerance_m", lambda: robot.inverse_kinematics((0.7, -0.3, 0.1), tolerance_m=0.0))
    _refused(ValueError, "axis", lambda: robot.inverse_kinematics((0.7, -0.3, 0.1), axis=(0, 0, 0)))


def test_the_reach_bound_never_refuses_a_reachable_target(robot):
    # A consistency check (the bound holds by the triangle inequality): tips of random
    # configurations and of the joint limits are all accepted.
    configs = np.vstack([random_configs(robot, 200, seed=11), robot.lower, robot.upper])
    tips = robot.tip_path(configs)
    robot._check_reach(tips, "targets", "test")
    dist = np.linalg.norm(tips - robot._shoulder, axis=1)
    assert dist.max() <= robot._reach
    assert robot._reach < 1.6  # the bound is not vacuous: about the arm's length


def test_an_unreachable_target_within_the_bound_ends_quickly_unconverged(robot):
    sol = robot.inverse_kinematics((0.2, -1.2, 0.4), max_iterations=50)
    assert not sol.converged and sol.iterations <= 50 and np.isfinite(sol.joints).all()


@pytest.mark.parametrize(
    "q, kind, name",
    [
        (np.full(7, 1e200), ValueError, "q"),
        (np.zeros(7) + 1j, TypeError, "q"),
        ([0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0], ValueError, "q[3]"),  # E1 below -0.05 rad minus the margin
        ([0.0] * 6, ValueError, "q"),
        (["a"] * 7, TypeError, "q"),
    ],
)
def test_joint_positions_must_be_finite_real_and_within_the_limits(robot, q, kind, name):
    for call in (robot.set_joints, robot.tip_position, robot.pen_axis, robot.jacobian, robot.mass_matrix):
        text = _refused(kind, name.split("[")[0], lambda call=call: call(q))
        assert name in text


def test_joint_limits_allow_the_stated_margin(robot):
    margin = limits.JOINT_POSITION_MARGIN_RAD
    robot.set_joints(robot.upper + 0.9 * margin)
    text = _refused(ValueError, "q", lambda: robot.set_joints(robot.lower - 1.1 * margin))
    assert "JOINT_POSITION_MARGIN_RAD" in text
    robot.set_joints(robot.rest_pose)


def test_trajectories_are_checked_sample_by_sample(robot):
    path = np.tile(robot.rest_pose, (5, 1))
    path[3, 1] = 3.0
    for call in (robot.tip_path, robot.replay, robot.obstacle_clearance):
        assert "joints[3, 1]" in _refused(ValueError, "joints", lambda call=call: call(path))
    long = np.broadcast_to(robot.rest_pose, (MAX_PATH_SAMPLES + 1, 7))
    assert f"<= {7 * MAX_PATH_SAMPLES}" in _refused(
        ValueError, "joints", lambda: robot.obstacle_clearance(long)
    )
    _refused(ValueError, "max_distance", lambda: robot.obstacle_clearance(path[:2], max_distance=-1.0))


def test_velocities_and_accelerations_are_bounded(robot):
    q = robot.rest_pose
    text = _refused(ValueError, "qd", lambda: robot.inverse_dynamics(q, np.full(7, 50.0), np.zeros(7)))
    assert "qd[0]" in text
    _refused(ValueError, "qd", lambda: robot.inverse_dynamics(q, np.full(7, 1e200), np.zeros(7)))
    _refused(ValueError, "qdd", lambda: robot.inverse_dynamics(q, np.zeros(7), np.full(7, 1e4)))


def test_constructor_arguments_are_declared():
    _refused(TypeError, "visual", lambda: Baxter(visual="no"))
    _refused(ValueError, "rest_pose", lambda: Baxter(rest_pose=[0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0]))
    _refused(ValueError, "pen_offset", lambda: Baxter(pen_offset=(0.0, 0.0, 2.0)))


def test_pybullet_errors_are_re_raised_naming_the_input(robot, monkeypatch):
    def fail(*args, **kwargs):
        raise robot._p.error("Error in calculateInverseKinematics")

    monkeypatch.setattr(robot, "_pybullet_ik_call", fail)
    text = _refused(ValueError, "target", lambda: robot.inverse_kinematics((0.7, -0.3, 0.1)))
    assert "PyBullet" in text
