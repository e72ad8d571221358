"""Our arm model: forward kinematics, joint angles from positions and the wrist Jacobian.

Paper 2 (``arbitration``), Sec. II-C gives no arm model; this one is ours.  Robot/world frame: x
forward, y left, z up, origin at the right shoulder.  Four joints ``q = (flexion, abduction, humeral
rotation, elbow flexion)``, rad::

    R = Ry(-q1) Rx(-q2) Rz(q3)
    elbow = l_u R (0, 0, -1)
    wrist = elbow + l_f R (sin q4, 0, -cos q4)

``q = 0`` is the arm hanging straight down; q1 > 0 raises it forwards, q2 > 0 sideways (to the
right, -y), q3 > 0 is internal rotation, q4 > 0 flexes the elbow (forearm forwards at q = (0, 0,
0, pi/2)).  Two configurations are singular *for this parametrisation*: a straight elbow (q4 = 0:
the humeral rotation q3 no longer moves the wrist and cannot be seen from positions, see
``rotation_if_straight``) and the arm horizontal sideways (q2 = +-pi/2, gimbal lock).
Joint angles from positions follow the arm triangle of Ding & Fang 2013 (the paper's [21]).
"""

from __future__ import annotations

import numpy as np

from repro._checks import as_float_array, as_positive_float
from repro._constraints import LENGTH_M, POSITIONS, Array, Interval, NotANumber, validate_params

_Q = Array((1, 2))

__all__ = [
    "UPPER_ARM_M",
    "FOREARM_M",
    "MMP_Q",
    "LMP_Q",
    "STRAIGHT_TOL",
    "MAX_POSITION_M",
    "arm_positions",
    "arm_joint_angles",
    "arm_jacobian",
]

#: Elbow angle (rad) below which the skeleton chain treats the arm as straight and holds the
#: humeral rotation (unobservable from three positions): several times the elbow-angle noise
#: that a few mm of Kinect position noise cause on a straight arm.
STRAIGHT_TOL = 0.15
#: Largest ``abs(coordinate)`` (m) accepted for a body position: far beyond any camera's range, and small
#: enough that squares and frame changes of positions never overflow.
MAX_POSITION_M = 1e6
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
    # NaN may mark a dropout (finite=False); an infinite or huge coordinate is never a position
    if np.any(np.abs(np.where(np.isnan(arr), 0.0, arr)) > MAX_POSITION_M):
        raise ValueError(
            f"{name} holds an infinite or implausibly large coordinate (|value| > {MAX_POSITION_M:g} m)"
        )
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


@validate_params({"q": _Q, "upper_arm_m": LENGTH_M, "forearm_m": LENGTH_M})
def arm_positions(q, upper_arm_m=UPPER_ARM_M, forearm_m=FOREARM_M) -> tuple[np.ndarray, np.ndarray]:
    """Forward kinematics: elbow and wrist positions relative to the shoulder, m (robot frame).

    Parameters
    ----------
    q : (4,) or (frames, 4) joint angles (flexion, abduction, humeral rotation, elbow), rad.
    upper_arm_m, forearm_m : segment lengths, m (> 0).

    Returns
    -------
    (elbow, wrist), each (3,) or (frames, 3).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import MMP_Q, arm_positions
    >>> elbow, wrist = arm_positions(np.zeros(4))  # arm hanging straight down
    >>> elbow.round(3) + 0.0, wrist.round(3) + 0.0  # + 0.0: no -0.
    (array([ 0. ,  0. , -0.3]), array([ 0.  ,  0.  , -0.55]))
    >>> elbow, wrist = arm_positions(np.array(MMP_Q))  # medium pose: flexed shoulder, 90 deg elbow
    >>> np.round(wrist, 3) + 0.0
    array([0.3 , 0.25, 0.  ])
    """
    lu, lf = _lengths(upper_arm_m, forearm_m)
    qq, single = _joints(q)
    _, r12, r = _rot_parts(qq)
    elbow = -lu * r12[:, :, 2]
    fore = np.stack([np.sin(qq[:, 3]), np.zeros(len(qq)), -np.cos(qq[:, 3])], axis=1)
    wrist = elbow + lf * np.einsum("nij,nj->ni", r, fore)
    return (elbow[0], wrist[0]) if single else (elbow, wrist)


@validate_params(
    {
        "shoulder": POSITIONS,
        "elbow": POSITIONS,
        "wrist": POSITIONS,
        "straight_tol": Interval(float, 0.0, 1.0),
        "rotation_if_straight": [Interval(float, -10.0, 10.0), NotANumber()],
    }
)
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

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import MMP_Q, arm_joint_angles, arm_positions
    >>> elbow, wrist = arm_positions(np.array(MMP_Q))
    >>> q = arm_joint_angles(np.zeros(3), elbow, wrist)
    >>> np.degrees(q).round(1) + 0.0
    array([90.,  0., 90., 90.])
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


@validate_params({"q": _Q, "upper_arm_m": LENGTH_M, "forearm_m": LENGTH_M})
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

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import MMP_Q, arm_jacobian, arm_positions
    >>> q = np.array(MMP_Q)
    >>> J = arm_jacobian(q)
    >>> J.shape
    (3, 4)
    >>> dq = 1e-6 * np.eye(4)[2]  # the elbow column against a finite difference
    >>> fd = (arm_positions(q + dq)[1] - arm_positions(q - dq)[1]) / 2e-6
    >>> bool(np.allclose(J[:, 2], fd, atol=1e-8))
    True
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
