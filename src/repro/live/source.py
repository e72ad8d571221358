"""Sources of a live session: the simulated person in real time, or a recording at its real pace.

:class:`SyntheticSource` is the person of :mod:`repro.experiments.closed_loop` (its
:class:`~repro.experiments.closed_loop.SimulatedPerson`, pose schedule, EMG carrier and muscle
model) stepped at 200 Hz against the wall clock.  Each period it reads the latest combined force
from ``repro-robot`` (the person sees the force display, App. D), decides its push, publishes it on
``repro-push`` (the robot module applies it to the tool: in the simulation the push has to travel
as a stream) and turns its true activation into raw EMG.  A sample is published when its time has
come, as a sensor delivers it: EMG sample n (driven by its control period's activation, as
offline) stamped ``t0 + n / 1500``, skeleton frame j stamped ``t0 + j / 30``.  The process wakes at
each control period, at each skeleton frame and at the last sample of each 50-sample EMG block
(the one that completes a fatigue update), and then sends everything due: EMG leaves in the chunks
of a few samples that have come since the last wake, and no sample that closes a block or frame
waits for a later wake.

:class:`ReplaySource` re-publishes the source streams of a recording with their recorded
spacing, stamped from the start of the replay: a session recorded by ``--record``
(:mod:`repro.live.record`), a LabRecorder XDF file, or any EMG file :func:`repro.io.read_recording`
reads (MYO text, CSV, EDF, ...): :func:`replay_streams`.

:class:`CalibrationPerson` (``repro calibrate``) performs the exercises of App. C.3 when the
calibration module prompts on ``repro-prompt``: three maximal pushes, then holds at 0.3 MVC.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from repro._constraints import (
    DURATION_S,
    PATH,
    RATE_HZ,
    SEED,
    Boolean,
    HasAttributes,
    Instance,
    declare_params,
    validate_params,
)
from repro.live.modules import pull_all
from repro.live.streams import STOP, STREAMS, Ticker, check_settings, check_stop, connect, make_outlet

__all__ = [
    "SyntheticSource",
    "ReplaySource",
    "CalibrationPerson",
    "person_streams",
    "replay_streams",
    "replay_keys",
]

_CTRL_HZ, _EMG_HZ, _SKEL_HZ = 200.0, 1500.0, 30.0
_STALL_S = 0.05  # a source this far behind its clock has stalled: it skips, rather than bursts


def _example_experiment():
    from repro.experiments.closed_loop import experiment  # noqa: PLC0415

    return experiment("multi_metric")


@validate_params(
    {
        "config": HasAttributes(
            "poses", "muscle", "mvc", "t_end_s", what="an ExperimentConfig", example=_example_experiment
        ),
        "seed": SEED,
        "duration_s": DURATION_S,
    }
)
def person_streams(config, seed: int, duration_s: float) -> dict:
    """The open-loop part of the simulated person for ``duration_s``: skeleton frames, the pose's
    true manipulability and the muscle's engagement per frame, lifting per period, the unit EMG
    carrier, the person's motor-noise generator, and the muscle's MVC / T_end (presets unless the
    experiment sets them).  Seeds are drawn as :func:`repro.experiments.closed_loop.run_experiment`
    draws them.

    Examples
    --------
    >>> from repro.experiments.closed_loop import experiment
    >>> from repro.live.source import person_streams
    >>> plan = person_streams(experiment("multi_metric"), seed=0, duration_s=1.0)
    >>> plan["frames"].shape, plan["carrier"].shape, plan["mvc"]
    ((32, 12), (1516,), 0.09)
    """
    from repro import manipulability as manip  # noqa: PLC0415
    from repro.experiments.closed_loop import _cycled_schedule, _engagement, lift_schedule  # noqa: PLC0415
    from repro.synthetic import human  # noqa: PLC0415

    rng_person, rng_seeds = (np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(2))
    seed_skeleton, seed_emg = (int(v) for v in rng_seeds.integers(0, 2**31 - 1, size=2))
    n_frames = int(math.ceil(duration_s * _SKEL_HZ)) + 2
    sk = human.skeleton_stream(
        _cycled_schedule(config.poses, n_frames / _SKEL_HZ), _SKEL_HZ, seed=seed_skeleton
    )
    q = manip.arm_jacobian(sk.q_true)
    m_true = np.clip(
        np.atleast_1d(
            manip.normalize_manipulability(manip.directional_manipulability(q), manip.MODEL_CENTER)
        ),
        0,
        1,
    )
    joints = np.hstack(
        [sk.joints[j] for j in ("shoulder_right", "elbow_right", "wrist_right", "shoulder_left")]
    )
    n_ticks = int(round(duration_s * _CTRL_HZ))
    out = {
        "frames": joints,
        "m_true": m_true,
        "engagement": np.array([_engagement(config.muscle, p) for p in sk.pose]),
        "lifting": lift_schedule(config, np.arange(n_ticks + 1) / _CTRL_HZ),
        "rng": rng_person,
        "carrier": None,
        "mvc": None,
        "t_end_s": None,
    }
    if config.muscle is not None:
        muscle = human.muscle_preset(config.muscle)
        out["mvc"] = muscle.mvc if config.mvc is None else config.mvc
        out["t_end_s"] = muscle.t_end_s if config.t_end_s is None else config.t_end_s
        n_emg = int(math.ceil((n_ticks + 1) * _EMG_HZ / _CTRL_HZ)) + 8
        out["carrier"] = human.synthesize_emg(
            np.ones(n_emg), _EMG_HZ, muscle.name, mvc=1.0, seed=seed_emg
        ).emg
    return out


class SyntheticSource:
    """The simulated person, live (see the module docstring).

    Configuration: ``experiment`` (a name of :data:`repro.experiments.closed_loop.EXPERIMENTS`,
    default ``"multi_metric"``), ``seed``, ``duration_s``, ``mvc`` / ``t_end_s`` (the person's
    true values; default the muscle's preset), ``closed_loop`` (read ``repro-robot``; default
    True), ``session``, ``timeout_s``; checked when the source is built.

    Examples
    --------
    >>> from repro.live.source import SyntheticSource
    >>> source = SyntheticSource({"session": "doc", "duration_s": 2.0, "seed": 1})
    >>> source.n_ticks, source.experiment.name
    (400, 'multi_metric')
    >>> SyntheticSource({"session": "doc", "duration_s": 2.0, "seed": -1})
    Traceback (most recent call last):
    ...
    ValueError: person_streams: seed=-1 is not allowed; it must be an int in [0, 9.22337e+18]
    """

    name = "source"

    @validate_params({"config": Instance(dict, example=lambda: {"duration_s": 1.0})})
    def __init__(self, config: dict):
        from repro.experiments.closed_loop import SimulatedPerson, experiment  # noqa: PLC0415

        own = {"duration_s": DURATION_S, "closed_loop": Boolean()}
        passed = ("experiment", "seed", "mvc", "t_end_s")
        check_settings("SyntheticSource", config, own, required=("duration_s",), passed=passed)
        self.config = config
        changes = {k: config[k] for k in ("mvc", "t_end_s") if config.get(k) is not None}
        self.experiment = experiment(config.get("experiment", "multi_metric"), **changes)
        self.duration_s = float(config["duration_s"])
        self.n_ticks = int(round(self.duration_s * _CTRL_HZ))
        self.plan = person_streams(self.experiment, config.get("seed", 0), self.duration_s)
        c = self.experiment
        self.person = SimulatedPerson(
            c.person, c.desired_force_n, _CTRL_HZ, self.plan["rng"], pushes=c.human_pushes
        )
        self.act = np.zeros(self.n_ticks + 1)
        self.late = 0
        self.sent = {"emg": 0, "skeleton": 0, "push": 0}
        self.control_tick, self.next_emg, self.next_frame, self.gap = -1, 0, 0, 0
        self.inlets: dict = {}
        self.measured, self.level = 0.0, 0.0

    def open(self) -> None:
        sid = self.config["session"]
        self.outlets = {
            "skeleton": make_outlet("skeleton", f"{sid}-skeleton"),
            "push": make_outlet("push", f"{sid}-push"),
        }
        if self.plan["carrier"] is not None:
            self.outlets["emg"] = make_outlet("emg", f"{sid}-emg")

    def connect(self) -> None:
        if self.config.get("closed_loop", True):
            timeout = self.config.get("timeout_s", 30.0)
            self.inlets = {"robot": connect("robot", timeout), "arbitration": connect("arbitration", timeout)}

    @declare_params({"stop": STOP})
    def run(self, stop) -> None:
        check_stop(type(self).run, stop)
        import pylsl  # noqa: PLC0415

        self.t0 = pylsl.local_clock()
        while not stop.is_set():
            now = pylsl.local_clock() - self.t0
            k = min(int(now * _CTRL_HZ + 1e-9), self.n_ticks)
            if k > self.control_tick:
                self._listen()
                self._control(k)
            self._publish(now)
            if k >= self.n_ticks:
                break
            due = self._next_due()
            wait = due - (pylsl.local_clock() - self.t0)
            if wait > 0:
                time.sleep(wait)
            elif wait < -1e-3:
                self.late += 1
        stop.wait()

    def _next_due(self) -> float:
        """Source time of the next wake: control period, skeleton frame or the EMG sample that
        completes the fatigue module's next 50-sample block."""
        due = [(self.control_tick + 1) / _CTRL_HZ, self.next_frame / _SKEL_HZ]
        if "emg" in self.outlets:
            # the fatigue module's blocks are of the samples it received: after a stall's skip
            # they no longer end at multiples of 50 of the sample index, but of the samples sent
            block = int(round(_EMG_HZ / _SKEL_HZ))
            due.append((self.next_emg + block - 1 - self.sent["emg"] % block) / _EMG_HZ)
        return min(due)

    def _listen(self) -> None:
        for key, inlet in self.inlets.items():
            samples, _ = pull_all(inlet)
            if samples and key == "robot":
                self.measured = float(samples[-1][0])
            elif samples:
                self.level = float(samples[-1][1])

    def _control(self, k: int) -> None:
        """Control period k: the person's push and true activation (the EMG of this period)."""
        plan = self.plan
        force = self.person.step(self.measured)
        self.person.observe_assistance(self.level)
        fr = min(int(k * _SKEL_HZ / _CTRL_HZ + 1e-9), len(plan["m_true"]) - 1)
        self.act[k] = self.person.activation(
            force, float(plan["m_true"][fr]), float(plan["engagement"][fr]), bool(plan["lifting"][k])
        )
        self.outlets["push"].push_sample([force], self.t0 + k / _CTRL_HZ)
        self.sent["push"] += 1
        self.control_tick = k

    def _publish(self, now: float) -> None:
        """Every EMG sample and skeleton frame whose time has come at source time ``now`` (s);
        after a stall (more than ``_STALL_S`` behind) what the stall missed is skipped, in whole
        50-sample EMG blocks, not sent in a burst; a shorter delay (a busy machine) sends its
        backlog late."""
        plan, t0 = self.plan, self.t0
        if "emg" in self.outlets:
            hi = min(int(now * _EMG_HZ + 1e-9) + 1, len(plan["carrier"]))
            lo = self.next_emg
            if hi - lo > _STALL_S * _EMG_HZ:  # skip whole 50-sample blocks: the blocks stay
                block = int(round(_EMG_HZ / _SKEL_HZ))  # matched to the frames (App. C)
                lo += block * math.ceil((hi - lo - _STALL_S * _EMG_HZ) / block)
            self.gap += lo - self.next_emg
            if hi > lo:
                n = np.arange(lo, hi)
                act = self.act[
                    np.minimum((n * _CTRL_HZ / _EMG_HZ + 1e-9).astype(np.int64), self.control_tick)
                ]
                raw = plan["mvc"] * act * plan["carrier"][lo:hi]
                self.outlets["emg"].push_chunk(raw[:, None].tolist(), (t0 + n / _EMG_HZ).tolist())
                self.sent["emg"] += hi - lo
                self.next_emg = hi
        j_now = min(int(now * _SKEL_HZ + 1e-9), len(plan["frames"]) - 1)
        j = max(self.next_frame, j_now - int(_STALL_S * _SKEL_HZ) - 1)
        while j <= j_now:
            self.outlets["skeleton"].push_sample(plan["frames"][j].tolist(), t0 + j / _SKEL_HZ)
            self.sent["skeleton"] += 1
            j += 1
        self.next_frame = j

    def stats(self) -> dict:
        return {"sent": dict(self.sent), "late_wakes": self.late, "gap_samples": self.gap}


