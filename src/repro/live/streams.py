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
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from repro import limits
from repro._constraints import (
    DURATION_S,
    PATH,
    RATE_HZ,
    Boolean,
    HasAttributes,
    Instance,
    Interval,
    Options,
    _shown,
    check_declared,
    check_value,
    declare_params,
    validate_params,
    validated_fields,
)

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


#: LSL channel formats (pylsl's names).
FORMATS = ("float32", "double64", "string", "int32", "int16", "int8", "int64")

#: An LSL stream's nominal rate, Hz (0: irregular, a marker stream).
_NOMINAL_HZ = Interval(float, 0.0, limits.MAX_RATE_HZ)
#: Channel labels or their units (a tuple of text; :class:`StreamSpec` checks one unit per label).
_LABELS = Instance(tuple, example=lambda: ("emg",))


@validated_fields(
    {
        "name": Instance(str),
        "type": Instance(str),
        "rate_hz": _NOMINAL_HZ,
        "channels": _LABELS,
        "units": _LABELS,
        "fmt": Options(FORMATS),
        "producer": Instance(str),
        "what": Instance(str),
    }
)
@dataclass(frozen=True)
class StreamSpec:
    """One stream of the live system.

    ``name`` (LSL name), ``type`` (LSL content type), ``rate_hz`` (nominal rate; 0 = irregular),
    ``channels`` (labels), ``units`` (one per channel), ``fmt`` (LSL channel format, one of
    :data:`FORMATS`), ``producer`` (the module that publishes it) and ``what`` (one line for the
    docs).  Checked on construction: one unit per channel, at most
    :data:`repro.limits.MAX_CHANNELS` of them.

    Examples
    --------
    >>> from repro.live.streams import STREAMS, StreamSpec
    >>> STREAMS["skeleton"].n_channels, STREAMS["skeleton"].rate_hz
    (12, 30.0)
    >>> StreamSpec("my-emg", "EMG", 2000.0, ("emg",), ("mV",), "double64", "source", "my EMG").name
    'my-emg'
    >>> StreamSpec("my-emg", "EMG", 2000.0, ("emg",), (), "double64", "source", "my EMG")
    Traceback (most recent call last):
    ...
    ValueError: StreamSpec: units=() is not allowed; it must be one unit per channel (1: ('emg',))
    """

    name: str
    type: str
    rate_hz: float
    channels: tuple
    units: tuple
    fmt: str
    producer: str
    what: str

    def __post_init__(self):
        if not 1 <= len(self.channels) <= limits.MAX_CHANNELS:
            raise ValueError(
                f"StreamSpec: channels={_shown(self.channels)} is not allowed; it must be 1 to "
                f"{limits.MAX_CHANNELS} labels (repro.limits)"
            )
        if len(self.units) != len(self.channels):
            raise ValueError(
                f"StreamSpec: units={_shown(self.units)} is not allowed; it must be one unit per channel "
                f"({len(self.channels)}: {_shown(self.channels)})"
            )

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


#: The key of a stream of :data:`STREAMS`.
STREAM_KEY = Options(tuple(STREAMS))
#: A wait for a stream (resolving, opening an inlet), s.
TIMEOUT_S = DURATION_S
#: A ``SCHED_FIFO`` real-time priority (Linux: 1-99).
PRIORITY = Interval(int, 1, 99)

#: The settings the supervisor gives every module (:func:`repro.live.session.module_plan`):
#: ``session`` (source-id prefix), ``timeout_s``, ``stats_dir``, ``instance`` and ``realtime``.
COMMON_SETTINGS = {
    "session": Instance(str),
    "timeout_s": TIMEOUT_S,
    "stats_dir": PATH,
    "instance": Instance(str),
    "realtime": [PRIORITY, None],
}


def check_settings(owner: str, config, own: Mapping, *, required=(), passed=()) -> None:
    """Check a module's configuration mapping once, when the module is built (never per sample).

    Every key must be known: one of ``own`` (key -> declared constraints, checked here), of
    ``passed`` (handed on to a library object, whose own declaration checks it) or of
    :data:`COMMON_SETTINGS`; the keys ``required`` must be present.  Messages name the entry,
    ``<owner>: config['<key>']=<value> is not allowed; it must be <what>``.
    """
    declared = {**COMMON_SETTINGS, **own}
    unknown = sorted(k for k in config if k not in declared and k not in passed)
    if unknown:
        known = ", ".join(sorted([*declared, *passed]))
        raise ValueError(f"{owner}: config has unknown key(s) {unknown}; known: {known}")
    missing = [k for k in required if k not in config]
    if missing:
        raise ValueError(f"{owner}: config lacks the required key(s) {missing}")
    for key, value in config.items():
        if key in declared:
            check_value(owner, f"config[{key!r}]", value, declared[key], config)


