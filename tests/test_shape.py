"""Shape of the code: no function in the library over 80 lines of code (its docstring not counted);
notebooks define nothing."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "repro"
MAX_LINES = 80


def _code_lines(node) -> int:
    """Lines of a function without its docstring: numpydoc sections and Examples are not code."""
    n = node.end_lineno - node.lineno + 1
    first = node.body[0]
    if (
        isinstance(first, ast.Expr)
        and isinstance(first.value, ast.Constant)
        and isinstance(first.value.value, str)
    ):
        n -= first.end_lineno - first.lineno + 1
    return n


def _functions():
    for path in sorted(SRC.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                yield f"{path.relative_to(SRC)}:{node.name}", _code_lines(node)


def test_no_function_over_80_lines():
    long = {name: n for name, n in _functions() if n > MAX_LINES}
    assert not long, f"functions over {MAX_LINES} lines (split them): {long}"


@pytest.mark.parametrize("path", sorted((ROOT / "notebooks").glob("*.py")), ids=lambda p: p.stem)
def test_notebook_defines_nothing(path):
    tree = ast.parse(path.read_text())
    defs = [
        n.name
        for n in ast.walk(tree)
        if isinstance(n, (ast.FunctionDef, ast.ClassDef, ast.Lambda))
        if hasattr(n, "name")
    ]
    lambdas = sum(isinstance(n, ast.Lambda) for n in ast.walk(tree))
    assert not defs and not lambdas, (
        f"{path.name} defines {defs or ''}{' and lambdas' if lambdas else ''}: move the logic into the "
        "library, where a test can reach it"
    )
