"""The live system's Lab Streaming Layer streams: names, types, rates, channels; LSL confinement.

Every stream of a live session is described once here (:data:`STREAMS`); outlets are made from
these specs (:func:`make_outlet`) and every inlet checks what it resolved against them
(:func:`check_stream`), so a stream with the wrong channel count, rate or format is refused with a
message naming it.

Confinement: every process a session starts reads the LSL configuration that
:func:`write_lsl_config` writes (passed through the ``LSLAPICFG`` environment variable):
``ResolveScope = machine`` (discovery packets stay on this host), ``ListenAddress = 127.0.0.1``
(the multicast listener), IPv6 off, and a ``SessionID`` of its own, so two sessions on one machine
(or a session and a lab's other LSL apps) never see each other's streams.  liblsl still binds its
data ports (TCP and UDP from 16572 on) on every interface: the tests therefore run their sessions
in a network namespace of their own (``unshare -n``), and the README says how to firewall them.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass
from pathlib import Path

from repro._constraints import Boolean, Interval, validate_params

__all__ = [
    "StreamSpec",
    "STREAMS",
    "STATE_NAMES",
    "write_lsl_config",
    "lsl_environment",
    "make_outlet",
    "resolve",
    "check_stream",
    "connect",
    "Ticker",
    "realtime",
]


@dataclass(frozen=True)
class StreamSpec:
    """One stream of the live system.

    ``name`` (LSL name), ``type`` (LSL content type), ``rate_hz`` (nominal rate; 0 = irregular),
    ``channels`` (labels), ``units`` (one per channel), ``fmt`` (LSL channel format),
    ``producer`` (the module that publishes it) and ``what`` (one line for the docs).
    """

    name: str
    type: str
    rate_hz: float
    channels: tuple
    units: tuple
    fmt: str
    producer: str
    what: str

    @property
    def n_channels(self) -> int:
        return len(self.channels)


_JOINTS = ("shoulder_right", "elbow_right", "wrist_right", "shoulder_left")

#: The FSM's state names in the order of the arbitration stream's ``state`` code.
STATE_NAMES = (
    "initial",
    "maximum assistance",
    "robot-dominated",
    "intermediate (single metric)",
    "human-dominated",
    "minimum assistance",
)

#: key -> :class:`StreamSpec` of every stream a live session opens.
STREAMS = {
    "emg": StreamSpec(
        "repro-emg",
        "EMG",
        1500.0,
        ("emg",),
        ("mV",),
        "double64",
        "source",
        "raw EMG of the muscle the fatigue model watches (Delsys Trigno in the paper)",
    ),
    "skeleton": StreamSpec(
        "repro-skeleton",
        "MoCap",
        30.0,
        tuple(f"{j}_{c}" for j in _JOINTS for c in "xyz"),
        ("m",) * 12,
        "double64",
        "source",
        "Kinect-frame joint positions (Kinect V2 in the paper); NaN = dropout",
    ),
    "push": StreamSpec(
        "repro-push",
        "Force",
        200.0,
        ("push",),
        ("N",),
        "double64",
        "source",
        "the simulated person's downward push on the tool (simulation only: a real person pushes)",
    ),
    "fatigue": StreamSpec(
        "repro-fatigue",
        "Fatigue",
        30.0,
        ("f", "activation", "n"),
        ("1", "1", "count"),
        "double64",
        "fatigue",
        "fatigue V (Eq. 10) and activation (Eq. 11) after each 50-sample EMG block, stamped with "
        "the block's last EMG sample; n: blocks this module instance has processed (from 1 again "
        "after a restart)",
    ),
    "manipulability": StreamSpec(
        "repro-manipulability",
        "Manipulability",
        30.0,
        ("m", "m_norm", "m_raw", "held", "n"),
        ("1", "1", "rad/m", "1", "count"),
        "double64",
        "manipulability",
        "moving-average m (what the FSM reads), the frame's normalised and raw value, dropout held; "
        "stamped with the skeleton frame; n: frames this module instance has processed",
    ),
    "arbitration": StreamSpec(
        "repro-arbitration",
        "Arbitration",
        200.0,
        ("a", "level", "state", "m", "f", "m_measured", "f_measured", "emg_t", "skeleton_t"),
        ("1", "1", "code", "1", "1", "0/1", "0/1", "s", "s"),
        "double64",
        "arbitration",
        "a(t), the state's level and code (STATE_NAMES), the m and f it used (NaN: not measured), "
        "and the LSL timestamps of the EMG block and skeleton frame they came from",
    ),
    "robot": StreamSpec(
        "repro-robot",
        "Robot",
        200.0,
        ("force", "robot_force", "tip_x", "tip_y", "tip_z", "a", "overruns"),
        ("N", "N", "m", "m", "m", "1", "count"),
        "double64",
        "robot",
        "load cell (tool-table contact), the robot's calculated share k_z d a, tool tip position, "
        "the a it used, control periods overrun so far",
    ),
    "events": StreamSpec(
        "repro-events",
        "Markers",
        0.0,
        ("event",),
        ("text",),
        "string",
        "arbitration",
        "what the arbitration module says: a metric lost or back, state changes",
    ),
    "prompt": StreamSpec(
        "repro-prompt",
        "Markers",
        0.0,
        ("prompt",),
        ("text",),
        "string",
        "calibrate",
        "the calibration exercise's instructions (the synthetic person follows them)",
    ),
}


def write_lsl_config(directory, session_id: str, *, log_level: int = -3) -> Path:
    """Write the session's ``lsl_api.cfg`` into ``directory``; returns its path.

    ``ResolveScope = machine``, ``ListenAddress = 127.0.0.1``, IPv6 off, ``KnownPeers`` the
    loopback address only and ``SessionID = session_id`` (streams of other sessions are invisible).
    ``log_level``: liblsl's log verbosity (-3: fatal errors only; liblsl logs every closed
    connection as an error otherwise).
    """
    if not isinstance(session_id, str) or not session_id.replace("-", "").isalnum():
        raise ValueError(f"session_id must be letters, digits and '-', got {session_id!r}")
    path = Path(directory) / "lsl_api.cfg"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(
        "; written by repro.live: this session's streams stay on this machine\n"
        "[ports]\nIPv6 = disable\n"
        "[multicast]\nResolveScope = machine\nListenAddress = 127.0.0.1\n"
        f"[lab]\nKnownPeers = {{127.0.0.1}}\nSessionID = {session_id}\n"
        f"[log]\nlevel = {int(log_level)}\n"
    )
    return path


def lsl_environment(config_path) -> dict:
    """A copy of ``os.environ`` with ``LSLAPICFG`` pointing at ``config_path``."""
    return {**os.environ, "LSLAPICFG": str(Path(config_path).resolve())}


def _require_config() -> None:
    """liblsl reads its configuration once, when first loaded: refuse to run unconfined."""
    cfg = os.environ.get("LSLAPICFG")
    if not cfg or not Path(cfg).is_file():
        raise RuntimeError(
            "LSLAPICFG does not name an LSL configuration: live modules run only with the "
            "session's machine-scoped configuration (repro.live.streams.write_lsl_config)"
        )


def make_outlet(key: str, source_id: str, chunk_size: int = 0):
    """A :class:`pylsl.StreamOutlet` for ``STREAMS[key]`` with its channel labels and units."""
    _require_config()
    import pylsl  # noqa: PLC0415

    spec = STREAMS[key]
    info = pylsl.StreamInfo(spec.name, spec.type, spec.n_channels, spec.rate_hz, spec.fmt, source_id)
    channels = info.desc().append_child("channels")
    for label, unit in zip(spec.channels, spec.units):
        ch = channels.append_child("channel")
        ch.append_child_value("label", label)
        ch.append_child_value("unit", unit)
    info.desc().append_child_value("producer", f"repro.live {spec.producer}")
    return pylsl.StreamOutlet(info, chunk_size=chunk_size, max_buffered=60)


def resolve(name: str, timeout_s: float):
    """The ``pylsl.StreamInfo`` of the stream called ``name``; ValueError after ``timeout_s``."""
    _require_config()
    import pylsl  # noqa: PLC0415

    found = pylsl.resolve_byprop("name", name, minimum=1, timeout=timeout_s)
    if not found:
        raise ValueError(f"stream {name!r} not found within {timeout_s:g} s")
    return found[0]


def check_stream(key: str, n_channels: int, rate_hz: float, fmt: str) -> None:
    """Refuse a resolved stream that does not match ``STREAMS[key]`` (ValueError naming it)."""
    spec = STREAMS[key]
    problems = []
    if n_channels != spec.n_channels:
        problems.append(f"{n_channels} channel(s) instead of {spec.n_channels} ({', '.join(spec.channels)})")
    if not math.isclose(rate_hz, spec.rate_hz, rel_tol=1e-9, abs_tol=1e-9):
        problems.append(f"a nominal rate of {rate_hz:g} Hz instead of {spec.rate_hz:g} Hz")
    if fmt != spec.fmt:
        problems.append(f"channel format {fmt} instead of {spec.fmt}")
    if problems:
        raise ValueError(f"stream {spec.name!r} refused: it has {'; '.join(problems)}")


_FORMATS = {1: "float32", 2: "double64", 3: "string", 4: "int32", 5: "int16", 6: "int8", 7: "int64"}


def connect(key: str, timeout_s: float = 30.0, max_buflen_s: int = 30):
    """Resolve ``STREAMS[key]``, check it (:func:`check_stream`) and open a recovering inlet."""
    import pylsl  # noqa: PLC0415

    info = resolve(STREAMS[key].name, timeout_s)
    check_stream(key, info.channel_count(), info.nominal_srate(), _FORMATS.get(info.channel_format(), "?"))
    inlet = pylsl.StreamInlet(info, max_buflen=max_buflen_s, recover=True)
    inlet.open_stream(timeout=timeout_s)
    return inlet


class Ticker:
    """A real-time clock for a loop at ``rate_hz``: :meth:`wait` sleeps until the next period.

    A period whose work ends after the next period should have started counts as an ``overrun``
    (the next period then starts at once, to catch up); when the loop is more than ``max_behind``
    periods late (a stalled process) the missed periods are ``skipped`` instead of being run in a
    burst.  ``tick`` is the index of the current period since :meth:`start`.
    """

    def __init__(self, rate_hz: float, max_behind: int = 10):
        self.period = 1.0 / float(rate_hz)
        self.max_behind = int(max_behind)
        self.t0 = 0.0
        self.tick = 0
        self.overruns = 0
        self.skipped = 0

    def start(self, t0: float | None = None) -> float:
        """Start the clock now (or at ``t0``, perf_counter seconds); returns t0."""
        self.t0 = time.perf_counter() if t0 is None else float(t0)
        self.tick = 0
        return self.t0

    def wait(self, early=None) -> int:
        """Sleep until the next period; returns its index.

        ``early`` (a :class:`threading.Event`): the next period may start before its time, as
        soon as ``early`` is set, but not before the current period's own scheduled time (its
        window opens when the current one was due), so a period never runs more than one period
        ahead of the clock and the rate stays exact.
        """
        now = time.perf_counter()
        nxt = self.t0 + (self.tick + 1) * self.period
        if now > nxt:
            self.overruns += 1
            behind = int((now - self.t0) / self.period) - self.tick - 1
            if behind > self.max_behind:
                self.skipped += behind
                self.tick += behind
        elif early is None:
            time.sleep(nxt - now)
        else:
            opens = nxt - self.period
            if now < opens:
                time.sleep(opens - now)
            early.wait(max(0.0, nxt - time.perf_counter()))
        self.tick += 1
        return self.tick


@validate_params({"priority": [Interval(int, 1, 99), None], "heap": Boolean()})
def realtime(priority: int | None, *, heap: bool = True) -> str:
    """Prepare this process for its real-time loop; returns what was done (one line).

    The heap built so far leaves the garbage collector's scans (:func:`gc.freeze`), the kernel's
    timer slack drops from 50 us to 1 us (``prctl(PR_SET_TIMERSLACK)``, Linux), and with
    ``priority`` (1-99) every thread of the process (liblsl's included) gets the ``SCHED_FIFO``
    real-time policy at that priority, which needs root or ``CAP_SYS_NICE`` (refused: said, and
    the process runs on at normal priority).  A FIFO thread that sleeps most of the time, as the
    modules do, preempts the machine's other work when it wakes, so its latency stops depending
    on the load; the kernel caps real-time threads at 95 % of each core
    (``kernel.sched_rt_runtime_us``).  ``heap=False``: the scheduling policy only (the threads
    started since a first call, e.g. liblsl's for connections made after it).
    """
    import ctypes  # noqa: PLC0415
    import gc  # noqa: PLC0415

    done = []
    if heap:
        gc.collect()
        gc.freeze()
        done.append("gc frozen")
        try:
            if ctypes.CDLL(None).prctl(29, 1000, 0, 0, 0) == 0:  # PR_SET_TIMERSLACK, 1000 ns
                done.append("timer slack 1 us")
        except (OSError, AttributeError):
            pass
    if priority is None:
        return ", ".join(done)
    if not 1 <= int(priority) <= 99:
        raise ValueError(f"realtime priority must be 1-99, got {priority!r}")
    try:
        param = os.sched_param(int(priority))
        for tid in os.listdir("/proc/self/task"):
            os.sched_setscheduler(int(tid), os.SCHED_FIFO, param)
        done.append(f"SCHED_FIFO priority {int(priority)}")
    except (OSError, AttributeError) as exc:
        done.append(f"SCHED_FIFO refused ({exc.strerror if isinstance(exc, OSError) else exc})")
    return ", ".join(done)