@validate_params({"directory": PATH, "session_id": Instance(str), "log_level": Interval(int, -9, 9)})
def write_lsl_config(directory, session_id: str, *, log_level: int = -3) -> Path:
    """Write the session's ``lsl_api.cfg`` into ``directory``; returns its path.

    ``ResolveScope = machine``, ``ListenAddress = 127.0.0.1``, IPv6 off, ``KnownPeers`` the
    loopback address only and ``SessionID = session_id`` (letters, digits and '-'; streams of
    other sessions are invisible).  ``log_level``: liblsl's log verbosity (-9 to 9; -3: fatal
    errors only; liblsl logs every closed connection as an error otherwise).

    Examples
    --------
    >>> import tempfile
    >>> from repro.live.streams import write_lsl_config
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     text = write_lsl_config(tmp, "repro-abc123").read_text()
    >>> "ResolveScope = machine" in text and "SessionID = repro-abc123" in text
    True
    >>> write_lsl_config(".", "bad id; rm")
    Traceback (most recent call last):
    ...
    ValueError: write_lsl_config: session_id='bad id; rm' is not allowed; it must be letters, digits and '-'
    """
    if not session_id.replace("-", "").isalnum():
        raise ValueError(
            f"write_lsl_config: session_id={_shown(session_id)} is not allowed; it must be letters, digits and '-'"
        )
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


@validate_params({"config_path": PATH})
def lsl_environment(config_path) -> dict:
    """A copy of ``os.environ`` with ``LSLAPICFG`` pointing at ``config_path``.

    Examples
    --------
    >>> from repro.live.streams import lsl_environment
    >>> lsl_environment("/tmp/session/lsl_api.cfg")["LSLAPICFG"]
    '/tmp/session/lsl_api.cfg'
    """
    return {**os.environ, "LSLAPICFG": str(Path(config_path).resolve())}


def _require_config() -> None:
    """liblsl reads its configuration once, when first loaded: refuse to run unconfined."""
    cfg = os.environ.get("LSLAPICFG")
    if not cfg or not Path(cfg).is_file():
        raise RuntimeError(
            "LSLAPICFG does not name an LSL configuration: live modules run only with the "
            "session's machine-scoped configuration (repro.live.streams.write_lsl_config)"
        )


@validate_params(
    {"key": STREAM_KEY, "source_id": Instance(str), "chunk_size": Interval(int, 0, limits.MAX_SAMPLES)}
)
def make_outlet(key: str, source_id: str, chunk_size: int = 0):
    """A :class:`pylsl.StreamOutlet` for ``STREAMS[key]`` with its channel labels and units.

    Runs only under a session's LSL configuration (``LSLAPICFG``: :func:`write_lsl_config`);
    ``chunk_size``: samples per network chunk (0: the sender's chunks).

    Examples
    --------
    >>> from repro.live.streams import make_outlet
    >>> outlet = make_outlet("fatigue", "my-session-fatigue")  # doctest: +SKIP
    >>> outlet.push_sample([0.1, 0.3, 1.0])  # doctest: +SKIP
    """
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


@validate_params({"name": Instance(str), "timeout_s": TIMEOUT_S})
def resolve(name: str, timeout_s: float):
    """The ``pylsl.StreamInfo`` of the stream called ``name``; ValueError after ``timeout_s``.

    Examples
    --------
    >>> from repro.live.streams import resolve
    >>> resolve("repro-emg", 5.0).nominal_srate()  # doctest: +SKIP
    1500.0
    """
    _require_config()
    import pylsl  # noqa: PLC0415

    found = pylsl.resolve_byprop("name", name, minimum=1, timeout=timeout_s)
    if not found:
        raise ValueError(f"stream {name!r} not found within {timeout_s:g} s")
    return found[0]


@validate_params(
    {
        "key": STREAM_KEY,
        "n_channels": Interval(int, 0, limits.MAX_CHANNELS),
        "rate_hz": _NOMINAL_HZ,
        "fmt": Instance(str),
    }
)
def check_stream(key: str, n_channels: int, rate_hz: float, fmt: str) -> None:
    """Refuse a resolved stream that does not match ``STREAMS[key]`` (ValueError naming it).

    Examples
    --------
    >>> from repro.live.streams import check_stream
    >>> check_stream("emg", 1, 1500.0, "double64")
    >>> check_stream("skeleton", 3, 30.0, "double64")
    Traceback (most recent call last):
    ...
    ValueError: stream 'repro-skeleton' refused: it has 3 channel(s) instead of 12 (shoulder_right_x, ...
    """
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


_FORMATS = dict(enumerate(FORMATS, start=1))  # pylsl's channel-format codes


