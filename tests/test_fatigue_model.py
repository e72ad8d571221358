"""Paper 2 fatigue model (Eq. 10-12): closed forms, streaming == batch, calibration ground truth."""

import math

import numpy as np
import pytest

from repro.fatigue import (
    DEFAULT_THRESHOLD,
    FatigueModel,
    calibrate_endurance,
    calibrate_mvc,
    fatigue_capacity,
)


def test_capacity_for_the_papers_numbers():
    # Eq. (12): C_F = -0.3 T_end / log(1 - 0.993)
    assert fatigue_capacity(40.0) == pytest.approx(0.3 * 40.0 / -math.log(0.007), rel=1e-15)
    assert fatigue_capacity(40.0) == pytest.approx(2.41846, abs=1e-5)
    assert fatigue_capacity(94.6) == pytest.approx(5.71965, abs=1e-5)
    # holding 0.3 MVC for T_end from rest reaches V = 0.993 (the definition behind Eq. 12)
    model = FatigueModel(fatigue_capacity(40.0), 0.1)
    v = model.simulate(np.full(40 * 1500, 0.3), 1500.0)
    assert v[-1] == pytest.approx(0.993, abs=1e-12)


def _closed_form(levels, durations, capacity, rate, threshold, v0=0.0):
    """V at the end of each constant segment, by hand."""
    v, out = v0, []
    for a, d in zip(levels, durations):
        if a >= threshold:
            v = 1 - (1 - v) * math.exp(-a * d / capacity)
        else:
            v = v * math.exp(-rate * d / capacity)
        out.append(v)
    return out


@pytest.mark.parametrize("fs", [30.0, 200.0, 1500.0])
def test_piecewise_constant_closed_form_at_any_rate(fs):
    levels = [0.5, 0.0, 0.8, 0.03, 1.0, 0.2]
    durations = [10.0, 20.0, 4.0, 6.0, 2.0, 8.0]
    cap, rate = fatigue_capacity(40.0), 0.5
    model = FatigueModel(cap, rate)
    a = np.concatenate([np.full(int(round(d * fs)), lv) for lv, d in zip(levels, durations)])
    v = model.simulate(a, fs)
    ends = np.cumsum([int(round(d * fs)) for d in durations]) - 1
    np.testing.assert_allclose(
        v[ends], _closed_form(levels, durations, cap, rate, DEFAULT_THRESHOLD), rtol=0, atol=1e-12
    )
    assert v.min() >= 0 and v.max() <= 1


def test_exact_step_keeps_v_in_unit_interval_at_coarse_rates():
    # Euler would overshoot 1 with A dt / C > 1; the exact step cannot.
    model = FatigueModel(0.05, 0.5)
    v = model.simulate(np.r_[np.ones(20), np.zeros(20)], fs=1.0)
    assert v.max() <= 1.0 and v.min() >= 0.0 and v[19] > 0.999


def test_streaming_equals_batch_and_multichannel():
    rng = np.random.default_rng(0)
    a = np.clip(rng.random((3000, 3)) * 0.4, 0, 1)
    model = FatigueModel(fatigue_capacity(94.6), 0.1)
    batch = model.simulate(a, 1500.0, v0=np.array([0.0, 0.2, 0.5]))
    model.reset(np.array([0.0, 0.2, 0.5]))
    stream = np.array([model.update(row, rate_hz=1500.0) for row in a])
    np.testing.assert_allclose(stream, batch, rtol=0, atol=1e-13)
    # scalar streaming (fast path) and chunk-wise streaming
    single = FatigueModel(fatigue_capacity(94.6), 0.1)
    s1 = np.array([single.update(float(x), rate_hz=1500.0) for x in a[:, 0]])
    single.reset()
    s2 = np.concatenate([single.update_chunk(a[i : i + 8, 0], 1500.0) for i in range(0, 3000, 8)])
    np.testing.assert_allclose(s1, batch[:, 0], atol=1e-13)
    np.testing.assert_allclose(s2, batch[:, 0], atol=1e-13)
    assert single.state == pytest.approx(batch[-1, 0], abs=1e-13)


def test_per_channel_update_is_the_scalar_step_number_for_number():
    """The compiled per-channel step (repro.fatigue._kernel) gives each channel exactly what the
    scalar step gives it (both use the C library's exp), from a shared or a per-channel V; a bad
    activation anywhere in the array moves no channel."""
    rng = np.random.default_rng(7)
    a = rng.random((200, 8)) * 0.6
    multi, singles = (
        FatigueModel(fatigue_capacity(40.0), 0.3),
        [FatigueModel(fatigue_capacity(40.0), 0.3) for _ in range(8)],
    )
    for row in a:
        got = multi.update(row, rate_hz=200.0)
        expected = [m.update(float(x), rate_hz=200.0) for m, x in zip(singles, row)]
        assert np.array_equal(got, expected)
    assert got is not multi.state  # the returned V is a copy of the state
    bad = a[0].copy()
    bad[5] = np.nan
    before = multi.state.copy()
    with pytest.raises(ValueError, match="activation"):
        multi.update(bad, rate_hz=200.0)
    assert np.array_equal(multi.state, before)
    multi.reset(0.25)  # one V for every channel
    assert np.array_equal(
        multi.update(a[0], rate_hz=200.0),
        [FatigueModel(fatigue_capacity(40.0), 0.3, state=0.25).update(float(x), rate_hz=200.0) for x in a[0]],
    )


