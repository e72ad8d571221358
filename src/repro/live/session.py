"""A live session: start the modules as processes, supervise them, stop them, keep the recording.

:func:`run_session` writes the session's LSL configuration (:func:`repro.live.streams.write_lsl_config`)
and one configuration file per module into its folder, starts every module with
``python -m repro.live.worker`` (``LSLAPICFG`` set; the pids are kept), waits until each has
connected (``READY``), starts them together (``go``), and then watches them: a module that dies is
said on stderr and started again (``restart``; up to 3 times per module) while the others keep
running; a module that refuses its input (exit code 2: a malformed stream, bad configuration) ends
the session with that message.  At the end (``duration_s`` of source time, Ctrl-C, or an error)
it stops the source first, lets the pipeline drain, then the modules and last the recorder, each
by its pid (SIGTERM, then SIGKILL after 5 s).

Every session is recorded (:mod:`repro.live.record`) into ``record_dir``, or into a temporary
folder that is removed afterwards.
"""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path

from repro import limits
from repro._constraints import (
    DURATION_S,
    PATH,
    RATE_HZ,
    SEED,
    Boolean,
    Collection,
    Instance,
    Interval,
    Options,
    _shown,
    check_value,
    validate_params,
    validated_fields,
)
from repro.live.streams import PRIORITY, TIMEOUT_S, lsl_environment, write_lsl_config

__all__ = ["LiveConfig", "LiveResult", "run_session", "netns_command", "socket_table", "module_plan"]


#: The modules a session starts (the instance names of :func:`module_plan`).
MODULE_NAMES = ("source", "fatigue", "manipulability", "arbitration", "robot", "recorder", "views")
_FAULT = (
    Interval(float, 0.0, limits.MAX_DURATION_S),
    Options(("kill", "stop", "cont")),
    Options(MODULE_NAMES),
)


