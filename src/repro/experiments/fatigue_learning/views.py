"""Paper 1, Figs. 3, 5 and App. 1: the synthetic demonstrations' per-trial summary and traces, the
rendered views of Baxter and of the task scene, and their image statistics."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_float_array, as_int
from repro._constraints import Boolean, HasAttributes, Instance, Interval, validate_params
from repro.sim.baxter import Baxter
from repro.sim.scene import TaskScene, poke_errors
from repro.synthetic.demonstrations import (
    Demonstrations,
    make_demonstrations,
    path_deviation,
    reference_path,
    tremor_band_power,
)
from repro.synthetic.session import make_session


@dataclass(frozen=True)
class DemonstrationSummary:
    """What the truth says fatigue does, per trial (App. 1).

    Attributes
    ----------
    table : pandas.DataFrame
        One row per trial (trial 0 = the clean reference): ``duration_s``, true and measured
        8-12 Hz tip tremor RMS (``tremor_rms_true_m``, ``tremor_rms_measured_m``), true deviation
        RMS (``deviation_rms_true_m``), mean distance to the reference path
        (``mean_path_distance_m``), closest approach to A, B, C (``poke_A_m`` ...), all m.
    tremor_rms_mm : numpy.ndarray
        (trials,) measured tremor RMS per trial, mm (what the figure draws).
    mean_distance_mm : numpy.ndarray
        (trials,) mean distance to the reference path per trial, mm.

    Examples
    --------
    >>> from repro.synthetic.demonstrations import make_demonstrations
    >>> from repro.synthetic.session import make_session
    >>> s = demonstration_summary(make_demonstrations(make_session(0), fs=25.0))  # doctest: +SKIP
    >>> len(s.table), s.tremor_rms_mm.shape  # doctest: +SKIP
    (31, (30,))
    >>> len(make_session(0).trials)   # the session's trials, each a row after the reference
    30
    """

    table: pd.DataFrame
    tremor_rms_mm: np.ndarray
    mean_distance_mm: np.ndarray


@functools.cache
def _example_demonstrations() -> Demonstrations:
    """Session 0's demonstrations at 25 Hz (for the parameter test)."""
    return make_demonstrations(make_session(0), fs=25.0)


def _trial_numbers(demos: Demonstrations) -> np.ndarray:
    """The 1-based session trial number of each entry of ``demos``' per-trial lists (a subset made
    with ``make_demonstrations(trials=...)`` records them in ``params["trials"]``)."""
    numbers = np.asarray(demos.params.get("trials", range(1, demos.n_trials + 1)), dtype=int)
    if len(numbers) != demos.n_trials or numbers.min() < 1 or numbers.max() > len(demos.fatigue):
        raise ValueError(
            f"demos: its {demos.n_trials} trials do not match their numbers {numbers.tolist()} "
            f"in a session of {len(demos.fatigue)} trials"
        )
    return numbers


#: Synthetic demonstrations as a parameter.
DEMONSTRATIONS = Instance(Demonstrations, example=_example_demonstrations)


@validate_params({"demos": DEMONSTRATIONS})
def demonstration_summary(demos: Demonstrations) -> DemonstrationSummary:
    """Per-trial tremor, deviation and pokes of synthetic demonstrations (App. 1).

    Measured on the pen tip at the full recording rate (:func:`repro.learning.tremor_band_power`,
    :func:`repro.learning.path_deviation`).

    Parameters
    ----------
    demos : Demonstrations
        The trials of a session (:func:`repro.synthetic.demonstrations.make_demonstrations`), all
        of them or any non-empty subset (``trials=``), in their order.

    Returns
    -------
    DemonstrationSummary

    Examples
    --------
    >>> from repro.synthetic.demonstrations import make_demonstrations
    >>> from repro.synthetic.session import make_session
    >>> demos = make_demonstrations(make_session(0), fs=25.0)  # doctest: +SKIP
    >>> demonstration_summary(demos).table.columns[:3].tolist()  # doctest: +SKIP
    ['trial', 'duration_s', 'tremor_rms_true_m']
    >>> make_demonstrations(make_session(0), fs=25.0, trials=[1]).n_trials
    1
    """
    if not isinstance(demos, Demonstrations):
        raise TypeError(f"demos must be a Demonstrations, got {type(demos).__name__}")
    power = np.array([tremor_band_power(t, demos.fs).sum() for t in demos.tip])
    deviation = np.array([path_deviation(t, demos.reference_tip).mean() for t in demos.tip])
    pokes = [poke_errors(t, demos.scene) for t in demos.tip]
    ref_pokes = poke_errors(demos.reference_tip, demos.scene)
    trials = _trial_numbers(demos)
    index = trials - 1  # the session-wide truth arrays hold every trial of the session
    table = pd.DataFrame(
        {
            "trial": np.r_[0, trials],
            "duration_s": np.r_[demos.reference_times[-1], demos.durations_s[index]],
            "tremor_rms_true_m": np.r_[0.0, demos.tremor_rms_m[index]],
            "tremor_rms_measured_m": np.sqrt(
                np.r_[tremor_band_power(demos.reference_tip, demos.fs).sum(), power] / 3
            ),
            "deviation_rms_true_m": np.r_[0.0, demos.deviation_rms_m[index]],
            "mean_path_distance_m": np.r_[0.0, deviation],
            **{f"poke_{c}_m": [p.distance_m[k] for p in [ref_pokes, *pokes]] for k, c in enumerate("ABC")},
        }
    )
    return DemonstrationSummary(table, np.sqrt(power / 3) * 1e3, deviation * 1e3)


