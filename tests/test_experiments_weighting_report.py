"""The report of paper 1's weighting grid (repro.experiments.weighting_report)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from _weighting import hand_rows

from repro.experiments.claims import claims_frame
from repro.experiments.weighting import ratio_table, weighting_summary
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


def test_claims_and_conclusion_come_from_the_summary():
    rows = pd.concat([hand_rows(), hand_rows().assign(systematic=True)], ignore_index=True)
    avg = rows.assign(method="average", n_components=0)
    summary = weighting_summary(pd.concat([rows, avg], ignore_index=True))
    claims = claims_frame(weighting_claims(summary))
    assert len(claims) == 4 and list(claims.kind) == ["finding", "consistency"] * 2
    assert claims.ours.tolist() == pytest.approx([1.0, 1.0, 1.0, 1.0])
    assert set(claims.status) == {"fails"}  # a median ratio of exactly 1 is not < 1
    with pytest.raises(ValueError, match="rows"):
        setting_row(summary, systematic=False, severity=3.0)


def test_staleness_note_rejects_bad_metadata():
    with pytest.raises(TypeError, match="meta"):
        staleness_note("meta", False)


def test_dilution_model_by_hand():
    """sqrt(L^2 + r^2 E^2) / sqrt(L^2 + E^2) with L the floor, E and r the no-model error and ratio."""
    rows = pd.concat([hand_rows(), hand_rows().assign(method="average", n_components=0)], ignore_index=True)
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
