"""Cartesian impedance control (repro.arbitration.control): Eq. (3) stable form, Eq. (4), static contact force."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from repro.arbitration import STATES
from repro.arbitration.control import (
    REFERENCE_XY,
    CartesianImpedanceController,
    ImpedanceGains,
    _null_vector,
    _quaternion_error,
    _wrench,
    impedance_force,
    reference_pose,
    stiffness_for_force,
)
from repro.sim.iiwa import IiwaScene


def test_reference_pose_is_eq4_and_k_z_gives_50_newton_at_full_authority():
    np.testing.assert_allclose(reference_pose(0.0), [0.0, -0.5657, 0.0590])
    np.testing.assert_allclose(reference_pose(0.5), [0.0, -0.5657, 0.0590 - 0.1])
    assert stiffness_for_force(50.0, 0.2) == pytest.approx(250.0)
    assert ImpedanceGains().k_z == pytest.approx(stiffness_for_force())
    with pytest.raises(ValueError, match="a"):
        reference_pose(1.2)


def test_damping_opposes_velocity():
    """The paper's '+ D v' would push along the motion; the implemented form opposes it."""
    g = ImpedanceGains()
    v = np.array([0.1, -0.2, 0.3])
    f = impedance_force(np.zeros(3), v, np.zeros(3), g)
    assert np.all(f[:3] * v < 0)
    np.testing.assert_allclose(f[:3], -g.damping[:3] * v)


def test_orientation_error_matches_scipy_rotvec():
    rng = np.random.default_rng(3)
    for _ in range(20):
        r_ref = Rotation.random(random_state=rng)
        r = Rotation.from_rotvec(rng.normal(size=3) * 0.8) * r_ref
        expected = (r_ref * r.inv()).as_rotvec()
        got = _quaternion_error(tuple(r_ref.as_quat()), tuple(r.as_quat()))
        np.testing.assert_allclose(got, expected, atol=1e-9)


def test_impedance_force_torque_part_and_bad_input():
    g = ImpedanceGains()
    down = (1.0, 0.0, 0.0, 0.0)
    tilted = tuple((Rotation.from_rotvec([0.1, 0.0, 0.0]) * Rotation.from_quat(down)).as_quat())
    f = impedance_force(np.zeros(3), np.zeros(3), np.zeros(3), g, q=tilted, w=[0.0, 0.0, 0.5], q_ref=down)
    np.testing.assert_allclose(f[3:], [-g.k_rot * 0.1, 0.0, -g.d_rot * 0.5], atol=1e-9)
    with pytest.raises(ValueError, match="x_ref"):
        impedance_force(np.zeros(3), np.zeros(3), [0.0, np.nan, 0.0], g)
    with pytest.raises(ValueError, match="v"):
        impedance_force(np.zeros(3), np.zeros(2), np.zeros(3), g)
    with pytest.raises(ValueError, match="together"):
        impedance_force(np.zeros(3), np.zeros(3), np.zeros(3), g, q=down)
    with pytest.raises(ValueError, match="unit quaternion"):
        impedance_force(np.zeros(3), np.zeros(3), np.zeros(3), g, q=(1, 1, 0, 0), w=np.zeros(3), q_ref=down)
    with pytest.raises(TypeError, match="gains"):
        impedance_force(np.zeros(3), np.zeros(3), np.zeros(3), {"k_z": 1.0})


def _scene():
    from repro.sim.iiwa import IiwaScene

    return IiwaScene()


def test_gains_reject_negative_and_non_numbers():
    with pytest.raises(ValueError, match="d_rot"):
        ImpedanceGains(d_rot=-1.0)
    with pytest.raises(ValueError, match="k_z"):
        ImpedanceGains(k_z=0.0)
    with pytest.raises(TypeError, match="k_xy"):
        ImpedanceGains(k_xy="stiff")
    with pytest.raises(TypeError, match="gains"):
        CartesianImpedanceController(_scene(), gains={"k_z": 250})
    with pytest.raises(TypeError, match="scene=<object"):
        CartesianImpedanceController(object())


def test_static_impedance_force_equals_k_z_times_penetration_at_every_level():
    """Contact force (sum of normal forces) = K_z x penetration of the reference, within 5 %.

    One scene, every arbitration level of the FSM plus a = 1, 1.5 s (300 control periods) each.
    """
    levels = sorted(set(STATES.values()) - {0.0}) + [1.0]
    with IiwaScene(physics_hz=1000.0) as scene:
        ctrl = CartesianImpedanceController(scene)
        sub = 5
        for a in levels:
            forces = []
            for _ in range(300):
                tau = ctrl.command(a)
                f = 0.0
                for _ in range(sub):
                    scene.apply_torques(tau)
                    scene.step()
                    f += scene.contact_force()
                forces.append(f / sub)
            measured = float(np.mean(forces[-50:]))
            penetration = ctrl.last["x"][2] - ctrl.last["x_ref"][2]
            expected = ctrl.gains.k_z * penetration
            assert measured == pytest.approx(expected, rel=0.05), (a, measured, expected)
            assert measured == pytest.approx(50.0 * a, rel=0.05), (a, measured)
            assert np.std(forces[-50:]) < 0.5
            # the TCP rests on the surface at the reference x, y
            np.testing.assert_allclose(ctrl.last["x"], [0.0, -0.5657, 0.059], atol=2e-3)


