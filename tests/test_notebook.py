"""Notebooks anywhere: papermill from another working directory, no --cwd; parameters checked by name."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from repro import paths
from repro.notebook import check_parameters

ROOT = Path(__file__).resolve().parents[1]


def test_defaults_resolve_from_the_package():
    p = check_parameters(seed=0, quick=True, output_dir="", session_dir="")
    assert p.output_dir == paths.BUILD_FIGURES and p.output_dir.is_absolute()
    assert p.session_dir == paths.MYO_SESSION and (p.session_dir / "0.txt").is_file()
    assert check_parameters(output_dir="figures").output_dir == paths.ROOT / "figures"


@pytest.mark.parametrize(
    "values, error, name",
    [
        (dict(quick="no"), TypeError, "quick"),
        (dict(quick=1), TypeError, "quick"),
        (dict(seed=-1), ValueError, "seed"),
        (dict(seed=1.5), TypeError, "seed"),
        (dict(scheme="weighted"), ValueError, "scheme"),
        (dict(band="alpha"), ValueError, "band"),
        (dict(data_source="disk"), ValueError, "data_source"),
        (dict(session_dir="/no/such/folder"), ValueError, "session_dir"),
        (dict(low=0.8, high=0.3), ValueError, "low"),
        (dict(n_components=0), ValueError, "n_components"),
        (dict(dwell_s=float("nan")), ValueError, "dwell_s"),
        (dict(output_dir=3), TypeError, "output_dir"),
        (dict(no_such_knob=1), TypeError, "no_such_knob"),
    ],
)
def test_bad_values_name_the_parameter(values, error, name):
    with pytest.raises(error, match=name):
        check_parameters(**values)


def _papermill(stem: str, out: Path, cwd: Path, *params: str) -> subprocess.CompletedProcess:
    exe = Path(sys.executable).with_name("papermill")
    cmd = [str(exe), str(ROOT / "notebooks" / f"{stem}.ipynb"), str(out), "-p", "quick", "True", *params]
    env = {**os.environ, "MPLBACKEND": "Agg"}
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env, timeout=600)


@pytest.mark.notebook
@pytest.mark.parametrize("stem", ["arbitration_fig06_pre_experiment", "fatigue_learning_fig01_subbands"])
def test_papermill_from_elsewhere_without_cwd(stem, tmp_path):
    """Run from an unrelated folder: the data are found, the figure goes where output_dir says, the
    executed copy shows it inline, and nothing is written anywhere else."""
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    out_dir = tmp_path / "out"
    committed = {f: f.stat().st_mtime_ns for f in (ROOT / "figures").glob(f"{stem}.*")}
    build_figure = paths.BUILD_FIGURES / f"{stem}.png"
    before = build_figure.stat().st_mtime_ns if build_figure.exists() else None
    run = _papermill(stem, tmp_path / "run.ipynb", elsewhere, "-p", "output_dir", str(out_dir))
    assert run.returncode == 0, run.stderr[-2000:]
    assert sorted(f.name for f in out_dir.iterdir()) == [f"{stem}.{e}" for e in ("csv", "pdf", "png")]
    assert list(elsewhere.iterdir()) == [], "the notebook wrote into its working directory"
    assert {f: f.stat().st_mtime_ns for f in (ROOT / "figures").glob(f"{stem}.*")} == committed
    assert (build_figure.stat().st_mtime_ns if build_figure.exists() else None) == before
    executed = nbformat.read(tmp_path / "run.ipynb", as_version=4)
    outputs = [o for c in executed.cells if c.cell_type == "code" for o in c.outputs]
    assert any("image/png" in o.get("data", {}) for o in outputs), "no inline figure in the executed copy"


@pytest.mark.notebook
def test_bad_parameter_fails_the_run_naming_it(tmp_path):
    run = _papermill("arbitration_fig06_pre_experiment", tmp_path / "bad.ipynb", tmp_path, "-p", "low", "2.0")
    assert run.returncode != 0
    assert "parameter low" in run.stderr + run.stdout


def test_choices_are_the_librarys_own():
    """The notebook's choice lists are written out (so that ``repro.notebook`` stays light to
    import) but must equal the library's constants they stand for; so must the command line's bands."""
    from repro.cli import BANDS
    from repro.experiments.fatigue_learning import BAND_INDEX, SCHEMES
    from repro.notebook import CHOICES
    from repro.sim.baxter import PAPER_JOINT_NAMES

    assert CHOICES["scheme"] == SCHEMES
    assert CHOICES["band"] == tuple(BAND_INDEX)
    assert CHOICES["joint"] == PAPER_JOINT_NAMES
    assert BANDS == BAND_INDEX
