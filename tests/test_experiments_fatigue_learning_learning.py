"""Paper 1, Figs. 8-9 (repro.experiments.fatigue_learning.learning): the pipeline on a synthetic
session (its knobs and its cache) and the figure rows of Figs. 8 and 9."""

from __future__ import annotations

import numpy as np
import pytest

from repro.experiments.fatigue_learning.learning import joint_errors, joints_figure_data, learn_session
from repro.experiments.fatigue_learning.wgmm import wgmm_figure_data
from repro.fatigue.onset import PAPER_WEIGHTS
from repro.synthetic.session import make_session


def test_learn_session_and_its_figure_rows(learning):
    assert len(learning.trials) == 6
    np.testing.assert_allclose(learning.selection.weights, PAPER_WEIGHTS)
    assert learning.weighted.alignment.reference == learning.equal.alignment.reference
    n = len(learning.weighted.t)
    assert learning.clean_on_learned.shape == (n, 7)
    data = wgmm_figure_data(learning, "S0")
    assert list(data.columns[:5]) == ["panel", "trial", "weight", "x_t_s_or_phase", "y_rad_or_f"]
    sizes = data.groupby("panel").size()
    assert sizes["a_training"] == 6 * n and sizes["b_components"] == 16 and sizes["c_weighted"] == n
    comp = data[data.panel == "b_components"]
    assert comp.weight.sum() == pytest.approx(1.0)
    table = joint_errors(learning)
    assert list(table.joint)[-1] == "all (Euclidean)" and len(table) == 8
    # the last row is the Euclidean norm of the per-joint errors
    assert table.weighted_rad.iloc[-1] == pytest.approx(np.sqrt(np.sum(table.weighted_rad.iloc[:-1] ** 2)))
    np.testing.assert_allclose(table.ratio, table.weighted_rad / table.equal_rad)
    rows = joints_figure_data(learning)
    assert len(rows) == 7 * n and set(rows.joint) == set(learning.demonstrations.paper_joint_names)
    with pytest.raises(ValueError, match="joint"):
        wgmm_figure_data(learning, "S9")


def test_knobs_reach_the_pipeline():
    k8 = learn_session(0, fs=25.0, n_components=8, scheme="equal")
    assert len(k8.weighted.models[0].weights_) == 8
    np.testing.assert_array_equal(k8.selection.weights, np.ones(6))
    # equal weights on both sides: the two learned trajectories coincide
    np.testing.assert_allclose(k8.weighted.joints, k8.equal.joints)


def test_a_given_session_replaces_the_seed(learning):
    session = make_session(0)
    again = learn_session(5, fs=25.0, session=session)  # the seed is not used
    np.testing.assert_array_equal(again.trials, learning.trials)
    np.testing.assert_allclose(again.weighted.joints, learning.weighted.joints)
    with pytest.raises(TypeError, match="session"):
        learn_session(0, session="session")
    with pytest.raises(ValueError, match="seed"):
        learn_session(-1, cache=False)


def test_learn_session_cache_returns_the_uncached_result(tmp_path, monkeypatch):
    """learn_session's disk cache (shared by Figs. 8 and 9) gives the numbers of an uncached run,
    and a second call reads the entry instead of learning again."""
    import repro.experiments.fatigue_learning.learning as fl

    monkeypatch.setenv("REPRO_CACHE", str(tmp_path))
    fresh = learn_session(1, fs=25.0, n_components=4, cache=False)
    first = learn_session(1, fs=25.0, n_components=4)
    calls = []
    monkeypatch.setattr(fl, "make_demonstrations", lambda *a, **k: calls.append(a))
    again = learn_session(1, fs=25.0, n_components=4)
    assert calls == []  # read from the cache: nothing was generated again
    for got in (first, again):
        np.testing.assert_array_equal(got.weighted.joints, fresh.weighted.joints)
        np.testing.assert_array_equal(got.equal.joints, fresh.equal.joints)
        np.testing.assert_array_equal(got.trials, fresh.trials)
    with pytest.raises(TypeError, match="cache"):
        learn_session(1, fs=25.0, cache="yes")
