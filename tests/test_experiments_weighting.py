"""Paper 1's weighting-sensitivity grid (repro.experiments.weighting and its report)."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from repro.experiments.claims import claims_frame
from repro.experiments.weighting import (
    ROW_COLUMNS,
    code_hash,
    demonstrations_at,
    load_dataset,
    oracle_weights,
    ratio_table,
    save_dataset,
    weighting_point,
    weighting_summary,
)
from repro.experiments.weighting_report import (
    dilution_fit,
    dilution_table,
    setting_row,
    staleness_note,
    stored_grid,
    weighting_claims,
    weighting_facts,
    weighting_sentences,
)
from repro.learning import aligned_rmse, learn_trajectory
from repro.sim.baxter import Baxter


@pytest.fixture(scope="module")
def point():
    return weighting_point(2, 1.0, True, n_components=(8,))


def test_point_matches_a_direct_learning_call(point):
    from repro.experiments.weighting import _selection

    trials, paper, _ = _selection(2)
    demos = demonstrations_at(2, 1.0, True, trials=trials)
    learned = learn_trajectory(demos.joints, paper, demos.fs, reference=0, n_components=8)
    with Baxter(pen_offset=demos.pen_offset) as robot:
        pen = aligned_rmse(robot.tip_path(learned.joints), demos.reference_tip)
    joint = aligned_rmse(learned.joints[:, :6], demos.reference_joints[:, :6])
    row = point[(point.method == "pipeline") & (point.scheme == "paper")].iloc[0]
    assert row.pen_rmse_m == pytest.approx(pen, rel=1e-9)
    assert row.joint_rmse_rad == pytest.approx(joint, rel=1e-9)
    assert list(point.columns) == ROW_COLUMNS
    assert len(point) == 4 + 4  # one K x 4 schemes, and 4 schemes of the no-model average
    # the equal scheme's literal measure is its own reference
    eq = point[point.scheme == "equal"]
    assert np.allclose(eq.closeness_m, eq.closeness_equal_m)


def test_oracle_weights_are_inverse_variance_of_the_truth():
    from repro.experiments.weighting import _selection

    trials, _, _ = _selection(2)
    demos = demonstrations_at(2, 1.0, True, trials=trials)
    w = oracle_weights(demos, trials)
    for k in range(len(trials)):
        offset = demos.deviation[k] + demos.systematic[k]
        assert w[k] == pytest.approx(1 / np.mean(np.sum(offset**2, axis=1)))
    # more fatigue, larger offsets: the last (most fatigued) trials get the smallest weights
    assert w[-1] < w[0]
    # the systematic error lowers the weight of the fatigued trials
    plain = oracle_weights(demonstrations_at(2, 1.0, False, trials=trials), trials)
    assert w[-1] < plain[-1]
    with pytest.raises(ValueError, match="trials"):
        oracle_weights(demos, [99])
    with pytest.raises(TypeError, match="demos"):
        oracle_weights("demos", trials)


def _hand_rows() -> pd.DataFrame:
    """Two seeds at one setting, K = 16: known ratios paper/equal 0.5 and 1.5, oracle 0.8 and 0.9."""
    rows = []
    for seed, (r_paper, r_oracle) in enumerate([(0.5, 0.8), (1.5, 0.9)]):
        for scheme, r in (("paper", r_paper), ("oracle", r_oracle), ("equal", 1.0), ("factor", 1.0)):
            rows.append(
                dict(
                    severity=1.0,
                    systematic=False,
                    seed=seed,
                    method="pipeline",
                    n_components=16,
                    scheme=scheme,
                    pen_rmse_m=0.01 * r,
                    joint_rmse_rad=0.02 * r * r,
                    closeness_m=0.5 * r,
                    closeness_equal_m=0.5,
                )
            )
    return pd.DataFrame(rows)[ROW_COLUMNS]


def test_summary_medians_and_shares_on_a_hand_made_table():
    summary = weighting_summary(_hand_rows()).set_index("scheme")
    assert set(summary.index) == {"paper", "factor", "oracle"}
    assert summary.loc["paper", "seeds"] == 2
    assert summary.loc["paper", "median_ratio_pen"] == pytest.approx(1.0)
    assert summary.loc["paper", "share_pen_below_1"] == pytest.approx(0.5)
    assert summary.loc["paper", "median_ratio_joint"] == pytest.approx((0.25 + 2.25) / 2)
    assert summary.loc["oracle", "median_ratio_pen"] == pytest.approx(0.85)
    assert summary.loc["oracle", "share_pen_below_1"] == pytest.approx(1.0)
    assert summary.loc["factor", "share_pen_below_1"] == pytest.approx(0.0)
    assert summary.loc["oracle", "median_ratio_literal"] == pytest.approx(0.85)


def test_ratio_table_rejects_incomplete_tables():
    rows = _hand_rows()
    with pytest.raises(ValueError, match="rows"):
        ratio_table(rows.drop(columns="closeness_m"))
    with pytest.raises(ValueError, match="equal"):
        ratio_table(rows[~((rows.scheme == "equal") & (rows.seed == 1))])
    with pytest.raises(ValueError, match="rows"):
        ratio_table(rows.iloc[:0])


def test_claims_and_conclusion_come_from_the_summary():
    rows = pd.concat([_hand_rows(), _hand_rows().assign(systematic=True)], ignore_index=True)
    avg = rows.assign(method="average", n_components=0)
    summary = weighting_summary(pd.concat([rows, avg], ignore_index=True))
    claims = claims_frame(weighting_claims(summary))
    assert len(claims) == 4 and list(claims.kind) == ["finding", "consistency"] * 2
    assert claims.ours.tolist() == pytest.approx([1.0, 1.0, 1.0, 1.0])
    assert set(claims.status) == {"fails"}  # a median ratio of exactly 1 is not < 1
    with pytest.raises(ValueError, match="rows"):
        setting_row(summary, systematic=False, severity=3.0)


def test_stale_detection(tmp_path):
    rows = _hand_rows()
    floor = pd.DataFrame(dict(n_components=[8], pen_rmse_m=[0.02], joint_rmse_rad=[0.05]))
    meta_path = save_dataset(rows, floor, dict(seeds=2), tmp_path)
    back, floor_back, meta, stale = load_dataset(tmp_path)
    assert not stale and meta["code_sha256"] == code_hash() and meta["rows"] == len(rows)
    assert np.allclose(back.pen_rmse_m, rows.pen_rmse_m) and back.systematic.dtype == bool
    assert "STALE" not in staleness_note(meta, stale)
    meta["code_sha256"] = "0" * 64  # as if the library had changed since the grid was made
    meta_path.write_text(json.dumps(meta))
    *_, stale = load_dataset(tmp_path)
    assert stale and staleness_note(meta, stale).startswith("STALE")
    with pytest.raises(ValueError, match="folder"):
        load_dataset(tmp_path / "missing")


def test_bad_input_names_the_argument():
    with pytest.raises(ValueError, match="seed"):
        weighting_point(-1, 1.0)
    with pytest.raises(ValueError, match="severity"):
        weighting_point(0, float("nan"))
    with pytest.raises(ValueError, match="severity"):
        weighting_point(0, -1.0)
    with pytest.raises(ValueError, match="n_components"):
        weighting_point(0, 1.0, n_components=(0,))
    with pytest.raises(TypeError, match="systematic"):
        weighting_point(0, 1.0, "yes")
    with pytest.raises(TypeError, match="meta"):
        staleness_note("meta", False)


def test_dilution_model_by_hand():
    """sqrt(L^2 + r^2 E^2) / sqrt(L^2 + E^2) with L the floor, E and r the no-model error and ratio."""
    rows = pd.concat([_hand_rows(), _hand_rows().assign(method="average", n_components=0)], ignore_index=True)
    floor = pd.DataFrame(dict(seed=[0, 1], n_components=[16, 16], pen_rmse_m=[0.003, 0.004]))
    rows = rows.assign(n_components=np.where(rows.method == "pipeline", 16, 0))
    table = dilution_table(rows, floor)
    ratio = ratio_table(rows)
    for r in table.itertuples():
        avg = ratio[(ratio.method == "average") & (ratio.seed == r.seed) & (ratio.scheme == "paper")].iloc[0]
        L, E, q = r.L_m, avg.pen_rmse_m_equal, avg.ratio_pen
        assert r.predicted == pytest.approx(np.sqrt((L**2 + q**2 * E**2) / (L**2 + E**2)))
        assert r.residual == pytest.approx(r.observed - r.predicted)
    fit = dilution_fit(table)
    assert fit.rms_residual_fitted.iloc[0] <= fit.rms_residual.iloc[0] + 1e-12
    with pytest.raises(ValueError, match="floor"):
        dilution_table(rows, floor.drop(columns="seed"))


@pytest.fixture(scope="module")
def grid():
    rows, floor, meta, stale = stored_grid()
    return rows, floor, meta


def test_stored_grid_runs_every_k_and_the_floor_per_seed(grid):
    rows, floor, meta = grid
    ks = set(rows[rows.method == "pipeline"].n_components)
    assert {8, 16, 32} <= ks
    assert set(floor.seed) == set(range(meta["params"]["seeds"]))
    assert {8, 16, 32} <= set(floor.n_components)


def test_sentences_state_the_grids_numbers(grid):
    """Each number of the conclusion is recomputed here from the stored rows, independently."""
    rows, floor, _ = grid
    facts = weighting_facts(rows, floor)
    text = " ".join(weighting_sentences(facts))
    r = ratio_table(rows)
    paper = r[(r.method == "pipeline") & (r.n_components == 16) & (r.scheme == "paper") & ~r.systematic]
    for sev, g in paper.groupby("severity"):
        if sev > 0:
            assert f"{g.ratio_pen.median():.2f}" in text
    avg0 = r[(r.method == "average") & (r.scheme == "paper") & (r.severity == 0) & ~r.systematic]
    assert f"{avg0.ratio_pen.median():.3f} (preset)" in text
    lit0 = paper[paper.severity == 0].ratio_literal.median()
    assert f"{lit0:.3f} at severity 0" in text
    for k, v in floor.groupby("n_components").pen_rmse_m.median().items():
        assert f"{1e3 * v:.1f} mm at K = {k}" in text
    # the sentence says the gain is diluted, not switched off, only while the data say so
    fit16 = facts["dilution"].set_index("n_components").loc[16]
    assert f"misses by {fit16.rms_residual:.3f} RMS" in text
