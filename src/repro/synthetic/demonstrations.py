"""Synthetic demonstrations of paper 1's teaching task (Sec. 5.2): 30 trials of Baxter's 7 right-arm
joint angles, degraded by the demonstrator's latent fatigue, with the clean reference as the truth.

Model (the paper gives none; ours, documented here once)
---------------------------------------------------------
* **Clean reference** (the paper's "desirable condition where little fatigue exists"):
  :func:`reference_path` builds a smooth pen-tip path rest -> A -> (around O) -> B -> (around O) ->
  C -> (over O) -> rest in the :class:`~repro.sim.scene.TaskScene`.  Each move between two stops
  (rest, A, B, C) is a cubic spline through via points (lift, arcs at the circles' ring radius
  around O at hover height, descent), traversed with a minimum-jerk time law along its arc length
  (zero velocity and acceleration at every stop); the pen dwells 0.4 s on each circle and 0.5 s on
  the rest place.  Its duration is the session's unfatigued one (``base_duration_s``, 20 s).
  The reference is solved by IK once (Baxter, pen pointing straight down, tip error < 0.1 mm;
  the redundancy resolved by a settled null-space pull to the rest pose, whose W3 entry turns by
  0.3 sin(2 pi t / T) rad -- the demonstrator turning the gripper about the pen, which leaves
  the tip in place) and cached per (scene, pen offset, duration, rate).
* **Trial i** with latent fatigue ``F_i`` and duration ``T_i`` (from the shared
  :class:`~repro.synthetic.session.TeachingSession`; every draw from ``session.rng("demo", i)``):

  - *timing*: sample ``k`` at ``t = k / fs`` shows the reference at phase
    ``phi(u) = u + sum_{m=1..3} a_m sin(pi m u) / (pi m)``, ``u = t / T_i``, with
    ``a_m ~ N(0, warp_sd(F_i))``, ``warp_sd = warp[0] + warp[1] * F_i`` (sum of |a_m| capped at
    0.6 so time never runs backwards): slower (``T_i``) and more unevenly paced when tired;
  - *path deviation*: a smooth (0.35 s Gaussian-filtered) random offset of RMS
    ``d_i = deviation[0] + deviation[1] * F_i`` (m): horizontally, vanishing at the rest place
    and reduced to 30 % where the pen touches (circles); vertically, the tip moves by
    ``g' * (exp(d_i / h * z) - 1)`` with ``g`` the height above the surface below, ``h`` the
    hover height, ``g' = (g^-4 + h^-4)^(-1/4)`` (a soft min(g, h)) and ``z`` the smooth unit
    noise, so a tired pen hovers higher or lower but never goes through the table or O's top;
  - *tremor*: 8-12 Hz band-limited noise (4th-order Butterworth, zero phase) of RMS
    ``tremor[0] + tremor[1] * F_i`` (m) per axis, faded out horizontally at the rest place and
    vertically as ``g / hypot(g, 4 * rms)`` near surfaces;
  - *wrist turn*: a smooth extra turn of W3 about the pen, RMS ``twist[0] + twist[1] * F_i``
    (rad), zero at the rest place;
  - offsets map to joint space through the reference's 5-row pseudo-inverse (tip position with
    the pen axis held), ``dq = J^+ [dx; 0]``, followed by one exact Newton correction on the tip so
    each trial's tip follows ``reference(phi) + deviation + tremor`` to well under 1 mm; the
    recorded tip path is the exact forward kinematics (kinematic replay) of the joints.

Why this design: IK is the cost, so it runs once per reference (~1000 samples); the 30 fatigued
trials are derived in joint space (vectorised interpolation, one Newton step) and stay
kinematically consistent.  Generating a 30-trial session (~35 000 samples) takes ~6.5 s on the
2-core reference machine, the reference IK included (``benchmarks/bench_baxter.py``).

Public API (stable; used by ``repro.experiments.fatigue_learning`` and the notebooks)
----------------------------------------------------------------
``make_demonstrations(session, fs=50.0, ...) -> Demonstrations`` (frozen dataclass):

``fs``; ``joint_names`` (URDF names) and ``paper_joint_names`` (S0 ... W3); per trial (lists
of n_trials arrays): ``joints`` (samples_i, 7) rad, ``times`` (samples_i,) s from 0, ``tip``
(samples_i, 3) m, ``phase_s`` (samples_i,) the reference time each sample shows (truth of the time
warp), ``deviation`` and ``tremor`` (samples_i, 3) m (truth of the two offsets), ``systematic``
(samples_i, 3) m (truth of the systematic error, zeros when off); per session:
``fatigue`` (n_trials,), ``durations_s``, ``tremor_rms_m``, ``deviation_rms_m`` (truth amplitudes);
``reference_joints`` (samples, 7), ``reference_tip`` (samples, 3), ``reference_times`` (samples,),
``reference_events`` (DataFrame: event, time_s -- the pokes and rest dwells); ``scene``,
``pen_offset``, ``seed``, ``params`` (the generator's settings and per-trial W3 turn RMS).

To check a learned joint trajectory on the robot: ``Baxter.replay`` (the tip path),
``repro.sim.scene.poke_errors`` (poke errors for A, B, C in order) and ``Baxter.obstacle_clearance``
(obstacle and table clearance).  Measurements used by the tests:
:func:`tremor_band_power` (8-12 Hz Welch power) and :func:`path_deviation` (distance to the
reference path, time-free).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import pandas as pd
from scipy.interpolate import CubicSpline
from scipy.ndimage import gaussian_filter1d
from scipy.signal import butter, sosfiltfilt

from repro._checks import as_float_array, as_positive_float, check_sampling_rate
from repro.sim.scene import CIRCLES, TaskScene
from repro.synthetic.session import TeachingSession

__all__ = [
    "Demonstrations",
    "ReferencePath",
    "make_demonstrations",
    "reference_path",
    "reference_joint_path",
    "tremor_band_power",
    "path_deviation",
]

TREMOR_BAND_HZ = (8.0, 12.0)
_DWELL_POKE_S = 0.4
_DWELL_REST_S = 0.5
_REFERENCE_TWIST_RAD = 0.3
#: Sag (m) of the lifted segments at full fatigue and ``systematic = 1``.
SAG_M = 0.01
#: Shortfall (m) of the pokes, towards O, at full fatigue and ``systematic = 1``.
UNDERSHOOT_M = 0.005


@dataclass(frozen=True)
class ReferencePath:
    """The clean pen-tip reference: ``times`` (samples,) s, ``tip`` (samples, 3) m, ``contact``
    (samples,) in [0, 1] (1 where the pen touches the table or the rest place), ``rest`` (samples,)
    in [0, 1] (1 at the rest place), ``gap`` (samples,) height above the surface below, m, and ``events``
    (DataFrame: ``event``, ``time_s``: start/end of the rest dwells and the middle of each poke).

    Examples
    --------
    >>> from repro.synthetic.demonstrations import reference_path
    >>> ref = reference_path(duration_s=20.0, fs=50.0)
    >>> ref.tip.shape, ref.events.event.tolist()[:4]
    ((1001, 3), ['rest_start', 'leave_rest', 'poke_A', 'poke_B'])
    """

    times: np.ndarray
    tip: np.ndarray
    contact: np.ndarray
    rest: np.ndarray
    gap: np.ndarray
    events: pd.DataFrame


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


# --------------------------------------------------------------------------------- the reference
def _min_jerk(s):
    return s**3 * (10 - 15 * s + 6 * s**2)


def _arc(scene: TaskScene, a0: float, a1: float, z: float, step=np.pi / 8) -> list[np.ndarray]:
    """Points on the circles' ring around O from angle a0 to a1 (exclusive ends), at height z."""
    n = max(1, int(np.ceil(abs(a1 - a0) / step)))
    ox, oy = scene.obstacle_xy
    rho = scene.circle_ring_radius
    return [
        np.array([ox + rho * np.cos(a), oy + rho * np.sin(a), z]) for a in np.linspace(a0, a1, n + 1)[1:-1]
    ]


