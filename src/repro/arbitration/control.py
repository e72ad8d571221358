"""Cartesian impedance control of the iiwa pressing on a horizontal surface (paper 2, Sec. II-B).

Eq. (3): ``F_end = K (x_ref - x) + D v`` and Eq. (4): ``x_ref = [0, -0.5657, 0.0590 - 0.2 a, 0, 0, 0]``.

**How we read the paper, and where we differ.**

* Sign of the damping: Eq. (3) writes ``+ D v``.  We read ``v`` as the velocity *error*
  ``xdot_ref - xdot`` with a reference that does not move (``xdot_ref = 0``), so the term is
  ``-D xdot``: a sign convention, not an unstable law.  Implemented: ``F_end = K (x_ref - x) - D xdot``
  (:func:`impedance_force`; the controller uses the same law).
* Orientation: the paper's reference has zero angles; we hold the tool pointing straight down
  (the scene's ``tool_down_quaternion``) with rotational stiffness ``k_rot`` = 20 N m/rad and
  damping ``d_rot`` = 1.5 N m s/rad (9.9 N m s/rad at 1 kHz made joint 7 diverge).
* z stiffness: the paper does not state K.  With the surface at the reference height of Eq. (4)
  (:data:`REFERENCE_HEIGHT`, 0.059 m), the reference sinks 0.2 a into it, so
  ``K_z = 50 N / 0.2 m = 250 N/m`` makes the robot push with ``50 a`` N: a = 1 would be the full
  50 N task force (:func:`stiffness_for_force`).
* Redundancy: the iiwa has 7 joints for a 6-D task; a joint-space spring-damper towards the
  start pose acts only in the null space of the Jacobian, so it does not change ``F_end``.

Joint torques: ``tau = J^T F_end + h(q, qd) + N tau_null`` with ``h`` the scene's inverse dynamics
at zero acceleration (gravity and Coriolis), clipped to the robot's torque limits.  The controller
takes the scene as an argument and never touches the physics engine itself; the commanded torques
are logged by the caller (PyBullet reports zero applied torque under torque control).
"""

from __future__ import annotations

import functools
import importlib
import math
import operator
from dataclasses import dataclass

import numpy as np

from repro._checks import (
    as_finite_float,
    as_float_array,
    as_positive_float,
    as_unit_interval,
)
from repro._constraints import (
    HasAttributes,
    Instance,
    Interval,
    Vector,
    declare_params,
    validate_params,
    validated_fields,
)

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


#: A positive force, N, or length, m (beyond 1e6 N or 5 m nothing in the task is physical).
_FORCE_N = Interval(float, 0.0, 1e6, closed="right")
_DEPTH_M = Interval(float, 0.0, 5.0, closed="right")
_HEIGHT_M = Interval(float, -5.0, 5.0)
_GAIN = Interval(float, 0.0, 1e6)


@functools.lru_cache(maxsize=1)
def _example_scene():
    # only the common parameter test's example of a valid scene (a real iiwa world); imported by
    # name so that this layer does not depend on the robots above it
    return importlib.import_module("repro.sim.iiwa").IiwaScene()


@validate_params({"full_force": _FORCE_N, "depth": _DEPTH_M})
def stiffness_for_force(full_force: float = 50.0, depth: float = REFERENCE_DEPTH) -> float:
    """z stiffness (N/m) such that a reference ``depth`` m into the surface pushes with ``full_force`` N.

    Parameters
    ----------
    full_force : float, default 50.0
        Force at a = 1, N (the paper's task force).
    depth : float, default :data:`REFERENCE_DEPTH` (0.2)
        How far the reference sinks at a = 1, m (Eq. 4).

    Examples
    --------
    >>> from repro.arbitration.control import stiffness_for_force
    >>> stiffness_for_force(), stiffness_for_force(20.0, depth=0.1)
    (250.0, 200.0)
    """
    return as_positive_float(full_force, "full_force") / as_positive_float(depth, "depth")


