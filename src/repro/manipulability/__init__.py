"""Human arm force manipulability from a skeleton (paper 2, Sec. II-C, Eq. 5-9, Appendix B).

Chain (paper 2, Fig. 4): Kinect positions of the right shoulder, elbow and wrist (camera frame)
-> robot frame (App. B, Eq. 1, :func:`kinect_to_robot`) -> arm triangle and joint angles
(:func:`arm_joint_angles`, after Ding & Fang 2013, [21]) -> Jacobian of the wrist position
(:func:`arm_jacobian`) -> force manipulability ellipsoid ``(J J^T)^-1 = U S V*`` (Eq. 5-8,
:func:`force_manipulability`) -> its projection on the task direction (Eq. 9,
:func:`directional_manipulability`) -> sigmoid normalisation, 0.5 at m = 1.0283
(:func:`normalize_manipulability`) -> 300-sample moving average (App. B, :func:`moving_average`).

Arm model (ours; the paper gives none).  Robot/world frame: x forward, y left, z up, origin at
the right shoulder.  Four joints ``q = (flexion, abduction, humeral rotation, elbow flexion)``, rad:

    R = Ry(-q1) Rx(-q2) Rz(q3)
    elbow = l_u R (0, 0, -1)
    wrist = elbow + l_f R (sin q4, 0, -cos q4)

``q = 0`` is the arm hanging straight down; q1 > 0 raises it forwards, q2 > 0 sideways (to the
right, -y), q3 > 0 is internal rotation, q4 > 0 flexes the elbow (forearm forwards at q = (0, 0,
0, pi/2)).  Two configurations are singular *for this parametrisation*: a straight elbow (q4 = 0:
the humeral rotation q3 no longer moves the wrist and cannot be seen from positions, see
``rotation_if_straight``) and the arm horizontal sideways (q2 = +-pi/2, gimbal lock).

Eq. (9) sums signed components ``u_i,z``; singular vectors have arbitrary signs, so we sum
magnitudes, ``m = sum_i |u_i . d| sqrt(sigma_i)``.  With ``s_i`` the singular values of ``J``,
``sigma_i = 1 / s_i^2`` and ``U`` are its left singular vectors, so ``m = sum_i |u_i . d| / s_i``:
computed from the SVD of ``J`` with ``s_i`` floored at ``floor`` (m/rad) it stays finite at the
straight-elbow singularity, where ``(J J^T)^-1`` is unbounded along the arm.

Normalisation.  The paper's sigmoid is 0.5 at m = 1.0283 for *its* arm model, which is not
published; it normalises "based on a comparison with known manipulability poses" and its medium
pose "oscillates around m = 0.5".  :func:`normalize_manipulability` defaults to the paper's centre;
the skeleton chain (:func:`skeleton_manipulability`, :class:`ManipulabilityEstimator`) defaults to
:data:`MODEL_CENTER`, the raw m of the paper's medium pose for our model (2.56 rad/m), so that the
paper's three poses land in its three intervals (tested).

Torso frame.  Joint angles are taken in the torso frame when the left shoulder is given (heading
from the shoulder line, :func:`torso_yaw`); else the torso is assumed aligned with the robot frame
(the paper's fixed user position).  With a near-straight elbow (< :data:`STRAIGHT_TOL`) the skeleton
chain holds the last observed humeral rotation (three positions cannot show it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from repro._checks import as_float_array, as_int, as_positive_float

__all__ = [
    "PAPER_CENTER",
    "MODEL_CENTER",
    "DEFAULT_FLOOR",
    "DEFAULT_SLOPE",
    "STRAIGHT_TOL",
    "MMP_Q",
    "LMP_Q",
    "torso_yaw",
    "UPPER_ARM_M",
    "FOREARM_M",
    "arm_positions",
    "arm_joint_angles",
    "arm_jacobian",
    "ForceManipulability",
    "force_manipulability",
    "directional_manipulability",
    "normalize_manipulability",
    "moving_average",
    "MovingAverage",
    "kinect_to_robot_transform",
    "kinect_to_robot",
    "manipulability_from_positions",
    "skeleton_manipulability",
    "ManipulabilityEstimator",
    "ManipulabilitySample",
]

#: Raw m at which the paper's sigmoid gives 0.5 (Sec. II-C).
PAPER_CENTER = 1.0283
#: Floor on the singular values of J, m/rad: each term of Eq. (9) is at most 1 / floor = 10 rad/m.
#: Near a straight elbow the smallest singular value is ~ l_u l_f / (l_u + l_f) times the elbow
#: angle; Kinect noise of a few mm makes that angle a few hundredths of a rad, so a smaller floor
#: turns position noise into large swings of m (tested on the synthetic stream).
DEFAULT_FLOOR = 0.1
#: Elbow angle (rad) below which the skeleton chain treats the arm as straight and holds the
#: humeral rotation (unobservable from three positions): several times the elbow-angle noise
#: that a few mm of Kinect position noise cause on a straight arm.
STRAIGHT_TOL = 0.15
#: Default slope of the sigmoid per rad/m of raw m (the paper gives none): with
#: :data:`MODEL_CENTER` it maps the paper's low pose (raw 1.82) to 0.05 and the high pose to 1.
DEFAULT_SLOPE = 4.0
#: Default segment lengths, m (adult, shoulder-elbow and elbow-wrist).
UPPER_ARM_M = 0.30
FOREARM_M = 0.25
#: Joint angles (rad) of the paper's medium (MMP) and low (LMP) manipulability poses, Sec. III-B:
#: 90 deg shoulder flexion, 90 deg internal rotation, elbow at 90 deg (MMP) or extended (LMP).
MMP_Q = (np.pi / 2, 0.0, np.pi / 2, np.pi / 2)
LMP_Q = (np.pi / 2, 0.0, np.pi / 2, 0.0)


def _frames3(x, name: str, *, finite: bool = True) -> tuple[np.ndarray, bool]:
    arr = as_float_array(x, name, ndim=(1, 2), finite=finite)
    if arr.shape[-1] != 3:
        raise ValueError(f"{name} must have 3 coordinates in its last axis, got shape {arr.shape}")
    if arr.ndim == 1:
        return arr[None, :], True
    return arr, False


def _rot_parts(q: np.ndarray):
    """Columns of R12 = Ry(-q1) Rx(-q2) and R = R12 Rz(q3), each (n, 3, 3)."""
    c1, s1 = np.cos(q[:, 0]), np.sin(q[:, 0])
    c2, s2 = np.cos(q[:, 1]), np.sin(q[:, 1])
    c3, s3 = np.cos(q[:, 2]), np.sin(q[:, 2])
    n = q.shape[0]
    ry = np.zeros((n, 3, 3))
    ry[:, 0, 0], ry[:, 0, 2], ry[:, 1, 1], ry[:, 2, 0], ry[:, 2, 2] = c1, -s1, 1.0, s1, c1
    rx = np.zeros((n, 3, 3))
    rx[:, 0, 0], rx[:, 1, 1], rx[:, 1, 2], rx[:, 2, 1], rx[:, 2, 2] = 1.0, c2, s2, -s2, c2
    rz = np.zeros((n, 3, 3))
    rz[:, 0, 0], rz[:, 0, 1], rz[:, 1, 0], rz[:, 1, 1], rz[:, 2, 2] = c3, -s3, s3, c3, 1.0
    r12 = ry @ rx
    return ry, r12, r12 @ rz


def _joints(q, name="q") -> tuple[np.ndarray, bool]:
    arr = as_float_array(q, name, ndim=(1, 2))
    if arr.shape[-1] != 4:
        raise ValueError(
            f"{name} must hold 4 joint angles (flexion, abduction, rotation, elbow), got shape {arr.shape}"
        )
    return (arr[None, :], True) if arr.ndim == 1 else (arr, False)


def _lengths(upper_arm_m, forearm_m) -> tuple[float, float]:
    return as_positive_float(upper_arm_m, "upper_arm_m"), as_positive_float(forearm_m, "forearm_m")


def arm_positions(q, upper_arm_m=UPPER_ARM_M, forearm_m=FOREARM_M) -> tuple[np.ndarray, np.ndarray]:
    """Forward kinematics: elbow and wrist positions relative to the shoulder, m (robot frame).

    Parameters
    ----------
    q : (4,) or (frames, 4) joint angles (flexion, abduction, humeral rotation, elbow), rad.
    upper_arm_m, forearm_m : segment lengths, m (> 0).

    Returns
    -------
    (elbow, wrist), each (3,) or (frames, 3).
    """
    lu, lf = _lengths(upper_arm_m, forearm_m)
    qq, single = _joints(q)
    _, r12, r = _rot_parts(qq)
    elbow = -lu * r12[:, :, 2]
    fore = np.stack([np.sin(qq[:, 3]), np.zeros(len(qq)), -np.cos(qq[:, 3])], axis=1)
    wrist = elbow + lf * np.einsum("nij,nj->ni", r, fore)
    return (elbow[0], wrist[0]) if single else (elbow, wrist)


def arm_joint_angles(shoulder, elbow, wrist, *, straight_tol=1e-4, rotation_if_straight=0.0) -> np.ndarray:
    """Joint angles from shoulder, elbow and wrist positions (arm triangle, Ding & Fang [21]).

    The elbow angle follows from the arm triangle (the angle between the upper arm and the
    forearm); the upper-arm direction gives flexion and abduction; the plane of the triangle gives
    the humeral rotation.  Positions must already be in the robot frame (:func:`kinect_to_robot`).

    Parameters
    ----------
    shoulder, elbow, wrist : (3,) or (frames, 3) positions, m.
    straight_tol : elbow angle (rad) below which the arm counts as straight: the triangle is
        degenerate, the humeral rotation is not observable and ``rotation_if_straight`` is used.
    rotation_if_straight : humeral rotation (rad) reported for straight arms.

    Returns
    -------
    (4,) or (frames, 4) angles (flexion, abduction, rotation, elbow), rad; elbow in [0, pi].
    """
    s, single = _frames3(shoulder, "shoulder")
    e, _ = _frames3(elbow, "elbow")
    w, _ = _frames3(wrist, "wrist")
    if not (s.shape == e.shape == w.shape):
        raise ValueError(
            f"shoulder, elbow and wrist must have the same shape, got {s.shape}, {e.shape}, {w.shape}"
        )
    straight_tol = as_positive_float(straight_tol, "straight_tol", allow_zero=True)
    u = e - s
    f = w - e
    lu = np.linalg.norm(u, axis=1)
    lf = np.linalg.norm(f, axis=1)
    if np.any(lu <= 1e-9) or np.any(lf <= 1e-9):
        bad = int(np.flatnonzero((lu <= 1e-9) | (lf <= 1e-9))[0])
        raise ValueError(
            f"zero-length limb: upper arm {lu[bad]:.3g} m, forearm {lf[bad]:.3g} m at frame {bad}"
        )
    d = u / lu[:, None]
    fh = f / lf[:, None]
    q = np.empty((len(s), 4))
    q[:, 1] = np.arcsin(np.clip(-d[:, 1], -1.0, 1.0))
    q[:, 0] = np.arctan2(d[:, 0], -d[:, 2])
    # Elbow angle from the cross and dot products (accurate near 0 and pi, unlike arccos).
    q[:, 3] = np.arctan2(np.linalg.norm(np.cross(d, fh), axis=1), np.einsum("ni,ni->n", d, fh))
    _, r12, _ = _rot_parts(np.column_stack([q[:, 0], q[:, 1], np.zeros(len(s)), q[:, 3]]))
    g = np.einsum("nji,nj->ni", r12, fh)  # forearm direction in the upper-arm frame, R12^T f
    q[:, 2] = np.where(q[:, 3] > straight_tol, np.arctan2(g[:, 1], g[:, 0]), rotation_if_straight)
    return q[0] if single else q


def arm_jacobian(q, upper_arm_m=UPPER_ARM_M, forearm_m=FOREARM_M) -> np.ndarray:
    """Analytic Jacobian of the wrist position with respect to the joint angles, m/rad.

    Column k is ``omega_k x (wrist - p_k)`` with ``omega_k`` the world-frame axis of joint k and
    ``p_k`` its position (the shoulder for the three shoulder joints, the elbow for the elbow).

    Parameters
    ----------
    q : (4,) or (frames, 4) joint angles, rad (see the module docstring).
    upper_arm_m, forearm_m : segment lengths, m.

    Returns
    -------
    (3, 4) or (frames, 3, 4).
    """
    lu, lf = _lengths(upper_arm_m, forearm_m)
    qq, single = _joints(q)
    jac = _jacobian(qq, np.full(len(qq), lu), np.full(len(qq), lf))
    return jac[0] if single else jac


def _jacobian(qq: np.ndarray, lu: np.ndarray, lf: np.ndarray) -> np.ndarray:
    """(frames, 3, 4) wrist Jacobian for (frames, 4) angles and per-frame lengths (frames,)."""
    ry, r12, r = _rot_parts(qq)
    elbow = -lu[:, None] * r12[:, :, 2]
    fore = np.stack([np.sin(qq[:, 3]), np.zeros(len(qq)), -np.cos(qq[:, 3])], axis=1)
    wrist = elbow + lf[:, None] * np.einsum("nij,nj->ni", r, fore)
    axes = np.empty((len(qq), 4, 3))
    axes[:, 0] = (0.0, -1.0, 0.0)
    axes[:, 1] = -ry[:, :, 0]
    axes[:, 2] = r12[:, :, 2]
    axes[:, 3] = -r[:, :, 1]
    lever = np.stack([wrist, wrist, wrist, wrist - elbow], axis=1)
    return _cross(axes, lever).transpose(0, 2, 1)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis (np.cross without its axis bookkeeping, which dominates
    for the small arrays of one skeleton frame)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    out[..., 0] = a1 * b2 - a2 * b1
    out[..., 1] = a2 * b0 - a0 * b2
    out[..., 2] = a0 * b1 - a1 * b0
    return out


def _jacobians(J) -> tuple[np.ndarray, bool]:
    arr = as_float_array(J, "J", ndim=(2, 3))
    if arr.shape[-2] != 3:
        raise ValueError(f"J must have 3 rows (task-space x, y, z), got shape {arr.shape}")
    return (arr[None], True) if arr.ndim == 2 else (arr, False)


@dataclass(frozen=True)
class ForceManipulability:
    """Force manipulability ellipsoid ``(J J^T)^-1 = U S V*`` (paper 2, Eq. 5-8).

    Attributes
    ----------
    matrix : (frames, 3, 3) ``(J J^T)^-1``, N^2 per (N m)^2 (1/m^2 per rad^2 of the joint space).
    singular_values : (frames, 3) ``sigma_1 >= sigma_2 >= sigma_3`` (Eq. 6).
    axes : (frames, 3, 3) ``U``; column i is the unit axis ``u_i`` (Eq. 7).
    """

    matrix: np.ndarray
    singular_values: np.ndarray
    axes: np.ndarray

    @property
    def projections(self) -> np.ndarray:
        """``U S^(1/2)`` (Eq. 8): (frames, 3, 3), column i is ``sqrt(sigma_i) u_i``."""
        return self.axes * np.sqrt(self.singular_values)[:, None, :]


def force_manipulability(J, rcond=1e-8) -> ForceManipulability:
    """Force manipulability matrix ``(J J^T)^-1`` and its SVD (paper 2, Eq. 5-8).

    Parameters
    ----------
    J : (3, n) or (frames, 3, n) Jacobians of the wrist position, m/rad.
    rcond : frames with ``s_min / s_max < rcond`` (singular values of J) are singular: ``J J^T``
        cannot be inverted, and a ``ValueError`` names them (use
        :func:`directional_manipulability`, which survives singularities).
    """
    jj, _ = _jacobians(J)
    rcond = as_positive_float(rcond, "rcond")
    u, s, _ = np.linalg.svd(jj, full_matrices=False)
    if u.shape[-1] < 3:
        raise ValueError(f"J has only {u.shape[-1]} columns: J J^T (3 x 3) is singular")
    ratio = s[:, -1] / np.where(s[:, 0] > 0, s[:, 0], 1.0)
    bad = np.flatnonzero(ratio < rcond)
    if bad.size:
        raise ValueError(
            f"J J^T is singular at {bad.size} frame(s) (first: frame {int(bad[0])}, "
            f"s_min/s_max = {ratio[bad[0]]:.3g} < rcond={rcond:g}): the force ellipsoid is "
            "unbounded there (straight elbow?); use directional_manipulability"
        )
    # (J J^T)^-1 = U diag(1/s^2) U^T: the largest sigma is along the smallest s.
    sigma = 1.0 / s[:, ::-1] ** 2
    axes = u[:, :, ::-1]
    matrix = np.einsum("nik,nk,njk->nij", axes, sigma, axes)
    return ForceManipulability(matrix, sigma, axes)


def directional_manipulability(J, direction=(0.0, 0.0, 1.0), floor=DEFAULT_FLOOR) -> np.ndarray:
    """Force manipulability along a task direction, ``m = sum_i |u_i . d| sqrt(sigma_i)`` (Eq. 9).

    Computed from the SVD of ``J`` (``sqrt(sigma_i) = 1 / s_i``) with ``s_i`` floored at
    ``floor``, so a singular arm (straight elbow) gives a finite value; magnitudes ``|u_i . d|``
    make the result independent of the arbitrary signs of singular vectors.

    Parameters
    ----------
    J : (3, n) or (frames, 3, n) wrist Jacobians, m/rad.
    direction : task direction (3,), normalised here (paper: z, the pressing direction).
    floor : lower bound on the singular values of J, m/rad (> 0); each term is at most 1 / floor.

    Returns
    -------
    float or (frames,) raw m, rad/m (Newton of wrist force per N m of joint torque).
    """
    jj, single = _jacobians(J)
    d = as_float_array(direction, "direction", ndim=1)
    if d.shape != (3,):
        raise ValueError(f"direction must have 3 components, got shape {d.shape}")
    norm = np.linalg.norm(d)
    if norm == 0:
        raise ValueError("direction must not be the zero vector")
    floor = as_positive_float(floor, "floor")
    u, s, _ = np.linalg.svd(jj, full_matrices=True)
    s_full = np.zeros((len(jj), 3))
    s_full[:, : s.shape[1]] = s
    comp = np.abs(np.einsum("nij,i->nj", u, d / norm))
    m = np.sum(comp / np.maximum(s_full, floor), axis=1)
    return float(m[0]) if single else m


def normalize_manipulability(m, center=PAPER_CENTER, slope=DEFAULT_SLOPE):
    """Sigmoid normalisation of raw m to [0, 1]: ``1 / (1 + exp(-slope (m - center)))`` (Sec. II-C).

    Parameters
    ----------
    m : raw manipulability, rad/m, scalar or array.
    center : raw m mapped to 0.5 (paper: 1.0283).
    slope : steepness per unit of raw m (the paper gives none; default :data:`DEFAULT_SLOPE`).
    """
    arr = as_float_array(m, "m", min_samples=1 if np.ndim(m) else 0)
    center = float(as_float_array(center, "center", ndim=0))
    slope = as_positive_float(slope, "slope")
    out = 0.5 * (1.0 + np.tanh(0.5 * slope * (arr - center)))  # the logistic, overflow-free
    return float(out) if out.ndim == 0 else out


def moving_average(x, window=300) -> np.ndarray:
    """Causal moving average over the last ``window`` samples (App. B: 300 values), axis 0.

    The first ``window - 1`` outputs average the samples seen so far.
    """
    arr = as_float_array(x, "x", ndim=(1, 2))
    window = as_int(window, "window", minimum=1)
    c = np.cumsum(arr, axis=0)
    out = c.copy()
    out[window:] = c[window:] - c[:-window]
    counts = np.minimum(np.arange(1, len(arr) + 1), window).astype(float)
    return out / (counts if arr.ndim == 1 else counts[:, None])


class MovingAverage:
    """Streaming form of :func:`moving_average` (same numbers, sample by sample)."""

    def __init__(self, window=300):
        self.window = as_int(window, "window", minimum=1)
        self._buf = np.zeros(self.window)
        self._n = 0
        self._sum = 0.0

    def update(self, x: float) -> float:
        """Add one value; returns the mean of the last ``window`` values."""
        x = float(x)
        if not np.isfinite(x):
            raise ValueError(f"x must be finite, got {x!r}")
        i = self._n % self.window
        if self._n >= self.window:
            self._sum -= self._buf[i]
        self._buf[i] = x
        self._sum += x
        self._n += 1
        if self._n % (64 * self.window) == 0:
            self._sum = float(self._buf.sum())  # bound the round-off of the running sum
        return self._sum / min(self._n, self.window)

    def reset(self) -> None:
        self._buf[:] = 0.0
        self._n = 0
        self._sum = 0.0


_C = np.sqrt(2.0) / 2.0
_R_KINECT = np.array([[_C, 0.0, -_C], [-_C, 0.0, -_C], [0.0, 1.0, 0.0]])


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


def kinect_to_robot(points, shoulder_kinect) -> np.ndarray:
    """Points from the Kinect frame to the robot frame centred on the shoulder (App. B, Eq. 1).

    Parameters
    ----------
    points : (3,) or (frames, 3) positions in the Kinect frame, m (NaN allowed: dropouts stay NaN).
    shoulder_kinect : (3,) or (frames, 3) the right shoulder in the Kinect frame, m.
    """
    p, single = _frames3(points, "points", finite=False)
    sh, _ = _frames3(shoulder_kinect, "shoulder_kinect", finite=False)
    if sh.shape[0] not in (1, p.shape[0]):
        raise ValueError(f"shoulder_kinect has {sh.shape[0]} frames, points {p.shape[0]}")
    offset = np.stack([(sh[:, 2] - sh[:, 0]) * _C, (sh[:, 2] + sh[:, 0]) * _C, -sh[:, 1]], axis=1)
    out = p @ _R_KINECT.T + offset
    return out[0] if single else out


def torso_yaw(right_shoulder, left_shoulder) -> np.ndarray:
    """Heading of the torso about the vertical (robot z), rad, from the two shoulders.

    The body's left axis is the horizontal part of ``left - right``; yaw 0 means the person faces
    the robot's +x.  Inputs (3,) or (frames, 3) in the robot frame.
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


