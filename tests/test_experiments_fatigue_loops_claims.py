"""App. Fig. 8's claims and sentences (repro.experiments.fatigue_loops._claims)."""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
import pytest

from repro.experiments import fatigue_loops as fl


def test_structural_claim_holds():
    assert fl.structural_claim().status == "holds"


@pytest.fixture(scope="module")
def stored():
    tables, meta, stale = fl.load_loops()
    return tables, meta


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


def test_region_and_rest_rows(stored):
    tables, _ = stored
    rows = fl.region_claims(fl.loop_regions(tables["loops"]), tables["noise_free"]) + fl.rest_claims(
        fl.rest_summary(tables["rest"])
    )
    assert {r.kind for r in rows} == {"finding"}
    with pytest.raises(ValueError, match="loop_regions"):
        fl.region_claims(pd.DataFrame({"x": [1]}), tables["noise_free"])
