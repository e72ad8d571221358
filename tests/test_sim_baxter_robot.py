"""Baxter in PyBullet (repro.sim.baxter.robot, .description): URDF, state, forward kinematics,
Jacobians and dynamics against PyBullet's own state and finite differences.

The robot is loaded once per module without visual meshes (URDF_IGNORE_VISUAL_SHAPES).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pybullet as p
import pytest
from _baxter import random_configs

from repro.sim.baxter import PAPER_JOINT_NAMES, RIGHT_ARM_JOINTS, Baxter, baxter_urdf_path
from repro.sim.scene import TaskScene

SCENE = TaskScene()


@pytest.fixture(scope="module")
def robot():
    with Baxter(scene=SCENE) as b:
        yield b


def test_urdf_comes_from_the_installed_package():
    path = baxter_urdf_path()
    assert path.name == "baxter.urdf"
    assert "example-robot-data" in str(path) and "site-packages" in str(path)


def test_right_arm_joints_and_limits_match_the_urdf(robot):
    assert robot.joint_names == RIGHT_ARM_JOINTS
    assert robot.paper_joint_names == PAPER_JOINT_NAMES == ("S0", "S1", "E0", "E1", "W1", "W2", "W3")
    root = ET.parse(baxter_urdf_path()).getroot()
    limits = {j.get("name"): j.find("limit") for j in root.iter("joint")}
    for k, name in enumerate(RIGHT_ARM_JOINTS):
        assert robot.lower[k] == pytest.approx(float(limits[name].get("lower")))
        assert robot.upper[k] == pytest.approx(float(limits[name].get("upper")))


def test_each_robot_owns_its_client_and_closes_it(robot):
    other = Baxter()
    assert other.client != robot.client
    other.close()
    other.close()  # idempotent
    assert p.getConnectionInfo(other.client)["isConnected"] == 0
    assert p.getConnectionInfo(robot.client)["isConnected"] == 1
    robot.tip_position(robot.rest_pose)  # the first robot still works


def test_pen_tip_is_the_offset_in_the_gripper_frame(robot):
    q = robot.rest_pose
    with Baxter(pen_offset=(0.0, 0.0, 0.0)) as bare, Baxter(pen_offset=(0.0, 0.0, 0.12)) as long:
        end = bare.tip_position(q)
        tip5 = robot.tip_position(q)
        tip12 = long.tip_position(q)
    assert np.linalg.norm(tip5 - end) == pytest.approx(0.05, abs=1e-7)
    assert np.linalg.norm(tip12 - end) == pytest.approx(0.12, abs=1e-7)
    # Both tips lie on the same pen axis.
    np.testing.assert_allclose((tip12 - end) / 0.12, (tip5 - end) / 0.05, atol=1e-6)
    np.testing.assert_allclose(robot.pen_axis(q), (tip5 - end) / 0.05, atol=1e-6)


def test_replay_equals_forward_kinematics_sample_by_sample(robot):
    q = random_configs(robot, 25, seed=1)
    path = robot.replay(q)
    single = np.array([robot.tip_position(qi) for qi in q])
    np.testing.assert_allclose(path, single, atol=1e-7)


def test_vectorised_tip_path_equals_pybullet_sample_by_sample(robot):
    # Anywhere inside the limits, several pen offsets: the numpy chain against PyBullet's own state.
    rng = np.random.default_rng(11)
    q = rng.uniform(robot.lower, robot.upper, size=(400, 7))
    np.testing.assert_allclose(robot.tip_path(q), robot._tip_path_pybullet(q), rtol=0, atol=1e-9)
    with Baxter(pen_offset=(0.03, -0.02, 0.11)) as other:
        np.testing.assert_allclose(other.tip_path(q), other._tip_path_pybullet(q), rtol=0, atol=1e-9)
    # getLinkState's own link frame ([4], [5]) is composed in single precision: equal to ~1e-7 m.
    link = []
    for qi in q[:50]:
        robot.set_joints(qi)
        st = p.getLinkState(
            robot.body, robot._tip_link, computeForwardKinematics=True, physicsClientId=robot.client
        )
        rot = np.array(p.getMatrixFromQuaternion(st[5])).reshape(3, 3)
        link.append(np.array(st[4]) + rot @ robot.pen_offset)
    np.testing.assert_allclose(robot.tip_path(q[:50]), link, rtol=0, atol=2e-7)
    assert robot.tip_path(q[0]).shape == (1, 3)


def test_vectorised_tip_path_equals_pybullet_on_the_demonstrations(robot):
    from repro.synthetic.demonstrations import make_demonstrations
    from repro.synthetic.session import make_session

    demos = make_demonstrations(make_session(0), fs=25.0, trials=[1, 12, 30])
    for q in [demos.reference_joints, *demos.joints]:
        np.testing.assert_allclose(robot.tip_path(q), robot._tip_path_pybullet(q), rtol=0, atol=1e-9)
    # The demonstrations' tips were computed by the same forward kinematics.
    np.testing.assert_allclose(demos.tip[2], robot._tip_path_pybullet(demos.joints[2]), rtol=0, atol=1e-9)


def test_jacobian_matches_finite_differences(robot):
    eps = 1e-3  # PyBullet's link states are single precision: a smaller step only adds noise
    for q in random_configs(robot, 3, seed=2):
        j_lin, j_ang = robot.jacobian(q)
        num = np.empty((3, 7))
        for k in range(7):
            dq = np.zeros(7)
            dq[k] = eps
            num[:, k] = (robot.tip_position(q + dq) - robot.tip_position(q - dq)) / (2 * eps)
        np.testing.assert_allclose(j_lin, num, atol=5e-5)
        # The angular Jacobian's columns are unit joint axes.
        np.testing.assert_allclose(np.linalg.norm(j_ang, axis=0), 1.0, atol=1e-6)


def test_mass_matrix_and_inverse_dynamics_are_consistent(robot):
    q = random_configs(robot, 1, seed=3)[0]
    m = robot.mass_matrix(q)
    np.testing.assert_allclose(m, m.T, atol=1e-9)
    assert np.all(np.linalg.eigvalsh(m) > 0)
    zero = np.zeros(7)
    qdd = np.linspace(-1.0, 1.0, 7)
    gravity = robot.inverse_dynamics(q, zero, zero)
    assert np.abs(gravity).max() > 1.0  # the shoulder carries the arm's weight (N m)
    np.testing.assert_allclose(robot.inverse_dynamics(q, zero, qdd) - gravity, m @ qdd, atol=1e-6)


def test_bad_input_is_rejected(robot):
    with pytest.raises(ValueError, match="pen_offset"):
        Baxter(pen_offset=(0.0, 0.05))
    with pytest.raises(TypeError, match="scene"):
        Baxter(scene="table")
    with pytest.raises(ValueError, match="q"):
        robot.set_joints(np.zeros(6))
    with pytest.raises(ValueError, match="joints"):
        robot.replay(np.zeros((10, 6)))
