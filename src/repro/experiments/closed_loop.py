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

import dataclasses
import math
import numbers
import time
from collections import deque
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
import pandas as pd

from repro._checks import as_int, as_positive_float, check_nonnegative_fields
from repro.arbitration import Arbiter
from repro.arbitration.control import ImpedanceGains

__all__ = [
    "PersonConfig",
    "ExperimentConfig",
    "EXPERIMENTS",
    "experiment",
    "ClosedLoopResult",
    "SimulatedPerson",
    "ControlSample",
    "ControlRecorder",
    "run_experiment",
    "steady_states",
    "lift_schedule",
    "HIGH_ASSISTANCE",
    "OPEN_LOOP_HORIZON_S",
    "SHARED_FROM_S",
    "share_activation",
    "calibrated_threshold",
]

#: The FSM's maximum-assistance level (Sec. II-A): the robot takes 90 % of the force.
HIGH_ASSISTANCE = 0.9

#: Runs of at least :data:`SHARED_FROM_S` s draw their open-loop streams (skeleton, EMG carrier)
#: on a horizon of at least :data:`OPEN_LOOP_HORIZON_S` s and cut them to the run.  The loop is
#: causal, so such a run's first T seconds are then the T-second run number for number (a 180 s
#: run is the first 180 s of a 360 s one): runs of one experiment that differ only in duration can
#: share one simulation (:meth:`ClosedLoopResult.first`).  Shorter runs (quick runs, tests) draw
#: only what they use.
OPEN_LOOP_HORIZON_S = 600.0
SHARED_FROM_S = 30.0


@dataclass(frozen=True)
class PersonConfig:
    """The simulated person (see the module docstring).  SI units.

    reaction_delay_s : visual-motor delay before the person reacts to the force display, s.
    time_constant_s : first-order time constant of their force adjustment, s.
    force_noise_n : rms of their motor noise, N; ``noise_time_constant_s`` its correlation time, s.
    max_force_n : force their arm produces at full activation in a pose of normalised
        manipulability 1, N; ``capacity_floor`` the fraction left at manipulability 0.
    rest_activation : activation of the muscle while holding a pose without effort (fraction of MVC).
    lift_activation : activation while lifting the load (fatigue experiment), fraction of MVC.
    effort_adaptation : factor in (0, 1] on the person's activation per newton after each
        high-assistance episode (the robot's level leaving 0.9): a person who learns to press with
        less effort after each rest.  1 (the default) is the unchanging person of the figures; the
        Fig. 11 hypothesis (a) uses 0.6.  Ours: the paper does not model the person.
    """

    reaction_delay_s: float = 0.25
    time_constant_s: float = 0.4
    force_noise_n: float = 0.8
    noise_time_constant_s: float = 0.5
    max_force_n: float = 400.0
    capacity_floor: float = 0.3
    rest_activation: float = 0.01
    lift_activation: float = 0.45
    effort_adaptation: float = 1.0

    def __post_init__(self):
        check_nonnegative_fields(self, [f.name for f in dataclasses.fields(self)])
        if not 0.0 < self.effort_adaptation <= 1.0:
            raise ValueError(f"effort_adaptation must lie in (0, 1], got {self.effort_adaptation!r}")
        for name in ("time_constant_s", "noise_time_constant_s", "max_force_n"):
            if getattr(self, name) <= 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("capacity_floor", "rest_activation", "lift_activation"):
            if getattr(self, name) > 1:
                raise ValueError(f"{name} must lie in [0, 1], got {getattr(self, name)!r}")


