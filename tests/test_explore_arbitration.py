"""The arbitration explorer's callbacks, driven without a front end: their numbers are the library's."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

from repro.arbitration import HIGH_ASSISTANCE, simulate
from repro.emg import activation, linear_envelope
from repro.explore import explorer
from repro.explore.arbitration import (
    ARM_KNOBS,
    FATIGUE_KNOBS,
    FSM_KNOBS,
    explore_arm,
    explore_fatigue,
    explore_fsm,
    explorer_overview,
)
from repro.fatigue import FatigueModel
from repro.manipulability import (
    MODEL_CENTER,
    arm_jacobian,
    directional_manipulability,
    normalize_manipulability,
)
from repro.synthetic.human import hold_profile, synthesize_emg


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.mark.parametrize(
    "knobs",
    [
        {},
        dict(low=0.2, high=0.8, dwell_s=0.0, transition_s=1.0),
        dict(m1=0.1, m2=0.9, m3=0.5, f1=0.9, f2=0.2, f3=0.6, dwell_s=10.0),
        dict(measure_m=False, f1=0.2, f2=0.75, f3=0.1),
        dict(measure_f=False, transition_s=12.0),
    ],
)
def test_fsm_control_is_the_library_fsm(knobs):
    r = explore_fsm(**knobs, duration_s=45.0)
    timing = {k: knobs.get(k, FSM_KNOBS[k][3]) for k in ("low", "high", "dwell_s", "transition_s")}
    np.testing.assert_array_equal(r.a, simulate(r.m, r.f, 200.0, **timing))
    assert np.isnan(r.m).all() == (knobs.get("measure_m") is False)
    assert np.isnan(r.f).all() == (knobs.get("measure_f") is False)
    assert sum(r.time_in_state_s.values()) == pytest.approx(45.0)
    assert r.time_in_state_s[HIGH_ASSISTANCE] == pytest.approx(np.count_nonzero(r.level == 0.9) / 200.0)
    # the profile's first third holds m1 (after the ramp, before the next one)
    if knobs.get("measure_m") is not False:
        assert r.m[int(10 * 200)] == pytest.approx(knobs.get("m1", 0.8))
    frame = r.frame()
    assert list(frame.columns) == ["t_s", "m", "f", "a", "level"] and len(frame) == len(r.a[::10])
    assert r.figure.axes


def test_fatigue_control_is_the_library_chain():
    r = explore_fatigue(
        lift_level=0.4, lift_s=5.0, rest_s=6.0, cycles=2, mvc=0.2, t_end_s=40.0, recovery_rate=0.5
    )
    a_true = hold_profile([(6.0, 0.03), (5.0, 0.4)] * 2 + [(6.0, 0.03)], 1500.0)
    emg = synthesize_emg(a_true, 1500.0, "anterior_deltoid", seed=0).emg
    act = activation(linear_envelope(emg, 1500.0), 0.2)
    v = FatigueModel.from_endurance(40.0, 0.5, 0.05).simulate(act, 1500.0)
    idx = np.round(r.t_s * 1500.0).astype(int) - 1
    np.testing.assert_allclose(r.f, v[idx], rtol=0, atol=1e-15)
    np.testing.assert_allclose(r.activation, act[idx])
    np.testing.assert_array_equal(r.a, simulate(np.full(r.f.size, np.nan), r.f, 200.0))
    assert r.time_high_s == pytest.approx(np.count_nonzero(r.level == 0.9) / 200.0)


def test_fatigue_control_responds_to_its_knobs():
    base = explore_fatigue()
    assert base.time_high_s > 0
    # a larger calibrated MVC reads less activation, hence less fatigue
    assert explore_fatigue(mvc=0.5).f.max() < base.f.max()
    # a longer endurance time (larger C_F) fatigues more slowly
    assert explore_fatigue(t_end_s=150.0).f.max() < base.f.max()
    # faster recovery: lower fatigue after the rests
    assert explore_fatigue(recovery_rate=1.0).f[-1] < base.f[-1]
    # a threshold above the lifts: Eq. (10) never fatigues, the FSM never assists fully
    none = explore_fatigue(activation_threshold=0.3, lift_level=0.2)
    assert none.f.max() == 0.0 and none.time_high_s == 0.0
    # a measured, high manipulability with low fatigue gives minimum assistance at the end
    rested = explore_fatigue(m=0.9, lift_level=0.1, cycles=1)
    assert rested.a[-1] == pytest.approx(0.1)


@pytest.mark.parametrize(
    "angles, where",
    [((90, 0, 90, 90), "middle"), ((0, 0, 0, 0), "high"), ((90, 0, 90, 0), "low"), ((45, 20, 30, 60), None)],
)
def test_arm_control_is_the_library_chain(angles, where):
    r = explore_arm(*angles)
    q = np.deg2rad(angles)
    m = directional_manipulability(arm_jacobian(q))
    assert r.chain.m_raw == pytest.approx(m, rel=1e-9)
    assert r.chain.m_norm == pytest.approx(normalize_manipulability(m, MODEL_CENTER), rel=1e-9)
    if where is not None:
        assert r.interval == where
    assert len(r.frame()) == 3


def test_overview_and_widgets_without_a_front_end():
    o = explorer_overview(seed=1)
    assert set(o.data) == {"fsm", "fatigue", "arm"}
    assert o.fsm.time_in_state_s == explore_fsm().time_in_state_s
    assert len(o.figure.axes) == 4
    for callback, knobs, name, value in (
        (explore_fsm, FSM_KNOBS, "low", 0.2),
        (explore_fatigue, FATIGUE_KNOBS, "mvc", 0.4),
        (explore_arm, ARM_KNOBS, "elbow_deg", 10.0),
    ):
        e = explorer(callback, knobs)
        assert e.calls == 1  # drawn once at the defaults
        assert set(e.controls) == set(knobs)
        e.controls[name].value = value
        assert e.calls == 2  # a change reruns the callback with the new value
    assert e.last.chain.q_true[3] == pytest.approx(np.deg2rad(10.0))


def test_bad_knobs_name_the_argument():
    with pytest.raises(ValueError, match="m2"):
        explore_fsm(m2=1.5)
    with pytest.raises(ValueError, match="low"):
        explore_fsm(low=0.8, high=0.7)
    with pytest.raises(TypeError, match="measure_f"):
        explore_fsm(measure_f="no")
    with pytest.raises(ValueError, match="mvc"):
        explore_fatigue(mvc=0.0)
    with pytest.raises(ValueError, match="cycles"):
        explore_fatigue(cycles=0)
    with pytest.raises(ValueError, match="activation_threshold"):
        explore_fatigue(activation_threshold=2.0)
    with pytest.raises(ValueError, match="floor"):
        explore_arm(floor=-1.0)
