"""Baxter's right arm with a pen in its own PyBullet DIRECT client: structure, state, forward
kinematics, Jacobians and dynamics; inverse kinematics, collision and renders come from mixins
(:mod:`~repro.sim.baxter.ik`, :mod:`~repro.sim.baxter.collision`, :mod:`~repro.sim.baxter.render`)."""

from __future__ import annotations

import numpy as np

from repro._checks import as_float_array
from repro.sim import OwnsClient, quiet_native_output
from repro.sim.baxter._geometry import _axis_rotations, _matrix
from repro.sim.baxter.collision import _Collision
from repro.sim.baxter.description import (
    DEFAULT_PEN_OFFSET,
    DEFAULT_REST_POSE,
    PAPER_JOINT_NAMES,
    RIGHT_ARM_JOINTS,
    TIP_LINK,
    _joints_2d,
    baxter_urdf_path,
)
from repro.sim.baxter.ik import _InverseKinematics
from repro.sim.baxter.render import _Rendering
from repro.sim.scene import SceneBodies, TaskScene, load_scene

__all__ = ["Baxter"]


class Baxter(_InverseKinematics, _Collision, _Rendering, OwnsClient):
    """Baxter in its own PyBullet DIRECT client, with a pen on the right gripper.

    Parameters
    ----------
    pen_offset : array_like, shape (3,), default (0.0, 0.0, 0.05)
        Pen tip in the ``right_gripper`` link frame, m.
    visual : bool, default False
        Load the visual meshes (needed only for renders; ~2 s instead of <0.1 s).
    scene : TaskScene or None, default None
        A :class:`~repro.sim.scene.TaskScene` to load into the same client (needed for the obstacle
        query and for scene renders).
    rest_pose : array_like, shape (7,), default DEFAULT_REST_POSE
        Right-arm rest pose for the IK's null space, rad.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.sim.baxter import Baxter
    >>> from repro.sim.scene import TaskScene
    >>> scene = TaskScene()
    >>> with Baxter(scene=scene) as robot:
    ...     q = robot.inverse_kinematics(scene.circle_centers["B"]).joints  # the pen tip on circle B
    ...     tip = robot.tip_position(q)
    ...     path = robot.tip_path(np.vstack([robot.rest_pose, q]))  # vectorised forward kinematics
    ...     j_lin, j_ang = robot.jacobian(q)
    ...     m = robot.mass_matrix(q)
    ...
    >>> np.round(tip - scene.circle_centers["B"], 6) + 0.0
    array([0., 0., 0.])
    >>> path.shape, j_lin.shape, bool(np.allclose(m, m.T))
    ((2, 3), (3, 7), True)
    >>> robot.paper_joint_names
    ('S0', 'S1', 'E0', 'E1', 'W1', 'W2', 'W3')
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
        :meth:`_tip_path_pybullet`'s frames to round-off (tests/test_sim_baxter_robot.py).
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