@validated_fields(
    {
        "source": Instance(str),
        "duration_s": DURATION_S,
        "record_dir": [Instance(str), None],
        "experiment": Instance(str),
        "seed": SEED,
        "calibration": [Instance(dict), None],
        "views": Boolean(),
        "views_port": Interval(int, 0, 65535),
        "stale_s": DURATION_S,
        "restart": Boolean(),
        "faults": Collection(),
        "arbiter": Instance(dict),
        "timeout_s": TIMEOUT_S,
        "realtime": [PRIORITY, None],
        "channel": [Instance(str), Interval(int, 0, limits.MAX_CHANNELS - 1), None],
        "fs": [RATE_HZ, None],
    }
)
@dataclass(frozen=True)
class LiveConfig:
    """What a live session runs.

    source : ``"synthetic"`` (the simulated person), the folder of a recorded session or a
        recording file (LabRecorder XDF, MYO text, CSV, ...: :func:`repro.live.source.replay_streams`),
        replayed at its pace, or ``"lsl"``: no source process, the modules read ``repro-emg`` /
        ``repro-skeleton`` outlets of the user's own (real sensors), with this session's
        ``LSLAPICFG`` (written to its folder; the session waits ``timeout_s`` for them).
    duration_s : source time to run, s.
    record_dir : where the recording is kept (None: a temporary folder, removed at the end).
    experiment, seed : the synthetic person's experiment (:data:`repro.experiments.closed_loop.EXPERIMENTS`)
        and seed.
    calibration : mapping with ``mvc`` (mV) and ``t_end_s`` (s) for the fatigue model (what
        ``repro calibrate`` writes); None: the muscle's preset.
    views : start the live views (:mod:`repro.live.views`) on ``views_port`` (0: any free port).
    stale_s : a metric not heard of for this long is "not measured".
    restart : restart a module that dies.
    faults : ((t_s, action, module), ...) with action ``kill`` / ``stop`` / ``cont``: signals sent
        to a module's pid ``t_s`` s after the start (demonstrations and tests of the fault handling).
    arbiter : keyword arguments of :class:`repro.arbitration.Arbiter`.
    timeout_s : how long a module waits for the streams it reads.
    channel, fs : a replayed file's EMG channel (name or index; needed when it has several) and
        a CSV's sampling rate.
    realtime : None, or a ``SCHED_FIFO`` priority (1-99) for the source and the fatigue,
        manipulability and arbitration modules, one less for the robot (not the recorder or the
        views): their latency then no longer depends on the machine's other load
        (:func:`repro.live.streams.realtime`; needs root or ``CAP_SYS_NICE``).

    Every field is checked on construction, and so are the experiment's name, the calibration's
    ``mvc`` / ``t_end_s``, each fault and the FSM's keyword arguments (an :class:`Arbiter
    <repro.arbitration.Arbiter>` is built from them), so a bad configuration is refused before
    any process starts.

    Examples
    --------
    >>> from repro.live.session import LiveConfig
    >>> cfg = LiveConfig(duration_s=20.0, record_dir="build/live", faults=((3.0, "kill", "robot"),))
    >>> cfg.source, cfg.experiment, cfg.stale_s
    ('synthetic', 'multi_metric', 0.5)
    >>> LiveConfig(duration_s=0.0)
    Traceback (most recent call last):
    ...
    ValueError: LiveConfig: duration_s=0.0 is not allowed; it must be a finite real number in (0, 3600]
    >>> LiveConfig(faults=((3.0, "kill", "printer"),))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: LiveConfig: faults[0] module='printer' is not allowed; it must be one of 'source', ...
    """

    source: str = "synthetic"
    duration_s: float = 60.0
    record_dir: str | None = None
    experiment: str = "multi_metric"
    seed: int = 0
    calibration: dict | None = None
    views: bool = False
    views_port: int = 0
    stale_s: float = 0.5
    restart: bool = True
    faults: tuple = ()
    arbiter: dict = field(default_factory=dict)
    timeout_s: float = 30.0
    realtime: int | None = None
    channel: str | int | None = None
    fs: float | None = None

    def __post_init__(self):
        from repro.arbitration import Arbiter  # noqa: PLC0415
        from repro.experiments.closed_loop import EXPERIMENTS  # noqa: PLC0415

        check_value("LiveConfig", "experiment", self.experiment, Options(tuple(EXPERIMENTS)))
        for key, declared in (("mvc", Interval(float, 0.0, limits.MAX_MAGNITUDE, closed="neither")),
                              ("t_end_s", DURATION_S)):  # fmt: skip
            if self.calibration and key in self.calibration:
                check_value("LiveConfig", f"calibration[{key!r}]", self.calibration[key], declared)
        faults = list(self.faults)
        if len(faults) > limits.MAX_TRIALS:
            raise ValueError(f"LiveConfig: faults holds {len(faults)} faults, more than {limits.MAX_TRIALS}")
        for i, fault in enumerate(faults):
            if not isinstance(fault, (tuple, list)) or len(fault) != 3:
                raise ValueError(
                    f"LiveConfig: faults[{i}]={_shown(fault)} is not allowed; it must be (t_s, action, module)"
                )
            for what, value, declared in zip(("t_s", "action", "module"), fault, _FAULT):
                check_value("LiveConfig", f"faults[{i}] {what}", value, declared)
        try:
            Arbiter(rate_hz=200.0, **self.arbiter)
        except (TypeError, ValueError) as exc:
            raise type(exc)(f"LiveConfig: arbiter={_shown(self.arbiter)} is not allowed: {exc}") from None


#: the processes on the path from a sensor sample to the robot (``LiveConfig.realtime``).
REALTIME_MODULES = ("source", "fatigue", "manipulability", "arbitration", "robot")