@dataclass(frozen=True)
class ExperimentConfig:
    """One experiment of Sec. III.

    Parameters
    ----------
    name : label.
    duration_s : simulated time, s.
    poses : ((pose name, seconds), ...) cycled until ``duration_s``; pose names are those of
        ``repro.synthetic.human.POSES`` (Sec. III-B: ``"HMP"``, ``"MMP"``, ``"LMP"``; Sec. III-D:
        ``"D_LMP"``, ``"D_MMP"``, ``"D_MMP_SIDEWAYS"``, ``"D_HMP"``).
    muscle : muscle whose EMG drives the fatigue model (``repro.synthetic.human`` names), or None.
    mvc, t_end_s : the fatigue model's calibration (MVC of Eq. 11 in mV, T_end of Eq. 12 in s);
        None takes the muscle's preset.
    recovery_rate : R of Eq. (10).
    use_manipulability, use_fatigue : which metrics the FSM receives (the other is "not measured").
    human_pushes : whether the person presses on the tool (multi-metric experiments) or not.
    lifts : ((start s, duration s), ...) load-lifting bouts (fatigue experiment), cycled with
        period ``lift_period_s`` (0: not cycled).
    desired_force_n : the task force, N (paper: 50).
    physics_hz, control_hz, skeleton_hz, emg_hz : rates, Hz.  control and skeleton rates must
        divide the physics rate, and the EMG rate must be a multiple of the skeleton rate (EMG is
        processed in blocks of emg_hz / skeleton_hz samples per frame, 50 in the paper).
    gains, person : :class:`repro.arbitration.control.ImpedanceGains`, :class:`PersonConfig`.
    activation_threshold : A_th of Eq. (10).
    """

    name: str
    duration_s: float
    poses: tuple = (("HMP", 1e9),)
    muscle: str | None = None
    mvc: float | None = None
    t_end_s: float | None = None
    recovery_rate: float = 0.1
    use_manipulability: bool = True
    use_fatigue: bool = True
    human_pushes: bool = True
    lifts: tuple = ()
    lift_period_s: float = 0.0
    desired_force_n: float = 50.0
    physics_hz: float = 1200.0
    control_hz: float = 200.0
    skeleton_hz: float = 30.0
    emg_hz: float = 1500.0
    gains: ImpedanceGains = field(default_factory=ImpedanceGains)
    person: PersonConfig = field(default_factory=PersonConfig)
    activation_threshold: float = 0.05

    def __post_init__(self):
        as_positive_float(self.duration_s, "duration_s")
        as_positive_float(self.desired_force_n, "desired_force_n")
        as_positive_float(self.recovery_rate, "recovery_rate", allow_zero=True)
        rates = {
            n: as_positive_float(getattr(self, n), n)
            for n in ("physics_hz", "control_hz", "skeleton_hz", "emg_hz")
        }
        if rates["physics_hz"] < 1000:
            raise ValueError(f"physics_hz must be >= 1000 Hz for stable contact, got {rates['physics_hz']:g}")
        for n in ("control_hz", "skeleton_hz"):
            ratio = rates["physics_hz"] / rates[n]
            if abs(ratio - round(ratio)) > 1e-9:
                raise ValueError(
                    f"{n}={rates[n]:g} Hz does not divide physics_hz={rates['physics_hz']:g} Hz "
                    f"(ratio {ratio:.4g}); pick rates with an integer ratio"
                )
        ratio = rates["emg_hz"] / rates["skeleton_hz"]
        if abs(ratio - round(ratio)) > 1e-9:
            raise ValueError(
                f"emg_hz={rates['emg_hz']:g} Hz must be a multiple of skeleton_hz="
                f"{rates['skeleton_hz']:g} Hz (EMG is processed in blocks per frame)"
            )
        if not isinstance(self.gains, ImpedanceGains):
            raise TypeError(f"gains must be an ImpedanceGains, got {type(self.gains).__name__}")
        if not isinstance(self.person, PersonConfig):
            raise TypeError(f"person must be a PersonConfig, got {type(self.person).__name__}")
        if not self.poses:
            raise ValueError("poses must hold at least one (pose, seconds) pair")
        from repro.synthetic import human  # noqa: PLC0415

        for item in self.poses:
            if isinstance(item, str) or len(item) != 2:
                raise ValueError(f"poses must be (pose, seconds) pairs, got {item!r}")
            pose, seconds = item
            if pose not in human.POSES:
                raise ValueError(f"unknown pose {pose!r}; known poses: {', '.join(human.POSES)}")
            as_positive_float(seconds, f"duration of pose {pose!r}")
        if self.use_fatigue and self.muscle is None:
            raise ValueError("use_fatigue=True needs a muscle")
        if self.muscle is not None and self.muscle not in human.MUSCLES:
            raise ValueError(
                f"unknown muscle {self.muscle!r}; known muscles: {', '.join(sorted(human.MUSCLES))}"
            )
        for name in ("mvc", "t_end_s"):
            if getattr(self, name) is not None:
                as_positive_float(getattr(self, name), name)
        for item in self.lifts:
            if len(item) != 2:
                raise ValueError(f"lifts must be (start s, duration s) pairs, got {item!r}")
            as_positive_float(item[0], "lift start", allow_zero=True)
            as_positive_float(item[1], "lift duration")
        as_positive_float(self.lift_period_s, "lift_period_s", allow_zero=True)
        if not 0.0 <= float(self.activation_threshold) <= 1.0:
            raise ValueError(f"activation_threshold must lie in [0, 1], got {self.activation_threshold!r}")

    def replace(self, **changes) -> ExperimentConfig:
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    @property
    def substeps(self) -> int:
        """Physics steps per control period."""
        return int(round(self.physics_hz / self.control_hz))


# -- the experiments of Sec. III ------------------------------------------------------------------

#: Sec. III-B: HMP, MMP, LMP, MMP, HMP, LMP, HMP over 2 min; manipulability only; the subject
#: stands in front of the Kinect and does not press on the robot.
_MANIP_POSES = tuple((pose, 120.0 / 7) for pose in ("HMP", "MMP", "LMP", "MMP", "HMP", "LMP", "HMP"))
#: Sec. III-C: anterior deltoid, lifting a load intermittently for 5 s and 10 s (every 80 s);
#: fatigue only.  The paper gives no schedule; this one is ours.
_LIFTS = ((10.0, 5.0), (40.0, 10.0))

EXPERIMENTS = {
    "manipulability": ExperimentConfig(
        name="manipulability",
        duration_s=120.0,
        poses=_MANIP_POSES,
        muscle=None,
        use_manipulability=True,
        use_fatigue=False,
        human_pushes=False,
    ),
    "fatigue": ExperimentConfig(
        name="fatigue",
        duration_s=300.0,
        poses=(("HMP", 1e9),),
        muscle="anterior_deltoid",
        recovery_rate=0.1,
        use_manipulability=False,
        use_fatigue=True,
        human_pushes=False,
        lifts=_LIFTS,
        lift_period_s=80.0,
    ),
    "multi_metric": ExperimentConfig(
        name="multi_metric",
        duration_s=240.0,
        poses=(("D_LMP", 20.0), ("D_MMP", 20.0), ("D_MMP_SIDEWAYS", 20.0), ("D_HMP", 20.0)),
        muscle="latissimus_dorsi",
        mvc=0.09,
        t_end_s=40.0,
        recovery_rate=0.1,
    ),
    "high_manipulability": ExperimentConfig(
        name="high_manipulability",
        duration_s=180.0,
        poses=(("D_HMP", 1e9),),
        muscle="triceps",
        mvc=0.17,
        t_end_s=94.6,
        recovery_rate=0.5,
    ),
}


