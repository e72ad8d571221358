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

Modules: :mod:`~repro.synthetic.human.muscles` (presets), :mod:`~repro.synthetic.human.skeleton`
(poses, skeleton stream), :mod:`~repro.synthetic.human.emg` (raw EMG, activation profiles),
:mod:`~repro.synthetic.human.calibration` (App. C.3's sessions) and
:mod:`~repro.synthetic.human.dataset` (``make data``'s files); every name is re-exported here.
"""

from __future__ import annotations

from repro.synthetic.human.calibration import EnduranceSession, MvcSession, endurance_session, mvc_session
from repro.synthetic.human.dataset import write_cache
from repro.synthetic.human.emg import EmgRecording, hold_profile, synthesize_emg
from repro.synthetic.human.muscles import MUSCLES, RECOVERY_RATES, MusclePreset, muscle_preset
from repro.synthetic.human.skeleton import (
    BONES,
    KINECT_SHOULDER,
    POSES,
    Pose,
    SkeletonStream,
    pose,
    skeleton_stream,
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
    "BONES",
]