_UNIT_TO_MV = {
    "v": 1e3,
    "volts": 1e3,
    "mv": 1.0,
    "millivolts": 1.0,
    "uv": 1e-3,
    "µv": 1e-3,
    "microvolts": 1e-3,
}


def _emg_mv(rec, channel, where: str):
    """(timestamps or None, one EMG channel in mV at 1500 Hz) of a :class:`repro.io.Recording`."""
    if rec.emg.shape[1] > 1:
        if channel is None:
            raise ValueError(
                f"{where}: {rec.emg.shape[1]} EMG channels ({', '.join(rec.channels)}); choose the muscle's "
                "with channel= (--channel NAME or 0-based index)"
            )
        rec = rec.select([channel])
    elif channel is not None:
        rec = rec.select([channel])
    unit = (rec.units[0] if rec.units else "").strip().lower()
    scale = _UNIT_TO_MV.get(unit, 1.0)  # "", counts: as the file has it (the calibration's unit)
    stamps = rec.timestamps
    if rec.fs != _EMG_HZ:
        t_first = None if stamps is None else float(stamps[0])
        rec = rec.resample(_EMG_HZ)
        stamps = None if t_first is None else t_first + np.arange(rec.emg.shape[0]) / _EMG_HZ
    return stamps, scale * rec.emg[:, :1].astype(float)