@dataclass
class LiveResult:
    """What a session left: ``path`` (the recording, None if it was temporary), ``recording``
    (:class:`repro.live.record.LiveRecording`, read before a temporary folder is removed),
    ``pids`` (module -> every pid it had), ``restarts``, ``exit_codes``, ``views_url``,
    ``sockets`` (the socket table while the modules ran: :func:`socket_table`) and
    ``interfaces`` (the network interfaces the session could see).

    Examples
    --------
    >>> import dataclasses
    >>> from repro.live.session import LiveResult
    >>> [f.name for f in dataclasses.fields(LiveResult)][:4]
    ['path', 'recording', 'pids', 'restarts']
    >>> result = run_session(LiveConfig(duration_s=15.0))  # doctest: +SKIP
    >>> result.path is None, result.interfaces  # a temporary recording, in a network namespace  # doctest: +SKIP
    (True, ['lo'])
    """

    path: Path | None
    recording: object
    pids: dict
    restarts: dict
    exit_codes: dict
    views_url: str | None
    sockets: list
    interfaces: list


def _experiment_of(cfg: LiveConfig, provided: tuple) -> dict:
    """The fatigue calibration and metric flags of the session: the experiment's, or a recorded
    session's own when it is replayed; ``calibration`` overrides MVC / T_end; a metric whose raw
    stream the source does not provide (``provided``) is not used."""
    from repro.experiments.closed_loop import experiment  # noqa: PLC0415
    from repro.synthetic.human import muscle_preset  # noqa: PLC0415

    c = experiment(cfg.experiment)
    out = {"use_manipulability": c.use_manipulability, "use_fatigue": c.use_fatigue, "muscle": c.muscle}
    if c.muscle is not None:
        preset = muscle_preset(c.muscle)
        out.update(
            mvc=c.mvc or preset.mvc, t_end_s=c.t_end_s or preset.t_end_s, recovery_rate=c.recovery_rate
        )
        out["activation_threshold"] = c.activation_threshold
    header = Path(cfg.source) / "session.json"
    if cfg.source not in ("synthetic", "lsl") and header.is_file():
        recorded = json.loads(header.read_text()).get("config", {}).get("fatigue", {})
        if "threshold" in recorded:  # recordings made before the rename
            recorded["activation_threshold"] = recorded.pop("threshold")
        out.update(recorded)
    if cfg.calibration:
        out.update({k: float(cfg.calibration[k]) for k in ("mvc", "t_end_s") if k in cfg.calibration})
    out["use_manipulability"] = bool(out["use_manipulability"]) and "skeleton" in provided
    out["use_fatigue"] = bool(out["use_fatigue"]) and "emg" in provided
    return out


def _source_plan(cfg: LiveConfig) -> tuple:
    """(the source's plan entry or None, the raw streams it provides)."""
    if cfg.source == "synthetic":
        from repro.experiments.closed_loop import experiment  # noqa: PLC0415

        conf = {"experiment": cfg.experiment, "seed": cfg.seed, "duration_s": cfg.duration_s}
        has_emg = experiment(cfg.experiment).muscle is not None
        return ("source", conf), ("emg", "skeleton", "push") if has_emg else ("skeleton", "push")
    if cfg.source == "lsl":  # the user's own repro-emg / repro-skeleton outlets
        return None, ("emg", "skeleton")
    from repro.live.source import replay_keys  # noqa: PLC0415

    conf = {"path": str(Path(cfg.source).resolve()), "duration_s": cfg.duration_s}
    conf.update({k: v for k, v in (("channel", cfg.channel), ("fs", cfg.fs)) if v is not None})
    return ("replay", conf), replay_keys(cfg.source)


