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


#: Inside a split package, the order of its modules (a module imports only lower or equal ones).
SUBLAYERS = {
    ("synthetic", "human"): {
        "_common": 0,
        "muscles": 1,
        "emg": 2,
        "skeleton": 2,
        "calibration": 3,
        "dataset": 3,
    },
    ("synthetic", "demonstrations"): {"measures": 0, "reference": 0, "trials": 1},
    ("sim", "baxter"): {"_geometry": 0, "description": 0, "ik": 1, "collision": 1, "render": 1, "robot": 2},
}


@pytest.mark.parametrize("package", sorted(SUBLAYERS), ids=".".join)
def test_split_packages_point_down(package):
    order = SUBLAYERS[package]
    folder = SRC.joinpath(*package)
    found = {p.stem for p in folder.glob("*.py")} - {"__init__"}
    assert found == set(order), f"{'.'.join(package)}: list its modules in SUBLAYERS"
    prefix = "repro." + ".".join(package) + "."
    for name, level in order.items():
        tree = ast.parse((folder / f"{name}.py").read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith(prefix):
                target = node.module.removeprefix(prefix).split(".")[0]
                assert order[target] <= level and target != name, (
                    f"{name}.py:{node.lineno} imports {target} (level {order[target]} > {level})"
                )
