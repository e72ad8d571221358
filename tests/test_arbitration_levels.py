"""Paper 2's FSM without time (repro.arbitration.levels): intervals, the level table, the conditions."""

from __future__ import annotations

from repro.arbitration.levels import STATES, interval, state_conditions, target_level, transition_table

VALUES = {"low": 0.15, "middle": 0.5, "high": 0.85, "none": None}

# Sec. II-A of paper 2, written out by hand (m interval, f interval) -> level.
PAPER_TABLE = {
    ("low", "low"): 0.9,
    ("low", "middle"): 0.9,
    ("low", "high"): 0.9,
    ("middle", "high"): 0.9,
    ("high", "high"): 0.9,
    ("middle", "middle"): 0.6,
    ("high", "middle"): 0.3,
    ("middle", "low"): 0.3,
    ("high", "low"): 0.1,
    # single metric: the other is not measured
    ("none", "low"): 0.1,
    ("none", "middle"): 0.5,
    ("none", "high"): 0.9,
    ("high", "none"): 0.1,
    ("middle", "none"): 0.5,
    ("low", "none"): 0.9,
    ("none", "none"): 0.0,
}


def test_interval_boundaries():
    assert interval(0.0) == "low" and interval(0.2999) == "low"
    assert interval(0.3) == "middle" and interval(0.6999) == "middle"
    assert interval(0.7) == "high" and interval(1.0) == "high"
    assert interval(None) == "none" and interval(float("nan")) == "none"


def test_transition_table_matches_target_level_and_paper():
    table = transition_table()
    plain = table[~table.hysteresis]
    assert len(plain) == 16
    for row in plain.itertuples():
        assert row.level == PAPER_TABLE[(row.m, row.f)]
        assert row.level == target_level(VALUES[row.m], VALUES[row.f])
    assert (table[table.hysteresis].level == 0.9).all()


def test_state_conditions_cover_every_state_and_agree_with_the_fsm():
    cond = state_conditions()
    assert set(cond.level) == set(STATES.values())
    merged = cond[cond.condition.str.contains("any")]
    # "m low, any f" and "f high, any m" must both lead to 0.9 (conservative behaviour)
    assert set(merged.level) == {0.9}
    for row in cond[cond["mode"] == "multi"].itertuples():
        if " and " in row.condition:
            _, m, _, _, f = row.condition.split()
            assert target_level(VALUES[m], VALUES[f]) == row.level
