"""One schema for every statement we check, for both papers.

Each notebook that checks a claim puts a ``claims`` panel in its figure sidecar, made by
:func:`claims_frame`; ``figures/claims.csv`` is collected from those panels by :func:`collect_claims`
(never typed by hand).  A row's ``kind`` is defined by what can make it fail:

- ``measured``: a statement of the paper against a computation of ours that could contradict it;
  it always has a ``paper_value``, and ``because`` starts ``could fail:`` and says how;
- ``consistency``: holds by construction (of our model, our generator or our code); ``because``
  starts ``holds by:`` and names the piece that makes it hold.  It checks the code, it is never
  evidence that the paper's statement holds;
- ``not comparable``: the paper's statement needs what we cannot have (its recording, its
  subject, a parameter it does not state); ``because`` starts ``needs:`` and says what;
- ``finding``: a result of our own study that the paper does not state (a sweep, a region, a
  model of a ratio); ``because`` starts ``could fail:``.

``tolerance`` is a test on ``ours``, written ``<= x``, ``< x``, ``>= x``, ``> x``, ``== x`` or
``in [a, b]``; ``status`` is ``holds`` or ``fails`` from that test.  ``tolerance_from`` says where
the tolerance comes from, written before the number was seen: ``paper: <its words>`` (the
statement read as a bound), ``goal: <the notebook's stated goal>`` (the notebook's text holds the
same words, tested) or ``model: <the property>`` (consistency rows: what our model guarantees).
A row that supports several figures appears once and lists them in ``figure``
(``"Fig. 1, Fig. 10"``): :func:`collect_claims` refuses the same claim from two notebooks.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import asdict, dataclass
from pathlib import Path

import pandas as pd

from repro._constraints import (
    PATH,
    Collection,
    Instance,
    Interval,
    Options,
    validate_params,
    validated_fields,
)

__all__ = [
    "KINDS",
    "BECAUSE",
    "SOURCES",
    "PAPERS",
    "COLUMNS",
    "Claim",
    "satisfies",
    "claims_frame",
    "collect_claims",
    "panels_with_claims",
]

KINDS = ("measured", "consistency", "not comparable", "finding")
#: The start of ``because`` for each kind.
BECAUSE = {
    "measured": "could fail:",
    "consistency": "holds by:",
    "not comparable": "needs:",
    "finding": "could fail:",
}
#: The starts of ``tolerance_from``.
SOURCES = ("paper:", "goal:", "model:")
PAPERS = ("fatigue_learning", "arbitration")
COLUMNS = [
    "paper",
    "figure",
    "claim",
    "paper_value",
    "ours",
    "tolerance",
    "kind",
    "status",
    "because",
    "tolerance_from",
]

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_BOUND = re.compile(rf"^\s*(<=|<|>=|>|==)\s*({_NUMBER})\s*$")
_RANGE = re.compile(rf"^\s*in\s*\[\s*({_NUMBER})\s*,\s*({_NUMBER})\s*\]\s*$")


_TEXT = Instance(str)


@validate_params({"value": Interval(float), "tolerance": _TEXT})
def satisfies(value: float, tolerance: str) -> bool:
    """True when ``value`` meets ``tolerance`` (``"<= 5"``, ``"in [0.4, 0.6]"``, ...).

    Raises ``ValueError`` for a tolerance that is not one of the forms above, and for a value that
    is not a finite number (a claim with no number cannot hold).

    Parameters
    ----------
    value : float
        The number to test (finite).
    tolerance : str
        ``"<= x"``, ``"< x"``, ``">= x"``, ``"> x"``, ``"== x"`` or ``"in [a, b]"``.

    Returns
    -------
    bool
        Whether the claim holds.

    Examples
    --------
    >>> from repro.experiments.claims import satisfies
    >>> satisfies(0.93, "in [0.9, 1]"), satisfies(12.0, "<= 10"), satisfies(5, "== 5")
    (True, False, True)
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


