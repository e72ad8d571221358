"""Fatigue loops and claims of paper 2's runs (repro.experiments.arbitration.loops, ._claims, and
App. Fig. 8's person models): the loops of Fig. 11, the paper's observation on them, Figs. 8-10's claims."""

from __future__ import annotations

import dataclasses

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from repro.experiments.arbitration import (
    adaptation_configs,
    claims,
    high_state_entries,
    loop_claims,
    loop_verdicts,
    loops_frame,
)
from repro.experiments.claims import Claim, claims_frame
from repro.experiments.closed_loop import (
    ClosedLoopResult,
    calibrated_threshold,
    experiment,
)
from repro.plotting.arbitration import draw_loop_entries


def _result(level, rate_hz=200.0, name="high_manipulability", **fields):
    """A ClosedLoopResult around a hand-made level trace (one value per control period)."""
    level = np.asarray(level, dtype=float)
    n = len(level)
    control = pd.DataFrame(
        {
            "t_s": np.arange(n) / rate_hz,
            "pose": "D_HMP",
            "a": level,
            "level": level,
            "m": np.full(n, np.nan),
            "f": np.full(n, np.nan),
            "desired_force_N": 50.0,
            "robot_force_N": 50.0 * level,
            "measured_force_N": 50.0,
            "human_force_N": 50.0 * (1 - level),
            "activation_true": 0.1,
        }
    )
    config = experiment(name, **fields)
    return ClosedLoopResult(config, 0, control, pd.DataFrame(), pd.DataFrame(), {"total": 1.0})


def _trace(*segments):
    """Concatenate (level, periods) segments."""
    return np.concatenate([np.full(n, lv) for lv, n in segments])


def test_adaptation_configs_hold_the_three_person_models():
    configs = adaptation_configs(quick=True, quick_duration_s=30.0, effort_adaptation=0.6)
    base, adapting, threshold = configs.values()
    assert [c.duration_s for c in configs.values()] == [30.0] * 3
    assert base.person.effort_adaptation == 1.0 and adapting.person.effort_adaptation == 0.6
    assert adapting.activation_threshold == base.activation_threshold == 0.05
    assert threshold.activation_threshold == pytest.approx(calibrated_threshold(base))
    assert dataclasses.replace(adapting.person, effort_adaptation=1.0) == base.person
    labels = list(adaptation_configs(duration_s=99.0))
    assert labels[0].startswith("unchanging person") and labels[1].startswith("(a) effort x0.6")
    assert adaptation_configs(duration_s=99.0)[labels[0]].duration_s == 99.0


# -- loops and the paper's observation -----------------------------------------------------------

#: Two loops through the high state, then two through the intermediate state only, then a loop
#: still rising when the run ends.
PAPER_LIKE = _trace((0.0, 1), (0.1, 50), (0.3, 40), (0.9, 30), (0.1, 50), (0.3, 20), (0.9, 10), (0.1, 30),
                    (0.3, 20), (0.1, 20), (0.3, 20), (0.1, 20), (0.3, 10))  # fmt: skip


def test_high_state_entries_count_per_loop():
    loops = high_state_entries(_result(PAPER_LIKE))
    assert loops["loop"].tolist() == [1, 2, 3, 4, 5]
    assert loops["high_entries"].tolist() == [1, 1, 0, 0, 0]
    assert loops["peak_level"].tolist() == [0.9, 0.9, 0.3, 0.3, 0.3]
    assert loops["complete"].tolist() == [True, True, True, True, False]
    assert loops["judged"].tolist() == [True, True, True, True, False]
    assert loops["start_s"].iloc[0] == pytest.approx(51 / 200)
    assert loops["end_s"].iloc[0] == pytest.approx(121 / 200) and np.isnan(loops["end_s"].iloc[-1])
    # a loop that returns to the high state twice (0.9 -> 0.6 -> 0.9) counts two entries
    twice = high_state_entries(_result(_trace((0.1, 5), (0.9, 5), (0.6, 5), (0.9, 5), (0.1, 5))))
    assert twice["high_entries"].tolist() == [2]
    assert high_state_entries(_result(np.full(50, 0.1))).empty


def test_high_state_entries_rejects_bad_input():
    with pytest.raises(TypeError, match="result"):
        high_state_entries(pd.DataFrame({"level": [0.1]}))
    with pytest.raises(ValueError, match="base"):
        high_state_entries(_result(PAPER_LIKE), base=0.95)


def _status(rows):
    return [row.status for row in rows]


def test_loop_claims_hold_for_the_paper_pattern_and_fail_for_recurring_highs():
    rows = loop_claims(_result(PAPER_LIKE), "paper-like")
    assert all(isinstance(r, Claim) and r.kind == "finding" for r in rows)
    assert [r.ours for r in rows] == [2.0, 0.0, 2.0]
    assert _status(rows) == ["holds", "holds", "holds"]
    assert all("(paper-like)" in r.claim and r.figure == "Fig. 11" for r in rows)
    recurring = _trace(
        (0.1, 20), (0.3, 20), (0.9, 20), (0.1, 20), (0.3, 20), (0.9, 20), (0.1, 20), (0.9, 20), (0.1, 5)
    )
    assert _status(loop_claims(_result(recurring))) == ["holds", "fails", "holds"]
    # the run ends before a third loop can be judged: the claim cannot be checked
    short = _trace((0.1, 20), (0.9, 20), (0.1, 20), (0.9, 20), (0.1, 20), (0.3, 20))
    assert _status(loop_claims(_result(short))) == ["holds", "holds", "fails"]
    with pytest.raises(TypeError, match="variant"):
        loop_claims(_result(short), 3)
    with pytest.raises(ValueError, match="figure"):
        loop_claims(_result(short), "x", " ")


