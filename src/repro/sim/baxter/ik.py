"""Baxter's inverse kinematics: PyBullet's null-space IK as a first guess, then damped Newton steps.

Damped least-squares Newton steps on the exact tip Jacobian (5 task rows: tip position and pen-axis
direction, the rotation about the pen left free), with a null-space pull towards the rest pose and
clamping to the joint limits, until the tip error is below ``tolerance_m``.  Mixed into
:class:`repro.sim.baxter.Baxter`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro._checks import as_float_array, as_int, as_positive_float
from repro.sim.baxter._geometry import _cross3, _quat_from_matrix
from repro.sim.baxter.description import _SETTLED_RAD, PEN_DOWN

__all__ = ["IKSolution", "IKPath"]


@dataclass(frozen=True)
class IKSolution:
    """One inverse-kinematics solution (:meth:`Baxter.inverse_kinematics`).

    Attributes
    ----------
    joints : ndarray, shape (7,)
        Right-arm joint angles, rad.
    error_m : float
        The remaining tip error, m.
    axis_error_rad : float
        The remaining pen-axis error, rad.
    iterations : int
        Newton iterations used.
    converged : bool
        Whether both errors met the tolerances.

    Examples
    --------
    >>> from repro.sim.baxter import Baxter
    >>> from repro.sim.scene import TaskScene
    >>> with Baxter() as robot:
    ...     sol = robot.inverse_kinematics(TaskScene().circle_centers["A"])
    ...
    >>> sol.converged, sol.joints.shape, sol.error_m < 1e-4, sol.axis_error_rad < 1e-3
    (True, (7,), True, True)
    """

    joints: np.ndarray
    error_m: float
    axis_error_rad: float
    iterations: int
    converged: bool


@dataclass(frozen=True)
class IKPath:
    """IK along a path (:meth:`Baxter.inverse_kinematics_path`).

    Attributes
    ----------
    joints : ndarray, shape (samples, 7)
        Right-arm joint angles, rad.
    error_m : ndarray, shape (samples,)
        Tip error of each sample, m.
    axis_error_rad : ndarray, shape (samples,)
        Pen-axis error of each sample, rad.
    iterations : ndarray of int, shape (samples,)
        Newton iterations of each sample.
    converged : bool
        Whether every sample met the tolerances.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.sim.baxter import Baxter
    >>> from repro.sim.scene import TaskScene
    >>> a, b = TaskScene().circle_centers["A"], TaskScene().circle_centers["B"]
    >>> targets = a + np.linspace(0.0, 1.0, 20)[:, None] * (b - a) + [0.0, 0.0, 0.05]  # 5 cm above the table
    >>> with Baxter() as robot:
    ...     path = robot.inverse_kinematics_path(targets)
    ...
    >>> path.converged, path.joints.shape, bool(path.error_m.max() < 1e-4)
    (True, (20, 7), True)
    """

    joints: np.ndarray
    error_m: np.ndarray
    axis_error_rad: np.ndarray
    iterations: np.ndarray
    converged: bool


class _InverseKinematics:
    """Inverse kinematics of :class:`~repro.sim.baxter.Baxter` (a mixin: needs its chain and client)."""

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
