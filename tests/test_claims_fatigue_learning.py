"""Paper 1's claims rows (repro.experiments.fatigue_learning, claims section): each function on
known inputs, a failing case giving status ``fails``, and the kinds from KINDS."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from repro.experiments.claims import KINDS, claims_frame
from repro.experiments.fatigue_learning import (
    PAPER_BAND_AIE,
    PAPER_BAND_AIF,
    frequency_claims,
    learn_session,
    onset_analysis,
    onset_claims,
    onset_limits_claims,
    onset_trials,
    pen_path_claims,
    session_claim,
    subband_claims,
    wgmm_claims,
)


def frame(rows):
    table = claims_frame(rows)
    assert set(table.kind) <= set(KINDS)
    assert (table.paper == "fatigue_learning").all()
    return table


def test_subband_claims_paper_values_hold_and_far_values_fail():
    table = pd.DataFrame({"ours AIE ch2": list(PAPER_BAND_AIE)})
    rows = frame(subband_claims(table.assign(x=0), "test"))
    assert list(rows.status) == ["holds"] * 3
    assert (rows.kind == "not comparable").all()
    far = frame(subband_claims(pd.DataFrame({"ours AIE ch2": [39.55 * 2.5, 22.29, 16.81 / 3]})))
    assert list(far.status) == ["fails", "holds", "fails"]


def test_frequency_claims_within_twenty_percent():
    ours = [4.57 * 1.19, 31.36 * 0.7, 62.95]
    rows = frame(frequency_claims(pd.DataFrame({"ours DESA-1 (Hz)": ours})))
    assert list(rows.status) == ["holds", "fails", "holds"]
    assert rows.paper_value.tolist() == [f"{v:g} Hz" for v in PAPER_BAND_AIF]


@pytest.mark.parametrize(
    "table",
    [pd.DataFrame({"ours AIE ch2": [1.0, 2.0]}), pd.DataFrame({"other": [1.0, 2.0, 3.0]}), [1, 2, 3]],
)
def test_subband_claims_reject_bad_tables(table):
    with pytest.raises((TypeError, ValueError)):
        subband_claims(table)


def test_subband_claims_reject_nan():
    with pytest.raises(ValueError, match="finite"):
        subband_claims(pd.DataFrame({"ours AIE ch2": [1.0, np.nan, 3.0]}))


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


@pytest.fixture(scope="module")
def learning():
    return learn_session(0, fs=25.0)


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


def test_pen_path_claims_on_known_sweep():
    claim = session_claim(0, fs=25.0, check_obstacle=False)
    s = claim.summary()
    good = pd.DataFrame(
        {"ratio_pen": [0.9, 0.8, 1.1], "ratio_joint": [0.9, 0.95, 0.99], "worst_poke_weighted_m": 0.01}
    )
    rows = frame(pen_path_claims(claim, good, sweep_fs=25.0))
    # built-in direction: findings; the pokes need the paper's circles: not comparable
    assert set(rows.kind) == {"finding", "not comparable"}
    assert (rows[rows.claim.str.contains("poke")].kind == "not comparable").all()
    # no clearance computed: no obstacle row
    assert not rows.claim.str.contains("obstacle").any()
    assert rows.ours[0] == pytest.approx(s["ratio_pen"])
    over = rows[rows.claim.str.contains("over 3 seeds at 25 Hz")]
    assert over.ours.tolist() == pytest.approx([0.9, 2 / 3, 0.95, 1.0, 0.01])
    assert list(over.status) == [
        "holds",
        "fails",
        "holds",
        "holds",
        "holds",
    ]  # 2 of 3 is below the 18-of-20 goal
    bad = good.assign(ratio_pen=[1.2, 1.3, 0.9], worst_poke_weighted_m=0.05)
    over_bad = frame(pen_path_claims(claim, bad, quick=True))
    tail = over_bad[over_bad.claim.str.contains("over 3 seeds, quick run")]
    assert list(tail.status) == ["fails", "fails", "holds", "holds", "fails"]
    with pytest.raises(TypeError):
        pen_path_claims(s)
