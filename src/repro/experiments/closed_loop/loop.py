"""The closed loop itself: the open-loop streams computed up front (:func:`_plan`), one run's
per-period steps (:class:`_ClosedLoop`) and :func:`run_experiment`.

Part of :mod:`repro.experiments.closed_loop` (its names are re-exported there).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro._checks import as_int, as_positive_float
from repro._constraints import DURATION_S, SEED, Instance, IsCallable, Options, validate_params
from repro.arbitration import Arbiter
from repro.experiments.closed_loop.config import (
    EXPERIMENTS,
    OPEN_LOOP_HORIZON_S,
    SHARED_FROM_S,
    ExperimentConfig,
    _clocks,
    _cycled_schedule,
    experiment,
    lift_schedule,
)
from repro.experiments.closed_loop.person import SimulatedPerson, _engagement, _normalised_m
from repro.experiments.closed_loop.result import ClosedLoopResult, ControlRecorder, ControlSample

__all__ = ["run_experiment"]


@dataclass
class _Plan:
    """Everything open loop, computed before the loop: clocks, skeleton stream, m, EMG carrier."""

    config: ExperimentConfig
    n_ticks: int
    n_frames: int
    frame_every: int  # physics steps per skeleton frame
    emg_block: int  # EMG samples per skeleton frame
    frames: pd.DataFrame  # t, pose, m_raw, m_norm, m, m_true (f filled in by the loop)
    engagement: np.ndarray  # per frame
    tick_frame: np.ndarray  # skeleton frame in effect at each control period
    tick_lift: np.ndarray
    emg_tick: np.ndarray  # control period whose activation drives each EMG sample
    carrier: np.ndarray | None  # unit EMG carrier (activation 1, MVC 1), None without a muscle
    mvc: float | None
    t_end_s: float | None
    seeds: dict


def _plan(c: ExperimentConfig, seed_skeleton: int, seed_emg: int) -> _Plan:
    """Clocks and the open-loop streams of a run (skeleton, manipulability, EMG carrier)."""
    from repro.synthetic import human  # noqa: PLC0415

    n_ticks, n_frames, frame_every, emg_block = _clocks(c)
    if n_frames < 2:
        raise ValueError(
            f"duration_s={c.duration_s:g} s is too short: it must cover at least two skeleton "
            f"frames ({2 / c.skeleton_hz:.3g} s)"
        )
    # Streams drawn on the shared horizon and cut: see OPEN_LOOP_HORIZON_S.
    drawn = n_frames
    if c.duration_s >= SHARED_FROM_S:
        drawn = max(n_frames, _clocks(c.replace(duration_s=OPEN_LOOP_HORIZON_S))[1])
    frames = _skeleton_frames(c, drawn, seed_skeleton).iloc[:n_frames].reset_index(drop=True)
    tick_t = np.arange(n_ticks) / c.control_hz
    mvc = t_end = carrier = None
    if c.muscle is not None:
        muscle = human.muscle_preset(c.muscle)
        mvc = muscle.mvc if c.mvc is None else c.mvc
        t_end = muscle.t_end_s if c.t_end_s is None else c.t_end_s
        # synthesize_emg is mvc * A(t) * n(t) with n(t) independent of A: draw the unit carrier n
        # once (activation 1, MVC 1) and modulate it online by the closed-loop activation, which
        # gives exactly synthesize_emg(activation_true, mvc=mvc, seed=...) (tested).
        carrier = human.synthesize_emg(
            np.ones(drawn * emg_block), c.emg_hz, muscle.name, mvc=1.0, seed=seed_emg
        ).emg[: n_frames * emg_block]
    return _Plan(
        config=c,
        n_ticks=n_ticks,
        n_frames=n_frames,
        frame_every=frame_every,
        emg_block=emg_block,
        frames=frames,
        engagement=np.array([_engagement(c.muscle, label) for label in frames["pose"]]),
        tick_frame=np.minimum(
            (np.arange(n_ticks) * c.skeleton_hz / c.control_hz + 1e-9).astype(np.int64), n_frames - 1
        ),
        tick_lift=lift_schedule(c, tick_t) if c.lifts else np.zeros(n_ticks, dtype=bool),
        # EMG sample n (time n / emg_hz) is driven by the activation of control tick floor(n ctrl / emg).
        emg_tick=(np.arange(n_frames * emg_block) * c.control_hz / c.emg_hz + 1e-9).astype(np.int64),
        carrier=carrier,
        mvc=mvc,
        t_end_s=t_end,
        seeds={"skeleton": seed_skeleton, "emg": seed_emg},
    )


def _skeleton_frames(c: ExperimentConfig, n_frames: int, seed: int) -> pd.DataFrame:
    """The 30 Hz skeleton stream's manipulability chain, computed up front.

    The pose schedule is open loop (the person follows it whatever the robot does), so the whole
    stream is computed vectorised (the same numbers as
    ``repro.manipulability.ManipulabilityEstimator`` frame by frame) and read one frame at a time.
    """
    from repro import manipulability as manip  # noqa: PLC0415
    from repro.synthetic import human  # noqa: PLC0415

    schedule = _cycled_schedule(c.poses, n_frames / c.skeleton_hz)
    sk = human.skeleton_stream(schedule, c.skeleton_hz, seed=seed)
    j = sk.joints
    chain = manip.skeleton_manipulability(
        j["shoulder_right"], j["elbow_right"], j["wrist_right"], j["shoulder_left"]
    )
    m_true = _normalised_m(sk.q_true)[:n_frames]  # what the pose truly allows (noise-free arm)
    return pd.DataFrame(
        {
            "t_s": np.arange(n_frames) / c.skeleton_hz,
            "pose": np.asarray(sk.pose, dtype=object)[:n_frames],
            "m_raw": chain["m_raw"].to_numpy()[:n_frames],
            "m_norm": chain["m_norm"].to_numpy()[:n_frames],
            "m": chain["m"].to_numpy()[:n_frames],
            "m_true": m_true,
            "f": np.full(n_frames, np.nan),
        }
    )


class _ClosedLoop:
    """One run's loop state: sensing, arbitration, person, control, physics, recording."""

    def __init__(self, plan: _Plan, rng_person, metrics, arbiter_kwargs: dict | None):
        from repro.fatigue.chain import EmgFatigueChain  # noqa: PLC0415

        c = self.config = plan.config
        self.plan = plan
        self.metrics = metrics
        self.arbiter = Arbiter(rate_hz=c.control_hz, **(arbiter_kwargs or {}))
        self.person = SimulatedPerson(
            c.person, c.desired_force_n, c.control_hz, rng_person, pushes=c.human_pushes
        )
        self.chain = None
        n_emg = plan.n_frames * plan.emg_block if c.muscle is not None else 0
        self.emg_log = np.full((n_emg, 4), np.nan)  # raw, activation, fatigue, true activation
        if c.muscle is not None:
            self.chain = EmgFatigueChain(
                c.emg_hz, plan.mvc, plan.t_end_s, c.recovery_rate, c.activation_threshold
            )
        self.recorder = ControlRecorder()
        self.act_true = np.zeros(plan.n_ticks)
        self.m_avg = plan.frames["m"].to_numpy()
        self.m_true = plan.frames["m_true"].to_numpy()
        self.f_frames = plan.frames["f"].to_numpy().copy()
        self.m_now: float | None = None
        self.f_now: float | None = None
        self.measured = 0.0
        self.frame = 0  # next skeleton frame to process
        self.timing = dict.fromkeys(
            ("emg_chain", "arbitration", "person", "control", "physics", "logging"), 0.0
        )

    def run(self, scene) -> None:
        """Every control period, in order: sense, arbitrate, person, control, physics, record."""
        from repro.arbitration.control import CartesianImpedanceController  # noqa: PLC0415

        ctrl = CartesianImpedanceController(scene, self.config.gains)
        self.full_force = ctrl.gains.k_z * ctrl.depth
        perf, rate_hz = time.perf_counter, self.config.control_hz
        spent = [0.0] * 6  # seconds per step, in the order of self.timing
        for tick in range(self.plan.n_ticks):
            t0 = perf()
            self.sense(tick)
            t1 = perf()
            a = self.arbitrate(tick / rate_hz)
            t2 = perf()
            force_h = self.human(tick)
            t3 = perf()
            tau = ctrl.command(a)
            t4 = perf()
            self.measured = self.physics(scene, tau, force_h, ctrl.last["x"])
            t5 = perf()
            self.record(tick, a, force_h, ctrl)
            spent[0] += t1 - t0
            spent[1] += t2 - t1
            spent[2] += t3 - t2
            spent[3] += t4 - t3
            spent[4] += t5 - t4
            spent[5] += perf() - t5
        self.timing.update(zip(self.timing, spent))
        if self.chain is not None:  # the last frame period ends with the run
            self.emg_block(self.plan.n_frames - 1)

    def sense(self, tick: int) -> None:
        """Read the skeleton frames captured up to now and run the EMG blocks they close.

        Frame j is captured at physics step j * frame_every; the arbiter reads m and f only at
        control periods, so handling a frame at the first control period at or after its capture
        time changes nothing downstream.
        """
        plan, k0 = self.plan, tick * self.config.substeps
        while self.frame < plan.n_frames and self.frame * plan.frame_every <= k0:
            if self.config.use_manipulability:
                self.m_now = float(self.m_avg[self.frame])
            if self.chain is not None and self.frame > 0:
                v_last = self.emg_block(self.frame - 1)
                self.f_frames[self.frame] = v_last
                if self.config.use_fatigue:
                    self.f_now = v_last
            self.frame += 1

    def emg_block(self, block: int) -> float:
        """EMG block ``block`` (the frame period just ended): raw EMG -> chain; returns the last f."""
        n = self.plan.emg_block
        lo = block * n
        a_blk = self.act_true[self.plan.emg_tick[lo : lo + n]]
        raw = self.plan.mvc * a_blk * self.plan.carrier[lo : lo + n]
        out = self.chain.process(raw)
        log = self.emg_log[lo : lo + n]
        log[:, 0], log[:, 1], log[:, 2], log[:, 3] = raw, out.activation, out.fatigue, a_blk
        return float(out.fatigue[-1])

    def arbitrate(self, t: float) -> float:
        """The FSM step on the latest m and f (or on ``metrics(t)`` when given)."""
        if self.metrics is not None:
            self.m_now, self.f_now = self.metrics(t)
        return self.arbiter.step(self.m_now, self.f_now)

    def human(self, tick: int) -> float:
        """The person's push (N) for this period, and their true muscle activation."""
        plan = self.plan
        force_h = self.person.step(self.measured)
        self.person.observe_assistance(self.arbiter.level)
        fr = plan.tick_frame[tick]
        self.act_true[tick] = self.person.activation(
            force_h, float(self.m_true[fr]), float(plan.engagement[fr]), bool(plan.tick_lift[tick])
        )
        return force_h

    def physics(self, scene, tau, force_h: float, tcp) -> float:
        """Hold the torques and the person's downward push for one control period; the load cell."""
        scene.advance(tau, self.config.substeps, tool_force=(0.0, 0.0, -force_h), at=tcp)
        return scene.contact_force()

    def record(self, tick: int, a: float, force_h: float, ctrl) -> None:
        """Append this period to the control log."""
        last = ctrl.last
        sample = ControlSample(
            tick / self.config.control_hz,
            a,
            self.arbiter.level,
            np.nan if self.m_now is None else self.m_now,
            np.nan if self.f_now is None else self.f_now,
            self.config.desired_force_n,
            -last["wrench"][2],
            self.full_force * a,  # the calculated force at rest on the surface: k_z depth a
            self.measured,
            force_h,
            self.act_true[tick],
            last["x"][2],
        )
        self.recorder.record(sample, self.arbiter.state, last["tau"])

    def result(self, seed: int, timing: dict) -> ClosedLoopResult:
        plan, c = self.plan, self.config
        frames = plan.frames.assign(f=self.f_frames)
        control = self.recorder.frame(frames["pose"].to_numpy()[plan.tick_frame])
        e = self.emg_log
        emg = pd.DataFrame(
            {
                "t_s": np.arange(len(e)) / c.emg_hz,
                "emg_mV": e[:, 0],
                "activation": e[:, 1],
                "fatigue": e[:, 2],
                "activation_true": e[:, 3],
            }
        )
        return ClosedLoopResult(
            config=c, seed=seed, control=control, frames=frames, emg=emg, timing=timing, seeds=plan.seeds
        )


