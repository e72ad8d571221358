"""Synthetic human of paper 2: Kinect-like skeleton stream and EMG, with their ground truth.

Paper 2 (``arbitration``), Sec. II-C/D, III-B/D, Appendices B/C.  Everything is deterministic
from a seed and returns the truth beside the data.

* **Poses** (:data:`POSES`): the three poses of the manipulability experiment (Sec. III-B: ``HMP``,
  ``MMP``, ``LMP``) and the four of the multi-metric experiment (Sec. III-D: ``D_LMP``, ``D_MMP``,
  ``D_MMP_SIDEWAYS``, ``D_HMP``), as joint angles of :mod:`repro.manipulability`'s arm model in
  the torso frame plus the torso's heading.
* **Skeleton** (:func:`skeleton_stream`): 30 Hz Kinect-frame positions of the body's joints for a
  schedule of poses, smooth transitions, Gaussian position noise and dropout bursts (NaN frames);
  the person stands 1.7 m from the camera with the shoulder line at 45 deg (Sec. III-B), so
  App. B's Eq. (1) takes the camera frame to the robot frame.
* **EMG** (:func:`synthesize_emg`): 1500 Hz band-limited Gaussian noise (30-450 Hz) amplitude-
  modulated by an activation profile, in mV, scaled so that the expected linear envelope (the
  paper's chain, :func:`repro.emg.linear_envelope`) of a steady contraction at activation A is
  ``A * MVC``.
* **Calibration sessions** (:func:`mvc_session`, :func:`endurance_session`): three 3 s maximal
  contractions, and 0.3 MVC holds that end at the person's endurance time (App. C.3).
* **Presets** (:data:`MUSCLES`, :data:`RECOVERY_RATES`): the paper's MVC 0.09 mV / T_end 40 s
  (latissimus dorsi, Sec. III-D), 0.17 mV / 94.6 s (triceps, Sec. III-E), R = 0.1 or 0.5.  The
  paper gives no numbers for the anterior deltoid (Sec. III-C); ours are marked as such.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import signal

from repro._checks import (
    as_float_array,
    as_int,
    as_positive_float,
    as_unit_interval,
    check_max_abs,
    check_sampling_rate,
)
from repro.emg.envelope import MAX_ABS_SAMPLE
from repro.manipulability import (
    FOREARM_M,
    LMP_Q,
    MAX_POSITION_M,
    MMP_Q,
    UPPER_ARM_M,
    arm_positions,
    kinect_to_robot_transform,
)

__all__ = [
    "MusclePreset",
    "MUSCLES",
    "RECOVERY_RATES",
    "muscle_preset",
    "Pose",
    "POSES",
    "pose",
    "SkeletonStream",
    "skeleton_stream",
    "KINECT_SHOULDER",
    "EmgRecording",
    "synthesize_emg",
    "hold_profile",
    "MvcSession",
    "mvc_session",
    "EnduranceSession",
    "endurance_session",
    "write_cache",
]


def _rng(seed, *stream) -> np.random.Generator:
    seed = as_int(seed, "seed", minimum=0)
    key = [zlib.crc32(str(s).encode()) for s in stream]
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=key))


def _key(name: str) -> str:
    if not isinstance(name, str):
        raise TypeError(f"name must be a string, got {type(name).__name__}")
    return name.strip().lower().replace(" ", "_").replace("-", "_")


# ----------------------------------------------------------------------------------------------
# Muscles


@dataclass(frozen=True)
class MusclePreset:
    """A muscle's calibration values.

    Attributes
    ----------
    name : canonical name (``"latissimus_dorsi"``).
    mvc : maximum voluntary contraction, linear-envelope mV.
    t_end_s : endurance time at 0.3 MVC, s.
    source : where the numbers come from (paper section, or "ours").
    """

    name: str
    mvc: float
    t_end_s: float
    source: str

    @property
    def capacity(self) -> float:
        """C_F of Eq. (12), s."""
        from repro.fatigue.model import fatigue_capacity  # noqa: PLC0415

        return fatigue_capacity(self.t_end_s)


MUSCLES = {
    "latissimus_dorsi": MusclePreset(
        "latissimus_dorsi", 0.09, 40.0, "paper 2, Sec. III-D (tuned, not calibrated)"
    ),
    "triceps": MusclePreset("triceps", 0.17, 94.6, "paper 2, Sec. III-E (calibrated)"),
    "anterior_deltoid": MusclePreset(
        "anterior_deltoid", 0.25, 60.0, "ours: paper 2, Sec. III-C calibrates it but reports no values"
    ),
}

#: The two recovery rates R the paper tried (Sec. III-C/D/E).
RECOVERY_RATES = (0.1, 0.5)


def muscle_preset(name: str) -> MusclePreset:
    """The preset of a named muscle (spaces, hyphens and case ignored); ValueError lists the known ones."""
    key = _key(name)
    if key not in MUSCLES:
        raise ValueError(f"unknown muscle {name!r}; known muscles: {', '.join(sorted(MUSCLES))}")
    return MUSCLES[key]


# ----------------------------------------------------------------------------------------------
# Poses and skeleton

_D = np.pi / 180.0


@dataclass(frozen=True)
class Pose:
    """One arm pose: torso-frame joint angles ``q`` (rad, see :mod:`repro.manipulability`) and
    the torso's heading ``yaw`` in the robot frame (rad, 0 = facing the robot's +x)."""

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
    """The named pose of :data:`POSES`; ValueError lists the known ones."""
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
__all__.append("BONES")


@dataclass(frozen=True)
class SkeletonStream:
    """A synthetic Kinect recording and its truth.

    Attributes
    ----------
    fs : frame rate, Hz.
    t : (frames,) time, s.
    joints : mapping joint name -> (frames, 3) Kinect-frame positions, m (NaN rows = dropouts).
    q_true : (frames, 4) true torso-frame joint angles, rad.
    yaw_true : (frames,) true torso heading in the robot frame, rad.
    pose : (frames,) name of the scheduled pose at each frame (``"->"`` marks a transition).
    dropout : (frames,) bool, frames lost by the "sensor".
    shoulder_kinect : (3,) the right shoulder's nominal Kinect-frame position (Eq. 1's s, h, dis).
    upper_arm_m, forearm_m : the person's segment lengths, m.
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
    schedule : sequence of ``(pose name, duration_s)``; poses from :data:`POSES`.  Each change of
        pose is a smooth (cosine) interpolation of the joint angles and heading over ``transition_s``
        at the start of the new pose.
    fs : frame rate, Hz (Kinect V2: 30 Hz).
    seed : random seed (noise, tremor, dropouts).
    noise_m : standard deviation of the Gaussian noise on every coordinate, m.
    dropout_rate : probability that a dropout burst starts at a frame.
    dropout_mean_frames : mean burst length, frames (geometric); every joint is NaN during a burst.
    transition_s : duration of the pose transitions, s.
    upper_arm_m, forearm_m : segment lengths, m.
    shoulder_kinect : nominal right-shoulder position in the Kinect frame, m.
    tremor_rad : standard deviation of a slow (0.5 Hz low-passed) wander of each joint angle, rad.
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


