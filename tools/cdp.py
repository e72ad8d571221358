"""A small Chrome DevTools Protocol client: headless Chromium driven over one WebSocket.

Used by the browser test of the explorers (tests/test_explore_jupyterlab.py).  It needs only Debian's
``chromium`` and ``websocket-client`` (already pinned: jupyter_server depends on it), no WebDriver
and no browser download.  Chromium runs headless with an empty profile in a temporary folder and
no background networking; :class:`Browser` is a context manager that ends the browser it started
(by its process group) on exit.

Usage::

    with Browser() as browser:
        browser.open("http://127.0.0.1:8888/lab")
        browser.wait_for("document.querySelectorAll('.jp-Notebook').length > 0")
        browser.press("ArrowRight")
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import urllib.request
from pathlib import Path

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "chrome")
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
)
#: keys :meth:`Browser.press` knows: name -> Windows virtual key code (what Chromium expects)
KEYS = {"ArrowRight": 39, "ArrowLeft": 37, "ArrowUp": 38, "ArrowDown": 40, "Enter": 13}


def browser_path() -> str | None:
    """The first Chromium-like browser on PATH, or None."""
    return next((path for name in BROWSERS if (path := shutil.which(name))), None)


class CdpError(RuntimeError):
    """The browser answered a command with an error, or a JavaScript expression threw."""


class Browser:
    """Headless Chromium with one page, driven through the DevTools protocol.

    Parameters
    ----------
    width, height : int
        The window size, px.
    timeout_s : float
        How long to wait for the browser to start and for each command.
    """

    def __init__(self, width: int = 1400, height: int = 1000, timeout_s: float = 60.0):
        self.size = (width, height)
        self.timeout_s = timeout_s
        self.process = None
        self.ws = None
        self._profile = None
        self._next_id = 0

    def __enter__(self) -> Browser:
        import websocket  # websocket-client: installed with JupyterLab (the interactive group)

        chrome = browser_path()
        if chrome is None:
            raise FileNotFoundError("no Chromium on PATH (apt-get install -y chromium)")
        self._profile = tempfile.mkdtemp(prefix="repro-chromium-")
        cmd = [
            chrome,
            *FLAGS,
            f"--user-data-dir={self._profile}",
            f"--window-size={self.size[0]},{self.size[1]}",
            "--remote-debugging-address=127.0.0.1",
            "--remote-debugging-port=0",  # Chromium picks a free port and writes it to the profile
            "about:blank",
        ]
        self.process = subprocess.Popen(
            cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
        )
        port = self._port()
        pages = json.loads(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10).read())
        page = next(t for t in pages if t.get("type") == "page")
        self.ws = websocket.create_connection(
            page["webSocketDebuggerUrl"], timeout=self.timeout_s, suppress_origin=True
        )
        self.send("Page.enable")
        self.send("Runtime.enable")
        # a headless window never has the focus; pages that track it (JupyterLab's current
        # notebook) behave as in a focused window
        self.send("Emulation.setFocusEmulationEnabled", enabled=True)
        return self

    def _port(self) -> int:
        marker = Path(self._profile) / "DevToolsActivePort"
        deadline = time.monotonic() + self.timeout_s
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise CdpError(f"Chromium exited with {self.process.returncode} at start")
            if marker.is_file() and marker.read_text().strip():
                return int(marker.read_text().split()[0])
            time.sleep(0.1)
        raise CdpError(f"Chromium did not open its DevTools port within {self.timeout_s:g} s")

    def __exit__(self, *exc) -> None:
        if self.ws is not None:
            self.ws.close()
        if self.process is not None and self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGTERM)  # the group we started: browser and renderers
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait(timeout=10)
        if self._profile:
            shutil.rmtree(self._profile, ignore_errors=True)

    def send(self, method: str, **params) -> dict:
        """Send one command and return its result (events that arrive meanwhile are dropped)."""
        self._next_id += 1
        self.ws.send(json.dumps({"id": self._next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == self._next_id:
                if "error" in message:
                    raise CdpError(f"{method}: {message['error']}")
                return message.get("result", {})

    def evaluate(self, expression: str):
        """The value of a JavaScript expression in the page (promises are awaited)."""
        result = self.send("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in result:
            details = result["exceptionDetails"]
            text = details.get("exception", {}).get("description") or details.get("text")
            raise CdpError(f"{expression[:80]!r} threw: {text}")
        return result["result"].get("value")

    def open(self, url: str) -> None:
        """Load ``url`` and wait for its load event."""
        self.send("Page.navigate", url=url)
        self.wait_for("document.readyState === 'complete'")

    def wait_for(self, expression: str, timeout_s: float | None = None, what: str = ""):
        """Poll a JavaScript expression until it is truthy; return its value."""
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        while time.monotonic() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            time.sleep(0.25)
        raise TimeoutError(f"waited {timeout_s or self.timeout_s:g} s for {what or expression}")

    def click(self, selector_expression: str) -> None:
        """A real mouse click at the centre of the element a JavaScript expression returns."""
        box = self.evaluate(
            f"(() => {{ const e = {selector_expression}; e.scrollIntoView({{block: 'center'}});"
            " const r = e.getBoundingClientRect(); return [r.x + r.width / 2, r.y + r.height / 2]; })()"
        )
        for kind in ("mousePressed", "mouseReleased"):
            self.send("Input.dispatchMouseEvent", type=kind, x=box[0], y=box[1], button="left", clickCount=1)

    def press(self, key: str) -> None:
        """Press and release one key (:data:`KEYS`) in the focused element, as a keyboard would."""
        code = KEYS[key]
        for kind in ("keyDown", "keyUp"):
            self.send("Input.dispatchKeyEvent", type=kind, key=key, code=key, windowsVirtualKeyCode=code)

    def screenshot(self, path: str | os.PathLike) -> Path:
        """Save a PNG of the viewport."""
        data = self.send("Page.captureScreenshot", format="png")["data"]
        Path(path).write_bytes(base64.b64decode(data))
        return Path(path)
