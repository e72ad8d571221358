"""Paper 1, Fig. 10 over seeds (repro.experiments.fatigue_learning.seed_sweep): the sweep over seeds
(parallel and cached), its summary and the claims rows."""

from __future__ import annotations

import pandas as pd
import pytest
from _fatigue_learning import frame

from repro.experiments.fatigue_learning.pen_path import session_claim
from repro.experiments.fatigue_learning.seed_sweep import SWEEP_COLUMNS, pen_path_claims, sweep_summary


def test_claim_over_seeds_parallel_and_cached_equals_serial(tmp_path, monkeypatch):
    """The Fig. 10 sweep through the runner (2 processes, cache) gives the serial rows exactly."""
    import numpy as np
    import pandas as pd

    from repro.experiments.fatigue_learning.seed_sweep import claim_over_seeds

    monkeypatch.setenv("REPRO_CACHE", str(tmp_path / "cache"))
    kwargs = dict(fs=25.0, check_obstacle=False)
    serial = pd.DataFrame([session_claim(s, **kwargs).summary() for s in (0, 1)])
    parallel = claim_over_seeds([0, 1], jobs=2, cache=True, **kwargs)
    pd.testing.assert_frame_equal(parallel, serial)
    again = claim_over_seeds([0, 1], jobs=1, cache=True, **kwargs)  # read back from the cache
    pd.testing.assert_frame_equal(again, serial)
    assert any((tmp_path / "cache").rglob("*")), "the sweep stored nothing in the cache"
    assert np.isfinite(serial["ratio_pen"]).all()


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


def test_sweep_summary(claim):
    sweep = pd.DataFrame([claim.summary(), {**claim.summary(), "seed": 1, "ratio_joint": 1.5}])
    summary = sweep_summary(sweep)
    assert summary["seeds"] == 2 and summary["joint ratio < 1"] == 1
    assert set(SWEEP_COLUMNS) <= set(sweep.columns)
    with pytest.raises(ValueError, match="sweep"):
        sweep_summary(pd.DataFrame())