# ----------------------------------------------------------------------------------------------
# EMG

_BAND_HZ = (30.0, 450.0)


def _noise_scale(fs: float, band_sos: np.ndarray, highpass_hz: float = 20.0, order: int = 2) -> float:
    """Gain making E|highpass(bandpass(w))| = 1 for unit white Gaussian w (the envelope's mean)."""
    hp = signal.butter(order, highpass_hz, btype="highpass", fs=fs, output="sos")
    w, h1 = signal.sosfreqz(band_sos, worN=1 << 15, fs=fs)
    _, h2 = signal.sosfreqz(hp, worN=1 << 15, fs=fs)
    var = np.trapezoid(np.abs(h1 * h2) ** 2, w) * 2.0 / fs  # one-sided integral of a unit PSD
    return 1.0 / (np.sqrt(2.0 / np.pi) * np.sqrt(var))


@dataclass(frozen=True)
class EmgRecording:
    """Synthetic EMG and its truth.

    Attributes
    ----------
    fs : sampling rate, Hz.
    emg : (samples,) or (samples, channels) raw EMG, mV.
    activation : same shape, the true activation in [0, 1] that modulates it.
    mvc : scalar or (channels,) the muscles' MVC, mV (expected envelope at activation 1).
    muscles : tuple of muscle names, one per channel.
    """

    fs: float
    emg: np.ndarray
    activation: np.ndarray
    mvc: object
    muscles: tuple

    @property
    def t(self) -> np.ndarray:
        """(samples,) time of each sample, s."""
        return np.arange(self.emg.shape[0]) / self.fs