def test_claims_are_rows_of_the_schema():
    rows = claims(_result(PAPER_LIKE), "App. Fig. 3")
    frame = claims_frame(rows)
    assert set(frame["figure"]) == {"App. Fig. 3"}
    assert set(frame["kind"]) <= {"measured", "consistency", "not comparable"}
    # the loops of Discussion A are App. Fig. 8's rows (a mechanism), not one run's
    assert not frame["claim"].str.startswith("loops reaching").any()
    assert frame["claim"].str.contains(r"\[high-manipulability run").all()


def test_loops_frame_and_plot():
    results = {"x": _result(PAPER_LIKE), "y": _result(_trace((0.1, 5), (0.9, 5), (0.1, 5)))}
    frame = loops_frame(results)
    assert frame.columns[0] == "variant" and frame.groupby("variant").size().to_dict() == {"x": 5, "y": 1}
    fig, ax = plt.subplots()
    draw_loop_entries(ax, frame)
    heights = [bar.get_height() for bar in ax.patches]
    assert heights == frame["high_entries"].tolist()
    assert sum(bool(bar.get_hatch()) for bar in ax.patches) == int((~frame["complete"]).sum())
    plt.close(fig)
    with pytest.raises(TypeError, match="loops"):
        draw_loop_entries(ax, frame.drop(columns="variant"))
    with pytest.raises(TypeError, match="results"):
        loops_frame({})


def test_loop_verdicts_name_the_variant_that_matches():
    recurring = _trace((0.1, 20), (0.9, 20), (0.1, 20), (0.9, 20), (0.1, 20), (0.9, 20), (0.1, 5))
    verdicts = loop_verdicts({"paper-like": _result(PAPER_LIKE), "recurring": _result(recurring)})
    assert verdicts["matches_paper"].tolist() == [True, False]
    assert verdicts.loc[1, ["high_in_first_two", "high_after_second", "judged_after_second"]].tolist() == [
        2,
        1,
        1,
    ]
    with pytest.raises(TypeError, match="results"):
        loop_verdicts([])


# -- the experiment-specific claims on hand-made logs --------------------------------------------


def _log(name, pose, level, f, frames=None, **fields):
    r = _result(level, name=name, **fields)
    control = r.control.assign(pose=pose, f=f)
    frames = pd.DataFrame() if frames is None else frames
    return ClosedLoopResult(r.config, 0, control, frames, r.emg, r.timing)


def _row(rows, start):
    (row,) = [r for r in rows if r.claim.startswith(start)]
    return row


def test_fig9_lift_peaks_are_read_per_lift_length():
    t = np.arange(90 * 200) / 200.0
    # f peaks at 0.5 just after the 5 s lift (10-15 s) and at 0.8 after the 10 s lift (40-50 s)
    f = np.interp(t, [0, 10, 15.5, 30, 40, 50.5, 70, 90], [0, 0, 0.5, 0.1, 0.1, 0.8, 0.2, 0.1])
    rows = claims(_log("fatigue", "HMP", np.full(t.size, 0.1), f))
    short, long = _row(rows, "highest peak f after the 5 s"), _row(rows, "lowest peak f after the 10 s")
    assert short.ours == pytest.approx(0.5, abs=1e-3) and short.status == "holds"
    assert long.ours == pytest.approx(0.8, abs=1e-3) and long.status == "holds"
    assert {short.kind, long.kind} == {"not comparable"}


def test_fig8_pose_levels_count_poses_held_long_enough():
    pose = np.r_[np.full(4000, "HMP"), np.full(4000, "MMP"), np.full(2000, "LMP")].astype(object)
    level = np.r_[np.full(4000, 0.1), np.full(3000, 0.1), np.full(1000, 0.5), np.full(2000, 0.5)]
    row = _row(claims(_log("manipulability", pose, level, np.full(10000, np.nan))), "share of the 2 poses")
    assert row.ours == 1.0 and row.kind == "consistency"
    level[7000:8000] = 0.9  # MMP ends at the wrong level
    row = _row(claims(_log("manipulability", pose, level, np.full(10000, np.nan))), "share of the 2 poses")
    assert row.ours == 0.5 and row.status == "fails"


def test_fig10_rest_carried_into_the_high_pose():
    pose = np.r_[np.full(3000, "D_MMP_SIDEWAYS"), np.full(3000, "D_HMP")].astype(object)
    level = np.r_[np.full(2000, 0.6), np.full(1600, 0.9), np.full(2400, 0.3)]  # 0.9 for 3 s into D_HMP
    f = np.r_[np.linspace(0.2, 0.75, 3000), np.linspace(0.75, 0.1, 3000)]
    frames = pd.DataFrame({"pose": ["D_MMP", "D_MMP", "D_HMP"], "m_norm": [0.45, 0.55, 0.97]})
    rows = claims(_log("multi_metric", pose, level, f, frames))
    rest = _row(rows, "time a stays at 0.9")
    assert rest.ours == pytest.approx(3.0) and rest.kind == "not comparable" and rest.status == "holds"
    assert _row(rows, "highest f in the sideways").ours == pytest.approx(0.75, abs=1e-3)
    assert _row(
        rows, "mean normalised m (sigmoid, before the moving average) in D_MMP"
    ).ours == pytest.approx(0.5)
    assert _row(
        rows, "mean normalised m (sigmoid, before the moving average) in D_HMP"
    ).ours == pytest.approx(0.97)