def experiment(name: str, **changes) -> ExperimentConfig:
    """The named experiment of :data:`EXPERIMENTS` (Sec. III), optionally with fields changed.

    ``name`` : ``"manipulability"`` (Sec. III-B), ``"fatigue"`` (III-C), ``"multi_metric"`` (III-D)
    or ``"high_manipulability"`` (III-E); ``changes`` : :class:`ExperimentConfig` fields.
    """
    if name not in EXPERIMENTS:
        raise ValueError(f"unknown experiment {name!r}; known: {sorted(EXPERIMENTS)}")
    return EXPERIMENTS[name].replace(**changes) if changes else EXPERIMENTS[name]


#: How hard the muscle works for the task force in a pose, relative to the others (ours):
#: Sec. III-D, "in the sideways medium manipulability pose ... the latissimus dorsi exerts the effort".
_ENGAGEMENT = {("latissimus_dorsi", "D_MMP_SIDEWAYS"): 1.5}


def _engagement(muscle: str | None, label: str) -> float:
    target = str(label).split("->")[-1]
    return _ENGAGEMENT.get((muscle, target), 1.0)


def _cycled_schedule(poses, total_s: float) -> list:
    """The (pose, seconds) list cycled and cut to ``total_s``."""
    out, t = [], 0.0
    while t < total_s - 1e-9:
        for name, dur in poses:
            d = min(float(dur), total_s - t)
            if d <= 1e-9:
                break
            out.append((name, d))
            t += d
    return out


def lift_schedule(config: ExperimentConfig, t) -> np.ndarray:
    """True where the person lifts the load at time ``t`` (s, scalar or array) under the
    configuration's ``lifts`` and ``lift_period_s`` (fatigue experiment, Sec. III-C)."""
    tt = np.asarray(t, dtype=float)
    if config.lift_period_s > 0:
        tt = np.mod(tt, config.lift_period_s)
    out = np.zeros(tt.shape, dtype=bool)
    for start, dur in config.lifts:
        out |= (tt >= start) & (tt < start + dur)
    return out


class SimulatedPerson:
    """The person in the loop, stepped at the control rate (see the module docstring).

    Parameters
    ----------
    config : :class:`PersonConfig`.
    desired_force_n : the force shown as the target, N.
    rate_hz : control rate, Hz.
    rng : numpy Generator for the motor noise.
    pushes : whether the person presses on the tool.
    """

    def __init__(
        self,
        config: PersonConfig,
        desired_force_n: float,
        rate_hz: float,
        rng: np.random.Generator,
        pushes: bool = True,
    ):
        if not isinstance(config, PersonConfig):
            raise TypeError(f"config must be a PersonConfig, got {type(config).__name__}")
        if not isinstance(rng, np.random.Generator):
            raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
        self.config = config
        self.desired = as_positive_float(desired_force_n, "desired_force_n")
        rate_hz = as_positive_float(rate_hz, "rate_hz")
        period_s = 1.0 / rate_hz
        self.pushes = bool(pushes)
        self.rng = rng
        n_delay = int(round(config.reaction_delay_s * rate_hz))
        self._seen = deque([(0.0, 0.0)] * (n_delay + 1), maxlen=n_delay + 1)
        self._alpha = 1.0 - math.exp(-period_s / config.time_constant_s)
        self._rho = math.exp(-period_s / config.noise_time_constant_s)
        self._noise_scale = config.force_noise_n * math.sqrt(1.0 - self._rho**2)
        self.intended = 0.0
        self.noise = 0.0
        self.force = 0.0
        self.effort = 1.0  # activation per newton, relative to the first episode
        self.rest_episodes = 0
        self._resting = False

    def observe_assistance(self, level: float) -> None:
        """See the robot's FSM level (its share of the force, in [0, 1]) for this period; when a
        high-assistance episode (level 0.9) ends, scale the effort per newton by
        ``config.effort_adaptation``."""
        resting = level >= HIGH_ASSISTANCE - 1e-9
        if self._resting and not resting:
            self.rest_episodes += 1
            self.effort *= self.config.effort_adaptation
        self._resting = resting

    def step(self, measured_force: float) -> float:
        """One control period: see the (delayed) combined force ``measured_force`` (N, finite),
        adjust; returns the push, N (>= 0)."""
        seen = _finite_float(measured_force, "measured_force")
        if not self.pushes:
            return 0.0
        self._seen.append((seen, self.force))
        seen_total, own = self._seen[0]  # what the person saw reaction_delay_s ago
        target = own + (self.desired - seen_total)
        self.intended += self._alpha * (target - self.intended)
        self.noise = self._rho * self.noise + self._noise_scale * float(self.rng.standard_normal())
        self.force = max(0.0, self.intended + self.noise)
        return self.force

    def activation(
        self, force: float, m_pose: float, engagement: float = 1.0, lifting: bool = False
    ) -> float:
        """True muscle activation (fraction of MVC) for a push ``force`` (N, >= 0) in a pose of
        normalised manipulability ``m_pose`` in [0, 1]: lower manipulability -> more activation for
        the same force; ``engagement`` (>= 0) scales the muscle's share, ``lifting`` adds the load;
        the push's part is scaled by the person's current ``effort`` (see :meth:`observe_assistance`)."""
        force = _finite_float(force, "force")
        m_pose = _finite_float(m_pose, "m_pose")
        engagement = _finite_float(engagement, "engagement")
        if force < 0 or engagement < 0 or not 0.0 <= m_pose <= 1.0:
            raise ValueError(
                f"need force >= 0, engagement >= 0 and m_pose in [0, 1], got {force}, {engagement}, {m_pose}"
            )
        c = self.config
        a = c.rest_activation
        if lifting:
            a += c.lift_activation
        if force > 0:
            capacity = c.max_force_n * (c.capacity_floor + (1.0 - c.capacity_floor) * m_pose)
            a += engagement * self.effort * force / capacity
        return min(1.0, max(0.0, a))