def _moves(scene: TaskScene) -> list[list[np.ndarray]]:
    """Via points of the four moves rest->A, A->B, B->C, C->rest (each starts and ends at a stop)."""
    rest = scene.rest_position
    up = rest + [0, 0, scene.lift_height]
    hover = scene.table_top_z + scene.hover_height
    centres = scene.circle_centers
    over = {k: np.array([*c[:2], hover]) for k, c in centres.items()}
    ang = dict(zip(CIRCLES, scene.circle_angles))
    ox, oy = scene.obstacle_xy

    def towards(name, frac, z):
        c = centres[name]
        return np.array([ox + frac * (c[0] - ox), oy + frac * (c[1] - oy), z])

    first = [rest, up, towards("A", 0.6, up[2]), over["A"], centres["A"]]
    ab = [centres["A"], over["A"], *_arc(scene, ang["A"], ang["B"], hover), over["B"], centres["B"]]
    bc = [centres["B"], over["B"], *_arc(scene, ang["B"], ang["C"], hover), over["C"], centres["C"]]
    last = [centres["C"], over["C"], towards("C", 0.6, up[2]), up, rest]
    return [first, ab, bc, last]


def _curve(vias: list[np.ndarray], n: int) -> tuple[np.ndarray, np.ndarray]:
    """A spline through ``vias`` (chord-length parameter), densely sampled: points and arc length."""
    pts = np.asarray(vias)
    chord = np.r_[0, np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))]
    spline = CubicSpline(chord, pts, bc_type="natural")
    dense = spline(np.linspace(0, chord[-1], n))
    arc = np.r_[0, np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))]
    return dense, arc


