"""Human arm force manipulability from a skeleton (paper 2, Sec. II-C, Eq. 5-9, Appendix B).

The chain of paper 2's Fig. 4, one module per part:

* :mod:`~repro.manipulability.arm` -- our arm model (the paper gives none): forward kinematics,
  joint angles from shoulder/elbow/wrist positions (arm triangle, Ding & Fang [21]), the wrist
  Jacobian; the poses :data:`MMP_Q`, :data:`LMP_Q`;
* :mod:`~repro.manipulability.ellipsoid` -- the force manipulability ellipsoid ``(J J^T)^-1 = U S
  V*`` (Eq. 5-8) and its projection on the task direction (Eq. 9), with floored singular values;
* :mod:`~repro.manipulability.normalization` -- the sigmoid (Sec. II-C) and its calibration for
  our arm model (centre = the medium pose's raw m, slope putting the low pose at 0.05);
* :mod:`~repro.manipulability.kinect` -- Kinect camera frame -> robot frame (App. B, Eq. 1) and
  the torso's heading;
* :mod:`~repro.manipulability.chain` -- the whole chain on recordings, vectorised over frames
  (:func:`skeleton_manipulability`), and on one pose (:func:`pose_chain`, Fig. 4);
* :mod:`~repro.manipulability.streaming` -- the same chain one frame at a time
  (:class:`ManipulabilityEstimator`).

The 300-sample moving average of App. B is the generic :func:`repro.emg.smoothing.moving_average`
(re-exported here).  Everything public is importable from ``repro.manipulability``.
"""

from repro.emg.smoothing import MovingAverage, moving_average
from repro.manipulability.arm import *  # noqa: F403
from repro.manipulability.arm import __all__ as _arm_all
from repro.manipulability.chain import *  # noqa: F403
from repro.manipulability.chain import __all__ as _chain_all
from repro.manipulability.ellipsoid import *  # noqa: F403
from repro.manipulability.ellipsoid import __all__ as _ellipsoid_all
from repro.manipulability.kinect import *  # noqa: F403
from repro.manipulability.kinect import __all__ as _kinect_all
from repro.manipulability.normalization import *  # noqa: F403
from repro.manipulability.normalization import __all__ as _normalization_all
from repro.manipulability.streaming import *  # noqa: F403
from repro.manipulability.streaming import __all__ as _streaming_all

__all__ = [
    *_arm_all,
    *_ellipsoid_all,
    *_normalization_all,
    *_kinect_all,
    *_chain_all,
    *_streaming_all,
    "moving_average",
    "MovingAverage",
]