def _hold_rotation(q3: np.ndarray, initial: float) -> np.ndarray:
    """Forward-fill NaN (straight-elbow frames) with the last observed humeral rotation."""
    ok = np.isfinite(q3)
    if ok.all():
        return q3
    last = np.maximum.accumulate(np.where(ok, np.arange(len(q3)), -1))
    return np.where(last >= 0, q3[np.maximum(last, 0)], initial)


def _chain_raw(
    s, e, w, yaw, upper_arm_m, forearm_m, direction, floor, rotation_if_straight, straight_tol=None
):
    """(q, m_raw) for robot-frame (frames, 3) positions and torso yaw (frames,) or None.

    With a near-straight elbow (angle < ``straight_tol``, default :data:`STRAIGHT_TOL`) the humeral
    rotation is not observable: it is held from the last frame where it was (the rotation does not
    change when the elbow extends), ``rotation_if_straight`` before any such frame.
    """
    d = as_float_array(direction, "direction", ndim=1)
    if d.shape != (3,):
        raise ValueError(f"direction must have 3 components, got shape {d.shape}")
    if yaw is None:
        eb, wb, db = e - s, w - s, np.broadcast_to(d, (len(s), 3))
    else:
        rt = _rotz_t(yaw)
        eb = np.einsum("nij,nj->ni", rt, e - s)
        wb = np.einsum("nij,nj->ni", rt, w - s)
        db = np.einsum("nij,j->ni", rt, d)
    tol = STRAIGHT_TOL if straight_tol is None else straight_tol
    q = np.atleast_2d(
        arm_joint_angles(np.zeros_like(eb), eb, wb, straight_tol=tol, rotation_if_straight=np.nan)
    )
    q[:, 2] = _hold_rotation(q[:, 2], rotation_if_straight)
    n = len(s)
    lu = np.linalg.norm(eb, axis=1) if upper_arm_m is None else np.full(n, _lengths(upper_arm_m, 1)[0])
    lf = np.linalg.norm(wb - eb, axis=1) if forearm_m is None else np.full(n, _lengths(1, forearm_m)[1])
    J = _jacobian(q, lu, lf)
    floor = as_positive_float(floor, "floor")
    if yaw is None:
        m = np.atleast_1d(directional_manipulability(J, d, floor))
    else:
        # Per-frame direction in the body frame (same m as the world-frame J and d).
        u, sv, _ = np.linalg.svd(J, full_matrices=True)
        s_full = np.zeros((n, 3))
        s_full[:, : sv.shape[1]] = sv
        dn = db / np.linalg.norm(db, axis=1, keepdims=True)
        m = np.sum(np.abs(np.einsum("nij,ni->nj", u, dn)) / np.maximum(s_full, floor), axis=1)
    return q, m