def _finite_float(value, name: str) -> float:
    if type(value) is float and value - value == 0.0:  # the per-period fast path
        return value
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return v


@dataclass(frozen=True)
class ClosedLoopResult:
    """Output of :func:`run_experiment`.

    Attributes
    ----------
    config : the :class:`ExperimentConfig` that ran; ``seed`` its seed.
    control : one row per control period (200 Hz), each column named with its unit: ``t_s``,
        ``pose``, ``a``, ``level``, ``state``, ``m``, ``f`` (NaN where not measured),
        ``desired_force_N``, ``robot_force_N`` (calculated: the z force of the impedance law),
        ``robot_force_nominal_N`` (50 a), ``measured_force_N`` (load cell: contact normal
        forces), ``human_force_N``, ``activation_true``, ``tcp_z_m``, ``tau_1_Nm`` ..
        ``tau_7_Nm`` (commanded torques).
    frames : one row per skeleton frame (30 Hz): ``t_s``, ``pose``, ``m_raw`` (Eq. 9, rad/m),
        ``m_norm`` (sigmoid), ``m`` (300-frame moving average, what the FSM reads), ``m_true``
        (normalised m of the noise-free arm, used by the person's activation model), ``f``.
    emg : one row per EMG sample (1500 Hz): ``t_s``, ``emg_mV``, ``activation`` (normalised
        envelope, Eq. 11), ``fatigue`` (V of Eq. 10), ``activation_true``; empty without a muscle.
    seeds : the integer seeds derived from ``seed`` for ``repro.synthetic.human`` (``skeleton``, ``emg``).
    timing : wall-clock seconds per part (``precompute``: skeleton stream, its manipulability
        chain and the EMG carrier; then per step of the loop ``emg_chain`` (sensing: envelope,
        fatigue, reading m), ``arbitration``, ``person``, ``control``, ``physics``, ``logging``;
        ``total``).
    """

    config: ExperimentConfig
    seed: int
    control: pd.DataFrame
    frames: pd.DataFrame
    emg: pd.DataFrame
    timing: dict
    seeds: dict = field(default_factory=dict)

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall-clock second of the loop."""
        return self.config.duration_s / self.timing["total"]

    def first(self, duration_s: float) -> ClosedLoopResult:
        """The first ``duration_s`` s of this run: the run of that duration (same configuration
        otherwise), number for number, when both last at least :data:`SHARED_FROM_S` s.

        ``timing`` is this run's, scaled by the share of its control periods kept.
        """
        duration_s = as_positive_float(duration_s, "duration_s")
        c = self.config
        if duration_s > c.duration_s:
            raise ValueError(f"duration_s={duration_s:g} s is longer than the run ({c.duration_s:g} s)")
        if duration_s < SHARED_FROM_S:
            raise ValueError(
                f"duration_s={duration_s:g} s: runs shorter than SHARED_FROM_S={SHARED_FROM_S:g} s "
                "draw their own open-loop streams and are not a part of a longer run"
            )
        short = c.replace(duration_s=duration_s)
        n_ticks, n_frames, _, emg_block = _clocks(short)
        n_emg = n_frames * emg_block if c.muscle is not None else 0
        share = n_ticks / max(len(self.control), 1)
        return ClosedLoopResult(
            config=short,
            seed=self.seed,
            control=self.control.iloc[:n_ticks].copy(),
            frames=self.frames.iloc[:n_frames].copy(),
            emg=self.emg.iloc[:n_emg].copy(),
            timing={k: v * share for k, v in self.timing.items()},
            seeds=dict(self.seeds),
        )


class ControlSample(NamedTuple):
    """One control period's numbers (SI units; m and f NaN when not measured)."""

    t_s: float
    a: float
    level: float
    m: float
    f: float
    desired_force_N: float
    robot_force_N: float
    robot_force_nominal_N: float
    measured_force_N: float
    human_force_N: float
    activation_true: float
    tcp_z_m: float


