"""Paper 1's weighting grid, its summary and its stored copy (repro.experiments.weighting.grid)."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from _weighting import hand_rows

from repro.experiments.weighting.grid import (
    code_hash,
    load_dataset,
    ratio_table,
    save_dataset,
    weighting_summary,
)
from repro.experiments.weighting.point import weighting_point
from repro.experiments.weighting_report import staleness_note
from repro.runner import source_files


def test_summary_medians_and_shares_on_a_hand_made_table():
    summary = weighting_summary(hand_rows()).set_index("scheme")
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
    rows = hand_rows()
    with pytest.raises(ValueError, match="rows"):
        ratio_table(rows.drop(columns="closeness_m"))
    with pytest.raises(ValueError, match="equal"):
        ratio_table(rows[~((rows.scheme == "equal") & (rows.seed == 1))])
    with pytest.raises(ValueError, match="rows"):
        ratio_table(rows.iloc[:0])


def test_stale_detection(tmp_path):
    rows = hand_rows()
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


def test_code_hash_covers_every_module_of_the_package():
    """A change to any module of the weighting package marks the stored grid stale."""
    names = {p.name for p in source_files(weighting_point) if p.parent.name == "weighting"}
    assert names == {"__init__.py", "point.py", "floor.py", "grid.py"}