def reference_path(
    scene: TaskScene | None = None, duration_s: float = 20.0, fs: float = 50.0
) -> ReferencePath:
    """The clean pen-tip path rest -> A -> O -> B -> O -> C -> O, sampled at ``fs`` (Hz).

    Moves take time in proportion to their length; each is a minimum-jerk traversal of a spline
    through its via points (see module doc).  ``duration_s`` (s) includes the dwells.

    Examples
    --------
    >>> from repro.synthetic.demonstrations import reference_path
    >>> ref = reference_path(duration_s=10.0, fs=20.0)
    >>> ref.times.shape, ref.tip.shape, int(ref.contact.sum()) > 0
    ((201,), (201, 3), True)
    >>> print(ref.events.round(2).head(3).to_string(index=False))
         event  time_s
    rest_start    0.00
    leave_rest    0.50
        poke_A    2.66
    """
    scene = TaskScene() if scene is None else scene
    duration_s = as_positive_float(duration_s, "duration_s")
    fs = check_sampling_rate(fs, "fs")
    curves = [_curve(v, 2000) for v in _moves(scene)]
    lengths = np.array([arc[-1] for _, arc in curves])
    dwell = 2 * _DWELL_REST_S + 3 * _DWELL_POKE_S
    if duration_s <= dwell + 1.0:
        raise ValueError(f"duration_s must exceed {dwell + 1.0:g} s (dwells plus motion)")
    move_s = (duration_s - dwell) * lengths / lengths.sum()
    # Segment table: (start time, duration, curve index or None for a dwell, dwell point).
    segments, t0, events = [], 0.0, [("rest_start", 0.0)]
    segments.append((t0, _DWELL_REST_S, None, curves[0][0][0]))
    t0 += _DWELL_REST_S
    events.append(("leave_rest", t0))
    for k, (dense, _arc) in enumerate(curves):
        segments.append((t0, move_s[k], k, None))
        t0 += move_s[k]
        if k < 3:
            segments.append((t0, _DWELL_POKE_S, None, dense[-1]))
            events.append((f"poke_{CIRCLES[k]}", t0 + _DWELL_POKE_S / 2))
            t0 += _DWELL_POKE_S
    events.append(("reach_rest", t0))
    segments.append((t0, _DWELL_REST_S, None, curves[-1][0][-1]))
    events.append(("rest_end", duration_s))
    n = int(round(duration_s * fs)) + 1
    times = np.arange(n) / fs
    tip = np.empty((n, 3))
    for start, length, k, point in segments:
        sel = (times >= start - 1e-12) & (times <= start + length + 1e-12)
        if k is None:
            tip[sel] = point
        else:
            dense, arc = curves[k]
            s = _min_jerk(np.clip((times[sel] - start) / length, 0, 1)) * arc[-1]
            tip[sel] = np.column_stack([np.interp(s, arc, dense[:, d]) for d in range(3)])
    contact, rest, gap = _contact_weights(scene, tip)
    return ReferencePath(
        times=times,
        tip=tip,
        contact=contact,
        rest=rest,
        gap=gap,
        events=pd.DataFrame(events, columns=["event", "time_s"]),
    )


