"""The skeleton chain of paper 2, App. B, on whole recordings (vectorised over frames).

Kinect positions of the right shoulder, elbow and wrist (camera frame) -> robot frame (Eq. 1,
:mod:`repro.manipulability.kinect`) -> torso frame (if the left shoulder is given) -> joint angles
(:func:`~repro.manipulability.arm.arm_joint_angles`) -> Jacobian -> Eq. (9) -> sigmoid
(:mod:`repro.manipulability.normalization`) -> 300-sample moving average.

With a near-straight elbow (< :data:`STRAIGHT_TOL`) the chain holds the last observed humeral
rotation (three positions cannot show it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro._checks import as_float_array, as_positive_float
from repro._constraints import Instance, validate_params
from repro.emg.smoothing import moving_average
from repro.manipulability._params import P as _P
from repro.manipulability.arm import (
    FOREARM_M,
    STRAIGHT_TOL,
    UPPER_ARM_M,
    _frames3,
    _jacobian,
    _lengths,
    arm_jacobian,
    arm_joint_angles,
    arm_positions,
)
from repro.manipulability.ellipsoid import (
    DEFAULT_FLOOR,
    DirectionalTerms,
    directional_manipulability,
    directional_terms,
)
from repro.manipulability.kinect import _rotz_t, kinect_to_robot, torso_yaw
from repro.manipulability.normalization import DEFAULT_SLOPE, MODEL_CENTER, normalize_manipulability

__all__ = [
    "kinect_chain_raw",
    "manipulability_from_positions",
    "skeleton_manipulability",
    "PoseChain",
    "pose_chain",
]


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


@validate_params(
    {
        "upper_arm_m": _P["upper_arm_m"],
        "forearm_m": _P["forearm_m"],
        "direction": _P["direction"],
        "floor": _P["floor"],
        "rotation_if_straight": _P["rotation_if_straight"],
        "shoulder_kinect": _P["positions"],
        "elbow_kinect": _P["positions"],
        "wrist_kinect": _P["positions"],
        "left_shoulder_kinect": _P["positions_or_none"],
    }
)
def kinect_chain_raw(
    shoulder_kinect,
    elbow_kinect,
    wrist_kinect,
    left_shoulder_kinect=None,
    *,
    upper_arm_m=None,
    forearm_m=None,
    direction=(0.0, 0.0, 1.0),
    floor=DEFAULT_FLOOR,
    rotation_if_straight=0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Joint angles and raw m of valid Kinect frames: Eq. (1) -> torso frame -> angles -> Eq. (9).

    The one chain that :func:`skeleton_manipulability` (all frames at once) and
    :class:`~repro.manipulability.streaming.ManipulabilityEstimator` (one frame at a time) run.

    Parameters
    ----------
    shoulder_kinect, elbow_kinect, wrist_kinect : (frames, 3) finite Kinect-frame positions, m.
    left_shoulder_kinect : optional (frames, 3), for the torso heading (:func:`torso_yaw`).
    upper_arm_m, forearm_m : fixed segment lengths, m; None = the measured triangle sides.
    direction, floor : Eq. (9) (:func:`directional_manipulability`).
    rotation_if_straight : humeral rotation (rad) held before the first frame that shows it.

    Returns
    -------
    (q, m_raw): (frames, 4) joint angles (rad, the rotation held while the elbow is straight) and
    (frames,) raw m (rad/m).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import kinect_chain_raw
    >>> from repro.synthetic.human import skeleton_stream
    >>> sk = skeleton_stream([("MMP", 2.0)], seed=0, noise_m=0.0, dropout_rate=0.0, tremor_rad=0.0)
    >>> j = sk.joints
    >>> q, m_raw = kinect_chain_raw(j["shoulder_right"], j["elbow_right"], j["wrist_right"], j["shoulder_left"])
    >>> q.shape, m_raw.shape
    ((60, 4), (60,))
    >>> bool(np.allclose(q, sk.q_true, atol=1e-6))
    True
    """
    sk, _ = _frames3(shoulder_kinect, "shoulder_kinect")
    s = kinect_to_robot(sk, sk)
    e = kinect_to_robot(_frames3(elbow_kinect, "elbow_kinect")[0], sk)
    w = kinect_to_robot(_frames3(wrist_kinect, "wrist_kinect")[0], sk)
    if not (s.shape == e.shape == w.shape):
        raise ValueError(f"the joints must have the same shape, got {s.shape}, {e.shape}, {w.shape}")
    yaw = None
    if left_shoulder_kinect is not None:
        ls, _ = _frames3(left_shoulder_kinect, "left_shoulder_kinect")
        yaw = np.atleast_1d(torso_yaw(s, kinect_to_robot(ls, sk)))
    return _chain_raw(s, e, w, yaw, upper_arm_m, forearm_m, direction, floor, rotation_if_straight)


