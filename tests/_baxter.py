"""Test helpers for Baxter: random configurations, and a replay of a joint trajectory in the task
scene that checks the task (:func:`check_task`).

Only the tests use the check (it was ``repro.sim.baxter.check_task``); it composes the library's
:meth:`~repro.sim.baxter.Baxter.replay`, :func:`repro.sim.scene.poke_errors` and
:meth:`~repro.sim.baxter.Baxter.obstacle_clearance`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro._checks import as_int
from repro.sim.baxter import DEFAULT_PEN_OFFSET, Baxter, Clearance
from repro.sim.baxter.description import _joints_2d
from repro.sim.scene import TaskScene


def random_configs(robot, n, seed=0):
    """``n`` random right-arm configurations (n, 7) rad, 0.3 rad inside the joint limits."""
    rng = np.random.default_rng(seed)
    # Stay inside the limits by a margin so the configurations are generic.
    lo, hi = robot.lower + 0.3, robot.upper - 0.3
    return rng.uniform(lo, hi, size=(n, 7))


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
    from repro.sim.scene import poke_errors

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