class ControlRecorder:
    """The control log: one :class:`ControlSample`, FSM state name and torques (7,) per period,
    appended in time order; :meth:`frame` turns it into the result's DataFrame."""

    def __init__(self):
        self._samples: list = []
        self._states: list = []
        self._taus: list = []

    def __len__(self) -> int:
        return len(self._samples)

    def record(self, sample: ControlSample, state: str, tau) -> None:
        """Append the next control period."""
        self._samples.append(sample)
        self._states.append(state)
        self._taus.append(tau)

    def frame(self, pose) -> pd.DataFrame:
        """The log as a DataFrame (the columns of :attr:`ClosedLoopResult.control`, in order)."""
        n = len(self._samples)
        values = np.array(self._samples, dtype=float).reshape(n, len(ControlSample._fields))
        taus = np.array(self._taus, dtype=float).reshape(n, 7)
        col = {name: values[:, i] for i, name in enumerate(ControlSample._fields)}
        head = {"t_s": col.pop("t_s"), "pose": pose, "a": col.pop("a"), "level": col.pop("level")}
        head["state"] = np.array(self._states, dtype=object)
        order = ("m", "f", "desired_force_N", "robot_force_N", "robot_force_nominal_N", "measured_force_N")
        body = {name: col.pop(name) for name in order}
        taus = {f"tau_{j + 1}_Nm": taus[:, j] for j in range(7)}
        return pd.DataFrame({**head, **body, **col, **taus})


@dataclass
class _Plan:
    """Everything open loop, computed before the loop: clocks, skeleton stream, m, EMG carrier."""

    config: ExperimentConfig
    n_ticks: int
    n_frames: int
    frame_every: int  # physics steps per skeleton frame
    emg_block: int  # EMG samples per skeleton frame
    frames: pd.DataFrame  # t, pose, m_raw, m_norm, m, m_true (f filled in by the loop)
    engagement: np.ndarray  # per frame
    tick_frame: np.ndarray  # skeleton frame in effect at each control period
    tick_lift: np.ndarray
    emg_tick: np.ndarray  # control period whose activation drives each EMG sample
    carrier: np.ndarray | None  # unit EMG carrier (activation 1, MVC 1), None without a muscle
    mvc: float | None
    t_end_s: float | None
    seeds: dict


def _plan(c: ExperimentConfig, seed_skeleton: int, seed_emg: int) -> _Plan:
    """Clocks and the open-loop streams of a run (skeleton, manipulability, EMG carrier)."""
    from repro.synthetic import human  # noqa: PLC0415

    n_ticks, n_frames, frame_every, emg_block = _clocks(c)
    if n_frames < 2:
        raise ValueError(
            f"duration_s={c.duration_s:g} s is too short: it must cover at least two skeleton "
            f"frames ({2 / c.skeleton_hz:.3g} s)"
        )
    # Streams drawn on the shared horizon and cut: see OPEN_LOOP_HORIZON_S.
    drawn = n_frames
    if c.duration_s >= SHARED_FROM_S:
        drawn = max(n_frames, _clocks(c.replace(duration_s=OPEN_LOOP_HORIZON_S))[1])
    frames = _skeleton_frames(c, drawn, seed_skeleton).iloc[:n_frames].reset_index(drop=True)
    tick_t = np.arange(n_ticks) / c.control_hz
    mvc = t_end = carrier = None
    if c.muscle is not None:
        muscle = human.muscle_preset(c.muscle)
        mvc = muscle.mvc if c.mvc is None else c.mvc
        t_end = muscle.t_end_s if c.t_end_s is None else c.t_end_s
        # synthesize_emg is mvc * A(t) * n(t) with n(t) independent of A: draw the unit carrier n
        # once (activation 1, MVC 1) and modulate it online by the closed-loop activation, which
        # gives exactly synthesize_emg(activation_true, mvc=mvc, seed=...) (tested).
        carrier = human.synthesize_emg(
            np.ones(drawn * emg_block), c.emg_hz, muscle.name, mvc=1.0, seed=seed_emg
        ).emg[: n_frames * emg_block]
    return _Plan(
        config=c,
        n_ticks=n_ticks,
        n_frames=n_frames,
        frame_every=frame_every,
        emg_block=emg_block,
        frames=frames,
        engagement=np.array([_engagement(c.muscle, label) for label in frames["pose"]]),
        tick_frame=np.minimum(
            (np.arange(n_ticks) * c.skeleton_hz / c.control_hz + 1e-9).astype(np.int64), n_frames - 1
        ),
        tick_lift=lift_schedule(c, tick_t) if c.lifts else np.zeros(n_ticks, dtype=bool),
        # EMG sample n (time n / emg_hz) is driven by the activation of control tick floor(n ctrl / emg).
        emg_tick=(np.arange(n_frames * emg_block) * c.control_hz / c.emg_hz + 1e-9).astype(np.int64),
        carrier=carrier,
        mvc=mvc,
        t_end_s=t_end,
        seeds={"skeleton": seed_skeleton, "emg": seed_emg},
    )


def _clocks(c: ExperimentConfig) -> tuple[int, int, int, int]:
    """(control periods, skeleton frames, physics steps per frame, EMG samples per frame) of a run."""
    frame_every = int(round(c.physics_hz / c.skeleton_hz))
    emg_block = int(round(c.emg_hz / c.skeleton_hz))
    n_ticks = int(round(c.duration_s * c.control_hz))
    return n_ticks, n_ticks * c.substeps // frame_every, frame_every, emg_block


