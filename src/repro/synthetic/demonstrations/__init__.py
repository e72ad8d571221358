"""Synthetic demonstrations of paper 1's teaching task (Sec. 5.2): 30 trials of Baxter's 7 right-arm
joint angles, degraded by the demonstrator's latent fatigue, with the clean reference as the truth.

Model (the paper gives none; ours, documented here once)
---------------------------------------------------------
* **Clean reference** (the paper's "desirable condition where little fatigue exists"):
  :func:`reference_path` builds a smooth pen-tip path rest -> A -> (around O) -> B -> (around O) ->
  C -> (over O) -> rest in the :class:`~repro.sim.scene.TaskScene`.  Each move between two stops
  (rest, A, B, C) is a cubic spline through via points (lift, arcs at the circles' ring radius
  around O at hover height, descent), traversed with a minimum-jerk time law along its arc length
  (zero velocity and acceleration at every stop); the pen dwells 0.4 s on each circle and 0.5 s on
  the rest place.  Its duration is the session's unfatigued one (``base_duration_s``, 20 s).
  The reference is solved by IK once (Baxter, pen pointing straight down, tip error < 0.1 mm;
  the redundancy resolved by a settled null-space pull to the rest pose, whose W3 entry turns by
  0.3 sin(2 pi t / T) rad -- the demonstrator turning the gripper about the pen, which leaves
  the tip in place) and cached per (scene, pen offset, duration, rate).
* **Trial i** with latent fatigue ``F_i`` and duration ``T_i`` (from the shared
  :class:`~repro.synthetic.session.TeachingSession`; every draw from ``session.rng("demo", i)``):

  - *timing*: sample ``k`` at ``t = k / fs`` shows the reference at phase
    ``phi(u) = u + sum_{m=1..3} a_m sin(pi m u) / (pi m)``, ``u = t / T_i``, with
    ``a_m ~ N(0, warp_sd(F_i))``, ``warp_sd = warp[0] + warp[1] * F_i`` (sum of ``abs(a_m)`` capped at
    0.6 so time never runs backwards): slower (``T_i``) and more unevenly paced when tired;
  - *path deviation*: a smooth (0.35 s Gaussian-filtered) random offset of RMS
    ``d_i = deviation[0] + deviation[1] * F_i`` (m): horizontally, vanishing at the rest place
    and reduced to 30 % where the pen touches (circles); vertically, the tip moves by
    ``g' * (exp(d_i / h * z) - 1)`` with ``g`` the height above the surface below, ``h`` the
    hover height, ``g' = (g^-4 + h^-4)^(-1/4)`` (a soft min(g, h)) and ``z`` the smooth unit
    noise, so a tired pen hovers higher or lower but never goes through the table or O's top;
  - *tremor*: 8-12 Hz band-limited noise (4th-order Butterworth, zero phase) of RMS
    ``tremor[0] + tremor[1] * F_i`` (m) per axis, faded out horizontally at the rest place and
    vertically as ``g / hypot(g, 4 * rms)`` near surfaces;
  - *wrist turn*: a smooth extra turn of W3 about the pen, RMS ``twist[0] + twist[1] * F_i``
    (rad), zero at the rest place;
  - offsets map to joint space through the reference's 5-row pseudo-inverse (tip position with
    the pen axis held), ``dq = J^+ [dx; 0]``, followed by one exact Newton correction on the tip so
    each trial's tip follows ``reference(phi) + deviation + tremor`` to well under 1 mm; the
    recorded tip path is the exact forward kinematics (kinematic replay) of the joints.

Why this design: IK is the cost, so it runs once per reference (~1000 samples); the 30 fatigued
trials are derived in joint space (vectorised interpolation, one Newton step) and stay
kinematically consistent.  Generating a 30-trial session (~35 000 samples) takes ~6.5 s on the
2-core reference machine, the reference IK included (``benchmarks/bench_baxter.py``).

Public API (stable; used by ``repro.experiments.fatigue_learning`` and the notebooks)
----------------------------------------------------------------
``make_demonstrations(session, fs=50.0, ...) -> Demonstrations`` (frozen dataclass):

``fs``; ``joint_names`` (URDF names) and ``paper_joint_names`` (S0 ... W3); per trial (lists
of n_trials arrays): ``joints`` (samples_i, 7) rad, ``times`` (samples_i,) s from 0, ``tip``
(samples_i, 3) m, ``phase_s`` (samples_i,) the reference time each sample shows (truth of the time
warp), ``deviation`` and ``tremor`` (samples_i, 3) m (truth of the two offsets), ``systematic``
(samples_i, 3) m (truth of the systematic error, zeros when off); per session:
``fatigue`` (n_trials,), ``durations_s``, ``tremor_rms_m``, ``deviation_rms_m`` (truth amplitudes);
``reference_joints`` (samples, 7), ``reference_tip`` (samples, 3), ``reference_times`` (samples,),
``reference_events`` (DataFrame: event, time_s -- the pokes and rest dwells); ``scene``,
``pen_offset``, ``seed``, ``params`` (the generator's settings and per-trial W3 turn RMS).

To check a learned joint trajectory on the robot: ``Baxter.replay`` (the tip path),
``repro.sim.scene.poke_errors`` (poke errors for A, B, C in order) and ``Baxter.obstacle_clearance``
(obstacle and table clearance).  Measurements used by the tests:
:func:`tremor_band_power` (8-12 Hz Welch power) and :func:`path_deviation` (distance to the
reference path, time-free).

Modules: :mod:`~repro.synthetic.demonstrations.reference` (the clean reference path and its IK),
:mod:`~repro.synthetic.demonstrations.trials` (the session's demonstrations) and
:mod:`~repro.synthetic.demonstrations.measures` (tremor power, path deviation); every name is
re-exported here.
"""

from repro.synthetic.demonstrations.measures import TREMOR_BAND_HZ, path_deviation, tremor_band_power
from repro.synthetic.demonstrations.reference import ReferencePath, reference_joint_path, reference_path
from repro.synthetic.demonstrations.trials import SAG_M, UNDERSHOOT_M, Demonstrations, make_demonstrations

__all__ = [
    "Demonstrations",
    "ReferencePath",
    "make_demonstrations",
    "reference_path",
    "reference_joint_path",
    "tremor_band_power",
    "path_deviation",
    "TREMOR_BAND_HZ",
    "SAG_M",
    "UNDERSHOOT_M",
]
