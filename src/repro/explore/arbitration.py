"""Callbacks of the notebook ``arbitration_explore_fsm_and_fatigue`` (paper 2).

Three controls, each a function of its knobs that returns the numbers it drew and the Figure:

* :func:`explore_fsm` -- m and f profiles (three levels each), thresholds ``low``/``high``,
  ``dwell_s``, ``transition_s`` -> a(t) through :class:`repro.arbitration.Arbiter` (Sec. II-A);
* :func:`explore_fatigue` -- a lifting schedule, the MVC the chain divides by, T_end, R and the
  activation threshold -> synthetic EMG -> envelope -> activation (Eq. 11) -> f(t) (Eq. 10-12)
  -> a(t), and the time the FSM spends in the high-assistance state;
* :func:`explore_arm` -- four arm joint angles -> force ellipsoid and m (Eq. 5-9, Fig. 4).

:data:`FSM_KNOBS`, :data:`FATIGUE_KNOBS` and :data:`ARM_KNOBS` give each knob's range, step and
default; :func:`repro.explore.explorer` (the widget layer both explorers share) turns a callback
and its knobs into a panel (sliders, then the figure), one line per control in the notebook.
:func:`explorer_overview` draws the three controls at their defaults into one figure (what
papermill saves).
"""

from __future__ import annotations

from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro import limits
from repro._checks import (
    as_int,
    as_positive_float,
    as_unit_interval,
    check_allocation,
    check_count,
    check_sampling_rate,
)
from repro._constraints import (
    DURATION_S,
    RATE_HZ,
    SEED,
    Boolean,
    Instance,
    Interval,
    check_ordered,
    validate_params,
)
from repro.arbitration import HIGH_ASSISTANCE, STATES, Arbiter, interval
from repro.arbitration.fsm import THRESHOLD
from repro.emg import activation, linear_envelope
from repro.explore._widgets import Slider, defaults
from repro.fatigue import FatigueModel
from repro.manipulability import DEFAULT_FLOOR, PoseChain, pose_chain
from repro.synthetic.human import hold_profile, muscle_preset, synthesize_emg

__all__ = [
    "FSM_KNOBS",
    "FATIGUE_KNOBS",
    "ARM_KNOBS",
    "FsmExploration",
    "explore_fsm",
    "FatigueExploration",
    "explore_fatigue",
    "ArmExploration",
    "explore_arm",
    "Overview",
    "explorer_overview",
]

#: Knob tables of :func:`repro.explore.explorer`: name -> :class:`~repro.explore.Slider` or a bool
#: (a checkbox).
FSM_KNOBS = {
    "m1": Slider(0.0, 1.0, 0.05, 0.8),
    "m2": Slider(0.0, 1.0, 0.05, 0.5),
    "m3": Slider(0.0, 1.0, 0.05, 0.2),
    "measure_m": True,
    "f1": Slider(0.0, 1.0, 0.05, 0.1),
    "f2": Slider(0.0, 1.0, 0.05, 0.5),
    "f3": Slider(0.0, 1.0, 0.05, 0.8),
    "measure_f": True,
    "low": Slider(0.05, 0.5, 0.05, 0.3),
    "high": Slider(0.5, 0.95, 0.05, 0.7),
    "dwell_s": Slider(0.0, 20.0, 0.5, 5.0),
    "transition_s": Slider(0.5, 20.0, 0.5, 5.0),
}
FATIGUE_KNOBS = {
    "lift_level": Slider(0.05, 1.0, 0.05, 0.5),
    "lift_s": Slider(1.0, 30.0, 1.0, 10.0),
    "rest_s": Slider(1.0, 30.0, 1.0, 10.0),
    "cycles": Slider(1, 8, 1, 3),
    "mvc": Slider(0.05, 0.5, 0.01, 0.25),
    "t_end_s": Slider(10.0, 150.0, 5.0, 60.0),
    "recovery_rate": Slider(0.0, 1.0, 0.05, 0.1),
    "activation_threshold": Slider(0.0, 0.3, 0.01, 0.05),
}
ARM_KNOBS = {
    "flexion_deg": Slider(-30.0, 180.0, 5.0, 90.0),
    "abduction_deg": Slider(-80.0, 80.0, 5.0, 0.0),
    "rotation_deg": Slider(-90.0, 180.0, 5.0, 90.0),
    "elbow_deg": Slider(0.0, 150.0, 5.0, 90.0),
}