def _skeleton_frames(c: ExperimentConfig, n_frames: int, seed: int) -> pd.DataFrame:
    """The 30 Hz skeleton stream's manipulability chain, computed up front.

    The pose schedule is open loop (the person follows it whatever the robot does), so the whole
    stream is computed vectorised (the same numbers as
    ``repro.manipulability.ManipulabilityEstimator`` frame by frame) and read one frame at a time.
    """
    from repro import manipulability as manip  # noqa: PLC0415
    from repro.synthetic import human  # noqa: PLC0415

    schedule = _cycled_schedule(c.poses, n_frames / c.skeleton_hz)
    sk = human.skeleton_stream(schedule, c.skeleton_hz, seed=seed)
    j = sk.joints
    chain = manip.skeleton_manipulability(
        j["shoulder_right"], j["elbow_right"], j["wrist_right"], j["shoulder_left"]
    )
    # What the pose truly allows (noise-free arm angles), for the person's activation model.
    center = getattr(manip, "MODEL_CENTER", manip.PAPER_CENTER)
    m_true = np.atleast_1d(
        manip.normalize_manipulability(
            manip.directional_manipulability(manip.arm_jacobian(sk.q_true)), center
        )
    )[:n_frames]
    return pd.DataFrame(
        {
            "t_s": np.arange(n_frames) / c.skeleton_hz,
            "pose": np.asarray(sk.pose, dtype=object)[:n_frames],
            "m_raw": chain["m_raw"].to_numpy()[:n_frames],
            "m_norm": chain["m_norm"].to_numpy()[:n_frames],
            "m": chain["m"].to_numpy()[:n_frames],
            "m_true": m_true,
            "f": np.full(n_frames, np.nan),
        }
    )


class _ClosedLoop:
    """One run's loop state: sensing, arbitration, person, control, physics, recording."""

    def __init__(self, plan: _Plan, rng_person, metrics, arbiter_kwargs: dict | None):
        from repro.fatigue.chain import EmgFatigueChain  # noqa: PLC0415

        c = self.config = plan.config
        self.plan = plan
        self.metrics = metrics
        self.arbiter = Arbiter(rate_hz=c.control_hz, **(arbiter_kwargs or {}))
        self.person = SimulatedPerson(
            c.person, c.desired_force_n, c.control_hz, rng_person, pushes=c.human_pushes
        )
        self.chain = None
        n_emg = plan.n_frames * plan.emg_block if c.muscle is not None else 0
        self.emg_log = np.full((n_emg, 4), np.nan)  # raw, activation, fatigue, true activation
        if c.muscle is not None:
            self.chain = EmgFatigueChain(
                c.emg_hz, plan.mvc, plan.t_end_s, c.recovery_rate, c.activation_threshold
            )
        self.recorder = ControlRecorder()
        self.act_true = np.zeros(plan.n_ticks)
        self.m_avg = plan.frames["m"].to_numpy()
        self.m_true = plan.frames["m_true"].to_numpy()
        self.f_frames = plan.frames["f"].to_numpy().copy()
        self.m_now: float | None = None
        self.f_now: float | None = None
        self.measured = 0.0
        self.frame = 0  # next skeleton frame to process
        self.timing = dict.fromkeys(
            ("emg_chain", "arbitration", "person", "control", "physics", "logging"), 0.0
        )

    def run(self, scene) -> None:
        """Every control period, in order: sense, arbitrate, person, control, physics, record."""
        from repro.arbitration.control import CartesianImpedanceController  # noqa: PLC0415

        ctrl = CartesianImpedanceController(scene, self.config.gains)
        self.full_force = ctrl.gains.k_z * ctrl.depth
        perf, rate_hz = time.perf_counter, self.config.control_hz
        spent = [0.0] * 6  # seconds per step, in the order of self.timing
        for tick in range(self.plan.n_ticks):
            t0 = perf()
            self.sense(tick)
            t1 = perf()
            a = self.arbitrate(tick / rate_hz)
            t2 = perf()
            force_h = self.human(tick)
            t3 = perf()
            tau = ctrl.command(a)
            t4 = perf()
            self.measured = self.physics(scene, tau, force_h, ctrl.last["x"])
            t5 = perf()
            self.record(tick, a, force_h, ctrl)
            spent[0] += t1 - t0
            spent[1] += t2 - t1
            spent[2] += t3 - t2
            spent[3] += t4 - t3
            spent[4] += t5 - t4
            spent[5] += perf() - t5
        self.timing.update(zip(self.timing, spent))
        if self.chain is not None:  # the last frame period ends with the run
            self.emg_block(self.plan.n_frames - 1)

    def sense(self, tick: int) -> None:
        """Read the skeleton frames captured up to now and run the EMG blocks they close.

        Frame j is captured at physics step j * frame_every; the arbiter reads m and f only at
        control periods, so handling a frame at the first control period at or after its capture
        time changes nothing downstream.
        """
        plan, k0 = self.plan, tick * self.config.substeps
        while self.frame < plan.n_frames and self.frame * plan.frame_every <= k0:
            if self.config.use_manipulability:
                self.m_now = float(self.m_avg[self.frame])
            if self.chain is not None and self.frame > 0:
                v_last = self.emg_block(self.frame - 1)
                self.f_frames[self.frame] = v_last
                if self.config.use_fatigue:
                    self.f_now = v_last
            self.frame += 1

    def emg_block(self, block: int) -> float:
        """EMG block ``block`` (the frame period just ended): raw EMG -> chain; returns the last f."""
        n = self.plan.emg_block
        lo = block * n
        a_blk = self.act_true[self.plan.emg_tick[lo : lo + n]]
        raw = self.plan.mvc * a_blk * self.plan.carrier[lo : lo + n]
        out = self.chain.process(raw)
        log = self.emg_log[lo : lo + n]
        log[:, 0], log[:, 1], log[:, 2], log[:, 3] = raw, out.activation, out.fatigue, a_blk
        return float(out.fatigue[-1])

    def arbitrate(self, t: float) -> float:
        """The FSM step on the latest m and f (or on ``metrics(t)`` when given)."""
        if self.metrics is not None:
            self.m_now, self.f_now = self.metrics(t)
        return self.arbiter.step(self.m_now, self.f_now)

    def human(self, tick: int) -> float:
        """The person's push (N) for this period, and their true muscle activation."""
        plan = self.plan
        force_h = self.person.step(self.measured)
        self.person.observe_assistance(self.arbiter.level)
        fr = plan.tick_frame[tick]
        self.act_true[tick] = self.person.activation(
            force_h, float(self.m_true[fr]), float(plan.engagement[fr]), bool(plan.tick_lift[tick])
        )
        return force_h

    def physics(self, scene, tau, force_h: float, tcp) -> float:
        """Hold the torques and the person's downward push for one control period; the load cell."""
        scene.advance(tau, self.config.substeps, tool_force=(0.0, 0.0, -force_h), at=tcp)
        return scene.contact_force()

    def record(self, tick: int, a: float, force_h: float, ctrl) -> None:
        """Append this period to the control log."""
        last = ctrl.last
        sample = ControlSample(
            tick / self.config.control_hz,
            a,
            self.arbiter.level,
            np.nan if self.m_now is None else self.m_now,
            np.nan if self.f_now is None else self.f_now,
            self.config.desired_force_n,
            -last["wrench"][2],
            self.full_force * a,  # the calculated force at rest on the surface: k_z depth a
            self.measured,
            force_h,
            self.act_true[tick],
            last["x"][2],
        )
        self.recorder.record(sample, self.arbiter.state, last["tau"])

    def result(self, seed: int, timing: dict) -> ClosedLoopResult:
        plan, c = self.plan, self.config
        frames = plan.frames.assign(f=self.f_frames)
        control = self.recorder.frame(frames["pose"].to_numpy()[plan.tick_frame])
        e = self.emg_log
        emg = pd.DataFrame(
            {
                "t_s": np.arange(len(e)) / c.emg_hz,
                "emg_mV": e[:, 0],
                "activation": e[:, 1],
                "fatigue": e[:, 2],
                "activation_true": e[:, 3],
            }
        )
        return ClosedLoopResult(
            config=c, seed=seed, control=control, frames=frames, emg=emg, timing=timing, seeds=plan.seeds
        )