@validate_params(
    {
        "key": STREAM_KEY,
        "timeout_s": TIMEOUT_S,
        "max_buflen_s": Interval(int, 1, int(limits.MAX_DURATION_S)),
    }
)
def connect(key: str, timeout_s: float = 30.0, max_buflen_s: int = 30):
    """Resolve ``STREAMS[key]``, check it (:func:`check_stream`) and open a recovering inlet
    that buffers up to ``max_buflen_s`` s of samples.

    Examples
    --------
    >>> from repro.live.streams import connect
    >>> inlet = connect("arbitration", timeout_s=10.0)  # doctest: +SKIP
    >>> sample, stamp = inlet.pull_sample(timeout=1.0)  # doctest: +SKIP
    """
    import pylsl  # noqa: PLC0415

    info = resolve(STREAMS[key].name, timeout_s)
    check_stream(key, info.channel_count(), info.nominal_srate(), _FORMATS.get(info.channel_format(), "?"))
    inlet = pylsl.StreamInlet(info, max_buflen=max_buflen_s, recover=True)
    inlet.open_stream(timeout=timeout_s)
    return inlet


#: The event a module's loop runs until (the worker sets it on SIGTERM / SIGINT).
STOP = HasAttributes("is_set", "wait", what="an event (threading.Event)", example=threading.Event)


def check_stop(run, stop) -> None:
    """Refuse a ``stop`` that is not an event before a module's loop starts (declared :data:`STOP`).

    Examples
    --------
    >>> import threading
    >>> from repro.live.streams import Ticker, check_stop
    >>> check_stop(Ticker.wait, threading.Event())  # an event: nothing to say
    """
    if not isinstance(stop, threading.Event):
        check_declared(run, stop=stop)


class Ticker:
    """A real-time clock for a loop at ``rate_hz``: :meth:`wait` sleeps until the next period.

    A period whose work ends after the next period should have started counts as an ``overrun``
    (the next period then starts at once, to catch up); when the loop is more than ``max_behind``
    periods late (a stalled process) the missed periods are ``skipped`` instead of being run in a
    burst.  ``tick`` is the index of the current period since :meth:`start`.  The parameters are
    checked here, once: :meth:`wait` runs every period and checks nothing.  ``lead``: with an
    ``early`` event, how many periods ahead of the clock a period may run (see :meth:`wait`).

    Examples
    --------
    >>> from repro.live.streams import Ticker
    >>> ticker = Ticker(200.0)
    >>> ticker.period, ticker.overruns, ticker.lead
    (0.005, 0, 1)
    >>> Ticker(0.0)
    Traceback (most recent call last):
    ...
    ValueError: Ticker: rate_hz=0.0 is not allowed; it must be a finite real number in [1e-06, 1e+06]
    """

    @validate_params(
        {
            "rate_hz": RATE_HZ,
            "max_behind": Interval(int, 0, limits.MAX_STEPS),
            "lead": Interval(int, 1, 10),
        }
    )
    def __init__(self, rate_hz: float, max_behind: int = 10, lead: int = 1):
        self.period = 1.0 / float(rate_hz)
        self.max_behind = int(max_behind)
        self.lead = int(lead)
        self.t0 = 0.0
        self.tick = 0
        self.overruns = 0
        self.skipped = 0

    @validate_params({"t0": [Interval(float, 0.0, limits.MAX_MAGNITUDE), None]})
    def start(self, t0: float | None = None) -> float:
        """Start the clock now (or at ``t0``, perf_counter seconds); returns t0."""
        self.t0 = time.perf_counter() if t0 is None else float(t0)
        self.tick = 0
        return self.t0

    @declare_params({"early": [STOP, None]})
    def wait(self, early=None) -> int:
        """Sleep until the next period; returns its index.

        ``early`` (a :class:`threading.Event`): the next period may start before its time, as
        soon as ``early`` is set, but not more than ``lead`` periods ahead of the clock (with
        ``lead`` = 1 its window opens when the current period was due), so the rate stays exact:
        the periods only move within their windows.
        """
        if early is not None and type(early) is not threading.Event:
            check_declared(Ticker.wait, early=early)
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
            opens = nxt - self.lead * self.period
            if now < opens:
                time.sleep(opens - now)
            early.wait(max(0.0, nxt - time.perf_counter()))
        self.tick += 1
        return self.tick


@validate_params({"priority": [PRIORITY, None], "heap": Boolean()})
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

    Examples
    --------
    >>> from repro.live.streams import realtime
    >>> realtime(None, heap=False)  # neither: nothing to do
    ''
    >>> realtime(0)
    Traceback (most recent call last):
    ...
    ValueError: realtime: priority=0 is not allowed; it must be an int in [1, 99] or None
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
    try:
        param = os.sched_param(int(priority))
        for tid in os.listdir("/proc/self/task"):
            os.sched_setscheduler(int(tid), os.SCHED_FIFO, param)
        done.append(f"SCHED_FIFO priority {int(priority)}")
    except (OSError, AttributeError) as exc:
        done.append(f"SCHED_FIFO refused ({exc.strerror if isinstance(exc, OSError) else exc})")
    return ", ".join(done)
