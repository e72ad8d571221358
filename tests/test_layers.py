"""The library's layers: every import inside ``src/repro`` points down (or sideways), never up.

signals -> human model -> learning / arbitration -> robots -> synthetic data -> experiments ->
plotting -> notebook helpers and CLI.  Imports inside functions count too.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "repro"

#: Layer of each top-level module or package of ``repro`` (lower layers never import higher ones).
LAYERS = {
    "_checks": 0,
    "_constraint_kinds": 0,
    "_constraints": 0,
    "limits": 0,
    "paths": 0,
    "runner": 0,
    "io": 1,
    "emg": 1,
    "fatigue": 2,
    "manipulability": 2,
    "align": 3,
    "dmp": 3,
    "mixture": 3,
    "learning": 3,
    "arbitration": 3,
    "sim": 4,
    "synthetic": 5,
    "experiments": 6,
    "plotting": 7,
    "notebook": 8,
    "explore": 8,
    "live": 8,
    "cli": 8,
    "__main__": 8,
}

#: Inside paper 1's split packages a module imports only the modules listed before it (``_common``
#: first); a new module of such a package is added here in its place.
PACKAGES = {
    "experiments.fatigue_learning": [
        "_common",
        "onset",
        "onset_limits",
        "semg",
        "subbands",
        "frequency",
        "learning",
        "dtw",
        "wgmm",
        "pen_path",
        "seed_sweep",
        "views",
    ],
    "plotting.fatigue_learning": ["_common", "semg", "onset", "learning", "pen_path", "views"],
    "synthetic.human": ["_common", "muscles", "emg", "skeleton", "calibration", "dataset"],
    "synthetic.demonstrations": ["measures", "reference", "trials"],
    "sim.baxter": ["_geometry", "description", "ik", "collision", "render", "robot"],
    "sim.iiwa": ["description", "scene"],
    "plotting.arbitration": ["_common", "runs", "fsm", "loops"],
    "experiments.weighting": ["point", "floor", "grid"],
    "experiments.fatigue_loops": ["loops", "rest", "_store", "_claims"],
}


def _top(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if parts[0] == "repro" and len(parts) > 1 else None


def _modules():
    return sorted(p for p in SRC.rglob("*.py"))


def _own_layer(path: Path) -> str:
    rel = path.relative_to(SRC)
    return rel.parts[0].removesuffix(".py")


def _imports(path: Path):
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            top = _top(node.module)
            if top is None and node.module == "repro":
                for alias in node.names:
                    yield alias.name, node.lineno
            elif top is not None:
                yield top, node.lineno
        elif isinstance(node, ast.Import):
            for alias in node.names:
                top = _top(alias.name)
                if top is not None:
                    yield top, node.lineno


@pytest.mark.parametrize("path", _modules(), ids=lambda p: str(p.relative_to(SRC)))
def test_imports_point_down(path):
    own = _own_layer(path)
    if own == "__init__":
        return
    assert own in LAYERS, f"{own}: add the new module to LAYERS in tests/test_layers.py"
    for target, line in _imports(path):
        assert target in LAYERS, f"{path.name}:{line} imports repro.{target}, which has no layer"
        assert LAYERS[target] <= LAYERS[own], (
            f"{path.relative_to(SRC)}:{line} (layer {LAYERS[own]}, {own}) imports repro.{target} "
            f"(layer {LAYERS[target]}): imports must point down the layers"
        )


@pytest.mark.parametrize("package", sorted(PACKAGES))
def test_package_modules_point_down(package):
    order = PACKAGES[package]
    folder = SRC.joinpath(*package.split("."))
    found = sorted(p.stem for p in folder.glob("*.py") if p.stem != "__init__")
    assert found == sorted(order), f"{package}: list its modules {found} in PACKAGES of tests/test_layers.py"
    prefix = f"repro.{package}."
    for name in order:
        tree = ast.parse((folder / f"{name}.py").read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith(prefix):
                target = node.module.removeprefix(prefix).split(".")[0]
                assert order.index(target) < order.index(name), (
                    f"{package}.{name}:{node.lineno} imports {target}, listed after it in PACKAGES"
                )
            elif isinstance(node, ast.ImportFrom) and node.module == f"repro.{package}":
                raise AssertionError(f"{package}.{name}:{node.lineno} imports the package's __init__")