@validate_params(
    {
        "upper_arm_m": _P["upper_arm_m"],
        "forearm_m": _P["forearm_m"],
        "direction": _P["direction"],
        "floor": _P["floor"],
        "rotation_if_straight": _P["rotation_if_straight"],
        "shoulder": _P["positions"],
        "elbow": _P["positions"],
        "wrist": _P["positions"],
        "left_shoulder": _P["positions_or_none"],
    }
)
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

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import MMP_Q, arm_positions, manipulability_from_positions
    >>> elbow, wrist = arm_positions(np.array([MMP_Q, MMP_Q]))
    >>> np.round(manipulability_from_positions(np.zeros((2, 3)), elbow, wrist), 4)
    array([2.5607, 2.5607])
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


def _check_joint_shapes(arrs: dict) -> None:
    """Every joint is (frames, 3) with the frames of ``shoulder_kinect``; errors name the joint."""
    ref = arrs["shoulder_kinect"].shape
    for k, a in arrs.items():
        if a.shape[1] != 3:
            raise ValueError(f"{k} must be a (frames, 3) array of positions, got shape {a.shape}")
        if a.shape != ref:
            raise ValueError(
                f"{k} has shape {a.shape}, shoulder_kinect {ref}: the joints must have equal shapes"
            )


@validate_params(
    {
        "upper_arm_m": _P["upper_arm_m"],
        "forearm_m": _P["forearm_m"],
        "direction": _P["direction"],
        "floor": _P["floor"],
        "window": _P["window"],
        "center": _P["center"],
        "slope": _P["slope"],
        "shoulder_kinect": _P["positions"],
        "elbow_kinect": _P["positions"],
        "wrist_kinect": _P["positions"],
        "left_shoulder_kinect": _P["positions_or_none"],
    }
)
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

    Examples
    --------
    >>> from repro.manipulability import skeleton_manipulability
    >>> from repro.synthetic.human import skeleton_stream
    >>> sk = skeleton_stream([("HMP", 10.0), ("LMP", 10.0)], seed=0)  # 30 Hz, noise and dropouts
    >>> j = sk.joints
    >>> df = skeleton_manipulability(j["shoulder_right"], j["elbow_right"], j["wrist_right"], j["shoulder_left"])
    >>> list(df.columns)
    ['frame', 'm_raw', 'm_norm', 'm', 'held', 'q1', 'q2', 'q3', 'q4']
    >>> print(f"{df.m_norm.iloc[200]:.2f} in HMP, {df.m_norm.iloc[-1]:.2f} in LMP; {df.held.sum()} frames held")
    1.00 in HMP, 0.04 in LMP; 26 frames held
    """
    import pandas as pd  # noqa: PLC0415

    joints = {"shoulder_kinect": shoulder_kinect, "elbow_kinect": elbow_kinect, "wrist_kinect": wrist_kinect}
    if left_shoulder_kinect is not None:
        joints["left_shoulder_kinect"] = left_shoulder_kinect
    arrs = {k: as_float_array(v, k, ndim=2, finite=False) for k, v in joints.items()}
    _check_joint_shapes(arrs)
    valid = np.logical_and.reduce([np.isfinite(a).all(1) for a in arrs.values()])
    if not valid.any():
        raise ValueError("no valid skeleton frame: every frame has a NaN (dropout)")
    idx = np.flatnonzero(valid)
    left = arrs["left_shoulder_kinect"][idx] if left_shoulder_kinect is not None else None
    q, m_valid = kinect_chain_raw(
        arrs["shoulder_kinect"][idx],
        arrs["elbow_kinect"][idx],
        arrs["wrist_kinect"][idx],
        left,
        upper_arm_m=upper_arm_m,
        forearm_m=forearm_m,
        direction=direction,
        floor=floor,
    )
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
class PoseChain:
    """Every step of Fig. 4's chain for one arm pose (:func:`pose_chain`).

    Attributes
    ----------
    name : the pose's name ("" if none was given).
    q_true : (4,) joint angles the positions were made from, rad.
    elbow, wrist : (3,) positions relative to the shoulder, robot frame, m.
    q : (4,) joint angles read back from the three positions (arm triangle), rad.
    jacobian : (3, 4) wrist Jacobian at ``q``, m/rad.
    terms : the floored SVD and the terms of Eq. (9) (:class:`DirectionalTerms`).
    m_raw : raw m, rad/m (Eq. 9).
    m_norm : the sigmoid of ``m_raw`` (our calibration by default).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import MMP_Q, pose_chain
    >>> c = pose_chain(np.array(MMP_Q), name="MMP")
    >>> c.name, c.elbow.shape, c.jacobian.shape, round(c.m_raw, 4), round(c.m_norm, 3)
    ('MMP', (3,), (3, 4), 2.5607, 0.5)
    """

    name: str
    q_true: np.ndarray
    elbow: np.ndarray
    wrist: np.ndarray
    q: np.ndarray
    jacobian: np.ndarray
    terms: DirectionalTerms
    m_raw: float
    m_norm: float

    def frame(self):
        """One row per ellipsoid axis (pandas DataFrame), the numbers Fig. 4 draws, units in names."""
        import pandas as pd  # noqa: PLC0415

        t = self.terms
        rows = {"pose": [self.name] * 3, "axis": [1, 2, 3]}
        for k in range(4):
            rows[f"q{k + 1}_rad"] = [self.q[k]] * 3
        rows["sqrt_sigma_rad_per_m"] = t.sqrt_sigma
        for k, ax in enumerate("xyz"):
            rows[f"u_{ax}"] = t.axes[k]
        rows["term_rad_per_m"] = t.terms
        rows["m_raw_rad_per_m"] = [self.m_raw] * 3
        rows["m_norm"] = [self.m_norm] * 3
        return pd.DataFrame(rows)


@validate_params(
    {
        "direction": _P["direction"],
        "floor": _P["floor"],
        "center": _P["center"],
        "slope": _P["slope"],
        "q": _P["q"],
        "name": Instance(str),
        "rotation_if_straight": [*_P["rotation_if_straight"], None],
        "upper_arm_m": _P["upper_arm_m"][0],
        "forearm_m": _P["forearm_m"][0],
    }
)
def pose_chain(
    q,
    *,
    name="",
    rotation_if_straight=None,
    upper_arm_m=UPPER_ARM_M,
    forearm_m=FOREARM_M,
    direction=(0.0, 0.0, 1.0),
    floor=DEFAULT_FLOOR,
    center=None,
    slope=DEFAULT_SLOPE,
) -> PoseChain:
    """Fig. 4's chain for one pose: joint angles -> positions -> arm triangle -> angles -> Eq. 5-9.

    Parameters
    ----------
    q : (4,) joint angles (flexion, abduction, humeral rotation, elbow), rad.
    name : label kept in the result (e.g. ``"MMP"``).
    rotation_if_straight : humeral rotation (rad) used when the elbow is straight, where three
        positions cannot show it; None = the true one, ``q[2]`` (the skeleton chain holds it from
        the previous frames instead).
    upper_arm_m, forearm_m : segment lengths, m.
    direction, floor : Eq. (9) (:func:`directional_terms`).
    center, slope : sigmoid (:func:`normalize_manipulability`); ``center=None`` is
        :data:`MODEL_CENTER`, our calibration.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import LMP_Q, MMP_Q, pose_chain
    >>> chains = [pose_chain(np.array(q), name=n) for n, q in [("MMP", MMP_Q), ("LMP", LMP_Q)]]
    >>> [(c.name, round(c.m_norm, 3)) for c in chains]
    [('MMP', 0.5), ('LMP', 0.049)]
    >>> bool(np.allclose(pose_chain(np.array(MMP_Q)).q, MMP_Q))
    True
    """
    if not isinstance(name, str):
        raise TypeError(f"name must be a string, got {type(name).__name__}")
    lu, lf = _lengths(upper_arm_m, forearm_m)
    q_true = as_float_array(q, "q", ndim=1)
    if q_true.shape != (4,):
        raise ValueError(f"q must hold 4 joint angles, got shape {q_true.shape}")
    elbow, wrist = arm_positions(q_true, lu, lf)
    rot = q_true[2]
    if rotation_if_straight is not None:
        rot = float(as_float_array(rotation_if_straight, "rotation_if_straight", ndim=0))
    q_back = arm_joint_angles(np.zeros(3), elbow, wrist, rotation_if_straight=rot)
    J = arm_jacobian(q_back, lu, lf)
    terms = directional_terms(J, direction, floor)
    m_raw = float(terms.m)
    m_norm = normalize_manipulability(m_raw, MODEL_CENTER if center is None else center, slope)
    return PoseChain(name, q_true, elbow, wrist, q_back, J, terms, m_raw, m_norm)
