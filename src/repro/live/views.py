"""Live views of paper 2's three screens (App. Figs. 5-7) and a session overview.

* ``tend`` (App. Fig. 5): the EMG's linear envelope over MVC, the 0.3 MVC target and the
  +-0.1 band; the title is the endurance timer (time in the band since the envelope entered it).
* ``fatigue`` (App. Fig. 6): normalised activation, the activation threshold A_th, fatigue f.
* ``force`` (App. Fig. 7): the desired 50 N and the measured (load-cell) force.
* ``overview``: m, f and a(t) with the FSM's state.

Tool: matplotlib figures rendered on request to PNG (Agg, no display) and served by a small HTTP
server of the standard library on 127.0.0.1, on a page that reloads the images every second.
Why: it needs no display server and no JavaScript toolkit, adds no dependency (the paper's
pyqtgraph needs Qt and an X or Wayland display), renders the same pixels in a test as in a
browser, and costs nothing while nobody watches (a view is drawn only when a page asks for it).
The views process reads the streams it finds among ``repro-emg``, ``repro-fatigue``,
``repro-robot`` and ``repro-arbitration``; the last ``window_s`` seconds are shown.
"""

from __future__ import annotations

import collections
import io
import json
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import numpy as np

from repro._constraints import (
    DURATION_S,
    Collection,
    Instance,
    Interval,
    Options,
    declare_params,
    validate_params,
)
from repro.live.streams import STOP, check_settings, check_stop

__all__ = ["VIEWS", "render_view", "ViewsModule", "PAGE"]

VIEWS = ("tend", "fatigue", "force", "overview")

PAGE = """<!doctype html><html><head><meta charset="utf-8"><title>repro live</title>
<style>body{font-family:sans-serif;margin:1em}img{width:48%;margin:0.5%}</style></head>
<body><h1>repro live: paper 2's modules</h1><div id="views">{views}</div>
<script>setInterval(function(){for(const i of document.images){i.src=i.dataset.src+'?t='+Date.now();}},1000);</script>
</body></html>"""


def _series(data: dict, key: str):
    t, v = data.get(key, (np.zeros(0), np.zeros(0)))
    return np.asarray(t, float), np.asarray(v, float)


def _tend(ax, data: dict, params: dict) -> str:
    t, act = _series(data, "envelope")
    target, band = params.get("target", 0.3), params.get("band", 0.1)
    ax.plot(t, act, color="tab:red", label="linear envelope / MVC")
    for level, color, label in (
        (target, "tab:green", "0.3 MVC"),
        (target + band, "tab:blue", "high"),
        (target - band, "gold", "low"),
    ):
        ax.axhline(level, color=color, lw=1.5, label=label)
    ax.set_ylabel("fraction of MVC")
    inside = (act >= target - band) & (act <= target + band)
    held = 0.0
    if inside.size and inside[-1]:
        start = np.flatnonzero(~inside)
        held = t[-1] - (t[start[-1] + 1] if start.size else t[0])
    return f"T_end exercise: in the band for {held:.1f} s"


def _fatigue(ax, data: dict, params: dict) -> str:
    t, act = _series(data, "activation")
    tf, f = _series(data, "f")
    ax.plot(t, act, color="gold", label="normalised activation")
    ax.axhline(params.get("activation_threshold", 0.05), color="tab:red", label="activation threshold")
    ax.plot(tf, f, color="tab:green", label="fatigue f")
    ax.set_ylim(-0.02, 1.02)
    return f"online fatigue feedback: f = {f[-1]:.3f}" if f.size else "online fatigue feedback"


def _force(ax, data: dict, params: dict) -> str:
    t, force = _series(data, "force")
    desired = params.get("desired_force_n", 50.0)
    ax.axhline(desired, color="tab:red", label=f"desired {desired:g} N")
    ax.plot(t, force, color="gold", label="measured force")
    ax.set_ylabel("N")
    return f"online force feedback: {force[-1]:.1f} N" if force.size else "online force feedback"


def _overview(ax, data: dict, params: dict) -> str:
    from repro.live.streams import STATE_NAMES  # noqa: PLC0415

    for key, color in (("m", "tab:blue"), ("f", "tab:green"), ("a", "black")):
        t, v = _series(data, key)
        ax.plot(t, v, color=color, label=key)
    _, state = _series(data, "state")
    ax.set_ylim(-0.02, 1.02)
    return f"session: state {STATE_NAMES[int(state[-1])]}" if state.size else "session"


_DRAW = {"tend": _tend, "fatigue": _fatigue, "force": _force, "overview": _overview}


@validate_params(
    {"name": Options(VIEWS), "data": Instance(dict, example=dict), "params": [Instance(dict), None]}
)
def render_view(name: str, data: dict, params: dict | None = None):
    """The matplotlib Figure of view ``name`` (:data:`VIEWS`) for ``data`` (key -> (t, values)
    arrays: ``envelope``, ``activation``, ``f``, ``force``, ``m``, ``a``, ``state``; t in s);
    ``params``: ``target``, ``band`` (T_end), ``activation_threshold``, ``desired_force_n``.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.live.views import render_view
    >>> t = np.linspace(0.0, 12.0, 240)
    >>> fig = render_view("tend", {"envelope": (t, np.full(t.size, 0.32))})
    >>> fig.axes[0].get_title()
    'T_end exercise: in the band for 12.0 s'
    >>> render_view("force", {"force": (t, 50.0 + np.sin(t))}).axes[0].get_title()
    'online force feedback: 49.5 N'
    """
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    from matplotlib.figure import Figure  # noqa: PLC0415

    fig = Figure(figsize=(6.4, 3.2), dpi=90)
    ax = fig.add_subplot()
    ax.set_title(_DRAW[name](ax, data, params or {}), fontsize=10)
    ax.set_xlabel("t (s)")
    ax.legend(loc="upper left", fontsize=7)
    fig.tight_layout()
    return fig


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return buf.getvalue()


