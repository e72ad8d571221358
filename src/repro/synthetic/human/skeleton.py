"""Poses and a Kinect-like skeleton stream of paper 2's synthetic person, with their truth.

Paper 2, Sec. III-B/D and App. B: the poses of the manipulability and multi-metric experiments
(:data:`POSES`) and 30 Hz Kinect-frame positions of the body's joints for a schedule of them
(:func:`skeleton_stream`), with smooth transitions, Gaussian position noise and dropout bursts.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal

from repro._checks import (
    as_float_array,
    as_positive_float,
    as_unit_interval,
    check_max_abs,
    check_sampling_rate,
)
from repro.manipulability import (
    FOREARM_M,
    LMP_Q,
    MAX_POSITION_M,
    MMP_Q,
    UPPER_ARM_M,
    arm_positions,
    kinect_to_robot_transform,
)
from repro.synthetic.human._common import _rng

__all__ = ["Pose", "POSES", "pose", "SkeletonStream", "skeleton_stream", "KINECT_SHOULDER", "BONES"]


_D = np.pi / 180.0


@dataclass(frozen=True)
class Pose:
    """One arm pose: torso-frame joint angles ``q`` (rad, see :mod:`repro.manipulability`) and
    the torso's heading ``yaw`` in the robot frame (rad, 0 = facing the robot's +x).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.human import POSES
    >>> p = POSES["MMP"]
    >>> p.name, np.degrees(p.q).round(), p.yaw
    ('MMP', array([90.,  0., 90., 90.]), 0.0)
    """

    name: str
    q: tuple
    yaw: float
    description: str


POSES = {
    "HMP": Pose(
        "HMP",
        (0.0, 0.0, 0.0, 0.0),
        0.0,
        "Sec. III-B high: orthostatic, right arm pointing down, no shoulder rotation",
    ),
    "MMP": Pose(
        "MMP",
        tuple(MMP_Q),
        0.0,
        "Sec. III-B medium: 90 deg shoulder flexion, 90 deg internal rotation, 90 deg elbow",
    ),
    "LMP": Pose(
        "LMP",
        tuple(LMP_Q),
        0.0,
        "Sec. III-B low: 90 deg shoulder flexion, 90 deg internal rotation, elbow extended",
    ),
    "D_LMP": Pose(
        "D_LMP",
        (90 * _D, 0.0, 90 * _D, 20 * _D),
        0.0,
        "Sec. III-D low (our reading): arm reaching forward, elbow slightly flexed",
    ),
    "D_MMP": Pose(
        "D_MMP",
        tuple(MMP_Q),
        0.0,
        "Sec. III-D medium: squat facing the end-effector, 90 deg elbow, 90 deg internal rotation",
    ),
    "D_MMP_SIDEWAYS": Pose(
        "D_MMP_SIDEWAYS",
        tuple(MMP_Q),
        90 * _D,
        "Sec. III-D sideways medium: the same arm, the person facing left (90 deg)",
    ),
    "D_HMP": Pose(
        "D_HMP",
        (10 * _D, 0.0, 0.0, 5 * _D),
        0.0,
        "Sec. III-D high: leaning forward, pushing down with the straight arm",
    ),
}


def pose(name: str) -> Pose:
    """The named pose of :data:`POSES`; ValueError lists the known ones.

    Examples
    --------
    >>> from repro.synthetic.human import pose
    >>> pose("d-mmp sideways").name
    'D_MMP_SIDEWAYS'
    """
    key = name.strip().upper().replace(" ", "_").replace("-", "_") if isinstance(name, str) else name
    if key not in POSES:
        raise ValueError(f"unknown pose {name!r}; known poses: {', '.join(POSES)}")
    return POSES[key]


#: The right shoulder in the Kinect frame, m: (x, height above the camera, depth) -- 1.7 m away.
KINECT_SHOULDER = (0.15, 0.45, 1.7)

#: Body joints in the torso frame (x forward, y left, z up), origin at the right shoulder, m.
_BODY = {
    "shoulder_left": (0.0, 0.36, 0.0),
    "spine_shoulder": (0.0, 0.18, 0.02),
    "neck": (0.0, 0.18, 0.10),
    "head": (0.0, 0.18, 0.25),
    "spine_mid": (0.0, 0.18, -0.25),
    "spine_base": (0.0, 0.18, -0.50),
    "hip_right": (0.0, 0.09, -0.52),
    "hip_left": (0.0, 0.27, -0.52),
    "knee_right": (0.0, 0.09, -0.95),
    "knee_left": (0.0, 0.27, -0.95),
    "ankle_right": (0.0, 0.09, -1.38),
    "ankle_left": (0.0, 0.27, -1.38),
    "elbow_left": (0.0, 0.38, -0.30),
    "wrist_left": (0.02, 0.38, -0.55),
}

#: Segments drawn as the skeleton (pairs of joint names).
BONES = (
    ("head", "neck"),
    ("neck", "spine_shoulder"),
    ("spine_shoulder", "shoulder_right"),
    ("spine_shoulder", "shoulder_left"),
    ("spine_shoulder", "spine_mid"),
    ("spine_mid", "spine_base"),
    ("spine_base", "hip_right"),
    ("spine_base", "hip_left"),
    ("hip_right", "knee_right"),
    ("knee_right", "ankle_right"),
    ("hip_left", "knee_left"),
    ("knee_left", "ankle_left"),
    ("shoulder_right", "elbow_right"),
    ("elbow_right", "wrist_right"),
    ("shoulder_left", "elbow_left"),
    ("elbow_left", "wrist_left"),
)


@dataclass(frozen=True)
class SkeletonStream:
    """A synthetic Kinect recording and its truth.

    Attributes
    ----------
    fs : float
        Frame rate, Hz.
    t : ndarray, shape (frames,)
        Time, s.
    joints : dict of str to ndarray, each shape (frames, 3)
        Kinect-frame positions of each joint, m (NaN rows = dropouts).
    q_true : ndarray, shape (frames, 4)
        True torso-frame joint angles, rad.
    yaw_true : ndarray, shape (frames,)
        True torso heading in the robot frame, rad.
    pose : ndarray of str, shape (frames,)
        Name of the scheduled pose at each frame (``"->"`` marks a transition).
    dropout : ndarray of bool, shape (frames,)
        Frames lost by the "sensor".
    shoulder_kinect : ndarray, shape (3,)
        The right shoulder's nominal Kinect-frame position (Eq. 1's s, h, dis), m.
    upper_arm_m : float
        The person's upper-arm length, m.
    forearm_m : float
        The person's forearm length, m.

    Examples
    --------
    >>> from repro.synthetic.human import skeleton_stream
    >>> sk = skeleton_stream([("HMP", 2.0), ("MMP", 2.0)], seed=0)
    >>> sk.n_frames, sk.fs, sorted(sk.frame(0))[:3]
    (120, 30.0, ['ankle_left', 'ankle_right', 'elbow_left'])
    >>> print(sk.pose_snapshot(["HMP", "MMP"]).query("joint == 'wrist_right'").round(2).to_string(index=False))
    pose  frame  t_s       joint  x_m   y_m  z_m
     HMP     59 1.97 wrist_right 0.15 -0.10 1.71
     MMP    119 3.97 wrist_right 0.19  0.44 1.32
    """

    fs: float
    t: np.ndarray
    joints: dict
    q_true: np.ndarray
    yaw_true: np.ndarray
    pose: np.ndarray
    dropout: np.ndarray
    shoulder_kinect: np.ndarray
    upper_arm_m: float
    forearm_m: float

    def frame(self, k: int) -> dict:
        """The joints of frame ``k`` as a mapping name -> (3,)."""
        return {name: pos[k] for name, pos in self.joints.items()}

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        return int(self.t.size)

    def pose_snapshot(self, poses):
        """One frame per pose, the last of its hold (transition done), every joint.

        Parameters
        ----------
        poses : names of scheduled poses.

        Returns
        -------
        pandas DataFrame with ``pose``, ``frame``, ``t_s``, ``joint`` and the Kinect-frame
        position ``x_m``, ``y_m``, ``z_m`` (m), one row per pose and joint.
        """
        import pandas as pd  # noqa: PLC0415

        rows = []
        for name in poses:
            hits = np.flatnonzero(self.pose == name)
            if not hits.size:
                raise ValueError(f"pose {name!r} is not in this stream's schedule")
            k = int(hits[-1])
            for joint, pos in self.frame(k).items():
                rows.append((name, k, self.t[k], joint, pos[0], pos[1], pos[2]))
        return pd.DataFrame(rows, columns=["pose", "frame", "t_s", "joint", "x_m", "y_m", "z_m"])


def _schedule(schedule):
    if isinstance(schedule, str):
        raise TypeError("schedule must be a sequence of (pose name, duration_s) pairs")
    items = []
    for i, item in enumerate(schedule):
        try:
            name, dur = item
        except (TypeError, ValueError):
            raise TypeError(f"schedule[{i}] must be a (pose name, duration_s) pair, got {item!r}") from None
        items.append((pose(name), as_positive_float(dur, f"schedule[{i}] duration")))
    if not items:
        raise ValueError("schedule must hold at least one (pose, duration) pair")
    return items


def _pose_trajectory(items, fs: float, transition_s: float):
    """(t, q, yaw, labels) of a pose schedule: held poses joined by cosine transitions."""
    total = sum(d for _, d in items)
    n = max(int(round(total * fs)), 1)
    t = np.arange(n) / fs
    bounds = np.cumsum([0.0] + [d for _, d in items])
    seg = np.clip(np.searchsorted(bounds, t, side="right") - 1, 0, len(items) - 1)
    target_q = np.array([p.q for p, _ in items])
    target_yaw = np.array([p.yaw for p, _ in items])
    q = target_q[seg].copy()
    yaw = target_yaw[seg].copy()
    labels = np.array([items[i][0].name for i in seg], dtype=object)
    if transition_s > 0:
        for i in range(1, len(items)):
            inside = (t >= bounds[i]) & (t < bounds[i] + min(transition_s, items[i][1]))
            w = 0.5 - 0.5 * np.cos(np.pi * (t[inside] - bounds[i]) / transition_s)
            q[inside] = target_q[i - 1] + (target_q[i] - target_q[i - 1]) * w[:, None]
            yaw[inside] = target_yaw[i - 1] + (target_yaw[i] - target_yaw[i - 1]) * w
            labels[inside] = f"{items[i - 1][0].name}->{items[i][0].name}"
    return t, q, yaw, labels


def _tremor(rng, n: int, fs: float, tremor_rad: float) -> np.ndarray:
    """(n, 4) slow wander of the joint angles: 0.5 Hz low-passed noise of SD ``tremor_rad``."""
    sos = signal.butter(2, min(0.5, 0.4 * fs), fs=fs, output="sos")
    wander = signal.sosfiltfilt(sos, rng.standard_normal((n, 4)), axis=0)
    wander *= tremor_rad / max(wander.std(), 1e-12)
    return wander


def _kinect_joints(q, yaw, lu, lf, sk, rng, noise_m: float) -> dict:
    """Kinect-frame positions of every body joint, with Gaussian noise of SD ``noise_m``."""
    n = q.shape[0]
    elbow_b, wrist_b = arm_positions(q, lu, lf)
    body = {"shoulder_right": np.zeros((n, 3)), "elbow_right": elbow_b, "wrist_right": wrist_b}
    for name, p in _BODY.items():
        body[name] = np.broadcast_to(np.asarray(p, dtype=float), (n, 3))
    # torso -> robot frame (heading), robot -> Kinect (inverse of Eq. 1 with the nominal shoulder)
    c, s_ = np.cos(yaw), np.sin(yaw)
    rz = np.zeros((n, 3, 3))
    rz[:, 0, 0], rz[:, 0, 1], rz[:, 1, 0], rz[:, 1, 1], rz[:, 2, 2] = c, -s_, s_, c, 1.0
    T = kinect_to_robot_transform(sk)
    Rinv, tr = T[:3, :3].T, T[:3, 3]
    names = sorted(body)
    noise = rng.normal(0.0, noise_m, (len(names), n, 3)) if noise_m > 0 else np.zeros((len(names), n, 3))
    joints = {}
    for j, name in enumerate(names):
        robot = np.einsum("nij,nj->ni", rz, body[name])
        joints[name] = (robot - tr) @ Rinv.T + noise[j]
    return joints


def _dropouts(rng, n: int, rate: float, mean_frames: float) -> np.ndarray:
    """(n,) bool: bursts that start with probability ``rate`` per frame, geometric lengths."""
    dropout = np.zeros(n, dtype=bool)
    if rate > 0:
        starts = np.flatnonzero(rng.random(n) < rate)
        lengths = rng.geometric(1.0 / max(mean_frames, 1.0), starts.size)
        for s0, ln in zip(starts, lengths):
            dropout[s0 : s0 + ln] = True
    return dropout


def skeleton_stream(
    schedule,
    fs=30.0,
    *,
    seed=0,
    noise_m=0.003,
    dropout_rate=0.01,
    dropout_mean_frames=3.0,
    transition_s=1.5,
    upper_arm_m=UPPER_ARM_M,
    forearm_m=FOREARM_M,
    shoulder_kinect=KINECT_SHOULDER,
    tremor_rad=0.005,
) -> SkeletonStream:
    """A Kinect-like skeleton stream for a schedule of poses (paper 2, Sec. III-B/D, App. B).

    Parameters
    ----------
    schedule : sequence of (str, float)
        ``(pose name, duration_s)`` pairs; poses from :data:`POSES`.  Each change of pose is a smooth
        (cosine) interpolation of the joint angles and heading over ``transition_s`` at the start of
        the new pose.
    fs : float, default 30.0
        Frame rate, Hz (Kinect V2: 30 Hz).
    seed : int, default 0
        Random seed (noise, tremor, dropouts).
    noise_m : float, default 0.003
        Standard deviation of the Gaussian noise on every coordinate, m.
    dropout_rate : float, default 0.01
        Probability that a dropout burst starts at a frame.
    dropout_mean_frames : float, default 3.0
        Mean burst length, frames (geometric); every joint is NaN during a burst.
    transition_s : float, default 1.5
        Duration of the pose transitions, s.
    upper_arm_m : float, default 0.3
        Upper-arm length, m.
    forearm_m : float, default 0.25
        Forearm length, m.
    shoulder_kinect : array_like, shape (3,), default (0.15, 0.45, 1.7)
        Nominal right-shoulder position in the Kinect frame, m.
    tremor_rad : float, default 0.005
        Standard deviation of a slow (0.5 Hz low-passed) wander of each joint angle, rad.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.human import skeleton_stream
    >>> sk = skeleton_stream([("HMP", 5.0), ("LMP", 5.0)], seed=0, noise_m=0.003, dropout_rate=0.01)
    >>> sk.joints["wrist_right"].shape, sk.q_true.shape
    ((300, 3), (300, 4))
    >>> print(f"{sk.dropout.mean():.3f} of the frames dropped; the truth is complete: {np.isfinite(sk.q_true).all()}")
    0.063 of the frames dropped; the truth is complete: True
    >>> arm = np.linalg.norm(sk.joints["elbow_right"] - sk.joints["shoulder_right"], axis=1)
    >>> print(f"upper arm {np.nanmedian(arm):.3f} m (true {sk.upper_arm_m} m)")
    upper arm 0.300 m (true 0.3 m)
    """
    fs = check_sampling_rate(fs, "fs")
    items = _schedule(schedule)
    noise_m = as_positive_float(noise_m, "noise_m", allow_zero=True)
    dropout_rate = as_unit_interval(dropout_rate, "dropout_rate")
    dropout_mean_frames = as_positive_float(dropout_mean_frames, "dropout_mean_frames")
    transition_s = as_positive_float(transition_s, "transition_s", allow_zero=True)
    tremor_rad = as_positive_float(tremor_rad, "tremor_rad", allow_zero=True)
    lu = as_positive_float(upper_arm_m, "upper_arm_m")
    lf = as_positive_float(forearm_m, "forearm_m")
    sk = check_max_abs(
        as_float_array(shoulder_kinect, "shoulder_kinect", ndim=1), "shoulder_kinect", MAX_POSITION_M
    )
    if sk.shape != (3,):
        raise ValueError(f"shoulder_kinect must be a (3,) position, got shape {sk.shape}")
    rng = _rng(seed, "skeleton")
    t, q, yaw, labels = _pose_trajectory(items, fs, transition_s)
    # The draws keep one order (tremor, position noise, dropouts) so a seed gives one stream.
    if tremor_rad > 0 and t.size > 12:
        q = q + _tremor(rng, t.size, fs, tremor_rad)
    q[:, 3] = np.abs(q[:, 3])  # the elbow does not hyper-extend
    joints = _kinect_joints(q, yaw, lu, lf, sk, rng, noise_m)
    dropout = _dropouts(rng, t.size, dropout_rate, dropout_mean_frames)
    for name in joints:
        joints[name][dropout] = np.nan
    return SkeletonStream(fs, t, joints, q, yaw, labels, dropout, sk.copy(), lu, lf)
