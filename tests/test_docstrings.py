"""Every public entry point of the library has an Examples section, which ``make test`` runs.

An entry point is a function or class named in a module's ``__all__`` (counted once, in the module
that defines it).  Its docstring needs a numpydoc ``Examples`` section with at least one ``>>>``
line; pyproject's pytest options (``--doctest-modules`` over ``src/repro``) run them.
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import pkgutil
import re
import tomllib
from pathlib import Path

import pytest

import repro

#: Modules and packages whose Examples are not written yet; shrink it as they are.
NOT_YET: tuple = ()

_EXAMPLES = re.compile(r"^\s*Examples\n\s*-{8,}\n(?:.*\n)*?\s*>>> ", re.MULTILINE)


def _covered(module: str) -> bool:
    return not any(module == name or module.startswith(name + ".") for name in NOT_YET)


def _entry_points() -> dict[str, object]:
    found = {}
    for info in pkgutil.walk_packages(repro.__path__, "repro."):
        if info.name.endswith(".__main__") or any(p.startswith("_") for p in info.name.split(".")[1:]):
            continue  # private modules (repro._checks, repro._constraints) are not entry points
        module = importlib.import_module(info.name)
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            if not (inspect.isfunction(obj) or inspect.isclass(obj)):
                continue
            if obj.__module__.startswith("repro.") and _covered(obj.__module__):
                found.setdefault(f"{obj.__module__}.{obj.__qualname__}", obj)
    return found


ENTRY_POINTS = _entry_points()


def test_the_covered_packages_have_entry_points():
    packages = {key.split(".")[1] for key in ENTRY_POINTS}
    assert {"emg", "io", "manipulability", "sim", "synthetic", "fatigue", "dmp", "mixture"} <= packages


@pytest.mark.parametrize("key", sorted(ENTRY_POINTS))
def test_entry_point_has_an_example(key):
    doc = inspect.getdoc(ENTRY_POINTS[key]) or ""
    assert _EXAMPLES.search(doc + "\n"), f"{key}: add an Examples section with a >>> example"


def test_the_allow_list_names_only_modules_that_exist():
    for name in NOT_YET:
        assert importlib.util.find_spec(name) is not None, f"{name} in NOT_YET does not exist"


def test_make_test_runs_the_examples():
    config = tomllib.loads((Path(__file__).parents[1] / "pyproject.toml").read_text())
    pytest_ini = config["tool"]["pytest"]["ini_options"]
    assert "--doctest-modules" in pytest_ini["addopts"].split()
    assert "src/repro" in pytest_ini["testpaths"]
