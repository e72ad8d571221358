"""Paper 1, Fig. 6 and App. 3 (repro.experiments.fatigue_learning.onset): the per-trial sEMG, the
onset chain and its sidecar against the truth, the onset-error grid, and their claims rows."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
import pytest

from repro.experiments.claims import KINDS, claims_frame
from repro.experiments.fatigue_learning import onset as fl
from repro.experiments.fatigue_learning.onset import (
    onset_analysis,
    onset_claims,
    onset_limits_claims,
    onset_trials,
)
from repro.fatigue import OnsetWarning, fatigue_onset, feature_by_trial
from repro.synthetic.semg import semg_session


def test_onset_trials_synthetic_default_is_the_session_and_severity_zero_removes_the_trend():
    tr = fl.onset_trials(quick=True)
    ref = semg_session(0, max_duration_s=10.0)
    assert tr.source == "synthetic" and tr.true_onset == ref.onset_trial
    for a, b in zip(tr.recordings, ref.recordings):
        np.testing.assert_array_equal(a, b)
    flat = fl.onset_trials(quick=True, severity=0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", OnsetWarning)
        strong = fl.onset_analysis(tr)
        none = fl.onset_analysis(flat)
    assert strong.onset.trusted
    assert none.onset.r_squared < strong.onset.r_squared


def test_onset_trials_real_one_trial_per_file():
    tr = fl.onset_trials("real", quick=True)
    assert tr.source == "real" and tr.truth is None and np.isnan(tr.true_onset)
    assert len(tr.recordings) == 8 and all(r.shape == (2000, 8) for r in tr.recordings)
    np.testing.assert_array_equal(tr.trials, np.arange(1, 9))


def test_onset_analysis_is_the_paper_chain_and_its_sidecar():
    tr = fl.onset_trials(quick=True)
    a = fl.onset_analysis(tr, channel=1, band="low", window_s=2.0)
    feature = feature_by_trial(tr.recordings, tr.fs, channel=1, band=0, window_s=2.0)
    pd.testing.assert_frame_equal(a.feature, feature)
    ref = fatigue_onset(feature.trial, feature.value)
    assert a.onset.onset == ref.onset
    assert a.weights is not None and a.weights.trials.size == 6
    np.testing.assert_array_equal(a.paper.weights, [0.9, 0.8, 0.7, 0.4, 0.3, 0.2])
    side = fl.onset_sidecar(a, tr)
    assert set(side) == {"windows", "fit", "selected"}
    assert side["fit"].onset_trial.iloc[0] == a.onset.onset
    np.testing.assert_allclose(side["fit"].truth_fatigue, tr.truth.fatigue)
    mid = fl.onset_analysis(tr, band="mid", window_s=1.0)
    assert mid.band == 1 and mid.feature.shape[0] == 2 * a.feature.shape[0]


def test_onset_analysis_of_a_gesture_session_reports_its_trust():
    tr = fl.onset_trials("real", quick=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", OnsetWarning)
        a = fl.onset_analysis(tr)
    side = fl.onset_sidecar(a, tr)
    assert side["fit"].truth_fatigue.isna().all()
    assert isinstance(a.onset.trusted, bool)


def test_onset_analysis_rejects_bad_knobs():
    tr = fl.onset_trials(quick=True)
    with pytest.raises(ValueError, match="band"):
        fl.onset_analysis(tr, band="top")
    with pytest.raises(ValueError, match="channel"):
        fl.onset_analysis(tr, channel=8)
    with pytest.raises(TypeError, match="trials"):
        fl.onset_analysis([np.zeros((400, 8))])
    with pytest.raises(ValueError, match="data_source"):
        fl.onset_trials("both")


def test_feature_noise_ratio_of_the_default_session():
    tr = fl.onset_trials(quick=True)
    a = fl.onset_analysis(tr)
    ratio = fl.feature_noise_ratio(a, tr)
    assert 0.05 < ratio < 2.0
    with pytest.raises(ValueError, match="truth"):
        fl.feature_noise_ratio(a, fl.onset_trials("real", quick=True))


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


def test_onset_report_names_the_truth_only_when_known():
    synth = fl.onset_trials(quick=True)
    a = fl.onset_analysis(synth)
    s = fl.onset_summary(a, synth)
    assert s["error_trials"] == pytest.approx(a.onset.onset - synth.true_onset)
    assert s["masked_share"] == pytest.approx(a.feature.invalid_fraction.mean())
    text = fl.onset_report(a, synth)
    assert f"true {synth.true_onset:.2f}" in text and "trusted: True" in text
    real = fl.onset_trials("real", quick=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", OnsetWarning)
        b = fl.onset_analysis(real)
    text = fl.onset_report(b, real)
    assert "no true onset" in text and "nan" not in text.split(";")[0]
    assert all(f"not trusted: {r}" in text for r in b.onset.reasons)


def test_reliable_onsets_checks_its_cell():
    summary = fl.onset_error_summary(fl.onset_error_grid([10.0, 15.0], [2.0], [0.1], n_seeds=3))
    assert list(fl.reliable_onsets(summary, width=2.0, noise=0.1)) == [15.0]
    with pytest.raises(ValueError, match="no cell"):
        fl.reliable_onsets(summary, width=3.0, noise=0.1)
    with pytest.raises(TypeError, match="width"):
        fl.reliable_onsets(summary, width="2", noise=0.1)


def frame(rows):
    table = claims_frame(rows)
    assert set(table.kind) <= set(KINDS)
    assert (table.paper == "fatigue_learning").all()
    return table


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


@pytest.fixture(scope="module")
def quick_onset():
    trials = onset_trials(seed=0, quick=True)
    return onset_analysis(trials), trials


def test_onset_claims_on_synthetic_session_are_consistency(quick_onset):
    analysis, trials = quick_onset
    rows = frame(onset_claims(analysis, trials, quick=True))
    assert (rows.kind == "consistency").all()
    assert rows.ours[0] == pytest.approx(abs(analysis.onset.onset - trials.true_onset))
    assert "quick" in rows.claim[0]
    assert rows.ours[1] == float(analysis.onset.trusted)


def test_onset_claims_fail_when_truth_is_far(quick_onset):
    analysis, trials = quick_onset
    from dataclasses import replace

    moved = replace(trials, true_onset=trials.true_onset + 5.0)
    rows = frame(onset_claims(analysis, moved))
    assert rows.status[0] == "fails"
    with pytest.raises(TypeError):
        onset_claims(trials, analysis)


@pytest.mark.parametrize(
    "call, error, match",
    [
        (lambda: fl.onset_trials("real", session_dir=np.zeros(2)), TypeError, "session_dir"),
        (lambda: fl.onset_error_grid("x", [2], [0.1]), TypeError, "onsets"),
        (lambda: fl.onset_trials(severity=-1.0), ValueError, "severity"),
    ],
)
def test_bad_input_names_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()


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
        (lambda: fl.onset_trials(quick="no"), TypeError, "onset_trials: quick='no' is not allowed"),
        (lambda: fl.onset_trials(quick=1), TypeError, "quick=1 is not allowed"),
        (lambda: fl.onset_grid_axes(quick="yes"), TypeError, "quick='yes'"),
        (lambda: fl.onset_trials(severity=1e9), ValueError, "severity=1000000000.0 is not allowed"),
        (lambda: fl.onset_analysis(fl.onset_trials(quick=True), band=3), ValueError, "band=3"),
        (lambda: fl.onset_analysis("trials"), TypeError, "onset_analysis: trials='trials'"),
        (lambda: fl.onset_summary(None, None), TypeError, "analysis=None"),
    ],
)
def test_flags_and_knobs_are_checked_by_their_declaration(call, error, match):
    with pytest.raises(error, match=match):
        call()
