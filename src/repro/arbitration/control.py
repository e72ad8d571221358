"""Cartesian impedance control of the iiwa pressing on a horizontal surface (paper 2, Sec. II-B).

Eq. (3): ``F_end = K (x_ref - x) + D v`` and Eq. (4): ``x_ref = [0, -0.5657, 0.0590 - 0.2 a, 0, 0, 0]``.

**Where we differ from the paper.**

* Sign of the damping: Eq. (3) writes ``+ D v``, which *adds* energy (a negative damper) and makes
  the closed loop unstable.  We implement the stable form ``F_end = K (x_ref - x) - D v``.
* Orientation: the paper's reference has zero angles; we hold the tool pointing straight down
  (:data:`repro.sim.iiwa.TCP_DOWN_QUATERNION`) with rotational stiffness ``k_rot`` = 20 N m/rad and
  damping ``d_rot`` = 1.5 N m s/rad (measured elsewhere: 9.9 N m s/rad at 1 kHz made joint 7 diverge).
* z stiffness: the paper does not state K.  With the surface at the reference height of Eq. (4)
  (z = 0.059 m), the reference sinks 0.2 a into it, so ``K_z = 50 N / 0.2 m = 250 N/m`` makes the
  robot push with ``50 a`` N: a = 1 would be the full 50 N task force (:func:`stiffness_for_force`).
* Redundancy: the iiwa has 7 joints for a 6-D task; a joint-space spring-damper towards the
  start pose acts only in the null space of the Jacobian, so it does not change ``F_end``.

Joint torques: ``tau = J^T F_end + h(q, qd) + N tau_null`` with ``h`` from PyBullet's inverse
dynamics at zero acceleration (gravity and Coriolis), clipped to the iiwa's torque limits.  The
commanded torques are logged by the caller (PyBullet reports zero applied torque under torque control).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from repro._checks import as_positive_float, as_unit_interval, check_nonnegative_fields

__all__ = [
    "ImpedanceGains",
    "CartesianImpedanceController",
    "reference_pose",
    "stiffness_for_force",
    "impedance_force",
    "REFERENCE_XY",
    "REFERENCE_HEIGHT",
    "REFERENCE_DEPTH",
]

#: x, y of the reference point of Eq. (4), m.
REFERENCE_XY = (0.0, -0.5657)
#: z of the reference at a = 0, m (Eq. 4); we put the surface there.
REFERENCE_HEIGHT = 0.0590
#: How far the reference sinks at a = 1, m (Eq. 4).
REFERENCE_DEPTH = 0.2


def stiffness_for_force(full_force: float = 50.0, depth: float = REFERENCE_DEPTH) -> float:
    """z stiffness (N/m) such that a reference ``depth`` m into the surface pushes with ``full_force`` N."""
    return as_positive_float(full_force, "full_force") / as_positive_float(depth, "depth")


def reference_pose(
    a: float, *, height: float = REFERENCE_HEIGHT, depth: float = REFERENCE_DEPTH
) -> np.ndarray:
    """The reference end-point position of Eq. (4) for arbitration value ``a`` in [0, 1], (3,) m."""
    a = as_unit_interval(a, "a")
    return np.array([REFERENCE_XY[0], REFERENCE_XY[1], height - depth * a])


@dataclass(frozen=True)
class ImpedanceGains:
    """Gains of Eq. (3) (stable form).  Translational N/m and N s/m; rotational N m/rad, N m s/rad.

    ``k_z`` defaults to :func:`stiffness_for_force` (250 N/m: a = 1 gives 50 N).  ``d_z`` = 30 N s/m
    is about critical for the ~1-3 kg the TCP weighs along z in our pose.  ``k_null``/``d_null`` act
    in the Jacobian's null space on the joints (N m/rad, N m s/rad).
    """

    k_xy: float = 800.0
    k_z: float = 250.0
    d_xy: float = 40.0
    d_z: float = 30.0
    k_rot: float = 20.0
    d_rot: float = 1.5
    k_null: float = 5.0
    d_null: float = 0.5

    def __post_init__(self):
        check_nonnegative_fields(
            self,
            ("k_xy", "k_z", "d_xy", "d_z", "k_rot", "d_rot", "k_null", "d_null"),
            why=" (a negative gain destabilises the robot)",
        )
        if self.k_z == 0:
            raise ValueError("k_z must be > 0: the z stiffness is what turns a(t) into a force")

    @property
    def stiffness(self) -> np.ndarray:
        """(6,) diagonal of K."""
        return np.array([self.k_xy, self.k_xy, self.k_z, self.k_rot, self.k_rot, self.k_rot])

    @property
    def damping(self) -> np.ndarray:
        """(6,) diagonal of D."""
        return np.array([self.d_xy, self.d_xy, self.d_z, self.d_rot, self.d_rot, self.d_rot])


def _orientation_error(r_desired: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Rotation vector (3,) rad, world frame, that turns ``r`` into ``r_desired`` (log map)."""
    re = r_desired @ r.T
    v = 0.5 * np.array([re[2, 1] - re[1, 2], re[0, 2] - re[2, 0], re[1, 0] - re[0, 1]])
    s = float(np.linalg.norm(v))
    c = 0.5 * (float(np.trace(re)) - 1.0)
    if s < 1e-9:
        return v
    return v * (math.atan2(s, c) / s)


