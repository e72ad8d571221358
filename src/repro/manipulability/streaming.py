"""Online manipulability, one Kinect frame at a time (paper 2, App. B; 30 Hz)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from repro._checks import as_float_array, as_positive_float
from repro._constraints import POSITION, declare_params, trusted, validate_params
from repro.emg.smoothing import MovingAverage
from repro.manipulability._params import P as _P
from repro.manipulability.arm import STRAIGHT_TOL
from repro.manipulability.chain import kinect_chain_raw
from repro.manipulability.ellipsoid import DEFAULT_FLOOR
from repro.manipulability.normalization import DEFAULT_SLOPE, MODEL_CENTER, normalize_manipulability

__all__ = ["ManipulabilitySample", "ManipulabilityEstimator"]


_FRAME = None


def _frame_kernel():
    """:func:`repro.manipulability._frame.frame_chain`, imported at the first frame."""
    global _FRAME
    if _FRAME is None:
        from repro.manipulability._frame import frame_chain  # noqa: PLC0415 -- numba stays out of import repro

        _FRAME = frame_chain
    return _FRAME


@dataclass(frozen=True)
class ManipulabilitySample:
    """One output of :class:`ManipulabilityEstimator`.

    ``m`` (moving average of the normalised value, what the arbitration uses), ``m_norm``,
    ``m_raw`` (rad/m) and ``held`` (this frame was a dropout; values held).  Before the first valid
    frame all values are ``None`` (not measured).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import ManipulabilityEstimator
    >>> est = ManipulabilityEstimator(window=3)
    >>> est.update([np.nan] * 3, [np.nan] * 3, [np.nan] * 3)  # a dropout before any valid frame
    ManipulabilitySample(m=None, m_norm=None, m_raw=None, held=True)
    """

    m: float | None
    m_norm: float | None
    m_raw: float | None
    held: bool


class ManipulabilityEstimator:
    """Online manipulability from one Kinect frame at a time (paper 2, App. B; 30 Hz).

    Each :meth:`update` takes the Kinect-frame right shoulder, elbow and wrist (and optionally the
    left shoulder) of one frame and returns a :class:`ManipulabilitySample`; a frame with NaN
    (dropout) holds the previous values.  It runs the batch chain's own code on each frame
    (:func:`~repro.manipulability.chain.kinect_chain_raw`), carrying the held humeral rotation from
    frame to frame, so its numbers are those of :func:`skeleton_manipulability` frame by frame once
    a valid frame has been seen (before that: ``None``, not measured).

    Parameters are those of :func:`skeleton_manipulability`: ``window`` (frames), ``center``,
    ``slope`` (sigmoid; ``center=None`` is :data:`MODEL_CENTER`), ``direction``, ``floor`` (m/rad),
    ``upper_arm_m``, ``forearm_m`` (m; None = measured).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import ManipulabilityEstimator, skeleton_manipulability
    >>> from repro.synthetic.human import skeleton_stream
    >>> sk = skeleton_stream([("MMP", 3.0), ("LMP", 3.0)], seed=1)
    >>> j = sk.joints
    >>> est = ManipulabilityEstimator(window=30)
    >>> frames = zip(j["shoulder_right"], j["elbow_right"], j["wrist_right"])
    >>> online = [est.update(s, e, w) for s, e, w in frames]
    >>> batch = skeleton_manipulability(j["shoulder_right"], j["elbow_right"], j["wrist_right"], window=30)
    >>> valid = [k for k, s in enumerate(online) if s.m is not None]
    >>> bool(np.allclose([online[k].m for k in valid], batch.m.to_numpy()[valid]))
    True
    """

    @validate_params(
        {
            "window": _P["window"],
            "center": _P["center"],
            "slope": _P["slope"],
            "direction": _P["direction"],
            "floor": _P["floor"],
            "upper_arm_m": _P["upper_arm_m"],
            "forearm_m": _P["forearm_m"],
        }
    )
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
        self.center = MODEL_CENTER if center is None else float(as_float_array(center, "center", ndim=0))
        self.slope = as_positive_float(slope, "slope")
        self.direction = as_float_array(direction, "direction", ndim=1)
        self.floor = as_positive_float(floor, "floor")
        self.upper_arm_m = None if upper_arm_m is None else as_positive_float(upper_arm_m, "upper_arm_m")
        self.forearm_m = None if forearm_m is None else as_positive_float(forearm_m, "forearm_m")
        # the compiled frame chain's form of the settings: NaN = the measured triangle side
        self._upper = math.nan if self.upper_arm_m is None else self.upper_arm_m
        self._fore = math.nan if self.forearm_m is None else self.forearm_m
        self._avg = MovingAverage(window)
        self._last: tuple[float, float] | None = None
        self._q3 = 0.0  # last observed humeral rotation (held while the elbow is straight)
        self.last = ManipulabilitySample(None, None, None, True)

    @declare_params(
        {
            "shoulder_kinect": POSITION,
            "elbow_kinect": POSITION,
            "wrist_kinect": POSITION,
            "left_shoulder_kinect": [POSITION, None],
        }
    )
    def update(
        self, shoulder_kinect, elbow_kinect, wrist_kinect, left_shoulder_kinect=None
    ) -> ManipulabilitySample:
        """Process one skeleton frame; returns its :class:`ManipulabilitySample`.

        Parameters
        ----------
        shoulder_kinect, elbow_kinect, wrist_kinect : (3,) right-arm Kinect-frame positions, m;
            any NaN marks a dropout (the previous values are held).
        left_shoulder_kinect : optional (3,), for the torso heading.
        """
        names = ("shoulder_kinect", "elbow_kinect", "wrist_kinect", "left_shoulder_kinect")
        joints = (shoulder_kinect, elbow_kinect, wrist_kinect, left_shoulder_kinect)
        pts = [as_float_array(p, n, finite=False) for n, p in zip(names, joints) if p is not None]
        for name, pt in zip(names, pts):
            if pt.shape != (3,):
                raise ValueError(
                    f"ManipulabilityEstimator.update: {name} must be a (3,) position, got shape {pt.shape}"
                )
        stack = np.stack(pts)
        if np.isinf(stack).any():
            raise ValueError("a joint position is infinite (a dropout is NaN)")
        held = not np.isfinite(stack).all()
        if held:
            if self._last is None:
                self.last = ManipulabilitySample(None, None, None, True)
                return self.last
            m_raw, m_norm = self._last
        else:
            m_raw = self._frame(stack)
            with trusted():  # the settings were checked by the constructor
                m_norm = normalize_manipulability(m_raw, self.center, self.slope)
            self._last = (m_raw, m_norm)
        self.last = ManipulabilitySample(self._avg.update(m_norm), m_norm, m_raw, held)
        return self.last

    def _frame(self, stack: np.ndarray) -> float:
        """Raw m of one valid frame; advances the held rotation.

        The chain of :func:`repro.manipulability.chain.kinect_chain_raw`, per frame and compiled
        (:func:`repro.manipulability._frame.frame_chain`, about 10 us where the batch chain on one
        frame takes 0.6 ms; tested equal to it).  A frame that chain refuses (a zero-length limb,
        coinciding shoulders) goes through the batch chain, whose error names the problem."""
        q = np.empty(4)
        m = _frame_kernel()(
            stack, self._upper, self._fore, self.direction, self.floor, self._q3, STRAIGHT_TOL, q
        )
        if m < 0.0:
            with trusted():  # update checked the frame, the constructor the settings
                q2, m2 = kinect_chain_raw(
                    stack[0:1],
                    stack[1:2],
                    stack[2:3],
                    stack[3:4] if len(stack) == 4 else None,
                    upper_arm_m=self.upper_arm_m,
                    forearm_m=self.forearm_m,
                    direction=self.direction,
                    floor=self.floor,
                    rotation_if_straight=self._q3,
                )
            q, m = q2[0], float(m2[0])
        self._q3 = float(q[2])
        return float(m)

    def reset(self) -> None:
        """Forget every frame (as after construction)."""
        self._avg.reset()
        self._last = None
        self._q3 = 0.0
        self.last = ManipulabilitySample(None, None, None, True)
