"""Paper 1, Figs. 7-9 (repro.experiments.fatigue_learning.learning): the pipeline on a synthetic
session, the DTW example against the generator's true warp, the figure rows and the claims rows."""

from __future__ import annotations

import numpy as np
import pytest

from repro.experiments.claims import KINDS, claims_frame
from repro.experiments.fatigue_learning.learning import (
    dtw_example,
    joint_errors,
    joints_figure_data,
    learn_session,
    literal_eq9_change,
    select_trials,
    wgmm_claims,
    wgmm_figure_data,
)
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


def test_eq9_read_literally_cancels_the_weights(learning):
    assert literal_eq9_change(learning, "S0") < 1e-12
    assert literal_eq9_change(learning, "W3") < 1e-12


def test_knobs_reach_the_pipeline():
    k8 = learn_session(0, fs=25.0, n_components=8, scheme="equal")
    assert len(k8.weighted.models[0].weights_) == 8
    np.testing.assert_array_equal(k8.selection.weights, np.ones(6))
    # equal weights on both sides: the two learned trajectories coincide
    np.testing.assert_allclose(k8.weighted.joints, k8.equal.joints)


def test_dtw_example():
    ex = dtw_example(0, fs=25.0)
    assert len(ex.trials) == 3 and np.all(np.diff(ex.trials) > 0)
    selection = select_trials(make_session(0))
    assert set(ex.trials) <= set(selection.trials.astype(int))
    assert np.any(ex.trials < selection.onset) and np.any(ex.trials > selection.onset)
    assert ex.table.dtw_distance_rad.iloc[0] == 0.0  # the reference against itself
    assert not ex.table.touches_band.any() and not ex.alignment.any_touches_band
    b = ex.data[ex.data.panel == "b_dtw"]
    assert b.groupby("trial").size().nunique() == 1  # all on the reference's time base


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


def frame(rows):
    table = claims_frame(rows)
    assert set(table.kind) <= set(KINDS)
    assert (table.paper == "fatigue_learning").all()
    return table


def test_wgmm_claims(learning):
    rows = frame(wgmm_claims(learning, "S0", max_iter=5))
    # the high-weight ratio holds by construction (any weighted fit leans to its heavy data)
    assert rows.kind.tolist() == ["consistency"] * 4
    assert rows.ours[3] == 16 and rows.status[3] == "holds"
    # Eq. (9) read literally cancels the weights; equal weights reproduce sklearn's EM
    assert rows.status[0] == "holds" and rows.status[1] == "holds"
    assert rows.ours[2] > 0
    with pytest.raises(TypeError):
        wgmm_claims("S0")
