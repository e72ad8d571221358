"""One live module as a process: ``python -m repro.live.worker MODULE CONFIG.json``.

The protocol with the supervisor (:mod:`repro.live.session`), on the worker's standard streams:
the worker builds its module, opens its outlets, connects its inlets and prints ``READY`` on
stdout; it starts its loop when it reads ``go`` on stdin and ends it on SIGTERM or SIGINT (or when
stdin closes before ``go``).  At the end it writes what it measured (the module's ``stats()`` plus
its CPU time and wall time while running, and what :func:`repro.live.streams.realtime` did on
``go``: ``gc.freeze``, 1 us timer slack, ``SCHED_FIFO`` for every thread when the configuration has
``realtime``) to ``<stats_dir>/<MODULE>.json``.  Bad input or a refused
stream ends it with exit code 2 and one line on stderr naming the problem.
"""

from __future__ import annotations

import json
import signal
import sys
import threading
import time
from pathlib import Path

from repro._constraints import Collection, Instance, Options, validate_params
from repro.live.streams import realtime

__all__ = ["MODULES", "build", "main"]

#: module name -> "module path:class".
MODULES = {
    "source": "repro.live.source:SyntheticSource",
    "replay": "repro.live.source:ReplaySource",
    "calibration-person": "repro.live.source:CalibrationPerson",
    "fatigue": "repro.live.modules:FatigueModule",
    "manipulability": "repro.live.modules:ManipulabilityModule",
    "arbitration": "repro.live.modules:ArbitrationModule",
    "robot": "repro.live.robot:RobotModule",
    "recorder": "repro.live.record:Recorder",
    "views": "repro.live.views:ViewsModule",
}


@validate_params({"name": Options(tuple(MODULES)), "config": Instance(dict, example=dict)})
def build(name: str, config: dict):
    """The module ``name`` of :data:`MODULES` built from ``config`` (which the module checks).

    Examples
    --------
    >>> from repro.live.worker import build
    >>> module = build("manipulability", {"session": "doc"})
    >>> type(module).__name__, module.name
    ('ManipulabilityModule', 'manipulability')
    >>> build("printer", {})  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: build: name='printer' is not allowed; it must be one of 'source', 'replay', ...
    """
    import importlib  # noqa: PLC0415

    path, cls = MODULES[name].split(":")
    return getattr(importlib.import_module(path), cls)(config)


def _run(name: str, config: dict) -> int:
    stop = threading.Event()
    running = [False]

    def on_signal(signum, frame):
        stop.set()
        if not running[0]:
            raise SystemExit(0)

    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    module = build(name, config)
    module.open()
    module.connect()
    how = realtime(None)  # the heap frozen now: a full collection takes tens of ms
    print("READY", flush=True)
    if sys.stdin.readline().strip() != "go":
        return 0
    if config.get("realtime") is not None:  # now: liblsl's threads for every connection exist
        how = ", ".join([how, realtime(config["realtime"], heap=False)])
    running[0] = True
    wall0, cpu0 = time.perf_counter(), time.process_time()
    try:
        module.run(stop)
    finally:
        wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
        stats = {"module": name, "wall_s": wall, "cpu_s": cpu, "cpu_share": cpu / max(wall, 1e-9)}
        stats["realtime"] = how
        stats.update(module.stats())
        out = Path(config.get("stats_dir", ".")) / f"{config.get('instance', name)}.json"
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(stats, indent=1, default=float) + "\n")
    return 0


@validate_params({"argv": [Collection(), None]})
def main(argv=None) -> int:
    """Run one module as a process (``python -m repro.live.worker MODULE CONFIG.json``; see the
    module docstring); ``argv`` default: ``sys.argv[1:]``.  Returns the exit code: 0, or 2 with
    one line on stderr when the configuration or a stream is refused.

    Examples
    --------
    >>> import contextlib, io
    >>> from repro.live.worker import main
    >>> with contextlib.redirect_stderr(io.StringIO()) as err:
    ...     main(["fatigue"])
    2
    >>> err.getvalue()
    'usage: python -m repro.live.worker MODULE CONFIG.json\\n'
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    if len(argv) != 2:
        print("usage: python -m repro.live.worker MODULE CONFIG.json", file=sys.stderr)
        return 2
    name, config_path = argv
    try:
        config = json.loads(Path(config_path).read_text())
        return _run(name, config)
    except (ValueError, TypeError, RuntimeError, OSError) as exc:
        print(f"repro live {name}: error: {' '.join(str(exc).split())}", file=sys.stderr, flush=True)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