def _quaternion_error(q_desired, q) -> np.ndarray:
    """Rotation vector (3,) rad, world frame, turning orientation ``q`` into ``q_desired``.

    Quaternions (x, y, z, w); the same as :func:`_orientation_error` on the matrices.
    """
    return np.array(_quaternion_error_tuple(q_desired, q))


def _quaternion_error_tuple(q_desired, q) -> tuple:
    """Rotation vector (3,) rad, world frame, turning orientation ``q`` into ``q_desired``.

    Plain-float form of :func:`_quaternion_error` (this runs every control period).
    """
    x1, y1, z1, w1 = q_desired
    x2, y2, z2, w2 = -q[0], -q[1], -q[2], q[3]  # conjugate of q
    # q_e = q_desired * conj(q)
    w = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2
    x = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2
    y = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2
    z = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2
    if w < 0:  # the shorter way round
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    if s < 1e-12:
        return 2.0 * x, 2.0 * y, 2.0 * z
    k = 2.0 * math.atan2(s, w) / s
    return k * x, k * y, k * z


def impedance_force(x, v, x_ref, gains: ImpedanceGains, r=None, w=None, r_ref=None) -> np.ndarray:
    """End-point wrench of Eq. (3), stable form: ``K (x_ref - x) - D v`` (6,) [N, N m].

    Parameters
    ----------
    x, v : (3,) TCP position (m) and linear velocity (m/s), world frame.
    x_ref : (3,) reference position (Eq. 4), m.
    r, w, r_ref : (3, 3) orientation, (3,) angular velocity (rad/s), (3, 3) reference orientation;
        omit all three for a force-only result (torque part zero).
    """
    k, d = gains.stiffness, gains.damping
    f = np.zeros(6)
    f[:3] = k[:3] * (np.asarray(x_ref) - np.asarray(x)) - d[:3] * np.asarray(v)
    if r is not None:
        f[3:] = k[3:] * _orientation_error(np.asarray(r_ref), np.asarray(r)) - d[3:] * np.asarray(w)
    return f