def _contact_weights(scene: TaskScene, tip: np.ndarray, scale: float = 0.015):
    """Weights in [0, 1] near a contact surface (table, top of O) and near the rest place, and the
    gap (m) between the tip and the surface below it."""
    radial = np.hypot(tip[:, 0] - scene.obstacle_xy[0], tip[:, 1] - scene.obstacle_xy[1])
    surface = np.where(radial <= scene.obstacle_radii[-1], scene.obstacle_top_z, scene.table_top_z)
    gap = np.maximum(tip[:, 2] - surface, 0)
    contact = np.exp(-((gap / scale) ** 2))
    rest = np.exp(-((np.linalg.norm(tip - scene.rest_position, axis=1) / scale) ** 2))
    return contact, rest, gap


@dataclass(frozen=True)
class _JointReference:
    path: ReferencePath
    joints: np.ndarray
    pinv: np.ndarray  # (samples, 7, 3): joint offset per tip offset, pen axis held
    error_m: np.ndarray
    joint_names: tuple
    paper_joint_names: tuple


@lru_cache(maxsize=8)
def _joint_reference(scene: TaskScene, pen_offset: tuple, duration_s: float, fs: float) -> _JointReference:
    """The clean reference solved by IK, once per process and kept in the disk cache
    (:func:`repro.runner.cached`, keyed by the arguments and the library source it runs): its
    ~1000-sample IK costs about 2 s, which every notebook and sweep worker that makes
    demonstrations would otherwise repeat."""
    from repro.runner import cached  # noqa: PLC0415 (joblib only when demonstrations are made)

    return cached(_solve_joint_reference, scene, pen_offset, duration_s, fs)


def _solve_joint_reference(
    scene: TaskScene, pen_offset: tuple, duration_s: float, fs: float
) -> _JointReference:
    from repro.sim.baxter import PEN_DOWN, Baxter  # noqa: PLC0415

    path = reference_path(scene, duration_s, fs)
    with Baxter(pen_offset=pen_offset) as robot:
        # The demonstrator turns the gripper about the pen while drawing (a null-space motion:
        # it leaves the tip where it is) and back by the end.
        rest = np.tile(robot.rest_pose, (len(path.times), 1))
        rest[:, 6] += _REFERENCE_TWIST_RAD * np.sin(2 * np.pi * path.times / path.times[-1])
        first = robot.inverse_kinematics(path.tip[0], rest_pose=rest[0])
        ik = robot.inverse_kinematics_path(path.tip, seed=first.joints, rest_poses=rest)
        if not ik.converged:
            raise RuntimeError(
                f"IK of the reference did not converge: max tip error {ik.error_m.max():.2e} m"
            )
        axis = np.asarray(PEN_DOWN, dtype=float)
        helper = np.array([1.0, 0, 0])
        b1 = np.cross(axis, helper)
        b1 /= np.linalg.norm(b1)
        basis = np.vstack([b1, np.cross(axis, b1)])
        pinv = np.empty((len(path.times), 7, 3))
        for i, q in enumerate(ik.joints):
            j_lin, j_ang = robot.jacobian(q)
            pinv[i] = np.linalg.pinv(np.vstack([j_lin, basis @ j_ang]))[:, :3]
        return _JointReference(
            path=path,
            joints=ik.joints,
            pinv=pinv,
            error_m=ik.error_m,
            joint_names=robot.joint_names,
            paper_joint_names=robot.paper_joint_names,
        )