@validate_params({"cfg": Instance(LiveConfig, example=LiveConfig), "work": PATH, "session": Instance(str)})
def module_plan(cfg: LiveConfig, work, session: str) -> dict:
    """instance name -> (worker module, its configuration) for a session whose folder is
    ``work`` and whose LSL session ID is ``session``.

    Examples
    --------
    >>> from repro.live.session import LiveConfig, module_plan
    >>> plan = module_plan(LiveConfig(duration_s=10.0), "build/live", "repro-doc")
    >>> sorted(plan)
    ['arbitration', 'fatigue', 'manipulability', 'recorder', 'robot', 'source']
    >>> plan["fatigue"][1]["mvc"], plan["arbitration"][1]["stale_s"]
    (0.09, 0.5)
    """
    work = Path(work)
    source, provided = _source_plan(cfg)
    exp = _experiment_of(cfg, provided)
    common = {"session": session, "timeout_s": cfg.timeout_s, "stats_dir": str(work / "stats")}
    plan = {} if source is None else {"source": source}
    keys = [k for k in ("emg", "skeleton", "push") if k in provided]
    if "emg" in provided and (exp["use_fatigue"] or exp["muscle"] is not None):
        fat = ("mvc", "t_end_s", "recovery_rate", "activation_threshold")
        plan["fatigue"] = ("fatigue", {k: exp[k] for k in fat})
        keys.append("fatigue")
    if "skeleton" in provided:
        plan["manipulability"] = ("manipulability", {})
        keys.append("manipulability")
    arb = {
        "use_manipulability": exp["use_manipulability"],
        "use_fatigue": exp["use_fatigue"],
        "stale_s": cfg.stale_s,
    }
    plan["arbitration"] = ("arbitration", {**arb, "arbiter": dict(cfg.arbiter)})
    plan["robot"] = ("robot", {"push": "push" in provided})
    keys += ["arbitration", "robot", "events"]
    session_config = {**dataclasses.asdict(cfg), "fatigue": exp, "session": session}
    plan["recorder"] = ("recorder", {"dir": str(work), "keys": keys, "session_config": session_config})
    if cfg.views:
        shown = [k for k in ("emg", "fatigue", "manipulability", "arbitration", "robot") if k in keys]
        plan["views"] = ("views", {"port": cfg.views_port, "fatigue": exp, "streams": shown})
    # the robot one step below: its physics is the longest burst, and a metric on its way to the
    # FSM should not wait behind it on a busy core (FIFO threads of one priority never preempt)
    rt = {
        name: {"realtime": max(1, cfg.realtime - (name == "robot"))}
        for name in REALTIME_MODULES
        if cfg.realtime is not None
    }
    return {
        name: (mod, {**common, **conf, **rt.get(name, {}), "instance": name})
        for name, (mod, conf) in plan.items()
    }


class _Child:
    """One module process: spawn, READY, go, stop (by its pid)."""

    def __init__(self, name: str, module: str, config_path: Path, env: dict):
        self.name, self.module, self.config_path, self.env = name, module, config_path, env
        self.pids: list[int] = []
        self.restarts = 0
        self.stopping = False
        self.url = None

    def spawn(self) -> None:
        old = getattr(self, "proc", None)
        if old is not None:
            for pipe in (old.stdin, old.stdout):
                try:
                    pipe.close()
                except OSError:
                    pass
        self.ready = threading.Event()
        cmd = [sys.executable, "-m", "repro.live.worker", self.module, str(self.config_path)]
        self.proc = subprocess.Popen(
            cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=self.env, text=True
        )
        self.pids.append(self.proc.pid)
        threading.Thread(target=self._read, args=(self.proc,), daemon=True).start()

    def _read(self, proc) -> None:
        while True:
            try:
                line = proc.stdout.readline()
            except (ValueError, OSError):  # the pipe was closed: the module was stopped
                return
            if not line:
                return
            if line.strip() == "READY":
                self.ready.set()
            elif line.startswith("VIEWS "):
                self.url = line.split(None, 1)[1].strip()
                print(f"repro live: views at {self.url}", file=sys.stderr, flush=True)

    def go(self) -> None:
        try:
            self.proc.stdin.write("go\n")
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError):
            pass  # it died already: the supervisor sees its exit code

    def signal(self, signum) -> None:
        if self.proc.poll() is None:
            os.kill(self.proc.pid, signum)

    def terminate(self) -> None:
        """SIGTERM (after SIGCONT: a stopped process cannot handle it), once."""
        if hasattr(self, "proc") and not self.stopping and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGCONT)
            self.proc.terminate()
        self.stopping = True

    def stop(self, timeout_s: float = 5.0) -> int | None:
        """Terminate (if not yet) and wait up to ``timeout_s``, then SIGKILL; the exit code."""
        self.terminate()
        if not hasattr(self, "proc"):
            return None
        try:
            self.proc.wait(timeout_s)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        for pipe in (self.proc.stdin, self.proc.stdout):
            try:
                pipe.close()
            except OSError:
                pass
        return self.proc.returncode