def manipulability_from_positions(
    shoulder,
    elbow,
    wrist,
    *,
    left_shoulder=None,
    upper_arm_m=None,
    forearm_m=None,
    direction=(0.0, 0.0, 1.0),
    floor=DEFAULT_FLOOR,
    rotation_if_straight=0.0,
):
    """Raw m (Eq. 9) per frame from robot-frame positions: joint angles -> Jacobian -> Eq. 9.

    Parameters
    ----------
    shoulder, elbow, wrist : (3,) or (frames, 3) right-arm positions in the robot frame, m.
    left_shoulder : optional (3,) or (frames, 3); if given, joint angles are taken in the torso
        frame (its yaw from the shoulder line, :func:`torso_yaw`), else the torso is assumed aligned
        with the robot frame (the paper's fixed user position, App. B).
    upper_arm_m, forearm_m : segment lengths, m; default the measured triangle sides of each frame.
    direction, floor, rotation_if_straight : see :func:`directional_manipulability` and
        :func:`arm_joint_angles`.

    Returns
    -------
    float or (frames,) raw m, rad/m.
    """
    s, single = _frames3(shoulder, "shoulder")
    e, _ = _frames3(elbow, "elbow")
    w, _ = _frames3(wrist, "wrist")
    if not (s.shape == e.shape == w.shape):
        raise ValueError(
            f"shoulder, elbow and wrist must have the same shape, got {s.shape}, {e.shape}, {w.shape}"
        )
    yaw = None
    if left_shoulder is not None:
        ls, _ = _frames3(left_shoulder, "left_shoulder")
        yaw = np.atleast_1d(torso_yaw(s, np.broadcast_to(ls, s.shape)))
    _, m = _chain_raw(s, e, w, yaw, upper_arm_m, forearm_m, direction, floor, rotation_if_straight)
    return float(m[0]) if single else m


