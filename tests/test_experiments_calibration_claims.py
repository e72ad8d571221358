"""Paper 2's calibration claims (repro.experiments.calibration_claims): the protocols' estimates against
the synthetic truth, the paper's values set in the experiments, the sigmoid's centre."""

from __future__ import annotations

import dataclasses

import pytest

from repro.emg import linear_envelope
from repro.experiments.calibration_claims import (
    CALIBRATION_GOAL,
    endurance_claims,
    mvc_claims,
    sigmoid_centre_claim,
)
from repro.fatigue import calibrate_endurance, calibrate_mvc
from repro.manipulability.normalization import MODEL_CENTER
from repro.synthetic.human import endurance_session, mvc_session

FS = 1500.0


@pytest.fixture(scope="module")
def mvc_cal():
    s = mvc_session("triceps", FS, seed=0)
    return s, calibrate_mvc(s.trials, FS)


def test_mvc_claim_measures_the_relative_error_against_the_truth(mvc_cal):
    s, cal = mvc_cal
    found, set_ = mvc_claims(cal, s.mvc, "triceps")
    assert found.kind == "finding" and set_.kind == "consistency"
    assert found.ours == pytest.approx(abs(cal.mvc - s.mvc) / s.mvc)
    assert found.status == ("holds" if found.ours <= CALIBRATION_GOAL else "fails")
    assert set_.ours == pytest.approx(0.09 + 0.17) and set_.status == "holds"
    # a truth the estimate misses by 50 % fails the goal
    (missed, _) = mvc_claims(cal, cal.mvc / 1.5, "triceps")
    assert missed.ours == pytest.approx(0.5) and missed.status == "fails"


def test_endurance_claim_measures_the_relative_error_against_the_truth():
    s = endurance_session("triceps", FS, t_end_s=30.0, seed=0)
    cal = calibrate_endurance([linear_envelope(x, FS) for x in s.takes], FS, s.mvc)
    found, set_ = endurance_claims(cal, s.t_end_s, "triceps")
    assert found.ours == pytest.approx(abs(cal.t_end_s - s.t_end_s) / s.t_end_s)
    assert set_.ours == pytest.approx(40.0 + 94.6) and set_.status == "holds"
    (missed, _) = endurance_claims(dataclasses.replace(cal, t_end_s=2.0 * s.t_end_s), s.t_end_s, "triceps")
    assert missed.ours == pytest.approx(1.0) and missed.status == "fails"


def test_sigmoid_centre_is_our_arm_models_and_not_comparable():
    row = sigmoid_centre_claim()
    assert row.ours == pytest.approx(MODEL_CENTER) and row.kind == "not comparable"


def test_bad_input_is_refused(mvc_cal):
    s, cal = mvc_cal
    with pytest.raises(TypeError, match="MvcCalibration"):
        mvc_claims(s, s.mvc, "triceps")
    with pytest.raises(ValueError, match="true_mvc"):
        mvc_claims(cal, 0.0, "triceps")
    with pytest.raises(TypeError, match="EnduranceCalibration"):
        endurance_claims(cal, 30.0, "triceps")