def _regular(stamps, n: int, fs: float) -> np.ndarray:
    return np.arange(n) / fs if stamps is None else np.asarray(stamps, dtype=float)


def _xdf(path, channel) -> dict:
    """The EMG and skeleton streams of a LabRecorder XDF file (``repro-emg`` / ``repro-skeleton``
    by name, else the one stream of type EMG / MoCap with 12 channels), read by :mod:`repro.io`."""
    from repro.io import read_recording, xdf_streams  # noqa: PLC0415

    rows = xdf_streams(path)
    out = {}
    for key, kind, n_ch in (("emg", "emg", None), ("skeleton", "mocap", 12), ("push", "force", 1)):
        name = STREAMS[key].name
        hits = [r for r in rows if r["name"] == name and r["samples"]]
        if not hits and key != "push":
            hits = [
                r
                for r in rows
                if r["type"].lower() == kind and r["samples"] and n_ch in (None, r.get("channels", n_ch))
            ]
        if len(hits) > 1:
            raise ValueError(f"{path}: {len(hits)} streams could be {name}; name one of them {name!r}")
        if not hits:
            continue
        rec = read_recording(path, stream=hits[0]["stream_id"])
        if key == "emg":
            stamps, x = _emg_mv(rec, channel, f"{path}: stream {hits[0]['name']!r}")
        else:
            if rec.fs != STREAMS[key].rate_hz or rec.emg.shape[1] != STREAMS[key].n_channels:
                raise ValueError(
                    f"{path}: stream {hits[0]['name']!r} has {rec.emg.shape[1]} channels at {rec.fs:g} Hz; "
                    f"{name} needs {STREAMS[key].n_channels} at {STREAMS[key].rate_hz:g} Hz"
                )
            stamps, x = rec.timestamps, rec.emg
        out[key] = (_regular(stamps, len(x), STREAMS[key].rate_hz), np.asarray(x, dtype=float))
    return out


