"""Paper 2's experiments in closed loop: a simulated person and the iiwa press on a surface together.

Paper 2 (``arbitration``), Sec. II-B, III, Appendix D.  One loop, at the paper's rates:

* EMG at 1500 Hz, processed in blocks of 50 samples per skeleton frame (App. C: "by sending to
  the robot one every 50 samples, we matched the Kinect frequency of 30 Hz"): the person's true
  muscle activation -> synthetic raw EMG (``repro.synthetic.human``) -> streaming linear envelope
  and activation (``repro.emg.envelope``, Eq. 11) -> fatigue model (``repro.fatigue.model``,
  Eq. 10-12) -> f, sent at 30 Hz;
* skeleton at 30 Hz: pose schedule -> Kinect-frame skeleton (``repro.synthetic.human``) ->
  manipulability m (``repro.manipulability``: joint angles, Jacobian, Eq. 9, sigmoid, 300-frame
  moving average);
* arbitration and control at 200 Hz: the FSM (:class:`repro.arbitration.Arbiter`) turns the last
  m and f into a(t); the impedance controller (:mod:`repro.arbitration.control`) turns a(t) into joint torques;
  the person updates their force;
* physics at ``physics_hz`` (default 1200 Hz, a common multiple of 200 and 30 Hz; >= 1 kHz): the
  torques and the person's push are applied before every physics step; the load cell is the sum
  of the contact normal forces between tool and table, read at the end of each control period.

The pose schedule does not depend on the robot, so the 30 Hz skeleton stream and its whole
manipulability chain are computed up front (vectorised, ``repro.manipulability.skeleton_manipulability``)
and read frame by frame in the loop; a frame (and its 50-sample EMG block) is handled at the first
control period at or after its capture time, which is when the FSM would first read it anyway.

**The simulated person (ours; the paper has a real subject).**  They see the desired force
(50 N) and the combined measured force (Appendix D's force feedback) with a reaction delay
``reaction_delay_s`` and close the gap with first-order dynamics (time constant
``time_constant_s``): ``F_h' = (F_h(t - d) + F_d - F_c(t - d) - F_h) / T``, plus slow motor noise
(an Ornstein-Uhlenbeck process, ``force_noise_n`` rms).  They push down on the tool.  Their muscle
activation is their force relative to what the pose allows:
``A = A_rest + engagement * F_h / (F_max * (c0 + (1 - c0) m_pose))`` with ``m_pose`` the pose's
normalised manipulability (noise-free), so a pose of lower manipulability needs more activation
for the same force.  In the fatigue experiment the person does not press: they lift a load
intermittently (activation ``lift_activation`` during each bout).  Optionally (a hypothesis for
Fig. 11, off by default) the push's share of the activation is scaled by
``PersonConfig.effort_adaptation`` each time a high-assistance episode ends.

Experiments (Sec. III) are named :class:`ExperimentConfig` s in :data:`EXPERIMENTS`; run one with
:func:`run_experiment`; results come back as pandas DataFrames in a :class:`ClosedLoopResult`.
"""

from __future__ import annotations

from repro.experiments.closed_loop.config import (
    EXPERIMENTS,
    OPEN_LOOP_HORIZON_S,
    SHARED_FROM_S,
    ExperimentConfig,
    PersonConfig,
    _cycled_schedule,  # noqa: F401 (repro.live's synthetic source follows the same schedule)
    experiment,
    lift_schedule,
)
from repro.experiments.closed_loop.loop import run_experiment
from repro.experiments.closed_loop.person import (
    SimulatedPerson,
    _engagement,  # noqa: F401 (repro.live's synthetic source engages the muscle the same way)
    calibrated_threshold,
    share_activation,
)
from repro.experiments.closed_loop.result import (
    ClosedLoopResult,
    ControlSample,
    steady_states,
)

__all__ = [
    "PersonConfig",
    "ExperimentConfig",
    "EXPERIMENTS",
    "experiment",
    "ClosedLoopResult",
    "SimulatedPerson",
    "ControlSample",
    "run_experiment",
    "steady_states",
    "lift_schedule",
    "OPEN_LOOP_HORIZON_S",
    "SHARED_FROM_S",
    "share_activation",
    "calibrated_threshold",
]
