"""The iiwa 7 R800 description and scene (repro.sim.iiwa): kinematics, dynamics wrappers, clients."""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest
from scipy.spatial.transform import Rotation

from repro.sim.iiwa import IIWA7, IiwaScene, iiwa7_urdf


@pytest.fixture(scope="module")
def scene():
    s = IiwaScene(physics_hz=1000.0)
    yield s
    s.close()


def test_link_lengths_match_kukas_published_dimensions(scene):
    """FK at the zero pose and at a random pose: 0.340 / 0.400 / 0.400 / 0.126 m (KUKA iiwa 7 R800)."""
    rng = np.random.default_rng(0)
    for q in (np.zeros(7), rng.uniform(-1.0, 1.0, 7)):
        scene.reset(q)
        frames = scene.link_frame_positions()  # joints 1..7 and the flange
        base = np.zeros(3)
        shoulder, elbow, wrist, flange = frames[1], frames[3], frames[5], frames[7]
        assert np.linalg.norm(shoulder - base) == pytest.approx(0.340, abs=1e-6)
        assert np.linalg.norm(elbow - shoulder) == pytest.approx(0.400, abs=1e-6)
        assert np.linalg.norm(wrist - elbow) == pytest.approx(0.400, abs=1e-6)
        assert np.linalg.norm(flange - wrist) == pytest.approx(0.126, abs=1e-6)
    scene.reset(np.zeros(7))
    assert scene.flange_position()[2] == pytest.approx(1.266, abs=1e-6)
    assert np.asarray(scene.tcp_pose()[0])[2] == pytest.approx(1.266 + IIWA7.tool_length, abs=1e-6)
    scene.reset(scene.q_home)


def test_joint_axes_limits_and_tool_collision(scene):
    axes = []
    for j in range(7):
        info = p.getJointInfo(scene.robot, j, physicsClientId=scene.client)
        assert info[2] == p.JOINT_REVOLUTE
        assert info[8] == pytest.approx(-np.deg2rad(IIWA7.position_limits_deg[j]))
        assert info[9] == pytest.approx(np.deg2rad(IIWA7.position_limits_deg[j]))
        assert info[10] == pytest.approx(IIWA7.torque_limits[j])
        assert info[11] == pytest.approx(np.deg2rad(IIWA7.velocity_limits_deg_s[j]))
        axes.append(info[13])
    np.testing.assert_allclose(axes, IIWA7.axes)
    shapes = p.getCollisionShapeData(scene.robot, scene.tool_link, physicsClientId=scene.client)
    assert any(s[2] == p.GEOM_SPHERE for s in shapes), "the tool needs a collision shape at its tip"


def test_jacobian_matches_finite_differences_of_fk(scene):
    q0 = np.asarray(scene.q_home) + np.array([0.1, -0.05, 0.2, 0.1, -0.1, 0.05, 0.3])
    scene.reset(q0)
    jac = scene.jacobian(q0)
    # PyBullet reports link poses in single precision (~1e-7 m): central differences, h = 1e-3 rad.
    h = 1e-3
    num = np.empty((3, 7))
    for j in range(7):
        dq = np.zeros(7)
        dq[j] = h
        scene.reset(q0 + dq)
        up = np.asarray(scene.tcp_pose()[0])
        scene.reset(q0 - dq)
        num[:, j] = (up - np.asarray(scene.tcp_pose()[0])) / (2 * h)
    scene.reset(scene.q_home)
    np.testing.assert_allclose(jac[:3], num, atol=2e-4)
    assert jac.shape == (6, 7)


def test_home_pose_reaches_the_reference_with_tool_down(scene):
    scene.reset(scene.q_home)
    x, quat = scene.tcp_pose()
    r = Rotation.from_quat(quat).as_matrix()
    np.testing.assert_allclose(x[:2], [0.0, -0.5657], atol=2e-3)
    assert x[2] == pytest.approx(0.059 + 0.005, abs=2e-3)
    assert r[:, 2] @ np.array([0, 0, -1.0]) > 0.999  # the tool's axis points down


def test_gravity_compensation_holds_the_arm(scene):
    """Only the inverse-dynamics torques, sent every physics step: the arm stays put for 1 s."""
    scene.reset(scene.q_home)
    q0 = np.asarray(scene.joint_state()[0])
    for _ in range(1000):
        q, qd = scene.joint_state()
        scene.apply_torques(scene.inverse_dynamics(q, qd))
        scene.step()
    drift = np.abs(np.asarray(scene.joint_state()[0]) - q0).max()
    assert drift < 1e-4, drift
    scene.reset(scene.q_home)


def test_each_scene_has_its_own_client_and_closes_cleanly():
    a, b = IiwaScene(), IiwaScene()
    assert a.client != b.client
    a.close()
    a.close()  # idempotent
    assert b.joint_state()[0] == pytest.approx(list(b.q_home))
    img = b.render(64, 48)
    assert img.shape == (48, 64, 3) and img.dtype == np.uint8 and img.std() > 0
    b.close()
    with pytest.raises(p.error):
        p.getNumJoints(b.robot, physicsClientId=b.client)


def test_urdf_text_and_bad_arguments():
    text = iiwa7_urdf()
    assert text.count('type="revolute"') == 7 and 'name="tool"' in text
    with pytest.raises(ValueError, match="physics_hz"):
        IiwaScene(physics_hz=-1.0)
    with pytest.raises(ValueError, match="tcp_start"):
        IiwaScene(tcp_start=[0.0, 0.5])


def test_mass_matrix_and_inverse_dynamics_agree(scene):
    """ID(q, qd, qdd) = M(q) qdd + ID(q, qd, 0); M symmetric positive definite (numpy input accepted)."""
    rng = np.random.default_rng(2)
    q = np.asarray(scene.q_home) + rng.normal(0, 0.1, 7)
    qd = rng.normal(0, 0.2, 7)
    qdd = rng.normal(0, 1.0, 7)
    m = scene.mass_matrix(q)
    np.testing.assert_allclose(m, m.T, atol=1e-10)
    assert np.linalg.eigvalsh(m).min() > 0
    full = np.asarray(scene.inverse_dynamics(q, qd, qdd))
    bias = np.asarray(scene.inverse_dynamics(q, qd))
    np.testing.assert_allclose(full, m @ qdd + bias, atol=1e-8)
    scene.reset(scene.q_home)
