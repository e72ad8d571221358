"""Paper 1, Fig. 6 (repro.experiments.fatigue_learning.onset): the per-trial sEMG, the onset chain
and its sidecar against the truth, the report, and the claims rows."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
import pytest
from _fatigue_learning import frame

from repro.experiments.fatigue_learning import onset as fl
from repro.experiments.fatigue_learning.onset import onset_analysis, onset_claims, onset_trials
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
        (lambda: fl.onset_trials(severity=-1.0), ValueError, "severity"),
    ],
)
def test_bad_input_names_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()


@pytest.mark.parametrize(
    "call, error, match",
    [
        (lambda: fl.onset_trials(quick="no"), TypeError, "onset_trials: quick='no' is not allowed"),
        (lambda: fl.onset_trials(quick=1), TypeError, "quick=1 is not allowed"),
        (lambda: fl.onset_trials(severity=1e9), ValueError, "severity=1000000000.0 is not allowed"),
        (lambda: fl.onset_analysis(fl.onset_trials(quick=True), band=3), ValueError, "band=3"),
        (lambda: fl.onset_analysis("trials"), TypeError, "onset_analysis: trials='trials'"),
        (lambda: fl.onset_summary(None, None), TypeError, "analysis=None"),
    ],
)
def test_flags_and_knobs_are_checked_by_their_declaration(call, error, match):
    with pytest.raises(error, match=match):
        call()
