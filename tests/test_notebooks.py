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
    # papermill's own reading of the cell: every parameter parsed, typed, and the standard two there
    # (and ``seed`` typed wherever a notebook draws random numbers; a deterministic one declares none).
    import papermill as pm

    params = pm.inspect_notebook(str(ROOT / "notebooks" / f"{stem}.ipynb"))
    lines = [ln for ln in tagged[0].source.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    assert len(params) == len(lines), f"{stem}: papermill parsed {sorted(params)} from {lines}"
    for name, kind in (("seed", "int"), ("quick", "bool"), ("output_dir", "str")):
        assert name in params or name == "seed", f"{stem}: parameters cell lacks {name!r}"
        assert name not in params or params[name]["inferred_type_name"] == kind, (
            f"{stem}: {name} must be {kind}"
        )
    untyped = [n for n, p in params.items() if p["inferred_type_name"] in ("None", "", None)]
    assert not untyped, f"{stem}: parameters without a type annotation: {untyped}"
    assert nb.metadata.get("kernelspec", {}).get("name") == run_notebooks.kernel_name()


# The numbers each sidecar must carry: columns that must be present and hold finite values (a
# long-format sidecar leaves a column empty in the other panels' rows, so: no inf, at least one
# finite value).  A key matches a column of that name or with a unit suffix (`t` matches `t_s`).
_CLOSED_LOOP = ("t", "a", "m", "f", "desired_force", "robot_force", "measured_force", "ours")
_EMG_LOOP = (*_CLOSED_LOOP, "emg", "activation", "fatigue")
# one metric is not measured in the single-metric experiments (its column is all NaN)
_NO_F = tuple(k for k in _CLOSED_LOOP if k != "f")
_NO_M = tuple(k for k in _EMG_LOOP if k != "m")
KEY_COLUMNS = {
    "arbitration_app01_manipulability_long": _NO_F,
    "arbitration_app02_fatigue_long": _NO_M,
    "arbitration_app03_high_manipulability_long": _EMG_LOOP,
    "arbitration_app04_mvc_calibration": ("t", "emg", "envelope", "peak", "mvc_estimate", "mvc_true"),
    "arbitration_app05_endurance_calibration": ("t", "activation", "hold_estimate", "hold_true"),
    "arbitration_app06_fatigue_feedback": ("recovery_rate", "t", "activation", "fatigue"),
    "arbitration_app07_force_feedback": (
        "t",
        "desired_force",
        "measured_force",
        "human_force",
        "robot_force",
        "a",
    ),
    "arbitration_fig01_task": ("t", "desired_force", "robot_force", "measured_force", "a"),
    "arbitration_fig03_fsm": ("level",),
    "arbitration_fig04_transformations": ("q1", "sqrt_sigma", "m_raw", "m_norm"),
    "arbitration_fig05_skeleton": ("t", "x", "y", "z"),
    "arbitration_fig06_pre_experiment": ("t", "m", "f", "a"),
    "arbitration_fig08_manipulability_experiment": _NO_F,
    "arbitration_fig09_fatigue_experiment": _NO_M,
    "arbitration_fig10_multi_metric_experiment": _EMG_LOOP,
    "arbitration_fig11_high_manipulability": _EMG_LOOP,
    "fatigue_learning_app01_demonstrations": ("fatigue", "S0", "W3", "tip_x", "tip_y", "tip_z"),
    "fatigue_learning_fig01_subbands": ("t", "x", "envelope", "aie"),
    "fatigue_learning_fig02_instantaneous_frequency": ("t", "f_desa1", "f_hilbert", "aif"),
    "fatigue_learning_fig03_baxter": ("value",),
    "fatigue_learning_fig05_scene": ("value",),
    "fatigue_learning_app03_onset_limits": (
        "true_onset",
        "width",
        "noise",
        "median_abs_error",
        "share_trusted",
    ),
    "fatigue_learning_app04_real_recordings": ("t_mid", "aif", "aie", "mdf", "slope_hz_per_s", "ours"),
    "fatigue_learning_explore_onset_and_weights": ("trial", "aie", "fitted", "onset", "true_onset", "weight"),
    "fatigue_learning_fig06_onset": ("trial", "aie", "fitted", "onset", "true_onset", "weight"),
    "fatigue_learning_fig07_dtw": ("t", "S0"),
    "fatigue_learning_fig08_wgmm": ("x", "y"),
    "fatigue_learning_fig09_joints": ("t", "weighted", "equal", "clean_reference"),
    "fatigue_learning_fig10_pen_path": ("x", "y", "z"),
}


def sidecar_problems(frame: pd.DataFrame, keys) -> list[str]:
    """What is wrong with a sidecar against its key columns (empty list: nothing).

    Every sidecar, listed in KEY_COLUMNS or not: rows, no inf in any column, some finite number.
    """
    import numpy as np

    problems = [] if len(frame) else ["no rows"]
    numbers = frame.select_dtypes("number").to_numpy(float)
    if np.isinf(numbers).any():
        problems.append("a numeric column holds inf")
    if len(frame) and not np.isfinite(numbers).any():
        problems.append("no finite number at all")
    for key in keys:
        matches = [c for c in frame.columns if c == key or c.startswith(f"{key}_")]
        if not matches:
            problems.append(f"no column {key!r} (nor {key}_<unit>)")
            continue
        values = pd.to_numeric(frame[matches[0]], errors="coerce").to_numpy(float)
        if np.isinf(values).any():
            problems.append(f"{matches[0]!r} holds inf")
        if not np.isfinite(values).any():
            problems.append(f"{matches[0]!r} has no finite value")
    return problems


def test_sidecar_keys_name_existing_notebooks():
    """No stale entry; a notebook without one (a new one, until it is added) gets the generic check."""
    assert not set(KEY_COLUMNS) - set(STEMS), (
        f"KEY_COLUMNS names no notebook: {set(KEY_COLUMNS) - set(STEMS)}"
    )


def test_sidecar_check_catches_bad_numbers():
    good = pd.DataFrame({"t_s": [0.0, 0.1], "a": [0.1, float("nan")]})
    assert sidecar_problems(good, ("t", "a")) == []
    assert sidecar_problems(good, ("force",)) == ["no column 'force' (nor force_<unit>)"]
    bad = pd.DataFrame({"t": [0.0, float("inf")], "a": [float("nan")] * 2})
    assert sidecar_problems(bad, ("t", "a")) == [
        "a numeric column holds inf",
        "'t' holds inf",
        "'a' has no finite value",
    ]
    assert sidecar_problems(pd.DataFrame({"a": [float("nan")]}), ()) == ["no finite number at all"]
    assert sidecar_problems(bad.iloc[:0], ()) == ["no rows"]


#: Notebooks executed at once: each kernel runs its quick grid in one process (REPRO_JOBS=1),
#: so two kernels keep this machine's two cores busy while one starts or draws.
QUICK_WORKERS = 2


@pytest.fixture(scope="module")
def quick_runs(request):
    """Execute the selected notebooks in quick mode, two at a time; stem -> error text or None.

    papermill is thread-safe when no ``cwd`` is given (nteract/papermill#578, #473): each thread
    runs its notebook in a kernel of its own.
    """
    import os
    from concurrent.futures import ThreadPoolExecutor

    selected = [
        item.callspec.params["stem"]
        for item in request.session.items
        if getattr(item, "originalname", "") == "test_notebook_executes_quick"
    ]

    def run(stem):
        try:
            run_notebooks.execute(stem, QUICK_FIGURES, QUICK_BUILD, quick=True)
        except Exception as exc:  # reported by the stem's own test
            return f"{type(exc).__name__}: {exc}"
        return None

    before = os.environ.get("REPRO_JOBS")
    os.environ["REPRO_JOBS"] = before or "1"  # set once here, not by each thread
    try:
        with ThreadPoolExecutor(QUICK_WORKERS) as pool:
            return dict(zip(selected, pool.map(run, selected)))
    finally:
        if before is None:
            del os.environ["REPRO_JOBS"]


@pytest.mark.notebook
@pytest.mark.parametrize("stem", STEMS)
def test_notebook_executes_quick(stem, quick_runs):
    assert quick_runs[stem] is None, f"{stem} failed in quick mode:\n{quick_runs[stem]}"
    for ext in ("png", "pdf", "csv"):
        path = QUICK_FIGURES / f"{stem}.{ext}"
        assert path.exists() and path.stat().st_size > 0, f"{stem} did not write {path.name}"
    frame = pd.read_csv(QUICK_FIGURES / f"{stem}.csv", low_memory=False)
    problems = sidecar_problems(frame, KEY_COLUMNS.get(stem, ()))
    assert not problems, f"{stem}.csv: {problems}"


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