@validate_params({"path": PATH, "channel": [Instance(int, str), None], "fs": [RATE_HZ, None]})
def replay_streams(path, *, channel=None, fs=None) -> dict:
    """The source streams a replay publishes: key (``emg``, ``skeleton``, ``push``) -> (timestamps s,
    (samples, channels) values), read from

    * a folder written by ``--record`` (its raw streams, as recorded);
    * a LabRecorder XDF file (through :func:`repro.io.read_recording`, i.e. ``pyxdf``): EMG and
      skeleton streams, see :func:`_xdf`;
    * any other recording :func:`repro.io.read_recording` reads (MYO text, CSV with ``fs``, EDF,
      WAV, C3D): EMG only, one channel (``channel``).

    EMG is brought to 1500 Hz (:meth:`repro.io.Recording.resample`) and to mV (from V or uV when
    the file names its unit; otherwise as the file has it, which must then be the unit of the
    calibration's MVC); a file without timestamps is stamped at its rate from 0.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> import numpy as np
    >>> from repro.live.source import replay_streams
    >>> rows = np.random.default_rng(0).normal(0.0, 0.05, (2000, 2))
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = Path(tmp) / "trigno.csv"
    ...     _ = path.write_text("EMG 1,EMG 2\\n" + "".join(f"{a!r},{b!r}\\n" for a, b in rows.tolist()))
    ...     t, emg = replay_streams(path, channel="EMG 2", fs=1000.0)["emg"]
    >>> emg.shape, round(float(t[1]), 6)  # 2 s brought to 1500 Hz, stamped from 0
    ((3000, 1), 0.000667)
    """
    from repro.io import detect_format, read_recording  # noqa: PLC0415
    from repro.live.record import read_session  # noqa: PLC0415

    p = Path(path)
    if p.is_dir():
        rec = read_session(p)
        data = {
            k: (d["timestamp"].to_numpy(float), d.drop(columns="timestamp").to_numpy(float))
            for k, d in rec.streams.items()
            if k in ("emg", "skeleton", "push") and len(d)
        }
    elif detect_format(p) == "xdf":
        data = _xdf(p, channel)
    else:
        rec = read_recording(p, fs=fs)
        stamps, x = _emg_mv(rec, channel, str(p))
        data = {"emg": (_regular(stamps, len(x), _EMG_HZ), x)}
    if "emg" not in data and "skeleton" not in data:
        raise ValueError(f"{p}: the recording holds neither EMG nor a skeleton stream to replay")
    return data


