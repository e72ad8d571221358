"""Fig. 11's loops and Fig. 10's rest as mechanisms (repro.experiments.fatigue_loops)."""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
import pytest

from repro.experiments import fatigue_loops as fl


def test_structural_result_every_loop_after_the_first_is_the_same():
    """A time-invariant person without noise: loops 2, 3, ... have one duration and one peak."""
    loops = fl.noise_free_loops(0.05, 1.0, duration_s=600.0)
    done = loops[loops.complete]
    assert len(done) >= 4
    spans = (done.end_s - done.start_s).to_numpy()[1:]
    assert np.ptp(spans) <= 0.01  # two control periods
    assert np.ptp(done.peak_f.to_numpy()[1:]) <= 1e-4
    assert (done.high_entries > 0).all()  # and every one reaches the high state
    assert fl.structural_claim().status == "holds"


def test_a_change_over_time_can_give_the_papers_account():
    """Without noise, an effort that drops after each rest gives two high loops, then intermediate
    ones, in a band of factors; the unchanging person never does (noise-free arithmetic:
    0.0975 k > A_th > 0.0975 k^2 and 0.1225 k^2 > A_th at A_th = 0.05)."""
    at = fl.loop_outcome(fl.noise_free_loops(0.05, 0.6, duration_s=360.0))
    assert at["matches_paper"] and at["high_in_first_two"] == 2 and at["high_after_second"] == 0
    assert not fl.loop_outcome(fl.noise_free_loops(0.05, 1.0, duration_s=360.0))["matches_paper"]
    assert not fl.loop_outcome(fl.noise_free_loops(0.05, 0.5, duration_s=360.0))["matches_paper"]


def test_loop_outcome_counts():
    loops = pd.DataFrame(
        dict(
            judged=[True, True, True, True, False],
            high_entries=[1, 1, 0, 0, 0],
            start_s=[10, 70, 130, 170, 230],
        )
    )
    out = fl.loop_outcome(loops)
    assert out == dict(
        high_in_first_two=2, high_after_second=0, judged_after_second=2, matches_paper=True, loops_within=4
    )
    with pytest.raises(TypeError, match="loops"):
        fl.loop_outcome(pd.DataFrame({"x": [1]}))


@pytest.fixture(scope="module")
def stored():
    tables, meta, stale = fl.load_loops()
    return tables, meta


def test_stored_grids_have_their_stated_size(stored):
    tables, meta = stored
    params = meta["params"]
    assert params["seeds"] >= 20
    assert len(tables["loops"]) == params["seeds"] * len(params["thresholds"]) * len(params["factors"])
    assert len(tables["rest"]) == params["seeds"] * len(params["rates"])
    regions = fl.loop_regions(tables["loops"])
    assert (regions.seeds == params["seeds"]).all()


def test_sentences_state_the_grids_numbers(stored):
    tables, _ = stored
    regions, rest = fl.loop_regions(tables["loops"]), fl.rest_summary(tables["rest"])
    text = " ".join(fl.loop_sentences(regions, tables["noise_free"], rest))
    unchanging = regions[np.isclose(regions.effort_adaptation, 1.0)].share_matching.max()
    assert (
        f"none of {int(regions.seeds.min())} seeds" if unchanging == 0 else f"at most {unchanging:.0%} of"
    ) in text
    holds = regions[regions.share_matching >= fl.REGION_SHARE]
    assert f"in {len(holds)} of {len(regions)} cells" in text
    for r in rest.itertuples():
        assert f"{r.median_rest_s:.1f} s at R = {r.recovery_rate:g}" in text
    # every percentage in the text is one of the grid's shares
    shares = {f"{v:.0%}" for v in regions.share_matching} | {f"{fl.REGION_SHARE:.0%}"}
    assert set(re.findall(r"\d+%", text)) <= shares


def test_rest_falls_with_the_recovery_rate(stored):
    rest = fl.rest_summary(stored[0]["rest"]).sort_values("recovery_rate")
    assert np.all(np.diff(rest.median_rest_s.to_numpy()) < 0)


def test_region_and_rest_rows(stored):
    tables, _ = stored
    rows = fl.region_claims(fl.loop_regions(tables["loops"]), tables["noise_free"]) + fl.rest_claims(
        fl.rest_summary(tables["rest"])
    )
    assert {r.kind for r in rows} == {"finding"}
    with pytest.raises(ValueError, match="loop_regions"):
        fl.region_claims(pd.DataFrame({"x": [1]}), tables["noise_free"])
