"""The demonstrations of a teaching session: the reference perturbed by fatigue, trial by trial,
with their truth (see :mod:`repro.synthetic.demonstrations`)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.interpolate import CubicSpline
from scipy.ndimage import gaussian_filter1d
from scipy.signal import butter, sosfiltfilt

from repro._checks import as_float_array, as_positive_float, check_sampling_rate
from repro.sim.scene import TaskScene
from repro.synthetic.demonstrations.measures import TREMOR_BAND_HZ
from repro.synthetic.demonstrations.reference import _joint_reference
from repro.synthetic.session import TeachingSession

__all__ = ["Demonstrations", "make_demonstrations", "SAG_M", "UNDERSHOOT_M"]

#: Sag (m) of the lifted segments at full fatigue and ``systematic = 1``.
SAG_M = 0.01
#: Shortfall (m) of the pokes, towards O, at full fatigue and ``systematic = 1``.
UNDERSHOOT_M = 0.005


@dataclass(frozen=True)
class Demonstrations:
    """A synthetic teaching session's demonstrations with their ground truth (see module doc).

    Examples
    --------
    >>> from repro.synthetic.demonstrations import make_demonstrations
    >>> from repro.synthetic.session import make_session
    >>> demos = make_demonstrations(make_session(0), fs=25.0, trials=[1, 30])
    >>> demos.n_trials, demos.paper_joint_names, demos.joints[0].shape[1], demos.tip[0].shape[1]
    (2, ('S0', 'S1', 'E0', 'E1', 'W1', 'W2', 'W3'), 7, 3)
    """

    fs: float
    joint_names: tuple[str, ...]
    paper_joint_names: tuple[str, ...]
    joints: list
    times: list
    tip: list
    phase_s: list
    deviation: list
    tremor: list
    fatigue: np.ndarray
    durations_s: np.ndarray
    tremor_rms_m: np.ndarray
    deviation_rms_m: np.ndarray
    reference_joints: np.ndarray
    reference_tip: np.ndarray
    reference_times: np.ndarray
    reference_events: pd.DataFrame
    scene: TaskScene
    pen_offset: np.ndarray
    seed: int
    params: dict = field(default_factory=dict)
    systematic: list = field(default_factory=list)

    @property
    def n_trials(self) -> int:
        return len(self.joints)


def _band_noise(rng: np.random.Generator, n: int, fs: float) -> np.ndarray:
    """(n, 3) zero-phase 8-12 Hz band-limited Gaussian noise, unit RMS per axis."""
    pad = int(fs)  # one second each side: no filter transients inside the trial
    sos = butter(4, TREMOR_BAND_HZ, btype="bandpass", fs=fs, output="sos")
    x = sosfiltfilt(sos, rng.standard_normal((n + 2 * pad, 3)), axis=0)[pad : pad + n]
    return x / np.sqrt(np.mean(x**2, axis=0))


def _smooth_noise(rng: np.random.Generator, n: int, fs: float, sigma_s: float) -> np.ndarray:
    """(n, 3) smooth Gaussian noise (Gaussian filter of ``sigma_s`` s), unit RMS per axis."""
    pad = int(4 * sigma_s * fs) + 1
    x = gaussian_filter1d(rng.standard_normal((n + 2 * pad, 3)), sigma_s * fs, axis=0)
    x = x[pad : pad + n]
    return x / np.sqrt(np.mean(x**2, axis=0))


def _checked_scene_and_offset(scene, pen_offset) -> tuple[TaskScene, tuple]:
    """The scene (default :class:`TaskScene`) and the pen offset as a tuple of 3 floats (m)."""
    scene = TaskScene() if scene is None else scene
    if not isinstance(scene, TaskScene):
        raise TypeError(f"scene must be a TaskScene, got {type(scene).__name__}")
    offset = as_float_array(pen_offset, "pen_offset", ndim=1)
    if len(offset) != 3:
        raise ValueError(f"pen_offset must have 3 entries, got {len(offset)}")
    return scene, tuple(float(v) for v in offset)


def _check_amplitudes(**values) -> dict:
    """Each (at F = 0, increase at F = 1) pair of :func:`make_demonstrations` as a checked (2,) array."""
    pairs = {}
    for name, value in values.items():
        v = as_float_array(value, name, ndim=1)
        if v.shape != (2,) or np.any(v < 0):
            raise ValueError(f"{name} must be two non-negative numbers (base, increase), got {value!r}")
        pairs[name] = v
    return pairs


def _systematic_offset(scene, ref_tip, soft_gap, contact, rest, amount: float) -> np.ndarray:
    """(n, 3) systematic error (m) of a trial: sag where lifted, shortfall of the pokes (module doc).

    ``amount`` = systematic severity x the trial's fatigue."""
    out = np.zeros((len(ref_tip), 3))
    h = scene.hover_height
    out[:, 2] = -min(amount * SAG_M, 0.9 * h) * soft_gap / h
    towards = np.asarray(scene.obstacle_xy, dtype=float) - ref_tip[:, :2]
    norm = np.linalg.norm(towards, axis=1, keepdims=True)
    unit = np.divide(towards, norm, out=np.zeros_like(towards), where=norm > 1e-9)
    out[:, :2] = amount * UNDERSHOOT_M * (contact * (1 - rest))[:, None] * unit
    return out


