"""Baxter's right arm with a pen, in PyBullet DIRECT mode (headless): paper 1, Sec. 5.1-5.2.

The robot is the ``baxter_description`` URDF of the ``example-robot-data`` package (BSD), loaded in
place from where pip installs it (``site-packages/cmeel.prefix/share/example-robot-data/robots``), so
its ``package://example-robot-data/...`` meshes resolve.  Loading takes ~2 s with visual meshes and
<0.1 s with ``visual=False`` (``URDF_IGNORE_VISUAL_SHAPES``, what the tests use).

The seven right-arm joints are ``right_s0, right_s1, right_e0, right_e1, right_w0, right_w1,
right_w2`` -- the paper's S0, S1, E0, E1, W1, W2, W3 (the paper numbers the wrist joints from 1).
A pen is fixed to the gripper's end point (link ``right_gripper``); its tip is ``pen_offset`` (m) in
that link's frame (default 5 cm along the gripper axis, beyond the fingers).

* forward kinematics of the tip: :meth:`Baxter.tip_position` (PyBullet's link state) and
  :meth:`Baxter.tip_path` (vectorised over the samples in numpy, on the kinematic chain read from
  PyBullet at construction; equal to PyBullet's double-precision link state to ~1e-15 m);
* inverse kinematics (:meth:`Baxter.inverse_kinematics`, :meth:`Baxter.inverse_kinematics_path`):
  PyBullet's null-space IK (joint limits, rest pose) as the first guess, then damped least-squares
  Newton steps on the exact tip Jacobian (5 task rows: tip position and pen-axis direction, the
  rotation about the pen left free), with a null-space pull towards the rest pose and clamping to
  the joint limits, until the tip error is below ``tolerance_m`` (default 0.1 mm; the task needs
  for < 1 mm);
* kinematic replay (:meth:`Baxter.replay`): the exact kinematics of the joint path (position
  control at PyBullet's default force cap lags the reference);
* collision query against the task scene's obstacle (:meth:`Baxter.obstacle_clearance`), and
  :func:`check_task`: replay a (learned) joint trajectory and report how it pokes A, B, C and
  how close it comes to the obstacle and the table (:class:`TaskCheck`);
* headless renders with TinyRenderer (:meth:`Baxter.render`, needs ``visual=True``);
* :meth:`Baxter.jacobian`, :meth:`Baxter.mass_matrix`, :meth:`Baxter.inverse_dynamics`: the one
  place that calls ``calculateJacobian``/``calculateMassMatrix``/``calculateInverseDynamics``, with
  plain Python lists (PyBullet 3.2.7 segfaults when handed numpy arrays there).

Each :class:`Baxter` owns its own PyBullet client (``physicsClientId`` is passed to every call);
close it with :meth:`Baxter.close` or use it as a context manager.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib.metadata import PackageNotFoundError, distribution
from pathlib import Path

import numpy as np
import pandas as pd

from repro._checks import as_float_array, as_int, as_positive_float
from repro.sim import OwnsClient, quiet_native_output
from repro.sim.scene import SceneBodies, TaskScene, load_scene

__all__ = [
    "Baxter",
    "IKSolution",
    "IKPath",
    "Clearance",
    "Render",
    "TaskCheck",
    "check_task",
    "baxter_urdf_path",
    "RIGHT_ARM_JOINTS",
    "PAPER_JOINT_NAMES",
    "DEFAULT_PEN_OFFSET",
    "DEFAULT_REST_POSE",
    "PEN_DOWN",
]

RIGHT_ARM_JOINTS = ("right_s0", "right_s1", "right_e0", "right_e1", "right_w0", "right_w1", "right_w2")
PAPER_JOINT_NAMES = ("S0", "S1", "E0", "E1", "W1", "W2", "W3")
TIP_LINK = "right_gripper"
DEFAULT_PEN_OFFSET = (0.0, 0.0, 0.05)
# A relaxed "untucked" right arm above the table (rad); the IK's null space pulls towards it.
DEFAULT_REST_POSE = (0.30, -0.60, 0.60, 1.60, -0.40, 0.85, 0.0)
PEN_DOWN = (0.0, 0.0, -1.0)
_SETTLED_RAD = 1e-6  # null-space step below which the redundancy resolution has converged
_URDF_IN_PACKAGE = "cmeel.prefix/share/example-robot-data/robots/baxter_description/urdf/baxter.urdf"


def baxter_urdf_path() -> Path:
    """Path of ``baxter.urdf`` inside the installed ``example-robot-data`` distribution."""
    try:
        dist = distribution("example-robot-data")
    except PackageNotFoundError:
        raise FileNotFoundError(
            "the example-robot-data package is not installed (pip install example-robot-data==6.0.0)"
        ) from None
    path = Path(dist.locate_file(_URDF_IN_PACKAGE))
    if not path.is_file():
        raise FileNotFoundError(f"baxter.urdf not found in example-robot-data at {path}")
    return path


@dataclass(frozen=True)
class IKSolution:
    """One inverse-kinematics solution: ``joints`` (7,) rad, the remaining tip error (m), the pen
    axis error (rad), the Newton iterations used and whether both errors met the tolerances."""

    joints: np.ndarray
    error_m: float
    axis_error_rad: float
    iterations: int
    converged: bool


@dataclass(frozen=True)
class IKPath:
    """IK along a path: ``joints`` (samples, 7) rad, ``error_m`` and ``axis_error_rad`` (samples,),
    ``iterations`` (samples,) and ``converged`` (all samples met the tolerances)."""

    joints: np.ndarray
    error_m: np.ndarray
    axis_error_rad: np.ndarray
    iterations: np.ndarray
    converged: bool


@dataclass(frozen=True)
class Clearance:
    """Distances to the obstacle along a joint trajectory, m, each (samples,).

    ``arm_m``: closest distance between any robot link's collision shape and the obstacle, from
    PyBullet's ``getClosestPoints`` (capped at the query radius ``max_distance``; negative =
    penetration).  ``pen_m``: exact signed distance of the pen (a segment from the gripper end
    point to the tip, sampled every 5 mm) to the obstacle.  ``tip_height_m``: the tip above the
    table surface.
    """

    arm_m: np.ndarray
    pen_m: np.ndarray
    tip_height_m: np.ndarray

    @property
    def min_m(self) -> float:
        """Smallest obstacle distance of arm or pen over the whole trajectory, m."""
        return float(min(self.arm_m.min(), self.pen_m.min()))


@dataclass(frozen=True)
class Render:
    """A rendered image: ``image`` (height, width, 3) uint8 RGB, ``camera`` (its parameters, a
    dict of numbers), ``view`` and ``projection`` (4, 4) OpenGL matrices (column vectors)."""

    image: np.ndarray
    camera: dict
    view: np.ndarray
    projection: np.ndarray

    def pixels(self, points) -> np.ndarray:
        """(n, 2) image coordinates (column, row; px) of world ``points`` (n, 3) m."""
        pts = np.atleast_2d(as_float_array(points, "points", ndim=(1, 2)))
        if pts.shape[1] != 3:
            raise ValueError(f"points must have shape (n, 3), got {pts.shape}")
        clip = (self.projection @ self.view @ np.c_[pts, np.ones(len(pts))].T).T
        ndc = clip[:, :3] / clip[:, 3:4]
        h, w = self.image.shape[:2]
        return np.column_stack([(ndc[:, 0] + 1) / 2 * w, (1 - ndc[:, 1]) / 2 * h])


def _joints_2d(joints, name: str = "joints") -> np.ndarray:
    q = as_float_array(joints, name, ndim=(1, 2))
    q2 = np.atleast_2d(q)
    if q2.shape[1] != 7:
        raise ValueError(f"{name} must have 7 columns (right-arm joints), got shape {q.shape}")
    return q2


class Baxter(OwnsClient):
    """Baxter in its own PyBullet DIRECT client, with a pen on the right gripper.

    Parameters
    ----------
    pen_offset : (3,) pen tip in the ``right_gripper`` link frame, m.
    visual : load the visual meshes (needed only for renders; ~2 s instead of <0.1 s).
    scene : a :class:`~repro.sim.scene.TaskScene` to load into the same client (needed for the
        obstacle query and for scene renders), or ``None``.
    rest_pose : (7,) right-arm rest pose for the IK's null space, rad.
    """

    def __init__(
        self,
        *,
        pen_offset=DEFAULT_PEN_OFFSET,
        visual: bool = False,
        scene: TaskScene | None = None,
        rest_pose=DEFAULT_REST_POSE,
    ):
        import pybullet as p  # noqa: PLC0415

        self._p = p
        offset = as_float_array(pen_offset, "pen_offset", ndim=1)
        if offset.shape != (3,):
            raise ValueError(f"pen_offset must have shape (3,), got {offset.shape}")
        self.pen_offset = offset
        if scene is not None and not isinstance(scene, TaskScene):
            raise TypeError(f"scene must be a TaskScene or None, got {type(scene).__name__}")
        self.scene = scene
        self.visual = bool(visual)
        urdf = baxter_urdf_path()
        self.client = p.connect(p.DIRECT)
        self._closed = False
        try:
            flags = p.URDF_USE_INERTIA_FROM_FILE
            if not visual:
                flags |= p.URDF_IGNORE_VISUAL_SHAPES
            with quiet_native_output():
                self.body = p.loadURDF(str(urdf), useFixedBase=True, flags=flags, physicsClientId=self.client)
            # Gravity only matters for inverse_dynamics (kinematic replay ignores it).
            p.setGravity(0, 0, -9.81, physicsClientId=self.client)
            self._index_joints()
            self._dof_snapshot = None
            self.rest_pose = self._check_q(rest_pose, "rest_pose")
            self.scene_bodies: SceneBodies | None = (
                load_scene(self.client, scene, visual=visual) if scene is not None else None
            )
            self._pen_body = self._make_pen() if visual else -1
            # The left arm mirrors the right rest pose so renders look like a real, untucked Baxter.
            mirror = self.rest_pose * np.array([-1, 1, -1, 1, -1, 1, -1])
            for j, v in zip(self._left_idx, mirror):
                p.resetJointState(self.body, j, float(v), physicsClientId=self.client)
            self.set_joints(self.rest_pose)
        except BaseException:
            self.close()
            raise

    # ----------------------------------------------------------------------------- life cycle
    # close(), __enter__/__exit__ and __del__ come from repro.sim.OwnsClient.

    # ----------------------------------------------------------------------------- structure
    def _index_joints(self) -> None:
        p, c = self._p, self.client
        names, movable = {}, []
        for j in range(p.getNumJoints(self.body, physicsClientId=c)):
            info = p.getJointInfo(self.body, j, physicsClientId=c)
            names[info[1].decode()] = j
            names.setdefault("link:" + info[12].decode(), j)
            if info[2] != p.JOINT_FIXED:
                movable.append(j)
        missing = [n for n in RIGHT_ARM_JOINTS if n not in names]
        if missing:
            raise RuntimeError(f"baxter.urdf lacks the right-arm joints {missing}")
        self._arm_idx = [names[n] for n in RIGHT_ARM_JOINTS]
        self._left_idx = [names[n.replace("right_", "left_")] for n in RIGHT_ARM_JOINTS]
        self._tip_link = names["link:" + TIP_LINK]
        self._movable = movable
        self._arm_dof = [movable.index(j) for j in self._arm_idx]
        self.joint_names = RIGHT_ARM_JOINTS
        self.paper_joint_names = PAPER_JOINT_NAMES
        lim = [p.getJointInfo(self.body, j, physicsClientId=c)[8:10] for j in self._arm_idx]
        self.lower = np.array([a for a, _ in lim])
        self.upper = np.array([b for _, b in lim])
        # The tip link's centre of mass frame (PyBullet's Jacobian point is given in it).
        st = p.getLinkState(self.body, self._tip_link, physicsClientId=c)
        self._inertial_pos = np.array(st[2])
        self._inertial_rot = np.array(p.getMatrixFromQuaternion(st[3])).reshape(3, 3)
        self._chain = self._read_chain()

    def _read_chain(self) -> list[tuple[np.ndarray, np.ndarray, int, np.ndarray | None]]:
        # The kinematic chain base -> tip link as PyBullet models it, one (offset d, rotation A,
        # arm column, axis) per joint: frame (o, R) -> (o + R d, R A Rot(axis, q)).  (o, R) is the
        # joint's pivot (the URDF link origin) with the link's *inertial* orientation, since
        # PyBullet expresses each joint frame in its parent's centre-of-mass frame; d adds the
        # parent's pivot-to-COM offset.  Fixed joints are folded into the next movable one.
        p, c = self._p, self.client
        links, j = [], self._tip_link
        while j >= 0:
            links.append(j)
            j = p.getJointInfo(self.body, j, physicsClientId=c)[16]
        base_pos, base_orn = p.getBasePositionAndOrientation(self.body, physicsClientId=c)
        self._chain_origin = (np.array(base_pos), _matrix(base_orn))
        column = dict(zip(self._arm_idx, range(7)))
        chain, d, a, com = [], np.zeros(3), np.eye(3), np.zeros(3)
        for j in reversed(links):
            info = p.getJointInfo(self.body, j, physicsClientId=c)
            d, a = d + a @ (com + np.array(info[14])), a @ _matrix(info[15]).T
            if info[2] == p.JOINT_REVOLUTE:
                chain.append((d, a, column[j], np.array(info[13])))
                d, a = np.zeros(3), np.eye(3)
            elif info[2] != p.JOINT_FIXED:
                raise RuntimeError(f"unexpected joint type {info[2]} on the arm chain")
            dyn = p.getDynamicsInfo(self.body, j, physicsClientId=c)
            com = _matrix(dyn[4]).T @ np.array(dyn[3])  # pivot -> COM, in the COM frame
        # The last entry maps the last movable frame to the tip link's pivot; its A to the URDF
        # link frame (the inertial orientation undone).
        chain.append((d, a @ _matrix(dyn[4]).T, -1, None))
        return chain

    def _fk_frames(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tip-link frames (URDF link frame) at ``q`` (n, 7) rad: origins (n, 3) m, rotations (n, 3, 3).

        Forward kinematics vectorised over the samples on the chain read from PyBullet; equals
        :meth:`_tip_path_pybullet`'s frames to round-off (tests/test_sim_baxter.py).
        """
        o0, r0 = self._chain_origin
        n = len(q)
        o = np.broadcast_to(o0, (n, 3))
        r = np.broadcast_to(r0, (n, 3, 3))
        for d, a, k, axis in self._chain:
            o = o + r @ d
            r = r @ a
            if axis is not None:
                r = r @ _axis_rotations(axis, q[:, k])
        return o, r

    def _check_q(self, q, name: str) -> np.ndarray:
        q = as_float_array(q, name, ndim=1)
        if q.shape != (7,):
            raise ValueError(f"{name} must have shape (7,), got {q.shape}")
        return q

    def _all_dofs(self, q_arm) -> list[float]:
        # Only the right arm ever moves after __init__, so the other DoFs come from a snapshot
        # (reading them back from PyBullet was most of the IK's time).
        if self._dof_snapshot is None:
            p, c = self._p, self.client
            self._dof_snapshot = [p.getJointState(self.body, j, physicsClientId=c)[0] for j in self._movable]
        full = list(self._dof_snapshot)
        for k, v in zip(self._arm_dof, q_arm):
            full[k] = float(v)
        return full

    # ----------------------------------------------------------------------------- state and FK
    def set_joints(self, q) -> None:
        """Set the seven right-arm joint angles (rad) kinematically (no dynamics)."""
        q = self._check_q(q, "q")
        self._set(q)

    def _set(self, q) -> None:
        p, c = self._p, self.client
        # One call for the seven joints: 5x faster than seven resetJointState calls.
        p.resetJointStatesMultiDof(self.body, self._arm_idx, [[float(v)] for v in q], physicsClientId=c)
        if self._pen_body >= 0:
            # The drawn pen spans the gripper's end point to the tip: its centre is half-way.
            pos, rot = self._tip_frame()
            mid = pos + rot @ (self.pen_offset / 2)
            p.resetBasePositionAndOrientation(
                self._pen_body, mid.tolist(), self._pen_orientation(rot), physicsClientId=c
            )

    def joints(self) -> np.ndarray:
        """The current seven right-arm joint angles, rad."""
        p, c = self._p, self.client
        return np.array([p.getJointState(self.body, j, physicsClientId=c)[0] for j in self._arm_idx])

    def _tip_frame(self):
        st = self._p.getLinkState(
            self.body, self._tip_link, computeForwardKinematics=True, physicsClientId=self.client
        )
        return np.array(st[4]), np.array(self._p.getMatrixFromQuaternion(st[5])).reshape(3, 3)

    def _tip_and_axis(self):
        pos, rot = self._tip_frame()
        tip = pos + rot @ self.pen_offset
        n = np.linalg.norm(self.pen_offset)
        axis = rot @ (self.pen_offset / n) if n > 0 else rot[:, 2]
        return tip, axis

    def tip_position(self, q=None) -> np.ndarray:
        """(3,) pen-tip position (m, base frame) at joints ``q`` (rad; default: current)."""
        if q is not None:
            self.set_joints(q)
        return self._tip_and_axis()[0]

    def pen_axis(self, q=None) -> np.ndarray:
        """(3,) unit vector from the gripper end point towards the pen tip, at ``q`` (rad)."""
        if q is not None:
            self.set_joints(q)
        return self._tip_and_axis()[1]

    def tip_path(self, joints) -> np.ndarray:
        """(samples, 3) pen-tip positions (m) for a joint trajectory ``joints`` (samples, 7) rad.

        Forward kinematics vectorised over the samples; a robot with visual meshes instead sets
        each sample in PyBullet, so its drawn pen follows (then the arm is left at the last one).
        """
        q = _joints_2d(joints)
        if self._pen_body >= 0:  # renders: keep the pen body in step, sample by sample
            return self._tip_path_pybullet(q)
        o, r = self._fk_frames(q)
        return o + r @ self.pen_offset

    def _tip_path_pybullet(self, q: np.ndarray) -> np.ndarray:
        """Tip path through PyBullet, sample by sample (the reference of :meth:`_fk_frames`).

        The link frame is composed here from ``getLinkState``'s centre-of-mass frame and local
        inertial frame ([0]-[3], double precision): its own link frame ([4], [5]) is composed in
        single precision (errors ~3e-8 m).
        """
        p, c, link = self._p, self.client, self._tip_link
        out = np.empty((len(q), 3))
        for i, qi in enumerate(q):
            self._set(qi)
            st = p.getLinkState(self.body, link, computeForwardKinematics=True, physicsClientId=c)
            rot = _matrix(st[1]) @ _matrix(st[3]).T
            out[i] = np.array(st[0]) + rot @ (self.pen_offset - np.array(st[2]))
        return out

    def replay(self, joints) -> np.ndarray:
        """Kinematic replay of ``joints`` (samples, 7) rad: the pen tip at each sample.

        Returns the (samples, 3) tip path, m (:meth:`tip_path`).  Kinematic replay is exact; it is
        what a well-tuned joint position controller converges to, without its tracking lag.
        """
        return self.tip_path(joints)

    # ----------------------------------------------------------------------------- dynamics wrappers
    def jacobian(self, q, local_position=None) -> tuple[np.ndarray, np.ndarray]:
        """Linear and angular Jacobians (3, 7) of a point on the tip link at right-arm joints ``q``.

        ``local_position``: the point in the ``right_gripper`` link frame, m (default: the pen tip).
        Passes plain lists to ``calculateJacobian`` (numpy arrays crash PyBullet 3.2.7).
        """
        q = self._check_q(q, "q")
        self._set(q)
        return self._jacobian(
            q,
            self.pen_offset if local_position is None else self._check_vec3(local_position, "local_position"),
        )

    @staticmethod
    def _check_vec3(v, name):
        v = as_float_array(v, name, ndim=1)
        if v.shape != (3,):
            raise ValueError(f"{name} must have shape (3,), got {v.shape}")
        return v

    def _jacobian(self, q, local_link):
        # PyBullet wants the point in the link's centre-of-mass frame.
        local_com = self._inertial_rot.T @ (np.asarray(local_link) - self._inertial_pos)
        full = self._all_dofs(q)
        zeros = [0.0] * len(full)
        lin, ang = self._p.calculateJacobian(
            self.body,
            self._tip_link,
            [float(v) for v in local_com],
            full,
            zeros,
            zeros,
            physicsClientId=self.client,
        )
        lin, ang = np.asarray(lin), np.asarray(ang)
        return lin[:, self._arm_dof], ang[:, self._arm_dof]

    def mass_matrix(self, q) -> np.ndarray:
        """(7, 7) joint-space inertia of the right arm at ``q`` (rad), kg m^2 (lists to PyBullet)."""
        q = self._check_q(q, "q")
        m = self._p.calculateMassMatrix(self.body, self._all_dofs(q), physicsClientId=self.client)
        return np.asarray(m)[np.ix_(self._arm_dof, self._arm_dof)]

    def inverse_dynamics(self, q, qd, qdd) -> np.ndarray:
        """(7,) right-arm joint torques (N m) for positions, velocities and accelerations (rad, /s,
        /s^2), the other joints held still (lists to ``calculateInverseDynamics``)."""
        q = self._check_q(q, "q")
        qd = self._check_q(qd, "qd")
        qdd = self._check_q(qdd, "qdd")
        pos = self._all_dofs(q)
        vel = [0.0] * len(pos)
        acc = [0.0] * len(pos)
        for k, a, b in zip(self._arm_dof, qd, qdd):
            vel[k], acc[k] = float(a), float(b)
        tau = self._p.calculateInverseDynamics(self.body, pos, vel, acc, physicsClientId=self.client)
        return np.asarray(tau)[self._arm_dof]

    # ----------------------------------------------------------------------------- inverse kinematics
    def inverse_kinematics(
        self,
        target,
        *,
        axis=PEN_DOWN,
        seed=None,
        tolerance_m: float = 1e-4,
        axis_tolerance_rad: float = 1e-3,
        max_iterations: int = 200,
        null_gain: float = 0.8,
        settle: bool = True,
        rest_pose=None,
    ) -> IKSolution:
        """Joint angles placing the pen tip at ``target`` with the pen along ``axis``.

        Parameters
        ----------
        target : (3,) tip position, m, base frame.
        axis : (3,) desired direction of the pen (gripper end point -> tip); default straight down.
        seed : (7,) starting joints, rad; ``None`` starts from PyBullet's null-space IK (joint
            limits, rest pose), then from the rest pose and a fixed set of restarts until one
            converges -- give a seed (the previous sample) along a path for continuity.
        tolerance_m, axis_tolerance_rad : convergence thresholds of the Newton refinement.
        max_iterations : Newton iterations at most.
        null_gain : fraction of the way towards the rest pose taken in the null space per step.
        settle : keep iterating until the null-space pull has converged (step < 1e-6 rad), so
            the redundancy is resolved the same way whatever the seed (the solution closest to the
            rest pose locally): a path's start and end configurations then agree when its tip
            start and end do.
        rest_pose : (7,) null-space target for this call, rad (default: the robot's rest pose).
        """
        target = self._check_vec3(target, "target")
        rest = None if rest_pose is None else self._check_q(rest_pose, "rest_pose")
        axis = self._check_vec3(axis, "axis")
        if np.linalg.norm(axis) == 0:
            raise ValueError("axis must be non-zero")
        axis = axis / np.linalg.norm(axis)
        tol = as_positive_float(tolerance_m, "tolerance_m")
        atol = as_positive_float(axis_tolerance_rad, "axis_tolerance_rad")
        max_iterations = as_int(max_iterations, "max_iterations", minimum=1)
        if seed is not None:
            return self._refine(
                self._check_q(seed, "seed"),
                target,
                axis,
                tol,
                atol,
                max_iterations,
                float(null_gain),
                bool(settle),
                rest,
            )
        # No seed: PyBullet's null-space IK first, then the rest pose, then a fixed set of
        # restarts (deterministic) in case the Newton steps get stuck on a joint limit.
        best = None
        for q0 in self._starts(target, axis):
            sol = self._refine(
                q0, target, axis, tol, atol, max_iterations, float(null_gain), bool(settle), rest
            )
            if sol.converged:
                return sol
            if best is None or sol.error_m < best.error_m:
                best = sol
        return best

    def _starts(self, target, axis):
        yield self._pybullet_ik(target, axis)
        yield self.rest_pose
        rng = np.random.default_rng(20260101)
        yield from rng.uniform(self.lower * 0.8, self.upper * 0.8, size=(8, 7))

    def _pybullet_ik(self, target, axis) -> np.ndarray:
        p, c = self._p, self.client
        self._set(self.rest_pose)
        _, rot = self._tip_frame()
        cur = (
            rot @ (self.pen_offset / np.linalg.norm(self.pen_offset))
            if np.any(self.pen_offset)
            else rot[:, 2]
        )
        # Smallest rotation taking the current pen axis onto the target axis.
        v, cth = np.cross(cur, axis), float(np.dot(cur, axis))
        vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
        r_align = np.eye(3) + vx + vx @ vx / (1 + cth) if cth > -0.999 else np.diag([1, -1, -1.0])
        r_target = r_align @ rot
        link_target = target - r_target @ self.pen_offset
        quat = _quat_from_matrix(r_target)
        lower, upper, ranges, rest = [], [], [], []
        for j in self._movable:
            info = p.getJointInfo(self.body, j, physicsClientId=c)
            lo, hi = info[8], info[9]
            if hi <= lo:
                lo, hi = -np.pi, np.pi
            lower.append(lo)
            upper.append(hi)
            ranges.append(hi - lo)
            rest.append(p.getJointState(self.body, j, physicsClientId=c)[0])
        sol = p.calculateInverseKinematics(
            self.body,
            self._tip_link,
            link_target.tolist(),
            quat.tolist(),
            lowerLimits=lower,
            upperLimits=upper,
            jointRanges=ranges,
            restPoses=rest,
            maxNumIterations=200,
            residualThreshold=1e-5,
            physicsClientId=c,
        )
        q = np.array([sol[k] for k in self._arm_dof])
        return np.clip(q, self.lower, self.upper)

    def _refine(
        self, q, target, axis, tol, atol, max_iterations, null_gain, settle: bool = False, rest=None
    ) -> IKSolution:
        # Two unit vectors spanning the plane normal to the target axis: rotation about the pen
        # axis is left free (5 task rows, 2-D null space).
        helper = np.array([1.0, 0, 0]) if abs(axis[0]) < 0.9 else np.array([0, 1.0, 0])
        b1 = np.cross(axis, helper)
        b1 /= np.linalg.norm(b1)
        basis = np.vstack([b1, np.cross(axis, b1)])
        q = np.clip(np.asarray(q, dtype=float), self.lower, self.upper)
        damping = 1e-4
        err = aerr = np.inf
        null_step = np.inf
        it = 0
        for it in range(max_iterations + 1):
            self._set(q)
            tip, a = self._tip_and_axis()
            e_p = target - tip
            e_r = _cross3(a, axis)
            err = float(np.linalg.norm(e_p))
            aerr = float(np.arctan2(np.linalg.norm(e_r), np.dot(a, axis)))
            done = err < tol and aerr < atol and (not settle or null_step < _SETTLED_RAD)
            if done or it == max_iterations:
                break
            j_lin, j_ang = self._jacobian(q, self.pen_offset)
            jac = np.vstack([j_lin, basis @ j_ang])
            e = np.concatenate([e_p, basis @ e_r])
            pinv = jac.T @ np.linalg.inv(jac @ jac.T + damping * np.eye(5))
            # The null space from the SVD (exact), not from the damped pseudo-inverse, whose
            # leak would keep the rest-pose pull from ever settling.
            basis_null = np.linalg.svd(jac)[2][5:].T
            pull = (self.rest_pose if rest is None else rest) - q
            null = basis_null @ (basis_null.T @ (null_gain * pull))
            null_step = float(np.abs(null).max())
            dq = pinv @ e + null
            step = np.abs(dq).max()
            if step > 0.3:  # far from the solution the linearisation is poor: cap the step (rad)
                dq *= 0.3 / step
            q = np.clip(q + dq, self.lower, self.upper)
        return IKSolution(
            joints=q.copy(),
            error_m=err,
            axis_error_rad=aerr,
            iterations=it,
            converged=bool(err < tol and aerr < atol),
        )

    def inverse_kinematics_path(
        self,
        targets,
        *,
        axis=PEN_DOWN,
        seed=None,
        tolerance_m: float = 1e-4,
        axis_tolerance_rad: float = 1e-3,
        max_iterations: int = 200,
        null_gain: float = 0.8,
        settle: bool = True,
        rest_poses=None,
    ) -> IKPath:
        """IK along a tip path ``targets`` (samples, 3) m, each sample warm-started from the last.

        The first sample starts from ``seed`` (7,) rad or, if ``None``, from PyBullet's null-space
        IK; continuity of the warm start keeps the joint path smooth where the tip path is.
        ``rest_poses`` (samples, 7) rad, optional: a null-space target per sample (e.g. a wrist
        twist that leaves the tip where it is); default: the robot's rest pose throughout.
        """
        pts = as_float_array(targets, "targets", ndim=2)
        if pts.shape[1] != 3:
            raise ValueError(f"targets must have shape (samples, 3), got {pts.shape}")
        if rest_poses is not None:
            rest_poses = as_float_array(rest_poses, "rest_poses", ndim=2)
            if rest_poses.shape != (len(pts), 7):
                raise ValueError(f"rest_poses must have shape ({len(pts)}, 7), got {rest_poses.shape}")
        out = np.empty((len(pts), 7))
        errs, aerrs, its = np.empty(len(pts)), np.empty(len(pts)), np.empty(len(pts), dtype=int)
        q = seed
        for i, x in enumerate(pts):
            sol = self.inverse_kinematics(
                x,
                axis=axis,
                seed=q,
                tolerance_m=tolerance_m,
                axis_tolerance_rad=axis_tolerance_rad,
                max_iterations=max_iterations,
                null_gain=null_gain,
                settle=settle,
                rest_pose=None if rest_poses is None else rest_poses[i],
            )
            q = sol.joints
            out[i], errs[i], aerrs[i], its[i] = q, sol.error_m, sol.axis_error_rad, sol.iterations
        ok = bool(np.all(errs < tolerance_m) and np.all(aerrs < axis_tolerance_rad))
        return IKPath(joints=out, error_m=errs, axis_error_rad=aerrs, iterations=its, converged=ok)

    # ----------------------------------------------------------------------------- collision
    def obstacle_clearance(self, joints, *, max_distance: float = 0.2) -> Clearance:
        """Distances of the arm and the pen to the scene's obstacle along ``joints`` (samples, 7).

        Requires the robot to have been built with a ``scene``.  ``max_distance`` (m) caps the
        arm query (PyBullet reports no pair farther than it).
        """
        if self.scene_bodies is None:
            raise ValueError("obstacle_clearance needs a Baxter built with scene=TaskScene(...)")
        q = _joints_2d(joints)
        cap = as_positive_float(max_distance, "max_distance")
        p, c = self._p, self.client
        n_pen = max(2, int(np.ceil(np.linalg.norm(self.pen_offset) / 0.005)) + 1)
        frac = np.linspace(0.0, 1.0, n_pen)[:, None]
        arm = np.empty(len(q))
        pen_pts = np.empty((len(q), n_pen, 3))
        tips = np.empty((len(q), 3))
        for i, qi in enumerate(q):
            self._set(qi)
            best = cap
            for ob in self.scene_bodies.obstacle:
                for cp in p.getClosestPoints(self.body, ob, cap, physicsClientId=c):
                    best = min(best, cp[8])
            arm[i] = best
            pos, rot = self._tip_frame()
            tips[i] = pos + rot @ self.pen_offset
            pen_pts[i] = pos + frac * (rot @ self.pen_offset)
        pen = self.scene.obstacle_signed_distance(pen_pts.reshape(-1, 3)).reshape(len(q), n_pen)
        return Clearance(arm_m=arm, pen_m=pen.min(axis=1), tip_height_m=self.scene.height_above_table(tips))

    # ----------------------------------------------------------------------------- rendering
    def _make_pen(self) -> int:
        p, c = self._p, self.client
        length = float(np.linalg.norm(self.pen_offset))
        if length == 0:
            return -1
        vis = p.createVisualShape(
            p.GEOM_CYLINDER, radius=0.006, length=length, rgbaColor=[0.1, 0.1, 0.1, 1], physicsClientId=c
        )
        return p.createMultiBody(baseMass=0, baseVisualShapeIndex=vis, physicsClientId=c)

    def _pen_orientation(self, rot) -> list[float]:
        # The pen cylinder's z axis must lie along the offset direction.
        z = rot @ (self.pen_offset / np.linalg.norm(self.pen_offset))
        helper = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
        x = np.cross(helper, z)
        x /= np.linalg.norm(x)
        return _quat_from_matrix(np.column_stack([x, np.cross(z, x), z])).tolist()

    def render(
        self,
        *,
        width: int = 640,
        height: int = 480,
        target=(0.45, -0.25, 0.0),
        distance: float = 2.2,
        yaw: float = 50.0,
        pitch: float = -22.0,
        fov: float = 45.0,
        light_direction=(1.0, -0.6, 2.0),
    ) -> Render:
        """Render the robot (and scene) headless with TinyRenderer (``getCameraImage``).

        The camera looks at ``target`` (m) from ``distance`` (m) at ``yaw``/``pitch`` (degrees,
        PyBullet's convention) with a vertical field of view ``fov`` (degrees).  Needs
        ``visual=True`` for the meshes.
        """
        p, c = self._p, self.client
        width = as_int(width, "width", minimum=16)
        height = as_int(height, "height", minimum=16)
        target = self._check_vec3(target, "target")
        distance = as_positive_float(distance, "distance")
        fov = as_positive_float(fov, "fov")
        view = p.computeViewMatrixFromYawPitchRoll(
            target.tolist(), distance, float(yaw), float(pitch), 0.0, 2, physicsClientId=c
        )
        proj = p.computeProjectionMatrixFOV(fov, width / height, 0.05, 10.0, physicsClientId=c)
        _, _, rgba, _, _ = p.getCameraImage(
            width,
            height,
            view,
            proj,
            lightDirection=list(light_direction),
            shadow=1,
            renderer=p.ER_TINY_RENDERER,
            physicsClientId=c,
        )
        img = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[..., :3]
        camera = dict(
            target_x=float(target[0]),
            target_y=float(target[1]),
            target_z=float(target[2]),
            distance_m=distance,
            yaw_deg=float(yaw),
            pitch_deg=float(pitch),
            fov_deg=fov,
            width_px=width,
            height_px=height,
        )
        return Render(
            image=img,
            camera=camera,
            view=np.asarray(view).reshape(4, 4).T,
            projection=np.asarray(proj).reshape(4, 4).T,
        )

    def link_positions(self) -> dict[str, np.ndarray]:
        """World origin (m) of each right-arm joint's child link and of the pen tip."""
        p, c = self._p, self.client
        out = {}
        for name, j in zip(self.paper_joint_names, self._arm_idx):
            out[name] = np.array(
                p.getLinkState(self.body, j, computeForwardKinematics=True, physicsClientId=c)[4]
            )
        out["tip"] = self._tip_and_axis()[0]
        return out