def synthesize_emg(
    activation, fs=1500.0, muscle="triceps", *, mvc=None, seed=0, noise_mv=0.0
) -> EmgRecording:
    """Raw EMG for an activation profile: band-limited noise modulated by activation (mV).

    ``emg = mvc * A(t) * n(t) + noise``, with ``n`` Gaussian noise band-limited to 30-450 Hz and
    scaled so that the paper's envelope of a steady contraction at activation A has mean ``A * mvc``.

    Parameters
    ----------
    activation : (samples,) or (samples, channels) true activation in [0, 1], sampled at ``fs``.
    fs : sampling rate, Hz (paper: 1500 Hz); its Nyquist frequency must exceed 450 Hz.
    muscle : a muscle name of :data:`MUSCLES`, or a sequence of names (one per channel).
    mvc : override the preset MVC, mV (scalar or one per channel).
    seed : random seed.
    noise_mv : standard deviation of additive white sensor noise, mV.
    """
    fs = check_sampling_rate(fs, "fs", above_hz=_BAND_HZ[1])
    a = as_float_array(activation, "activation", ndim=(1, 2))
    if np.any(a < 0) or np.any(a > 1):
        raise ValueError("activation must lie in [0, 1]")
    a2 = a[:, None] if a.ndim == 1 else a
    k = a2.shape[1]
    names = (muscle,) if isinstance(muscle, str) else tuple(muscle)
    if len(names) != k:
        raise ValueError(f"{len(names)} muscle name(s) for {k} activation channel(s)")
    presets = [muscle_preset(nm) for nm in names]
    if mvc is None:
        mvc = np.array([p.mvc for p in presets])
    else:
        mvc = np.broadcast_to(as_float_array(mvc, "mvc", ndim=(0, 1)), (k,)).astype(float)
        if np.any(mvc <= 0):
            raise ValueError(f"mvc must be > 0, got {mvc!r}")
        # the carrier's peaks are a few times mvc: keep the EMG inside what the envelope accepts
        check_max_abs(mvc, "mvc", MAX_ABS_SAMPLE / 100.0)
    noise_mv = as_positive_float(noise_mv, "noise_mv", allow_zero=True)
    rng = _rng(seed, "emg", *[p.name for p in presets])
    band = signal.butter(4, _BAND_HZ, btype="bandpass", fs=fs, output="sos")
    n = signal.sosfilt(band, rng.standard_normal(a2.shape), axis=0) * _noise_scale(fs, band)
    emg = mvc * a2 * n
    if noise_mv > 0:
        emg = emg + rng.normal(0.0, noise_mv, emg.shape)
    if a.ndim == 1:
        return EmgRecording(fs, emg[:, 0], a.copy(), float(mvc[0]), (presets[0].name,))
    return EmgRecording(fs, emg, a.copy(), mvc, tuple(p.name for p in presets))


def hold_profile(segments, fs=1500.0, ramp_s=0.3) -> np.ndarray:
    """Piecewise-constant activation with cosine ramps between levels.

    Parameters
    ----------
    segments : sequence of ``(duration_s, level)``; level in [0, 1].  The profile starts at the
        first level; each change ramps over ``ramp_s`` at the start of the new segment.
    fs : sampling rate, Hz.
    ramp_s : ramp duration, s (0: steps).
    """
    fs = check_sampling_rate(fs, "fs")
    ramp_s = as_positive_float(ramp_s, "ramp_s", allow_zero=True)
    durs, levels = [], []
    for i, item in enumerate(segments):
        try:
            d, lv = item
        except (TypeError, ValueError):
            raise TypeError(f"segments[{i}] must be a (duration_s, level) pair, got {item!r}") from None
        durs.append(as_positive_float(d, f"segments[{i}] duration"))
        levels.append(as_unit_interval(lv, f"segments[{i}] level"))
    if not durs:
        raise ValueError("segments must not be empty")
    n = int(round(sum(durs) * fs))
    t = np.arange(n) / fs
    bounds = np.cumsum([0.0] + durs)
    seg = np.clip(np.searchsorted(bounds, t, side="right") - 1, 0, len(durs) - 1)
    lv = np.asarray(levels)
    out = lv[seg].copy()
    if ramp_s > 0:
        for i in range(1, len(durs)):
            inside = (t >= bounds[i]) & (t < bounds[i] + min(ramp_s, durs[i]))
            w = 0.5 - 0.5 * np.cos(np.pi * (t[inside] - bounds[i]) / ramp_s)
            out[inside] = lv[i - 1] + (lv[i] - lv[i - 1]) * w
    return out


