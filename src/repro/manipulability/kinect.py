"""Kinect camera frame -> robot frame (paper 2, App. B, Eq. 1) and the torso's heading."""

from __future__ import annotations

import numpy as np

from repro._constraints import validate_params
from repro.manipulability._params import P as _P
from repro.manipulability.arm import _frames3

__all__ = ["kinect_to_robot_transform", "kinect_to_robot", "torso_yaw"]

_C = np.sqrt(2.0) / 2.0
_R_KINECT = np.array([[_C, 0.0, -_C], [-_C, 0.0, -_C], [0.0, 1.0, 0.0]])


@validate_params(
    {
        "shoulder_kinect": _P["positions"],
    }
)
def kinect_to_robot_transform(shoulder_kinect) -> np.ndarray:
    """Homogeneous transform from the Kinect camera frame to the robot frame (App. B, Eq. 1).

    ``T = [[c, 0, -c, (dis - s) c], [-c, 0, -c, (dis + s) c], [0, 1, 0, -h], [0, 0, 0, 1]]``,
    c = sqrt(2)/2, with the shoulder at Kinect (s, h, dis): ``s`` its x, ``h`` its height (the
    camera's y axis) and ``dis`` its depth (the camera's z).  The paper's text names dis, s and h
    the y-, x- and z-coordinates; with its matrix only this reading maps the shoulder to the
    origin (tested).  The rotation is a proper one (det +1): the person stands at 45 deg to the
    camera and the camera's y (up) becomes the robot's z.

    Parameters
    ----------
    shoulder_kinect : (3,) or (frames, 3) right-shoulder position in the Kinect frame, m.

    Returns
    -------
    (4, 4) or (frames, 4, 4).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import kinect_to_robot_transform
    >>> T = kinect_to_robot_transform((0.15, 0.45, 1.7))
    >>> T.shape
    (4, 4)
    >>> np.round(T @ [0.15, 0.45, 1.7, 1.0], 12) + 0.0  # the shoulder is the robot-frame origin
    array([0., 0., 0., 1.])
    """
    sh, single = _frames3(shoulder_kinect, "shoulder_kinect")
    s, h, dis = sh[:, 0], sh[:, 1], sh[:, 2]
    t = np.zeros((len(sh), 4, 4))
    t[:, :3, :3] = _R_KINECT
    t[:, 0, 3] = (dis - s) * _C
    t[:, 1, 3] = (dis + s) * _C
    t[:, 2, 3] = -h
    t[:, 3, 3] = 1.0
    return t[0] if single else t


@validate_params(
    {
        "points": _P["positions"],
        "shoulder_kinect": _P["positions"],
    }
)
def kinect_to_robot(points, shoulder_kinect) -> np.ndarray:
    """Points from the Kinect frame to the robot frame centred on the shoulder (App. B, Eq. 1).

    Parameters
    ----------
    points : (3,) or (frames, 3) positions in the Kinect frame, m (NaN allowed: dropouts stay NaN).
    shoulder_kinect : (3,) or (frames, 3) the right shoulder in the Kinect frame, m (finite: it
        defines the frame, a NaN would turn every point of its frames into NaN).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import kinect_to_robot
    >>> shoulder = np.array([0.15, 0.45, 1.7])
    >>> below = shoulder - [0.0, 0.3, 0.0]  # 30 cm below the shoulder in the camera's frame
    >>> np.round(kinect_to_robot(np.vstack([shoulder, below]), shoulder), 6) + 0.0
    array([[ 0. ,  0. ,  0. ],
           [ 0. ,  0. , -0.3]])
    """
    p, single = _frames3(points, "points", finite=False)
    sh, _ = _frames3(shoulder_kinect, "shoulder_kinect")
    if sh.shape[0] not in (1, p.shape[0]):
        raise ValueError(f"shoulder_kinect has {sh.shape[0]} frames, points {p.shape[0]}")
    offset = np.stack([(sh[:, 2] - sh[:, 0]) * _C, (sh[:, 2] + sh[:, 0]) * _C, -sh[:, 1]], axis=1)
    out = p @ _R_KINECT.T + offset
    return out[0] if single else out


@validate_params(
    {
        "right_shoulder": _P["positions"],
        "left_shoulder": _P["positions"],
    }
)
def torso_yaw(right_shoulder, left_shoulder) -> np.ndarray:
    """Heading of the torso about the vertical (robot z), rad, from the two shoulders.

    The body's left axis is the horizontal part of ``left - right``; yaw 0 means the person faces
    the robot's +x.

    Parameters
    ----------
    right_shoulder, left_shoulder : (3,) or (frames, 3) positions in the robot frame, m.

    Returns
    -------
    float or (frames,) yaw, rad.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import torso_yaw
    >>> right = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    >>> left = np.array([[0.0, 0.36, 0.0], [-0.36, 0.0, 0.0]])  # facing +x, then turned left by 90 deg
    >>> np.degrees(torso_yaw(right, left)).round(1) + 0.0
    array([ 0., 90.])
    """
    r, single = _frames3(right_shoulder, "right_shoulder")
    l, _ = _frames3(left_shoulder, "left_shoulder")
    left = l - r
    if np.any(np.hypot(left[:, 0], left[:, 1]) < 1e-6):
        raise ValueError("left and right shoulders coincide horizontally: the torso heading is undefined")
    yaw = np.arctan2(-left[:, 0], left[:, 1])
    return float(yaw[0]) if single else yaw


def _rotz_t(yaw: np.ndarray) -> np.ndarray:
    """(frames, 3, 3) Rz(-yaw): world -> body."""
    c, s_ = np.cos(yaw), np.sin(yaw)
    r = np.zeros((len(yaw), 3, 3))
    r[:, 0, 0], r[:, 0, 1], r[:, 1, 0], r[:, 1, 1], r[:, 2, 2] = c, s_, -s_, c, 1.0
    return r
