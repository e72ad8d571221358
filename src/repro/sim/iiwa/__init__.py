"""A KUKA LBR iiwa 7 R800 in PyBullet (DIRECT, headless), pressing on a horizontal surface.

Paper 2 (``arbitration``), Sec. II-B: the robot is a KUKA iiwa 7 R800 under torque control.

The robot's description and URDF are in :mod:`~repro.sim.iiwa.description`, its PyBullet world
(tool, table, torque control, the dynamics calls) in :mod:`~repro.sim.iiwa.scene`; every name is
re-exported here.
"""

from __future__ import annotations

from repro.sim.iiwa.description import IIWA7, Iiwa7Description, iiwa7_urdf, write_iiwa7_urdf
from repro.sim.iiwa.scene import IK_STEP_TOLERANCE_RAD as IK_STEP_TOLERANCE_RAD
from repro.sim.iiwa.scene import TCP_DOWN_QUATERNION, IiwaScene

__all__ = [
    "IIWA7",
    "Iiwa7Description",
    "iiwa7_urdf",
    "write_iiwa7_urdf",
    "IiwaScene",
    "TCP_DOWN_QUATERNION",
]