# ----------------------------------------------------------------------------------------------
# Calibration sessions (App. C.3)


@dataclass(frozen=True)
class MvcSession:
    """Three maximal contractions and their truth.

    ``trials`` / ``activation``: tuples of (samples,) arrays (mV / true activation);
    ``mvc``: the true MVC (expected envelope at activation 1); ``fs``; ``muscle``.
    """

    fs: float
    trials: tuple
    activation: tuple
    mvc: float
    muscle: str


def mvc_session(
    muscle="anterior_deltoid", fs=1500.0, *, n_trials=3, trial_s=3.0, seed=0, effort=(0.97, 1.0), mvc=None
) -> MvcSession:
    """MVC calibration: ``n_trials`` maximal contractions of ``trial_s`` seconds each (App. C.3).

    Each trial ramps from rest to a peak effort drawn uniformly in ``effort`` (fractions of the
    true maximum) within 0.4 s, holds it, and relaxes in the last 0.3 s.

    Parameters
    ----------
    muscle : muscle preset name (:data:`MUSCLES`).
    fs : sampling rate, Hz (Nyquist above 450 Hz).
    n_trials : number of contractions; trial_s : duration of each, s (>= 1).
    seed : random seed.
    effort : (low, high) range of the peak effort, fractions of the true maximum.
    mvc : the true MVC, mV (default the preset's).
    """
    fs = check_sampling_rate(fs, "fs", above_hz=_BAND_HZ[1])
    n_trials = as_int(n_trials, "n_trials", minimum=1)
    trial_s = as_positive_float(trial_s, "trial_s")
    if trial_s < 1.0:
        raise ValueError(f"trial_s must be at least 1 s (ramp, hold, release), got {trial_s}")
    preset = muscle_preset(muscle)
    mvc = preset.mvc if mvc is None else as_positive_float(mvc, "mvc")
    rng = _rng(seed, "mvc", preset.name)
    lo, hi = (as_unit_interval(e, "effort") for e in effort)
    trials, acts = [], []
    for _ in range(n_trials):
        peak = float(rng.uniform(lo, hi))
        a = hold_profile([(0.05, 0.02), (trial_s - 0.35, peak), (0.3, 0.05)], fs, ramp_s=0.4)
        rec = synthesize_emg(a, fs, preset.name, mvc=mvc, seed=int(rng.integers(2**31)))
        trials.append(rec.emg)
        acts.append(a)
    return MvcSession(fs, tuple(trials), tuple(acts), float(mvc), preset.name)


@dataclass(frozen=True)
class EnduranceSession:
    """Endurance holds at the target and their truth.

    ``takes`` / ``activation``: tuples of (samples,) arrays; ``hold_s``: (takes,) true time the
    activation stays within target +- band; ``t_end_s``: their mean (the person's endurance time);
    ``target``, ``band``, ``mvc``, ``fs``, ``muscle``.
    """

    fs: float
    takes: tuple
    activation: tuple
    hold_s: np.ndarray
    t_end_s: float
    target: float
    band: float
    mvc: float
    muscle: str