@validate_params({"a": Interval(float, 0.0, 1.0), "height": _HEIGHT_M, "depth": _DEPTH_M})
def reference_pose(
    a: float, *, height: float = REFERENCE_HEIGHT, depth: float = REFERENCE_DEPTH
) -> np.ndarray:
    """The reference end-point position of Eq. (4), (3,) m.

    Parameters
    ----------
    a : float
        Arbitration value in [0, 1] (the robot's share of the task force).
    height : float, default :data:`REFERENCE_HEIGHT` (0.059)
        Reference height at a = 0, m (Eq. 4).
    depth : float, default :data:`REFERENCE_DEPTH` (0.2)
        How far the reference sinks at a = 1, m (Eq. 4).

    Examples
    --------
    >>> from repro.arbitration.control import reference_pose
    >>> reference_pose(0.0).round(4), reference_pose(0.5).round(4)
    (array([ 0.    , -0.5657,  0.059 ]), array([ 0.    , -0.5657, -0.041 ]))
    """
    a = as_unit_interval(a, "a")
    height = as_finite_float(height, "height")
    depth = as_positive_float(depth, "depth")
    return np.array([REFERENCE_XY[0], REFERENCE_XY[1], height - depth * a])


@validated_fields(
    {
        "k_xy": _GAIN,
        "k_z": Interval(float, 0.0, 1e6, closed="right"),
        "d_xy": _GAIN,
        "d_z": _GAIN,
        "k_rot": _GAIN,
        "d_rot": _GAIN,
        "k_null": _GAIN,
        "d_null": _GAIN,
    }
)
@dataclass(frozen=True)
class ImpedanceGains:
    """Gains of Eq. (3) (stable form).  Translational N/m and N s/m; rotational N m/rad, N m s/rad.

    ``k_z`` defaults to :func:`stiffness_for_force` (250 N/m: a = 1 gives 50 N).  ``d_z`` = 30 N s/m
    is about critical for the ~1-3 kg the TCP weighs along z in our pose.  ``k_null``/``d_null`` act
    in the Jacobian's null space on the joints (N m/rad, N m s/rad).

    Examples
    --------
    >>> from repro.arbitration.control import ImpedanceGains
    >>> gains = ImpedanceGains(k_z=500.0)
    >>> gains.stiffness.tolist(), gains.damping.tolist()
    ([800.0, 800.0, 500.0, 20.0, 20.0, 20.0], [40.0, 40.0, 30.0, 1.5, 1.5, 1.5])
    """

    k_xy: float = 800.0
    k_z: float = 250.0
    d_xy: float = 40.0
    d_z: float = 30.0
    k_rot: float = 20.0
    d_rot: float = 1.5
    k_null: float = 5.0
    d_null: float = 0.5

    @property
    def stiffness(self) -> np.ndarray:
        """(6,) diagonal of K."""
        return np.array([self.k_xy, self.k_xy, self.k_z, self.k_rot, self.k_rot, self.k_rot])

    @property
    def damping(self) -> np.ndarray:
        """(6,) diagonal of D."""
        return np.array([self.d_xy, self.d_xy, self.d_z, self.d_rot, self.d_rot, self.d_rot])


def _quaternion_error(q_desired, q) -> tuple:
    """Rotation vector (3,) rad, world frame, turning orientation ``q`` into ``q_desired``.

    Quaternions (x, y, z, w), plain floats (this runs every control period): the log map of
    ``q_desired * conj(q)``, taken the shorter way round.
    """
    x1, y1, z1, w1 = q_desired
    x2, y2, z2, w2 = -q[0], -q[1], -q[2], q[3]  # conjugate of q
    w = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2
    x = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2
    y = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2
    z = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2
    if w < 0:
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    if s < 1e-12:
        return 2.0 * x, 2.0 * y, 2.0 * z
    k = 2.0 * math.atan2(s, w) / s
    return k * x, k * y, k * z


def _wrench(k, d, x, x_ref, twist, rotation_error) -> list:
    """Eq. (3), damping on the velocity: ``K (x_ref - x) - D v`` on plain floats (6 numbers)."""
    return [
        k[0] * (x_ref[0] - x[0]) - d[0] * twist[0],
        k[1] * (x_ref[1] - x[1]) - d[1] * twist[1],
        k[2] * (x_ref[2] - x[2]) - d[2] * twist[2],
        k[3] * rotation_error[0] - d[3] * twist[3],
        k[4] * rotation_error[1] - d[4] * twist[4],
        k[5] * rotation_error[2] - d[5] * twist[5],
    ]