@validate_params({"argv": Collection()})
def netns_command(argv: list) -> list:
    """``argv`` run in a network namespace of its own with only the loopback interface, up
    (``unshare -n``; needs root or user namespaces).

    Examples
    --------
    >>> from repro.live.session import netns_command
    >>> netns_command(["repro", "live"])[:3]
    ['unshare', '-n', 'sh']
    >>> netns_command(["repro", "live"])[-2:]
    ['repro', 'live']
    """
    return ["unshare", "-n", "sh", "-c", 'ip link set lo up && exec "$@"', "sh", *map(str, argv)]


def socket_table() -> list:
    """Every TCP/UDP socket of this network namespace: dicts with ``proto``, ``local``, ``remote``
    (``address:port``) and ``state`` (read from /proc/net; IPv4 and IPv6).

    Examples
    --------
    >>> from repro.live.session import socket_table
    >>> all(set(row) == {"proto", "local", "remote", "state"} for row in socket_table())
    True
    """
    rows = []
    for proto in ("tcp", "udp", "tcp6", "udp6"):
        path = Path("/proc/net") / proto
        if not path.is_file():
            continue
        for line in path.read_text().splitlines()[1:]:
            parts = line.split()
            rows.append(
                {"proto": proto, "local": _addr(parts[1]), "remote": _addr(parts[2]), "state": parts[3]}
            )
    return rows


def _addr(hexaddr: str) -> str:
    import ipaddress  # noqa: PLC0415

    host, port = hexaddr.split(":")
    raw = bytes.fromhex(host)
    if len(raw) == 4:
        ip = ipaddress.IPv4Address(raw[::-1])
    else:  # four little-endian 32-bit words
        ip = ipaddress.IPv6Address(b"".join(raw[i : i + 4][::-1] for i in range(0, 16, 4)))
    return f"{ip}:{int(port, 16)}"


def _spawn_all(children: dict, timeout_s: float) -> None:
    for child in children.values():
        child.spawn()
    deadline = time.monotonic() + timeout_s + 30.0
    for child in children.values():
        while not child.ready.wait(0.1):
            code = child.proc.poll()
            if code is not None:
                raise ValueError(
                    f"module {child.name} ended before it was ready (exit code {code}; see above)"
                )
            if time.monotonic() > deadline:
                raise ValueError(f"module {child.name} was not ready within {timeout_s + 30:g} s")
    order = sorted(children, key=lambda n: n == "source")  # the source last: everything listens
    for name in order:
        children[name].go()


def _watch(children: dict, cfg: LiveConfig, t_go: float) -> list:
    """Supervise until the source's time is up; returns the socket table seen while running."""
    faults = sorted(cfg.faults)
    sockets: list = []
    while time.monotonic() - t_go < cfg.duration_s + 0.1:
        now = time.monotonic() - t_go
        while faults and faults[0][0] <= now:
            _, action, name = faults.pop(0)
            sig = {"kill": signal.SIGKILL, "stop": signal.SIGSTOP, "cont": signal.SIGCONT}[action]
            print(
                f"repro live: fault at {now:.1f} s: {action} {name} (pid {children[name].proc.pid})",
                file=sys.stderr,
            )
            children[name].signal(sig)
        for child in children.values():
            _check_child(child, cfg)
        if not sockets and now > min(2.0, cfg.duration_s / 2):
            sockets = socket_table()
        time.sleep(0.05)
    return sockets


