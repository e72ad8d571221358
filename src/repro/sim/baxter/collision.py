"""Baxter's collision query against the task scene's obstacle and table.  Mixed into
:class:`repro.sim.baxter.Baxter`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro._checks import as_positive_float
from repro.sim.baxter.description import _joints_2d

__all__ = ["Clearance"]


@dataclass(frozen=True)
class Clearance:
    """Distances to the obstacle along a joint trajectory, m, each (samples,).

    ``arm_m``: closest distance between any robot link's collision shape and the obstacle, from
    PyBullet's ``getClosestPoints`` (capped at the query radius ``max_distance``; negative =
    penetration).  ``pen_m``: exact signed distance of the pen (a segment from the gripper end
    point to the tip, sampled every 5 mm) to the obstacle.  ``tip_height_m``: the tip above the
    table surface.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.sim.baxter import Baxter
    >>> from repro.sim.scene import TaskScene
    >>> scene = TaskScene()
    >>> with Baxter(scene=scene) as robot:
    ...     rest = robot.inverse_kinematics(scene.rest_position).joints
    ...     above = robot.inverse_kinematics(scene.rest_position + [0.0, 0.0, 0.1]).joints
    ...     cl = robot.obstacle_clearance(np.vstack([rest, above]))
    ...
    >>> np.round(cl.pen_m, 4) + 0.0, round(cl.min_m, 4) + 0.0
    (array([0. , 0.1]), 0.0)
    """

    arm_m: np.ndarray
    pen_m: np.ndarray
    tip_height_m: np.ndarray

    @property
    def min_m(self) -> float:
        """Smallest obstacle distance of arm or pen over the whole trajectory, m."""
        return float(min(self.arm_m.min(), self.pen_m.min()))


class _Collision:
    """Obstacle clearance of :class:`~repro.sim.baxter.Baxter` (a mixin: needs its scene and client)."""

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
