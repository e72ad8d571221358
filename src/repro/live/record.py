"""Recording a live session (``--record DIR``) and reading it back.

The format (version 1), one folder per session:

* ``session.json``: ``format`` (``"repro-live-recording 1"``), ``started`` (UTC, ISO 8601),
  ``config`` (the session's configuration: source, experiment, seed, calibration, FSM),
  ``streams``: per stream key (:data:`repro.live.streams.STREAMS`) its LSL ``name``, ``type``,
  ``rate_hz``, ``channels``, ``units`` and ``file``; written when recording starts and again, with
  ``stopped`` and the sample ``counts``, when it ends.
* ``<key>.csv`` per stream: a header ``timestamp,<channel>,...`` then one row per sample: its LSL
  timestamp (s, the producer's clock: every module runs on this machine, so one clock) and its
  values, written with Python's shortest round-trip float format (the numbers read back exactly;
  NaN as ``nan``).  Text streams (``events``) are quoted CSV.
* ``stats/<module>.json``: what each module measured (CPU time, overruns, samples).

Rows are flushed every ``flush_s`` (0.25 s): a session stopped by Ctrl-C, or a recorder killed
outright, leaves every row written up to then; :func:`read_session` drops a last row cut short.
"""

from __future__ import annotations

import csv
import io
import json
import time
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pandas as pd

from repro import limits
from repro._constraints import (
    DURATION_S,
    PATH,
    SEED,
    Collection,
    Instance,
    Interval,
    declare_params,
    validate_params,
    validated_fields,
)
from repro.live.modules import pull_all
from repro.live.streams import STOP, STREAMS, check_settings, check_stop, connect

__all__ = ["Recorder", "LiveRecording", "read_session", "example_recording", "FORMAT"]

FORMAT = "repro-live-recording 1"


def _header(keys, config: dict) -> dict:
    streams = {}
    for key in keys:
        s = STREAMS[key]
        streams[key] = {
            "name": s.name,
            "type": s.type,
            "rate_hz": s.rate_hz,
            "channels": list(s.channels),
            "units": list(s.units),
            "file": f"{key}.csv",
        }
    return {
        "format": FORMAT,
        "started": datetime.now(UTC).isoformat(timespec="seconds"),
        "config": config,
        "streams": streams,
    }


class Recorder:
    """Writes every stream of ``keys`` to ``dir`` (configuration: ``dir``, ``keys``,
    ``session_config`` (stored in the header), ``flush_s``, ``timeout_s``; checked when the
    module is built).

    Examples
    --------
    >>> from repro.live.record import Recorder
    >>> recorder = Recorder({"session": "doc", "dir": "build/doc-rec", "keys": ["emg", "arbitration"]})
    >>> recorder.keys, recorder.flush_s
    (['emg', 'arbitration'], 0.25)
    >>> Recorder({"session": "doc", "keys": ["emg"]})
    Traceback (most recent call last):
    ...
    ValueError: Recorder: config lacks the required key(s) ['dir']
    """

    name = "recorder"

    @validate_params({"config": Instance(dict, example=lambda: {"dir": ".", "keys": ["emg"]})})
    def __init__(self, config: dict):
        own = {"dir": PATH, "keys": Collection(), "session_config": Instance(dict), "flush_s": DURATION_S}
        check_settings("Recorder", config, own, required=("dir", "keys"))
        self.config = config
        self.dir = Path(config["dir"])
        self.keys = [k for k in config["keys"] if k in STREAMS]
        self.flush_s = float(config.get("flush_s", 0.25))
        self.counts = dict.fromkeys(self.keys, 0)
        self.header = _header(self.keys, config.get("session_config", {}))

    def open(self) -> None:
        self.dir.mkdir(parents=True, exist_ok=True)
        self.files, self.writers = {}, {}
        for key in self.keys:
            f = open(self.dir / f"{key}.csv", "w", newline="")
            f.write(",".join(["timestamp", *STREAMS[key].channels]) + "\n")
            self.files[key] = f
            if STREAMS[key].fmt == "string":
                self.writers[key] = csv.writer(f, lineterminator="\n")
        self._write_header()

    def _write_header(self) -> None:
        tmp = self.dir / "session.json.tmp"
        tmp.write_text(json.dumps(self.header, indent=1) + "\n")
        tmp.replace(self.dir / "session.json")

    def connect(self) -> None:
        timeout = self.config.get("timeout_s", 30.0)
        self.inlets = {key: connect(key, timeout, max_buflen_s=60) for key in self.keys}

    @declare_params({"stop": STOP})
    def run(self, stop) -> None:
        check_stop(type(self).run, stop)
        last_flush = time.perf_counter()
        try:
            while not stop.is_set():
                got = self._drain()
                if time.perf_counter() - last_flush > self.flush_s:
                    self._flush()
                    last_flush = time.perf_counter()
                if not got:
                    time.sleep(0.005)
            time.sleep(0.05)
            self._drain()
        finally:
            self._close()

    def _drain(self) -> int:
        total = 0
        for key, inlet in self.inlets.items():
            samples, stamps = pull_all(inlet)
            if not samples:
                continue
            f = self.files[key]
            if key in self.writers:
                self.writers[key].writerows([repr(t), *s] for s, t in zip(samples, stamps))
            else:
                f.write("".join(",".join(map(repr, (t, *s))) + "\n" for s, t in zip(samples, stamps)))
            self.counts[key] += len(samples)
            total += len(samples)
        return total

    def _flush(self) -> None:
        for f in self.files.values():
            f.flush()

    def _close(self) -> None:
        for f in self.files.values():
            f.close()
        self.header["stopped"] = datetime.now(UTC).isoformat(timespec="seconds")
        self.header["counts"] = dict(self.counts)
        self._write_header()

    def stats(self) -> dict:
        return {"counts": dict(self.counts)}


