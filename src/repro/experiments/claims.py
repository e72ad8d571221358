"""One schema for every quantitative statement we check, for both papers.

Each notebook that checks a claim puts a ``claims`` panel in its figure sidecar, made by
:func:`claims_frame`; ``figures/claims.csv`` is collected from those panels by :func:`collect_claims`
(never typed by hand).  A claim's ``kind`` says what its outcome means:

- ``measured``: could have failed; our model does not decide the answer;
- ``consistency``: holds by construction of our own model (a check of the code, not evidence that
  the paper's claim holds);
- ``not comparable``: the paper's setting is not public, so its number cannot be compared;
- ``finding``: a result of our own study that the paper does not state (its status says what the
  data show, not whether the paper holds).

``tolerance`` is a test on ``ours``, written ``<= x``, ``< x``, ``>= x``, ``> x``, ``== x`` or
``in [a, b]``; ``status`` is ``holds`` or ``fails`` from that test (``not comparable`` rows too are
tested, their status says whether our number meets the stated bound).
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import asdict, dataclass
from pathlib import Path

import pandas as pd

__all__ = ["KINDS", "PAPERS", "COLUMNS", "Claim", "satisfies", "claims_frame", "collect_claims"]

KINDS = ("measured", "consistency", "not comparable", "finding")
PAPERS = ("fatigue_learning", "arbitration")
COLUMNS = ["paper", "figure", "claim", "paper_value", "ours", "tolerance", "kind", "status"]

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_BOUND = re.compile(rf"^\s*(<=|<|>=|>|==)\s*({_NUMBER})\s*$")
_RANGE = re.compile(rf"^\s*in\s*\[\s*({_NUMBER})\s*,\s*({_NUMBER})\s*\]\s*$")


def satisfies(value: float, tolerance: str) -> bool:
    """True when ``value`` meets ``tolerance`` (``"<= 5"``, ``"in [0.4, 0.6]"``, ...).

    Raises ``ValueError`` for a tolerance that is not one of the forms above, and for a value that
    is not a finite number (a claim with no number cannot hold).
    """
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"ours must be a finite number, got {value!r}")
    if not isinstance(tolerance, str):
        raise TypeError(f"tolerance must be a string such as '<= 5', got {type(tolerance).__name__}")
    bound = _BOUND.match(tolerance)
    if bound:
        op, x = bound.group(1), float(bound.group(2))
        return {"<=": value <= x, "<": value < x, ">=": value >= x, ">": value > x, "==": value == x}[op]
    rng = _RANGE.match(tolerance)
    if rng:
        lo, hi = float(rng.group(1)), float(rng.group(2))
        if lo > hi:
            raise ValueError(f"tolerance {tolerance!r}: empty range")
        return lo <= value <= hi
    raise ValueError(
        f"tolerance must read '<= x', '< x', '>= x', '> x', '== x' or 'in [a, b]', got {tolerance!r}"
    )


@dataclass(frozen=True)
class Claim:
    """One quantitative statement and our number for it.

    Parameters
    ----------
    paper : ``"fatigue_learning"`` (paper 1) or ``"arbitration"`` (paper 2).
    figure : where the paper makes it, e.g. ``"Fig. 10"`` or ``"Sec. 5.3"``.
    claim : the statement, with the unit of ``ours``.
    paper_value : the paper's number or wording (text; ``""`` when the paper states none).
    ours : our measured value (finite).
    tolerance : the test on ``ours`` (see :func:`satisfies`).
    kind : one of :data:`KINDS`.
    """

    paper: str
    figure: str
    claim: str
    paper_value: str
    ours: float
    tolerance: str
    kind: str

    def __post_init__(self):
        if self.paper not in PAPERS:
            raise ValueError(f"paper must be one of {PAPERS}, got {self.paper!r}")
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {self.kind!r}")
        for name in ("figure", "claim"):
            if not isinstance(getattr(self, name), str) or not getattr(self, name).strip():
                raise ValueError(f"{name} must be a non-empty string")
        if not isinstance(self.paper_value, str):
            raise TypeError(f"paper_value must be text, got {type(self.paper_value).__name__}")
        satisfies(self.ours, self.tolerance)  # validates both

    @property
    def status(self) -> str:
        """``holds`` or ``fails``: whether ``ours`` meets ``tolerance``."""
        return "holds" if satisfies(self.ours, self.tolerance) else "fails"


def claims_frame(claims: Iterable[Claim]) -> pd.DataFrame:
    """The claims as a DataFrame with :data:`COLUMNS` (the ``claims`` panel of a sidecar)."""
    rows = []
    for claim in claims:
        if not isinstance(claim, Claim):
            raise TypeError(f"claims must hold Claim objects, got {type(claim).__name__}")
        rows.append({**asdict(claim), "status": claim.status})
    if not rows:
        raise ValueError("claims is empty")
    return pd.DataFrame(rows, columns=COLUMNS)


def collect_claims(sidecar_dir) -> pd.DataFrame:
    """All ``claims`` panels of the sidecars ``<sidecar_dir>/*.csv``, with a leading ``stem`` column.

    Each row is re-checked: its ``status`` must equal what its ``tolerance`` gives for ``ours``.
    """
    folder = Path(sidecar_dir)
    if not folder.is_dir():
        raise ValueError(f"sidecar_dir {folder} is not a folder")
    frames = []
    for path in sorted(folder.glob("*.csv")):
        if path.name == "claims.csv":
            continue
        head = pd.read_csv(path, nrows=0)
        if "panel" not in head.columns or not set(COLUMNS) <= set(head.columns):
            continue
        frame = pd.read_csv(path, keep_default_na=False, low_memory=False)
        frame = frame[frame["panel"] == "claims"][COLUMNS].copy()
        frame["ours"] = frame["ours"].astype(float)
        for row in frame.itertuples():
            Claim(row.paper, row.figure, row.claim, str(row.paper_value), row.ours, row.tolerance, row.kind)
            if row.status != ("holds" if satisfies(row.ours, row.tolerance) else "fails"):
                raise ValueError(f"{path.name}: status of claim {row.claim!r} disagrees with its tolerance")
        frames.append(frame.assign(stem=path.stem)[["stem", *COLUMNS]])
    if not frames:
        return pd.DataFrame(columns=["stem", *COLUMNS])
    return pd.concat(frames, ignore_index=True)
