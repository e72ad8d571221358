"""The claims schema: tolerance tests, validation, and collection from sidecars."""

from __future__ import annotations

import pandas as pd
import pytest

from repro.experiments.claims import COLUMNS, Claim, claims_frame, collect_claims, satisfies


@pytest.mark.parametrize(
    "value, tolerance, expected",
    [
        (4.9, "<= 5", True),
        (5.0, "< 5", False),
        (0.5, "in [0.4, 0.6]", True),
        (0.7, "in [0.4, 0.6]", False),
        (1.0, "== 1", True),
        (-1e-3, ">= 0", False),
        (2e3, "> 1e3", True),
    ],
)
def test_satisfies(value, tolerance, expected):
    assert satisfies(value, tolerance) is expected


@pytest.mark.parametrize("tolerance", ["about 5", "<=", "in [2, 1]", "5"])
def test_bad_tolerance_is_refused(tolerance):
    with pytest.raises(ValueError, match="tolerance"):
        satisfies(1.0, tolerance)


@pytest.mark.parametrize(
    "value, error",
    [(float("nan"), ValueError), (float("inf"), ValueError), ("1", TypeError), (True, TypeError)],
)
def test_claim_without_a_number_cannot_hold(value, error):
    with pytest.raises(error, match=r"satisfies: value=.* is not allowed; it must be a finite real number"):
        satisfies(value, "<= 5")
    with pytest.raises(error, match=r"Claim: ours=.* is not allowed"):
        _claim(ours=value)


def _claim(**changes):
    base = dict(
        paper="arbitration",
        figure="Fig. 10",
        claim="force error, N",
        paper_value="< 5 N",
        ours=0.9,
        tolerance="<= 5",
        kind="measured",
        because="could fail: the controller may not track",
        tolerance_from="paper: 'a constant force'",
    )
    return Claim(**{**base, **changes})


def test_claim_fields_are_checked():
    with pytest.raises(ValueError, match="kind"):
        _claim(kind="guess")
    with pytest.raises(ValueError, match="paper"):
        _claim(paper="paper3")
    with pytest.raises(ValueError, match="claim"):
        _claim(claim=" ")
    assert _claim().status == "holds" and _claim(ours=6.0).status == "fails"


def test_claims_round_trip_through_a_sidecar(tmp_path):
    frame = claims_frame(
        [
            _claim(),
            _claim(
                claim="hysteresis episodes",
                ours=3.0,
                tolerance="== 3",
                kind="consistency",
                because="holds by: the FSM's rule",
                tolerance_from="model: the FSM",
            ),
        ]
    )
    assert list(frame.columns) == COLUMNS
    sidecar = pd.concat(
        [pd.DataFrame({"panel": "control", "t_s": [0.0, 1.0]}), frame.assign(panel="claims")],
        ignore_index=True,
    )
    sidecar.to_csv(tmp_path / "arbitration_fig10_x.csv", index=False)
    pd.DataFrame({"t_s": [0.0]}).to_csv(tmp_path / "other.csv", index=False)
    got = collect_claims(tmp_path)
    assert list(got["stem"]) == ["arbitration_fig10_x"] * 2
    assert list(got["status"]) == ["holds", "holds"]


def test_tampered_status_is_detected(tmp_path):
    frame = claims_frame([_claim()]).assign(status="fails", panel="claims")
    frame.to_csv(tmp_path / "s.csv", index=False)
    with pytest.raises(ValueError, match="disagrees"):
        collect_claims(tmp_path)


def test_kinds_are_defined_by_what_makes_them_fail():
    with pytest.raises(ValueError, match="could fail"):
        _claim(because="holds by: our model")  # a measured row says how it could fail
    with pytest.raises(ValueError, match="holds by"):
        _claim(kind="consistency", because="could fail: maybe", tolerance_from="model: x")
    with pytest.raises(ValueError, match="needs"):
        _claim(kind="not comparable", because="could fail: maybe")
    with pytest.raises(ValueError, match="paper_value"):
        _claim(paper_value="")  # a measured row always states the paper's words
    assert _claim(kind="finding", paper_value="").status == "holds"  # a finding may have no paper value
    with pytest.raises(ValueError, match="tolerance_from"):
        _claim(tolerance_from="chosen after the numbers")
    with pytest.raises(ValueError, match="consistency"):
        _claim(kind="consistency", because="holds by: x", tolerance_from="goal: anything")


def test_a_claim_from_two_notebooks_is_refused(tmp_path):
    frame = claims_frame([_claim()]).assign(panel="claims")
    frame.to_csv(tmp_path / "arbitration_fig01_a.csv", index=False)
    frame.to_csv(tmp_path / "arbitration_fig10_b.csv", index=False)
    with pytest.raises(ValueError, match="appears once"):
        collect_claims(tmp_path)