def run_experiment(
    config: ExperimentConfig | str,
    seed: int = 0,
    *,
    duration_s: float | None = None,
    metrics=None,
    arbiter_kwargs: dict | None = None,
    scene_kwargs: dict | None = None,
) -> ClosedLoopResult:
    """Run one experiment in closed loop (PyBullet iiwa, simulated person, FSM) and log it.

    Paper 2, Sec. III: precompute the open-loop streams (:func:`_plan`), then every control
    period sense (EMG chain, m), arbitrate (FSM, Eq. 1-2), let the person push, command the
    impedance law (Eq. 3-4) and step the physics; results as DataFrames.

    Parameters
    ----------
    config : an :class:`ExperimentConfig` or the name of one in :data:`EXPERIMENTS`.
    seed : seeds every random draw (person's motor noise, skeleton noise, EMG).
    duration_s : override the configuration's duration, s (quick runs).
    metrics : optional callable ``t -> (m, f)`` (None = not measured) that replaces the sensed
        metrics fed to the FSM at each control period (tests and what-if runs: the person, EMG and
        skeleton still run and are logged).
    arbiter_kwargs : extra arguments for :class:`repro.arbitration.Arbiter` (``low``, ``high``,
        ``dwell_s``, ``transition_s``).
    scene_kwargs : extra arguments for :class:`repro.sim.iiwa.IiwaScene`.
    """
    from repro.sim.iiwa import IiwaScene  # noqa: PLC0415

    if isinstance(config, str):
        config = experiment(config)
    if not isinstance(config, ExperimentConfig):
        raise TypeError(f"config must be an ExperimentConfig or a name, got {type(config).__name__}")
    seed = as_int(seed, "seed", minimum=0)
    if duration_s is not None:
        config = config.replace(duration_s=as_positive_float(duration_s, "duration_s"))
    if metrics is not None and not callable(metrics):
        raise TypeError(f"metrics must be a callable t -> (m, f) or None, got {type(metrics).__name__}")
    rng_person, rng_seeds = (np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(2))
    seed_skeleton, seed_emg = (int(v) for v in rng_seeds.integers(0, 2**31 - 1, size=2))
    t_start = time.perf_counter()
    plan = _plan(config, seed_skeleton, seed_emg)
    loop = _ClosedLoop(plan, rng_person, metrics, arbiter_kwargs)
    precompute = time.perf_counter() - t_start
    with IiwaScene(physics_hz=config.physics_hz, **(scene_kwargs or {})) as scene:
        loop.run(scene)
    timing = {**loop.timing, "precompute": precompute, "total": time.perf_counter() - t_start}
    return loop.result(seed, timing)