def _three_levels(levels, duration_s: float, rate_hz: float, measured: bool, name: str) -> np.ndarray:
    """A metric profile: three equal holds joined by 2 s cosine ramps; all NaN if not measured."""
    lv = [as_unit_interval(v, f"{name}{i + 1}") for i, v in enumerate(levels)]
    profile = hold_profile([(duration_s / 3.0, v) for v in lv], rate_hz, ramp_s=min(2.0, duration_s / 3.0))
    return profile if measured else np.full(profile.size, np.nan)


def _run_fsm(m: np.ndarray, f: np.ndarray, rate_hz: float, **arbiter_kwargs):
    """(a, level) after each step of a fresh :class:`Arbiter` over the metric samples."""
    arbiter = Arbiter(rate_hz=rate_hz, **arbiter_kwargs)
    a = np.empty(m.size)
    level = np.empty(m.size)
    for k, (mk, fk) in enumerate(zip(m.tolist(), f.tolist())):
        a[k] = arbiter.step(None if mk != mk else mk, None if fk != fk else fk)  # NaN: not measured
        level[k] = arbiter.level
    return a, level


@dataclass(frozen=True)
class FsmExploration:
    """What :func:`explore_fsm` drew.

    Attributes
    ----------
    t_s : numpy.ndarray
        (samples,) time, s, at ``rate_hz``.
    m, f : numpy.ndarray
        (samples,) the metrics fed to the FSM (NaN = not measured).
    a : numpy.ndarray
        (samples,) the arbitration level a(t).
    level : numpy.ndarray
        (samples,) the current state's level.
    rate_hz : float
        The FSM's update rate, Hz.
    time_in_state_s : dict
        Level -> time spent there, s.
    figure : matplotlib.figure.Figure
        What was drawn.

    Examples
    --------
    >>> r = explore_fsm(duration_s=30.0)
    >>> r.t_s.shape, r.rate_hz, round(sum(r.time_in_state_s.values()), 3)
    ((6000,), 200.0, 30.0)
    """

    t_s: np.ndarray
    m: np.ndarray
    f: np.ndarray
    a: np.ndarray
    level: np.ndarray
    rate_hz: float
    time_in_state_s: dict
    figure: object

    def frame(self, every: int = 10) -> pd.DataFrame:
        """The drawn curves, every ``every``-th sample."""
        s = slice(None, None, as_int(every, "every", minimum=1))
        return pd.DataFrame(
            {"t_s": self.t_s[s], "m": self.m[s], "f": self.f[s], "a": self.a[s], "level": self.level[s]}
        )


def _time_in_states(level: np.ndarray, rate_hz: float) -> dict:
    return {float(v): float(np.count_nonzero(level == v) / rate_hz) for v in sorted(set(STATES.values()))}


def _draw_fsm(ax, r: FsmExploration, low: float, high: float) -> pd.DataFrame:
    """The FSM panel (the plotting convention: draw, return the sidecar rows drawn, :meth:`FsmExploration.frame`)."""
    ax.axhspan(low, high, color="0.93", lw=0, zorder=0)
    ax.plot(r.t_s, r.m, color="tab:blue", lw=1, label="m")
    ax.plot(r.t_s, r.f, color="tab:green", lw=1, label="f")
    ax.plot(r.t_s, r.level, color="0.5", lw=1, ls=":", label="state level")
    ax.plot(r.t_s, r.a, color="tab:red", lw=2, label="a(t)")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("value")
    high_s = r.time_in_state_s[HIGH_ASSISTANCE]
    ax.set_title(f"FSM: thresholds {low:g}/{high:g} (shaded middle), {high_s:.1f} s at a = 0.9")
    ax.legend(loc="upper right", ncol=4, fontsize=7)
    return r.frame()


