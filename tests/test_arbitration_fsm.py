"""Paper 2's arbitration FSM in time (repro.arbitration.fsm): level table, hysteresis, dwell,
transitions, and input errors."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from test_arbitration_levels import PAPER_TABLE, VALUES

from repro.arbitration import (
    Arbiter,
    interval,
    pre_experiment,
    simulate,
    state_conditions,
    target_level,
)

RATE = 200.0
N_RAMP = 1000  # 5 s at 200 Hz


def settle(arb: Arbiter, m, f, seconds: float = 12.0) -> float:
    for _ in range(int(seconds * RATE)):
        a = arb.step(m, f)
    return a


@pytest.mark.parametrize("mi,fi", sorted(PAPER_TABLE))
def test_level_table_steady_state(mi, fi):
    arb = Arbiter()
    a = settle(arb, VALUES[mi], VALUES[fi])
    assert arb.level == PAPER_TABLE[(mi, fi)]
    assert a == pytest.approx(PAPER_TABLE[(mi, fi)], abs=1e-12)
    assert target_level(VALUES[mi], VALUES[fi]) == PAPER_TABLE[(mi, fi)]


def test_initial_state_is_zero_until_a_metric_arrives():
    arb = Arbiter()
    assert arb.level == 0.0 and arb.state == "initial"
    assert all(arb.step(None, None) == 0.0 for _ in range(500))
    arb.step(0.9, None)
    assert arb.level == 0.1  # the first measured sample starts the transition at once


def test_fatigue_hysteresis_holds_maximum_assistance_until_f_below_low():
    arb = Arbiter()
    settle(arb, 0.85, 0.1)
    assert arb.level == 0.1
    settle(arb, 0.85, 0.8)  # f high -> 0.9 whatever m is
    assert arb.level == 0.9 and arb.latched
    levels = []
    for f in np.linspace(0.8, 0.31, 4000):  # f back through the middle interval: still 0.9
        arb.step(0.85, float(f))
        levels.append(arb.level)
    assert set(levels) == {0.9}
    settle(arb, 0.85, 0.29)  # below low: straight to m-high/f-low, skipping 0.3
    assert arb.level == 0.1 and not arb.latched


def test_hysteresis_skips_intermediate_states_in_the_pre_experiment():
    data = pre_experiment(rate_hz=RATE)
    visited = {p: [k for k, _ in itertools.groupby(g["level"])] for p, g in data.groupby("panel")}
    assert visited["(0,0)"] == [0.9]  # conservative: m low
    assert visited["(0,1)"] == [0.3, 0.6, 0.9, 0.3]
    assert visited["(0,2)"] == [0.1, 0.3, 0.9, 0.1]
    assert visited["(0,3)"] == [0.1, 0.5, 0.9, 0.1]  # single-metric (m not measured)
    assert visited["(1,0)"] == [0.9, 0.3, 0.1, 0.3, 0.9]
    assert visited["(1,1)"] == [0.9, 0.6, 0.3, 0.6, 0.9]
    assert visited["(1,2)"] == [0.9]  # f high: latched at 0.9 whatever m does
    assert visited["(1,3)"] == [0.9, 0.5, 0.1, 0.5, 0.9]
    # On the way down, 0.9 is held until f < 0.3 in every left panel.
    for p in ("(0,1)", "(0,2)", "(0,3)"):
        g = data[data.panel == p]
        peak = g.f.idxmax()
        falling = g.loc[peak:]
        release = falling[falling.level != 0.9].index[0]
        assert falling.loc[release, "f"] < 0.3 <= falling.loc[release - 1, "f"]


def test_dwell_defers_a_new_transition_for_five_seconds():
    arb = Arbiter()
    settle(arb, 0.85, 0.1)  # 0.1
    arb.step(0.5, 0.1)  # -> 0.3 starts now
    assert arb.level == 0.3
    for _ in range(int(5 * RATE) - 1):
        arb.step(0.1, 0.1)  # m low wants 0.9, but the dwell holds the state
        assert arb.level == 0.3
    arb.step(0.1, 0.1)
    assert arb.level == 0.9  # exactly 5 s after the previous transition started


@pytest.mark.parametrize(
    "start,end",
    [
        (0.1, 0.9),
        (0.9, 0.1),
        (0.3, 0.6),
        (0.6, 0.3),
        (0.1, 0.3),
        (0.9, 0.6),
        (0.0, 0.1),
        (0.1, 0.5),
        (0.5, 0.9),
    ],
)
def test_every_transition_completes_in_five_seconds(start, end):
    arb = Arbiter()
    arb._level = arb._a = start  # a settled state without a 5 s warm-up
    m, f = next((VALUES[k[0]], VALUES[k[1]]) for k, v in PAPER_TABLE.items() if v == end)
    out = np.array([arb.step(m, f) for _ in range(N_RAMP + 200)])
    assert out[N_RAMP - 1] == end  # done after 1000 steps = 5 s
    assert np.all(out[N_RAMP - 1 :] == end)
    inside = out[: N_RAMP - 1]
    lo, hi = min(start, end), max(start, end)
    assert np.all((inside > lo) & (inside < hi))
    steps = np.diff(np.concatenate([[start], out[:N_RAMP]]))
    assert np.all(np.sign(steps) == np.sign(end - start))  # monotone
    # Continuous: no step larger than a sixth of the jump (the sigmoid's steepest 1/200 s).
    assert np.max(np.abs(steps)) < abs(end - start) / 6


def test_transition_follows_the_papers_sigmoid_for_the_full_range_step():
    arb = Arbiter()
    arb._level = arb._a = 0.1
    out = np.array([arb.step(0.1, 0.1) for _ in range(N_RAMP)])
    a0, at = 0.1, 0.9
    r = a0 + (at - a0) * np.arange(1, N_RAMP + 1) / N_RAMP
    paper = a0 + (at - a0) / (1 + np.exp(-(r - (a0 + at) / 2) / 0.02))
    assert np.max(np.abs(out - paper)) < 3e-9


def test_eq1_read_literally_never_leaves_a0():
    """Why we do not implement Eq. (1)-(2) verbatim: feeding a(t) into E(t) freezes a at a_0."""
    a0, at, a = 0.1, 0.9, 0.1
    for _ in range(2000):
        e = -((a0 + at) / 2 - (a + (at - a0) / 1000)) / 0.02
        a = a0 + (at - a0) * (1 - 1 / (1 + math.exp(e)))
    assert a == pytest.approx(0.1000000017, abs=1e-10)


def test_simulate_equals_stepping():
    rng = np.random.default_rng(3)
    m = np.clip(np.cumsum(rng.normal(0, 0.01, 6000)) + 0.5, 0, 1)
    f = np.clip(np.cumsum(rng.normal(0, 0.01, 6000)) + 0.4, 0, 1)
    f[1000:1500] = np.nan  # fatigue not measured for 2.5 s
    arb = Arbiter()
    stepped = np.array([arb.step(mm, None if np.isnan(ff) else ff) for mm, ff in zip(m, f)])
    np.testing.assert_array_equal(simulate(m, f), stepped)


def test_losing_fatigue_releases_the_latch():
    arb = Arbiter()
    settle(arb, 0.85, 0.9)
    assert arb.latched
    settle(arb, 0.85, None)
    assert not arb.latched and arb.level == 0.1  # manipulability alone, high -> 0.1


def test_level_is_read_only():
    arb = Arbiter()
    with pytest.raises(AttributeError):
        arb.level = 0.5


@pytest.mark.parametrize(
    "m,f,name", [(1.2, 0.5, "m"), (-0.1, 0.5, "m"), (0.5, 1.01, "f"), (0.5, float("inf"), "f")]
)
def test_step_rejects_out_of_range(m, f, name):
    with pytest.raises(ValueError, match=rf"^Arbiter.step: {name}="):
        Arbiter().step(m, f)


def test_step_rejects_non_numbers():
    with pytest.raises(TypeError, match="^Arbiter.step: m='high'"):
        Arbiter().step("high", 0.5)
    with pytest.raises(TypeError, match="^Arbiter.step: f=True"):
        Arbiter().step(0.5, True)


def test_simulate_rejects_bad_arrays():
    with pytest.raises(ValueError, match=r"^simulate: m=.*\(got shape \(10, 2\)"):
        simulate(np.zeros((10, 2)), np.zeros(10))
    with pytest.raises(ValueError, match="^f must have the same length"):
        simulate(np.zeros(10), np.zeros(9))
    with pytest.raises(ValueError, match=r"f must lie in \[0, 1\]"):
        simulate(np.zeros(10), np.full(10, 2.0))
    with pytest.raises(ValueError, match=r"^simulate: m=.*\(got infinite values\)"):
        simulate(np.full(10, np.inf), np.zeros(10))


@pytest.mark.parametrize(
    "kwargs",
    [dict(rate_hz=0), dict(low=0.7, high=0.3), dict(low=0.0), dict(dwell_s=-1), dict(transition_s=0)],
)
def test_bad_parameters(kwargs):
    with pytest.raises(ValueError):
        Arbiter(**kwargs)


def test_a_very_steep_sigmoid_does_not_overflow():
    """steepness 5e-4 made exp() overflow mid-run; the step it approaches is exact."""
    arb = Arbiter(steepness=5e-4)
    out = np.array([arb.step(0.1, 0.9) for _ in range(3000)])
    assert np.all(np.isfinite(out)) and out[-1] == 0.9
    assert np.all(np.diff(out) >= 0)
    half = int(round(arb.transition_s * arb.rate_hz / 2))
    assert out[half - 12] == pytest.approx(0.0, abs=1e-6) and out[half + 12] == pytest.approx(0.9, abs=1e-6)


def test_a_transition_of_zero_height_is_finite():
    """With no dwell a transition can start where a already is (a0 == level): no 0 / 0."""
    m = np.r_[np.full(300, 0.5), [0.9], np.full(300, 0.5)]
    a = simulate(m, np.full(m.size, np.nan), dwell_s=0.0, transition_s=1.0, steepness=1e-6)
    assert np.all(np.isfinite(a)) and a[-1] == 0.5


def test_thresholds_are_checked_by_name():
    with pytest.raises(TypeError, match="low"):
        Arbiter(low="0.3")
    with pytest.raises(ValueError, match="high"):
        Arbiter(high=float("nan"))


def test_reversed_thresholds_are_refused_by_one_rule():
    """Arbiter and state_conditions share check_ordered: the same message names low and high."""
    for call in (Arbiter, state_conditions, interval):
        kwargs = dict(low=0.8, high=0.2) if call is not interval else dict(value=0.5, low=0.8, high=0.2)
        with pytest.raises(ValueError, match=r"low=0.8 is not allowed; it must be below high=0.2"):
            call(**kwargs)


def test_dwell_is_counted_from_the_start_of_a_transition():
    """Our reading (the paper does not say): with dwell 5 s and transition 5 s, a second change of
    metrics right after the first transition ends starts the next transition at once."""
    rate = 200.0
    n1 = int(5.0 * rate)  # the 0 -> 0.1 transition from the initial state takes 5 s
    m = np.r_[np.full(n1 + 1, 0.9), np.full(4000, 0.1)]
    arb = Arbiter(rate_hz=rate)
    levels = []
    for mm in m:
        arb.step(mm, None)
        levels.append(arb.level)
    # the switch to 0.9 is requested at step n1 + 1, 5 s after the first transition started
    assert levels[n1] == 0.1 and levels[n1 + 1] == 0.9