def _trial(robot, rng, dur, fs, rms, smoothing, scene, ref, splines):
    """One fatigued trial: (joints, times, tip, phase, deviation, tremor, systematic) of duration
    ``dur`` s at ``fs`` Hz, with the amplitudes ``rms`` (tremor_m, deviation_m, warp, twist_rad,
    systematic) of its fatigue; ``splines`` interpolate the reference joints and tip over the
    reference time."""
    path = ref.path
    n = int(round(dur * fs)) + 1
    t = np.arange(n) / fs
    u = t / t[-1]
    a = rng.normal(0.0, rms["warp"], 3)
    if np.abs(a).sum() > 0.6:
        a *= 0.6 / np.abs(a).sum()
    m = np.arange(1, 4)
    phi = u + (a * np.sin(np.pi * np.outer(u, m)) / (np.pi * m)).sum(axis=1)
    tau = np.clip(phi, 0, 1) * path.times[-1]
    contact = np.interp(tau, path.times, path.contact)
    rest = np.interp(tau, path.times, path.rest)
    gap = np.interp(tau, path.times, path.gap)
    dev = _smooth_noise(rng, n, fs, smoothing)
    env_h = (1 - 0.7 * contact) * (1 - rest)
    dev[:, :2] *= rms["deviation_m"] * env_h[:, None]
    # Vertically the height above the surface is scaled by a log-normal factor (on the gap softly
    # capped at the hover height), so the pen hovers higher or lower when tired but never goes
    # through the table or O's top.
    h = scene.hover_height
    soft_gap = gap * h / (gap**4 + h**4) ** 0.25  # = (gap^-4 + h^-4)^(-1/4)
    dev[:, 2] = soft_gap * np.expm1(rms["deviation_m"] / h * dev[:, 2])
    trem = rms["tremor_m"] * _band_noise(rng, n, fs)
    trem[:, :2] *= (1 - rest)[:, None]
    scale = np.hypot(gap, 4 * rms["tremor_m"])  # 0 only where the gap and the tremor are both 0
    trem[:, 2] *= gap / np.where(scale > 0, scale, 1.0)
    twist = rms["twist_rad"] * _smooth_noise(rng, n, fs, smoothing)[:, 0] * (1 - rest)
    offset_x = dev + trem
    sys_x = np.zeros((n, 3))
    if rms["systematic"] > 0:  # skipped when off, so the default output stays bit-identical
        sys_x = _systematic_offset(scene, splines[1](tau), soft_gap, contact, rest, rms["systematic"])
        offset_x = offset_x + sys_x
    # Pseudo-inverse at the nearest reference sample (the path moves < 1 cm per sample).
    k = np.clip(np.rint(tau * fs).astype(int), 0, len(path.times) - 1)
    q = splines[0](tau) + np.einsum("nij,nj->ni", ref.pinv[k], offset_x)
    q[:, 6] += twist
    target = splines[1](tau) + offset_x
    q = _newton_step(robot, q, target, ref.pinv[k])
    return q, t, robot.tip_path(q), tau, dev, trem, sys_x


