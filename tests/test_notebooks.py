"""Every notebook: its jupytext pair is in sync, and it executes under papermill in quick mode.

Quick-mode figures go to build/test-figures/ (git-ignored), never to figures/.
"""

from __future__ import annotations

from pathlib import Path

import jupytext
import nbformat
import pandas as pd
import pytest
import run_notebooks

ROOT = Path(__file__).resolve().parents[1]
STEMS = run_notebooks.notebook_stems()
QUICK_FIGURES = ROOT / "build" / "test-figures"
QUICK_BUILD = ROOT / "build" / "test-notebooks"


def test_there_are_notebooks():
    assert STEMS, "notebooks/ holds no paired notebook"


@pytest.mark.parametrize("stem", STEMS)
def test_notebook_name_follows_convention(stem):
    """<paper>_fig<NN>_<topic>, <paper>_app<NN>_<topic> or <paper>_explore_<topic>."""
    import re

    pattern = r"(fatigue_learning|arbitration)_((fig|app)\d\d|explore)_[a-z0-9_]+"
    assert re.fullmatch(pattern, stem), f"{stem}: expected <paper>_fig<NN>_<topic>, _app<NN>_ or _explore_"


@pytest.mark.parametrize("stem", STEMS)
def test_pair_in_sync(stem):
    py = ROOT / "notebooks" / f"{stem}.py"
    ipynb = ROOT / "notebooks" / f"{stem}.ipynb"
    assert ipynb.exists(), f"{ipynb.name} missing: run `make sync`"
    from_py = jupytext.read(py)
    from_ipynb = nbformat.read(ipynb, as_version=4)
    cells_py = [(c.cell_type, c.source.strip(), sorted(c.metadata.get("tags", []))) for c in from_py.cells]
    cells_nb = [(c.cell_type, c.source.strip(), sorted(c.metadata.get("tags", []))) for c in from_ipynb.cells]
    assert cells_py == cells_nb, f"{stem}: .py and .ipynb differ; run `make sync`"
    assert not any(c.get("outputs") for c in from_ipynb.cells if c.cell_type == "code"), (
        f"{stem}.ipynb has outputs committed; clear them (papermill writes executed copies to build/)"
    )


@pytest.mark.parametrize("stem", STEMS)
def test_notebook_has_parameters_cell(stem):
    nb = jupytext.read(ROOT / "notebooks" / f"{stem}.py")
    tagged = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert len(tagged) == 1, f"{stem}: needs exactly one cell tagged 'parameters'"
    # papermill's own reading of the cell: every parameter parsed, typed, and the standard three there.
    import papermill as pm

    params = pm.inspect_notebook(str(ROOT / "notebooks" / f"{stem}.ipynb"))
    lines = [ln for ln in tagged[0].source.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    assert len(params) == len(lines), f"{stem}: papermill parsed {sorted(params)} from {lines}"
    for name, kind in (("seed", "int"), ("quick", "bool"), ("output_dir", "str")):
        assert name in params, f"{stem}: parameters cell lacks {name!r}"
        assert params[name]["inferred_type_name"] == kind, f"{stem}: {name} must be annotated {kind}"
    untyped = [n for n, p in params.items() if p["inferred_type_name"] in ("None", "", None)]
    assert not untyped, f"{stem}: parameters without a type annotation: {untyped}"
    assert nb.metadata.get("kernelspec", {}).get("name") == run_notebooks.kernel_name()


@pytest.mark.notebook
@pytest.mark.parametrize("stem", STEMS)
def test_notebook_executes_quick(stem):
    run_notebooks.execute(stem, QUICK_FIGURES, QUICK_BUILD, quick=True)
    for ext in ("png", "pdf", "csv"):
        path = QUICK_FIGURES / f"{stem}.{ext}"
        assert path.exists() and path.stat().st_size > 0, f"{stem} did not write {path.name}"
    assert len(pd.read_csv(QUICK_FIGURES / f"{stem}.csv")) > 0


def test_figures_index_lists_every_notebook():
    """figures/README.md names each notebook once, as reproduced; no 'reproduced' row lacks one."""
    import re

    rows = [
        line
        for line in (ROOT / "figures" / "README.md").read_text().splitlines()
        if line.startswith("| ") and "`" in line
    ]
    listed = {}
    for line in rows:
        cells = [c.strip() for c in line.strip("|").split("|")]
        stems = re.findall(r"`([a-z0-9_]+)`", cells[1])
        for stem in stems:
            listed[stem] = cells[2]
    for stem in STEMS:
        assert listed.get(stem) == "reproduced", f"{stem} is not listed as reproduced in figures/README.md"
    for stem, status in listed.items():
        if status == "reproduced":
            assert stem in STEMS, f"figures/README.md lists {stem} as reproduced but no notebook makes it"