def _quaternion(q, name: str) -> tuple:
    arr = as_float_array(q, name, ndim=1)
    if arr.shape != (4,):
        raise ValueError(f"{name} must be a quaternion (x, y, z, w), got shape {arr.shape}")
    norm = float(np.linalg.norm(arr))
    if abs(norm - 1.0) > 1e-6:
        raise ValueError(f"{name} must be a unit quaternion, got norm {norm:.6g}")
    return tuple(arr.tolist())


@validate_params(
    {
        "x": Vector(3),
        "v": Vector(3),
        "x_ref": Vector(3),
        "gains": Instance(ImpedanceGains, example=ImpedanceGains),
        "q": [Vector(4), None],
        "w": [Vector(3), None],
        "q_ref": [Vector(4), None],
    }
)
def impedance_force(x, v, x_ref, gains: ImpedanceGains, *, q=None, w=None, q_ref=None) -> np.ndarray:
    """End-point wrench of Eq. (3): ``F = K (x_ref - x) - D v``, (6,) [N, N m].

    The paper writes ``+ D v``; we read ``v`` as the velocity error ``xdot_ref - xdot`` with a
    fixed reference (``xdot_ref = 0``), so the damping term is ``-D xdot``: a sign convention, not
    an unstable law.  The controller computes its wrench with this same law.

    Parameters
    ----------
    x : array_like, shape (3,)
        TCP position, m, world frame.
    v : array_like, shape (3,)
        TCP linear velocity, m/s, world frame.
    x_ref : array_like, shape (3,)
        Reference position (Eq. 4), m.
    gains : ImpedanceGains
        The gains K and D.
    q, w, q_ref : array_like, optional
        Orientation quaternion (x, y, z, w), (3,) angular velocity (rad/s) and reference
        quaternion; omit all three for a force-only result (torque part zero).

    Returns
    -------
    ndarray, shape (6,)
        Force (N) and torque (N m).

    Examples
    --------
    The TCP on the table at rest, the reference of a = 0.5 (0.1 m below it): 25 N downwards.

    >>> from repro.arbitration.control import ImpedanceGains, impedance_force, reference_pose
    >>> x = reference_pose(0.0)
    >>> impedance_force(x, [0.0, 0.0, 0.0], reference_pose(0.5), ImpedanceGains()).round(3)
    array([  0.,   0., -25.,   0.,   0.,   0.])
    >>> round(float(impedance_force(x, [0.0, 0.0, -0.1], reference_pose(0.5), ImpedanceGains())[2]), 3)
    -22.0
    """
    if not isinstance(gains, ImpedanceGains):
        raise TypeError(f"gains must be an ImpedanceGains, got {type(gains).__name__}")
    vectors = {
        name: as_float_array(val, name, ndim=1) for name, val in (("x", x), ("v", v), ("x_ref", x_ref))
    }
    for name, arr in vectors.items():
        if arr.shape != (3,):
            raise ValueError(f"{name} must have 3 components, got shape {arr.shape}")
    given = [name for name, val in (("q", q), ("w", w), ("q_ref", q_ref)) if val is not None]
    if given and len(given) != 3:
        raise ValueError(f"give q, w and q_ref together (got only {', '.join(given)})")
    error, omega = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    if given:
        omega = as_float_array(w, "w", ndim=1)
        if omega.shape != (3,):
            raise ValueError(f"w must have 3 components, got shape {omega.shape}")
        error = _quaternion_error(_quaternion(q_ref, "q_ref"), _quaternion(q, "q"))
        omega = omega.tolist()
    twist = [*vectors["v"].tolist(), *omega]
    k, d = gains.stiffness.tolist(), gains.damping.tolist()
    return np.array(_wrench(k, d, vectors["x"].tolist(), vectors["x_ref"].tolist(), twist, error))