def steady_states(
    result: ClosedLoopResult, *, settle_s: float = 2.0, min_duration_s: float = 2.0
) -> pd.DataFrame:
    """Steady states of a run: stretches where a(t) sits on its FSM level, after ``settle_s``.

    One row per stretch: ``start_s``, ``end_s``, ``level``, ``n`` (control periods), the combined
    force's mean and RMS error against the desired force (``combined_mean_N``,
    ``combined_rms_error_N``), the calculated robot force's mean (``robot_force_N``), the measured
    robot share (load cell minus the person's push, ``robot_measured_N``) and its relative error against the calculated
    force (``robot_rel_error``, NaN where the robot force is ~0).
    """
    df = result.control
    on_level = np.isclose(df["a"].to_numpy(), df["level"].to_numpy(), atol=1e-9)
    level = df["level"].to_numpy()
    rows = []
    start = None
    dt = 1.0 / result.config.control_hz
    for i in range(len(df) + 1):
        ok = i < len(df) and on_level[i] and (start is None or level[i] == level[start])
        if ok and start is None:
            start = i
        if not ok and start is not None:
            first = start + int(round(settle_s / dt))
            if i - first >= int(round(min_duration_s / dt)):
                seg = df.iloc[first:i]
                err = seg["measured_force_N"] - seg["desired_force_N"]
                robot_meas = seg["measured_force_N"] - seg["human_force_N"]
                rf = float(seg["robot_force_N"].mean())
                rows.append(
                    {
                        "start_s": float(seg["t_s"].iloc[0]),
                        "end_s": float(seg["t_s"].iloc[-1]),
                        "level": float(level[start]),
                        "n": int(len(seg)),
                        "combined_mean_N": float(seg["measured_force_N"].mean()),
                        "combined_rms_error_N": float(np.sqrt(np.mean(err**2))),
                        "robot_force_N": rf,
                        "robot_measured_N": float(robot_meas.mean()),
                        "robot_rel_error": (float(abs(robot_meas.mean() - rf) / rf) if rf > 0.5 else np.nan),
                    }
                )
            start = i if (i < len(df) and on_level[i]) else None
    return pd.DataFrame(
        rows,
        columns=[
            "start_s",
            "end_s",
            "level",
            "n",
            "combined_mean_N",
            "combined_rms_error_N",
            "robot_force_N",
            "robot_measured_N",
            "robot_rel_error",
        ],
    )


def _pose_manipulability(pose_name: str) -> float:
    """Normalised manipulability of a pose's noise-free arm (what the person's activation uses)."""
    from repro import manipulability as manip  # noqa: PLC0415
    from repro.synthetic import human  # noqa: PLC0415

    q = np.asarray(human.pose(pose_name).q, dtype=float)[None, :]
    center = getattr(manip, "MODEL_CENTER", manip.PAPER_CENTER)
    m = manip.normalize_manipulability(manip.directional_manipulability(manip.arm_jacobian(q)), center)
    return float(np.atleast_1d(m)[0])


def share_activation(config: ExperimentConfig, person_share: float, pose: str | None = None) -> float:
    """The simulated person's steady activation (fraction of MVC) when they push ``person_share``
    (in [0, 1]) of the desired force in ``pose`` (None: the experiment's first pose).

    The noise-free value of :meth:`SimulatedPerson.activation` for the force ``person_share *
    desired_force_n`` at the start of a run (effort 1), the pose's engagement of the experiment's
    muscle included: the A(t) of Eq. (11) that Eq. (10) compares with A_th.
    """
    if not isinstance(config, ExperimentConfig):
        raise TypeError(f"config must be an ExperimentConfig, got {type(config).__name__}")
    share = _finite_float(person_share, "person_share")
    if not 0.0 <= share <= 1.0:
        raise ValueError(f"person_share must lie in [0, 1], got {person_share!r}")
    pose = config.poses[0][0] if pose is None else pose
    if not isinstance(pose, str):
        raise TypeError(f"pose must be a pose name, got {type(pose).__name__}")
    m_pose = min(1.0, max(0.0, _pose_manipulability(pose)))
    person = SimulatedPerson(
        config.person, config.desired_force_n, config.control_hz, np.random.default_rng(0)
    )
    return person.activation(share * config.desired_force_n, m_pose, _engagement(config.muscle, pose))


def calibrated_threshold(
    config: ExperimentConfig, person_shares=(0.7, 0.9), weight: float = 0.5, pose: str | None = None
) -> float:
    """An activation threshold A_th of Eq. (10) placed between the person's activations at two shares.

    ``A_th = A(s_lo) + weight (A(s_hi) - A(s_lo))`` with A from :func:`share_activation`.  With the
    default person shares 70 % and 90 % (the robot's 30 % and 10 % levels when m is high), the
    person recovers while the robot takes 30 % and fatigues only at 10 %: the Fig. 11 hypothesis (b).

    Parameters
    ----------
    config : the experiment (its person, desired force, muscle and first pose).
    person_shares : (s_lo, s_hi), the person's fractions of the desired force, 0 <= s_lo < s_hi <= 1.
    weight : where between the two activations, in (0, 1).
    pose : pose name (None: the experiment's first pose).
    """
    if isinstance(person_shares, str) or np.ndim(person_shares) != 1 or len(person_shares) != 2:
        raise ValueError(f"person_shares must be a pair (s_lo, s_hi), got {person_shares!r}")
    lo, hi = (share_activation(config, s, pose) for s in person_shares)
    if not float(person_shares[0]) < float(person_shares[1]):
        raise ValueError(f"person_shares must be increasing, got {person_shares!r}")
    w = _finite_float(weight, "weight")
    if not 0.0 < w < 1.0:
        raise ValueError(f"weight must lie in (0, 1), got {weight!r}")
    return lo + w * (hi - lo)