_LEVEL = Interval(float, 0.0, 1.0)
_NONNEG_S = Interval(float, 0.0, limits.MAX_DURATION_S)
_ANGLE_DEG = Interval(float, -360.0, 360.0)


@validate_params(
    {
        **{name: _LEVEL for name in ("m1", "m2", "m3", "f1", "f2", "f3")},
        "measure_m": Boolean(),
        "measure_f": Boolean(),
        "low": THRESHOLD,
        "high": THRESHOLD,
        "dwell_s": _NONNEG_S,
        "transition_s": DURATION_S,
        "duration_s": DURATION_S,
        "rate_hz": RATE_HZ,
    }
)
def explore_fsm(
    m1=0.8,
    m2=0.5,
    m3=0.2,
    measure_m=True,
    f1=0.1,
    f2=0.5,
    f3=0.8,
    measure_f=True,
    low=0.3,
    high=0.7,
    dwell_s=5.0,
    transition_s=5.0,
    *,
    duration_s=90.0,
    rate_hz=200.0,
) -> FsmExploration:
    """m and f profiles and the FSM's timing -> a(t) (paper 2, Sec. II-A, Fig. 3, Eq. 1-2).

    Parameters
    ----------
    m1, m2, m3 : float, default 0.8, 0.5, 0.2
        Manipulability over three equal thirds of the run, in [0, 1], joined by 2 s cosine ramps.
    measure_m : bool, default True
        False makes m "not measured" (single-metric arbitration).
    f1, f2, f3 : float, default 0.1, 0.5, 0.8
        Fatigue over the three thirds, in [0, 1].
    measure_f : bool, default True
        False makes f "not measured".
    low, high : float, default 0.3, 0.7
        Interval thresholds, ``0 < low < high < 1`` (the paper's).
    dwell_s : float, default 5.0
        Minimum time in a state after a transition starts, s (paper: 5).
    transition_s : float, default 5.0
        Duration of a transition, s (paper: 5).
    duration_s : float, default 90.0
        Length of the run, s.
    rate_hz : float, default 200.0
        The FSM's update rate, Hz (paper: 200).

    Returns
    -------
    FsmExploration

    Examples
    --------
    >>> r = explore_fsm(duration_s=30.0)
    >>> sorted(level for level, s in r.time_in_state_s.items() if s > 0)   # levels visited
    [0.1, 0.3, 0.6, 0.9]
    """
    duration_s = as_positive_float(duration_s, "duration_s")
    rate_hz = as_positive_float(rate_hz, "rate_hz")
    check_ordered("explore_fsm", "low", low, "high", high)
    # the FSM steps sample by sample
    check_count(duration_s * rate_hz, f"duration_s={duration_s:g} s at rate_hz={rate_hz:g} Hz")
    m = _three_levels((m1, m2, m3), duration_s, rate_hz, measure_m, "m")
    f = _three_levels((f1, f2, f3), duration_s, rate_hz, measure_f, "f")
    timing = dict(low=low, high=high, dwell_s=dwell_s, transition_s=transition_s)
    a, level = _run_fsm(m, f, rate_hz, **timing)
    t = np.arange(m.size) / rate_hz
    fig, ax = plt.subplots(figsize=(9, 3.2))
    r = FsmExploration(t, m, f, a, level, rate_hz, _time_in_states(level, rate_hz), fig)
    _draw_fsm(ax, r, float(low), float(high))
    fig.tight_layout()
    return r