def reference_joint_path(
    scene: TaskScene | None = None, *, pen_offset=None, duration_s: float = 20.0, fs: float = 50.0
):
    """The clean reference solved by IK: (ReferencePath, joints (samples, 7) rad, tip error (m)).

    Cached per (scene, pen_offset, duration_s, fs) within the process.

    Examples
    --------
    >>> from repro.synthetic.demonstrations import reference_joint_path
    >>> ref, joints, err = reference_joint_path(duration_s=4.0, fs=10.0)
    >>> joints.shape, bool(err.max() < 1e-3)
    ((41, 7), True)
    """
    from repro.sim.baxter import DEFAULT_PEN_OFFSET  # noqa: PLC0415

    scene = TaskScene() if scene is None else scene
    offset = DEFAULT_PEN_OFFSET if pen_offset is None else pen_offset
    offset = tuple(float(v) for v in as_float_array(offset, "pen_offset", ndim=1))
    ref = _joint_reference(
        scene, offset, as_positive_float(duration_s, "duration_s"), check_sampling_rate(fs, "fs")
    )
    return ref.path, ref.joints.copy(), ref.error_m.copy()


# --------------------------------------------------------------------------------- the trials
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


# --------------------------------------------------------------------------------- measurements
def tremor_band_power(x, fs: float, band=TREMOR_BAND_HZ) -> np.ndarray:
    """Mean power (units^2) of ``x`` (samples, channels) in ``band`` (Hz), per channel (Welch).

    Used to check that fatigue raises tremor: apply it to joint angles or to the tip path.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.demonstrations import tremor_band_power
    >>> t = np.arange(1000) / 100.0
    >>> x = np.column_stack([np.sin(2 * np.pi * 10 * t), np.sin(2 * np.pi * 3 * t)])  # 10 Hz and 3 Hz
    >>> np.round(tremor_band_power(x, fs=100.0), 3) + 0.0
    array([0.5, 0. ])
    """
    from scipy.signal import welch  # noqa: PLC0415

    x = as_float_array(x, "x", ndim=(1, 2), min_samples=16)
    fs = check_sampling_rate(fs, "fs", above_hz=band[1])
    x2 = x if x.ndim == 2 else x[:, None]
    f, pxx = welch(x2 - x2.mean(axis=0), fs=fs, nperseg=min(256, len(x2)), axis=0)
    sel = (f >= band[0]) & (f <= band[1])
    return np.trapezoid(pxx[sel], f[sel], axis=0)


def path_deviation(tip_path, reference_tip) -> np.ndarray:
    """Distance (m) from each point of ``tip_path`` (samples, 3) to the nearest point of the
    ``reference_tip`` polyline samples (reference, 3): a time-free measure of path deviation.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.demonstrations import path_deviation
    >>> ref = np.column_stack([np.linspace(0.0, 1.0, 101), np.zeros(101), np.zeros(101)])
    >>> np.round(path_deviation(np.array([[0.5, 0.01, 0.0], [0.2, 0.0, 0.003]]), ref), 4)
    array([0.01 , 0.003])
    """
    a = as_float_array(tip_path, "tip_path", ndim=2)
    b = as_float_array(reference_tip, "reference_tip", ndim=2)
    if a.shape[1] != 3 or b.shape[1] != 3:
        raise ValueError("tip_path and reference_tip must have 3 columns")
    from scipy.spatial import cKDTree  # noqa: PLC0415

    return cKDTree(b).query(a)[0]
