"""What paper 1's figure modules share: the claims row builder, the per-band table check, the
MYO session folder, the wording of the weighting claims (Figs. 9, 10), the joint index (Figs. 8-9)
and the segment window of the example signals (Figs. 1-2)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from repro import limits, paths
from repro._checks import as_float_array, as_positive_float
from repro._constraints import Collection, Interval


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


def _joint_index(learning, joint: str) -> int:
    names = learning.demonstrations.paper_joint_names
    if joint not in names:
        raise ValueError(f"joint must be one of {list(names)}, got {joint!r}")
    return names.index(joint)


def _segment_cut(n: int, fs: float, start_s, segment_s) -> slice:
    start_s = as_positive_float(start_s, "start_s", allow_zero=True)
    segment_s = as_positive_float(segment_s, "segment_s")
    if (start_s + segment_s) * fs > n + 0.5:
        raise ValueError(
            f"the segment {start_s:g}..{start_s + segment_s:g} s lies outside the signal ({n / fs:.3g} s)"
        )
    i0, length = int(round(start_s * fs)), int(round(segment_s * fs))
    if length < 5:
        raise ValueError(f"segment_s={segment_s:g} s is only {length} samples at fs={fs:g} Hz; need >= 5")
    if i0 + length > n:
        raise ValueError(
            f"the segment {start_s:g}..{start_s + segment_s:g} s lies outside the signal ({n / fs:.3g} s)"
        )
    return slice(i0, i0 + length)


_START_S = Interval(float, 0.0, limits.MAX_DURATION_S)


_SIGNALS = Collection()