def _session_trials(session, fs, offset, scene, ref, amounts, chosen) -> list:
    """Every trial of :func:`make_demonstrations` (or the ``chosen`` ones, in their order), each
    from its own random stream; ``amounts``: the checked amplitude pairs, systematic, smoothing."""
    from repro.sim.baxter import Baxter  # noqa: PLC0415

    path, pairs = ref.path, amounts["pairs"]
    splines = (CubicSpline(path.times, ref.joints, axis=0), CubicSpline(path.times, path.tip, axis=0))
    trials = []
    with Baxter(pen_offset=offset) as robot:
        for i, (f, dur) in enumerate(zip(session.fatigue, session.durations_s)):
            if chosen is not None and i + 1 not in chosen:
                continue
            rms = {name: pairs[name][0] + pairs[name][1] * f for name in pairs}
            rms["systematic"] = amounts["systematic"] * f
            rng = session.rng("demo", i + 1)
            trials.append(_trial(robot, rng, dur, fs, rms, amounts["smoothing"], scene, ref, splines))
    if chosen is not None:  # the loop ran in session order; return the trials in the asked order
        order = sorted(chosen)
        trials = [trials[order.index(t)] for t in chosen]
    return trials


def make_demonstrations(
    session: TeachingSession,
    fs: float = 50.0,
    *,
    scene: TaskScene | None = None,
    pen_offset=None,
    tremor_m=(1e-4, 1.5e-3),
    deviation_m=(2e-3, 1.2e-2),
    warp=(0.05, 0.25),
    twist_rad=(0.02, 0.08),
    deviation_smoothing_s: float = 0.35,
    systematic: float = 0.0,
    trials=None,
) -> Demonstrations:
    """Generate one session's demonstrations (joint trajectories of Baxter's right arm) and truth.

    Parameters
    ----------
    session : the teaching session (fatigue ``F_i`` and durations ``T_i`` per trial, seed).
    fs : joint-recording rate, Hz (> 24 Hz so the 8-12 Hz tremor is below Nyquist).
    scene : the task scene (default :class:`TaskScene`).
    pen_offset : (3,) pen tip in the gripper frame, m (default ``repro.sim.baxter.DEFAULT_PEN_OFFSET``).
    tremor_m : (at F = 0, increase at F = 1) RMS of the 8-12 Hz tremor per axis, m.
    deviation_m : (at F = 0, increase at F = 1) RMS of the smooth path deviation per axis, m.
    warp : (at F = 0, increase at F = 1) s.d. of the time-warp coefficients (dimensionless).
    twist_rad : (at F = 0, increase at F = 1) RMS of the smooth extra turn of the wrist W3 about
        the pen, rad (the pen is coaxial with W3, so the turn leaves the tip in place).
    deviation_smoothing_s : time scale of the path deviation, s.
    systematic : severity of the systematic error (dimensionless, >= 0; 0: off, the default): at
        full fatigue and 1 the lifted segments sag by :data:`SAG_M` and the pokes fall short by
        :data:`UNDERSHOOT_M` (see the module doc).
    trials : optional 1-based trial numbers to generate (default all), each the same as in the full
        session; the per-trial lists hold them in this order (``params["trials"]``).

    Returns
    -------
    :class:`Demonstrations` (see the module doc for every field).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.demonstrations import make_demonstrations, path_deviation
    >>> from repro.synthetic.session import make_session
    >>> demos = make_demonstrations(make_session(0), fs=25.0, trials=[1, 30])
    >>> dev = [np.median(path_deviation(tip, demos.reference_tip)) * 1000 for tip in demos.tip]
    >>> print(f"median deviation from the clean path: {dev[0]:.1f} mm (rested), {dev[1]:.1f} mm (fatigued)")
    median deviation from the clean path: 1.8 mm (rested), 9.6 mm (fatigued)
    """
    from repro.sim.baxter import DEFAULT_PEN_OFFSET  # noqa: PLC0415

    if not isinstance(session, TeachingSession):
        raise TypeError(f"session must be a TeachingSession, got {type(session).__name__}")
    fs = check_sampling_rate(fs, "fs", above_hz=TREMOR_BAND_HZ[1])
    scene, offset = _checked_scene_and_offset(scene, DEFAULT_PEN_OFFSET if pen_offset is None else pen_offset)
    pairs = _check_amplitudes(tremor_m=tremor_m, deviation_m=deviation_m, warp=warp, twist_rad=twist_rad)
    smoothing = as_positive_float(deviation_smoothing_s, "deviation_smoothing_s")
    systematic = as_positive_float(systematic, "systematic", allow_zero=True)
    base_s = float(session.params.get("base_duration_s", 20.0))
    chosen = _checked_trials(trials, session.n_trials)
    ref = _joint_reference(scene, offset, base_s, fs)
    path = ref.path
    trials = _session_trials(
        session, fs, offset, scene, ref, dict(pairs=pairs, systematic=systematic, smoothing=smoothing), chosen
    )
    joints, times, tips, phases, devs, trems, syss = (list(x) for x in zip(*trials))
    rms = {name: np.array([v[0] + v[1] * f for f in session.fatigue]) for name, v in pairs.items()}
    return Demonstrations(
        fs=fs,
        joint_names=ref.joint_names,
        paper_joint_names=ref.paper_joint_names,
        joints=joints,
        times=times,
        tip=tips,
        phase_s=phases,
        deviation=devs,
        tremor=trems,
        fatigue=np.asarray(session.fatigue, dtype=float).copy(),
        durations_s=np.asarray(session.durations_s, dtype=float).copy(),
        tremor_rms_m=rms["tremor_m"],
        deviation_rms_m=rms["deviation_m"],
        reference_joints=ref.joints.copy(),
        reference_tip=path.tip.copy(),
        reference_times=path.times.copy(),
        reference_events=path.events.copy(),
        scene=scene,
        pen_offset=np.array(offset),
        seed=session.seed,
        params=_params(pairs, rms, smoothing, base_s, ref, systematic, chosen),
        systematic=syss,
    )


