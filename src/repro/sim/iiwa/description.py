"""The KUKA LBR iiwa 7 R800's description (paper 2, Sec. II-B) and its URDF, written at run time.

**Which description.** ``pybullet_data``'s ``kuka_iiwa/model.urdf`` has the kinematics of the iiwa 14
R820 (0.36/0.42/0.40 m).  We describe the iiwa 7 R800 ourselves from KUKA's published dimensions
and write the URDF at run time (:func:`iiwa7_urdf`, into a temporary folder): base to axis 2
0.340 m, axis 2 to axis 4 0.400 m, axis 4 to axis 6 0.400 m, axis 6 to the flange 0.126 m; the
joint axes of the real robot at the zero pose (z, y, z, -y, z, y, z), its position limits (+-170,
120, 170, 120, 170, 120, 175 deg), velocity limits and torque limits (176, 176, 110, 110, 110, 40,
40 N m).  Links are solid cylinders with plausible masses (19.6 kg for links 1-7 plus a 5 kg base;
KUKA gives 23.9 kg in all) and the inertia of a solid cylinder, plus a reflected rotor inertia
(armature, 0.1 / 0.05 / 0.02 kg m^2 for the base / middle / wrist joints) that URDF cannot express
otherwise: without it joint 7 (link and tool about 1e-3 kg m^2) diverges under the 200 Hz
zero-order-hold rotational damping.  The dynamics are therefore approximate; the kinematics are
exact (tested via forward kinematics in tests/test_sim_iiwa.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from repro._constraints import (
    PATH,
    Instance,
    Interval,
    Vector,
    validate_params,
    validated_fields,
)

__all__ = ["IIWA7", "Iiwa7Description", "iiwa7_urdf", "write_iiwa7_urdf"]


def _positive(n: int, high: float) -> Vector:
    return Vector(n, 1e-6, high)


@validated_fields(
    {
        "segments": _positive(8, 2.0),
        "axes": Vector((7, 3), -1.0, 1.0),
        "position_limits_deg": _positive(7, 360.0),
        "velocity_limits_deg_s": _positive(7, 3600.0),
        "torque_limits": _positive(7, 1e4),
        "link_masses": _positive(7, 1e3),
        "armature": Vector(7, 0.0, 100.0),
        "link_radius": Interval(float, 0.0, 0.5, closed="right"),
        "base_mass": Interval(float, 0.0, 1e3, closed="right"),
        "tool_mass": Interval(float, 0.0, 1e2, closed="right"),
        "tool_length": Interval(float, 0.0, 1.0, closed="right"),
        "tool_tip_radius": Interval(float, 0.0, 0.2, closed="right"),
    }
)
@dataclass(frozen=True)
class Iiwa7Description:
    """Kinematic and inertial description of the iiwa 7 R800 (SI units; angles in rad).

    ``segments`` are the z offsets between consecutive joint origins at the zero pose, from the base
    to axis 1, ..., axis 6 to axis 7, axis 7 to the flange; their partial sums give KUKA's
    0.340 / 0.400 / 0.400 / 0.126 m.  Every field is checked on construction (lengths and masses
    positive and finite, axes unit vectors), so a bad description never reaches the URDF or pybullet.

    Examples
    --------
    >>> from repro.sim.iiwa import IIWA7
    >>> [round(x, 3) for x in (IIWA7.shoulder_height, IIWA7.upper_arm, IIWA7.forearm, IIWA7.wrist_to_flange)]
    [0.34, 0.4, 0.4, 0.126]
    >>> IIWA7.position_limits.shape
    (7,)
    """

    segments: tuple = (0.1575, 0.1825, 0.2045, 0.1955, 0.1845, 0.2155, 0.081, 0.045)
    axes: tuple = ((0, 0, 1), (0, 1, 0), (0, 0, 1), (0, -1, 0), (0, 0, 1), (0, 1, 0), (0, 0, 1))
    position_limits_deg: tuple = (170.0, 120.0, 170.0, 120.0, 170.0, 120.0, 175.0)
    velocity_limits_deg_s: tuple = (98.0, 98.0, 100.0, 130.0, 140.0, 180.0, 180.0)
    torque_limits: tuple = (176.0, 176.0, 110.0, 110.0, 110.0, 40.0, 40.0)
    link_masses: tuple = (3.45, 3.48, 4.06, 3.48, 2.16, 2.35, 0.63)
    #: reflected rotor inertia of each joint's motor and gear (kg m^2), added to the link's inertia
    #: as a thin disk about its joint axis (URDF has no armature).  Without it joint 7 (link + tool ~1e-3 kg m^2)
    #: diverges under a 200 Hz zero-order-hold rotational damping of 1.5 N m s/rad.
    armature: tuple = (0.1, 0.1, 0.05, 0.05, 0.02, 0.02, 0.02)
    link_radius: float = 0.065
    base_mass: float = 5.0
    tool_mass: float = 0.3
    tool_length: float = 0.10  # flange to TCP
    tool_tip_radius: float = 0.02

    def __post_init__(self):
        norms = np.linalg.norm(np.asarray(self.axes, dtype=float), axis=1)
        if not np.allclose(norms, 1.0, atol=1e-9):
            raise ValueError(
                f"Iiwa7Description: axes must be unit vectors, got norms {np.round(norms, 6).tolist()}"
            )

    @property
    def shoulder_height(self) -> float:
        """Base to axis 2, m (KUKA: 0.340)."""
        return sum(self.segments[:2])

    @property
    def upper_arm(self) -> float:
        """Axis 2 to axis 4, m (KUKA: 0.400)."""
        return sum(self.segments[2:4])

    @property
    def forearm(self) -> float:
        """Axis 4 to axis 6, m (KUKA: 0.400)."""
        return sum(self.segments[4:6])

    @property
    def wrist_to_flange(self) -> float:
        """Axis 6 to the flange, m (KUKA: 0.126)."""
        return sum(self.segments[6:8])

    @property
    def position_limits(self) -> np.ndarray:
        """(7,) joint position limits (symmetric), rad."""
        return np.deg2rad(self.position_limits_deg)

    @property
    def velocity_limits(self) -> np.ndarray:
        """(7,) joint velocity limits, rad/s."""
        return np.deg2rad(self.velocity_limits_deg_s)


IIWA7 = Iiwa7Description()


def _cylinder_inertia(mass: float, radius: float, length: float) -> tuple[float, float, float]:
    ixx = mass * (3.0 * radius**2 + length**2) / 12.0
    return ixx, ixx, 0.5 * mass * radius**2


def _link_xml(
    name: str,
    mass: float,
    radius: float,
    length: float,
    rgba: str,
    tip_radius: float | None = None,
    armature=(0.0, 0.0, 0.0),
) -> str:
    ixx, iyy, izz = _cylinder_inertia(mass, radius, length)
    # The rotor is a thin disk: inertia ``a`` about the joint axis and a/2 about the two others
    # (keeps the tensor physical: the triangle inequality holds).
    arm = max(abs(v) for v in armature)
    ixx, iyy, izz = (i + (abs(v) if abs(v) > 0 else 0.5 * arm) for i, v in zip((ixx, iyy, izz), armature))
    half = 0.5 * length
    geom = (
        f'<origin xyz="0 0 {half:.6f}"/><geometry><cylinder radius="{radius:.6f}" '
        f'length="{length:.6f}"/></geometry>'
    )
    tip = ""
    if tip_radius is not None:  # the tool: a sphere at the end of the shaft is what touches the surface
        centre = length
        tip = (
            f'<collision><origin xyz="0 0 {centre - tip_radius:.6f}"/><geometry><sphere radius='
            f'"{tip_radius:.6f}"/></geometry></collision>'
            f'<visual><origin xyz="0 0 {centre - tip_radius:.6f}"/><geometry><sphere radius='
            f'"{tip_radius:.6f}"/></geometry><material name="{name}_tip"><color rgba="0.9 0.5 0.1 1"/>'
            f"</material></visual>"
        )
        geom = (
            f'<origin xyz="0 0 {0.5 * (length - tip_radius):.6f}"/><geometry><cylinder radius='
            f'"{radius:.6f}" length="{length - tip_radius:.6f}"/></geometry>'
        )
    collision = "" if tip_radius is not None else f"<collision>{geom}</collision>"
    return (
        f'<link name="{name}"><inertial><origin xyz="0 0 {half:.6f}"/><mass value="{mass:.6f}"/>'
        f'<inertia ixx="{ixx:.8f}" ixy="0" ixz="0" iyy="{iyy:.8f}" iyz="0" izz="{izz:.8f}"/>'
        f'</inertial><visual>{geom}<material name="{name}_m"><color rgba="{rgba}"/></material>'
        f"</visual>{collision}{tip}</link>"
    )


@validate_params({"description": Instance(Iiwa7Description)})
def iiwa7_urdf(description: Iiwa7Description = IIWA7) -> str:
    """URDF text of the iiwa 7 R800 with its tool (links ``iiwa_link_0`` .. ``iiwa_link_7``, ``tool``).

    Joint i's origin sits ``segments[i]`` above joint i-1's (the base for i = 0); the tool link's
    frame is the flange, and its TCP is ``tool_length`` further along the flange z axis.

    Examples
    --------
    >>> from repro.sim.iiwa import iiwa7_urdf
    >>> text = iiwa7_urdf()
    >>> text.count("<joint "), "iiwa_link_7" in text and "tool" in text
    (8, True)
    """
    d = description
    seg = d.segments
    orange, grey = "1.0 0.45 0.0 1", "0.6 0.6 0.6 1"
    parts = [
        '<?xml version="1.0"?>',
        '<robot name="iiwa7_r800">',
        _link_xml("iiwa_link_0", d.base_mass, d.link_radius + 0.01, seg[0], grey),
    ]
    for i in range(7):
        length = seg[i + 1]
        parts.append(
            _link_xml(
                f"iiwa_link_{i + 1}",
                d.link_masses[i],
                d.link_radius * (0.75 if i >= 5 else 1.0),
                length,
                orange if i % 2 == 0 else grey,
                armature=tuple(d.armature[i] * abs(v) for v in d.axes[i]),
            )
        )
        lim = math.radians(d.position_limits_deg[i])
        vel = math.radians(d.velocity_limits_deg_s[i])
        ax = " ".join(str(v) for v in d.axes[i])
        parts.append(
            f'<joint name="iiwa_joint_{i + 1}" type="revolute"><parent link="iiwa_link_{i}"/>'
            f'<child link="iiwa_link_{i + 1}"/><origin xyz="0 0 {seg[i]:.6f}"/>'
            f'<axis xyz="{ax}"/><limit lower="{-lim:.6f}" upper="{lim:.6f}" '
            f'effort="{d.torque_limits[i]:.1f}" velocity="{vel:.6f}"/>'
            f'<dynamics damping="0" friction="0"/></joint>'
        )
    parts.append(
        _link_xml("tool", d.tool_mass, 0.025, d.tool_length, "0.2 0.2 0.2 1", tip_radius=d.tool_tip_radius)
    )
    parts.append(
        f'<joint name="tool_joint" type="fixed"><parent link="iiwa_link_7"/><child link="tool"/>'
        f'<origin xyz="0 0 {seg[7]:.6f}"/></joint>'
    )
    parts.append("</robot>")
    return "\n".join(parts)


@validate_params({"directory": PATH, "description": Instance(Iiwa7Description)})
def write_iiwa7_urdf(directory, description: Iiwa7Description = IIWA7) -> Path:
    """Write :func:`iiwa7_urdf` to ``<directory>/iiwa7_r800.urdf`` and return the path.

    Examples
    --------
    >>> import tempfile
    >>> from repro.sim.iiwa import write_iiwa7_urdf
    >>> d = tempfile.TemporaryDirectory()
    >>> write_iiwa7_urdf(d.name).name
    'iiwa7_r800.urdf'
    >>> d.cleanup()
    """
    path = Path(directory) / "iiwa7_r800.urdf"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(iiwa7_urdf(description))
    return path