@validated_fields(
    {
        "paper": Options(PAPERS),
        "figure": _TEXT,
        "claim": _TEXT,
        "paper_value": _TEXT,
        "ours": Interval(float),
        "tolerance": _TEXT,
        "kind": Options(KINDS),
        "because": _TEXT,
        "tolerance_from": _TEXT,
    }
)
@dataclass(frozen=True)
class Claim:
    """One statement (of a paper, or of our own study) and our number for it.

    Parameters
    ----------
    paper : str
        ``"fatigue_learning"`` (paper 1) or ``"arbitration"`` (paper 2).
    figure : str
        Where the paper makes it, e.g. ``"Fig. 10"`` or ``"Sec. 5.3"``; several, comma-separated,
        when the row supports several figures.
    claim : str
        The statement, with the unit of ``ours``.
    paper_value : str
        The paper's number or wording (``""`` only for ``finding`` rows).
    ours : float
        Our value (finite).
    tolerance : str
        The test on ``ours`` (see :func:`satisfies`).
    kind : str
        One of :data:`KINDS`.
    because : str
        Why the row can fail or why it holds, starting as :data:`BECAUSE` says for ``kind``.
    tolerance_from : str
        Where ``tolerance`` comes from, starting with one of :data:`SOURCES`.

    Examples
    --------
    >>> c = Claim("arbitration", "Fig. 3", "arbitration levels", "0.1, 0.3, 0.5, 0.6, 0.9", 5.0, "== 5",
    ...           "consistency", "holds by: the FSM's table of levels", "model: Fig. 3's states")
    >>> c.status
    'holds'
    """

    paper: str
    figure: str
    claim: str
    paper_value: str
    ours: float
    tolerance: str
    kind: str
    because: str
    tolerance_from: str

    def __post_init__(self):
        if self.paper not in PAPERS:
            raise ValueError(f"paper must be one of {PAPERS}, got {self.paper!r}")
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {self.kind!r}")
        for name in ("figure", "claim", "because", "tolerance_from"):
            if not isinstance(getattr(self, name), str) or not getattr(self, name).strip():
                raise ValueError(f"{name} must be a non-empty string")
        if not isinstance(self.paper_value, str):
            raise TypeError(f"paper_value must be text, got {type(self.paper_value).__name__}")
        if self.kind != "finding" and not self.paper_value.strip():
            raise ValueError(
                f"paper_value must state the paper's words for a {self.kind!r} row ({self.claim!r})"
            )
        start = BECAUSE[self.kind]
        if not self.because.startswith(start + " ") or len(self.because) <= len(start) + 1:
            raise ValueError(f"because of a {self.kind!r} row must start {start!r}, got {self.because!r}")
        if not self.tolerance_from.startswith(SOURCES):
            raise ValueError(f"tolerance_from must start with one of {SOURCES}, got {self.tolerance_from!r}")
        if self.kind == "consistency" and self.tolerance_from.startswith("goal:"):
            raise ValueError("a consistency row's tolerance comes from the model or the paper, not a goal")
        satisfies(self.ours, self.tolerance)  # validates both

    @property
    def status(self) -> str:
        """``holds`` or ``fails``: whether ``ours`` meets ``tolerance``."""
        return "holds" if satisfies(self.ours, self.tolerance) else "fails"


@validate_params({"claims": Collection()})
def claims_frame(claims: Iterable[Claim]) -> pd.DataFrame:
    """The claims as a DataFrame with :data:`COLUMNS` (the ``claims`` panel of a sidecar).

    Parameters
    ----------
    claims : iterable of Claim
        At least one.

    Returns
    -------
    DataFrame

    Examples
    --------
    >>> from repro.experiments.claims import Claim, claims_frame
    >>> rows = [
    ...     Claim("arbitration", "Fig. 3", "FSM levels", "5 levels", 5.0, "== 5", "consistency",
    ...           "holds by: the FSM's table", "model: Fig. 3"),
    ...     Claim("arbitration", "Fig. 6", "rise time, s", "5 s", 5.4, "<= 5.2", "measured",
    ...           "could fail: the sigmoid is slower", "paper: Sec. II-A"),
    ... ]
    >>> print(claims_frame(rows)[["figure", "ours", "tolerance", "status"]].to_string(index=False))
    figure  ours tolerance status
    Fig. 3   5.0      == 5  holds
    Fig. 6   5.4    <= 5.2  fails
    """
    rows = []
    for claim in claims:
        if not isinstance(claim, Claim):
            raise TypeError(f"claims must hold Claim objects, got {type(claim).__name__}")
        rows.append({**asdict(claim), "status": claim.status})
    if not rows:
        raise ValueError("claims is empty")
    return pd.DataFrame(rows, columns=COLUMNS)