class ViewsModule:
    """The views process (configuration: ``port``, ``streams`` (the keys to read), ``fatigue``
    (``mvc``, ``activation_threshold``), ``window_s`` (default 30), ``session``, ``timeout_s``;
    checked when the module is built).

    Examples
    --------
    >>> from repro.live.views import ViewsModule
    >>> views = ViewsModule({"session": "doc", "window_s": 10.0, "fatigue": {"mvc": 0.09}})
    >>> views.buffers["f"].maxlen, views.params["activation_threshold"]
    (2000, 0.05)
    >>> sorted(views.snapshot())[:3]
    ['a', 'activation', 'envelope']
    """

    name = "views"
    _FIELDS = {
        "fatigue": (("f", 0), ("activation", 1)),
        "robot": (("force", 0),),
        "arbitration": (("a", 0), ("state", 2)),
    }

    @validate_params({"config": Instance(dict, example=dict)})
    def __init__(self, config: dict):
        from repro.emg.envelope import StreamingEnvelope  # noqa: PLC0415

        own = {
            "port": Interval(int, 0, 65535),
            "streams": Collection(),
            "fatigue": Instance(dict),
            "window_s": DURATION_S,
        }
        check_settings("ViewsModule", config, own)
        self.config = config
        fat = config.get("fatigue", {})
        self.params = {"activation_threshold": fat.get("activation_threshold", 0.05), "desired_force_n": 50.0}
        self.envelope = StreamingEnvelope(1500.0, mvc=fat.get("mvc") or 1.0)
        n = int(float(config.get("window_s", 30.0)) * 200)
        self.buffers = {
            k: collections.deque(maxlen=n)
            for k in ("envelope", "activation", "f", "force", "m", "a", "state")
        }
        self.lock = threading.Lock()
        self.t0 = None
        self.inlets: dict = {}
        self.served = 0

    def open(self) -> None:
        handler = type("Handler", (_Handler,), {"module": self})
        self.server = ThreadingHTTPServer(("127.0.0.1", int(self.config.get("port", 0))), handler)
        self.url = f"http://127.0.0.1:{self.server.server_address[1]}/"

    def connect(self) -> None:
        from repro.live.streams import connect  # noqa: PLC0415

        for key in self.config.get("streams", ("emg", "fatigue", "robot", "arbitration", "manipulability")):
            self.inlets[key] = connect(key, float(self.config.get("timeout_s", 30.0)))
        print(f"VIEWS {self.url}", flush=True)

    @declare_params({"stop": STOP})
    def run(self, stop) -> None:
        check_stop(type(self).run, stop)
        threading.Thread(target=self.server.serve_forever, daemon=True).start()
        try:
            while not stop.wait(0.1):
                self._pull()
        finally:
            self.server.shutdown()

    def _pull(self) -> None:
        from repro.live.modules import pull_all  # noqa: PLC0415

        for key, inlet in self.inlets.items():
            samples, stamps = pull_all(inlet)
            if not samples:
                continue
            if self.t0 is None:
                self.t0 = stamps[0]
            x = np.asarray(samples, dtype=float)
            t = np.asarray(stamps) - self.t0
            with self.lock:
                self._store(key, t, x)

    def _store(self, key: str, t, x) -> None:
        if key == "emg":
            act = self.envelope.process_activation(x[:, 0])
            self.buffers["envelope"].extend(zip(t[::8], act[::8]))  # 187.5 Hz is plenty for a screen
        elif key == "manipulability":
            self.buffers["m"].extend(zip(t, x[:, 0]))
        else:
            for name, col in self._FIELDS[key]:
                self.buffers[name].extend(zip(t, x[:, col]))

    def snapshot(self) -> dict:
        """key -> (t, values) arrays of what the buffers hold."""
        with self.lock:
            return {
                k: tuple(np.array(list(zip(*b))) if b else (np.zeros(0), np.zeros(0)))
                for k, b in self.buffers.items()
            }

    def stats(self) -> dict:
        return {"served": self.served, "streams": sorted(self.inlets)}


class _Handler(BaseHTTPRequestHandler):
    module: ViewsModule

    def do_GET(self):
        path = self.path.split("?")[0].strip("/")
        if path == "":
            imgs = "".join(f'<img alt="{v}" src="/{v}.png" data-src="/{v}.png">' for v in VIEWS)
            body, kind = PAGE.replace("{views}", imgs).encode(), "text/html; charset=utf-8"
        elif path.removesuffix(".png") in VIEWS:
            body, kind = (
                _png(render_view(path.removesuffix(".png"), self.module.snapshot(), self.module.params)),
                "image/png",
            )
        elif path == "data.json":
            snap = self.module.snapshot()
            body, kind = json.dumps({k: len(t) for k, (t, _) in snap.items()}).encode(), "application/json"
        else:
            self.send_error(404)
            return
        self.module.served += 1
        self.send_response(200)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, *args):  # no log line per request
        pass