@validate_params({"demos": DEMONSTRATIONS, "step": Interval(int, 1, limits.MAX_SAMPLES)})
def demonstration_traces(demos: Demonstrations, step: int) -> pd.DataFrame:
    """Every ``step``-th sample of every trial, joints and pen tip (App. 1's sidecar).

    Parameters
    ----------
    demos : Demonstrations
        Synthetic demonstrations.
    step : int
        Keep every ``step``-th sample.

    Returns
    -------
    pandas.DataFrame
        ``trial`` (0 = the clean reference), ``fatigue`` (latent), ``t_s``, the seven joint
        angles ``S0_rad`` ... ``W3_rad`` (rad) and the pen tip ``tip_x_m``, ``tip_y_m``,
        ``tip_z_m`` (m).

    Examples
    --------
    >>> from repro.synthetic.demonstrations import make_demonstrations
    >>> from repro.synthetic.session import make_session
    >>> demos = make_demonstrations(make_session(0), fs=25.0, trials=[1, 2])
    >>> traces = demonstration_traces(demos, 10)
    >>> sorted(traces.trial.unique().tolist()), traces.columns[-3:].tolist()
    ([0, 1, 2], ['tip_x_m', 'tip_y_m', 'tip_z_m'])
    """
    if not isinstance(demos, Demonstrations):
        raise TypeError(f"demos must be a Demonstrations, got {type(demos).__name__}")
    step = as_int(step, "step", minimum=1)
    trials = _trial_numbers(demos)
    series = [*zip(demos.joints, demos.times, demos.tip, demos.fatigue[trials - 1])]
    series.append((demos.reference_joints, demos.reference_times, demos.reference_tip, 0.0))
    numbers = [*trials.tolist(), 0]
    return pd.concat(
        [
            pd.DataFrame(
                {
                    "trial": trial,
                    "fatigue": f,
                    "t_s": t[::step],
                    **{f"{name}_rad": q[::step, k] for k, name in enumerate(demos.paper_joint_names)},
                    "tip_x_m": tip[::step, 0],
                    "tip_y_m": tip[::step, 1],
                    "tip_z_m": tip[::step, 2],
                }
            )
            for trial, (q, t, tip, f) in zip(numbers, series)
        ],
        ignore_index=True,
    )


def _example_render():
    """A 4 x 4 black image with no camera parameters (a duck-typed Render) for the parameter test."""
    return SimpleNamespace(image=np.zeros((4, 4, 3), dtype=np.uint8), camera={})


