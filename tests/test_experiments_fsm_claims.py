"""Paper 2's FSM statements (repro.experiments.fsm_claims): Eq. (1)-(2) literally, dwell, Fig. 6."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from repro.arbitration import pre_experiment
from repro.experiments.fsm_claims import dwell_probe, fsm_claims, literal_transition, pre_experiment_claims


def test_literal_equations_step_by_hand():
    a = literal_transition(0.1, 0.9, 3)
    e = -((0.1 + 0.9) / 2 - (0.1 + 0.8 / 1000)) / 0.02
    first = 0.1 + 0.8 * (1 - 1 / (1 + math.exp(e)))
    assert a[0] == 0.1 and a[1] == pytest.approx(first, abs=1e-15)
    assert 0 < a[1] - 0.1 < 1e-8  # the step never leaves a0 (the paper's 5 s is not met)


def test_literal_equations_fall_as_they_rise():
    down = literal_transition(0.9, 0.1, 1000)
    assert 0 < 0.9 - down[-1] < 1e-8


def test_literal_transition_rejects_bad_input():
    with pytest.raises(ValueError, match="a0"):
        literal_transition(1.5, 0.9)
    with pytest.raises(ValueError, match="n_steps"):
        literal_transition(0.1, 0.9, 0)


def test_dwell_probe_sees_the_five_second_dwell():
    assert dwell_probe() == pytest.approx(5.0)
    # a shorter dwell shows in the probe (it can fail): the 1 s input flips faster than 5 s
    from repro.arbitration import Arbiter

    arbiter = Arbiter(rate_hz=200.0, dwell_s=1.0, transition_s=1.0)
    level = []
    for i in range(200 * 20):
        arbiter.step(None, 0.2 if (i // 200) % 2 == 0 else 0.5)
        level.append(arbiter.level)
    starts = np.flatnonzero(np.diff(level) != 0)
    assert np.min(np.diff(starts)) / 200.0 < 5.0


def test_fsm_and_pre_experiment_rows():
    rows = fsm_claims() + pre_experiment_claims(pre_experiment(), rate_hz=200.0, ramp_s=50.0)
    by = {r.claim.split(",")[0]: r for r in rows}
    assert by["share of a 0.1 -> 0.9 step covered after 5 s (1000 steps at 200 Hz)"].status == "fails"
    assert all(r.status == "holds" for r in rows[1:])
    assert {r.kind for r in rows[1:]} == {"consistency"}


def test_pre_experiment_claims_need_the_frame():
    with pytest.raises(TypeError, match="pre_experiment_claims: data="):
        pre_experiment_claims(np.zeros(3))
    with pytest.raises(ValueError, match="pre_experiment frame"):
        pre_experiment_claims(pd.DataFrame({"t": [0.0]}))


def test_pre_experiment_claims_on_short_runs():
    # short but long enough: every claim has a number (some fail, as they can)
    rows = pre_experiment_claims(pre_experiment(ramp_s=4.0, hold_s=1.0), ramp_s=4.0)
    assert len(rows) == 7 and all(math.isfinite(r.ours) for r in rows)
    # too short: a named ValueError, not numpy's "zero-size array" (no transition completes in 6 s)
    with pytest.raises(ValueError, match=r"pre_experiment_claims: data is too short: .*no FSM transition"):
        pre_experiment_claims(pre_experiment(ramp_s=2.0, hold_s=1.0), ramp_s=2.0)
    with pytest.raises(ValueError, match=r"data is too short: its shortest run lasts 1.2 s"):
        pre_experiment_claims(pre_experiment(ramp_s=0.5, hold_s=0.1), ramp_s=0.5)
    with pytest.raises(ValueError, match=r"data lacks the runs \(row, column\) \[\(0, 1\)"):
        pre_experiment_claims(pre_experiment(ramp_s=10.0, hold_s=2.0).iloc[:300])
