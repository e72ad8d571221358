"""Paper 2's experiments of Sec. III as configurations: the simulated person's and the
experiment's parameters, the named experiments, the load-lifting schedule and the run's clocks.

Part of :mod:`repro.experiments.closed_loop` (its names are re-exported there).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from repro import limits
from repro._checks import as_positive_float, check_allocation, check_nonnegative_fields
from repro._constraints import (
    DURATION_S,
    RATE_HZ,
    Array,
    Boolean,
    Collection,
    Instance,
    Interval,
    Options,
    validate_params,
    validated_fields,
)
from repro.arbitration.control import ImpedanceGains

__all__ = [
    "OPEN_LOOP_HORIZON_S",
    "SHARED_FROM_S",
    "PersonConfig",
    "ExperimentConfig",
    "EXPERIMENTS",
    "experiment",
    "lift_schedule",
]

#: Runs of at least :data:`SHARED_FROM_S` s draw their open-loop streams (skeleton, EMG carrier)
#: on a horizon of at least :data:`OPEN_LOOP_HORIZON_S` s and cut them to the run.  The loop is
#: causal, so such a run's first T seconds are then the T-second run number for number (a 180 s
#: run is the first 180 s of a 360 s one): runs of one experiment that differ only in duration can
#: share one simulation (:meth:`ClosedLoopResult.first`).  Shorter runs (quick runs, tests) draw
#: only what they use.
OPEN_LOOP_HORIZON_S = 600.0
SHARED_FROM_S = 30.0


_NONNEG_S = Interval(float, 0.0, limits.MAX_DURATION_S)
_FRACTION = Interval(float, 0.0, 1.0)


@validated_fields(
    {
        "reaction_delay_s": _NONNEG_S,
        "time_constant_s": DURATION_S,
        "force_noise_n": Interval(float, 0.0, 1e4),
        "noise_time_constant_s": DURATION_S,
        "max_force_n": Interval(float, 0.0, 1e5, closed="right"),
        "capacity_floor": _FRACTION,
        "rest_activation": _FRACTION,
        "lift_activation": _FRACTION,
        "effort_adaptation": Interval(float, 0.0, 1.0, closed="right"),
    }
)
@dataclass(frozen=True)
class PersonConfig:
    """The simulated person (see the module docstring).  SI units.

    Parameters
    ----------
    reaction_delay_s : float, default 0.25
        Visual-motor delay before the person reacts to the force display, s.
    time_constant_s : float, default 0.4
        First-order time constant of their force adjustment, s.
    force_noise_n : float, default 0.8
        Rms of their motor noise, N.
    noise_time_constant_s : float, default 0.5
        Correlation time of the motor noise, s.
    max_force_n : float, default 400.0
        Force their arm produces at full activation in a pose of normalised manipulability 1, N.
    capacity_floor : float, default 0.3
        The fraction of ``max_force_n`` left at manipulability 0.
    rest_activation : float, default 0.01
        Activation of the muscle while holding a pose without effort (fraction of MVC).
    lift_activation : float, default 0.45
        Activation while lifting the load (fatigue experiment), fraction of MVC.
    effort_adaptation : float, default 1.0
        Factor in (0, 1] on the person's activation per newton after each high-assistance
        episode (the robot's level leaving 0.9): a person who learns to press with less effort
        after each rest.  1 is the unchanging person of the figures; the Fig. 11 hypothesis (a)
        uses 0.6.  Ours: the paper does not model the person.

    Examples
    --------
    >>> from repro.experiments.closed_loop import PersonConfig, experiment
    >>> person = PersonConfig(effort_adaptation=0.6)  # Fig. 11, hypothesis (a)
    >>> config = experiment("high_manipulability", person=person)
    >>> config.person.effort_adaptation, config.person.reaction_delay_s
    (0.6, 0.25)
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


@validated_fields(
    {
        "name": Instance(str),
        "duration_s": DURATION_S,
        "poses": Collection(),
        "muscle": [Instance(str), None],
        "mvc": [Interval(float, 0.0, limits.MAX_MAGNITUDE, closed="neither"), None],
        "t_end_s": [DURATION_S, None],
        "recovery_rate": Interval(float, 0.0, 100.0),
        "use_manipulability": Boolean(),
        "use_fatigue": Boolean(),
        "human_pushes": Boolean(),
        "lifts": Collection(),
        "lift_period_s": _NONNEG_S,
        "desired_force_n": Interval(float, 0.0, 1e4, closed="right"),
        "physics_hz": RATE_HZ,
        "control_hz": RATE_HZ,
        "skeleton_hz": RATE_HZ,
        "emg_hz": RATE_HZ,
        "gains": Instance(ImpedanceGains),
        "person": Instance(PersonConfig),
        "activation_threshold": _FRACTION,
    }
)
@dataclass(frozen=True)
class ExperimentConfig:
    """One experiment of Sec. III.

    Parameters
    ----------
    name : str
        Label.
    duration_s : float
        Simulated time, s.
    poses : tuple of (str, float), default (("HMP", 1e9),)
        ((pose name, seconds), ...) cycled until ``duration_s``; pose names are those of
        ``repro.synthetic.human.POSES`` (Sec. III-B: ``"HMP"``, ``"MMP"``, ``"LMP"``; Sec. III-D:
        ``"D_LMP"``, ``"D_MMP"``, ``"D_MMP_SIDEWAYS"``, ``"D_HMP"``).
    muscle : str, optional
        Muscle whose EMG drives the fatigue model (``repro.synthetic.human`` names), or None.
    mvc : float, optional
        The fatigue model's MVC of Eq. (11), mV; None takes the muscle's preset.
    t_end_s : float, optional
        The fatigue model's T_end of Eq. (12), s; None takes the muscle's preset.
    recovery_rate : float, default 0.1
        R of Eq. (10).
    use_manipulability : bool, default True
        Whether the FSM receives m (otherwise "not measured").
    use_fatigue : bool, default True
        Whether the FSM receives f (otherwise "not measured").
    human_pushes : bool, default True
        Whether the person presses on the tool (multi-metric experiments) or not.
    lifts : tuple of (float, float), default ()
        ((start s, duration s), ...) load-lifting bouts (fatigue experiment).
    lift_period_s : float, default 0.0
        Period with which ``lifts`` are cycled, s (0: not cycled).
    desired_force_n : float, default 50.0
        The task force, N (paper: 50).
    physics_hz : float, default 1200.0
        Physics rate, Hz; the control and skeleton rates must divide it.
    control_hz : float, default 200.0
        Control (FSM and impedance law) rate, Hz.
    skeleton_hz : float, default 30.0
        Skeleton (Kinect) frame rate, Hz.
    emg_hz : float, default 1500.0
        EMG rate, Hz, a multiple of the skeleton rate (EMG is processed in blocks of
        emg_hz / skeleton_hz samples per frame, 50 in the paper).
    gains : ImpedanceGains, default ImpedanceGains()
        The impedance law's gains (:class:`repro.arbitration.control.ImpedanceGains`).
    person : PersonConfig, default PersonConfig()
        The simulated person.
    activation_threshold : float, default 0.05
        A_th of Eq. (10).

    Examples
    --------
    >>> from repro.experiments.closed_loop import ExperimentConfig
    >>> config = ExperimentConfig("press", duration_s=10.0, poses=(("D_HMP", 1e9),), muscle="triceps")
    >>> config.substeps, config.replace(duration_s=60.0).duration_s
    (6, 60.0)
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
        # the run holds the EMG of every muscle and the logs at the physics rate
        check_allocation(
            (int(self.duration_s * max(self.emg_hz, self.physics_hz)), 8),
            f"duration_s={self.duration_s:g}, emg_hz={self.emg_hz:g}, physics_hz={self.physics_hz:g}",
        )

    def replace(self, **changes) -> ExperimentConfig:
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    @property
    def substeps(self) -> int:
        """Physics steps per control period."""
        return int(round(self.physics_hz / self.control_hz))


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


@validate_params({"name": Options(tuple(EXPERIMENTS))})
def experiment(name: str, **changes) -> ExperimentConfig:
    """The named experiment of :data:`EXPERIMENTS` (Sec. III), optionally with fields changed.

    Parameters
    ----------
    name : str
        ``"manipulability"`` (Sec. III-B), ``"fatigue"`` (III-C), ``"multi_metric"`` (III-D) or
        ``"high_manipulability"`` (III-E).
    **changes
        :class:`ExperimentConfig` fields to change.

    Returns
    -------
    ExperimentConfig

    Examples
    --------
    >>> from repro.experiments.closed_loop import experiment
    >>> c = experiment("multi_metric")
    >>> c.duration_s, c.muscle, c.mvc, c.t_end_s, [pose for pose, _ in c.poses]
    (240.0, 'latissimus_dorsi', 0.09, 40.0, ['D_LMP', 'D_MMP', 'D_MMP_SIDEWAYS', 'D_HMP'])
    >>> experiment("multi_metric", recovery_rate=0.5).recovery_rate
    0.5
    """
    if name not in EXPERIMENTS:
        raise ValueError(f"unknown experiment {name!r}; known: {sorted(EXPERIMENTS)}")
    return EXPERIMENTS[name].replace(**changes) if changes else EXPERIMENTS[name]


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


@validate_params(
    {
        "config": Instance(ExperimentConfig, example=lambda: EXPERIMENTS["fatigue"]),
        "t": [Interval(float), Array(1)],
    }
)
def lift_schedule(config: ExperimentConfig, t) -> np.ndarray:
    """True where the person lifts the load at time ``t`` (s, scalar or array) under the
    configuration's ``lifts`` and ``lift_period_s`` (fatigue experiment, Sec. III-C).

    Examples
    --------
    The fatigue experiment lifts for 5 s at 10 s and for 10 s at 40 s, every 80 s:

    >>> from repro.experiments.closed_loop import experiment, lift_schedule
    >>> lift_schedule(experiment("fatigue"), [5.0, 12.0, 45.0, 92.0, 125.0]).tolist()
    [False, True, True, True, True]
    """
    tt = np.asarray(t, dtype=float)
    if config.lift_period_s > 0:
        tt = np.mod(tt, config.lift_period_s)
    out = np.zeros(tt.shape, dtype=bool)
    for start, dur in config.lifts:
        out |= (tt >= start) & (tt < start + dur)
    return out


def _clocks(c: ExperimentConfig) -> tuple[int, int, int, int]:
    """(control periods, skeleton frames, physics steps per frame, EMG samples per frame) of a run."""
    frame_every = int(round(c.physics_hz / c.skeleton_hz))
    emg_block = int(round(c.emg_hz / c.skeleton_hz))
    n_ticks = int(round(c.duration_s * c.control_hz))
    return n_ticks, n_ticks * c.substeps // frame_every, frame_every, emg_block