@validate_params(
    {
        "render": HasAttributes("image", "camera", what="a Render", example=_example_render),
        "foreground": Boolean(),
    }
)
def image_stats(render, *, foreground: bool = True) -> dict:
    """Image statistics and camera parameters of a render (Figs. 3, 5).

    Parameters
    ----------
    render : Render
        A :class:`repro.sim.baxter.Render` (anything with ``image``, (h, w, 3) uint8, and a
        ``camera`` dict).
    foreground : bool, default True
        Also give the fraction of pixels that differ from the top-left (background) pixel.

    Returns
    -------
    dict
        ``mean_red``, ``mean_green``, ``mean_blue`` (0-255), ``foreground_fraction`` and the
        camera's parameters (``target_x`` m, ``distance_m``, ``yaw_deg``, ...).

    Examples
    --------
    >>> import numpy as np
    >>> from types import SimpleNamespace
    >>> image = np.zeros((4, 4, 3), dtype=np.uint8)
    >>> image[1:3, 1:3] = 255   # a white square on black
    >>> stats = image_stats(SimpleNamespace(image=image, camera={"distance_m": 2.9}))
    >>> {k: float(v) for k, v in stats.items()}
    {'mean_red': 63.75, 'mean_green': 63.75, 'mean_blue': 63.75, 'foreground_fraction': 0.25, 'distance_m': 2.9}
    """
    image = getattr(render, "image", None)
    if not isinstance(image, np.ndarray) or image.ndim != 3 or image.shape[2] < 3:
        raise TypeError("render must be a Render with an (h, w, 3) image")
    img = as_float_array(image, "render.image", ndim=3)
    stats = dict(mean_red=img[..., 0].mean(), mean_green=img[..., 1].mean(), mean_blue=img[..., 2].mean())
    if foreground:
        stats["foreground_fraction"] = 1 - np.all(image == image[0, 0], axis=2).mean()
    return {**stats, **render.camera}


@dataclass(frozen=True)
class RenderedViews:
    """Two renders of Baxter and what they show (Figs. 3, 5).

    Attributes
    ----------
    renders : dict
        View name -> :class:`repro.sim.baxter.Render`, in drawing order.
    labels : dict
        Point name -> (u, v) pixel position in the second view.
    path_px : numpy.ndarray or None
        (n, 2) pixels of the reference pen path in the second view (Fig. 5), or None (Fig. 3).
    rows : pandas.DataFrame
        The figure's rows in long format: ``panel``, ``item``, ``quantity`` (with its unit),
        ``value``.

    Examples
    --------
    >>> views = baxter_views(64, 64)  # doctest: +SKIP
    >>> list(views.renders), views.rows.columns.tolist()  # doctest: +SKIP
    (['robot', 'arm'], ['panel', 'item', 'quantity', 'value'])
    >>> empty = RenderedViews({}, {}, None, None)
    >>> empty.path_px is None
    True
    """

    renders: dict
    labels: dict
    path_px: np.ndarray | None
    rows: pd.DataFrame


_LONG = ["panel", "item", "quantity", "value"]


def _camera_rows(renders: dict, foreground: bool) -> list:
    return [
        ("camera", view, key, float(val))
        for view, r in renders.items()
        for key, val in image_stats(r, foreground=foreground).items()
    ]


def _image_size(width, height) -> tuple[int, int]:
    return as_int(width, "width", minimum=1), as_int(height, "height", minimum=1)


#: An image side, px (one cap for every robot's render: repro.limits.MAX_IMAGE_SIDE).
IMAGE_SIDE = Interval(int, 1, limits.MAX_IMAGE_SIDE)


@validate_params({"width": IMAGE_SIDE, "height": IMAGE_SIDE})
def baxter_views(width: int = 720, height: int = 720) -> RenderedViews:
    """Baxter in the IK rest pose with the pen, rendered whole and around the right arm (Fig. 3).

    Parameters
    ----------
    width, height : int, default 720
        Image size, px.

    Returns
    -------
    RenderedViews
        Views ``robot`` and ``arm``; ``labels`` holds the seven joints (paper names) and the pen
        tip; the rows give each view's camera and image statistics, and per joint its angle (rad),
        link-frame position (m) and pixel position in the arm view.

    Examples
    --------
    >>> views = baxter_views(64, 64)  # doctest: +SKIP
    >>> list(views.renders), list(views.labels)[-2:]  # doctest: +SKIP
    (['robot', 'arm'], ['W3', 'pen tip'])
    >>> from repro.experiments.fatigue_learning.views import IMAGE_SIDE
    >>> IMAGE_SIDE.high   # the largest side accepted, px
    4096
    """
    width, height = _image_size(width, height)
    with Baxter(visual=True) as robot:
        robot.set_joints(robot.rest_pose)
        # PyBullet's yaw: 0 looks from the robot's right side (-y), 90 from its front (+x).
        full = robot.render(
            width=width, height=height, target=(0.15, -0.05, -0.30), distance=2.9, yaw=70, pitch=-12
        )
        arm = robot.render(
            width=width, height=height, target=(0.35, -0.40, 0.10), distance=1.5, yaw=20, pitch=-12
        )
        links, q, names = robot.link_positions(), robot.joints(), robot.paper_joint_names
    px = arm.pixels(np.array([links[n] for n in (*names, "tip")]))
    rows = _camera_rows({"robot": full, "arm": arm}, foreground=True)
    for k, name in enumerate(names):
        rows += [
            ("joints", name, "angle_rad", float(q[k])),
            ("joints", name, "u_px", float(px[k, 0])),
            ("joints", name, "v_px", float(px[k, 1])),
        ]
        rows += [("joints", name, f"{axis}_m", float(links[name][i])) for i, axis in enumerate("xyz")]
    rows += [("joints", "pen tip", f"{axis}_m", float(links["tip"][i])) for i, axis in enumerate("xyz")]
    labels = {name: tuple(uv) for name, uv in zip((*names, "pen tip"), px)}
    return RenderedViews({"robot": full, "arm": arm}, labels, None, pd.DataFrame(rows, columns=_LONG))


