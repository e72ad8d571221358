"""The clean reference of the teaching task: the pen-tip path rest -> A -> O -> B -> O -> C -> O
and its joint path solved by inverse kinematics on Baxter (see :mod:`repro.synthetic.demonstrations`)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pandas as pd
from scipy.interpolate import CubicSpline

from repro._checks import as_float_array, as_positive_float, check_sampling_rate
from repro.sim.scene import CIRCLES, TaskScene

__all__ = ["ReferencePath", "reference_path", "reference_joint_path"]

_DWELL_POKE_S = 0.4
_DWELL_REST_S = 0.5
_REFERENCE_TWIST_RAD = 0.3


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
