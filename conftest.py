"""Doctest collection over ``src/repro`` (pyproject's pytest ``addopts`` has ``--doctest-modules``).

A library module that needs an optional package which is not installed (pybullet, pylsl,
ipywidgets, ...) is left out of the doctest run and named in the summary, instead of being a
collection error.  A module that fails to import for any other reason (its own code, a repro
import) is still an error.
"""

from __future__ import annotations

import importlib
from pathlib import Path

SRC = Path(__file__).resolve().parent / "src"
_MISSING: dict[str, str] = {}


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(SRC).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def pytest_ignore_collect(collection_path, config):
    path = Path(collection_path)
    if path.suffix != ".py" or path.name == "__main__.py" or SRC not in path.parents:
        return None
    if not config.option.doctestmodules:
        return None
    name = _module_name(path)
    try:
        importlib.import_module(name)
    except ModuleNotFoundError as exc:
        missing = (exc.name or "").split(".")[0]
        if not missing or missing == "repro":
            raise
        _MISSING[name] = missing
        return True
    return None


def pytest_terminal_summary(terminalreporter):
    for name, missing in sorted(_MISSING.items()):
        terminalreporter.write_line(f"doctests of {name} not run: optional package {missing!r} is missing")
