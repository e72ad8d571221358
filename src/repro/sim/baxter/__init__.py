"""Baxter's right arm with a pen, in PyBullet DIRECT mode (headless): paper 1, Sec. 5.1-5.2.

The robot is the ``baxter_description`` URDF of the ``example-robot-data`` package (BSD), loaded in
place from where pip installs it (``site-packages/cmeel.prefix/share/example-robot-data/robots``), so
its ``package://example-robot-data/...`` meshes resolve.  Loading takes ~2 s with visual meshes and
<0.1 s with ``visual=False`` (``URDF_IGNORE_VISUAL_SHAPES``, what the tests use).

The seven right-arm joints are ``right_s0, right_s1, right_e0, right_e1, right_w0, right_w1,
right_w2`` -- the paper's S0, S1, E0, E1, W1, W2, W3 (the paper numbers the wrist joints from 1).
A pen is fixed to the gripper's end point (link ``right_gripper``); its tip is ``pen_offset`` (m) in
that link's frame (default 5 cm along the gripper axis, beyond the fingers).

* forward kinematics of the tip: :meth:`Baxter.tip_position` (PyBullet's link state) and
  :meth:`Baxter.tip_path` (vectorised over the samples in numpy, on the kinematic chain read from
  PyBullet at construction; equal to PyBullet's double-precision link state to ~1e-15 m);
* inverse kinematics (:meth:`Baxter.inverse_kinematics`, :meth:`Baxter.inverse_kinematics_path`):
  PyBullet's null-space IK (joint limits, rest pose) as the first guess, then damped least-squares
  Newton steps on the exact tip Jacobian (5 task rows: tip position and pen-axis direction, the
  rotation about the pen left free), with a null-space pull towards the rest pose and clamping to
  the joint limits, until the tip error is below ``tolerance_m`` (default 0.1 mm; the task needs
  for < 1 mm);
* kinematic replay (:meth:`Baxter.replay`): the exact kinematics of the joint path (position
  control at PyBullet's default force cap lags the reference);
* collision query against the task scene's obstacle (:meth:`Baxter.obstacle_clearance`);
* headless renders with TinyRenderer (:meth:`Baxter.render`, needs ``visual=True``);
* :meth:`Baxter.jacobian`, :meth:`Baxter.mass_matrix`, :meth:`Baxter.inverse_dynamics`: the one
  place that calls ``calculateJacobian``/``calculateMassMatrix``/``calculateInverseDynamics``, with
  plain Python lists (PyBullet 3.2.7 segfaults when handed numpy arrays there).

Each :class:`Baxter` owns its own PyBullet client (``physicsClientId`` is passed to every call);
close it with :meth:`Baxter.close` or use it as a context manager.

Modules: :mod:`~repro.sim.baxter.description` (URDF, joint names, defaults),
:mod:`~repro.sim.baxter.robot` (:class:`Baxter`: state, forward kinematics, Jacobians, dynamics),
:mod:`~repro.sim.baxter.ik`, :mod:`~repro.sim.baxter.collision` and :mod:`~repro.sim.baxter.render`
(what :class:`Baxter` mixes in, with their result types); every name is re-exported here.
"""

from __future__ import annotations

from repro.sim.baxter.collision import Clearance
from repro.sim.baxter.description import (
    DEFAULT_PEN_OFFSET,
    DEFAULT_REST_POSE,
    PAPER_JOINT_NAMES,
    PEN_DOWN,
    RIGHT_ARM_JOINTS,
    baxter_urdf_path,
)
from repro.sim.baxter.ik import IKPath, IKSolution
from repro.sim.baxter.render import Render
from repro.sim.baxter.robot import Baxter

__all__ = [
    "Baxter",
    "IKSolution",
    "IKPath",
    "Clearance",
    "Render",
    "baxter_urdf_path",
    "RIGHT_ARM_JOINTS",
    "PAPER_JOINT_NAMES",
    "DEFAULT_PEN_OFFSET",
    "DEFAULT_REST_POSE",
    "PEN_DOWN",
]
