"""The iiwa 7 R800's description and URDF (repro.sim.iiwa.description), checked in PyBullet."""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest

from repro.sim.iiwa import IIWA7, IiwaScene, iiwa7_urdf


@pytest.fixture(scope="module")
def scene():
    with IiwaScene(physics_hz=1000.0) as s:
        yield s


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


def test_urdf_text():
    text = iiwa7_urdf()
    assert text.count('type="revolute"') == 7 and 'name="tool"' in text
