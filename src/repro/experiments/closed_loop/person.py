"""The simulated person of paper 2's closed loop (ours; the paper has a real subject): their
force tracking, their muscle activation, and the activations and thresholds derived from it.

See :mod:`repro.experiments.closed_loop` for the model; import from there.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from repro import limits
from repro._checks import as_finite_float, as_positive_float
from repro._constraints import (
    RATE_HZ,
    Boolean,
    Instance,
    Interval,
    Pair,
    check_declared,
    declare_params,
    validate_params,
)
from repro.arbitration import HIGH_ASSISTANCE
from repro.experiments.closed_loop.config import EXPERIMENTS, ExperimentConfig, PersonConfig

__all__ = ["SimulatedPerson", "share_activation", "calibrated_threshold"]

#: How hard the muscle works for the task force in a pose, relative to the others (ours):
#: Sec. III-D, "in the sideways medium manipulability pose ... the latissimus dorsi exerts the effort".
_ENGAGEMENT = {("latissimus_dorsi", "D_MMP_SIDEWAYS"): 1.5}


def _engagement(muscle: str | None, label: str) -> float:
    target = str(label).split("->")[-1]
    return _ENGAGEMENT.get((muscle, target), 1.0)


class SimulatedPerson:
    """The person in the loop, stepped at the control rate (see the module docstring).

    Parameters
    ----------
    config : PersonConfig
        The person's parameters.
    desired_force_n : float
        The force shown as the target, N.
    rate_hz : float
        Control rate, Hz.
    rng : numpy.random.Generator
        Draws the motor noise.
    pushes : bool, default True
        Whether the person presses on the tool.

    Examples
    --------
    Alone against a 50 N target (the robot adds nothing), the person closes the gap within
    about two seconds and then holds it up to their motor noise (0.8 N rms):

    >>> import numpy as np
    >>> from repro.experiments.closed_loop import PersonConfig, SimulatedPerson
    >>> person = SimulatedPerson(PersonConfig(), 50.0, 200.0, np.random.default_rng(0))
    >>> force = 0.0
    >>> for _ in range(600):  # 3 s at 200 Hz
    ...     force = person.step(force)
    >>> round(force), round(person.activation(force, m_pose=1.0), 3)
    (49, 0.134)
    """

    @validate_params(
        {
            "config": Instance(PersonConfig, example=PersonConfig),
            "desired_force_n": Interval(float, 0.0, 1e4, closed="right"),
            "rate_hz": RATE_HZ,
            "rng": Instance(np.random.Generator, example=lambda: np.random.default_rng(0)),
            "pushes": Boolean(),
        }
    )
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

    @declare_params({"level": Interval(float, 0.0, 1.0)})
    def observe_assistance(self, level: float) -> None:
        """See the robot's FSM level (its share of the force, in [0, 1]) for this period; when a
        high-assistance episode (level 0.9) ends, scale the effort per newton by
        ``config.effort_adaptation``."""
        if type(level) is not float or not 0.0 <= level <= 1.0:  # the loop passes floats in range
            check_declared(SimulatedPerson.observe_assistance, level=level)
            level = float(level)
        resting = level >= HIGH_ASSISTANCE - 1e-9
        if self._resting and not resting:
            self.rest_episodes += 1
            self.effort *= self.config.effort_adaptation
        self._resting = resting

    @declare_params({"measured_force": Interval(float, -limits.MAX_MAGNITUDE, limits.MAX_MAGNITUDE)})
    def step(self, measured_force: float) -> float:
        """One control period: see the (delayed) combined force ``measured_force`` (N, finite),
        adjust; returns the push, N (>= 0)."""
        seen = measured_force
        if type(seen) is not float or not -limits.MAX_MAGNITUDE <= seen <= limits.MAX_MAGNITUDE:
            check_declared(SimulatedPerson.step, measured_force=measured_force)
            seen = float(measured_force)
        if not self.pushes:
            return 0.0
        self._seen.append((seen, self.force))
        seen_total, own = self._seen[0]  # what the person saw reaction_delay_s ago
        target = own + (self.desired - seen_total)
        self.intended += self._alpha * (target - self.intended)
        self.noise = self._rho * self.noise + self._noise_scale * float(self.rng.standard_normal())
        self.force = max(0.0, self.intended + self.noise)
        return self.force

    @declare_params(
        {
            "force": Interval(float, 0.0, limits.MAX_MAGNITUDE),
            "m_pose": Interval(float, 0.0, 1.0),
            "engagement": Interval(float, 0.0, limits.MAX_MAGNITUDE),
            "lifting": Boolean(),
        }
    )
    def activation(
        self, force: float, m_pose: float, engagement: float = 1.0, lifting: bool = False
    ) -> float:
        """True muscle activation (fraction of MVC) for a push ``force`` (N, >= 0) in a pose of
        normalised manipulability ``m_pose`` in [0, 1]: lower manipulability -> more activation for
        the same force; ``engagement`` (>= 0) scales the muscle's share, ``lifting`` adds the load;
        the push's part is scaled by the person's current ``effort`` (see :meth:`observe_assistance`)."""
        if not (
            type(force) is float
            and type(m_pose) is float
            and type(engagement) is float
            and type(lifting) is bool
            and 0.0 <= force <= limits.MAX_MAGNITUDE
            and 0.0 <= m_pose <= 1.0
            and 0.0 <= engagement <= limits.MAX_MAGNITUDE
        ):  # the loop's floats in range take no further check
            check_declared(
                SimulatedPerson.activation, force=force, m_pose=m_pose, engagement=engagement, lifting=lifting
            )
            force, m_pose, engagement = float(force), float(m_pose), float(engagement)
        c = self.config
        a = c.rest_activation
        if lifting:
            a += c.lift_activation
        if force > 0:
            capacity = c.max_force_n * (c.capacity_floor + (1.0 - c.capacity_floor) * m_pose)
            a += engagement * self.effort * force / capacity
        return min(1.0, max(0.0, a))


def _normalised_m(q) -> np.ndarray:
    """Normalised manipulability (sigmoid of Eq. 9 centred on our arm model's medium pose) of the
    noise-free arm angles ``q`` (frames, 4): what a pose truly allows, read by the person's activation."""
    from repro import manipulability as manip  # noqa: PLC0415

    raw = manip.directional_manipulability(manip.arm_jacobian(q))
    return np.atleast_1d(manip.normalize_manipulability(raw, manip.MODEL_CENTER))


def _pose_manipulability(pose_name: str) -> float:
    """Normalised manipulability of a pose's noise-free arm (what the person's activation uses)."""
    from repro.synthetic import human  # noqa: PLC0415

    return float(_normalised_m(np.asarray(human.pose(pose_name).q, dtype=float)[None, :])[0])


_CONFIG = Instance(ExperimentConfig, example=lambda: EXPERIMENTS["multi_metric"])
_POSE = [Instance(str), None]  # a pose name, checked against the known poses by the call
_SHARE = Interval(float, 0.0, 1.0)


@validate_params({"config": _CONFIG, "person_share": _SHARE, "pose": _POSE})
def share_activation(config: ExperimentConfig, person_share: float, pose: str | None = None) -> float:
    """The simulated person's steady activation (fraction of MVC) when they push ``person_share``
    (in [0, 1]) of the desired force in ``pose`` (None: the experiment's first pose).

    The noise-free value of :meth:`SimulatedPerson.activation` for the force ``person_share *
    desired_force_n`` at the start of a run (effort 1), the pose's engagement of the experiment's
    muscle included: the A(t) of Eq. (11) that Eq. (10) compares with A_th.

    Parameters
    ----------
    config : ExperimentConfig
        Gives the person, the desired force, the muscle and the first pose.
    person_share : float
        The person's fraction of the desired force, in [0, 1].
    pose : str, optional
        A pose of ``repro.synthetic.human.POSES``; by default the experiment's first one.

    Returns
    -------
    float
        Activation, fraction of MVC.

    Examples
    --------
    The person's share of 90 % (the robot at minimum assistance) and of 70 %:

    >>> from repro.experiments.closed_loop import experiment, share_activation
    >>> c = experiment("high_manipulability")
    >>> round(share_activation(c, 0.9), 3), round(share_activation(c, 0.7), 3)
    (0.123, 0.098)
    """
    if not isinstance(config, ExperimentConfig):
        raise TypeError(f"config must be an ExperimentConfig, got {type(config).__name__}")
    share = as_finite_float(person_share, "person_share")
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


@validate_params(
    {
        "config": _CONFIG,
        "person_shares": Pair(0.0, 1.0),
        "weight": Interval(float, 0.0, 1.0, closed="neither"),
        "pose": _POSE,
    }
)
def calibrated_threshold(
    config: ExperimentConfig, person_shares=(0.7, 0.9), weight: float = 0.5, pose: str | None = None
) -> float:
    """An activation threshold A_th of Eq. (10) placed between the person's activations at two shares.

    ``A_th = A(s_lo) + weight (A(s_hi) - A(s_lo))`` with A from :func:`share_activation`.  With the
    default person shares 70 % and 90 % (the robot's 30 % and 10 % levels when m is high), the
    person recovers while the robot takes 30 % and fatigues only at 10 %: the Fig. 11 hypothesis (b).

    Parameters
    ----------
    config : ExperimentConfig
        The experiment (its person, desired force, muscle and first pose).
    person_shares : (float, float), default (0.7, 0.9)
        (s_lo, s_hi), the person's fractions of the desired force, 0 <= s_lo < s_hi <= 1.
    weight : float, default 0.5
        Where between the two activations, in (0, 1).
    pose : str, optional
        Pose name (None: the experiment's first pose).

    Returns
    -------
    float

    Examples
    --------
    >>> from repro.experiments.closed_loop import calibrated_threshold, experiment, share_activation
    >>> c = experiment("high_manipulability")
    >>> th = calibrated_threshold(c)
    >>> share_activation(c, 0.7) < th < share_activation(c, 0.9), round(th, 3)
    (True, 0.11)
    """
    if isinstance(person_shares, str) or np.ndim(person_shares) != 1 or len(person_shares) != 2:
        raise ValueError(f"person_shares must be a pair (s_lo, s_hi), got {person_shares!r}")
    lo, hi = (share_activation(config, s, pose) for s in person_shares)
    if not float(person_shares[0]) < float(person_shares[1]):
        raise ValueError(f"person_shares must be increasing, got {person_shares!r}")
    w = as_finite_float(weight, "weight")
    if not 0.0 < w < 1.0:
        raise ValueError(f"weight must lie in (0, 1), got {weight!r}")
    return lo + w * (hi - lo)
