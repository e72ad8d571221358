"""Baxter in PyBullet (repro.sim.baxter) and the task scene (repro.sim.scene): ground-truth checks.

The robot is loaded once per module without visual meshes (URDF_IGNORE_VISUAL_SHAPES).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pybullet as p
import pytest

from repro.sim.baxter import PAPER_JOINT_NAMES, RIGHT_ARM_JOINTS, Baxter, baxter_urdf_path
from repro.sim.scene import TaskScene, poke_errors

SCENE = TaskScene()


@pytest.fixture(scope="module")
def robot():
    with Baxter(scene=SCENE) as b:
        yield b


def _random_configs(robot, n, seed=0):
    rng = np.random.default_rng(seed)
    # Stay inside the limits by a margin so the configurations are generic.
    lo, hi = robot.lower + 0.3, robot.upper - 0.3
    return rng.uniform(lo, hi, size=(n, 7))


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
    q = _random_configs(robot, 25, seed=1)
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
    for q in _random_configs(robot, 3, seed=2):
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
    q = _random_configs(robot, 1, seed=3)[0]
    m = robot.mass_matrix(q)
    np.testing.assert_allclose(m, m.T, atol=1e-9)
    assert np.all(np.linalg.eigvalsh(m) > 0)
    zero = np.zeros(7)
    qdd = np.linspace(-1.0, 1.0, 7)
    gravity = robot.inverse_dynamics(q, zero, zero)
    assert np.abs(gravity).max() > 1.0  # the shoulder carries the arm's weight (N m)
    np.testing.assert_allclose(robot.inverse_dynamics(q, zero, qdd) - gravity, m @ qdd, atol=1e-6)


def test_ik_reaches_random_reachable_targets_below_a_tenth_of_a_millimetre(robot):
    for q in _random_configs(robot, 6, seed=4):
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


def test_obstacle_signed_distance_is_exact():
    top = SCENE.obstacle_top_z
    ox, oy = SCENE.obstacle_xy
    r_top, r_bottom = SCENE.obstacle_radii[-1], SCENE.obstacle_radii[0]
    pts = np.array(
        [
            [ox, oy, top + 0.03],  # above the top face
            [ox + r_bottom + 0.02, oy, SCENE.table_top_z + 0.01],  # beside the bottom
            [ox, oy, top - 0.01],  # inside, 1 cm under the top
            [ox + r_top + 0.03, oy, top + 0.04],
        ]
    )  # off the top edge: 3-4-5
    d = SCENE.obstacle_signed_distance(pts)
    np.testing.assert_allclose(d, [0.03, 0.02, -0.01, 0.05], atol=1e-12)
    # Brute force over a dense sampling of the surface agrees for outside points.
    rng = np.random.default_rng(5)
    q = np.c_[
        ox + rng.uniform(-0.2, 0.2, 50),
        oy + rng.uniform(-0.2, 0.2, 50),
        rng.uniform(top + 0.001, top + 0.1, 50),
    ]
    surface = []
    for r, z0, z1 in SCENE.cylinders():
        th, zz = np.meshgrid(np.linspace(0, 2 * np.pi, 180), np.linspace(z0, z1, 20))
        surface.append(np.c_[ox + r * np.cos(th.ravel()), oy + r * np.sin(th.ravel()), zz.ravel()])
        rr, th = np.meshgrid(np.linspace(0, r, 30), np.linspace(0, 2 * np.pi, 180))
        surface.append(
            np.c_[ox + (rr * np.cos(th)).ravel(), oy + (rr * np.sin(th)).ravel(), np.full(rr.size, z1)]
        )
    surface = np.vstack(surface)
    brute = np.linalg.norm(q[:, None] - surface[None], axis=2).min(axis=1)
    np.testing.assert_allclose(SCENE.obstacle_signed_distance(q), brute, atol=2e-3)


def test_scene_dimensions_are_consistent():
    c = SCENE.circle_centers
    assert set(c) == {"A", "B", "C"}
    for centre in c.values():
        assert centre[2] == SCENE.table_top_z
        assert np.hypot(*(centre[:2] - SCENE.obstacle_xy)) == pytest.approx(SCENE.circle_ring_radius)
    assert SCENE.obstacle_top_z == pytest.approx(SCENE.table_top_z + 0.15)
    with pytest.raises(ValueError, match="circle_ring_radius"):
        TaskScene(circle_ring_radius=0.05)
    with pytest.raises(ValueError, match="obstacle_radii"):
        TaskScene(obstacle_radii=(0.04,), obstacle_heights=(0.05, 0.05))


def test_poke_errors_respects_the_task_order():
    c = SCENE.circle_centers
    good = np.array(
        [SCENE.rest_position, c["A"] + [0.003, 0, 0], c["B"], c["C"] + [0, 0, 0.004], SCENE.rest_position]
    )
    pe = poke_errors(good, SCENE)
    assert list(pe.circle) == ["A", "B", "C"]
    np.testing.assert_allclose(pe.distance_m, [0.003, 0.0, 0.004], atol=1e-12)
    assert list(pe["sample"]) == [1, 2, 3]
    wrong_order = np.array([SCENE.rest_position, c["C"], c["B"], c["A"], SCENE.rest_position])
    assert poke_errors(wrong_order, SCENE).distance_m.max() > 0.1


def test_bad_input_is_rejected(robot):
    with pytest.raises(ValueError, match="pen_offset"):
        Baxter(pen_offset=(0.0, 0.05))
    with pytest.raises(TypeError, match="scene"):
        Baxter(scene="table")
    with pytest.raises(ValueError, match="q"):
        robot.set_joints(np.zeros(6))
    with pytest.raises(ValueError, match="joints"):
        robot.replay(np.zeros((10, 6)))
    with pytest.raises(ValueError, match="target"):
        robot.inverse_kinematics([0.5, 0.0])
    with pytest.raises(ValueError, match="NaN"):
        robot.inverse_kinematics([0.5, np.nan, 0.0])
    with pytest.raises(ValueError, match="tip_path"):
        poke_errors(np.zeros((10, 2)))


def test_check_task_accepts_the_reference_and_rejects_a_reversed_one(robot):
    from repro.sim.baxter import check_task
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
