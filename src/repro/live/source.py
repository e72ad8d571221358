"""Sources of a live session: the simulated person in real time, or a recording at its real pace.

:class:`SyntheticSource` is the person of :mod:`repro.experiments.closed_loop` (its
:class:`~repro.experiments.closed_loop.SimulatedPerson`, pose schedule, EMG carrier and muscle
model) stepped at 200 Hz against the wall clock.  Each period it reads the latest combined force
from ``repro-robot`` (the person sees the force display, App. D), decides its push, publishes it on
``repro-push`` (the robot module applies it to the tool: in the simulation the push has to travel
as a stream) and turns its true activation into raw EMG.  A sample is published once its time has
passed: the EMG samples of period k-1 (driven by that period's activation, as offline) at period k,
each stamped with its own time ``t0 + n / 1500``; skeleton frame j at the first period at or after
``j / 30`` s, stamped ``t0 + j / 30``.

:class:`ReplaySource` re-publishes the source streams of a recording (:mod:`repro.live.record`)
with their recorded spacing, stamped from the start of the replay.

:class:`CalibrationPerson` (``repro calibrate``) performs the exercises of App. C.3 when the
calibration module prompts on ``repro-prompt``: three maximal pushes, then holds at 0.3 MVC.
"""

from __future__ import annotations

import math

import numpy as np

from repro.live.modules import pull_all
from repro.live.streams import Ticker, connect, make_outlet

__all__ = ["SyntheticSource", "ReplaySource", "CalibrationPerson", "person_streams"]

_CTRL_HZ, _EMG_HZ, _SKEL_HZ = 200.0, 1500.0, 30.0


def person_streams(config, seed: int, duration_s: float) -> dict:
    """The open-loop part of the simulated person for ``duration_s``: skeleton frames, the pose's
    true manipulability and the muscle's engagement per frame, lifting per period, the unit EMG
    carrier, the person's motor-noise generator, and the muscle's MVC / T_end (presets unless the
    experiment sets them).  Seeds are drawn as :func:`repro.experiments.closed_loop.run_experiment`
    draws them."""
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
    True), ``session``, ``timeout_s``.
    """

    name = "source"

    def __init__(self, config: dict):
        from repro.experiments.closed_loop import SimulatedPerson, experiment  # noqa: PLC0415

        self.config = config
        changes = {k: config[k] for k in ("mvc", "t_end_s") if config.get(k) is not None}
        self.experiment = experiment(config.get("experiment", "multi_metric"), **changes)
        self.duration_s = float(config["duration_s"])
        self.n_ticks = int(round(self.duration_s * _CTRL_HZ))
        self.plan = person_streams(self.experiment, int(config.get("seed", 0)), self.duration_s)
        c = self.experiment
        self.person = SimulatedPerson(
            c.person, c.desired_force_n, _CTRL_HZ, self.plan["rng"], pushes=c.human_pushes
        )
        self.act = np.zeros(self.n_ticks + 1)
        self.ticker = Ticker(600.0, max_behind=30)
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

    def run(self, stop) -> None:
        import pylsl  # noqa: PLC0415

        self.ticker.start()
        self.t0 = pylsl.local_clock()
        w = 0  # wake-ups at 600 Hz, the least common multiple of 200 Hz and 30 Hz
        while not stop.is_set() and w <= 3 * self.n_ticks:
            k = w // 3
            if k > self.control_tick:
                self._listen()
                self._control(k)
            self._publish(w)
            w = self.ticker.wait()
        stop.wait()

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

    def _publish(self, w: int) -> None:
        """Every EMG sample and skeleton frame whose time has come at wake-up ``w`` (t0 + w / 600 s);
        after a stall (more than 10 ms behind) what the stall missed is skipped, not sent in a burst."""
        plan, t0 = self.plan, self.t0
        if "emg" in self.outlets:
            hi = min(int(w * _EMG_HZ / 600.0 + 1e-9) + 1, len(plan["carrier"]))
            lo = max(self.next_emg, hi - 15)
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
        j_now = min(int(w * _SKEL_HZ / 600.0 + 1e-9), len(plan["frames"]) - 1)
        j = max(self.next_frame, j_now - 1)
        while j <= j_now:
            self.outlets["skeleton"].push_sample(plan["frames"][j].tolist(), t0 + j / _SKEL_HZ)
            self.sent["skeleton"] += 1
            j += 1
        self.next_frame = j

    def stats(self) -> dict:
        t = self.ticker
        return {
            "sent": dict(self.sent),
            "overruns": t.overruns,
            "skipped": t.skipped,
            "gap_samples": self.gap,
        }


class ReplaySource:
    """A recording's source streams (``emg``, ``skeleton``, ``push``: those it holds) at its pace.

    Configuration: ``path`` (a folder written by ``--record``), ``session``.
    """

    name = "source"

    def __init__(self, config: dict):
        from repro.live.record import read_session  # noqa: PLC0415

        self.config = config
        rec = read_session(config["path"])
        self.data = {k: rec.streams[k] for k in ("emg", "skeleton", "push") if k in rec.streams}
        if "emg" not in self.data and "skeleton" not in self.data:
            raise ValueError(f"{config['path']}: the recording holds neither repro-emg nor repro-skeleton")
        self.start = min(float(d["timestamp"].iloc[0]) for d in self.data.values() if len(d))
        self.ticker = Ticker(_CTRL_HZ)
        self.sent = dict.fromkeys(self.data, 0)
        self.duration_s = (
            max(float(d["timestamp"].iloc[-1]) for d in self.data.values() if len(d)) - self.start
        )

    def open(self) -> None:
        sid = self.config["session"]
        self.outlets = {k: make_outlet(k, f"{sid}-{k}") for k in self.data}

    def connect(self) -> None:
        pass

    def run(self, stop) -> None:
        import pylsl  # noqa: PLC0415

        self.ticker.start()
        t0 = pylsl.local_clock()
        arrays = {
            k: (d["timestamp"].to_numpy() - self.start, d.drop(columns="timestamp").to_numpy())
            for k, d in self.data.items()
        }
        while not stop.is_set():
            elapsed = pylsl.local_clock() - t0
            for key, (t, x) in arrays.items():
                lo = self.sent[key]
                hi = int(np.searchsorted(t, elapsed, side="right"))
                if hi > lo:
                    self.outlets[key].push_chunk(x[lo:hi].tolist(), (t0 + t[lo:hi]).tolist())
                    self.sent[key] = hi
            if elapsed > self.duration_s:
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
    ``t_end_s``, defaults the muscle's preset).  Configuration: ``muscle``, ``seed``, ``session``.
    """

    name = "source"

    def __init__(self, config: dict):
        from repro.synthetic import human  # noqa: PLC0415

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

    def run(self, stop) -> None:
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
