"""figures/claims.csv, the one claims table (written by ``make figures`` from the sidecars).

Every row is re-checked against its tolerance; every ``measured`` row holds, except the ones listed
in NOT_REPRODUCED: claims of the papers that our reproduction measures and does not confirm.  That
list is strict both ways: a listed claim that starts to hold, or a new failing one, fails the test,
so a change of outcome is always seen and written down.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from repro.experiments.claims import COLUMNS, KINDS, PAPERS, satisfies

TABLE = Path(__file__).resolve().parents[1] / "figures" / "claims.csv"

#: (stem, start of the claim text) -> why ours does not confirm it (stated in the notebook too).
NOT_REPRODUCED = {
    ("fatigue_learning_fig10_pen_path", "pen-path RMSE weighted / equal, seed 0"): (
        "on seed 0 the weighted pen path is 5 % worse; over 20 seeds the median ratio is below 1"
    ),
    ("fatigue_learning_app03_onset_limits", "highest reliable true onset"): (
        "the cubic's onset is reliable up to 0.60 of the session; the generator draws up to 0.65"
    ),
    ("arbitration_fig01_task", "time a stays at 0.9 after the change from the sideways pose"): (
        "our person needs 14.8 s to recover below f = 0.3, not the paper's additional 5 s"
    ),
    ("arbitration_fig10_multi_metric_experiment", "time a stays at 0.9 after the change from the"): (
        "the same run as Fig. 1: 14.8 s instead of about 5 s"
    ),
    ("arbitration_fig11_high_manipulability", "loops after the second observed"): (
        "in the 180 s run the third loop is not finished: nothing to judge (App. 3 and App. 8 run longer)"
    ),
    ("arbitration_app03_high_manipulability_long", "loops after the second reaching the high state"): (
        "Eq. (10) has no equilibrium below 1 above A_th: the unchanging person fatigues in every loop"
    ),
    ("arbitration_app08_fatigue_adaptation", "loops after the second reaching the high state"): (
        "the unchanging person, as in App. 3"
    ),
    ("arbitration_app08_fatigue_adaptation", "loops after the second observed"): (
        "hypothesis (a): after two rests the person no longer fatigues, so no later loop starts"
    ),
    ("arbitration_app08_fatigue_adaptation", "loops reaching the high state among the first two"): (
        "hypothesis (b): with A_th between the 70 % / 90 % activations the high state is never reached"
    ),
}


def _table() -> pd.DataFrame:
    if not TABLE.exists():
        pytest.skip("figures/claims.csv is written by `make figures`")
    return pd.read_csv(TABLE, keep_default_na=False)


def _key(row) -> tuple[str, str] | None:
    for stem, start in NOT_REPRODUCED:
        if row.stem == stem and row.claim.startswith(start):
            return stem, start
    return None


def test_table_covers_both_papers_with_valid_rows():
    table = _table()
    assert list(table.columns) == ["stem", *COLUMNS]
    assert set(table["paper"]) == set(PAPERS), "claims.csv must hold rows of both papers"
    assert set(table["kind"]) <= set(KINDS)
    assert {"measured", "consistency"} <= set(table["kind"])
    for row in table.itertuples():
        expected = "holds" if satisfies(float(row.ours), row.tolerance) else "fails"
        assert row.status == expected, f"{row.stem}: {row.claim!r} says {row.status}"


def test_every_measured_claim_holds_or_is_listed():
    table = _table()
    measured = table[table["kind"] == "measured"]
    assert len(measured) >= 5
    failing = {(r.stem, r.claim) for r in measured.itertuples() if r.status == "fails"}
    unlisted = sorted(c for c in failing if _key(pd.Series({"stem": c[0], "claim": c[1]})) is None)
    assert not unlisted, f"measured claims that fail and are not in NOT_REPRODUCED: {unlisted}"
    listed = {_key(r) for r in measured.itertuples() if r.status == "fails"}
    stale = sorted(set(NOT_REPRODUCED) - listed)
    assert not stale, f"NOT_REPRODUCED lists claims that now hold or are gone: {stale}"


def test_readme_section_is_the_table():
    """figures/README.md shows claims.csv as generated, not as typed."""
    import sys

    sys.path.insert(0, str(TABLE.parents[1] / "tools"))
    import collect_claims

    table = _table()
    text = (TABLE.parent / "README.md").read_text()
    section = text.split(collect_claims.START, 1)[1].split(collect_claims.END, 1)[0].strip()
    assert section == collect_claims.claims_markdown(table)