class CartesianImpedanceController:
    """Eq. (3)-(4) on a robot scene: a(t) in, joint torques out (paper 2, Sec. II-B).

    Parameters
    ----------
    scene : IiwaScene or similar
        The robot world, e.g. :class:`repro.sim.iiwa.IiwaScene`; the controller reads its
        ``joint_state()``, ``jacobian(q)``, ``tcp_pose()``, ``inverse_dynamics(q, qd)``, ``q_home``,
        ``surface_height``, ``tool_down_quaternion`` and ``description.torque_limits``.
    gains : ImpedanceGains, optional
        The gains of Eq. (3); default ``ImpedanceGains()``.
    height : float, optional
        Reference height at a = 0 (Eq. 4), m; default the scene's surface height.
    depth : float, default :data:`REFERENCE_DEPTH` (0.2)
        Reference depth at a = 1, m (Eq. 4).

    After each :meth:`command`, ``last`` holds the numbers of that control period for logging:
    ``x``, ``x_ref`` (3-tuples, m), ``wrench`` (6 floats), ``tau`` (the returned (7,) array),
    ``twist``, ``tau_null`` and ``null_vector`` (lists of floats; ``null_vector`` None at a
    singular Jacobian).  Torques are clipped to the robot's
    limits; the null-space spring pulls towards the scene's start pose ``q_home``; the orientation
    reference is the scene's tool-down quaternion.

    Examples
    --------
    Hold the reference of a = 0.4 for 0.5 s (100 control periods at 200 Hz):

    >>> from repro.arbitration.control import CartesianImpedanceController
    >>> from repro.sim.iiwa import IiwaScene
    >>> with IiwaScene() as scene:
    ...     controller = CartesianImpedanceController(scene)
    ...     for _ in range(100):
    ...         scene.advance(controller.command(0.4), steps=6)  # 1200 Hz physics
    ...     force = scene.contact_force()
    ...
    >>> controller.robot_force(0.4), round(force)
    (20.0, 20)
    """

    @validate_params(
        {
            "scene": HasAttributes(
                "joint_state",
                "jacobian",
                "tcp_pose",
                "inverse_dynamics",
                "q_home",
                "surface_height",
                what="a robot scene",
                example=_example_scene,
            ),
            "gains": [Instance(ImpedanceGains), None],
            "height": [_HEIGHT_M, None],
            "depth": _DEPTH_M,
        }
    )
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
        self.height = as_finite_float(scene.surface_height if height is None else height, "height")
        self.depth = as_positive_float(depth, "depth")
        self.q_ref = _quaternion(scene.tool_down_quaternion, "scene.tool_down_quaternion")
        self.q_null = np.asarray(scene.q_home, dtype=float)
        self.torque_limits = np.asarray(scene.description.torque_limits, dtype=float)
        self._q_null_list = self.q_null.tolist()
        self._limits_list = self.torque_limits.tolist()
        self._neg_limits = [-v for v in self._limits_list]
        self._n = None
        self._n_at = None
        self._k = gains.stiffness.tolist()
        self._d = gains.damping.tolist()
        # The per-period calls on the scene's own joint state (already checked for finiteness in
        # command): a scene may offer list-returning, unchecked versions (IiwaScene does).
        jacobian = getattr(scene, "_jacobian_rows", None)
        self._rows = jacobian if jacobian is not None else (lambda q: scene.jacobian(q).tolist())
        bias = getattr(scene, "_bias_torques", None)
        self._bias = bias if bias is not None else scene.inverse_dynamics
        self.last: dict = {}

    @declare_params({"a": Interval(float, 0.0, 1.0)})
    def robot_force(self, a: float) -> float:
        """Downward force (N) the robot exerts on the surface at arbitration ``a`` in [0, 1] if the
        TCP rests on the surface at the reference height: ``k_z * depth * a`` (50 a N by default)."""
        return self.gains.k_z * self.depth * as_unit_interval(a, "a")

    @declare_params({"a": Interval(float, 0.0, 1.0)})
    def command(self, a: float) -> np.ndarray:
        """Joint torques (7,) N m for arbitration value ``a`` in [0, 1] (Eq. 3-4).

        ``tau = J^T F + h(q, qd) + N tau_null``: ``F`` from :func:`impedance_force`'s law at the
        reference of Eq. (4), ``h`` gravity and Coriolis, clipped to the torque limits.  The caller
        holds them for the control period (``scene.advance``).
        """
        if type(a) is not float or not 0.0 <= a <= 1.0:  # a float in range: the per-period fast path
            a = as_unit_interval(a, "a")
        q, qd = self.scene.joint_state()
        if not math.isfinite(sum(q) + sum(qd)):
            raise ValueError("the scene's joint state is not finite (the simulation diverged)")
        rows = self._rows(q)
        x, quat = self.scene.tcp_pose()
        # Products on plain floats in a fixed order (not BLAS): the run is then the same number for
        # number on every machine, whatever kernel OpenBLAS picks for the CPU.
        q0, q1, q2, q3, q4, q5, q6 = qd
        twist = [
            r0 * q0 + r1 * q1 + r2 * q2 + r3 * q3 + r4 * q4 + r5 * q5 + r6 * q6
            for r0, r1, r2, r3, r4, r5, r6 in rows
        ]
        x_ref = (REFERENCE_XY[0], REFERENCE_XY[1], self.height - self.depth * a)
        wrench = _wrench(self._k, self._d, x, x_ref, twist, _quaternion_error(self.q_ref, quat))
        w0, w1, w2, w3, w4, w5 = wrench
        tau_null = self._null_torque(q, qd, rows)
        # J^T F + N tau_null + h, column by column of J, summed left to right
        tau = [
            w0 * c0 + w1 * c1 + w2 * c2 + w3 * c3 + w4 * c4 + w5 * c5 + tn + h
            for c0, c1, c2, c3, c4, c5, tn, h in zip(*rows, tau_null, self._bias(q, qd))
        ]
        # min(max(t, -lim), lim) written as comparisons: the same value for every t, NaN included
        tau = np.array([h if t > h else lo if t < lo else t for t, h, lo in self._limits(tau)])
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

    def _limits(self, tau):
        """(tau_i, limit_i, -limit_i) for each joint."""
        return zip(tau, self._limits_list, self._neg_limits)

    def _null_torque(self, q, qd, rows) -> list:
        """Posture spring-damper towards ``q_home`` projected with ``N = I - J^T (J J^T)^-1 J``.

        For a full-rank 6 x 7 J (``rows``: its six rows as lists), N = n n^T with n the unit null
        vector of J (:func:`_null_vector`).  n is recomputed when a joint has moved by more than
        1e-3 rad since (the pressing robot barely moves).
        """
        if self._n_at is None or max(map(abs, map(operator.sub, q, self._n_at))) > 1e-3:
            self._n = _null_vector(rows)  # None: singular J
            self._n_at = list(q)
        n = self._n
        if n is None:
            return [0.0] * 7
        kn, dn = self.gains.k_null, self.gains.d_null
        raw = [kn * (q0 - qi) - dn * vi for q0, qi, vi in zip(self._q_null_list, q, qd)]
        proj = sum(map(operator.mul, n, raw))
        return [ni * proj for ni in n]


