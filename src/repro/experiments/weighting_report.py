"""What the weighting-sensitivity grid says (paper 1, Sec. 5.3): the stored dataset, its claims and
the one-sentence conclusion, apart from :mod:`repro.experiments.weighting`.

Kept apart on purpose: the stored grid is stale when the code that computes a grid point changes
(:func:`repro.experiments.weighting.code_hash`); reading and reporting it is not part of that code,
so editing this module does not invalidate the dataset.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro import paths
from repro._checks import as_int
from repro.experiments.claims import Claim
from repro.experiments.weighting import load_dataset

__all__ = [
    "DATASET",
    "PAPER_SETTING",
    "quick_grid",
    "stored_grid",
    "staleness_note",
    "setting_row",
    "weighting_claims",
    "weighting_conclusion",
]

#: Folder of the stored grid (``make sweeps``).
DATASET = paths.DATA / "sweeps"
#: The paper's setting: K = 16 Gaussians, preset weights, our default fatigue (severity 1).
PAPER_SETTING = dict(n_components=16, scheme="paper", severity=1.0)


def quick_grid(seed: int = 0) -> dict:
    """The tiny live grid of quick mode: seed ``seed``, severities 0 and 1, K = 16 (three points)."""
    seed = as_int(seed, "seed", minimum=0)
    return dict(seeds=[seed], severities=[0.0, 1.0], n_components=[16])


def stored_grid(folder=None):
    """(rows, floor, metadata, stale) of the stored grid (default :data:`DATASET`)."""
    return load_dataset(DATASET if folder is None else folder)


def staleness_note(meta: dict, stale: bool) -> str:
    """One line saying where the grid comes from and whether it is stale against the current code."""
    if not isinstance(meta, dict):
        raise TypeError(f"meta must be a dict, got {type(meta).__name__}")
    code = str(meta.get("code_sha256", "?"))[:12]
    if stale:
        return f"STALE: stored grid made by code {code}, the library has changed since (run make sweeps)"
    return f"stored grid, current code {code}"


def setting_row(summary: pd.DataFrame, *, systematic: bool, method: str = "pipeline", **setting) -> pd.Series:
    """The row of ``summary`` (:func:`repro.experiments.weighting.weighting_summary`) at ``setting``
    (default :data:`PAPER_SETTING`; ``n_components`` 0 for the no-model average)."""
    if not isinstance(summary, pd.DataFrame):
        raise TypeError(f"summary must be a DataFrame, got {type(summary).__name__}")
    want = {**PAPER_SETTING, **setting, "systematic": bool(systematic), "method": method}
    if method == "average":
        want["n_components"] = 0
    sel = np.ones(len(summary), dtype=bool)
    for key, value in want.items():
        if key not in summary.columns:
            raise ValueError(f"summary lacks the column {key!r}")
        sel &= summary[key].to_numpy() == value
    if sel.sum() != 1:
        raise ValueError(f"summary has {int(sel.sum())} rows at {want}, expected 1")
    return summary[sel].iloc[0]


def weighting_claims(summary: pd.DataFrame) -> list[Claim]:
    """Paper 1's weighting claims measured at the paper's setting (K = 16, preset weights,
    severity 1), without and with the systematic error: the median pen-path ratio weighted/equal
    (< 1: weighting helps) and the literal claim (the weighted model is closer to the high-weight
    trials than the equal one: median ratio < 1)."""
    claims = []
    for systematic in (False, True):
        row = setting_row(summary, systematic=systematic)
        where = "with" if systematic else "without"
        claims.append(
            Claim(
                "fatigue_learning",
                "Sec. 5.3",
                f"median pen-path RMSE ratio weighted/equal, K = 16, preset weights, severity 1, {where}"
                f" systematic error ({int(row.seeds)} seeds)",
                "weighting reduces the fatigue effect",
                float(row.median_ratio_pen),
                "< 1",
                "measured",
            )
        )
        claims.append(
            Claim(
                "fatigue_learning",
                "Sec. 5.3",
                f"literal claim: median ratio of the weight-averaged pen distance to the six trials,"
                f" weighted/equal model, K = 16, severity 1, {where} systematic error",
                "trials with larger weights count more",
                float(row.median_ratio_literal),
                "< 1",
                "measured",
            )
        )
    return claims


def weighting_conclusion(summary: pd.DataFrame) -> str:
    """One sentence, from the numbers, on when fatigue weighting helps and when it cannot be seen."""
    parts = []
    for systematic in (False, True):
        p16 = setting_row(summary, systematic=systematic)
        avg = setting_row(summary, systematic=systematic, method="average")
        parts.append(
            f"{'with' if systematic else 'without'} the systematic error, at severity 1 the preset weights"
            f" give a median pen-path ratio of {p16.median_ratio_pen:.2f} at K = 16"
            f" ({p16.share_pen_below_1:.0%} of seeds below 1) and {avg.median_ratio_pen:.2f} for the"
            " no-model average"
        )
    zero = summary[(summary.severity == 0) & (summary.scheme == "paper") & (summary.method == "pipeline")]
    sev0 = f"; at severity 0 the ratio is {zero.median_ratio_pen.median():.2f}" if len(zero) else ""
    return "; ".join(parts) + sev0 + "."