def _check_child(child: _Child, cfg: LiveConfig) -> None:
    code = child.proc.poll()
    if code is None or child.stopping:
        return
    if code == 2:
        raise ValueError(f"module {child.name} refused its input (exit code 2; its message is above)")
    if not cfg.restart or child.restarts >= 3:
        raise ValueError(f"module {child.name} (pid {child.proc.pid}) died with exit code {code}")
    print(
        f"repro live: module {child.name} (pid {child.proc.pid}) died (exit code {code}); restarting it",
        file=sys.stderr,
    )
    child.restarts += 1
    child.spawn()
    threading.Thread(target=lambda: child.ready.wait(cfg.timeout_s + 30) and child.go(), daemon=True).start()


def _stop_all(children: dict) -> dict:
    """The source first, the modules 0.2 s later (what is in flight has arrived), the recorder last."""
    if "source" in children:
        children["source"].terminate()
        time.sleep(0.2)
    for name, child in children.items():
        if name != "recorder":
            child.terminate()
    codes = {name: child.stop() for name, child in children.items() if name != "recorder"}
    if "recorder" in children:
        time.sleep(0.1)
        codes["recorder"] = children["recorder"].stop()
    return codes


@validate_params({"cfg": Instance(LiveConfig, example=LiveConfig)})
def run_session(cfg: LiveConfig) -> LiveResult:
    """Run one live session (see the module docstring); returns a :class:`LiveResult`.

    Raises ValueError when a module refuses its input or cannot start.

    Examples
    --------
    >>> from repro.live.session import LiveConfig, run_session
    >>> result = run_session(LiveConfig(duration_s=15.0, record_dir="build/live"))  # doctest: +SKIP
    >>> sorted(result.recording.streams)  # doctest: +SKIP
    ['arbitration', 'emg', 'events', 'fatigue', 'manipulability', 'push', 'robot', 'skeleton']
    """
    from repro.live.record import read_session  # noqa: PLC0415

    keep = cfg.record_dir is not None
    work = Path(cfg.record_dir) if keep else Path(tempfile.mkdtemp(prefix="repro-live-"))
    work.mkdir(parents=True, exist_ok=True)
    # REPRO_LSL_SESSION: a session ID of the user's, shared with their own sensor apps (--source lsl)
    session = os.environ.get("REPRO_LSL_SESSION") or f"repro-{uuid.uuid4().hex[:12]}"
    env = lsl_environment(write_lsl_config(work, session))
    children = {}
    for name, (module, conf) in module_plan(cfg, work, session).items():
        path = work / "config" / f"{name}.json"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(conf, indent=1) + "\n")
        children[name] = _Child(name, module, path, env)
    sockets, codes = [], {}
    try:
        _spawn_all(children, cfg.timeout_s)
        sockets = _watch(children, cfg, time.monotonic())
    finally:
        codes = _stop_all(children)
    recording = read_session(work)
    result = LiveResult(
        path=work if keep else None,
        recording=recording,
        pids={n: c.pids for n, c in children.items()},
        restarts={n: c.restarts for n, c in children.items()},
        exit_codes=codes,
        views_url=children["views"].url if "views" in children else None,
        sockets=sockets,
        interfaces=sorted(name for _, name in socket.if_nameindex()),
    )
    summary = {
        k: getattr(result, k)
        for k in ("pids", "restarts", "exit_codes", "views_url", "sockets", "interfaces")
    }
    (work / "supervisor.json").write_text(json.dumps(summary, indent=1) + "\n")
    if not keep:
        shutil.rmtree(work, ignore_errors=True)
    return result