def _null_vector(rows) -> list | None:
    """Unit vector spanning the null space of a 6 x 7 matrix of rank 6, or None if its rank is lower.

    ``rows``: the matrix as six lists of seven floats.  Gauss-Jordan elimination with partial
    pivoting on plain floats (no LAPACK: the same numbers on every machine); a pivot below 1e-12
    of the largest entry counts as zero.  The sign of the vector is arbitrary (N = n n^T).
    """
    a = [list(map(float, r)) for r in rows]
    m, n = len(a), len(a[0])
    scale = max(abs(v) for r in a for v in r)
    if not scale > 0:
        return None
    pivots: list[int] = []
    for c in range(n):
        r = len(pivots)
        if r == m:
            break
        p = max(range(r, m), key=lambda i: abs(a[i][c]))
        if abs(a[p][c]) <= 1e-12 * scale:
            continue  # a free column
        a[r], a[p] = a[p], a[r]
        top = a[r]
        for i in range(m):
            f = a[i][c] / top[c] if i != r else 0.0
            if f:
                row = a[i]
                for j in range(c, n):
                    row[j] -= f * top[j]
        pivots.append(c)
    if len(pivots) < m:
        return None
    free = next(c for c in range(n) if c not in pivots)
    x = [0.0] * n
    x[free] = 1.0
    for i, c in enumerate(pivots):
        x[c] = -a[i][free] / a[i][c]
    norm = math.sqrt(sum(v * v for v in x))
    return [v / norm for v in x]
