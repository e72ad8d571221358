"""The simulated person of paper 2's closed loop (repro.experiments.closed_loop.person): the Fig. 11
hypotheses (a), an adapting person, and (b), an activation threshold calibrated on the person."""

from __future__ import annotations

import numpy as np
import pytest

from repro import manipulability as manip
from repro.experiments.closed_loop import (
    PersonConfig,
    SimulatedPerson,
    calibrated_threshold,
    experiment,
    run_experiment,
    share_activation,
)
from repro.synthetic import human


def _person(**changes):
    return SimulatedPerson(PersonConfig(force_noise_n=0.0, **changes), 50.0, 200.0, np.random.default_rng(0))


# -- (a) the adapting person ---------------------------------------------------------------------


def test_effort_adapts_once_per_high_assistance_episode():
    p = _person(effort_adaptation=0.6)
    for level in (0.0, 0.1, 0.3, 0.9, 0.9, 0.9, 0.1, 0.3, 0.9, 0.3, 0.1):
        p.observe_assistance(level)
    assert p.rest_episodes == 2
    assert p.effort == pytest.approx(0.36, rel=1e-12)
    c = p.config
    capacity = c.max_force_n * (c.capacity_floor + (1 - c.capacity_floor) * 0.8)
    assert p.activation(20.0, 0.8) == pytest.approx(c.rest_activation + 0.36 * 20.0 / capacity, rel=1e-12)
    # still inside an episode: no adaptation until the robot hands the force back
    q = _person(effort_adaptation=0.5)
    for level in (0.1, 0.9, 0.9):
        q.observe_assistance(level)
    assert q.effort == 1.0 and q.rest_episodes == 0


def test_the_unchanging_person_is_bit_identical_to_the_formula():
    p = _person()
    for level in (0.1, 0.9, 0.1, 0.9, 0.3):
        p.observe_assistance(level)
    c = p.config
    for force, m in [(45.0, 1.0), (5.1, 0.3), (33.3, 0.55)]:
        capacity = c.max_force_n * (c.capacity_floor + (1.0 - c.capacity_floor) * m)
        assert p.activation(force, m) == c.rest_activation + 1.0 * force / capacity
    assert p.effort == 1.0 and p.rest_episodes == 2


@pytest.mark.parametrize("value", [0.0, -0.1, 1.2])
def test_effort_adaptation_is_checked(value):
    with pytest.raises(ValueError, match="effort_adaptation"):
        PersonConfig(effort_adaptation=value)


def test_adaptation_lowers_the_activation_after_a_rest_in_closed_loop():
    # The FSM is driven by hand: f high for 1 s (latched maximum assistance), then low.
    config = experiment("high_manipulability", person=PersonConfig(effort_adaptation=0.5))
    r = run_experiment(config, duration_s=18.0, metrics=lambda t: (1.0, 0.8 if t < 1.0 else 0.0))
    c = r.control
    rest = config.person.rest_activation
    per_newton = (c["activation_true"] - rest) / c["human_force_N"]
    left = np.flatnonzero((c["level"].shift() == 0.9) & (c["level"] < 0.9))
    assert left.size == 1
    i = int(left[0])
    before = per_newton.iloc[:i][c["human_force_N"].iloc[:i] > 1.0]
    after = per_newton.iloc[i + 1 :][c["human_force_N"].iloc[i + 1 :] > 1.0]
    assert np.allclose(after / before.mean(), 0.5, rtol=1e-6)


# -- (b) the calibrated threshold ----------------------------------------------------------------


def test_share_activation_matches_the_person_model():
    config = experiment("high_manipulability")
    c = config.person
    m = float(
        manip.normalize_manipulability(
            manip.directional_manipulability(manip.arm_jacobian(np.array([human.pose("D_HMP").q]))),
            getattr(manip, "MODEL_CENTER", manip.PAPER_CENTER),
        )[0]
    )
    for share in (0.0, 0.1, 0.7, 1.0):
        capacity = c.max_force_n * (c.capacity_floor + (1 - c.capacity_floor) * m)
        want = c.rest_activation + share * 50.0 / capacity
        assert share_activation(config, share) == pytest.approx(want, rel=1e-12)
    # the latissimus works 1.5 times harder in the sideways pose
    mm = experiment("multi_metric")
    side = share_activation(mm, 0.5, "D_MMP_SIDEWAYS") - mm.person.rest_activation
    front = share_activation(mm, 0.5, "D_MMP") - mm.person.rest_activation
    assert side == pytest.approx(1.5 * front, rel=1e-12)


def test_calibrated_threshold_lies_between_the_two_activations():
    config = experiment("high_manipulability")
    lo, hi = share_activation(config, 0.7), share_activation(config, 0.9)
    assert calibrated_threshold(config) == pytest.approx((lo + hi) / 2, rel=1e-12)
    assert calibrated_threshold(config, weight=0.25) == pytest.approx(lo + 0.25 * (hi - lo), rel=1e-12)
    assert lo < calibrated_threshold(config) < hi


def test_threshold_and_share_reject_bad_input():
    config = experiment("high_manipulability")
    with pytest.raises(ValueError, match="person_share"):
        share_activation(config, 1.5)
    with pytest.raises(ValueError, match="person_share"):
        share_activation(config, float("nan"))
    with pytest.raises(TypeError, match="config"):
        share_activation("high_manipulability", 0.5)
    with pytest.raises(ValueError, match="unknown pose"):
        share_activation(config, 0.5, "SQUAT")
    with pytest.raises(ValueError, match="weight"):
        calibrated_threshold(config, weight=1.0)
    with pytest.raises(ValueError, match="person_shares"):
        calibrated_threshold(config, (0.9, 0.7))
    with pytest.raises(TypeError, match="person_shares"):
        calibrated_threshold(config, (0.7,))
