"""What a closed-loop run returns: the result's DataFrames, the control log's recorder and the
steady states read from it.

Part of :mod:`repro.experiments.closed_loop` (its names are re-exported there).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
import pandas as pd

from repro._checks import as_positive_float
from repro._constraints import DURATION_S, Instance, Interval, validate_params
from repro.experiments.closed_loop.config import SHARED_FROM_S, ExperimentConfig, _clocks

__all__ = ["ClosedLoopResult", "ControlSample", "steady_states"]  # ControlRecorder: the loop's own log


@dataclass(frozen=True)
class ClosedLoopResult:
    """Output of :func:`run_experiment`.

    Attributes
    ----------
    config : ExperimentConfig
        The configuration that ran.
    seed : int
        Its seed.
    control : DataFrame
        One row per control period (200 Hz), each column named with its unit: ``t_s``, ``pose``,
        ``a``, ``level``, ``state``, ``m``, ``f`` (NaN where not measured), ``desired_force_N``,
        ``robot_force_N`` (calculated: the z force of the impedance law),
        ``robot_force_nominal_N`` (50 a), ``measured_force_N`` (load cell: contact normal
        forces), ``human_force_N``, ``activation_true``, ``tcp_z_m``, ``tau_1_Nm`` ..
        ``tau_7_Nm`` (commanded torques).
    frames : DataFrame
        One row per skeleton frame (30 Hz): ``t_s``, ``pose``, ``m_raw`` (Eq. 9, rad/m),
        ``m_norm`` (sigmoid), ``m`` (300-frame moving average, what the FSM reads), ``m_true``
        (normalised m of the noise-free arm, used by the person's activation model), ``f``.
    emg : DataFrame
        One row per EMG sample (1500 Hz): ``t_s``, ``emg_mV``, ``activation`` (normalised
        envelope, Eq. 11), ``fatigue`` (V of Eq. 10), ``activation_true``; empty without a muscle.
    timing : dict
        Wall-clock seconds per part (``precompute``: skeleton stream, its manipulability chain
        and the EMG carrier; then per step of the loop ``emg_chain`` (sensing: envelope, fatigue,
        reading m), ``arbitration``, ``person``, ``control``, ``physics``, ``logging``; ``total``).
    seeds : dict
        The integer seeds derived from ``seed`` for ``repro.synthetic.human`` (``skeleton``, ``emg``).

    Examples
    --------
    >>> from repro.experiments.closed_loop import run_experiment
    >>> r = run_experiment("manipulability", seed=0, duration_s=1.0)
    >>> r.config.name, r.seed, r.control.shape, r.emg.empty  # no muscle: no EMG
    ('manipulability', 0, (200, 21), True)
    >>> r.control[["t_s", "a", "m", "f"]].iloc[-1].round(3).to_dict()  # f not measured
    {'t_s': 0.995, 'a': 0.013, 'm': 1.0, 'f': nan}
    """

    config: ExperimentConfig
    seed: int
    control: pd.DataFrame
    frames: pd.DataFrame
    emg: pd.DataFrame
    timing: dict
    seeds: dict = field(default_factory=dict)

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall-clock second of the loop."""
        return self.config.duration_s / self.timing["total"]

    def first(self, duration_s: float) -> ClosedLoopResult:
        """The first ``duration_s`` s of this run: the run of that duration (same configuration
        otherwise), number for number, when both last at least :data:`SHARED_FROM_S` s.

        ``timing`` is this run's, scaled by the share of its control periods kept.
        """
        duration_s = as_positive_float(duration_s, "duration_s")
        c = self.config
        if duration_s > c.duration_s:
            raise ValueError(f"duration_s={duration_s:g} s is longer than the run ({c.duration_s:g} s)")
        if duration_s < SHARED_FROM_S:
            raise ValueError(
                f"duration_s={duration_s:g} s: runs shorter than SHARED_FROM_S={SHARED_FROM_S:g} s "
                "draw their own open-loop streams and are not a part of a longer run"
            )
        short = c.replace(duration_s=duration_s)
        n_ticks, n_frames, _, emg_block = _clocks(short)
        n_emg = n_frames * emg_block if c.muscle is not None else 0
        share = n_ticks / max(len(self.control), 1)
        return ClosedLoopResult(
            config=short,
            seed=self.seed,
            control=self.control.iloc[:n_ticks].copy(),
            frames=self.frames.iloc[:n_frames].copy(),
            emg=self.emg.iloc[:n_emg].copy(),
            timing={k: v * share for k, v in self.timing.items()},
            seeds=dict(self.seeds),
        )


class ControlSample(NamedTuple):
    """One control period's numbers (SI units; m and f NaN when not measured).

    Examples
    --------
    >>> from repro.experiments.closed_loop import ControlSample
    >>> s = ControlSample(0.005, 0.1, 0.1, 0.8, float("nan"), 50.0, 5.0, 5.0, 49.2, 44.1, 0.12, 0.058)
    >>> s.a, s.measured_force_N, len(ControlSample._fields)
    (0.1, 49.2, 12)
    """

    t_s: float
    a: float
    level: float
    m: float
    f: float
    desired_force_N: float
    robot_force_N: float
    robot_force_nominal_N: float
    measured_force_N: float
    human_force_N: float
    activation_true: float
    tcp_z_m: float


class ControlRecorder:
    """The control log: one :class:`ControlSample`, FSM state name and torques (7,) per period,
    appended in time order; :meth:`frame` turns it into the result's DataFrame.

    Examples
    --------
    >>> from repro.experiments.closed_loop.result import ControlRecorder, ControlSample
    >>> log = ControlRecorder()
    >>> for k in range(3):
    ...     sample = ControlSample((k + 1) / 200, 0.0, 0.1, 0.8, 0.0, 50.0, 0.0, 0.0, 50.0, 50.0, 0.1, 0.06)
    ...     log.record(sample, "initial", [0.0] * 7)
    >>> frame = log.frame(pose="D_HMP")
    >>> len(log), frame.columns[:5].tolist(), frame.columns[-1]
    (3, ['t_s', 'pose', 'a', 'level', 'state'], 'tau_7_Nm')
    """

    def __init__(self):
        self._samples: list = []
        self._states: list = []
        self._taus: list = []

    def __len__(self) -> int:
        return len(self._samples)

    def record(self, sample: ControlSample, state: str, tau) -> None:
        """Append the next control period."""
        self._samples.append(sample)
        self._states.append(state)
        self._taus.append(tau)

    def frame(self, pose) -> pd.DataFrame:
        """The log as a DataFrame (the columns of :attr:`ClosedLoopResult.control`, in order)."""
        n = len(self._samples)
        values = np.array(self._samples, dtype=float).reshape(n, len(ControlSample._fields))
        taus = np.array(self._taus, dtype=float).reshape(n, 7)
        col = {name: values[:, i] for i, name in enumerate(ControlSample._fields)}
        head = {"t_s": col.pop("t_s"), "pose": pose, "a": col.pop("a"), "level": col.pop("level")}
        head["state"] = np.array(self._states, dtype=object)
        order = ("m", "f", "desired_force_N", "robot_force_N", "robot_force_nominal_N", "measured_force_N")
        body = {name: col.pop(name) for name in order}
        taus = {f"tau_{j + 1}_Nm": taus[:, j] for j in range(7)}
        return pd.DataFrame({**head, **body, **col, **taus})


@functools.lru_cache(maxsize=1)
def example_result() -> ClosedLoopResult:
    """A real half-second multi-metric run: the common parameter test's example of a result."""
    from repro.experiments.closed_loop.loop import run_experiment  # noqa: PLC0415 (loop imports us)

    return run_experiment("multi_metric", duration_s=0.5)


#: A result of :func:`repro.experiments.closed_loop.run_experiment` (or of the ideal loop).
RESULT = Instance(ClosedLoopResult, example=example_result)


@validate_params({"result": RESULT, "settle_s": Interval(float, 0.0, 3600.0), "min_duration_s": DURATION_S})
def steady_states(
    result: ClosedLoopResult, *, settle_s: float = 2.0, min_duration_s: float = 2.0
) -> pd.DataFrame:
    """Steady states of a run: stretches where a(t) sits on its FSM level, after ``settle_s``.

    One row per stretch: ``start_s``, ``end_s``, ``level``, ``n`` (control periods), the combined
    force's mean and RMS error against the desired force (``combined_mean_N``,
    ``combined_rms_error_N``), the calculated robot force's mean (``robot_force_N``), the measured
    robot share (load cell minus the person's push, ``robot_measured_N``) and its relative error against the calculated
    force (``robot_rel_error``, NaN where the robot force is ~0).

    Parameters
    ----------
    result : ClosedLoopResult
        The run.
    settle_s : float, default 2.0
        Time left out at the start of each stretch, s.
    min_duration_s : float, default 2.0
        Shortest stretch kept (after ``settle_s``), s.

    Returns
    -------
    DataFrame

    Examples
    --------
    On a 12 s run with the ideal force split (:func:`repro.experiments.ideal_loop.run_ideal_loop`,
    fast): one steady state at minimum assistance, from the end of the 5 s transition plus the
    2 s settling time:

    >>> from repro.experiments.closed_loop import steady_states
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=12.0)
    >>> cols = ["start_s", "end_s", "level", "combined_mean_N", "robot_force_N"]
    >>> steady_states(r)[cols].round(1).to_dict("records")
    [{'start_s': 7.0, 'end_s': 12.0, 'level': 0.1, 'combined_mean_N': 49.7, 'robot_force_N': 5.0}]
    """
    df = result.control
    on_level = np.isclose(df["a"].to_numpy(), df["level"].to_numpy(), atol=1e-9)
    level = df["level"].to_numpy()
    rows = []
    start = None
    dt = 1.0 / result.config.control_hz
    for i in range(len(df) + 1):
        ok = i < len(df) and on_level[i] and (start is None or level[i] == level[start])
        if ok and start is None:
            start = i
        if not ok and start is not None:
            first = start + int(round(settle_s / dt))
            if i - first >= int(round(min_duration_s / dt)):
                seg = df.iloc[first:i]
                err = seg["measured_force_N"] - seg["desired_force_N"]
                robot_meas = seg["measured_force_N"] - seg["human_force_N"]
                rf = float(seg["robot_force_N"].mean())
                rows.append(
                    {
                        "start_s": float(seg["t_s"].iloc[0]),
                        "end_s": float(seg["t_s"].iloc[-1]),
                        "level": float(level[start]),
                        "n": int(len(seg)),
                        "combined_mean_N": float(seg["measured_force_N"].mean()),
                        "combined_rms_error_N": float(np.sqrt(np.mean(err**2))),
                        "robot_force_N": rf,
                        "robot_measured_N": float(robot_meas.mean()),
                        "robot_rel_error": (float(abs(robot_meas.mean() - rf) / rf) if rf > 0.5 else np.nan),
                    }
                )
            start = i if (i < len(df) and on_level[i]) else None
    return pd.DataFrame(
        rows,
        columns=[
            "start_s",
            "end_s",
            "level",
            "n",
            "combined_mean_N",
            "combined_rms_error_N",
            "robot_force_N",
            "robot_measured_N",
            "robot_rel_error",
        ],
    )