@dataclass(frozen=True)
class FatigueExploration:
    """What :func:`explore_fatigue` drew, each array (ticks,) at ``rate_hz``.

    Attributes
    ----------
    t_s : numpy.ndarray
        Time, s.
    activation_true : numpy.ndarray
        The person's true activation.
    activation : numpy.ndarray
        The activation the chain measures (envelope / ``mvc``).
    f : numpy.ndarray
        The fatigue (Eq. 10).
    a, level : numpy.ndarray
        The arbitration level and the FSM state's level.
    rate_hz : float
        Control rate, Hz.
    time_high_s : float
        Time in the high-assistance state, s.
    capacity_s : float
        C_F (Eq. 12), s.
    figure : matplotlib.figure.Figure
        What was drawn.

    Examples
    --------
    >>> r = explore_fatigue(cycles=1, lift_s=5.0, rest_s=5.0)   # rest, lift, rest: 15 s
    >>> r.t_s.shape, round(r.capacity_s, 2)
    ((3000,), 3.63)
    """

    t_s: np.ndarray
    activation_true: np.ndarray
    activation: np.ndarray
    f: np.ndarray
    a: np.ndarray
    level: np.ndarray
    rate_hz: float
    time_high_s: float
    capacity_s: float
    figure: object

    def frame(self, every: int = 10) -> pd.DataFrame:
        """The drawn curves, every ``every``-th control tick."""
        s = slice(None, None, as_int(every, "every", minimum=1))
        cols = ("t_s", "activation_true", "activation", "f", "a", "level")
        return pd.DataFrame({c: getattr(self, c)[s] for c in cols})


def _fatigue_signals(lift_level, lift_s, rest_s, cycles, muscle, fs, seed):
    """(true activation, raw EMG) of a lifting schedule at ``fs``; the person's MVC is the preset's."""
    lift_level = as_unit_interval(lift_level, "lift_level")
    lift_s = as_positive_float(lift_s, "lift_s")
    rest_s = as_positive_float(rest_s, "rest_s")
    cycles = as_int(cycles, "cycles", minimum=1)
    a_true = hold_profile([(rest_s, 0.03), (lift_s, lift_level)] * cycles + [(rest_s, 0.03)], fs)
    return a_true, synthesize_emg(a_true, fs, muscle, seed=seed).emg


def _draw_fatigue(ax, r: FatigueExploration, threshold: float, mvc: float) -> pd.DataFrame:
    """The fatigue panel; returns the sidecar rows drawn (:meth:`FatigueExploration.frame`)."""
    ax.plot(r.t_s, r.activation_true, color="0.6", lw=1, label="true activation")
    ax.plot(r.t_s, r.activation, color="gold", lw=1, label=f"activation (envelope / {mvc:g} mV)")
    ax.axhline(threshold, color="tab:red", lw=0.8, ls="--", label=f"A_th {threshold:g}")
    ax.plot(r.t_s, r.f, color="tab:green", lw=2, label="fatigue f")
    ax.plot(r.t_s, r.a, color="tab:purple", lw=1.5, label="a(t), f only")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("value")
    ax.set_title(f"fatigue (C_F = {r.capacity_s:.2f} s): {r.time_high_s:.1f} s in the high-assistance state")
    ax.legend(loc="upper right", ncol=3, fontsize=7)
    return r.frame()


