"""Both explorer notebooks in a real JupyterLab, seen through headless Chromium (repro.explore).

JupyterLab (the pinned ``interactive`` group: ``make lab`` installs it) serves a copy of each
explorer notebook on 127.0.0.1; Chromium opens it, runs every cell, and for every panel checks that
its sliders (and checkboxes, dropdowns, Run button) are on the page and that moving the first
slider with the keyboard (then pressing Run on a manual panel) changes the figure's image bytes.
Skipped, with the reason, where Chromium or JupyterLab is missing; ``make test-browser`` installs
JupyterLab and runs it.
"""

from __future__ import annotations

import base64
import importlib.util
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import cdp
import pytest

from repro.explore import Choice, Slider
from repro.explore import arbitration as arb
from repro.explore import fatigue_learning as fl

ROOT = Path(__file__).resolve().parents[1]
JUPYTER = Path(sys.executable).parent / "jupyter"

pytestmark = [
    pytest.mark.browser,
    pytest.mark.skipif(cdp.browser_path() is None, reason="needs Chromium (apt-get install -y chromium)"),
    pytest.mark.skipif(
        importlib.util.find_spec("jupyterlab") is None or not JUPYTER.exists(),
        reason="needs JupyterLab (make lab or make test-browser installs the pinned one)",
    ),
]


def _panel_spec(knobs: dict, manual: bool = False) -> dict:
    """What a panel of these knobs shows: how many sliders, checkboxes, dropdowns, buttons."""
    return {
        "sliders": sum(isinstance(k, Slider) for k in knobs.values()),
        "checkboxes": sum(isinstance(k, bool) for k in knobs.values()),
        "dropdowns": sum(isinstance(k, Choice) for k in knobs.values()),
        "buttons": int(manual),
    }


#: notebook stem -> its panels, top to bottom (from the knob tables the notebooks pass)
EXPLORERS = {
    "arbitration_explore_fsm_and_fatigue": [
        _panel_spec(arb.FSM_KNOBS),
        _panel_spec(arb.FATIGUE_KNOBS),
        _panel_spec(arb.ARM_KNOBS),
    ],
    "fatigue_learning_explore_onset_and_weights": [
        _panel_spec(fl.ONSET_KNOBS),
        _panel_spec(fl.WEIGHTING_KNOBS, manual=True),
    ],
}

NOTEBOOK = "jupyterapp.shell.currentWidget"
KERNEL_IDLE = (
    f"(() => {{ const w = window.jupyterapp && {NOTEBOOK}; const k = w && w.sessionContext"
    " && w.sessionContext.session && w.sessionContext.session.kernel;"
    " return !!k && k.status === 'idle' && w.context.path; })()"
)
# every code cell has run (an execution count) and the kernel is idle again
ALL_RUN = (
    f"(() => {{ const cells = Array.from({NOTEBOOK}.content.model.cells)"
    ".filter(c => c.type === 'code'); return cells.length > 0 && cells.every(c => c.executionCount)"
    f" && {KERNEL_IDLE}; }})()"
)
ERRORS = (
    f"Array.from({NOTEBOOK}.content.model.cells).filter(c => c.type === 'code').flatMap(c =>"
    " Array.from({length: c.outputs.length}, (_, i) => c.outputs.get(i).toJSON()))"
    ".filter(o => o.output_type === 'error').map(o => o.ename + ': ' + o.evalue)"
)
# each panel: the VBox around a grid of controls; its counts and the figure's data URL
PANELS = """Array.from(document.querySelectorAll('.jp-OutputArea-output .widget-gridbox')).map(g => {
  const p = g.parentElement.closest('.widget-vbox'); const img = p.querySelector('.widget-output img');
  return {sliders: p.querySelectorAll('.widget-slider').length,
          checkboxes: p.querySelectorAll('.widget-checkbox').length,
          dropdowns: p.querySelectorAll('.widget-dropdown').length,
          buttons: p.querySelectorAll('button.widget-button').length,
          image: img ? img.src : ''}; })"""


