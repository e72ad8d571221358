"""Test helper for paper 1's experiment modules: their claims rows as a checked table."""

from __future__ import annotations

from repro.experiments.claims import KINDS, claims_frame


def frame(rows):
    """``claims_frame(rows)``, after checking every row is a paper-1 row of a known kind."""
    table = claims_frame(rows)
    assert set(table.kind) <= set(KINDS)
    assert (table.paper == "fatigue_learning").all()
    return table
