"""The teaching-task scene of paper 1 (Sec. 5.2, Fig. 5): a table, the obstacle O and circles A, B, C.

A pen fixed to Baxter's right gripper starts on its rest place on top of the obstacle O (stacked
cylinders), pokes circle A on the table, bypasses O, pokes B, bypasses O again, pokes C and returns
to the rest place: A -> O -> B -> O -> C -> O.

The paper gives no dimensions; every one is chosen here, once, in :class:`TaskScene` (SI units, in
Baxter's base frame: x forward, y to the robot's left, z up; the right arm works at y < 0).  The
table top is 0.18 m below the base frame origin (a 0.75 m table under Baxter's 0.93 m torso mount),
the obstacle stands 0.70 m in front of the base and 0.38 m to its right, inside the right arm's
comfortable workspace with the pen held vertically.  The circles lie on a ring of radius
0.18 m around O, to the left (A), the near side (B) and the right (C) of it.

Geometry helpers (no physics): :meth:`TaskScene.obstacle_signed_distance` (exact signed distance to
the union of the stacked cylinders), :func:`poke_errors` (how well a tip path pokes A, B and C).
:func:`load_scene` puts the scene into a PyBullet client (the robot lives in the same client, see
``repro.sim.baxter``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro._checks import as_float_array
from repro._constraints import Array, Boolean, Instance, Interval, Vector, validate_params, validated_fields

__all__ = ["TaskScene", "SceneBodies", "load_scene", "poke_errors", "CIRCLES"]

CIRCLES = ("A", "B", "C")


def _length(low: float = 0.0) -> Interval:
    return Interval(float, low, 5.0, closed="right")


@validated_fields(
    {
        "floor_z": Interval(float, -5.0, 5.0),
        "table_top_z": Interval(float, -5.0, 5.0),
        "table_center_xy": Vector(2, -5.0, 5.0),
        "table_size_xy": Vector(2, 1e-3, 10.0),
        "table_thickness": _length(),
        "obstacle_xy": Vector(2, -5.0, 5.0),
        "obstacle_radii": Vector(None, 1e-4, 1.0),
        "obstacle_heights": Vector(None, 1e-4, 1.0),
        "rest_radius": _length(),
        "circle_ring_radius": _length(),
        "circle_angles": Vector(3, -10.0, 10.0),
        "circle_radius": _length(),
        "hover_height": _length(),
        "lift_height": _length(),
    }
)
@dataclass(frozen=True)
class TaskScene:
    """Every dimension of the task scene, m and rad, in Baxter's base frame (the one place they live).

    Attributes
    ----------
    floor_z : the floor (the bottom of Baxter's pedestal mesh); drawn only, with the table legs.
    table_top_z : height of the table surface.
    table_center_xy, table_size_xy, table_thickness : the table slab.
    obstacle_xy : axis of the obstacle O on the table.
    obstacle_radii, obstacle_heights : the stacked cylinders, bottom to top (radii decrease).
    rest_radius : radius of the pen's rest mark on the top of O (drawn only).
    circle_ring_radius : distance of the circles' centres from O's axis.
    circle_angles : angle of A, B, C around O's axis (0 = +x, counter-clockwise), rad.
    circle_radius : radius of the circles drawn on the table.
    hover_height : pen-tip height above the table while it travels between circles.
    lift_height : pen-tip height above the top of O when leaving or reaching the rest place.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.sim.scene import TaskScene
    >>> scene = TaskScene()
    >>> sorted(scene.circle_centers), round(scene.obstacle_top_z - scene.table_top_z, 3)
    (['A', 'B', 'C'], 0.15)
    >>> np.round(scene.obstacle_signed_distance(scene.rest_position + [[0, 0, 0.03], [0, 0, -0.01]]), 6)
    array([ 0.03, -0.01])
    >>> float(scene.height_above_table(np.array([[0.5, -0.3, 0.0]]))[0])
    0.18
    """

    floor_z: float = -0.924
    table_top_z: float = -0.18
    table_center_xy: tuple[float, float] = (0.75, -0.30)
    table_size_xy: tuple[float, float] = (0.70, 1.10)
    table_thickness: float = 0.04
    obstacle_xy: tuple[float, float] = (0.70, -0.38)
    obstacle_radii: tuple[float, ...] = (0.045, 0.038, 0.031)
    obstacle_heights: tuple[float, ...] = (0.05, 0.05, 0.05)
    rest_radius: float = 0.012
    circle_ring_radius: float = 0.18
    circle_angles: tuple[float, float, float] = (np.pi / 2, np.pi, 3 * np.pi / 2)
    circle_radius: float = 0.03
    hover_height: float = 0.05
    lift_height: float = 0.05

    def __post_init__(self):
        if len(self.obstacle_radii) != len(self.obstacle_heights):
            raise ValueError(
                f"TaskScene: obstacle_radii ({len(self.obstacle_radii)} values) and obstacle_heights "
                f"({len(self.obstacle_heights)}) must be equally long"
            )
        if not self.floor_z < self.table_top_z - self.table_thickness:
            raise ValueError("floor_z must lie below the table")
        if self.circle_ring_radius - self.circle_radius <= max(self.obstacle_radii):
            raise ValueError("circle_ring_radius too small: the circles would touch the obstacle")

    @property
    def obstacle_top_z(self) -> float:
        """Height of the top face of O (the rest place), m."""
        return float(self.table_top_z + sum(self.obstacle_heights))

    @property
    def rest_position(self) -> np.ndarray:
        """(3,) the pen tip at rest: centre of O's top face, m."""
        return np.array([*self.obstacle_xy, self.obstacle_top_z])

    @property
    def circle_centers(self) -> dict[str, np.ndarray]:
        """Centres of A, B, C on the table surface, name -> (3,), m."""
        ox, oy = self.obstacle_xy
        return {
            name: np.array(
                [
                    ox + self.circle_ring_radius * np.cos(a),
                    oy + self.circle_ring_radius * np.sin(a),
                    self.table_top_z,
                ]
            )
            for name, a in zip(CIRCLES, self.circle_angles)
        }

    def cylinders(self) -> list[tuple[float, float, float]]:
        """The stacked cylinders as (radius, z_bottom, z_top), bottom first, m."""
        out, z = [], self.table_top_z
        for r, h in zip(self.obstacle_radii, self.obstacle_heights):
            out.append((float(r), float(z), float(z + h)))
            z += h
        return out

    @validate_params({"points": Array((1, 2))})
    def obstacle_signed_distance(self, points) -> np.ndarray:
        """Exact signed distance (m) from ``points`` (n, 3) to the obstacle; negative inside.

        The obstacle is the union of its cylinders, so the distance is the minimum of the exact
        signed distances to each (a solid cylinder's distance field, not a bound).
        """
        pts = as_float_array(points, "points", ndim=(1, 2))
        pts = np.atleast_2d(pts)
        if pts.shape[1] != 3:
            raise ValueError(f"points must have shape (n, 3), got {pts.shape}")
        ox, oy = self.obstacle_xy
        radial = np.hypot(pts[:, 0] - ox, pts[:, 1] - oy)
        best = np.full(len(pts), np.inf)
        for r, z0, z1 in self.cylinders():
            zc, half = (z0 + z1) / 2, (z1 - z0) / 2
            dr = radial - r
            dz = np.abs(pts[:, 2] - zc) - half
            outside = np.hypot(np.maximum(dr, 0), np.maximum(dz, 0))
            inside = np.minimum(np.maximum(dr, dz), 0)
            best = np.minimum(best, outside + inside)
        return best

    @validate_params({"points": Array((1, 2))})
    def height_above_table(self, points) -> np.ndarray:
        """Height (m) of ``points`` (n, 3) above the table surface (negative: below it)."""
        pts = np.atleast_2d(as_float_array(points, "points", ndim=(1, 2)))
        return pts[:, 2] - self.table_top_z


@validate_params({"tip_path": Array(2, columns=3), "scene": [Instance(TaskScene), None]})
def poke_errors(tip_path, scene: TaskScene | None = None) -> pd.DataFrame:
    """How well a pen-tip path pokes each circle: the closest approach to each centre, in order.

    The path is split at its closest approaches in the task order: A is searched in the whole path,
    B after A's sample, C after B's, so a path that pokes them in the wrong order scores badly.

    Parameters
    ----------
    tip_path : (samples, 3) pen-tip positions, m, Baxter base frame.
    scene : the scene (default :class:`TaskScene`).

    Returns
    -------
    DataFrame with one row per circle: ``circle``, ``distance_m`` (3-D distance of the closest
    sample to the circle's centre on the table), ``horizontal_m``, ``height_m`` (tip above the
    table at that sample) and ``sample`` (its index).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.sim.scene import TaskScene, poke_errors
    >>> scene = TaskScene()
    >>> c = scene.circle_centers
    >>> path = np.array([scene.rest_position, c["A"] + [0.003, 0.0, 0.0], c["B"], c["C"], scene.rest_position])
    >>> print(poke_errors(path, scene).round(4).to_string(index=False))
    circle  distance_m  horizontal_m  height_m  sample
         A       0.003         0.003       0.0       1
         B       0.000         0.000       0.0       2
         C       0.000         0.000       0.0       3
    """
    scene = TaskScene() if scene is None else scene
    tip = as_float_array(tip_path, "tip_path", ndim=2, min_samples=3)
    if tip.shape[1] != 3:
        raise ValueError(f"tip_path must have shape (samples, 3), got {tip.shape}")
    rows, start = [], 0
    for name in CIRCLES:
        c = scene.circle_centers[name]
        d = np.linalg.norm(tip[start:] - c, axis=1)
        k = start + int(np.argmin(d))
        rows.append(
            dict(
                circle=name,
                distance_m=float(np.linalg.norm(tip[k] - c)),
                horizontal_m=float(np.hypot(*(tip[k, :2] - c[:2]))),
                height_m=float(tip[k, 2] - scene.table_top_z),
                sample=k,
            )
        )
        start = k
    return pd.DataFrame(rows)


@dataclass(frozen=True)
class SceneBodies:
    """PyBullet body ids of a loaded scene (all in one client).

    Examples
    --------
    >>> import pybullet
    >>> from repro.sim.scene import TaskScene, load_scene
    >>> client = pybullet.connect(pybullet.DIRECT)
    >>> bodies = load_scene(client, TaskScene(), visual=False)
    >>> len(bodies.obstacle), len(bodies.circles), bodies.client == client
    (3, 0, True)
    >>> pybullet.disconnect(client)
    """

    client: int
    table: int
    obstacle: tuple[int, ...]
    circles: tuple[int, ...]
    rest_mark: int


@validate_params(
    {"client": Interval(int, 0, 2**31 - 1), "scene": [Instance(TaskScene), None], "visual": Boolean()}
)
def load_scene(client: int, scene: TaskScene | None = None, *, visual: bool = True) -> SceneBodies:
    """Create the scene's bodies in PyBullet client ``client`` (static, mass 0).

    The table top and the obstacle's cylinders have collision shapes; the circles, the rest mark,
    the table legs and the floor are drawn only (created only with ``visual=True``; ids -1 / empty
    otherwise).

    Examples
    --------
    >>> import pybullet
    >>> from repro.sim.scene import TaskScene, load_scene
    >>> client = pybullet.connect(pybullet.DIRECT)
    >>> bodies = load_scene(client, TaskScene())
    >>> len(bodies.obstacle), len(bodies.circles), bodies.table >= 0, bodies.rest_mark >= 0
    (3, 3, True, True)
    >>> pybullet.disconnect(client)
    """
    import pybullet as p  # noqa: PLC0415

    scene = TaskScene() if scene is None else scene
    kw = dict(physicsClientId=client)

    def body(collision, visual_shape, position):
        return p.createMultiBody(
            baseMass=0,
            baseCollisionShapeIndex=collision,
            baseVisualShapeIndex=visual_shape,
            basePosition=list(position),
            **kw,
        )

    half = [scene.table_size_xy[0] / 2, scene.table_size_xy[1] / 2, scene.table_thickness / 2]
    table_pos = [*scene.table_center_xy, scene.table_top_z - scene.table_thickness / 2]
    table_vis = (
        p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[0.82, 0.72, 0.55, 1], **kw)
        if visual
        else -1
    )
    table = body(p.createCollisionShape(p.GEOM_BOX, halfExtents=half, **kw), table_vis, table_pos)
    colours = ([0.35, 0.45, 0.75, 1], [0.30, 0.40, 0.70, 1], [0.25, 0.35, 0.65, 1])
    obstacle = []
    for i, (r, z0, z1) in enumerate(scene.cylinders()):
        col = p.createCollisionShape(p.GEOM_CYLINDER, radius=r, height=z1 - z0, **kw)
        vis = (
            p.createVisualShape(p.GEOM_CYLINDER, radius=r, length=z1 - z0, rgbaColor=colours[i % 3], **kw)
            if visual
            else -1
        )
        obstacle.append(body(col, vis, [*scene.obstacle_xy, (z0 + z1) / 2]))
    circles, rest_mark = [], -1
    if visual:
        leg_h = (scene.table_top_z - scene.table_thickness - scene.floor_z) / 2
        leg = p.createVisualShape(
            p.GEOM_BOX, halfExtents=[0.025, 0.025, leg_h], rgbaColor=[0.55, 0.45, 0.32, 1], **kw
        )
        for sx in (-1, 1):
            for sy in (-1, 1):
                body(
                    -1,
                    leg,
                    [
                        table_pos[0] + sx * (half[0] - 0.05),
                        table_pos[1] + sy * (half[1] - 0.05),
                        scene.floor_z + leg_h,
                    ],
                )
        floor = p.createVisualShape(
            p.GEOM_BOX, halfExtents=[2.0, 2.0, 0.005], rgbaColor=[0.78, 0.78, 0.80, 1], **kw
        )
        body(-1, floor, [0.3, 0.0, scene.floor_z - 0.005])
        for centre in scene.circle_centers.values():
            vis = p.createVisualShape(
                p.GEOM_CYLINDER,
                radius=scene.circle_radius,
                length=0.002,
                rgbaColor=[0.85, 0.15, 0.15, 1],
                **kw,
            )
            circles.append(body(-1, vis, centre + [0, 0, 0.001]))
        vis = p.createVisualShape(
            p.GEOM_CYLINDER, radius=scene.rest_radius, length=0.002, rgbaColor=[0.95, 0.85, 0.1, 1], **kw
        )
        rest_mark = body(-1, vis, scene.rest_position + [0, 0, 0.001])
    return SceneBodies(
        client=client, table=table, obstacle=tuple(obstacle), circles=tuple(circles), rest_mark=rest_mark
    )
