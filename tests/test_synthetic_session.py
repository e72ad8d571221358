"""The teaching session: deterministic from its seed, independent streams, known fatigue truth."""

from __future__ import annotations

import numpy as np
import pytest

from repro.synthetic.session import latent_fatigue, make_session


def test_same_seed_same_session_other_seed_differs():
    a, b, c = make_session(3), make_session(3), make_session(4)
    np.testing.assert_array_equal(a.fatigue, b.fatigue)
    np.testing.assert_array_equal(a.durations_s, b.durations_s)
    assert a.onset_trial == b.onset_trial != c.onset_trial
    assert not np.array_equal(a.durations_s, c.durations_s)


def test_streams_are_reproducible_and_independent():
    s = make_session(1)
    x1 = s.rng("semg", 5).standard_normal(4)
    x2 = s.rng("semg", 5).standard_normal(4)
    y = s.rng("demo", 5).standard_normal(4)
    z = s.rng("semg", 6).standard_normal(4)
    np.testing.assert_array_equal(x1, x2)
    assert not np.allclose(x1, y) and not np.allclose(x1, z)


def test_fatigue_truth():
    s = make_session(0, n_trials=30)
    assert s.n_trials == 30 and s.trials[0] == 1 and s.trials[-1] == 30
    assert np.all(np.diff(s.fatigue) > 0) and 0 < s.fatigue.min() < s.fatigue.max() < 1
    assert 11 <= s.onset_trial <= 20
    # the latent curve inflects at the onset: fatigue there is one half
    i = np.searchsorted(s.trials, s.onset_trial)
    assert s.fatigue[i - 1] < 0.5 <= s.fatigue[i]
    assert np.all(s.durations_s > 0)
    # fatigued trials are slower on average
    assert s.durations_s[s.fatigue > 0.8].mean() > s.durations_s[s.fatigue < 0.2].mean()


def test_fixed_onset_and_bad_input():
    assert make_session(0, onset_trial=12.5).onset_trial == 12.5
    with pytest.raises(ValueError, match="n_trials"):
        make_session(0, n_trials=3)
    with pytest.raises(ValueError, match="onset_trial"):
        make_session(0, onset_trial=40)
    with pytest.raises(ValueError, match="trial"):
        make_session(0).rng("semg", 31)
    with pytest.raises(TypeError, match="seed"):
        make_session(1.5)


def test_latent_fatigue_is_the_logistic_and_checks_its_arguments():
    t = np.arange(1, 31)
    f = latent_fatigue(t, 15.0, 2.0)
    np.testing.assert_allclose(f, 1 / (1 + np.exp(-(t - 15.0) / 2.0)))
    assert latent_fatigue([15.0], 15.0, 2.0)[0] == pytest.approx(0.5)
    assert latent_fatigue([-1e6], 15.0, 1e-3)[0] == 0.0  # overflow of exp is F = 0, no warning
    with pytest.raises(ValueError, match="width"):
        latent_fatigue(t, 15.0, 0.0)
    with pytest.raises(ValueError, match="onset"):
        latent_fatigue(t, float("nan"), 2.0)
    with pytest.raises(ValueError, match="trials"):
        latent_fatigue([1.0, np.inf], 15.0, 2.0)