def skeleton_manipulability(
    shoulder_kinect,
    elbow_kinect,
    wrist_kinect,
    left_shoulder_kinect=None,
    *,
    window=300,
    center=None,
    slope=DEFAULT_SLOPE,
    direction=(0.0, 0.0, 1.0),
    floor=DEFAULT_FLOOR,
    upper_arm_m=None,
    forearm_m=None,
):
    """The whole chain of App. B on a recorded skeleton stream, vectorised over frames.

    Kinect frame -> robot frame (Eq. 1, shoulder of each frame) -> torso frame (if the left
    shoulder is given) -> joint angles -> Jacobian -> Eq. (9) -> sigmoid -> moving average.

    Parameters
    ----------
    shoulder_kinect, elbow_kinect, wrist_kinect : (frames, 3) right-arm Kinect-frame positions, m;
        a frame with any NaN coordinate is a dropout: its values are held from the last valid frame
        (frames before the first valid one take the first valid values) and marked ``held``.
    left_shoulder_kinect : optional (frames, 3), for the torso heading (a NaN marks a dropout too).
    window : moving-average length in frames (App. B: 300).
    center, slope : sigmoid normalisation (:func:`normalize_manipulability`); ``center=None`` is
        :data:`MODEL_CENTER`, the raw m of the paper's medium pose for our arm model.
    direction, floor : Eq. (9) (:func:`directional_manipulability`).
    upper_arm_m, forearm_m : fixed segment lengths, m; default the measured triangle sides.

    Returns
    -------
    pandas DataFrame, one row per frame: ``m_raw`` (rad/m), ``m_norm`` (sigmoid), ``m`` (moving
    average of ``m_norm``, the value the arbitration uses), ``held`` (dropout, value held) and the
    joint angles ``q1``-``q4`` (rad, held likewise).  No NaN.
    """
    import pandas as pd  # noqa: PLC0415

    joints = {"shoulder_kinect": shoulder_kinect, "elbow_kinect": elbow_kinect, "wrist_kinect": wrist_kinect}
    if left_shoulder_kinect is not None:
        joints["left_shoulder_kinect"] = left_shoulder_kinect
    arrs = {k: as_float_array(v, k, ndim=2, finite=False) for k, v in joints.items()}
    shapes = {a.shape for a in arrs.values()}
    if len(shapes) != 1 or next(iter(shapes))[1] != 3:
        raise ValueError(f"the joints must be (frames, 3) arrays of equal shape, got {sorted(shapes)}")
    valid = np.logical_and.reduce([np.isfinite(a).all(1) for a in arrs.values()])
    if not valid.any():
        raise ValueError("no valid skeleton frame: every frame has a NaN (dropout)")
    idx = np.flatnonzero(valid)
    sk = arrs["shoulder_kinect"][idx]
    s = kinect_to_robot(sk, sk)
    e = kinect_to_robot(arrs["elbow_kinect"][idx], sk)
    w = kinect_to_robot(arrs["wrist_kinect"][idx], sk)
    yaw = None
    if left_shoulder_kinect is not None:
        yaw = np.atleast_1d(torso_yaw(s, kinect_to_robot(arrs["left_shoulder_kinect"][idx], sk)))
    q, m_valid = _chain_raw(s, e, w, yaw, upper_arm_m, forearm_m, direction, floor, 0.0)
    # Hold the last valid frame: position in idx of the most recent valid frame at or before each frame.
    last = np.maximum.accumulate(np.where(valid, np.arange(len(valid)), -1))
    src = np.searchsorted(idx, np.where(last < 0, idx[0], last))
    m_raw = m_valid[src]
    m_norm = normalize_manipulability(m_raw, MODEL_CENTER if center is None else center, slope)
    m_norm = np.atleast_1d(m_norm)
    out = pd.DataFrame(
        {
            "frame": np.arange(len(valid)),
            "m_raw": m_raw,
            "m_norm": m_norm,
            "m": moving_average(m_norm, window),
            "held": ~valid,
        }
    )
    for k in range(4):
        out[f"q{k + 1}"] = q[src, k]
    return out


