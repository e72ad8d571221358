"""Paper 2's skeleton chain for one frame, compiled (numba): the streaming estimator's hot path.

:func:`repro.manipulability.chain.kinect_chain_raw` runs the chain of App. B vectorised over a
recording's frames; on one frame its ~200 small numpy calls cost 0.6-1.6 ms, most of the
skeleton's way to a(t) in the live system.  :func:`frame_chain` is the same chain written per
frame (Eq. 1 -> torso frame -> arm-triangle angles -> Jacobian -> Eq. 9 with the floored SVD),
about 11 us; ``tests/test_manipulability.py`` holds it to the batch chain on whole
synthetic sessions (dropouts, straight elbows, a turning torso).  It reports a degenerate frame
by a negative code instead of raising, and the estimator then runs the batch chain, whose
message names what is wrong.  Compiled at the first call in a process and cached next to this
file (see :mod:`repro.emg._kernel`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__: list[str] = []

#: Codes :func:`frame_chain` returns for frames the batch chain refuses.
ZERO_LIMB, COINCIDENT_SHOULDERS = -1.0, -2.0

_C = math.sqrt(2.0) / 2.0  # Eq. (1)'s rotation, as repro.manipulability.kinect._R_KINECT


@njit(cache=True, nogil=True, inline="always")
def _to_robot(p, sk, out):
    """Eq. (1): ``p`` (3,) Kinect-frame point -> robot frame centred on the shoulder ``sk``."""
    out[0] = _C * p[0] - _C * p[2] + (sk[2] - sk[0]) * _C
    out[1] = -_C * p[0] - _C * p[2] + (sk[2] + sk[0]) * _C
    out[2] = p[1] - sk[1]


@njit(cache=True, nogil=True, inline="always")
def _rotations(q0, q1, q2):
    """Ry, R12 = Ry Rx and R = R12 Rz of ``repro.manipulability.arm._rot_parts``, (3, 3) each."""
    c1, s1, c2, s2, c3, s3 = (
        math.cos(q0),
        math.sin(q0),
        math.cos(q1),
        math.sin(q1),
        math.cos(q2),
        math.sin(q2),
    )
    ry = np.array([[c1, 0.0, -s1], [0.0, 1.0, 0.0], [s1, 0.0, c1]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, c2, s2], [0.0, -s2, c2]])
    rz = np.array([[c3, -s3, 0.0], [s3, c3, 0.0], [0.0, 0.0, 1.0]])
    r12 = ry @ rx
    return ry, r12, r12 @ rz


@njit(cache=True, nogil=True, inline="always")
def _angles(eb, wb, straight_tol, q):
    """Arm-triangle angles of ``arm_joint_angles`` (shoulder at the origin) into ``q`` (4,);
    q[2] NaN for a straight elbow.  False for a zero-length limb."""
    f = wb - eb
    lu, lf = math.sqrt(eb @ eb), math.sqrt(f @ f)
    if lu <= 1e-9 or lf <= 1e-9:
        return False
    d, fh = eb / lu, f / lf
    q[1] = math.asin(min(max(-d[1], -1.0), 1.0))
    q[0] = math.atan2(d[0], -d[2])
    cr = np.array([d[1] * fh[2] - d[2] * fh[1], d[2] * fh[0] - d[0] * fh[2], d[0] * fh[1] - d[1] * fh[0]])
    q[3] = math.atan2(math.sqrt(cr @ cr), d @ fh)
    _, r12, _ = _rotations(q[0], q[1], 0.0)
    g = r12.T @ fh
    q[2] = math.atan2(g[1], g[0]) if q[3] > straight_tol else math.nan
    return True


@njit(cache=True, nogil=True, inline="always")
def _cross_into(a, b, jac, k):
    jac[0, k] = a[1] * b[2] - a[2] * b[1]
    jac[1, k] = a[2] * b[0] - a[0] * b[2]
    jac[2, k] = a[0] * b[1] - a[1] * b[0]


@njit(cache=True, nogil=True, inline="always")
def _jacobian(q, lu, lf):
    """(3, 4) wrist Jacobian of ``repro.manipulability.arm._jacobian`` for one frame."""
    ry, r12, r = _rotations(q[0], q[1], q[2])
    elbow = -lu * r12[:, 2]
    fore = np.array([math.sin(q[3]), 0.0, -math.cos(q[3])])
    wrist = elbow + lf * (r @ fore)
    jac = np.empty((3, 4))
    _cross_into(np.array([0.0, -1.0, 0.0]), wrist, jac, 0)
    _cross_into(-ry[:, 0], wrist, jac, 1)
    _cross_into(r12[:, 2], wrist, jac, 2)
    _cross_into(-r[:, 1], wrist - elbow, jac, 3)
    return jac


@njit(cache=True, nogil=True)
def frame_chain(stack, upper_arm_m, forearm_m, direction, floor, rotation_if_straight, straight_tol, q):
    """Raw m (rad/m) of one valid frame and its angles into ``q`` (4,), rad.

    ``stack`` (3 or 4, 3): right shoulder, elbow, wrist (and left shoulder) in the Kinect frame,
    m, finite; ``upper_arm_m`` / ``forearm_m`` fixed lengths or NaN for the measured sides;
    ``direction`` (3,) the task direction; ``floor`` the singular-value floor (Eq. 9);
    ``rotation_if_straight`` the humeral rotation held at a straight elbow.  Returns
    :data:`ZERO_LIMB` or :data:`COINCIDENT_SHOULDERS` for a frame the batch chain refuses.
    """
    s, e, w = np.empty(3), np.empty(3), np.empty(3)
    sk = stack[0]
    _to_robot(stack[0], sk, s)
    _to_robot(stack[1], sk, e)
    _to_robot(stack[2], sk, w)
    eb, wb, db = e - s, w - s, direction.copy()
    if stack.shape[0] == 4:  # into the torso frame: Rz(-yaw), yaw from the two shoulders
        ls = np.empty(3)
        _to_robot(stack[3], sk, ls)
        left = ls - s
        if math.hypot(left[0], left[1]) < 1e-6:
            return COINCIDENT_SHOULDERS
        yaw = math.atan2(-left[0], left[1])
        c, sn = math.cos(yaw), math.sin(yaw)
        rt = np.array([[c, sn, 0.0], [-sn, c, 0.0], [0.0, 0.0, 1.0]])
        eb, wb, db = rt @ eb, rt @ wb, rt @ direction
    if not _angles(eb, wb, straight_tol, q):
        return ZERO_LIMB
    if math.isnan(q[2]):
        q[2] = rotation_if_straight
    lu = math.sqrt(eb @ eb) if math.isnan(upper_arm_m) else upper_arm_m
    f = wb - eb
    lf = math.sqrt(f @ f) if math.isnan(forearm_m) else forearm_m
    u, sv, _ = np.linalg.svd(_jacobian(q, lu, lf))
    dn = db / math.sqrt(db @ db)
    m = 0.0
    for j in range(3):
        comp = abs(u[0, j] * dn[0] + u[1, j] * dn[1] + u[2, j] * dn[2])
        m += comp / max(sv[j] if j < sv.shape[0] else 0.0, floor)
    return m