@validate_params(
    {
        "config": [
            Instance(ExperimentConfig, example=lambda: EXPERIMENTS["fatigue"]),
            Options(tuple(EXPERIMENTS)),
        ],
        "seed": SEED,
        "duration_s": [DURATION_S, None],
        "metrics": [IsCallable(), None],
        "arbiter_kwargs": [Instance(dict), None],
        "scene_kwargs": [Instance(dict), None],
    }
)
def run_experiment(
    config: ExperimentConfig | str,
    seed: int = 0,
    *,
    duration_s: float | None = None,
    metrics=None,
    arbiter_kwargs: dict | None = None,
    scene_kwargs: dict | None = None,
) -> ClosedLoopResult:
    """Run one experiment in closed loop (PyBullet iiwa, simulated person, FSM) and log it.

    Paper 2, Sec. III: precompute the open-loop streams (:func:`_plan`), then every control
    period sense (EMG chain, m), arbitrate (FSM, Eq. 1-2), let the person push, command the
    impedance law (Eq. 3-4) and step the physics; results as DataFrames.

    Parameters
    ----------
    config : ExperimentConfig or str
        The experiment, or the name of one in :data:`EXPERIMENTS`.
    seed : int, default 0
        Seeds every random draw (person's motor noise, skeleton noise, EMG).
    duration_s : float, optional
        Overrides the configuration's duration, s (quick runs).
    metrics : callable, optional
        ``t -> (m, f)`` (None = not measured) that replaces the sensed metrics fed to the FSM at
        each control period (tests and what-if runs: the person, EMG and skeleton still run and
        are logged).
    arbiter_kwargs : dict, optional
        Extra arguments for :class:`repro.arbitration.Arbiter` (``low``, ``high``, ``dwell_s``,
        ``transition_s``).
    scene_kwargs : dict, optional
        Extra arguments for :class:`repro.sim.iiwa.IiwaScene`.

    Returns
    -------
    ClosedLoopResult

    Examples
    --------
    Two seconds of the Sec. III-E experiment (triceps, high manipulability): 400 control periods,
    60 skeleton frames, 3000 EMG samples.  The FSM has started its 5 s transition from the
    initial state (a = 0) to minimum assistance (0.1), and the person carries the rest of the
    50 N task force:

    >>> from repro.experiments.closed_loop import run_experiment
    >>> r = run_experiment("high_manipulability", seed=0, duration_s=2.0)
    >>> len(r.control), len(r.frames), len(r.emg)
    (400, 60, 3000)
    >>> last = r.control.iloc[-1]
    >>> last.state, round(float(last.a), 3), round(float(last.human_force_N)), round(float(last.measured_force_N))
    ('minimum assistance', 0.036, 49, 50)
    """
    from repro.sim.iiwa import IiwaScene  # noqa: PLC0415

    if isinstance(config, str):
        config = experiment(config)
    if not isinstance(config, ExperimentConfig):
        raise TypeError(f"config must be an ExperimentConfig or a name, got {type(config).__name__}")
    seed = as_int(seed, "seed", minimum=0)
    if duration_s is not None:
        config = config.replace(duration_s=as_positive_float(duration_s, "duration_s"))
    if metrics is not None and not callable(metrics):
        raise TypeError(f"metrics must be a callable t -> (m, f) or None, got {type(metrics).__name__}")
    rng_person, rng_seeds = (np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(2))
    seed_skeleton, seed_emg = (int(v) for v in rng_seeds.integers(0, 2**31 - 1, size=2))
    t_start = time.perf_counter()
    plan = _plan(config, seed_skeleton, seed_emg)
    loop = _ClosedLoop(plan, rng_person, metrics, arbiter_kwargs)
    precompute = time.perf_counter() - t_start
    with IiwaScene(physics_hz=config.physics_hz, **(scene_kwargs or {})) as scene:
        loop.run(scene)
    timing = {**loop.timing, "precompute": precompute, "total": time.perf_counter() - t_start}
    return loop.result(seed, timing)
