"""Headless renders of Baxter (and its scene) with PyBullet's TinyRenderer; the drawn pen.  Mixed
into :class:`repro.sim.baxter.Baxter`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro._checks import as_float_array, as_int, as_positive_float
from repro.sim.baxter._geometry import _quat_from_matrix

__all__ = ["Render"]


@dataclass(frozen=True)
class Render:
    """A rendered image (:meth:`Baxter.render`).

    Attributes
    ----------
    image : ndarray of uint8, shape (height, width, 3)
        RGB pixels.
    camera : dict of str to float
        The camera's parameters.
    view : ndarray, shape (4, 4)
        OpenGL view matrix (column vectors).
    projection : ndarray, shape (4, 4)
        OpenGL projection matrix (column vectors).

    Examples
    --------
    >>> from repro.sim.baxter import Baxter
    >>> from repro.sim.scene import TaskScene
    >>> with Baxter(scene=TaskScene()) as robot:  # visual=True draws the meshes (~2 s to load)
    ...     img = robot.render(width=64, height=48)
    ...     tip_px = img.pixels(robot.tip_position())
    ...
    >>> img.image.shape, img.image.dtype, img.camera["yaw_deg"]
    ((48, 64, 3), dtype('uint8'), 50.0)
    >>> bool(0 <= tip_px[0, 0] < 64 and 0 <= tip_px[0, 1] < 48)
    True
    """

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


class _Rendering:
    """Renders of :class:`~repro.sim.baxter.Baxter` (a mixin: needs its client and, for the meshes, ``visual=True``)."""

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
