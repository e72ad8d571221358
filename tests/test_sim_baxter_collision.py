"""Baxter's obstacle clearance (repro.sim.baxter.collision), and the task check built on it."""

from __future__ import annotations

import numpy as np
import pytest
from _baxter import check_task

from repro.sim.baxter import Baxter
from repro.sim.scene import TaskScene

SCENE = TaskScene()


@pytest.fixture(scope="module")
def robot():
    with Baxter(scene=SCENE) as b:
        yield b


def test_obstacle_clearance_sees_penetration_and_contact(robot):
    rest = robot.inverse_kinematics(SCENE.rest_position).joints
    inside = robot.inverse_kinematics(SCENE.rest_position - [0, 0, 0.02]).joints
    above = robot.inverse_kinematics(SCENE.rest_position + [0, 0, 0.10]).joints
    cl = robot.obstacle_clearance(np.vstack([rest, inside, above]))
    assert cl.pen_m[0] == pytest.approx(0.0, abs=1e-4)  # touching the rest place
    assert cl.pen_m[1] == pytest.approx(-0.02, abs=1e-4)  # 2 cm into the top cylinder
    assert cl.pen_m[2] == pytest.approx(0.10, abs=1e-4)
    assert cl.arm_m[2] > cl.arm_m[0] > 0  # the gripper stays above O
    assert cl.tip_height_m[0] == pytest.approx(sum(SCENE.obstacle_heights), abs=1e-4)
    with Baxter() as bare, pytest.raises(ValueError, match="scene"):
        bare.obstacle_clearance(rest)


def test_check_task_accepts_the_reference_and_rejects_a_reversed_one(robot):
    from repro.synthetic.demonstrations import reference_joint_path

    _, joints, _ = reference_joint_path(SCENE)
    ok = check_task(joints, robot=robot, stride=5)
    assert ok.succeeded() and ok.max_poke_error_m < 1e-4 and ok.min_clearance_m > -1e-4
    reversed_task = check_task(joints[::-1], robot=robot, stride=5)  # C, B, A: wrong order
    assert not reversed_task.succeeded() and reversed_task.max_poke_error_m > 0.1
    inside = robot.inverse_kinematics(SCENE.rest_position - [0, 0, 0.02]).joints
    assert not check_task(np.vstack([joints[:300], inside, joints[300:]]), robot=robot).succeeded()
    with Baxter() as bare, pytest.raises(ValueError, match="scene"):
        check_task(joints, robot=bare)