def _params(pairs, rms, smoothing, base_s, ref, systematic, chosen) -> dict:
    """The generator's settings recorded on :class:`Demonstrations` (the optional ones only when set,
    so the default output is unchanged)."""
    return dict(
        **{name: tuple(v) for name, v in pairs.items()},
        twist_rms_rad=rms["twist_rad"],
        deviation_smoothing_s=smoothing,
        base_duration_s=base_s,
        reference_ik_max_error_m=float(ref.error_m.max()),
        **({"systematic": systematic} if systematic > 0 else {}),
        **({"trials": tuple(chosen)} if chosen is not None else {}),
    )


def _checked_trials(trials, n_trials: int) -> list | None:
    """``trials`` as a list of distinct 1-based ints within 1..n_trials (None stays None)."""
    if trials is None:
        return None
    values = np.atleast_1d(np.asarray(trials))
    if values.size == 0 or values.ndim != 1 or not np.issubdtype(values.dtype, np.integer):
        raise ValueError(f"trials must be a non-empty sequence of trial numbers, got {trials!r}")
    chosen = [int(t) for t in values]
    if len(set(chosen)) != len(chosen) or min(chosen) < 1 or max(chosen) > n_trials:
        raise ValueError(f"trials must be distinct numbers in 1..{n_trials}, got {chosen}")
    return chosen


def _newton_step(robot, q, target, pinv) -> np.ndarray:
    """One Gauss-Newton correction of the tip towards ``target`` with the given pseudo-inverses."""
    tip = robot.tip_path(q)
    q = q + np.einsum("nij,nj->ni", pinv, target - tip)
    return np.clip(q, robot.lower, robot.upper)