def test_null_space_torque_adds_no_end_point_wrench():
    """tau_null lies in the null space of J (so J^{+T} tau_null = 0) and the posture spring acts."""
    with IiwaScene() as scene:
        q = np.asarray(scene.q_home) + np.array([0.0, 0.05, 0.3, -0.05, 0.1, 0.0, -0.2])
        scene.reset(q)
        ctrl = CartesianImpedanceController(scene)
        ctrl.command(0.3)
        jac = scene.jacobian(q)
        tau_null = np.asarray(ctrl.last["tau_null"])
        assert np.linalg.norm(tau_null) > 1e-3
        np.testing.assert_allclose(jac @ tau_null, 0.0, atol=1e-9 * max(1.0, np.linalg.norm(tau_null)))
        n = np.asarray(ctrl.last["null_vector"])
        np.testing.assert_allclose(
            n, np.linalg.svd(jac)[2][-1] * np.sign(n @ np.linalg.svd(jac)[2][-1]), atol=1e-9
        )


def test_command_rejects_nan_and_out_of_range_authority():
    """a is the robot's share of the force, in [0, 1]: NaN gave NaN torques and 5.0 put the
    reference 0.94 m below the surface; both must raise, as robot_force does."""
    with IiwaScene() as scene:
        ctrl = CartesianImpedanceController(scene)
        for bad in (float("nan"), 5.0, -0.1, float("inf")):
            with pytest.raises(ValueError, match="a must lie in"):
                ctrl.command(bad)
            with pytest.raises(ValueError, match="a must lie in"):
                ctrl.robot_force(bad)
        with pytest.raises(TypeError, match="a"):
            ctrl.command("half")
        assert np.all(np.isfinite(ctrl.command(1)))  # an int in range is fine


class _FakeScene:
    """A duck-typed scene without physics: fixed joint state, Jacobian, TCP pose and bias."""

    def __init__(self, rng):
        self.q = rng.normal(0, 0.5, 7).tolist()
        self.qd = rng.normal(0, 0.2, 7).tolist()
        self.jac = rng.normal(0, 0.3, (6, 7))
        self.x = (0.01, -0.56, 0.07)
        self.quat = tuple(
            (Rotation.from_rotvec([0.05, -0.02, 0.1]) * Rotation.from_quat((1, 0, 0, 0))).as_quat()
        )
        self.bias = rng.normal(0, 1.0, 7).tolist()
        self.q_home = self.q
        self.surface_height = 0.059
        self.tool_down_quaternion = (1.0, 0.0, 0.0, 0.0)

        class _Description:
            torque_limits = (1e6,) * 7

        self.description = _Description()

    def joint_state(self):
        return self.q, self.qd

    def jacobian(self, q):
        return self.jac

    def tcp_pose(self):
        return self.x, self.quat

    def inverse_dynamics(self, q, qd):
        return self.bias


def test_controller_is_the_impedance_law_on_any_scene():
    """tau = J^T F + h + N tau_null with F = impedance_force(...) (Eq. 3-4): the controller takes
    the scene as an argument and computes its wrench with the one law."""
    scene = _FakeScene(np.random.default_rng(5))
    ctrl = CartesianImpedanceController(scene)
    a = 0.6
    tau = ctrl.command(a)
    twist = scene.jac @ np.asarray(scene.qd)
    wrench = impedance_force(
        scene.x, twist[:3], reference_pose(a), ctrl.gains, q=scene.quat, w=twist[3:], q_ref=(1, 0, 0, 0)
    )
    np.testing.assert_allclose(ctrl.last["wrench"], wrench, rtol=1e-12, atol=1e-12)
    tau_null = np.asarray(ctrl.last["tau_null"])
    np.testing.assert_allclose(scene.jac @ tau_null, 0.0, atol=1e-9)
    np.testing.assert_allclose(tau, wrench @ scene.jac + np.asarray(scene.bias) + tau_null, rtol=1e-12)