@validate_params({"width": IMAGE_SIDE, "height": IMAGE_SIDE})
def scene_views(width: int = 800, height: int = 600) -> RenderedViews:
    """Baxter with the pen at rest on the obstacle O, the table and the circles (Fig. 5).

    Rendered wide and close, with the clean reference pen path.

    Parameters
    ----------
    width : int, default 800
        Image width, px.
    height : int, default 600
        Image height, px.

    Returns
    -------
    RenderedViews
        Views ``wide`` and ``close``; ``labels`` holds O's top (the rest place), A, B, C; the rows
        give each view's camera and image statistics, the scene's points (m, px), the cylinders of
        O (m), the pen tip at rest with its IK error (m) and joint angles (rad), and the reference
        path (s, m, px); ``path_px`` the path's pixels in the close view.

    Examples
    --------
    >>> views = scene_views(64, 48)  # doctest: +SKIP
    >>> list(views.renders), list(views.labels), views.path_px.shape  # doctest: +SKIP
    (['wide', 'close'], ['O', 'A', 'B', 'C'], (1001, 2))
    >>> from repro.experiments.fatigue_learning.views import IMAGE_SIDE
    >>> IMAGE_SIDE.low
    1
    """
    width, height = _image_size(width, height)
    scene = TaskScene()
    path = reference_path(scene, duration_s=20.0, fs=50.0)
    with Baxter(visual=True, scene=scene) as robot:
        rest = robot.inverse_kinematics(scene.rest_position)
        robot.set_joints(rest.joints)
        wide = robot.render(
            width=width, height=height, target=(0.45, -0.30, -0.20), distance=2.3, yaw=110, pitch=-25
        )
        close = robot.render(
            width=width, height=height, target=(0.66, -0.38, -0.12), distance=0.95, yaw=110, pitch=-38
        )
        tip, names = robot.tip_position(), robot.paper_joint_names
    points = {"O": scene.rest_position, **scene.circle_centers}
    px_path = close.pixels(path.tip)
    px_points = close.pixels(np.array(list(points.values())))
    rows = _camera_rows({"wide": wide, "close": close}, foreground=False)
    for (name, xyz), (u, v) in zip(points.items(), px_points):
        rows += [("scene", name, f"{axis}_m", float(xyz[i])) for i, axis in enumerate("xyz")]
        rows += [("scene", name, "u_px", float(u)), ("scene", name, "v_px", float(v))]
    for i, (radius, z0, z1) in enumerate(scene.cylinders()):
        rows += [
            ("scene", f"cylinder {i + 1}", "radius_m", radius),
            ("scene", f"cylinder {i + 1}", "z_bottom_m", z0),
            ("scene", f"cylinder {i + 1}", "z_top_m", z1),
        ]
    rows += [("pen", "tip", f"{axis}_m", float(tip[i])) for i, axis in enumerate("xyz")]
    rows += [("pen", "tip", "ik_error_m", rest.error_m)]
    rows += [("pen", name, "angle_rad", float(a)) for name, a in zip(names, rest.joints)]
    track = pd.DataFrame(
        {"t_s": path.times, **{f"{a}_m": path.tip[:, i] for i, a in enumerate("xyz")}, "u_px": px_path[:, 0]}
    ).assign(v_px=px_path[:, 1])
    long_path = track.melt(id_vars="t_s", var_name="quantity", value_name="value")
    long_path = long_path.assign(panel="path", item="t=" + long_path.t_s.map("{:.2f}".format) + "s")
    data = pd.concat([pd.DataFrame(rows, columns=_LONG), long_path[_LONG]], ignore_index=True)
    labels = {name: tuple(uv) for name, uv in zip(points, px_points)}
    return RenderedViews({"wide": wide, "close": close}, labels, px_path, data)