@validate_params({"path": PATH})
def replay_keys(path) -> tuple:
    """The stream keys :func:`replay_streams` finds in ``path``, without reading the samples
    (a folder's header, an XDF file's stream list; other files: EMG).

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from repro.live.record import example_recording
    >>> from repro.live.source import replay_keys
    >>> from repro.live.xdf import write_xdf
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     keys = replay_keys(write_xdf(example_recording(duration_s=1.0), Path(tmp) / "s.xdf"))
    >>> keys
    ('emg', 'skeleton')
    """
    from repro.io import detect_format, xdf_streams  # noqa: PLC0415

    p = Path(path)
    if p.is_dir():
        from repro.live.record import read_session  # noqa: PLC0415

        rec = read_session(p)
        return tuple(k for k in ("emg", "skeleton", "push") if k in rec.streams and len(rec.streams[k]))
    if detect_format(p) == "xdf":
        rows = [r for r in xdf_streams(p) if r["samples"]]
        found = []
        for key, kind in (("emg", "emg"), ("skeleton", "mocap"), ("push", None)):
            if any(r["name"] == STREAMS[key].name or (kind and r["type"].lower() == kind) for r in rows):
                found.append(key)
        return tuple(found)
    return ("emg",)


class ReplaySource:
    """A recording's source streams (those of :func:`replay_streams`) at their recorded pace,
    stamped from the start of the replay, for ``duration_s`` s at most.

    Configuration: ``path`` (a ``--record`` folder, an XDF, MYO, CSV, ... file), ``channel`` and
    ``fs`` (files: the EMG channel, a CSV's rate; checked by :func:`replay_streams`),
    ``duration_s``, ``session``; checked when the source is built.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> import numpy as np
    >>> from repro.live.source import ReplaySource
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     emg = Path(tmp) / "emg.csv"
    ...     rows = np.random.default_rng(0).normal(0.0, 0.05, 3000)
    ...     _ = emg.write_text("emg\\n" + "".join(f"{float(v)!r}\\n" for v in rows))
    ...     source = ReplaySource({"session": "doc", "path": str(emg), "fs": 1000.0})
    >>> round(source.duration_s, 3), source.data["emg"][1].shape  # brought to 1500 Hz
    (3.0, (4500, 1))
    """

    name = "source"

    @validate_params({"config": Instance(dict, example=lambda: {"path": "."})})
    def __init__(self, config: dict):
        own = {"path": PATH, "duration_s": DURATION_S}
        check_settings("ReplaySource", config, own, required=("path",), passed=("channel", "fs"))
        self.config = config
        self.data = replay_streams(config["path"], channel=config.get("channel"), fs=config.get("fs"))
        self.start = min(float(t[0]) for t, _ in self.data.values())
        self.ticker = Ticker(_CTRL_HZ)
        self.sent = dict.fromkeys(self.data, 0)
        length = max(float(t[-1]) for t, _ in self.data.values()) - self.start
        self.duration_s = min(length, float(config.get("duration_s", math.inf)))

    def open(self) -> None:
        sid = self.config["session"]
        self.outlets = {k: make_outlet(k, f"{sid}-{k}") for k in self.data}

    def connect(self) -> None:
        pass

    @declare_params({"stop": STOP})
    def run(self, stop) -> None:
        check_stop(type(self).run, stop)
        import pylsl  # noqa: PLC0415

        self.ticker.start()
        t0 = pylsl.local_clock()
        arrays = {k: (t - self.start, x) for k, (t, x) in self.data.items()}
        while not stop.is_set():
            elapsed = min(pylsl.local_clock() - t0, self.duration_s)
            for key, (t, x) in arrays.items():
                lo = self.sent[key]
                hi = int(np.searchsorted(t, elapsed, side="right"))
                if hi > lo:
                    self.outlets[key].push_chunk(x[lo:hi].tolist(), (t0 + t[lo:hi]).tolist())
                    self.sent[key] = hi
            if elapsed >= self.duration_s:
                break
            self.ticker.wait()
        stop.wait()

    def stats(self) -> dict:
        return {"sent": dict(self.sent), "overruns": self.ticker.overruns, "skipped": self.ticker.skipped}