def test_control_module_does_not_need_the_physics_engine():
    """repro.arbitration.control imports without pybullet (the layer below the robot)."""
    import subprocess
    import sys

    code = (
        "import sys; sys.modules['pybullet'] = None\n"
        "import repro.arbitration.control as c\n"
        "assert not any(m == 'pybullet' or m.startswith('repro.sim') for m in sys.modules if sys.modules[m])\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_null_vector_spans_the_null_space_and_refuses_a_lower_rank():
    """_null_vector (plain-float Gauss-Jordan) against numpy's SVD on random 6 x 7 matrices, and
    None for rank 5 (two equal rows) and for the zero matrix."""
    from repro.arbitration.control import _null_vector

    rng = np.random.default_rng(3)
    for _ in range(50):
        jac = rng.normal(size=(6, 7)) * rng.uniform(0.01, 3.0)
        n = np.array(_null_vector(jac.tolist()))
        ref = np.linalg.svd(jac)[2][-1]
        assert abs(np.linalg.norm(n) - 1.0) < 1e-12
        np.testing.assert_allclose(n * np.sign(n @ ref), ref, atol=1e-9)
    low = rng.normal(size=(6, 7))
    low[5] = low[2]
    assert _null_vector(low.tolist()) is None
    assert _null_vector(np.zeros((6, 7)).tolist()) is None


class _OldController(CartesianImpedanceController):
    """The controller's earlier formulation, kept as the reference of its per-period fast path:
    the scene's public, checked calls, an array round trip for J, and min/max clipping."""

    def command(self, a):
        scene = self.scene
        q, qd = scene.joint_state()
        rows = scene.jacobian(q).tolist()
        x, quat = scene.tcp_pose()
        q0, q1, q2, q3, q4, q5, q6 = qd
        twist = [
            r0 * q0 + r1 * q1 + r2 * q2 + r3 * q3 + r4 * q4 + r5 * q5 + r6 * q6
            for r0, r1, r2, r3, r4, r5, r6 in rows
        ]
        x_ref = (REFERENCE_XY[0], REFERENCE_XY[1], self.height - self.depth * a)
        wrench = _wrench(self._k, self._d, x, x_ref, twist, _quaternion_error(self.q_ref, quat))
        w0, w1, w2, w3, w4, w5 = wrench
        tau_task = [
            w0 * c0 + w1 * c1 + w2 * c2 + w3 * c3 + w4 * c4 + w5 * c5 for c0, c1, c2, c3, c4, c5 in zip(*rows)
        ]
        if self._n_at is None or max(abs(u - v) for u, v in zip(q, self._n_at)) > 1e-3:
            self._n = _null_vector(rows)
            self._n_at = list(q)
        tau_null = [0.0] * 7
        if self._n is not None:
            kn, dn = self.gains.k_null, self.gains.d_null
            raw = [kn * (q0 - qi) - dn * vi for q0, qi, vi in zip(self._q_null_list, q, qd)]
            proj = sum(ni * ri for ni, ri in zip(self._n, raw))
            tau_null = [ni * proj for ni in self._n]
        bias = scene.inverse_dynamics(q, qd)
        tau = np.array(
            [
                min(max(t1 + t2 + t3, -lim), lim)
                for t1, t2, t3, lim in zip(tau_task, tau_null, bias, self._limits_list)
            ]
        )
        self.last = {
            "x": x,
            "x_ref": x_ref,
            "wrench": wrench,
            "tau": tau,
            "twist": twist,
            "tau_null": tau_null,
        }
        return tau


class _PublicOnly:
    """A scene seen through its public interface only (the controller's general path)."""

    def __init__(self, scene):
        self._scene = scene
        for name in ("q_home", "surface_height", "tool_down_quaternion", "description"):
            setattr(self, name, getattr(scene, name))
        self.joint_state, self.jacobian = scene.joint_state, scene.jacobian
        self.tcp_pose, self.inverse_dynamics = scene.tcp_pose, scene.inverse_dynamics


def _same_period(ctrl, ref, a):
    tau, expected = ctrl.command(a), ref.command(a)
    assert np.array_equal(tau, expected)
    for key, value in ref.last.items():
        assert list(ctrl.last[key]) == list(value), key
    return tau


def test_per_period_fast_path_is_the_earlier_formulation_number_for_number():
    """The controller on the iiwa's unchecked list calls, and on the public calls of any scene,
    gives exactly the torques and logged numbers of its earlier formulation, period after period
    while the person pushes the arm around (null vector recomputed on the way)."""
    rng = np.random.default_rng(8)
    with IiwaScene(physics_hz=1200.0) as scene:
        fast, general, ref = (
            CartesianImpedanceController(scene),
            CartesianImpedanceController(_PublicOnly(scene)),
            _OldController(scene),
        )
        recomputed = 0
        for k in range(600):
            a = float(np.clip(0.5 + 0.5 * np.sin(k / 40.0), 0.0, 1.0))
            before = fast._n_at
            tau = _same_period(fast, ref, a)
            assert np.array_equal(general.command(a), tau)
            recomputed += fast._n_at is not before
            push = (rng.normal(0, 20.0), rng.normal(0, 20.0), -abs(rng.normal(0, 30.0)))
            scene.advance(tau, 6, tool_force=push, at=fast.last["x"])
        assert recomputed > 3


def test_per_period_fast_path_clips_like_the_earlier_formulation():
    """At torque limits the comparisons clip exactly as min(max(t, -lim), lim) did."""
    rng = np.random.default_rng(9)
    for _ in range(20):
        scene = _FakeScene(rng)
        scene.description.torque_limits = tuple(rng.uniform(0.01, 2.0, 7))
        scene.jac = rng.normal(0, 0.3, (6, 7))
        ctrl, ref = CartesianImpedanceController(scene), _OldController(scene)
        tau = _same_period(ctrl, ref, float(rng.uniform(0, 1)))
        assert np.any(np.abs(tau) == np.asarray(scene.description.torque_limits))
