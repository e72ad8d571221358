"""``make lab``'s save hook: a notebook run in JupyterLab is saved exactly as committed."""

from __future__ import annotations

import copy
import runpy
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]


class _Config:
    def __init__(self):
        self.ContentsManager = type("Section", (), {})()


def _hook():
    config = _Config()
    namespace = runpy.run_path(
        str(ROOT / "tools" / "jupyter_server_config.py"), init_globals={"get_config": lambda: config}
    )
    assert config.ContentsManager.pre_save_hook is namespace["strip_outputs"]
    return namespace["strip_outputs"]


def test_saved_notebook_equals_committed_one():
    path = ROOT / "notebooks" / "arbitration_fig03_fsm.ipynb"
    committed = nbformat.read(path, as_version=4)
    executed = copy.deepcopy(committed)
    for cell in executed.cells:
        cell.metadata["collapsed"] = True
        if cell.cell_type == "code":
            cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text="x\n")]
            cell.execution_count = 7
    executed.metadata["language_info"] = {"name": "python", "version": "3.11.7"}
    model = {"type": "notebook", "content": executed}
    _hook()(model, path="arbitration_fig03_fsm.ipynb")
    assert nbformat.writes(nbformat.from_dict(model["content"])) == nbformat.writes(committed)


def test_hook_ignores_other_files():
    model = {"type": "file", "content": "text"}
    _hook()(model)
    assert model == {"type": "file", "content": "text"}