@validate_params(
    {
        "lift_level": _LEVEL,
        "lift_s": DURATION_S,
        "rest_s": _NONNEG_S,
        "cycles": Interval(int, 1, limits.MAX_TRIALS),
        "mvc": Interval(float, 0.0, limits.MAX_MAGNITUDE, closed="neither"),
        "t_end_s": DURATION_S,
        "recovery_rate": Interval(float, 0.0, 100.0),
        "activation_threshold": _LEVEL,
        "muscle": Instance(str),
        "m": [_LEVEL, None],
        "fs": RATE_HZ,
        "rate_hz": RATE_HZ,
        "seed": SEED,
    }
)
def explore_fatigue(
    lift_level=0.5,
    lift_s=10.0,
    rest_s=10.0,
    cycles=3,
    mvc=0.25,
    t_end_s=60.0,
    recovery_rate=0.1,
    activation_threshold=0.05,
    *,
    muscle="anterior_deltoid",
    m=None,
    fs=1500.0,
    rate_hz=200.0,
    seed=0,
) -> FatigueExploration:
    """Activation schedule and fatigue-model knobs -> f(t) and time in high assistance (Eq. 10-12).

    The person lifts ``cycles`` times (rest, lift, ..., rest); synthetic EMG of ``muscle`` (its
    preset MVC is the person's true one) goes through the paper's envelope, is divided by ``mvc``
    (the calibrated MVC, Eq. 11) and integrated by :class:`repro.fatigue.FatigueModel`; f at each
    control tick drives the FSM (with ``m``, or fatigue only).

    Parameters
    ----------
    lift_level : float, default 0.5
        Activation of each lift, in [0, 1] (rests at 0.03).
    lift_s, rest_s : float, default 10.0
        Durations of a lift and of a rest, s.
    cycles : int, default 3
        Number of lifts.
    mvc : float, default 0.25
        The MVC the chain divides the envelope by, mV.
    t_end_s : float, default 60.0
        Endurance time giving C_F (Eq. 12), s.
    recovery_rate : float, default 0.1
        Recovery rate R, 1/s (paper: 0.1 or 0.5).
    activation_threshold : float, default 0.05
        A_th of Eq. (10), in [0, 1].
    muscle : str, default "anterior_deltoid"
        Muscle preset of :data:`repro.synthetic.human.MUSCLES`.
    m : float, optional
        Constant manipulability in [0, 1] fed to the FSM; None: not measured.
    fs : float, default 1500.0
        EMG sampling rate, Hz (Nyquist above 450 Hz).
    rate_hz : float, default 200.0
        The FSM's update rate, Hz.
    seed : int, default 0
        Seed of the EMG noise.

    Returns
    -------
    FatigueExploration

    Examples
    --------
    >>> r = explore_fatigue(lift_level=0.8, cycles=1, lift_s=5.0, rest_s=5.0)
    >>> bool(r.f.max() > 0), bool(r.f[-1] < r.f.max())   # f rises in the lift, recovers after
    (True, True)
    """
    fs = check_sampling_rate(fs, "fs", above_hz=450.0)
    rate_hz = as_positive_float(rate_hz, "rate_hz")
    # the EMG of the whole schedule, its envelope, activation and fatigue are held at once
    check_allocation(
        (int(cycles * (lift_s + rest_s) * fs) + int(rest_s * fs) + 1,),
        f"cycles={cycles}, lift_s={lift_s:g}, rest_s={rest_s:g}, fs={fs:g}",
        copies=6,
    )
    a_true, emg = _fatigue_signals(lift_level, lift_s, rest_s, cycles, muscle_preset(muscle).name, fs, seed)
    measured = activation(linear_envelope(emg, fs), as_positive_float(mvc, "mvc"))
    model = FatigueModel.from_endurance(
        t_end_s,
        as_positive_float(recovery_rate, "recovery_rate", allow_zero=True),
        as_unit_interval(activation_threshold, "activation_threshold"),
    )
    v = model.simulate(measured, fs)
    n_ticks = int(a_true.size * rate_hz / fs)
    if n_ticks < 1:
        raise ValueError("the schedule is shorter than one control period")
    idx = np.minimum(((np.arange(n_ticks) + 1) * fs / rate_hz).astype(int) - 1, a_true.size - 1)
    f = v[idx]
    m_arr = np.full(n_ticks, np.nan if m is None else as_unit_interval(m, "m"))
    a, level = _run_fsm(m_arr, f, rate_hz)
    time_high = float(np.count_nonzero(level == HIGH_ASSISTANCE) / rate_hz)
    fig, ax = plt.subplots(figsize=(9, 3.2))
    t = (idx + 1) / fs
    r = FatigueExploration(
        t, a_true[idx], measured[idx], f, a, level, rate_hz, time_high, model.capacity, fig
    )
    _draw_fatigue(ax, r, model.activation_threshold, float(mvc))
    fig.tight_layout()
    return r


