"""Sigmoid normalisation of raw manipulability and its calibration for our arm model (Sec. II-C).

The paper maps raw m to [0, 1] with a sigmoid that is 0.5 at m = 1.0283 (:data:`PAPER_CENTER`)
for *its* arm model, which is not published; it normalises "based on a comparison with known
manipulability poses" and its medium pose "oscillates around m = 0.5".  For our arm model
(:mod:`repro.manipulability.arm`) the centre and slope are therefore a **calibration**, not a
result:

* centre :data:`MODEL_CENTER` = the raw m of the paper's medium pose (:data:`MMP_Q`), 2.56 rad/m,
  so the medium pose normalises to 0.5 *by construction*;
* slope :data:`DEFAULT_SLOPE` = 4 per rad/m, the calibrated slope (3.97) rounded: the one that
  puts the low pose (:data:`LMP_Q`, raw 1.82 rad/m) at 0.05 (:func:`sigmoid_calibration`);
* the high pose (arm hanging straight) has raw m = 1 / floor = 10 rad/m exactly (the floored
  singular value along the arm, :data:`DEFAULT_FLOOR`), which the sigmoid takes to 1.

So the three poses of Sec. III-B landing in the three intervals of the FSM is a consequence of
the calibration; what can fail is the place of every *other* pose (the multi-metric experiment's
poses, poses in between) and how the calibration moves with the floor (:func:`calibration_sweep`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from repro._checks import as_float_array, as_positive_float
from repro._constraints import Array, Boolean, Instance, Interval, NotANumber, Vector, validate_params
from repro.manipulability._params import P as _P
from repro.manipulability.arm import FOREARM_M, LMP_Q, MMP_Q, UPPER_ARM_M, arm_jacobian
from repro.manipulability.ellipsoid import DEFAULT_FLOOR, directional_manipulability

__all__ = [
    "PAPER_CENTER",
    "MODEL_CENTER",
    "DEFAULT_SLOPE",
    "normalize_manipulability",
    "SigmoidCalibration",
    "sigmoid_calibration",
    "calibration_sweep",
]

#: Raw m at which the paper's sigmoid gives 0.5 (Sec. II-C), for the paper's own arm model.
PAPER_CENTER = 1.0283
#: Raw m (rad/m) of the paper's medium pose (:data:`MMP_Q`) for our arm model with the default
#: segment lengths and floor: the calibrated centre, our counterpart of the paper's 1.0283.
MODEL_CENTER = float(directional_manipulability(arm_jacobian(MMP_Q)))
#: Slope of the sigmoid per rad/m of raw m (the paper gives none): the calibrated 3.97 of
#: :func:`sigmoid_calibration` rounded, which maps the low pose to 0.05 (0.049).
DEFAULT_SLOPE = 4.0


@validate_params(
    {
        "slope": _P["slope"],
        "m": [Array((0, 1, 2), allow_nan=True), Interval(float, -1e150, 1e150), NotANumber()],
        "center": _P["center"][0],
    }
)
def normalize_manipulability(m, center=PAPER_CENTER, slope=DEFAULT_SLOPE):
    """Sigmoid normalisation of raw m to [0, 1]: ``1 / (1 + exp(-slope (m - center)))`` (Sec. II-C).

    Parameters
    ----------
    m : raw manipulability, rad/m, scalar or array.
    center : raw m mapped to 0.5, rad/m (paper: 1.0283; our calibration: :data:`MODEL_CENTER`).
    slope : steepness per rad/m of raw m (the paper gives none; default :data:`DEFAULT_SLOPE`).

    Returns
    -------
    float or array shaped like ``m``, in [0, 1].

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import PAPER_CENTER, normalize_manipulability
    >>> normalize_manipulability(np.array([0.0, PAPER_CENTER, 2.0])).round(3)
    array([0.016, 0.5  , 0.98 ])
    """
    arr = as_float_array(m, "m", min_samples=1 if np.ndim(m) else 0)
    center = float(as_float_array(center, "center", ndim=0))
    slope = as_positive_float(slope, "slope")
    out = 0.5 * (1.0 + np.tanh(0.5 * slope * (arr - center)))  # the logistic, overflow-free
    return float(out) if out.ndim == 0 else out


@dataclass(frozen=True)
class SigmoidCalibration:
    """Centre and slope of the sigmoid calibrated on two poses (:func:`sigmoid_calibration`).

    Attributes
    ----------
    center : raw m of the medium pose, rad/m (normalised to 0.5).
    slope : per rad/m, puts the low pose at ``low_value``.
    m_medium, m_low : raw m of the two calibration poses, rad/m.
    low_value : normalised value given to the low pose.
    floor : singular-value floor used for the raw m, m/rad.

    Examples
    --------
    >>> from repro.manipulability import sigmoid_calibration
    >>> cal = sigmoid_calibration()
    >>> print(f"center {cal.center:.4f} rad/m (m of the medium pose), slope {cal.slope:.3f}, floor {cal.floor}")
    center 2.5607 rad/m (m of the medium pose), slope 3.965, floor 0.1
    """

    center: float
    slope: float
    m_medium: float
    m_low: float
    low_value: float
    floor: float


def _raw_m(q, floor, upper_arm_m, forearm_m) -> float:
    return float(directional_manipulability(arm_jacobian(q, upper_arm_m, forearm_m), floor=floor))


@validate_params(
    {
        "floor": _P["floor"],
        "medium_q": Vector(4, -10.0, 10.0),
        "low_q": Vector(4, -10.0, 10.0),
        "low_value": Interval(float, 0.0, 1.0, closed="neither"),
        "upper_arm_m": _P["upper_arm_m"][0],
        "forearm_m": _P["forearm_m"][0],
    }
)
def sigmoid_calibration(
    medium_q=MMP_Q,
    low_q=LMP_Q,
    *,
    low_value=0.05,
    floor=DEFAULT_FLOOR,
    upper_arm_m=UPPER_ARM_M,
    forearm_m=FOREARM_M,
) -> SigmoidCalibration:
    """Calibrate the sigmoid on our arm model: medium pose -> 0.5, low pose -> ``low_value``.

    ``center = m(medium)``, ``slope = ln((1 - low_value) / low_value) / (m(medium) - m(low))``
    (the paper's sigmoid of Sec. II-C; its centre 1.0283 belongs to the paper's unpublished model).

    Parameters
    ----------
    medium_q, low_q : (4,) joint angles of the medium and low poses, rad (default the paper's
        Sec. III-B poses, :data:`MMP_Q`, :data:`LMP_Q`).
    low_value : normalised value of the low pose, in (0, 0.5).
    floor : singular-value floor of Eq. (9), m/rad.
    upper_arm_m, forearm_m : segment lengths, m.

    Examples
    --------
    >>> from repro.manipulability import normalize_manipulability, sigmoid_calibration
    >>> cal = sigmoid_calibration(low_value=0.05, floor=0.1)
    >>> round(float(normalize_manipulability(cal.m_medium, cal.center, cal.slope)), 3)
    0.5
    >>> round(float(normalize_manipulability(cal.m_low, cal.center, cal.slope)), 3)
    0.05
    """
    low_value = as_positive_float(low_value, "low_value")
    if not low_value < 0.5:
        raise ValueError(f"low_value must lie in (0, 0.5), got {low_value!r}")
    floor = as_positive_float(floor, "floor")
    m_med = _raw_m(medium_q, floor, upper_arm_m, forearm_m)
    m_low = _raw_m(low_q, floor, upper_arm_m, forearm_m)
    if not m_med > m_low:
        raise ValueError(
            f"the medium pose (m = {m_med:.4g}) must have a larger raw m than the low pose "
            f"(m = {m_low:.4g}) for a rising sigmoid"
        )
    slope = math.log((1.0 - low_value) / low_value) / (m_med - m_low)
    return SigmoidCalibration(m_med, slope, m_med, m_low, low_value, floor)


def _pose_angles(poses) -> dict:
    if not isinstance(poses, Mapping) or not poses:
        raise TypeError("poses must be a non-empty mapping name -> joint angles (4,) or a pose with .q")
    out = {}
    for name, pose in poses.items():
        q = as_float_array(getattr(pose, "q", pose), f"poses[{name!r}]", ndim=1)
        if q.shape != (4,):
            raise ValueError(f"poses[{name!r}] must hold 4 joint angles, got shape {q.shape}")
        out[str(name)] = q
    return out


@validate_params(
    {
        "poses": Instance(Mapping, example=lambda: {"MMP": MMP_Q}),
        "floors": Vector(None, 0.0, 1e6),
        "slopes": [Vector(None, 0.0, 1e6), None],
        "recalibrate": Boolean(),
        "low_value": Interval(float, 0.0, 1.0, closed="neither"),
    }
)
def calibration_sweep(poses, floors=(DEFAULT_FLOOR,), slopes=None, *, recalibrate=True, low_value=0.05):
    """Normalised m of each pose as the singular-value floor and the slope move.

    For each floor the sigmoid is either re-calibrated (:func:`sigmoid_calibration` at that floor)
    or kept at the default calibration (:data:`MODEL_CENTER`, :data:`DEFAULT_SLOPE`); ``slopes``
    overrides the slope.  The torso's heading does not enter: a rotation about z leaves m along z
    unchanged.

    Parameters
    ----------
    poses : mapping name -> (4,) joint angles (rad) or an object with ``.q`` (e.g.
        :data:`repro.synthetic.human.POSES`).
    floors : singular-value floors, m/rad (> 0).
    slopes : sigmoid slopes per rad/m, or None for the calibration's own slope.
    recalibrate : re-calibrate centre and slope at each floor (True) or keep the defaults (False).
    low_value : the low pose's normalised value for the calibration.

    Returns
    -------
    pandas DataFrame, one row per floor x slope x pose: ``floor``, ``slope``, ``center``,
    ``pose``, ``m_raw`` (rad/m), ``m_norm``.

    Examples
    --------
    >>> from repro.manipulability import LMP_Q, MMP_Q, calibration_sweep
    >>> df = calibration_sweep({"MMP": MMP_Q, "LMP": LMP_Q}, floors=(0.05, 0.3), recalibrate=False)
    >>> print(df[["floor", "pose", "m_norm"]].round(3).to_string(index=False))
     floor pose  m_norm
      0.05  MMP   0.500
      0.05  LMP   0.049
      0.30  MMP   0.500
      0.30  LMP   0.049
    """
    import pandas as pd  # noqa: PLC0415

    angles = _pose_angles(poses)
    floor_list = [as_positive_float(f, "floors") for f in np.atleast_1d(as_float_array(floors, "floors"))]
    slope_list = None
    if slopes is not None:
        slope_list = [as_positive_float(s, "slopes") for s in np.atleast_1d(as_float_array(slopes, "slopes"))]
    rows = []
    for floor in floor_list:
        if recalibrate:
            cal = sigmoid_calibration(low_value=low_value, floor=floor)
            center, own_slope = cal.center, cal.slope
        else:
            center, own_slope = MODEL_CENTER, DEFAULT_SLOPE
        raw = {name: _raw_m(q, floor, UPPER_ARM_M, FOREARM_M) for name, q in angles.items()}
        for slope in slope_list or [own_slope]:
            for name, m in raw.items():
                norm = normalize_manipulability(m, center, slope)
                rows.append(dict(floor=floor, slope=slope, center=center, pose=name, m_raw=m, m_norm=norm))
    return pd.DataFrame(rows)