class CalibrationPerson:
    """The synthetic person of ``repro calibrate``: EMG at rest, and the exercise when prompted.

    On ``mvc`` it performs the next maximal contraction of
    :func:`repro.synthetic.human.mvc_session`, on ``tend`` the next endurance hold of
    :func:`repro.synthetic.human.endurance_session` (the person's true MVC and T_end: ``mvc``,
    ``t_end_s``, defaults the muscle's preset).  Configuration: ``muscle``, ``seed``, ``session``;
    checked when the person is built.

    Examples
    --------
    >>> from repro.live.source import CalibrationPerson
    >>> person = CalibrationPerson({"session": "doc", "seed": 3})
    >>> len(person.mvc_trials), len(person.holds), person.rest.size / 1500.0
    (3, 3, 10.0)
    """

    name = "source"

    @validate_params({"config": Instance(dict, example=dict)})
    def __init__(self, config: dict):
        from repro.synthetic import human  # noqa: PLC0415

        check_settings("CalibrationPerson", config, {"seed": SEED}, passed=("muscle", "mvc", "t_end_s"))
        self.config = config
        muscle = config.get("muscle", "latissimus_dorsi")
        seed = int(config.get("seed", 0))
        kw = {k: config[k] for k in ("mvc",) if config.get(k) is not None}
        self.mvc_trials = list(human.mvc_session(muscle, _EMG_HZ, seed=seed, **kw).trials)
        self.holds = list(
            human.endurance_session(muscle, _EMG_HZ, seed=seed, t_end_s=config.get("t_end_s"), **kw).takes
        )
        preset = human.muscle_preset(muscle)
        mvc = float(config.get("mvc") or preset.mvc)
        rest = human.synthesize_emg(np.full(int(_EMG_HZ * 10), 0.02), _EMG_HZ, muscle, mvc=mvc, seed=seed + 1)
        self.rest = rest.emg
        self.queue = np.zeros(0)
        self.ticker = Ticker(_CTRL_HZ)
        self.n_sent = 0

    def open(self) -> None:
        self.outlet = make_outlet("emg", f"{self.config['session']}-emg")

    def connect(self) -> None:
        self.prompts = connect("prompt", self.config.get("timeout_s", 30.0))

    @declare_params({"stop": STOP})
    def run(self, stop) -> None:
        check_stop(type(self).run, stop)
        import pylsl  # noqa: PLC0415

        self.ticker.start()
        t0 = pylsl.local_clock()
        k = 0
        while not stop.is_set():
            for (prompt,) in pull_all(self.prompts)[0]:
                self._perform(prompt)
            k = self.ticker.wait()
            hi = int(k * _EMG_HZ / _CTRL_HZ)
            raw = np.array([self._next() for _ in range(hi - self.n_sent)])
            if raw.size:
                stamps = t0 + np.arange(self.n_sent, hi) / _EMG_HZ
                self.outlet.push_chunk(raw[:, None].tolist(), stamps.tolist())
                self.n_sent = hi

    def _perform(self, prompt: str) -> None:
        word = prompt.split()[0]
        take = {"mvc": self.mvc_trials, "tend": self.holds}.get(word)
        if take:
            self.queue = np.concatenate([self.queue, take.pop(0)])

    def _next(self) -> float:
        if self.queue.size:
            v, self.queue = float(self.queue[0]), self.queue[1:]
            return v
        return float(self.rest[self.n_sent % self.rest.size])

    def stats(self) -> dict:
        return {"sent": {"emg": self.n_sent}, "overruns": self.ticker.overruns}
