"""The iiwa 7 R800's PyBullet world (repro.sim.iiwa.scene): kinematics, dynamics wrappers, clients."""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest
from scipy.spatial.transform import Rotation

from repro.sim.iiwa import IIWA7, IiwaScene


@pytest.fixture(scope="module")
def scene():
    s = IiwaScene(physics_hz=1000.0)
    yield s
    s.close()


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


def test_bad_arguments_are_named():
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


# -- bad input never reaches the engine ------------------------------------------------------------


def test_render_rejects_bad_sizes_instead_of_aborting(scene):
    """TinyRenderer aborts the whole process on a negative width: the wrapper must refuse it."""
    with pytest.raises(ValueError, match="width"):
        scene.render(width=-5, height=10)
    with pytest.raises(ValueError, match="height"):
        scene.render(width=10, height=0)
    with pytest.raises(TypeError, match="width"):
        scene.render(width=10.5, height=10)
    with pytest.raises(ValueError, match="distance"):
        scene.render(32, 24, distance=float("nan"))


def test_nan_torques_raise_before_the_engine_and_leave_the_joints_finite(scene):
    scene.reset(scene.q_home)
    with pytest.raises(ValueError, match="tau"):
        scene.apply_torques([float("nan")] * 7)
    scene.step()
    assert np.all(np.isfinite(scene.joint_state()[0]))
    with pytest.raises(ValueError, match="tau"):
        scene.apply_torques([0.0] * 6)
    scene.reset(scene.q_home)


def test_mass_matrix_of_a_short_vector_raises(scene):
    with pytest.raises(ValueError, match="q must have 7"):
        scene.mass_matrix([0.0, 0.1, 0.2])
    with pytest.raises(ValueError, match="qd"):
        scene.inverse_dynamics(scene.q_home, [np.inf] + [0.0] * 6)


def test_scene_arguments_are_named_in_errors():
    with pytest.raises(ValueError, match="surface_height"):
        IiwaScene(surface_height=float("nan"))
    with pytest.raises(TypeError, match="surface_height"):
        IiwaScene(surface_height="low")
    with pytest.raises(ValueError, match="solver_iterations"):
        IiwaScene(solver_iterations=0)


class _EngineSpy:
    """Stands in for the pybullet module: records every call and fails on a non-finite vector."""

    def __init__(self, engine):
        self._engine = engine
        self.calls = []

    def __getattr__(self, name):
        real = getattr(self._engine, name)
        if not callable(real):
            return real

        def call(*args, **kwargs):
            for value in [*args, *kwargs.values()]:
                if isinstance(value, (list, tuple)) and value and all(isinstance(v, float) for v in value):
                    assert np.all(np.isfinite(value)), f"{name} got a non-finite vector {value}"
            self.calls.append(name)
            return real(*args, **kwargs)

        return call


def test_no_wrapper_passes_a_nan_or_wrong_length_vector_to_the_engine(scene, monkeypatch):
    """Every IiwaScene method that forwards a vector to pybullet validates it first."""
    import repro.sim.iiwa.scene as iiwa

    spy = _EngineSpy(p)
    monkeypatch.setattr(iiwa, "p", spy)
    nan7, short7 = [0.0] * 6 + [float("nan")], [0.0] * 6
    nan3, short3 = [0.0, float("inf"), 0.0], [0.0, -0.5]
    q = list(scene.q_home)
    calls = [
        ("reset", lambda v: scene.reset(v), 7),
        ("jacobian", lambda v: scene.jacobian(v), 7),
        ("mass_matrix", lambda v: scene.mass_matrix(v), 7),
        ("inverse_dynamics q", lambda v: scene.inverse_dynamics(v, q), 7),
        ("inverse_dynamics qd", lambda v: scene.inverse_dynamics(q, v), 7),
        ("inverse_dynamics qdd", lambda v: scene.inverse_dynamics(q, q, v), 7),
        ("apply_torques", lambda v: scene.apply_torques(v), 7),
        ("advance tau", lambda v: scene.advance(v, 2), 7),
        ("advance tool_force", lambda v: scene.advance([0.0] * 7, 2, tool_force=v, at=[0.0, -0.5, 0.1]), 3),
        ("advance at", lambda v: scene.advance([0.0] * 7, 2, tool_force=[0, 0, -1.0], at=v), 3),
        ("inverse_kinematics", lambda v: scene.inverse_kinematics(v), 3),
    ]
    for label, call, n in calls:
        for bad in (nan7, short7) if n == 7 else (nan3, short3):
            spy.calls.clear()
            with pytest.raises(ValueError):
                call(bad)
            assert spy.calls == [], f"{label}: the engine was called with {bad}"
    monkeypatch.undo()
    scene.reset(scene.q_home)


def test_advance_is_the_per_step_loop_and_counts_time():
    """advance(tau, n) == n x (apply_torques, step), bit for bit; scene.time follows the steps."""
    with IiwaScene(physics_hz=1000.0) as a, IiwaScene(physics_hz=1000.0) as b:
        q, qd = a.joint_state()
        tau = list(a.inverse_dynamics(q, qd))
        tau[6] += 0.3
        a.advance(tau, 7)
        for _ in range(7):
            b.apply_torques(tau)
            b.step()
        assert a.joint_state() == b.joint_state()
        assert a.time == pytest.approx(0.007) and b.time == pytest.approx(0.007)
        x0 = a.tcp_pose()[0]
        a.advance(tau, 50, tool_force=[0.0, 0.0, -40.0], at=x0)
        b.advance(tau, 50)
        assert a.contact_force() > b.contact_force() + 5.0  # the push reaches the table
        with pytest.raises(ValueError, match="at"):
            a.advance(tau, 1, tool_force=[0.0, 0.0, -1.0])
        with pytest.raises(ValueError, match="steps"):
            a.advance(tau, 0)


def test_tcp_pose_is_the_flange_plus_the_tool_along_its_axis(scene):
    scene.reset(np.asarray(scene.q_home) + 0.1)
    x, quat = scene.tcp_pose()
    flange = scene.flange_position()
    axis = Rotation.from_quat(quat).as_matrix()[:, 2]
    np.testing.assert_allclose(x, flange + IIWA7.tool_length * axis, atol=1e-9)
    scene.reset(scene.q_home)


def test_per_period_jacobian_and_bias_are_the_public_calls_number_for_number(scene):
    """The controller's unchecked list calls give exactly what jacobian(q).tolist() and
    inverse_dynamics(q, qd) give."""
    rng = np.random.default_rng(7)
    for _ in range(10):
        q = (np.asarray(scene.q_home) + rng.normal(0, 0.3, 7)).tolist()
        qd = rng.normal(0, 0.5, 7).tolist()
        assert [list(r) for r in scene._jacobian_rows(q)] == scene.jacobian(q).tolist()
        assert list(scene._bias_torques(q, qd)) == list(scene.inverse_dynamics(q, qd))