class CartesianImpedanceController:
    """Eq. (3)-(4) on an :class:`repro.sim.iiwa.IiwaScene`: a(t) in, joint torques out.

    Parameters
    ----------
    scene : the robot world (its ``joint_state``, ``jacobian``, ``tcp_floats``, ``inverse_dynamics``,
        ``q_home``, ``surface_height``, ``description``).
    gains : :class:`ImpedanceGains`.
    height : reference height at a = 0 (Eq. 4), m; default the scene's surface height.
    depth : reference depth at a = 1, m (Eq. 4: 0.2).

    After each :meth:`command`, ``last`` holds the numbers of that control period (TCP position,
    reference, wrench, torques, null-space torque) for logging.  Torques are clipped to the iiwa's
    limits; the null-space spring pulls towards the scene's start pose ``q_home``.
    """

    def __init__(
        self,
        scene,
        gains: ImpedanceGains | None = None,
        *,
        height: float | None = None,
        depth: float = REFERENCE_DEPTH,
    ):
        if gains is None:
            gains = ImpedanceGains()
        if not isinstance(gains, ImpedanceGains):
            raise TypeError(f"gains must be an ImpedanceGains, got {type(gains).__name__}")
        self.scene = scene
        self.gains = gains
        self.height = float(scene.surface_height if height is None else height)
        self.depth = as_positive_float(depth, "depth")
        import pybullet as p  # noqa: PLC0415

        from repro.sim.iiwa import TCP_DOWN_QUATERNION  # noqa: PLC0415

        self.q_ref = tuple(float(v) for v in TCP_DOWN_QUATERNION)
        self.r_ref = np.array(p.getMatrixFromQuaternion(TCP_DOWN_QUATERNION)).reshape(3, 3)
        self.q_null = np.asarray(scene.q_home, dtype=float)
        self.torque_limits = np.asarray(scene.description.torque_limits, dtype=float)
        self._q_null_list = self.q_null.tolist()
        self._limits_list = self.torque_limits.tolist()
        self._n = None
        self._n_at = None
        self._minor_cols = np.array([[c for c in range(7) if c != i] for i in range(7)])
        self._minor_sign = np.array([(-1.0) ** i for i in range(7)])
        self._k = gains.stiffness.tolist()
        self._d = gains.damping.tolist()
        self.last: dict = {}

    def robot_force(self, a: float) -> float:
        """Downward force (N) the robot exerts on the surface at arbitration ``a`` if the TCP rests on
        the surface at the reference height: ``k_z * depth * a`` (50 a N with the defaults)."""
        return self.gains.k_z * self.depth * as_unit_interval(a, "a")

    def command(self, a: float) -> np.ndarray:
        """Compute the joint torques (7,) N m for arbitration value ``a`` (Eq. 3-4, stable form).

        The caller sends them every physics step (``scene.apply_torques``) until the next command.
        """
        scene = self.scene
        q, qd = scene.joint_state()
        jac = scene.jacobian(q)
        px, py, pz, quat = scene.tcp_floats()
        tw = (jac @ qd).tolist()
        z_ref = self.height - self.depth * float(a)
        kx, ky, kz, kr = self._k[0], self._k[1], self._k[2], self._k[3]
        dx, dy, dz, dr = self._d[0], self._d[1], self._d[2], self._d[3]
        ex, ey, ez = _quaternion_error_tuple(self.q_ref, quat)
        # Plain floats: a few numbers per period do not pay for numpy's per-call overhead.
        wrench = [
            kx * (REFERENCE_XY[0] - px) - dx * tw[0],
            ky * (REFERENCE_XY[1] - py) - dy * tw[1],
            kz * (z_ref - pz) - dz * tw[2],
            kr * ex - dr * tw[3],
            kr * ey - dr * tw[4],
            kr * ez - dr * tw[5],
        ]
        tau_task = (np.array(wrench) @ jac).tolist()
        # Null-space posture, projected with N = I - J^T (J J^T)^-1 J so it adds no end-point wrench.
        # For a full-rank 6 x 7 J, N = n n^T with n the unit null vector of J, whose components
        # are the signed 6 x 6 minors of J (one batched determinant).  n is recomputed when a
        # joint has moved by more than 1e-3 rad since (the pressing robot barely moves).
        if self._n_at is None or max(abs(u - v) for u, v in zip(q, self._n_at)) > 1e-3:
            n = np.linalg.det(jac[:, self._minor_cols].transpose(1, 0, 2)) * self._minor_sign
            nn = float(n @ n)
            self._n = (n / math.sqrt(nn)).tolist() if nn > 1e-24 else None  # None: singular J
            self._n_at = list(q)
        kn, dn = self.gains.k_null, self.gains.d_null
        if self._n is None:
            tau_null = [0.0] * 7
        else:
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
        x = np.array([px, py, pz])
        x_ref = np.array([REFERENCE_XY[0], REFERENCE_XY[1], z_ref])
        twist = tw
        self.last = {
            "x": x,
            "x_ref": x_ref,
            "wrench": wrench,
            "tau": tau,
            "twist": twist,
            "tau_null": tau_null,
            "null_vector": self._n,
        }
        return tau