def endurance_session(
    muscle="anterior_deltoid",
    fs=1500.0,
    *,
    n_takes=3,
    t_end_s=None,
    target=0.3,
    band=0.1,
    spread=0.08,
    seed=0,
    mvc=None,
) -> EnduranceSession:
    """T_end calibration: holds at ``target`` MVC that end when the person gives up (App. C.3).

    Each take: 2 s rest, a 1 s ramp to the target, a hold with a slow wander (SD 0.02 activation)
    and, ``take_s = t_end_s * (1 + spread * z)`` after the ramp started, a collapse to rest within
    1 s, then 3 s of rest (``z`` centred over the takes, so the ``take_s`` average to ``t_end_s``).
    The truth ``hold_s`` is measured on the true activation (time within target +- band, as the
    paper's rule does on the envelope); the session's ``t_end_s`` is their mean, within about a
    second of the requested one.

    Parameters
    ----------
    muscle : muscle preset name (:data:`MUSCLES`).
    fs : sampling rate, Hz (Nyquist above 450 Hz).
    n_takes : number of holds.
    t_end_s : the person's endurance time, s (default the preset's).
    target : held activation, fraction of MVC; band : half-width of the band, fraction of MVC.
    spread : relative spread of the takes' durations.
    seed : random seed.
    mvc : the true MVC, mV (default the preset's).
    """
    fs = check_sampling_rate(fs, "fs", above_hz=_BAND_HZ[1])
    n_takes = as_int(n_takes, "n_takes", minimum=1)
    preset = muscle_preset(muscle)
    t_end = preset.t_end_s if t_end_s is None else as_positive_float(t_end_s, "t_end_s")
    mvc = preset.mvc if mvc is None else as_positive_float(mvc, "mvc")
    target = as_unit_interval(target, "target")
    band = as_positive_float(band, "band")
    spread = as_positive_float(spread, "spread", allow_zero=True)
    rng = _rng(seed, "endurance", preset.name)
    z = rng.standard_normal(n_takes)
    z = z - z.mean() if n_takes > 1 else np.zeros(1)
    takes, acts, holds = [], [], []
    for i in range(n_takes):
        dur = t_end * (1.0 + spread * z[i])
        a = hold_profile([(2.0, 0.02), (dur, target), (3.0, 0.02)], fs, ramp_s=1.0)
        n = a.size
        wander_sos = signal.butter(2, 0.3, fs=fs, output="sos")
        w = signal.sosfiltfilt(wander_sos, rng.standard_normal(n))
        w *= 0.02 / max(w.std(), 1e-12)
        hold = a > target - 0.5 * band
        a = np.clip(np.where(hold, a + w * (a / target), a), 0.0, 1.0)
        inside = (a >= target - band) & (a <= target + band)
        start = int(np.argmax(inside))
        after = np.flatnonzero(~inside[start:])
        stop = start + int(after[0]) if after.size else n
        holds.append((stop - start) / fs)
        rec = synthesize_emg(a, fs, preset.name, mvc=mvc, seed=int(rng.integers(2**31)))
        takes.append(rec.emg)
        acts.append(a)
    h = np.array(holds)
    return EnduranceSession(fs, tuple(takes), tuple(acts), h, float(h.mean()), target, band, mvc, preset.name)


# ----------------------------------------------------------------------------------------------
# Cache


def write_cache(data_dir: Path, seed: int = 0) -> list[Path]:
    """Write a small human dataset: a 2-min manipulability-experiment skeleton (Sec. III-B
    schedule, 3600 frames) and 30 s of 1500 Hz triceps EMG with its true activation, as CSV.

    Parameters
    ----------
    data_dir : folder to write into (created if missing).
    seed : random seed.

    Returns
    -------
    The paths written.
    """
    import pandas as pd  # noqa: PLC0415

    data_dir = Path(data_dir)
    data_dir.mkdir(parents=True, exist_ok=True)
    sched = [("HMP", 17), ("MMP", 17), ("LMP", 17), ("MMP", 17), ("HMP", 17), ("LMP", 17), ("HMP", 18)]
    sk = skeleton_stream(sched, seed=seed)
    cols = {"t": sk.t, "pose": sk.pose, "dropout": sk.dropout}
    for name in ("shoulder_right", "elbow_right", "wrist_right", "shoulder_left"):
        for k, ax in enumerate("xyz"):
            cols[f"{name}_{ax}"] = sk.joints[name][:, k]
    for k in range(4):
        cols[f"q{k + 1}_true"] = sk.q_true[:, k]
    p1 = data_dir / "human_skeleton.csv"
    pd.DataFrame(cols).to_csv(p1, index=False, float_format="%.6g")
    a = hold_profile([(3, 0.02), (6, 0.5), (6, 0.02), (4, 0.7), (6, 0.02), (5, 0.3)], 1500.0)
    rec = synthesize_emg(a, 1500.0, "triceps", seed=seed)
    p2 = data_dir / "human_emg_triceps.csv"
    pd.DataFrame({"t": rec.t, "emg_mv": rec.emg, "activation_true": rec.activation}).to_csv(
        p2, index=False, float_format="%.6g"
    )
    return [p1, p2]