@validated_fields(
    {
        "path": PATH,
        "header": Instance(dict, example=dict),
        "streams": Instance(dict, example=dict),
        "stats": Instance(dict, example=dict),
    }
)
@dataclass(frozen=True)
class LiveRecording:
    """A recorded session: ``path``, ``header`` (session.json) and ``streams`` (key -> DataFrame
    with ``timestamp`` and one column per channel) and ``stats`` (module -> its stats mapping).

    :func:`read_session` reads one from a folder; :func:`example_recording` makes a small one.

    Examples
    --------
    >>> from repro.live.record import example_recording
    >>> rec = example_recording(duration_s=1.0)
    >>> sorted(rec.streams), len(rec.streams["emg"]), rec.config["fatigue"]["mvc"]
    (['emg', 'skeleton'], 1500, 0.09)
    """

    path: Path
    header: dict
    streams: dict
    stats: dict

    @property
    def config(self) -> dict:
        return self.header.get("config", {})


def _read_csv(path: Path, channels: list) -> pd.DataFrame:
    text = path.read_text() if path.is_file() else ""
    if text and not text.endswith("\n"):  # a row cut short by a killed recorder
        text = text[: text.rfind("\n") + 1]
    cols = ["timestamp", *channels]
    if not text.strip():
        return pd.DataFrame(columns=cols)
    frame = pd.read_csv(io.StringIO(text))
    if list(frame.columns) != cols:
        raise ValueError(f"{path}: columns {list(frame.columns)} do not match session.json's {cols}")
    return frame


@validate_params({"path": PATH})
def read_session(path) -> LiveRecording:
    """Read a folder written by ``--record`` (see the module docstring for the format).

    Raises ValueError naming the folder when it is not a recording.

    Examples
    --------
    >>> import tempfile
    >>> from repro.live.record import read_session
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     read_session(tmp)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: ...: not a live recording (no session.json)
    >>> read_session("build/live").streams["arbitration"]["a"].max()  # doctest: +SKIP
    0.8
    """
    p = Path(path)
    head = p / "session.json"
    if not head.is_file():
        raise ValueError(f"{p}: not a live recording (no session.json)")
    try:
        header = json.loads(head.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{head}: not valid JSON ({exc})") from None
    if header.get("format") != FORMAT:
        raise ValueError(f"{head}: format {header.get('format')!r}, expected {FORMAT!r}")
    streams = {key: _read_csv(p / s["file"], s["channels"]) for key, s in header["streams"].items()}
    stats = {}
    for f in sorted((p / "stats").glob("*.json")):
        try:
            stats[f.stem] = json.loads(f.read_text())
        except json.JSONDecodeError:
            continue  # a module killed while writing its stats
    return LiveRecording(p, header, streams, stats)


@validate_params({"duration_s": Interval(float, 0.1, limits.MAX_DURATION_S), "seed": SEED})  # >= 3 frames
def example_recording(duration_s: float = 2.0, seed: int = 0) -> LiveRecording:
    """A small recording of the source streams only (no module ran): the simulated person of
    the ``multi_metric`` experiment (:func:`repro.live.source.person_streams`) holding 0.3 MVC
    while its arm moves through the experiment's poses, ``duration_s`` s of EMG (1500 Hz) and
    skeleton frames (30 Hz) from LSL time 1000 s, with the session configuration a live session
    stores (the fatigue calibration, FSM defaults).  :func:`repro.live.replay.replay` runs the
    offline chain on it; it is the examples' recording.

    Examples
    --------
    >>> from repro.live.record import example_recording
    >>> rec = example_recording(duration_s=1.0)
    >>> list(rec.streams["skeleton"].columns[:4])
    ['timestamp', 'shoulder_right_x', 'shoulder_right_y', 'shoulder_right_z']
    >>> len(rec.streams["skeleton"])
    30
    """
    from repro.experiments.closed_loop import experiment  # noqa: PLC0415
    from repro.live.source import person_streams  # noqa: PLC0415

    c = experiment("multi_metric")
    plan = person_streams(c, seed, duration_s)
    n_emg, n_frames = int(round(duration_s * 1500.0)), int(round(duration_s * 30.0))
    t0 = 1000.0
    emg = pd.DataFrame(
        {"timestamp": t0 + np.arange(n_emg) / 1500.0, "emg": plan["mvc"] * 0.3 * plan["carrier"][:n_emg]}
    )
    skeleton = pd.DataFrame(plan["frames"][:n_frames], columns=list(STREAMS["skeleton"].channels))
    skeleton.insert(0, "timestamp", t0 + np.arange(n_frames) / 30.0)
    fatigue = {"mvc": plan["mvc"], "t_end_s": plan["t_end_s"], "recovery_rate": c.recovery_rate}
    fatigue.update(
        activation_threshold=c.activation_threshold,
        use_manipulability=c.use_manipulability,
        use_fatigue=c.use_fatigue,
        muscle=c.muscle,
    )
    config = {"source": "example", "seed": seed, "fatigue": fatigue, "arbiter": {}, "stale_s": 0.5}
    header = _header(["emg", "skeleton"], config)
    return LiveRecording(Path("example"), header, {"emg": emg, "skeleton": skeleton}, {})