@dataclass(frozen=True)
class TaskCheck:
    """A joint trajectory checked on Baxter in the task scene (:func:`check_task`).

    ``tip`` (samples, 3) m: the replayed pen path; ``pokes``: :func:`repro.sim.scene.poke_errors`
    of it (one row per circle A, B, C); ``clearance``: :class:`Clearance` to the obstacle.
    """

    tip: np.ndarray
    pokes: pd.DataFrame
    clearance: Clearance

    @property
    def max_poke_error_m(self) -> float:
        """Worst closest approach to a circle centre (A, B, C in order), m."""
        return float(self.pokes.distance_m.max())

    @property
    def min_clearance_m(self) -> float:
        """Smallest distance of arm or pen to the obstacle, m (negative: penetration)."""
        return self.clearance.min_m

    @property
    def min_tip_height_m(self) -> float:
        """Lowest pen-tip height above the table, m (negative: through the table)."""
        return float(self.clearance.tip_height_m.min())

    def succeeded(self, poke_tolerance_m: float = 0.01, penetration_m: float = 1e-3) -> bool:
        """Did the trajectory poke A, B and C (within ``poke_tolerance_m``) in order without
        going more than ``penetration_m`` into the obstacle or the table?"""
        return (
            self.max_poke_error_m <= poke_tolerance_m
            and self.min_clearance_m >= -penetration_m
            and self.min_tip_height_m >= -penetration_m
        )


