"""The README's "What the reproduction finds", written from the data.

:func:`findings_markdown` builds the section from the claims table (``figures/claims.csv``, made by
``make figures``) and the stored grids of ``data/sweeps/`` (``make sweeps``): every number in it is
read from them, so a sentence cannot say what the data contradict.  ``tools/collect_claims.py``
writes it into the README between the ``findings`` markers, and a test checks that the README
holds exactly what this function writes from the committed table and grids.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from repro import paths
from repro._constraints import PATH, Instance, validate_params
from repro.experiments.fatigue_loops import load_loops, loop_regions, loop_sentences, rest_summary
from repro.experiments.weighting_report import stored_grid, weighting_facts, weighting_sentences

__all__ = [
    "START",
    "END",
    "claim_value",
    "kind_counts",
    "findings_markdown",
    "replace_section",
    "write_findings",
]

START, END = "<!-- findings:start -->", "<!-- findings:end -->"


def _example_table() -> pd.DataFrame:
    """The committed claims table (for the parameter test)."""
    return pd.read_csv(paths.FIGURES / "claims.csv", keep_default_na=False)


_TABLE = Instance(pd.DataFrame, example=_example_table)
_TEXT = Instance(str)


@validate_params({"table": _TABLE, "stem": _TEXT, "start": _TEXT})
def claim_value(table: pd.DataFrame, stem: str, start: str) -> pd.Series:
    """The one row of the claims ``table`` from notebook ``stem`` whose claim starts with ``start``.

    Parameters
    ----------
    table : DataFrame
        The claims table (:func:`repro.experiments.claims.collect_claims`).
    stem : str
        The notebook's stem.
    start : str
        The start of the claim's text; exactly one row may match.

    Returns
    -------
    Series

    Examples
    --------
    >>> import pandas as pd
    >>> table = pd.DataFrame({"stem": ["arbitration_fig03_fsm", "arbitration_fig06_pre_experiment"],
    ...                       "claim": ["FSM levels", "rise time, s"], "ours": [5.0, 5.4],
    ...                       "kind": ["consistency", "measured"], "status": ["holds", "fails"]})
    >>> from repro.experiments.findings import claim_value
    >>> row = claim_value(table, "arbitration_fig06_pre_experiment", "rise time")
    >>> float(row.ours), row.status
    (5.4, 'fails')
    """
    if not isinstance(table, pd.DataFrame) or not {"stem", "claim"} <= set(table.columns):
        raise ValueError("table must be the claims table (collect_claims)")
    sel = table[(table.stem == stem) & table.claim.str.startswith(start)]
    if len(sel) != 1:
        raise ValueError(f"claims table has {len(sel)} rows of {stem} starting {start!r}, expected 1")
    return sel.iloc[0]


@validate_params({"table": _TABLE})
def kind_counts(table: pd.DataFrame) -> str:
    """ "measured 12 (4 hold, 8 fail); ..." for every kind of the table.

    Examples
    --------
    >>> import pandas as pd
    >>> from repro.experiments.findings import kind_counts
    >>> table = pd.DataFrame({"kind": ["measured", "measured", "finding"], "status": ["holds", "fails", "holds"]})
    >>> kind_counts(table)
    'measured 2 (1 hold, 1 fail); finding 1 (1 hold, 0 fail)'
    """
    parts = []
    for kind, g in table.groupby("kind", sort=False):
        holds = int((g.status == "holds").sum())
        parts.append(f"{kind} {len(g)} ({holds} hold, {len(g) - holds} fail)")
    return "; ".join(parts)


def _onset(table: pd.DataFrame) -> str:
    lo = claim_value(table, "fatigue_learning_app03_onset_limits", "lowest reliable true onset")
    hi = claim_value(table, "fatigue_learning_app03_onset_limits", "highest reliable true onset")
    weights = claim_value(table, "fatigue_learning_fig06_onset", "largest |our fatigue factor")
    dtw = claim_value(table, "fatigue_learning_fig07_dtw", "worst timing error after DTW / on the raw")
    return (
        f"- **Paper 1, onset of fatigue** (App. Fig. 3): the cubic's inflection finds the onset reliably"
        f" only for true onsets from {float(lo.ours):.2f} to {float(hi.ours):.2f} of the session (median"
        f" error <= 1.5 trials and >= 90 % trusted); the generator draws them from 0.40 to 0.65, so its"
        f" upper end is {'inside' if hi.status == 'holds' else 'outside'} the reliable range.  Our fatigue"
        f" factors of the six selected trials differ from the paper's 0.9 ... 0.2 by up to"
        f" {float(weights.ours):.2f}; DTW leaves at most {float(dtw.ours):.0%} of the raw-clock timing"
        " error against the generator's true warp (Fig. 7)."
    )


def _arbitration(table: pd.DataFrame, loops: list[str]) -> list[str]:
    eq = claim_value(table, "arbitration_fig03_fsm", "share of a 0.1 -> 0.9 step covered")
    return [
        f"- **Paper 2, Eq. (1)-(2)** read literally never leave a_0: a 0.1 -> 0.9 step covers {float(eq.ours):.1e}"
        " of the way in the 5 s the paper states (Fig. 3's row), so the FSM uses a 5 s ramp through the"
        " paper's sigmoid (Fig. 6).",
        *[f"- **Paper 2, Figs. 10-11** (App. Fig. 8): {s}" for s in loops],
    ]


@validate_params(
    {"table": _TABLE, "weighting": [Instance(tuple, list), None], "loops": [Instance(dict), None]}
)
def findings_markdown(table: pd.DataFrame, weighting=None, loops=None) -> str:
    """The section's markdown from the claims ``table`` and the stored grids.

    Parameters
    ----------
    table : pandas.DataFrame
        The claims table (``figures/claims.csv``).
    weighting : tuple, optional
        (rows, floor) of the weighting grid; default the stored one.
    loops : dict, optional
        The loop grids of :func:`repro.experiments.fatigue_loops.load_loops`; default the stored ones.

    Returns
    -------
    str

    Examples
    --------
    From the committed claims table and the stored grids:

    >>> import pandas as pd
    >>> from repro import paths
    >>> from repro.experiments.findings import findings_markdown
    >>> table = pd.read_csv(paths.FIGURES / "claims.csv", keep_default_na=False)
    >>> text = findings_markdown(table)
    >>> text.startswith("Every number below is read from `figures/claims.csv`")
    True
    >>> f"The claims table holds {len(table)} rows" in text, "**Paper 2, Eq. (1)-(2)**" in text
    (True, True)
    """
    if weighting is None:
        rows, floor, _, _ = stored_grid()
    elif len(weighting) == 2:
        rows, floor = weighting
    else:
        raise ValueError(
            f"findings_markdown: weighting of {len(weighting)} items is not allowed; it must be (rows, floor)"
        )
    grids = load_loops()[0] if loops is None else loops
    facts = weighting_facts(rows, floor)
    loop_text = loop_sentences(loop_regions(grids["loops"]), grids["noise_free"], rest_summary(grids["rest"]))
    lines = [
        "Every number below is read from `figures/claims.csv` (rebuilt by `make figures`, checked in CI"
        " against a rebuild from scratch) and the stored grids of `data/sweeps/` (`make sweeps`) by"
        " `repro.experiments.findings.findings_markdown`; a test checks this section against them.",
        "",
        *[f"- **Paper 1, fatigue weighting** (App. Fig. 2): {s}" for s in weighting_sentences(facts)],
        _onset(table),
        *_arbitration(table, loop_text),
        "",
        f"The claims table holds {len(table)} rows: {kind_counts(table)}.  *measured* rows test a statement"
        " of a paper against a computation that could contradict it; *consistency* rows hold by"
        " construction of our model or code; *not comparable* rows need what we cannot have;"
        " *finding* rows are results of our own studies.",
    ]
    return "\n".join(lines)


@validate_params({"readme": [PATH, None], "table": [Instance(pd.DataFrame), None]})
def write_findings(readme: Path | None = None, table: pd.DataFrame | None = None) -> bool:
    r"""Replace the README's text between :data:`START` and :data:`END` with :func:`findings_markdown`
    of ``table`` (default ``figures/claims.csv``); False when the README has no markers.

    Parameters
    ----------
    readme : Path, optional
        The file to update (default the repository's README.md).
    table : DataFrame, optional
        The claims table (default ``figures/claims.csv``).

    Returns
    -------
    bool

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from repro.experiments.findings import END, START, write_findings
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     readme = Path(folder) / "README.md"
    ...     _ = readme.write_text(f"# Title\n{START}\n(previous findings)\n{END}\n")
    ...     text = readme.read_text() if write_findings(readme) else ""
    >>> "(previous findings)" in text, text.startswith(f"# Title\n{START}\nEvery number below")
    (False, True)
    """
    readme = paths.ROOT / "README.md" if readme is None else Path(readme)
    if table is None:
        table = pd.read_csv(paths.FIGURES / "claims.csv", keep_default_na=False)
    return replace_section(readme, START, END, findings_markdown(table))


@validate_params({"path": PATH, "start": _TEXT, "end": _TEXT, "body": _TEXT})
def replace_section(path: Path, start: str, end: str, body: str) -> bool:
    r"""Replace the text of ``path`` between the markers ``start`` and ``end`` with ``body``; False
    (nothing written) when the file lacks a marker.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from repro.experiments.findings import replace_section
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = Path(folder) / "notes.md"
    ...     _ = path.write_text("intro\n<!-- a -->\nold\n<!-- b -->\nend\n")
    ...     print(replace_section(path, "<!-- a -->", "<!-- b -->", "new"), replace_section(path, "[", "]", "x"))
    ...     print(path.read_text())
    True False
    intro
    <!-- a -->
    new
    <!-- b -->
    end
    <BLANKLINE>
    """
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    if start not in text or end not in text:
        return False
    head, rest = text.split(start, 1)
    _, tail = rest.split(end, 1)
    path.write_text(f"{head}{start}\n{body}\n{end}{tail}", encoding="utf-8")
    return True
