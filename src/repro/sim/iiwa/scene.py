"""The iiwa 7 R800's PyBullet world (DIRECT, headless): the robot of
:mod:`repro.sim.iiwa.description`, a tool and a table, under torque control (paper 2, Sec. II-B).

A tool (cylinder + spherical tip, 0.3 kg, 0.10 m) is fixed to the flange; its tip is the tool centre
point (TCP) that touches the surface.  The surface is a static box whose top is at
``surface_height`` (default :data:`repro.arbitration.control.REFERENCE_HEIGHT`, 0.059 m, the
reference height of Eq. 4 at a = 0), centred under the reference point of Eq. (4).

Only the tool collides with the table by default (the other links cannot reach it while
pressing; dropping them from the collision pairs makes a physics step about 25 % cheaper).

Torque control: the default velocity motors are disabled once (VELOCITY_CONTROL, force 0), torques
are sent with TORQUE_CONTROL before every physics step (PyBullet forgets them after each step),
link damping is zeroed, and the dynamics calls (Jacobian, mass matrix, inverse dynamics) get Python
lists: pybullet 3.2.7 segfaults when handed numpy arrays there.  Every method that hands a vector
to the engine checks its length and finiteness first (a NaN torque would silently poison every
joint).  Each :class:`IiwaScene` owns its
own physics client, closed by :meth:`IiwaScene.close` (or ``with``).
"""

from __future__ import annotations

import math
import tempfile

import numpy as np
import pybullet as p

from repro import limits
from repro._checks import as_int, as_positive_float, check_vector
from repro._constraints import (
    Boolean,
    Ignored,
    Instance,
    Interval,
    Vector,
    declare_params,
    validate_params,
)
from repro.arbitration.control import REFERENCE_HEIGHT, REFERENCE_XY
from repro.sim import OwnsClient
from repro.sim.iiwa.description import IIWA7, Iiwa7Description, write_iiwa7_urdf

__all__ = ["IiwaScene", "TCP_DOWN_QUATERNION"]

#: An inverse-kinematics iteration that moves no joint by more than this, rad, has converged (on a
#: reachable target pybullet's answers then differ by ~1e-11 rad from one iteration to the next).
IK_STEP_TOLERANCE_RAD = 1e-9

#: Orientation (x, y, z, w) of the TCP with the tool pointing straight down (rotation pi about x).
TCP_DOWN_QUATERNION = (1.0, 0.0, 0.0, 0.0)


