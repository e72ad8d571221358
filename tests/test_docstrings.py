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


#: Modules whose entry points still write sections as ``name : description`` (one line, no type)
#: or prose where numpydoc reads entries; numpydoc (the book) renders those as types.  It may only
#: shrink: fix a module's docstrings, then remove it here.
LAYOUT_NOT_YET: tuple = (
    "repro.align",
    "repro.arbitration.control",
    "repro.arbitration.fsm",
    "repro.dmp",
    "repro.emg.envelope",
    "repro.emg.features",
    "repro.emg.smoothing",
    "repro.emg.spectral",
    "repro.fatigue.chain",
    "repro.fatigue.onset",
    "repro.io.read",
    "repro.io.recording",
    "repro.io.text",
    "repro.learning",
    "repro.live.replay",
    "repro.live.xdf",
    "repro.manipulability.arm",
    "repro.manipulability.chain",
    "repro.manipulability.ellipsoid",
    "repro.manipulability.kinect",
    "repro.manipulability.normalization",
    "repro.mixture",
    "repro.notebook",
    "repro.sim.baxter.robot",
    "repro.sim.iiwa.scene",
    "repro.sim.scene",
    "repro.synthetic.demonstrations.trials",
    "repro.synthetic.human.dataset",
    "repro.synthetic.human.emg",
    "repro.synthetic.human.muscles",
    "repro.synthetic.semg",
    "repro.synthetic.session",
)

_HEADER = re.compile(r"^(\w[\w ]*)\n-{3,}$", re.MULTILINE)
_NAMES = re.compile(r"\*{0,2}\w+(?:, \*{0,2}\w+)*")
_ENTRIES = ("Parameters", "Other Parameters", "Attributes", "Returns", "Yields", "Raises")


def _sections(doc: str):
    """(title, lines) of each numpydoc section of a dedented docstring."""
    heads = list(_HEADER.finditer(doc))
    for k, head in enumerate(heads):
        stop = heads[k + 1].start() if k + 1 < len(heads) else len(doc)
        yield head.group(1), doc[head.end() : stop].strip("\n").splitlines()


def layout_problems(doc: str) -> list[str]:
    """Entries of the Parameters/Attributes/Returns/... sections that numpydoc misreads: an entry
    (an unindented line) is ``name : type`` (or a type, for Returns/Yields/Raises), never a
    sentence, and a parameter's description is indented under it."""
    problems = []
    for title, lines in _sections(doc):
        if title not in _ENTRIES:
            continue
        for i, line in enumerate(lines):
            if not line.strip() or line[0].isspace():
                continue
            name, sep, _ = line.partition(" : ")
            below = lines[i + 1] if i + 1 < len(lines) else ""
            if line.rstrip().endswith("."):
                problems.append(f"{title}: {line!r} is a sentence, not 'name : type'")
            elif title in ("Returns", "Yields", "Raises"):
                if not sep and re.search(r"\w\)?: ", line):
                    problems.append(f"{title}: {line!r} is a sentence, not 'name : type' or a type")
            elif not _NAMES.fullmatch(name.strip()):
                problems.append(f"{title}: {line!r} does not start with a name")
            elif not below.startswith("    "):
                problems.append(f"{title}: {line!r} has no indented description under it")
    return problems


def test_layout_check_reads_numpydoc():
    good = "Parameters\n----------\nx : float, default 1.0\n    Width, m.\n**kwargs\n    Passed on.\n\n"
    good += "Returns\n-------\nfloat\n    The area.\n"
    assert layout_problems(good) == []
    assert len(layout_problems("Parameters\n----------\nx : width, m.\ny : float\n")) == 2
    assert layout_problems("Returns\n-------\n(figure, axes): the figure and its axes\n")


def _layout_covered(module: str) -> bool:
    return not any(module == name or module.startswith(name + ".") for name in LAYOUT_NOT_YET)


@pytest.mark.parametrize("key", sorted(k for k, v in ENTRY_POINTS.items() if _layout_covered(v.__module__)))
def test_entry_point_sections_are_numpydoc(key):
    problems = layout_problems(inspect.getdoc(ENTRY_POINTS[key]) or "")
    assert not problems, f"{key}: " + "; ".join(problems)


def test_the_layout_allow_list_shrinks():
    modules = {obj.__module__ for obj in ENTRY_POINTS.values()}
    for name in LAYOUT_NOT_YET:
        assert importlib.util.find_spec(name) is not None, f"{name} in LAYOUT_NOT_YET does not exist"
        stale = [
            k
            for k, v in ENTRY_POINTS.items()
            if v.__module__ == name and layout_problems(inspect.getdoc(v) or "")
        ]
        assert stale or name not in modules, (
            f"{name}: its docstrings are laid out; remove it from LAYOUT_NOT_YET"
        )