def check_task(
    joints,
    *,
    scene: TaskScene | None = None,
    robot: Baxter | None = None,
    pen_offset=DEFAULT_PEN_OFFSET,
    stride: int = 1,
) -> TaskCheck:
    """Replay ``joints`` (samples, 7) rad on Baxter and check the task: pokes and obstacle.

    ``robot``: a Baxter built with a scene (reused; its scene and pen are used), else one is
    built (and closed) with ``scene`` (default :class:`TaskScene`) and ``pen_offset``.
    ``stride``: the clearance (a PyBullet distance query per sample) is evaluated on every
    ``stride``-th sample; the pokes always use every sample.
    """
    from repro.sim.scene import poke_errors  # noqa: PLC0415

    q = _joints_2d(joints)
    stride = as_int(stride, "stride", minimum=1)
    own = robot is None
    if own:
        robot = Baxter(pen_offset=pen_offset, scene=TaskScene() if scene is None else scene)
    elif not isinstance(robot, Baxter) or robot.scene_bodies is None:
        raise ValueError("robot must be a Baxter built with a scene to check the task")
    try:
        tip = robot.replay(q)
        return TaskCheck(
            tip=tip, pokes=poke_errors(tip, robot.scene), clearance=robot.obstacle_clearance(q[::stride])
        )
    finally:
        if own:
            robot.close()


