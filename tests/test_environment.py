"""environment.toml is the single source of versions: it parses, pins exactly, and pyproject agrees."""

from __future__ import annotations

import importlib.metadata as md
import sys
import tomllib
from pathlib import Path

import env
import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_environment_parses_and_pins_exactly():
    spec = env.load()
    assert spec["python"] == "3.11"
    runtime = spec["packages"]["runtime"]
    for name in (
        "numpy",
        "scipy",
        "scikit-learn",
        "pandas",
        "matplotlib",
        "pybullet",
        "jupytext",
        "papermill",
        "ipykernel",
    ):
        assert name in runtime, f"{name} missing from [packages.runtime]"
    assert "pytest" in spec["packages"]["test"]


def test_pyproject_dependencies_are_generated_from_environment():
    with open(ROOT / "pyproject.toml", "rb") as fh:
        project = tomllib.load(fh)["project"]
    spec = env.load()
    assert project["dependencies"] == env.requirement_lines(spec, ["runtime"])
    for group in env.GROUPS[1:]:
        assert project["optional-dependencies"][group] == env.requirement_lines(spec, [group])


#: Groups that ``make setup`` installs (the others, e.g. ``interactive``, have their own targets).
SETUP_GROUPS = ("runtime", "test", "bench")


def test_installed_versions_match_pins():
    """Every package of the set-up groups is installed at its pin; any other pinned package (a
    constraint, or a group with its own target) that is installed is at its pin too."""
    spec = env.load()
    required = {}
    for group in SETUP_GROUPS:
        required.update(spec["packages"][group])
    pins = {**spec["constraints"], **required}
    for group in env.GROUPS:
        pins.update(spec["packages"][group])
    wrong = {}
    for name, version in pins.items():
        try:
            have = md.version(name)
        except md.PackageNotFoundError:
            if name in required:
                wrong[name] = (version, "not installed")
            continue
        if have != version:
            wrong[name] = (version, have)
    assert not wrong, f"installed versions differ from environment.toml (pinned, installed): {wrong}"


def test_interpreter_matches():
    assert f"{sys.version_info.major}.{sys.version_info.minor}" == env.load()["python"]


def test_bad_environment_file_is_rejected(tmp_path):
    bad = tmp_path / "environment.toml"
    bad.write_text(
        '[environment]\npython = "3.11"\n[packages.runtime]\nnumpy = ">=2"\n'
        "[packages.test]\n[packages.bench]\n"
    )
    with pytest.raises(ValueError, match="exact version"):
        env.load(bad)


def test_docs_group_is_pinned_and_not_set_up():
    spec = env.load()
    assert {"sphinx", "myst-nb", "pydata-sphinx-theme", "numpydoc"} <= set(spec["packages"]["docs"])
    assert "docs" not in SETUP_GROUPS, "make setup must not install the docs group (make book does)"
    makefile = (ROOT / "Makefile").read_text()
    assert "requirements runtime test bench >" in makefile
    # an optional group is installed by its own stamp: `make book` the docs group, `make lab` JupyterLab
    assert "requirements $* >" in makefile and "book: $(VENV)/.docs-stamp" in makefile
    assert "lab: $(VENV)/.interactive-stamp" in makefile


def test_test_group_pins_the_dask_cluster():
    test = env.load()["packages"]["test"]
    assert {"dask", "distributed"} <= set(test)
