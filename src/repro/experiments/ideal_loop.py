"""Paper 2's closed loop with the robot replaced by an ideal force split, for sweeps.

:func:`run_ideal_loop` runs everything of :func:`repro.experiments.closed_loop.run_experiment`
except PyBullet and the impedance controller: the skeleton stream and its manipulability chain,
the simulated person (motor noise, reaction delay, effort adaptation), the synthetic EMG and its
streaming fatigue chain (Eqs. 10-12) and the FSM (Eqs. 1-2).  The robot's force is taken to be
exactly its share, ``a * desired_force_n``, so the load cell reads the person's push plus that
share.  In the full loop the impedance law holds the share to a few 1e-6 relative in steady
states (the ``consistency`` rows of the figures) and the person tracks the total, so the FSM, the
activation and the fatigue see nearly the same inputs; tests/test_experiments_ideal_loop.py holds the
loop starts and peaks of the two to stated tolerances on Fig. 11's run.

Why it exists: one 360 s run costs about 1.5 s here against about 12 s with the physics, which
makes the seed x parameter sweeps of Fig. 11's loops and of the rest carried into the high pose
(App. Fig. 8) affordable.
"""

from __future__ import annotations

import numpy as np

from repro._checks import as_int, as_positive_float
from repro._constraints import DURATION_S, SEED, Instance, Options, validate_params
from repro.experiments.closed_loop import ClosedLoopResult, ControlSample, ExperimentConfig, experiment
from repro.experiments.closed_loop.config import EXPERIMENTS
from repro.experiments.closed_loop.loop import _ClosedLoop, _plan

__all__ = ["run_ideal_loop"]

_NO_TORQUE = (0.0,) * 7


class _IdealLoop(_ClosedLoop):
    """The loop of :class:`repro.experiments.closed_loop._ClosedLoop` without control and physics."""

    def run(self, scene=None) -> None:
        c = self.config
        rate_hz = c.control_hz
        for tick in range(self.plan.n_ticks):
            self.sense(tick)
            a = self.arbitrate(tick / rate_hz)
            force_h = self.human(tick)
            robot = a * c.desired_force_n
            self.measured = force_h + robot
            sample = ControlSample(
                tick / rate_hz,
                a,
                self.arbiter.level,
                np.nan if self.m_now is None else self.m_now,
                np.nan if self.f_now is None else self.f_now,
                c.desired_force_n,
                robot,
                robot,
                self.measured,
                force_h,
                self.act_true[tick],
                np.nan,
            )
            self.recorder.record(sample, self.arbiter.state, _NO_TORQUE)
        if self.chain is not None:
            self.emg_block(self.plan.n_frames - 1)


@validate_params(
    {
        "config": [
            Instance(ExperimentConfig, example=lambda: EXPERIMENTS["fatigue"]),
            Options(tuple(EXPERIMENTS)),
        ],
        "seed": SEED,
        "duration_s": [DURATION_S, None],
    }
)
def run_ideal_loop(
    config: ExperimentConfig | str, seed: int = 0, *, duration_s: float | None = None
) -> ClosedLoopResult:
    """One run of ``config`` with the ideal force split (see the module docstring).

    Parameters
    ----------
    config : ExperimentConfig or str
        The experiment (or the name of one in :data:`repro.experiments.closed_loop.EXPERIMENTS`).
    seed : int, default 0
        Seeds every random draw, as in ``run_experiment`` (the same skeleton, EMG and motor noise).
    duration_s : float, optional
        Overrides the configuration's duration, s.

    Returns
    -------
    ClosedLoopResult
        As ``run_experiment``'s; ``tcp_z`` is NaN, the torques are 0 and ``robot_force`` is the
        exact share.

    Examples
    --------
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)
    >>> float(r.control["level"].iloc[0]), float(r.control["level"].iloc[-1])  # f passes 0.3 near 18 s
    (0.1, 0.3)
    """
    if isinstance(config, str):
        config = experiment(config)
    if not isinstance(config, ExperimentConfig):
        raise TypeError(f"config must be an ExperimentConfig or a name, got {type(config).__name__}")
    seed = as_int(seed, "seed", minimum=0)
    if duration_s is not None:
        config = config.replace(duration_s=as_positive_float(duration_s, "duration_s"))
    rng_person, rng_seeds = (np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(2))
    seed_skeleton, seed_emg = (int(v) for v in rng_seeds.integers(0, 2**31 - 1, size=2))
    loop = _IdealLoop(_plan(config, seed_skeleton, seed_emg), rng_person, None, None)
    loop.run()
    return loop.result(seed, {"total": float("nan")})