@dataclass(frozen=True)
class ManipulabilitySample:
    """One output of :class:`ManipulabilityEstimator`.

    ``m`` (moving average of the normalised value, what the arbitration uses), ``m_norm``,
    ``m_raw`` (rad/m) and ``held`` (this frame was a dropout; values held).  Before the first valid
    frame all values are ``None`` (not measured).
    """

    m: float | None
    m_norm: float | None
    m_raw: float | None
    held: bool


class ManipulabilityEstimator:
    """Online manipulability from one Kinect frame at a time (paper 2, App. B; 30 Hz).

    Each :meth:`update` takes the Kinect-frame right shoulder, elbow and wrist (and optionally the
    left shoulder) of one frame and returns a :class:`ManipulabilitySample`; a frame with NaN
    (dropout) holds the previous values.  Same numbers as :func:`skeleton_manipulability` frame by
    frame once a valid frame has been seen (before that: ``None``, not measured).

    Parameters are those of :func:`skeleton_manipulability`.
    """

    def __init__(
        self,
        *,
        window=300,
        center=None,
        slope=DEFAULT_SLOPE,
        direction=(0.0, 0.0, 1.0),
        floor=DEFAULT_FLOOR,
        upper_arm_m=None,
        forearm_m=None,
    ):
        self.center = MODEL_CENTER if center is None else float(center)
        self.slope = as_positive_float(slope, "slope")
        self.direction = as_float_array(direction, "direction", ndim=1)
        self.floor = as_positive_float(floor, "floor")
        self.upper_arm_m = None if upper_arm_m is None else as_positive_float(upper_arm_m, "upper_arm_m")
        self.forearm_m = None if forearm_m is None else as_positive_float(forearm_m, "forearm_m")
        self._avg = MovingAverage(window)
        self._last: tuple[float, float] | None = None
        self._q3 = 0.0  # last observed humeral rotation (held while the elbow is straight)
        self.last = ManipulabilitySample(None, None, None, True)

    def update(
        self, shoulder_kinect, elbow_kinect, wrist_kinect, left_shoulder_kinect=None
    ) -> ManipulabilitySample:
        """Process one skeleton frame ((3,) Kinect-frame positions, m; any NaN = dropout)."""
        pts = [np.asarray(p, dtype=float) for p in (shoulder_kinect, elbow_kinect, wrist_kinect)]
        if left_shoulder_kinect is not None:
            pts.append(np.asarray(left_shoulder_kinect, dtype=float))
        if any(p.shape != (3,) for p in pts):
            raise ValueError(f"each joint must be a (3,) position, got {[p.shape for p in pts]}")
        stack = np.stack(pts)
        held = not np.isfinite(stack).all()
        if held:
            if self._last is None:
                self.last = ManipulabilitySample(None, None, None, True)
                return self.last
            m_raw, m_norm = self._last
        else:
            m_raw = self._frame(stack)
            m_norm = 0.5 * (1.0 + math.tanh(0.5 * self.slope * (m_raw - self.center)))
            self._last = (m_raw, m_norm)
        self.last = ManipulabilitySample(self._avg.update(m_norm), m_norm, m_raw, held)
        return self.last

    def _frame(self, stack: np.ndarray) -> float:
        """Raw m of one valid frame; plain-float arithmetic (same numbers as the batch chain)."""
        # Eq. (1) then "minus the shoulder": the translation cancels, only the rotation remains.
        rel = (stack[1:] - stack[0]) @ _R_KINECT.T
        u, wv = rel[0], rel[1]
        d = self.direction / np.linalg.norm(self.direction)
        if len(stack) == 4:
            left = rel[2]
            if math.hypot(left[0], left[1]) < 1e-6:
                raise ValueError(
                    "left and right shoulders coincide horizontally: the torso heading is undefined"
                )
            yaw = math.atan2(-left[0], left[1])
            c, s_ = math.cos(yaw), math.sin(yaw)
            rt = np.array([[c, s_, 0.0], [-s_, c, 0.0], [0.0, 0.0, 1.0]])
            u, wv, d = rt @ u, rt @ wv, rt @ d
        f = wv - u
        lu = math.sqrt(u @ u)
        lf = math.sqrt(f @ f)
        if lu <= 1e-9 or lf <= 1e-9:
            raise ValueError(f"zero-length limb: upper arm {lu:.3g} m, forearm {lf:.3g} m")
        dx, dy, dz = u / lu
        fh = f / lf
        q2 = math.asin(min(1.0, max(-1.0, -dy)))
        q1 = math.atan2(dx, -dz)
        fx, fy, fz = fh
        cx, cy, cz = dy * fz - dz * fy, dz * fx - dx * fz, dx * fy - dy * fx
        q4 = math.atan2(math.sqrt(cx * cx + cy * cy + cz * cz), dx * fx + dy * fy + dz * fz)
        c1, s1, c2, s2 = math.cos(q1), math.sin(q1), math.cos(q2), math.sin(q2)
        ry = np.array([[c1, 0.0, -s1], [0.0, 1.0, 0.0], [s1, 0.0, c1]])
        rx = np.array([[1.0, 0.0, 0.0], [0.0, c2, s2], [0.0, -s2, c2]])
        r12 = ry @ rx
        if q4 > STRAIGHT_TOL:
            g = r12.T @ fh
            self._q3 = math.atan2(g[1], g[0])
        lu = lu if self.upper_arm_m is None else self.upper_arm_m
        lf = lf if self.forearm_m is None else self.forearm_m
        # The columns of _jacobian for one frame, written out (same formulas, no batching overhead).
        c3, s3, c4, s4 = math.cos(self._q3), math.sin(self._q3), math.cos(q4), math.sin(q4)
        local = np.array([[0.0, 0.0, c3 * s4, -s3], [0.0, 0.0, s3 * s4, c3], [1.0, -1.0, -c4, 0.0]])
        cols = r12 @ local  # R12 z, -R12 z, forearm direction, R[:, 1]
        elbow = lu * cols[:, 1]
        wrist = elbow + lf * cols[:, 2]
        axes = np.array([[0.0, -1.0, 0.0], -ry[:, 0], cols[:, 0], -cols[:, 3]])
        lever = np.array([wrist, wrist, wrist, lf * cols[:, 2]])
        J = _cross(axes, lever).T
        uu, sv, _ = np.linalg.svd(J)
        return float(np.sum(np.abs(d @ uu) / np.maximum(sv, self.floor)))

    def reset(self) -> None:
        self._avg.reset()
        self._last = None
        self._q3 = 0.0
        self.last = ManipulabilitySample(None, None, None, True)


#: Raw m (rad/m) of the paper's medium pose (:data:`MMP_Q`) for the default segment lengths: our
#: arm model's counterpart of the paper's 1.0283 (the paper's medium pose "oscillates around 0.5").
MODEL_CENTER = float(directional_manipulability(arm_jacobian(MMP_Q)))