def _panel(i: int) -> str:
    return (
        "Array.from(document.querySelectorAll('.jp-OutputArea-output .widget-gridbox'))"
        f"[{i}].parentElement.closest('.widget-vbox')"
    )


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def lab(tmp_path_factory):
    """A fresh JupyterLab on 127.0.0.1 (no workspace, no kernel yet) serving copies of the explorer
    notebooks: (base URL, token)."""
    root = tmp_path_factory.mktemp("lab")
    for stem in EXPLORERS:
        shutil.copy(ROOT / "notebooks" / f"{stem}.ipynb", root)
    port, token = _free_port(), secrets.token_hex(16)
    env = {
        **os.environ,
        "JUPYTER_RUNTIME_DIR": str(root / ".runtime"),
        "JUPYTERLAB_WORKSPACES_DIR": str(root / ".workspaces"),
    }
    cmd = [
        str(JUPYTER),
        "lab",
        "--no-browser",
        "--ip=127.0.0.1",
        f"--port={port}",
        "--port-retries=0",
        f"--IdentityProvider.token={token}",
        f"--ServerApp.root_dir={root}",
        f"--config={ROOT / 'tools' / 'jupyter_server_config.py'}",
        # JupyterLab's own UI tests (galata) read the app object this way
        "--LabApp.expose_app_in_browser=True",
        *(["--allow-root"] if os.geteuid() == 0 else []),  # CI runs as root
    ]
    log = open(root / "lab.log", "w")  # closed below, after the server
    server = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 120
        while True:
            try:
                urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=5)
                break
            except OSError:
                if server.poll() is not None or time.monotonic() > deadline:
                    pytest.fail(f"JupyterLab did not start:\n{(root / 'lab.log').read_text()[-2000:]}")
                time.sleep(0.5)
        yield base, token
    finally:
        if server.poll() is None:
            os.killpg(server.pid, signal.SIGTERM)  # the server and the kernels it started
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
            server.wait(timeout=30)
        log.close()


@pytest.mark.parametrize("stem", sorted(EXPLORERS))
def test_every_panel_shows_its_controls_and_a_slider_redraws_it(lab, stem, tmp_path):
    base, token = lab
    with cdp.Browser(timeout_s=120) as browser:
        try:
            _run_and_move_sliders(browser, f"{base}/lab/tree/{stem}.ipynb?token={token}", EXPLORERS[stem])
        finally:
            browser.screenshot(tmp_path / f"{stem}.png")  # what the page showed, kept by pytest


def _run_and_move_sliders(browser, url: str, expected: list) -> None:
    browser.open(url)
    path = browser.wait_for(KERNEL_IDLE, timeout_s=180, what="the notebook and its kernel")
    assert url.split("/lab/tree/")[1].startswith(path), f"JupyterLab shows {path}"
    browser.evaluate("void jupyterapp.commands.execute('notebook:run-all-cells')")
    browser.wait_for(ALL_RUN, timeout_s=600, what="every cell to run")
    assert browser.evaluate(ERRORS) == []
    panels = browser.wait_for(
        f"(() => {{ const p = {PANELS}; return p.length === {len(expected)}"
        " && p.every(x => x.image) && p; })()",
        timeout_s=120,
        what=f"{len(expected)} panels with a figure each",
    )
    for i, (panel, spec) in enumerate(zip(panels, expected)):
        assert {k: panel[k] for k in spec} == spec, f"panel {i + 1}"
        before = panel["image"]
        browser.evaluate(f"{_panel(i)}.querySelector('.noUi-handle').focus()")
        browser.press("ArrowRight")
        if spec["buttons"]:
            browser.click(f"{_panel(i)}.querySelector('button.widget-button')")
        after = browser.wait_for(
            f"(() => {{ const img = {_panel(i)}.querySelector('.widget-output img');"
            f" return img && img.src !== {before!r} && img.src; }})()",
            timeout_s=180,
            what=f"panel {i + 1} to redraw after its first slider moved",
        )
        old, new = (base64.b64decode(src.split(",", 1)[1]) for src in (before, after))
        assert old.startswith(b"\x89PNG") and new.startswith(b"\x89PNG") and old != new