@validate_params({"sidecar_dir": PATH})
def collect_claims(sidecar_dir) -> pd.DataFrame:
    """All ``claims`` panels of the sidecars ``<sidecar_dir>/*.csv``, with a leading ``stem`` column.

    Each row is re-checked: its ``status`` must equal what its ``tolerance`` gives for ``ours``.

    Parameters
    ----------
    sidecar_dir : str or Path
        The folder of the figures' sidecars (e.g. ``figures/``).

    Returns
    -------
    DataFrame
        ``stem`` then :data:`COLUMNS`; sidecars without a ``claims`` panel are left out.

    Examples
    --------
    A sidecar written as a notebook writes it (its plotted numbers and its ``claims`` panel):

    >>> import tempfile
    >>> from pathlib import Path
    >>> import pandas as pd
    >>> from repro.experiments.claims import Claim, claims_frame, collect_claims
    >>> from repro.plotting.core import sidecar_frame
    >>> claim = Claim("arbitration", "Fig. 3", "FSM levels", "5 levels", 5.0, "== 5", "consistency",
    ...               "holds by: the FSM's table", "model: Fig. 3")
    >>> panels = {"levels": pd.DataFrame({"level": [0.1, 0.3]}), "claims": claims_frame([claim])}
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     sidecar_frame(panels).to_csv(Path(folder) / "arbitration_fig03_fsm.csv", index=False)
    ...     table = collect_claims(folder)
    >>> table[["stem", "claim", "status"]].to_dict("records")
    [{'stem': 'arbitration_fig03_fsm', 'claim': 'FSM levels', 'status': 'holds'}]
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
            Claim(
                row.paper,
                row.figure,
                row.claim,
                str(row.paper_value),
                row.ours,
                row.tolerance,
                row.kind,
                row.because,
                row.tolerance_from,
            )
            if row.status != ("holds" if satisfies(row.ours, row.tolerance) else "fails"):
                raise ValueError(f"{path.name}: status of claim {row.claim!r} disagrees with its tolerance")
        frames.append(frame.assign(stem=path.stem)[["stem", *COLUMNS]])
    if not frames:
        return pd.DataFrame(columns=["stem", *COLUMNS])
    table = pd.concat(frames, ignore_index=True)
    twice = table[table.duplicated(["paper", "claim"], keep=False)]
    if len(twice):
        first = twice.iloc[0]
        stems = sorted(set(twice[twice.claim == first.claim].stem))
        raise ValueError(
            f"claim {first.claim!r} comes from {stems}: a row appears once and lists its figures"
        )
    return table


def _example_claims() -> pd.DataFrame:
    return claims_frame(
        [
            Claim(
                "fatigue_learning",
                "Fig. 1",
                "an example",
                "1",
                1.0,
                "== 1",
                "consistency",
                "holds by: x",
                "model: x",
            )
        ]
    )


@validate_params(
    {
        "data": Instance(pd.DataFrame, example=lambda: pd.DataFrame({"panel": ["a", "b"], "x": [1.0, 2.0]})),
        "claims": Instance(pd.DataFrame, example=_example_claims),
    }
)
def panels_with_claims(data: pd.DataFrame, claims: pd.DataFrame) -> dict:
    """A figure's sidecar rows as a mapping panel -> DataFrame with ``claims`` added: a frame that
    already has a ``panel`` column is split by it (its columns and their order kept).

    Examples
    --------
    >>> import pandas as pd
    >>> from repro.experiments.claims import panels_with_claims
    >>> data = pd.DataFrame({"panel": ["a", "a", "b"], "t_s": [0.0, 1.0, 0.0]})
    >>> claims = pd.DataFrame({"claim": ["x"]})
    >>> {name: len(frame) for name, frame in panels_with_claims(data, claims).items()}
    {'a': 2, 'b': 1, 'claims': 1}
    >>> list(panels_with_claims(data.drop(columns="panel"), claims))
    ['figure', 'claims']
    """
    if not isinstance(data, pd.DataFrame) or not isinstance(claims, pd.DataFrame):
        raise TypeError("data and claims must be DataFrames")
    if "panel" not in data.columns:
        return {"figure": data, "claims": claims}
    groups = data.groupby("panel", sort=False)
    return {**{str(k): g.drop(columns="panel").reset_index(drop=True) for k, g in groups}, "claims": claims}
