"""Paper 1, App. 3 (repro.experiments.fatigue_learning.onset_limits): the feature's noise ratio, the
onset-error grid against the truth, its summary and reliable onsets, and the claims rows."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from _fatigue_learning import frame

from repro.experiments.fatigue_learning import onset_limits as fl
from repro.experiments.fatigue_learning.onset import onset_analysis, onset_trials
from repro.experiments.fatigue_learning.onset_limits import onset_limits_claims
from repro.fatigue import fatigue_onset


def test_feature_noise_ratio_of_the_default_session():
    tr = onset_trials(quick=True)
    a = onset_analysis(tr)
    ratio = fl.feature_noise_ratio(a, tr)
    assert 0.05 < ratio < 2.0
    with pytest.raises(ValueError, match="truth"):
        fl.feature_noise_ratio(a, onset_trials("real", quick=True))


def test_onset_error_grid_is_deterministic_and_measures_the_end_bias():
    runs = fl.onset_error_grid([5.0, 15.0, 25.0], [2.0], [0.2], n_seeds=20, seed=0)
    again = fl.onset_error_grid([5.0, 15.0, 25.0], [2.0], [0.2], n_seeds=20, seed=0)
    pd.testing.assert_frame_equal(runs, again)
    assert len(runs) == 60
    summary = fl.onset_error_summary(runs).set_index("true_onset_trial")
    # measured, could fail: the cubic's inflection recovers a mid-session onset, not one near the ends
    assert summary.loc[15.0, "median_abs_error_trials"] < 1.0
    assert summary.loc[5.0, "median_abs_error_trials"] > 3.0
    assert summary.loc[25.0, "median_abs_error_trials"] > 3.0
    assert summary.loc[15.0, "share_trusted"] == 1.0
    assert (summary.runs == 20).all()


def test_onset_error_grid_truth_matches_a_direct_fit():
    runs = fl.onset_error_grid([12.0], [3.0], [0.0], n_seeds=1)
    from repro.synthetic.session import latent_fatigue

    t = np.repeat(np.arange(1, 31), 10)
    direct = fatigue_onset(t, np.repeat(latent_fatigue(np.arange(1, 31), 12.0, 3.0), 10), warn=False)
    assert runs.onset_trial.iloc[0] == pytest.approx(direct.onset)
    assert runs.error_trials.iloc[0] == pytest.approx(direct.onset - 12.0)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(onsets=[0.5], widths=[2], noises=[0.1]), "onsets"),
        (dict(onsets=[10], widths=[0], noises=[0.1]), "widths"),
        (dict(onsets=[10], widths=[2], noises=[np.nan]), "noises"),
        (dict(onsets=[], widths=[2], noises=[0.1]), "onsets"),
    ],
)
def test_onset_error_grid_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        fl.onset_error_grid(**kwargs, n_seeds=1)


def test_onset_error_summary_needs_grid_columns():
    with pytest.raises(ValueError, match="onset_error_grid"):
        fl.onset_error_summary(pd.DataFrame({"a": [1]}))


def test_reliable_onsets_checks_its_cell():
    summary = fl.onset_error_summary(fl.onset_error_grid([10.0, 15.0], [2.0], [0.1], n_seeds=3))
    assert list(fl.reliable_onsets(summary, width=2.0, noise=0.1)) == [15.0]
    with pytest.raises(ValueError, match="no cell"):
        fl.reliable_onsets(summary, width=3.0, noise=0.1)
    with pytest.raises(TypeError, match="width"):
        fl.reliable_onsets(summary, width="2", noise=0.1)


def _summary(errors_mid: float):
    onsets = [5.0, 15.0, 25.0]
    return pd.DataFrame(
        {
            "true_onset_trial": onsets,
            "width_trials": 2.0,
            "noise": 0.5,
            "median_abs_error_trials": [4.0, errors_mid, 4.0],
            "median_abs_error_trusted_trials": [4.0, errors_mid, 4.0],
            "share_trusted": [1.0, 1.0, 1.0],
            "share_ok": 1.0,
            "runs": 3,
        }
    )


def test_onset_limits_claims_on_known_grid():
    rows = frame(onset_limits_claims(_summary(0.5), width=2.1, noise=0.4, n_trials=30))
    # only trial 15 of 30 is reliable: 0.5 is above 0.4 and below 0.65, both rows fail
    assert rows.ours.tolist() == [0.5, 0.5]
    assert list(rows.status) == ["fails", "fails"]
    assert "width 2 trials, noise 0.5" in rows.claim[0]
    wide = _summary(0.5).assign(median_abs_error_trials=[1.0, 0.5, 1.0])
    assert list(frame(onset_limits_claims(wide, width=2, noise=0.5)).status) == ["holds", "holds"]
    none = frame(onset_limits_claims(_summary(3.0), width=2, noise=0.5))
    assert none.ours.tolist() == [1.0, 0.0] and list(none.status) == ["fails", "fails"]


def test_onset_limits_claims_reject_bad_input():
    with pytest.raises(ValueError):
        onset_limits_claims(pd.DataFrame(), width=2, noise=0.5)
    with pytest.raises(ValueError):
        onset_limits_claims(_summary(0.5), width=-1, noise=0.5)


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        (dict(n_seeds=10**9), ValueError, r"onset_error_grid: n_seeds=1000000000 is not allowed"),
        (dict(n_seeds=10_000), ValueError, r"n_seeds=10000 is not allowed for 42 cells"),
        (dict(n_trials=10**9), ValueError, "n_trials=1000000000 is not allowed"),
        (dict(windows_per_trial=10**4), ValueError, "windows_per_trial=10000 is not allowed"),
        (dict(n_seeds=3.0), TypeError, "n_seeds=3.0 is not allowed"),
        (dict(seed=-1), ValueError, "seed=-1 is not allowed"),
    ],
)
def test_onset_error_grid_refuses_huge_work_at_once(kwargs, error, match):
    # the grid used to run every one of 10**9 runs per cell (issue 22); now refused before any fit
    axes = dict(onsets=np.arange(2.0, 30.0, 2.0), widths=[1.0, 2.0, 4.0], noises=[0.5])
    with pytest.raises(error, match=match):
        fl.onset_error_grid(**axes, **kwargs)


@pytest.mark.parametrize(
    "call, error, match",
    [
        (lambda: fl.onset_error_grid("x", [2], [0.1]), TypeError, "onsets"),
        (lambda: fl.onset_grid_axes(quick="yes"), TypeError, "quick='yes'"),
    ],
)
def test_bad_input_names_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()