@dataclass(frozen=True)
class ArmExploration:
    """What :func:`explore_arm` drew.

    Attributes
    ----------
    chain : PoseChain
        The pose's whole chain: positions, angles, floored SVD, terms of Eq. 9, raw and normalised
        m (:class:`repro.manipulability.PoseChain`).
    interval : str
        The FSM interval of the normalised m (``"low"``, ``"middle"``, ``"high"``).
    figure : matplotlib.figure.Figure
        What was drawn.

    Examples
    --------
    >>> r = explore_arm()   # the medium pose
    >>> r.interval, sorted(vars(r.chain))[:3]
    ('middle', ['elbow', 'jacobian', 'm_norm'])
    """

    chain: PoseChain
    interval: str
    figure: object

    def frame(self) -> pd.DataFrame:
        """One row per ellipsoid axis (see :meth:`PoseChain.frame`)."""
        return self.chain.frame()


def _draw_arm(ax3d, ax_bar, c: PoseChain, interval: str) -> pd.DataFrame:
    """The arm panels (ellipsoid, terms of Eq. 9); returns the sidecar rows drawn (:meth:`PoseChain.frame`)."""
    sphere_u, sphere_v = np.meshgrid(np.linspace(0, 2 * np.pi, 24), np.linspace(0, np.pi, 12))
    unit = np.stack(
        [np.cos(sphere_u) * np.sin(sphere_v), np.sin(sphere_u) * np.sin(sphere_v), np.cos(sphere_v)]
    )
    scale = 0.04  # m of drawing per rad/m
    ell = np.einsum("ij,j...->i...", c.terms.axes * (scale * c.terms.sqrt_sigma), unit)
    ax3d.plot_surface(*(ell + c.wrist[:, None, None]), color="tab:orange", alpha=0.35, lw=0)
    pts = np.stack([np.zeros(3), c.elbow, c.wrist])
    ax3d.plot(*pts.T, "-o", color="k", lw=2)
    ax3d.plot(
        [c.wrist[0]] * 2,
        [c.wrist[1]] * 2,
        c.wrist[2] + scale * c.m_raw * np.array([-1, 1]),
        color="tab:red",
        lw=2.5,
    )
    for setter in (ax3d.set_xlim, ax3d.set_ylim, ax3d.set_zlim):
        setter(-0.6, 0.6)
    ax3d.set_xlabel("x (m)")
    ax3d.set_ylabel("y (m)")
    ax3d.set_zlabel("z (m)")
    ax3d.set_title(f"force ellipsoid (x{scale:g} m per rad/m) and m along z (red)")
    ax_bar.bar([f"|u{i + 1},z| / s{i + 1}" for i in range(3)], c.terms.terms, color="tab:red")
    ax_bar.set_ylabel("term of Eq. (9) (rad/m)")
    ax_bar.set_title(f"m = {c.m_raw:.2f} rad/m, normalised {c.m_norm:.2f} ({interval})")
    return c.frame()


