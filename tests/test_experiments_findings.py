"""The README's findings section is what repro.experiments.findings writes from the committed data."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from repro.experiments.findings import END, START, claim_value, findings_markdown, kind_counts

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "figures" / "claims.csv"


@pytest.fixture(scope="module")
def table():
    if not TABLE.exists():
        pytest.skip("figures/claims.csv is written by `make figures`")
    return pd.read_csv(TABLE, keep_default_na=False)


def test_readme_section_is_written_from_the_committed_data(table):
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split(START, 1)[1].split(END, 1)[0].strip()
    assert section == findings_markdown(table).strip(), (
        "README findings differ from the data: run make figures"
    )


def test_kind_counts_and_lookup(table):
    counts = kind_counts(table)
    for kind, g in table.groupby("kind"):
        assert f"{kind} {len(g)} (" in counts
    with pytest.raises(ValueError, match="expected 1"):
        claim_value(table, "no_such_stem", "x")
