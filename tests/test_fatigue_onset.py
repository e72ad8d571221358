"""Onset of fatigue (cubic inflection) and trial weights: exact cubics, numpy, synthetic sessions."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
import pytest

from repro.fatigue import (
    COLLAPSE_SHARE,
    PAPER_WEIGHTS,
    TREND_ALPHA,
    OnsetResult,
    OnsetWarning,
    fatigue_onset,
    feature_by_trial,
    trial_weights,
)
from repro.synthetic.semg import semg_session

TRIALS = np.arange(1, 31)


def cubic(t, a, b, c, d):
    return a * t**3 + b * t**2 + c * t + d


def test_exact_cubic_recovers_coefficients_and_inflection():
    a, b, c, d = -0.002, 0.093, -0.6, 10.0  # inflection -b / 3a = 15.5
    t = np.repeat(TRIALS, 7)  # several windows per trial
    res = fatigue_onset(t, cubic(t, a, b, c, d))
    np.testing.assert_allclose(res.coefficients, [d, c, b, a], rtol=1e-9, atol=1e-12)
    assert res.onset == pytest.approx(-b / (3 * a), rel=1e-10)
    assert res.ok and res.in_range and not res.degenerate and res.rising
    np.testing.assert_array_equal(res.trials, TRIALS)
    np.testing.assert_allclose(res.fitted, cubic(TRIALS, a, b, c, d), rtol=1e-10)
    np.testing.assert_allclose(res.polynomial(TRIALS), res.fitted)


def test_matches_numpy_polyfit():
    rng = np.random.default_rng(0)
    t = rng.uniform(1, 30, 200)
    v = np.tanh((t - 14) / 4) + 0.1 * rng.standard_normal(t.size)
    res = fatigue_onset(t, v)
    p = np.polyfit(t, v, 3)  # highest degree first
    np.testing.assert_allclose(res.coefficients[::-1], p, rtol=1e-8)
    assert res.onset == pytest.approx(-p[1] / (3 * p[0]), rel=1e-8)


def test_onset_outside_the_trials_is_flagged():
    res = fatigue_onset(TRIALS, cubic(TRIALS, 0.001, -0.15, 0.0, 1.0))  # inflection at 50
    assert res.onset == pytest.approx(50.0)
    assert not res.in_range and not res.ok
    with pytest.raises(ValueError, match="outside the observed trials"):
        trial_weights(res)


@pytest.mark.parametrize("values", [0.3 * TRIALS**2 - TRIALS + 2, 2 * TRIALS + 1.0, np.full(30, 4.0)])
def test_degenerate_cubic_is_flagged(values):
    res = fatigue_onset(TRIALS, values)
    assert res.degenerate and not res.ok and np.isnan(res.onset)
    with pytest.raises(ValueError, match="degenerate"):
        trial_weights(res)


def test_onset_within_two_trials_on_synthetic_sessions():
    # the ground-truth bound: at least 9 of 10 seeds.  Measured: all 10, max error 1.2 trials.
    errors = []
    for seed in range(10):
        data = semg_session(seed)
        feat = feature_by_trial(data.recordings, data.fs, channel=data.biceps_channel, band=0, window_s=2.0)
        res = fatigue_onset(feat.trial, feat.value)
        assert res.rising
        errors.append(abs(res.onset - data.onset_trial))
    errors = np.array(errors)
    assert np.sum(errors <= 2.0) >= 9, errors


def test_trial_weights_mapping_and_selection():
    res = fatigue_onset(TRIALS, 1.0 / (1.0 + np.exp(-(TRIALS - 15.3) / 3.0)))
    w = trial_weights(res)
    assert np.all((w.factors > 0) & (w.factors <= 1))
    assert w.factors.max() == pytest.approx(1.0) and w.factors.min() == pytest.approx(0.1)
    # monotone (default): fatigue accumulates, the factor never rises from one trial to the next
    assert np.all(np.diff(w.factors) <= 0)
    # without it, the factor falls exactly as the fitted curve rises (the cubic dips near trial 1)
    raw = trial_weights(res, monotone=False)
    order = np.argsort(res.fitted)
    assert np.all(np.diff(raw.factors[order]) <= 1e-12)
    assert raw.factors[0] < 1.0 and w.factors[0] == pytest.approx(1.0)
    assert w.trials.size == 6
    assert np.sum(w.trials < res.onset) == 3 and np.sum(w.trials > res.onset) == 3
    assert np.all(np.diff(w.trials) > 0)
    assert w.trials[0] == 1 and w.trials[-1] == 30
    np.testing.assert_allclose(w.weights, w.factors[w.trials - 1])
    assert w.preset is None
    frame = w.as_frame()
    assert list(frame.columns) == ["trial", "weight", "factor", "before_onset"]
    assert frame.before_onset.tolist() == [True] * 3 + [False] * 3


def test_paper_preset_and_custom_preset():
    res = fatigue_onset(TRIALS, np.tanh((TRIALS - 16) / 5.0))
    w = trial_weights(res, preset="paper")
    assert PAPER_WEIGHTS == (0.9, 0.8, 0.7, 0.4, 0.3, 0.2)
    np.testing.assert_array_equal(w.weights, PAPER_WEIGHTS)
    assert w.preset == "paper"
    custom = trial_weights(res, n_before=2, n_after=2, preset=[1.0, 0.9, 0.2, 0.1])
    assert custom.preset == "custom" and custom.trials.size == 4
    falling = trial_weights(fatigue_onset(TRIALS, -np.tanh((TRIALS - 16) / 5.0), increasing=False))
    np.testing.assert_allclose(falling.factors, w.factors)


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"preset": "paper", "n_before": 2}, "n_before=3"),
        ({"preset": "nice"}, "preset"),
        ({"preset": [0.5] * 5}, "6 weights"),
        ({"preset": [1.2, 0.8, 0.7, 0.4, 0.3, 0.2]}, r"\(0, 1\]"),
        ({"floor": 1.5}, "floor"),
        ({"n_before": 20}, "n_before=20"),
        ({"n_after": 0}, "n_after"),
    ],
)
def test_trial_weights_bad_arguments(kwargs, match):
    res = fatigue_onset(TRIALS, np.tanh((TRIALS - 16) / 5.0))
    with pytest.raises(ValueError, match=match):
        trial_weights(res, **kwargs)


def test_trial_weights_needs_an_onset_result():
    with pytest.raises(TypeError, match="OnsetResult"):
        trial_weights(15.0)
    assert isinstance(fatigue_onset(TRIALS, TRIALS**3.0), OnsetResult)


@pytest.mark.parametrize(
    "trial,value,match",
    [
        ([1, 2, 3], [1.0, 2.0, 3.0], "at least 4 distinct trials"),
        ([1, 1, 2, 2, 3, 3], np.arange(6.0), "at least 4 distinct trials"),
        ([], [], r"trial=\[\] is not allowed.*fewer than 1"),
        (np.arange(1, 11), np.arange(9.0), "same length"),
        (np.arange(1, 11), np.r_[np.arange(9.0), np.nan], "NaN"),
        (np.r_[np.arange(1, 10), np.inf], np.arange(10.0), "NaN or infinite"),
        (np.ones((5, 2)), np.ones(5), "dimension"),
    ],
)
def test_fatigue_onset_bad_input(trial, value, match):
    with pytest.raises(ValueError, match=match):
        fatigue_onset(trial, value)


def test_feature_by_trial_bad_input():
    rec = [np.random.default_rng(0).standard_normal((2000, 8))]
    with pytest.raises(ValueError, match="at least one trial"):
        feature_by_trial([], 200.0)
    with pytest.raises(ValueError, match="channel=9"):
        feature_by_trial(rec, 200.0, channel=9)
    with pytest.raises(ValueError, match="feature"):
        feature_by_trial(rec, 200.0, feature="rms")
    with pytest.raises(ValueError, match="band=5"):
        feature_by_trial(rec, 200.0, band=5)
    with pytest.raises(ValueError, match="shorter than one window"):
        feature_by_trial([np.zeros((100, 8))], 200.0)
    with pytest.raises(ValueError, match=r"recordings\[2\] needs at least 1 samples"):
        feature_by_trial([rec[0], np.empty((0, 8))], 200.0)
    table = feature_by_trial(rec * 2, 200.0, trials=[3, 7])
    assert sorted(table.trial.unique()) == [3, 7] and table.value.notna().all()


# --- trust flags ---------------------------------------------------------------------------------


def _windows(values, per_trial=10, noise=0.0, seed=0):
    rng = np.random.default_rng(seed)
    t = np.repeat(TRIALS, per_trial)
    return t, np.repeat(values, per_trial) + noise * rng.standard_normal(t.size)


def test_clear_logistic_trend_is_trusted_without_warning():
    t, v = _windows(1 / (1 + np.exp(-(TRIALS - 15.0) / 2.0)), noise=0.2)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = fatigue_onset(t, v)
    assert res.trusted and res.reasons == () and res.significant and res.rising
    assert res.r_squared > 0.9 and res.p_value < 1e-6
    assert res.onset == pytest.approx(15.0, abs=1.0)


def test_no_trend_is_not_trusted_and_warns():
    t, v = _windows(np.zeros(TRIALS.size), noise=1.0, seed=3)
    with pytest.warns(OnsetWarning, match="too weak against the spread"):
        res = fatigue_onset(t, v)
    assert not res.trusted and not res.significant and res.p_value >= TREND_ALPHA
    assert any("too weak" in r for r in res.reasons)


def test_trend_test_equals_the_f_test_of_a_cubic_on_the_trial_means():
    from scipy import stats

    t, v = _windows(0.02 * TRIALS + 0.3 * np.sin(TRIALS / 4.0), noise=0.5, seed=1)
    res = fatigue_onset(t, v, warn=False)
    means = v.reshape(TRIALS.size, -1).mean(axis=1)
    p = np.polyfit(TRIALS, means, 3)  # equal windows per trial: the same cubic as on the windows
    rss = np.sum((means - np.polyval(p, TRIALS)) ** 2)
    tss = np.sum((means - means.mean()) ** 2)
    f = ((tss - rss) / 3) / (rss / (TRIALS.size - 4))
    assert res.r_squared == pytest.approx(1 - rss / tss, rel=1e-9)
    assert res.p_value == pytest.approx(stats.f.sf(f, 3, TRIALS.size - 4), rel=1e-7)


def test_falling_cubic_is_flagged_unless_the_feature_falls_with_fatigue():
    t, v = _windows(-np.tanh((TRIALS - 16) / 5.0), noise=0.05)
    with pytest.warns(OnsetWarning, match="does not rise"):
        rising = fatigue_onset(t, v)
    assert not rising.trusted and rising.ok and not rising.rising
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        falling = fatigue_onset(t, v, increasing=False)
        weights = trial_weights(falling)
    assert falling.trusted
    assert np.all(np.diff(weights.weights) <= 0)  # the orientation comes from the onset


def test_inflection_outside_trials_is_a_reason():
    res = fatigue_onset(TRIALS, TRIALS**3.0, warn=False)
    assert not res.trusted and any("outside the trials" in r for r in res.reasons)


def test_four_trials_leave_no_degree_of_freedom_for_the_test():
    res = fatigue_onset(np.arange(1, 5), [0.0, 0.1, 0.9, 1.0], warn=False)
    assert np.isnan(res.p_value) and not res.significant and not res.trusted


def test_warn_flag_silences_and_must_be_bool():
    t, v = _windows(np.zeros(TRIALS.size), noise=1.0, seed=3)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fatigue_onset(t, v, warn=False)
    with pytest.raises(TypeError, match="warn"):
        fatigue_onset(t, v, warn="no")
    with pytest.raises(TypeError, match="increasing"):
        fatigue_onset(t, v, increasing=1)


def test_weights_collapse_on_data_without_a_trend_and_warn():
    # noise only: the cubic's early rise turns the factors into 1.0 then 0.1
    t, v = _windows(np.zeros(TRIALS.size), noise=1.0, seed=1)
    onset = fatigue_onset(t, v, warn=False)
    assert onset.ok
    with pytest.warns(OnsetWarning, match="collapse"):
        weights = trial_weights(onset)
    assert weights.collapsed
    drops = -np.diff(weights.weights)
    assert drops.max() >= COLLAPSE_SHARE * (weights.weights.max() - weights.weights.min())


def test_graded_weights_do_not_collapse():
    t, v = _windows(1 / (1 + np.exp(-(TRIALS - 15.0) / 4.0)), noise=0.05)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        weights = trial_weights(fatigue_onset(t, v))
    assert not weights.collapsed
    assert np.all(-np.diff(weights.weights) < COLLAPSE_SHARE * (1 - 0.1))


def test_preset_weights_do_not_warn_about_collapse_of_the_factors():
    t, v = _windows(np.zeros(TRIALS.size), noise=1.0, seed=1)
    onset = fatigue_onset(t, v, warn=False)
    with pytest.warns(OnsetWarning) as record:
        paper = trial_weights(onset, preset="paper")
    assert paper.collapsed  # reported on the result ...
    assert all("collapse" not in str(w.message) for w in record)  # ... but the preset does not use them


def test_feature_by_trial_accepts_recordings():
    from repro.io import read_myo_session
    from repro.paths import MYO_SESSION

    recs = list(read_myo_session(MYO_SESSION).values())[:4]
    short = [type(r)(emg=r.emg[:2000], labels=r.labels[:2000], fs=r.fs, path=r.path) for r in recs]
    a = feature_by_trial(short)
    b = feature_by_trial([r.emg for r in short], 200.0)
    pd.testing.assert_frame_equal(a, b)
    with pytest.raises(ValueError, match="disagrees"):
        feature_by_trial(short, 100.0)
    with pytest.raises(TypeError, match="fs"):
        feature_by_trial([r.emg for r in short])
