"""figures/claims.csv, the one claims table (written by ``make figures`` from the sidecars).

Every row is re-checked against its tolerance and its kind's definition; every ``measured`` row
holds, except the ones listed in NOT_REPRODUCED: statements of the papers that our reproduction
measures and does not confirm.  That list is strict both ways: a listed claim that starts to hold,
or a new failing one, fails the test, so a change of outcome is always seen and written down.

``REPRO_CLAIMS`` points the tests at another table (CI: the one ``make verify`` rebuilt from
scratch), and ``REPRO_CLAIMS_REFERENCE`` at the committed one it must agree with.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.experiments.claims import BECAUSE, COLUMNS, KINDS, PAPERS, Claim

ROOT = Path(__file__).resolve().parents[1]
TABLE = Path(os.environ.get("REPRO_CLAIMS", ROOT / "figures" / "claims.csv"))
PAPER_TEXTS = {
    "fatigue_learning": ROOT.parent / "shared" / "papers" / "000_bdd81b08380ce1ce.txt",
    "arbitration": ROOT.parent / "shared" / "papers" / "001_66ecb69db22313c1.txt",
}

#: (stem, start of the claim text) -> why ours does not confirm it (stated in the notebook too).
NOT_REPRODUCED = {
    ("arbitration_fig03_fsm", "share of a 0.1 -> 0.9 step covered after 5 s"): (
        "Eq. (1)-(2) read literally never leave a_0: the step covers 2e-9 of the way in 5 s"
    ),
    ("fatigue_learning_fig06_onset", "largest |our fatigue factor - the paper's weight|"): (
        "our factors from the cubic of our AIE are not the paper's 0.9 ... 0.2"
    ),
}


def _table() -> pd.DataFrame:
    if not TABLE.exists():
        pytest.skip(f"{TABLE} is written by `make figures`")
    return pd.read_csv(TABLE, keep_default_na=False)


def _key(row) -> tuple[str, str] | None:
    for stem, start in NOT_REPRODUCED:
        if row.stem == stem and row.claim.startswith(start):
            return stem, start
    return None


def _words(text: str) -> str:
    """Text with comment markers, markdown emphasis and runs of whitespace removed (for quotes)."""
    text = re.sub(r"^\s*# ?", "", text, flags=re.M)
    return re.sub(r"\s+", " ", text.replace("*", "")).strip().lower()


def test_table_covers_both_papers_with_valid_rows():
    table = _table()
    assert list(table.columns) == ["stem", *COLUMNS]
    assert set(table["paper"]) == set(PAPERS), "claims.csv must hold rows of both papers"
    assert set(table["kind"]) <= set(KINDS)
    assert {"measured", "consistency", "finding"} <= set(table["kind"])
    for row in table.itertuples():
        fields = {c: getattr(row, c) for c in COLUMNS if c != "status"}
        claim = Claim(**{**fields, "paper_value": str(row.paper_value), "ours": float(row.ours)})
        assert row.status == claim.status, f"{row.stem}: {row.claim!r} says {row.status}"
        assert row.because.startswith(BECAUSE[row.kind])


def test_no_claim_appears_twice():
    table = _table()
    twice = table[table.duplicated(["paper", "claim"], keep=False)]
    assert twice.empty, f"rows counted twice: {twice[['stem', 'claim']].to_dict('records')}"


def test_every_measured_claim_holds_or_is_listed():
    table = _table()
    measured = table[table["kind"] == "measured"]
    assert len(measured) >= 5
    failing = {(r.stem, r.claim) for r in measured.itertuples() if r.status == "fails"}
    unlisted = sorted(c for s, c in failing if _key(pd.Series({"stem": s, "claim": c})) is None)
    assert not unlisted, f"measured claims that fail and are not in NOT_REPRODUCED: {unlisted}"
    listed = {_key(r) for r in measured.itertuples() if r.status == "fails"}
    stale = sorted(set(NOT_REPRODUCED) - listed)
    assert not stale, f"NOT_REPRODUCED lists claims that now hold or are gone: {stale}"


def test_goals_are_the_notebooks_stated_goals():
    """A tolerance from a goal: the notebook states the same goal, and a bound's number is in it."""
    table = _table()
    goals = table[table.tolerance_from.str.startswith("goal:")]
    assert len(goals) >= 10
    texts: dict = {}
    for row in goals.itertuples():
        path = ROOT / "notebooks" / f"{row.stem}.py"
        text = texts.setdefault(row.stem, _words(path.read_text(encoding="utf-8")))
        goal = row.tolerance_from.removeprefix("goal:").strip()
        assert _words(goal) in text, f"{row.stem}: the notebook does not state the goal {goal!r}"
        bound = re.match(r"^\s*(<=|<|>=|>|==)\s*(\S+)\s*$", row.tolerance)
        if bound:
            assert bound.group(2) in goal, f"{row.stem}: tolerance {row.tolerance!r} is not the goal {goal!r}"


def test_paper_tolerances_quote_the_paper():
    """A tolerance from the paper quotes its words (the part in quotes is in the paper's text)."""
    table = _table()
    missing = [p for p in PAPER_TEXTS.values() if not p.exists()]
    if missing:
        pytest.skip(f"the papers' texts are not on this machine ({missing[0]})")
    papers = {k: _words(p.read_text(encoding="utf-8")) for k, p in PAPER_TEXTS.items()}
    rows = table[table.tolerance_from.str.startswith("paper:")]
    assert len(rows) >= 10
    for row in rows.itertuples():
        quote = re.search(r"'(.+?)'(?=\s|$|\()", row.tolerance_from)
        assert quote, f"{row.stem}: {row.tolerance_from!r} quotes nothing"
        assert _words(quote.group(1)) in papers[row.paper], (
            f"{row.stem}: not the paper's words: {quote.group(1)!r}"
        )


def test_table_agrees_with_the_reference():
    """CI: the table rebuilt from scratch (``make verify``) against the committed one."""
    ref = os.environ.get("REPRO_CLAIMS_REFERENCE")
    if not ref:
        pytest.skip("REPRO_CLAIMS_REFERENCE is set by .ci/run after `make verify`")
    table, reference = _table(), pd.read_csv(ref, keep_default_na=False)
    key = ["stem", "claim"]
    assert sorted(map(tuple, table[key].to_numpy())) == sorted(map(tuple, reference[key].to_numpy()))
    merged = table.merge(reference, on=key, suffixes=("", "_ref"))
    for column in ("kind", "status", "tolerance", "tolerance_from"):
        differ = merged[merged[column] != merged[f"{column}_ref"]]
        assert differ.empty, f"{column} differs: {differ[key].to_dict('records')}"
    ours, ref_ours = merged.ours.astype(float), merged.ours_ref.astype(float)
    assert np.allclose(ours, ref_ours, rtol=1e-6, atol=1e-9), (
        "a claim's number differs from the committed table"
    )