class IiwaScene(OwnsClient):
    """One PyBullet world (own DIRECT client): the iiwa 7 on the floor at the origin and a table.

    Parameters
    ----------
    physics_hz : float, default 1000.0
        Physics rate, Hz (>= 1000 recommended; PyBullet's fixed time step is 1/physics_hz).
    surface_height : float, default 0.059
        z of the table's top surface, m (Eq. 4's reference height).
    tcp_start : array_like, shape (3,), optional
        Initial TCP position, m; the arm is placed there by inverse kinematics with the tool pointing
        down.  Default: 5 mm above the surface at the x, y of Eq. (4).
    description : Iiwa7Description, default IIWA7
        The robot.
    solver_iterations : int, default 50
        PyBullet's constraint-solver iterations.
    link_collisions : bool, default False
        Whether links other than the tool collide with the table (they cannot reach it while
        pressing; the tool always collides).

    Attributes ``robot``, ``table``, ``client`` are PyBullet ids; ``tool_link`` the tool's link index;
    ``time`` the simulated time, s; ``tool_down_quaternion`` the orientation that points the tool
    straight down (the controller's orientation reference).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.sim.iiwa import IiwaScene
    >>> with IiwaScene() as scene:
    ...     tcp, quat = scene.tcp_pose()
    ...     q, qd = scene.joint_state()
    ...     hold = scene.inverse_dynamics(q, [0.0] * 7)  # gravity compensation
    ...     push = np.array(hold) + scene.jacobian(q)[:3].T @ [0.0, 0.0, -20.0]  # and 20 N down
    ...     scene.advance(push, steps=300)
    ...     force = scene.contact_force()
    ...
    >>> print(f"TCP {tcp[2] - 0.059:.3f} m above the table; after 0.3 s pressing: {force:.0f} N")
    TCP 0.005 m above the table; after 0.3 s pressing: 20 N
    """

    n_joints = 7
    tool_down_quaternion = TCP_DOWN_QUATERNION

    @validate_params(
        {
            "physics_hz": Interval(float, 100.0, 100_000.0),
            "surface_height": Interval(float, 0.0, 1.5),
            "tcp_start": [Vector(3, -2.0, 2.0), None],
            "description": Instance(Iiwa7Description, example=Iiwa7Description),
            "solver_iterations": Interval(int, 1, 1000),
            "link_collisions": Boolean(),
        }
    )
    def __init__(
        self,
        physics_hz: float = 1000.0,
        surface_height: float = REFERENCE_HEIGHT,
        tcp_start=None,
        description: Iiwa7Description = IIWA7,
        solver_iterations: int = 50,
        link_collisions: bool = False,
    ):
        self.physics_hz = as_positive_float(physics_hz, "physics_hz")
        self._dt = 1.0 / self.physics_hz
        self.surface_height = check_vector([surface_height], 1, "surface_height")[0]
        if not isinstance(description, Iiwa7Description):
            raise TypeError(f"description must be an Iiwa7Description, got {type(description).__name__}")
        self.description = description
        d = description
        self._bounds = {
            "q": [math.radians(v) + limits.JOINT_POSITION_MARGIN_RAD for v in d.position_limits_deg],
            "qd": [math.radians(v) * limits.JOINT_LIMIT_FACTOR for v in d.velocity_limits_deg_s],
            "tau": [v * limits.JOINT_LIMIT_FACTOR for v in d.torque_limits],
            "qdd": [limits.MAX_JOINT_ACCELERATION_RAD_S2] * self.n_joints,
        }
        solver_iterations = as_int(solver_iterations, "solver_iterations", minimum=1)
        if tcp_start is None:
            tcp_start = (REFERENCE_XY[0], REFERENCE_XY[1], self.surface_height + 0.005)
        tcp_start = check_vector(tcp_start, 3, "tcp_start")
        self.client = p.connect(p.DIRECT)
        self._closed = False
        c = self.client
        p.setGravity(0, 0, -9.81, physicsClientId=c)
        p.setPhysicsEngineParameter(
            fixedTimeStep=self._dt,
            numSolverIterations=solver_iterations,
            numSubSteps=0,
            physicsClientId=c,
        )
        with tempfile.TemporaryDirectory(prefix="repro_iiwa7_") as tmp:
            urdf = write_iiwa7_urdf(tmp, description)
            self.robot = p.loadURDF(
                str(urdf), [0, 0, 0], useFixedBase=True, flags=p.URDF_USE_INERTIA_FROM_FILE, physicsClientId=c
            )
        self.tool_link = p.getNumJoints(self.robot, physicsClientId=c) - 1
        self.joints = list(range(self.n_joints))
        # calculateJacobian's local position is measured from the link frame here (pybullet 3.2.7;
        # its documentation says the centre of mass; tests/test_sim_iiwa.py checks against finite
        # differences of the forward kinematics).
        self._tcp_local = [0.0, 0.0, description.tool_length]
        self._zeros = [0.0] * self.n_joints
        self._tcp_in_frame = np.array([0.0, 0.0, description.tool_length])
        self._tcp_offset = float(description.tool_length)
        self._steps = 0
        for j in range(-1, self.tool_link + 1):
            p.changeDynamics(
                self.robot, j, linearDamping=0.0, angularDamping=0.0, jointDamping=0.0, physicsClientId=c
            )
        p.changeDynamics(self.robot, self.tool_link, lateralFriction=0.8, physicsClientId=c)
        if not link_collisions:
            # Only the tool can reach the table in this task: dropping the other links from the
            # collision pairs makes each physics step about a quarter cheaper.
            for j in range(-1, self.tool_link):
                p.setCollisionFilterGroupMask(self.robot, j, 0, 0, physicsClientId=c)
        self._add_table()
        # Disable the default velocity motors once; torques are then sent every physics step.
        p.setJointMotorControlArray(
            self.robot, self.joints, p.VELOCITY_CONTROL, forces=[0.0] * self.n_joints, physicsClientId=c
        )
        self.q_home = self.inverse_kinematics(tcp_start)
        self.reset(self.q_home)

    def _add_table(self) -> None:
        # The table: a static box from the floor (or 5 cm deep) to surface_height, centred under
        # the reference point; the floor is drawn for the render only (nothing else can touch it).
        half = [0.3, 0.3, max(0.5 * self.surface_height, 0.025)]
        floor = p.createVisualShape(
            p.GEOM_BOX,
            halfExtents=[1.2, 1.2, 0.002],
            rgbaColor=[0.85, 0.85, 0.82, 1],
            physicsClientId=self.client,
        )
        p.createMultiBody(0.0, -1, floor, [0.0, -0.3, -0.002], physicsClientId=self.client)
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.client)
        vis = p.createVisualShape(
            p.GEOM_BOX, halfExtents=half, rgbaColor=[0.55, 0.4, 0.25, 1], physicsClientId=self.client
        )
        self.table = p.createMultiBody(
            0.0,
            col,
            vis,
            [REFERENCE_XY[0], REFERENCE_XY[1], self.surface_height - half[2]],
            physicsClientId=self.client,
        )
        p.changeDynamics(self.table, -1, lateralFriction=0.8, physicsClientId=self.client)

    @property
    def time(self) -> float:
        """Simulated time since the scene was made, s (physics steps / physics_hz)."""
        return self._steps / self.physics_hz

    # -- state -----------------------------------------------------------------------------------
    def _joint_vector(self, values, name: str, kind: str) -> list:
        """``values`` as 7 finite floats within the robot's declared limits of ``kind`` (q, qd,
        tau) and the margin of :mod:`repro.limits`; the message names ``name`` and the joint."""
        out = check_vector(values, self.n_joints, name)
        for i, (v, bound) in enumerate(zip(out, self._bounds[kind])):
            if not -bound <= v <= bound:
                unit = {"q": "rad", "qd": "rad/s", "tau": "N m"}.get(kind, "rad/s^2")
                raise ValueError(
                    f"IiwaScene: {name}[{i}]={v:g} is not allowed; it must be within +/-{bound:g} {unit} "
                    "(the joint's declared limit with the margin of repro.limits)"
                )
        return out

    @declare_params({"q": Vector(7)})
    def reset(self, q) -> None:
        """Put the joints at ``q`` (7,) rad with zero velocity (within the position limits plus
        :data:`repro.limits.JOINT_POSITION_MARGIN_RAD`)."""
        self._set_joints(self._joint_vector(q, "q", "q"))

    def _set_joints(self, q) -> None:
        for j, qj in zip(self.joints, q):
            p.resetJointState(self.robot, j, qj, 0.0, physicsClientId=self.client)

    def joint_state(self) -> tuple[list, list]:
        """Joint positions (rad) and velocities (rad/s) as Python lists."""
        states = p.getJointStates(self.robot, self.joints, physicsClientId=self.client)
        return [s[0] for s in states], [s[1] for s in states]

    def tcp_pose(self) -> tuple[tuple, tuple]:
        """TCP position (x, y, z) m and orientation quaternion (x, y, z, w), world frame.

        Plain tuples from one engine call: this runs every control period.
        """
        st = p.getLinkState(
            self.robot, self.tool_link, computeForwardKinematics=1, physicsClientId=self.client
        )
        x, y, z, w = st[5]
        fx, fy, fz = st[4]
        d = self._tcp_offset
        # the TCP is d along the link frame's z axis: the third column of its rotation matrix
        return (
            (
                fx + d * 2 * (x * z + w * y),
                fy + d * 2 * (y * z - w * x),
                fz + d * (1 - 2 * (x * x + y * y)),
            ),
            st[5],
        )

    def flange_position(self) -> np.ndarray:
        """Position of the flange (the tool link's frame), m."""
        st = p.getLinkState(
            self.robot, self.tool_link, computeForwardKinematics=1, physicsClientId=self.client
        )
        return np.asarray(st[4])

    def link_frame_positions(self) -> np.ndarray:
        """(8, 3) world positions of the joint origins 1..7 and the flange at the current q, m."""
        out = []
        for j in range(self.tool_link + 1):
            st = p.getLinkState(self.robot, j, computeForwardKinematics=1, physicsClientId=self.client)
            out.append(st[4])
        return np.asarray(out)

    # -- dynamics wrappers (lists only: pybullet 3.2.7 segfaults on numpy arrays here) --------------
    @declare_params({"q": Vector(7), "qd": Ignored()})
    def jacobian(self, q, qd=None) -> np.ndarray:
        """(6, 7) geometric Jacobian of the TCP: rows vx, vy, vz, wx, wy, wz (``qd`` is ignored:
        the Jacobian depends on the positions only)."""
        zeros = self._zeros
        lin, ang = p.calculateJacobian(
            self.robot,
            self.tool_link,
            self._tcp_local,
            self._joint_vector(q, "q", "q"),
            zeros,
            zeros,
            physicsClientId=self.client,
        )
        return np.array(lin + ang)

    def _jacobian_rows(self, q) -> tuple:
        """:meth:`jacobian` as six tuples of seven floats, for ``q`` the engine's own joint positions.

        The controller's per-period path: ``q`` comes from :meth:`joint_state` (a list of the
        engine's floats), so it is not re-checked, and the rows are not turned into an array and
        back (the same numbers as ``jacobian(q).tolist()``).
        """
        zeros = self._zeros
        lin, ang = p.calculateJacobian(
            self.robot, self.tool_link, self._tcp_local, q, zeros, zeros, physicsClientId=self.client
        )
        return lin + ang

    @declare_params({"q": Vector(7)})
    def mass_matrix(self, q) -> np.ndarray:
        """(7, 7) joint-space inertia matrix, kg m^2."""
        return np.asarray(
            p.calculateMassMatrix(self.robot, self._joint_vector(q, "q", "q"), physicsClientId=self.client)
        )

    @declare_params({"q": Vector(7), "qd": Vector(7), "qdd": [Vector(7), None]})
    def inverse_dynamics(self, q, qd, qdd=None) -> list:
        """Joint torques (N m) for q, qd, qdd: with qdd = 0, gravity plus Coriolis/centrifugal."""
        qdd = self._zeros if qdd is None else self._joint_vector(qdd, "qdd", "qdd")
        q, qd = self._joint_vector(q, "q", "q"), self._joint_vector(qd, "qd", "qd")
        return p.calculateInverseDynamics(self.robot, q, qd, qdd, physicsClientId=self.client)

    def _bias_torques(self, q, qd) -> tuple:
        """:meth:`inverse_dynamics` at zero acceleration (gravity plus Coriolis, N m) for the engine's
        own joint state ``q``, ``qd`` (lists from :meth:`joint_state`, so not re-checked)."""
        return p.calculateInverseDynamics(self.robot, q, qd, self._zeros, physicsClientId=self.client)

    @validate_params(
        {
            "tcp_position": Vector(3, -5.0, 5.0),
            "orientation": Vector(4, -1.0, 1.0),
            "iterations": Interval(int, 1, limits.MAX_IK_ITERATIONS),
        }
    )
    def inverse_kinematics(
        self, tcp_position, orientation=TCP_DOWN_QUATERNION, iterations: int = 20
    ) -> np.ndarray:
        """Joint angles (7,) placing the TCP at ``tcp_position`` with ``orientation`` (quaternion x, y, z, w).

        Damped least squares of PyBullet, iterated from an elbow-up rest pose at most ``iterations``
        times (at most :data:`repro.limits.MAX_IK_ITERATIONS`), and stopped as soon as an iteration
        moves no joint by more than :data:`IK_STEP_TOLERANCE_RAD` (converged); the joints are left at
        the solution's pose (call :meth:`reset` to restore
        another).  A target beyond the arm's reach is refused.
        """
        target = list(tcp_position)
        orientation = [float(v) for v in orientation]
        if abs(math.sqrt(sum(v * v for v in orientation)) - 1.0) > 1e-6:
            raise ValueError(
                f"IiwaScene.inverse_kinematics: orientation={orientation} is not allowed; "
                "it must be a unit quaternion (x, y, z, w)"
            )
        d = self.description
        reach = d.upper_arm + d.forearm + d.wrist_to_flange + d.tool_length
        if math.dist(target, (0.0, 0.0, d.shoulder_height)) > reach:
            raise ValueError(
                f"IiwaScene.inverse_kinematics: tcp_position={tuple(target)} is not allowed; it must lie "
                f"within the arm's reach ({reach:.3f} m from the shoulder at z = {d.shoulder_height:.3f} m)"
            )
        lim = d.position_limits.tolist()
        rest = [-math.pi / 2, 0.6, 0.0, -1.2, 0.0, 1.3, 0.0]
        self._set_joints(rest)
        # IK targets the link frame: aim the flange so that the TCP lands on the target.
        rot = np.array(p.getMatrixFromQuaternion(orientation)).reshape(3, 3)
        flange_target = (np.asarray(target, dtype=float) - rot @ self._tcp_in_frame).tolist()
        q = rest
        for _ in range(iterations):
            previous = q
            q = p.calculateInverseKinematics(
                self.robot,
                self.tool_link,
                flange_target,
                orientation,
                lowerLimits=[-v for v in lim],
                upperLimits=lim,
                jointRanges=[2 * v for v in lim],
                restPoses=rest,
                maxNumIterations=200,
                residualThreshold=1e-10,
                physicsClientId=self.client,
            )
            # pybullet's answer may leave the limits (unreachable targets): set it unchecked
            self._set_joints(q[:7])
            if max(abs(a - b) for a, b in zip(q[:7], previous[:7])) <= IK_STEP_TOLERANCE_RAD:
                break
        return np.asarray(q[:7], dtype=float)

    # -- actuation and sensing ---------------------------------------------------------------------
    @declare_params({"tau": Vector(7)})
    def apply_torques(self, tau) -> None:
        """Send joint torques (7,) N m for the next physics step (TORQUE_CONTROL)."""
        p.setJointMotorControlArray(
            self.robot,
            self.joints,
            p.TORQUE_CONTROL,
            forces=self._joint_vector(tau, "tau", "tau"),
            physicsClientId=self.client,
        )

    def step(self) -> None:
        """Advance the physics by one step of 1/physics_hz."""
        p.stepSimulation(physicsClientId=self.client)
        self._steps += 1

    @declare_params(
        {
            "tau": Vector(7),
            "steps": Interval(int, 1, limits.MAX_STEPS),
            "tool_force": [Vector(3), None],
            "at": [Vector(3), None],
        }
    )
    def advance(self, tau, steps: int, *, tool_force=None, at=None) -> None:
        """Hold joint torques ``tau`` (7,) N m, and a push on the tool, for ``steps`` physics steps.

        Parameters
        ----------
        tau : (7,) joint torques, N m, re-sent before every step (PyBullet forgets them after each).
        steps : number of physics steps (one control period: physics_hz / control rate).
        tool_force : (3,) force on the tool, N, world frame, applied before every step at the
            point ``at`` (3,) m, world frame (the person's push at the TCP); None or zero: no push.
        """
        forces = self._joint_vector(tau, "tau", "tau")
        if type(steps) is not int or not 1 <= steps <= limits.MAX_STEPS:
            steps = as_int(steps, "steps", minimum=1)
            if steps > limits.MAX_STEPS:
                raise ValueError(
                    f"IiwaScene.advance: steps={steps} is beyond repro.limits.MAX_STEPS={limits.MAX_STEPS}"
                )
        push = None
        point = None if at is None else check_vector(at, 3, "at")
        if tool_force is not None:
            push = check_vector(tool_force, 3, "tool_force")
            if point is None:
                raise ValueError("at (the point where tool_force acts, m) is needed with tool_force")
            if push == [0.0, 0.0, 0.0]:
                push = None
        robot, joints, tool, c = self.robot, self.joints, self.tool_link, self.client
        torque_mode, world = p.TORQUE_CONTROL, p.WORLD_FRAME
        set_torques, push_tool, step = p.setJointMotorControlArray, p.applyExternalForce, p.stepSimulation
        for _ in range(steps):
            set_torques(robot, joints, torque_mode, forces=forces, physicsClientId=c)
            if push is not None:
                push_tool(robot, tool, push, point, world, physicsClientId=c)
            step(physicsClientId=c)
        self._steps += steps

    def contact_force(self) -> float:
        """Sum of the normal forces between robot and table, N (what a load cell under the tool reads)."""
        pts = p.getContactPoints(self.robot, self.table, physicsClientId=self.client)
        return float(sum(pt[9] for pt in pts))

    @validate_params(
        {
            "width": Interval(int, 1, limits.MAX_IMAGE_SIDE),
            "height": Interval(int, 1, limits.MAX_IMAGE_SIDE),
            "distance": Interval(float, 0.0, 100.0, closed="right"),
            "yaw": Interval(float, -3600.0, 3600.0),
            "pitch": Interval(float, -3600.0, 3600.0),
        }
    )
    def render(
        self,
        width: int = 480,
        height: int = 360,
        distance: float = 1.9,
        yaw: float = 50.0,
        pitch: float = -22.0,
    ) -> np.ndarray:
        """(height, width, 3) uint8 RGB image of the scene (TinyRenderer, works headless).

        ``width``, ``height`` in pixels (1 .. :data:`repro.limits.MAX_IMAGE_SIDE`); the camera looks
        at the table from ``distance`` m, ``yaw`` and ``pitch`` in degrees.
        """
        c = self.client
        view = p.computeViewMatrixFromYawPitchRoll(
            [0.0, -0.3, 0.45], distance, yaw, pitch, 0, 2, physicsClientId=c
        )
        proj = p.computeProjectionMatrixFOV(45, width / height, 0.05, 10.0, physicsClientId=c)
        img = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=c)
        return np.reshape(np.asarray(img[2], dtype=np.uint8), (height, width, 4))[:, :, :3]

    # -- lifetime ----------------------------------------------------------------------------------
    # close(), __enter__/__exit__ and __del__ come from repro.sim.OwnsClient.