def test_threshold_switches_modes():
    model = FatigueModel(2.0, 0.5, activation_threshold=0.1)
    model.reset(0.5)
    assert model.update(0.0999, rate_hz=1.0) < 0.5  # recovery below the threshold
    model.reset(0.5)
    assert model.update(0.1, rate_hz=1.0) > 0.5  # fatigue at the threshold (A >= A_th)


def test_bad_input():
    with pytest.raises(ValueError, match="t_end_s"):
        fatigue_capacity(0.0)
    with pytest.raises(ValueError, match="capacity"):
        FatigueModel(-1.0, 0.1)
    with pytest.raises(ValueError, match="activation_threshold"):
        FatigueModel(1.0, 0.1, activation_threshold=1.5)
    model = FatigueModel(1.0, 0.1)
    with pytest.raises(ValueError, match="activation"):
        model.update(1.2, rate_hz=100.0)
    with pytest.raises(ValueError, match="activation"):
        model.update(float("nan"), rate_hz=100.0)
    with pytest.raises(ValueError, match="rate_hz"):
        model.update(0.3, rate_hz=0.0)
    with pytest.raises(ValueError, match="rate_hz"):
        model.update(0.3, rate_hz=float("inf"))
    with pytest.raises(TypeError):
        model.update(0.3, 0.01)  # a time step in the rate's place fails loudly
    with pytest.raises(ValueError, match="activation"):
        model.simulate(np.array([0.1, np.nan]), 100.0)
    with pytest.raises(ValueError, match="mvc"):
        calibrate_endurance(np.ones(100), 100.0, mvc=0.0)
    with pytest.raises(ValueError, match="never enters"):
        calibrate_endurance(np.zeros(100), 100.0, mvc=1.0)
    with pytest.raises(ValueError, match="recordings"):
        calibrate_mvc([np.array([0.0, np.nan, 0.0])], 1500.0)
    with pytest.raises(ValueError, match="fs"):
        calibrate_mvc([np.ones(100)], 30.0)


def test_update_rate_is_one_period_and_matches_step_factors():
    model = FatigueModel(2.0, 0.5, activation_threshold=0.1)
    v = model.update(0.4, rate_hz=4.0)  # one period of 0.25 s at A = 0.4
    assert v == pytest.approx(1.0 - np.exp(-0.4 * 0.25 / 2.0), rel=1e-14)
    factor, fatiguing = model.step_factors(np.array([0.4, 0.05]), rate_hz=4.0)
    np.testing.assert_allclose(factor, np.exp(-np.array([0.4, 0.5]) * 0.25 / 2.0), rtol=1e-14)
    assert fatiguing.tolist() == [True, False]
    # per-channel updates agree with the scalar path
    multi = FatigueModel(2.0, 0.5, activation_threshold=0.1)
    multi.reset(np.zeros(2))
    out = multi.update(np.array([0.4, 0.05]), rate_hz=4.0)
    assert out[0] == pytest.approx(v, rel=1e-14) and out[1] == 0.0


def test_per_block_path_is_update_chunk_number_for_number():
    """The EMG chain's private per-block step (rate fixed, activation known in [0, 1]) gives
    exactly what the validated update_chunk gives, block after block, state included."""
    rng = np.random.default_rng(11)
    th = 0.05
    public, fast = (
        FatigueModel(fatigue_capacity(40.0), 0.5, th),
        FatigueModel(fatigue_capacity(40.0), 0.5, th),
    )
    fs = 1500.0
    for n in (1, 7, 50, 50, 3, 256, 50, 1000):
        a = rng.random(n) * rng.choice([0.08, 0.4, 1.0])
        a[rng.random(n) < 0.2] = th  # exactly at the threshold: fatigue (A >= A_th)
        a[rng.random(n) < 0.1] = 0.0
        a[rng.random(n) < 0.05] = 1.0
        expected = public.update_chunk(a, fs)
        got = fast._chunk_1d(a, 1.0 / fs)
        assert np.array_equal(got, expected)
        assert type(fast.state) is float and fast.state == public.state
    assert 0.0 < fast.state < 1.0


# Eq. (10) has no equilibrium below 1 while the activation stays above the threshold: this is why
# an unchanging simulated person reaches the high-fatigue state in every loop of the Fig. 11
# experiment (whatever constant A > A_th the person holds, V rises monotonically towards 1; it only
# recovers when A drops below A_th).


@pytest.mark.parametrize("activation", [0.051, 0.1, 0.3, 0.6, 1.0])
@pytest.mark.parametrize("recovery_rate", [0.1, 0.5])
def test_v_rises_monotonically_to_one_above_threshold(activation, recovery_rate):
    fs = 50.0
    model = FatigueModel(fatigue_capacity(60.0), recovery_rate, activation_threshold=0.05)
    # Long enough for V to pass 0.999 at the weakest activation: t = -C_F ln(1e-3) / A.
    duration_s = -model.capacity * np.log(1e-3) / activation
    v = model.simulate(np.full(int(duration_s * fs) + 2, activation), fs, v0=0.2)
    assert np.all(np.diff(v) > 0), "V must rise at every step while A > A_th"
    assert v[-1] > 0.999
    assert v[-1] < 1.0


@pytest.mark.parametrize("activation", [0.0, 0.02, 0.049])
def test_v_decays_below_threshold(activation):
    model = FatigueModel(fatigue_capacity(60.0), 0.5, activation_threshold=0.05)
    v = model.simulate(np.full(2000, activation), 50.0, v0=0.8)
    assert np.all(np.diff(v) < 0) and v[-1] < 0.8