@validate_params(
    {
        "flexion_deg": _ANGLE_DEG,
        "abduction_deg": _ANGLE_DEG,
        "rotation_deg": _ANGLE_DEG,
        "elbow_deg": _ANGLE_DEG,
        "floor": Interval(float, 0.0, 1e6),
    }
)
def explore_arm(
    flexion_deg=90.0, abduction_deg=0.0, rotation_deg=90.0, elbow_deg=90.0, *, floor=DEFAULT_FLOOR
):
    """Four arm joint angles -> force ellipsoid and m along z (paper 2, Eq. 5-9, Fig. 4).

    Parameters
    ----------
    flexion_deg, abduction_deg, rotation_deg, elbow_deg : float, default 90, 0, 90, 90
        Joint angles of our arm model, degrees (:mod:`repro.manipulability.arm`; 90/0/90/90 is the
        medium pose).
    floor : float, default 0.1
        Singular-value floor of Eq. (9), m/rad.

    Returns
    -------
    ArmExploration

    Examples
    --------
    >>> explore_arm(elbow_deg=45.0).interval, explore_arm().interval
    ('low', 'middle')
    """
    q = np.deg2rad([float(v) for v in (flexion_deg, abduction_deg, rotation_deg, elbow_deg)])
    c = pose_chain(q, floor=floor)
    where = interval(c.m_norm)
    fig = plt.figure(figsize=(9, 3.6))
    ax3d = fig.add_subplot(1, 2, 1, projection="3d")
    ax_bar = fig.add_subplot(1, 2, 2)
    _draw_arm(ax3d, ax_bar, c, where)
    fig.tight_layout()
    return ArmExploration(c, where, fig)


@dataclass(frozen=True)
class Overview:
    """The three controls at their defaults (:func:`explorer_overview`).

    Attributes
    ----------
    fsm : FsmExploration
        :func:`explore_fsm` at its defaults.
    fatigue : FatigueExploration
        :func:`explore_fatigue` at its defaults.
    arm : ArmExploration
        :func:`explore_arm` at its defaults.
    figure : matplotlib.figure.Figure
        One figure with a row each.
    data : dict
        The sidecar panels ``fsm``, ``fatigue``, ``arm`` (DataFrames).

    Examples
    --------
    >>> overview = explorer_overview()  # doctest: +SKIP
    >>> sorted(overview.data)  # doctest: +SKIP
    ['arm', 'fatigue', 'fsm']
    >>> import dataclasses
    >>> [f.name for f in dataclasses.fields(Overview)]
    ['fsm', 'fatigue', 'arm', 'figure', 'data']
    """

    fsm: FsmExploration
    fatigue: FatigueExploration
    arm: ArmExploration
    figure: object
    data: dict


@validate_params({"seed": SEED})
def explorer_overview(seed=0) -> Overview:
    """Run the three controls with their default knobs and draw them into one figure.

    Parameters
    ----------
    seed : int, default 0
        Seed of the synthetic EMG of :func:`explore_fatigue`.

    Returns
    -------
    Overview

    Examples
    --------
    >>> overview = explorer_overview(seed=0)  # doctest: +SKIP
    >>> len(overview.figure.axes) >= 3  # doctest: +SKIP
    True
    >>> defaults(FSM_KNOBS)["dwell_s"], defaults(FATIGUE_KNOBS)["cycles"]   # the knobs it runs at
    (5.0, 3)
    """
    fsm = explore_fsm(**defaults(FSM_KNOBS))
    fatigue = explore_fatigue(**defaults(FATIGUE_KNOBS), seed=seed)
    arm = explore_arm(**defaults(ARM_KNOBS))
    for r in (fsm, fatigue, arm):
        plt.close(r.figure)
    fig = plt.figure(figsize=(11, 10))
    grid = fig.add_gridspec(3, 2)
    data = {
        "fsm": _draw_fsm(
            fig.add_subplot(grid[0, :]), fsm, FSM_KNOBS["low"].default, FSM_KNOBS["high"].default
        ),
        "fatigue": _draw_fatigue(
            fig.add_subplot(grid[1, :]),
            fatigue,
            FATIGUE_KNOBS["activation_threshold"].default,
            FATIGUE_KNOBS["mvc"].default,
        ),
        "arm": _draw_arm(
            fig.add_subplot(grid[2, 0], projection="3d"), fig.add_subplot(grid[2, 1]), arm.chain, arm.interval
        ),
    }
    fig.tight_layout()
    return Overview(fsm, fatigue, arm, fig, data)
