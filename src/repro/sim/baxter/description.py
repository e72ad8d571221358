"""Baxter's description: the URDF of ``example-robot-data``, the right arm's joints, defaults."""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, distribution
from pathlib import Path

import numpy as np

from repro._checks import as_float_array

__all__ = [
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
    """Path of ``baxter.urdf`` inside the installed ``example-robot-data`` distribution.

    Examples
    --------
    >>> from repro.sim.baxter import baxter_urdf_path
    >>> path = baxter_urdf_path()
    >>> path.name, path.parent.parent.name
    ('baxter.urdf', 'baxter_description')
    """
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


def _joints_2d(joints, name: str = "joints") -> np.ndarray:
    q = as_float_array(joints, name, ndim=(1, 2))
    q2 = np.atleast_2d(q)
    if q2.shape[1] != 7:
        raise ValueError(f"{name} must have 7 columns (right-arm joints), got shape {q.shape}")
    return q2