def _cross3(a, b) -> np.ndarray:
    """Cross product of two 3-vectors (np.cross's generality costs ~20 us a call)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _matrix(quat) -> np.ndarray:
    """(3, 3) rotation matrix of an (x, y, z, w) unit quaternion (as PyBullet's, in numpy)."""
    x, y, z, w = (float(v) for v in quat)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def _axis_rotations(axis: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """(n, 3, 3) rotations by ``angles`` (n,) rad about the unit ``axis`` (3,) (Rodrigues)."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
    return np.eye(3) + s * k + (1 - c) * (k @ k)


def _quat_from_matrix(r) -> np.ndarray:
    """(x, y, z, w) quaternion of a rotation matrix (Shepperd's method)."""
    r = np.asarray(r, dtype=float)
    tr = np.trace(r)
    if tr > 0:
        s = 2 * np.sqrt(tr + 1)
        q = [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, s / 4]
    elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
        s = 2 * np.sqrt(1 + r[0, 0] - r[1, 1] - r[2, 2])
        q = [s / 4, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s, (r[2, 1] - r[1, 2]) / s]
    elif r[1, 1] > r[2, 2]:
        s = 2 * np.sqrt(1 + r[1, 1] - r[0, 0] - r[2, 2])
        q = [(r[0, 1] + r[1, 0]) / s, s / 4, (r[1, 2] + r[2, 1]) / s, (r[0, 2] - r[2, 0]) / s]
    else:
        s = 2 * np.sqrt(1 + r[2, 2] - r[0, 0] - r[1, 1])
        q = [(r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, s / 4, (r[1, 0] - r[0, 1]) / s]
    q = np.array(q)
    return q / np.linalg.norm(q)
