"""Paper 2's Fig. 2 as it ran: the modules, the streams between them, their rates and latencies.

:func:`network_tables` reads a recorded session into two tables: ``streams`` (deterministic: each
stream's name, producer, consumers, nominal rate and channel count, from
:data:`repro.live.streams.STREAMS`, and whether the session recorded it) and ``timing`` (what was
measured: latency quantiles, CPU share and overruns; it changes from run to run, and
``tools/manifest.py`` leaves panels named ``timing`` out of its numeric comparison).
:func:`plot_network` draws them.  :func:`run_confined` runs the short session the figure needs in a
network namespace of its own where the OS allows it.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pandas as pd

from repro._constraints import DURATION_S, PATH, SEED, HasAttributes, Instance, validate_params
from repro.live.record import example_recording
from repro.live.streams import PRIORITY, STREAMS

__all__ = ["CONSUMERS", "network_tables", "plot_network", "run_confined"]

#: stream key -> the modules that read it (the recorder reads every stream).
CONSUMERS = {
    "emg": ("fatigue",),
    "skeleton": ("manipulability",),
    "push": ("robot",),
    "fatigue": ("arbitration",),
    "manipulability": ("arbitration",),
    "arbitration": ("robot", "source"),
    "robot": ("source",),
}

#: where each module sits in the drawing (x, y).
_POS = {
    "source": (0.05, 0.5),
    "fatigue": (0.35, 0.78),
    "manipulability": (0.35, 0.22),
    "arbitration": (0.65, 0.5),
    "robot": (0.95, 0.5),
}
_COLOURS = {
    "source": "#dddddd",
    "fatigue": "#b7e1b0",
    "manipulability": "#b0c8e8",
    "arbitration": "#f3e08a",
    "robot": "#f3e08a",
}


@validate_params({"duration_s": DURATION_S, "record_dir": PATH, "seed": SEED, "realtime": [PRIORITY, None]})
def run_confined(duration_s: float, record_dir, seed: int = 0, realtime: int | None = None) -> Path:
    """Run ``repro live --source synthetic`` for ``duration_s`` into ``record_dir``, in a network
    namespace of its own when ``unshare -n`` is allowed (else machine-scoped on the host), with
    the modules at ``SCHED_FIFO`` priority ``realtime`` when given (and allowed).

    Examples
    --------
    >>> from repro.live.figure import run_confined
    >>> run_confined(15.0, "build/fig02")  # doctest: +SKIP
    PosixPath('build/fig02')
    """
    from repro.live.session import netns_command  # noqa: PLC0415

    cmd = [sys.executable, "-m", "repro", "live", "--duration", f"{duration_s:g}", "--seed", str(seed)]
    cmd += ["--record", str(record_dir)]
    if realtime is not None:
        cmd += ["--realtime", str(int(realtime))]
    if subprocess.run(netns_command(["true"]), capture_output=True).returncode == 0:
        cmd = netns_command(cmd)
    run = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    if run.returncode != 0:
        raise ValueError(f"the live session failed: {run.stderr.strip().splitlines()[-1:]}")
    return Path(record_dir)


_RECORDING = HasAttributes("streams", "stats", what="a LiveRecording", example=lambda: example_recording(1.0))


@validate_params({"recording": _RECORDING})
def network_tables(recording) -> dict:
    """``{"streams": DataFrame, "timing": DataFrame}`` of a recorded session (see the module doc).

    Examples
    --------
    >>> from repro.live.figure import network_tables
    >>> from repro.live.record import example_recording
    >>> tables = network_tables(example_recording(duration_s=1.0))
    >>> tables["streams"][["stream", "rate_hz", "recorded"]].head(3)
               stream  rate_hz  recorded
    0       repro-emg   1500.0         1
    1  repro-skeleton     30.0         1
    2      repro-push    200.0         0
    """
    from repro.live.analysis import session_metrics  # noqa: PLC0415

    rows = []
    for key, consumers in CONSUMERS.items():
        s = STREAMS[key]
        rows.append(
            {"stream": s.name, "type": s.type, "producer": s.producer, "consumers": " ".join(consumers),
             "rate_hz": s.rate_hz, "channels": s.n_channels, "recorded": int(key in recording.streams)}
        )  # fmt: skip
    m = session_metrics(recording)
    timing = []
    for key in ("latency_emg_ms", "latency_skeleton_ms", "arrival_emg_ms", "arrival_skeleton_ms"):
        q = m.get(key) or {}
        timing.append({"quantity": key, "p50": q.get("p50"), "p99": q.get("p99"), "max": q.get("max")})
    for module, share in sorted(m["cpu_share"].items()):
        timing.append({"quantity": f"cpu_share_{module}", "p50": share})
    timing.append(
        {"quantity": "robot_overruns", "p50": float(m["robot_overruns"]), "max": float(m["robot_periods"])}
    )
    timing.append({"quantity": "dropped", "p50": float(sum(m["dropped"].values()))})
    return {"streams": pd.DataFrame(rows), "timing": pd.DataFrame(timing)}


def _box(ax, name: str, text: str) -> None:
    x, y = _POS[name]
    ax.text(x, y, text, ha="center", va="center", fontsize=9, zorder=3,
            bbox={"boxstyle": "round,pad=0.5", "fc": _COLOURS[name], "ec": "0.3"})  # fmt: skip


def _arrow(ax, a: str, b: str, label: str, bend: float = 0.0) -> None:
    (x0, y0), (x1, y1) = _POS[a], _POS[b]
    ax.annotate("", (x1, y1), (x0, y0), zorder=2,
                arrowprops={"arrowstyle": "-|>", "shrinkA": 32, "shrinkB": 32, "color": "0.25",
                            "connectionstyle": f"arc3,rad={bend}"})  # fmt: skip
    mx, my = (x0 + x1) / 2, (y0 + y1) / 2
    if abs(bend) > 0.5:  # the wide arcs between the person and the robot: label at their apex
        my = 1.2 if x0 > x1 else -0.2
    elif bend:
        my -= 0.06
    ax.text(
        mx,
        my,
        label,
        ha="center",
        va="center",
        fontsize=7,
        zorder=4,
        bbox={"fc": "white", "ec": "none", "alpha": 0.8},
    )


def _example_axes():
    from matplotlib.figure import Figure  # noqa: PLC0415

    return Figure().add_subplot()


@validate_params(
    {
        "ax": HasAttributes("text", "annotate", what="a matplotlib Axes", example=_example_axes),
        "tables": Instance(dict, example=lambda: network_tables(example_recording(1.0))),
    }
)
def plot_network(ax, tables: dict) -> None:
    """Fig. 2 from :func:`network_tables`: modules as boxes, streams as arrows labelled with name,
    rate and channels; the measured latencies into the arbitration module in a corner.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.live.figure import network_tables, plot_network
    >>> from repro.live.record import example_recording
    >>> ax = Figure(figsize=(8, 4)).add_subplot()
    >>> plot_network(ax, network_tables(example_recording(duration_s=1.0)))
    >>> len(ax.texts) > 10  # 5 modules, 8 stream labels, the measurements
    True
    """
    missing = sorted({"streams", "timing"} - set(tables))
    if missing:
        raise ValueError(
            f"plot_network: tables lacks {missing}; it must be what network_tables returns (streams, timing)"
        )
    streams = tables["streams"].set_index("stream")
    t = tables["timing"].set_index("quantity")
    cpu = {q.removeprefix("cpu_share_"): v for q, v in t["p50"].items() if str(q).startswith("cpu_share_")}
    names = {
        "source": "simulated person\n(EMG + skeleton)",
        "fatigue": "fatigue module",
        "manipulability": "manipulability module",
        "arbitration": "arbitration module\n(FSM, 200 Hz)",
        "robot": "robot module\n(iiwa, impedance)",
    }
    for name, label in names.items():
        share = cpu.get(name)
        _box(ax, name, label + (f"\nCPU {100 * share:.0f} %" if share == share and share is not None else ""))
    bends = {("arbitration", "source"): 0.12, ("source", "robot"): 0.62, ("robot", "source"): 0.62}
    for key, consumers in CONSUMERS.items():
        s = STREAMS[key]
        info = streams.loc[s.name]
        for consumer in consumers:
            label = f"{s.name}\n{info['rate_hz']:g} Hz, {int(info['channels'])} ch"
            _arrow(ax, s.producer, consumer, label, bends.get((s.producer, consumer), 0.0))
    lines = []
    for key, what in (("latency_emg_ms", "EMG sample"), ("latency_skeleton_ms", "skeleton frame")):
        if key in t.index and t.loc[key, "p50"] == t.loc[key, "p50"]:
            r = t.loc[key]
            lines.append(f"{what} -> a(t): p50 {r['p50']:.1f}, p99 {r['p99']:.1f}, max {r['max']:.1f} ms")
    ax.text(
        0.01,
        0.01,
        "measured (this run):\n" + "\n".join(lines),
        transform=ax.transAxes,
        fontsize=8,
        va="bottom",
    )
    ax.set_xlim(-0.08, 1.08)
    ax.set_ylim(-0.3, 1.3)
    ax.axis("off")
