"""What paper 1's figure modules share: the claims row builder, the per-band table check, the
MYO session folder and the wording of the weighting claims (Figs. 9, 10)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from repro import paths
from repro._checks import as_float_array


def _session_folder(session_dir) -> Path:
    if session_dir is None or (isinstance(session_dir, str) and not session_dir):
        return paths.MYO_SESSION
    if not isinstance(session_dir, (str, Path)):
        raise TypeError(f"session_dir must be a folder path (str or Path), got {type(session_dir).__name__}")
    return Path(session_dir).expanduser()


_BAND_NAMES = ("< 10 Hz", "10-50 Hz", "> 50 Hz")


def _claim(
    figure: str, claim: str, paper_value: str, ours, tolerance: str, kind: str, because: str, source: str
):
    from repro.experiments.claims import Claim  # noqa: PLC0415 (same layer, imported where used)

    return Claim(
        "fatigue_learning", figure, claim, paper_value, float(ours), tolerance, kind, because, source
    )


def _table_column(table, column: str, name: str) -> np.ndarray:
    if not isinstance(table, pd.DataFrame) or len(table) != len(_BAND_NAMES):
        raise TypeError(f"{name} must be a DataFrame with one row per band ({len(_BAND_NAMES)} rows)")
    if column not in table.columns:
        raise ValueError(f"{name} lacks the column {column!r}")
    values = as_float_array(table[column].to_numpy(), name)
    if not np.all(np.isfinite(values)):
        raise ValueError(f"{name}[{column!r}] must be finite")
    return values


_BUILT_IN = (
    "could fail: the generator makes later trials worse with the same fatigue factor that lowers "
    "their weights (the direction is built in); the learner's own error can hide it"
)
_GOAL_SEED = "goal: weighted / equal below 1"
