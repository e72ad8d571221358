"""Paper 1, Figs. 3, 5 and App. 1: the renders of Baxter and of the task scene, labelled, and the
synthetic demonstrations per trial (:mod:`repro.experiments.fatigue_learning.views`)."""

from __future__ import annotations

import functools

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib import cm, colors

from repro import limits
from repro._constraints import Instance, Interval, validate_params
from repro.experiments.fatigue_learning.views import (
    DEMONSTRATIONS,
    DemonstrationSummary,
    RenderedViews,
    _example_demonstrations,
    _trial_numbers,
    baxter_views,
    demonstration_summary,
    demonstration_traces,
    scene_views,
)
from repro.plotting.core import _axes_param
from repro.plotting.fatigue_learning._common import _check_axes


def _draw_pen_views(ax_top, ax_side, demos, step: int, colour) -> None:
    """Pen paths of every trial from above and from the front, with the circles, O and the table."""
    for tip, f in zip(demos.tip, demos.fatigue[_trial_numbers(demos) - 1]):
        ax_top.plot(tip[::step, 1], tip[::step, 0], color=colour(f), lw=0.6, alpha=0.8)
        ax_side.plot(tip[::step, 1], tip[::step, 2], color=colour(f), lw=0.6, alpha=0.8)
    for ax, (a, b) in ((ax_top, (1, 0)), (ax_side, (1, 2))):
        ax.plot(demos.reference_tip[:, a], demos.reference_tip[:, b], "k", lw=1.2)
        ax.invert_xaxis()  # seen from the robot: its right (y < 0) to the right
    scene = demos.scene
    for name, c in scene.circle_centers.items():
        ax_top.add_patch(plt.Circle((c[1], c[0]), scene.circle_radius, fill=False, color="tab:red"))
        ax_top.annotate(name, (c[1], c[0]), xytext=(0, 10), textcoords="offset points", ha="center")
    ax_top.add_patch(
        plt.Circle(scene.obstacle_xy[::-1], scene.obstacle_radii[0], color="tab:blue", alpha=0.4)
    )
    ax_top.set_aspect("equal")
    ax_top.set_xlabel("y (m)")
    ax_top.set_ylabel("x (m)")
    ax_top.set_title("pen paths from above")
    for r, z0, z1 in scene.cylinders():
        ax_side.add_patch(
            plt.Rectangle((scene.obstacle_xy[1] - r, z0), 2 * r, z1 - z0, color="tab:blue", alpha=0.4)
        )
    ax_side.axhline(scene.table_top_z, color="0.5", lw=1)
    ax_side.set_aspect("equal")
    ax_side.set_xlabel("y (m)")
    ax_side.set_ylabel("z (m)")
    ax_side.set_title("pen paths from the front (table and O)")


@validate_params(
    {
        "axes": _axes_param(11),
        "demos": DEMONSTRATIONS,
        "summary": Instance(
            DemonstrationSummary, example=lambda: demonstration_summary(_example_demonstrations())
        ),
        "step": Interval(int, 1, limits.MAX_SAMPLES),
    }
)
def draw_demonstrations(axes, demos, summary: DemonstrationSummary, step: int) -> pd.DataFrame:
    """App. 1 on eleven axes: joints, pen paths, tremor and path distance of every trial.

    The seven joint angles of every trial (colour = latent fatigue) and the clean reference, the
    pen paths from above and from the front, the measured 8-12 Hz tremor and the mean path
    distance per trial, drawn every ``step``-th sample; a colour bar of the latent fatigue beside
    them.

    Parameters
    ----------
    axes : sequence of matplotlib.axes.Axes
        Eleven axes.
    demos : Demonstrations
        :func:`repro.synthetic.demonstrations.make_demonstrations`.
    summary : DemonstrationSummary
        :func:`repro.experiments.fatigue_learning.demonstration_summary` of ``demos`` (all the
        session's trials or any non-empty subset of them).
    step : int
        Draw every ``step``-th sample.

    Returns
    -------
    pandas.DataFrame
        Every drawn sample with its trial's summary
        (:func:`repro.experiments.fatigue_learning.demonstration_traces` merged with
        ``summary.table``).

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import demonstration_summary
    >>> from repro.synthetic.demonstrations import make_demonstrations
    >>> from repro.synthetic.session import make_session
    >>> demos = make_demonstrations(make_session(0), fs=25.0)  # doctest: +SKIP
    >>> axes = Figure(figsize=(14, 10)).subplots(3, 4).ravel()[:11]
    >>> drawn = draw_demonstrations(axes, demos, demonstration_summary(demos), 10)  # doctest: +SKIP
    >>> drawn.trial.nunique()  # doctest: +SKIP
    31
    >>> len(axes)   # seven joints, two pen views, tremor, path distance
    11
    """
    if not isinstance(summary, DemonstrationSummary):
        raise TypeError(f"summary must be a DemonstrationSummary, got {type(summary).__name__}")
    axes = _check_axes(axes, 11)
    traces = demonstration_traces(demos, step)  # checks demos and step
    trials = _trial_numbers(demos)
    if summary.table.trial.tolist() != [0, *trials.tolist()]:
        raise ValueError(
            f"summary must be demonstration_summary(demos): it has the trials {summary.table.trial.tolist()[1:]}, "
            f"demos {trials.tolist()}"
        )
    fatigue = demos.fatigue[trials - 1]
    norm, cmap = colors.Normalize(0, 1), plt.get_cmap("plasma")
    joint_axes, (ax_top, ax_side, ax_tremor, ax_dev) = axes[:7], axes[7:]
    for q, t, f in zip(demos.joints, demos.times, fatigue):
        for k, ax in enumerate(joint_axes):
            ax.plot(t[::step], q[::step, k], color=cmap(norm(f)), lw=0.7, alpha=0.8)
    for k, ax in enumerate(joint_axes):
        ax.plot(demos.reference_times[::step], demos.reference_joints[::step, k], "k", lw=1.4)
        ax.set_title(f"{demos.paper_joint_names[k]} ({demos.joint_names[k]})")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("angle (rad)")
    _draw_pen_views(ax_top, ax_side, demos, step, lambda f: cmap(norm(f)))
    ax_tremor.scatter(trials, summary.tremor_rms_mm, c=fatigue, cmap=cmap, norm=norm, s=14)
    in_order = np.sort(trials)  # the truth as a line over the trial numbers, whatever the subset's order
    ax_tremor.plot(in_order, demos.tremor_rms_m[in_order - 1] * 1e3, "k--", lw=1, label="truth")
    ax_tremor.set_xlabel("trial")
    ax_tremor.set_ylabel("8-12 Hz tip tremor, RMS (mm)")
    ax_tremor.legend()
    ax_dev.scatter(trials, summary.mean_distance_mm, c=fatigue, cmap=cmap, norm=norm, s=14)
    ax_dev.set_xlabel("trial")
    ax_dev.set_ylabel("mean distance to reference path (mm)")
    axes[0].figure.colorbar(
        cm.ScalarMappable(norm=norm, cmap=cmap), ax=axes, label="latent fatigue of the trial", fraction=0.02
    )
    return traces.merge(summary.table, on="trial", how="left", validate="many_to_one")


def _draw_renders(axes, views: RenderedViews, titles) -> list:
    if not isinstance(views, RenderedViews):
        raise TypeError(f"views must be RenderedViews, got {type(views).__name__}")
    axes = _check_axes(axes, 2)
    for ax, r, title in zip(axes, views.renders.values(), titles):
        ax.imshow(r.image)
        ax.set_title(title)
        ax.set_axis_off()
    return axes


@functools.cache
def _example_views(which: str) -> RenderedViews:
    """32 x 32 px renders of :func:`baxter_views` or :func:`scene_views` (about 2 s, once per
    process) for the parameter test."""
    return (baxter_views if which == "baxter" else scene_views)(32, 32)


@validate_params(
    {"axes": _axes_param(2), "views": Instance(RenderedViews, example=lambda: _example_views("baxter"))}
)
def draw_baxter_views(axes, views: RenderedViews) -> pd.DataFrame:
    """Fig. 3 on two axes: the whole robot and the right arm with its seven joints and the pen tip labelled.

    Parameters
    ----------
    axes : sequence of matplotlib.axes.Axes
        Two axes.
    views : RenderedViews
        :func:`repro.experiments.fatigue_learning.baxter_views`.

    Returns
    -------
    pandas.DataFrame
        The rows (``views.rows``).

    Examples
    --------
    >>> import numpy as np
    >>> import pandas as pd
    >>> from types import SimpleNamespace
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import RenderedViews
    >>> white = SimpleNamespace(image=np.full((8, 8, 3), 255, dtype=np.uint8))   # stands in for a Render
    >>> rows = pd.DataFrame({"panel": ["joint"], "item": ["S0"], "quantity": ["angle_rad"], "value": [0.24]})
    >>> views = RenderedViews({"robot": white, "arm": white}, {"S0": (3.0, 4.0)}, None, rows)
    >>> draw_baxter_views(Figure().subplots(1, 2), views).columns.tolist()
    ['panel', 'item', 'quantity', 'value']
    """
    axes = _draw_renders(
        axes, views, ("Baxter (rest pose, pen on the right gripper)", "right arm: the seven joints")
    )
    for name, (u, v) in views.labels.items():
        axes[1].plot(u, v, "o", ms=4, color="yellow", mec="k")
        label_box = dict(fc="k", alpha=0.5, lw=0, pad=1)
        axes[1].annotate(
            name, (u, v), xytext=(6, -6), textcoords="offset points", color="w", fontsize=8, bbox=label_box
        )
    return views.rows


@validate_params(
    {"axes": _axes_param(2), "views": Instance(RenderedViews, example=lambda: _example_views("scene"))}
)
def draw_scene_views(axes, views: RenderedViews) -> pd.DataFrame:
    """Fig. 5 on two axes: Baxter, the table and O; the close-up with the reference pen path and O, A, B, C.

    Parameters
    ----------
    axes : sequence of matplotlib.axes.Axes
        Two axes.
    views : RenderedViews
        :func:`repro.experiments.fatigue_learning.scene_views`.

    Returns
    -------
    pandas.DataFrame
        The rows (``views.rows``).

    Examples
    --------
    >>> import numpy as np
    >>> import pandas as pd
    >>> from types import SimpleNamespace
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import RenderedViews
    >>> white = SimpleNamespace(image=np.full((8, 8, 3), 255, dtype=np.uint8))   # stands in for a Render
    >>> rows = pd.DataFrame({"panel": ["point"], "item": ["O"], "quantity": ["u_px"], "value": [4.0]})
    >>> path = np.array([[1.0, 1.0], [4.0, 4.0], [6.0, 2.0]])
    >>> views = RenderedViews({"wide": white, "close": white}, {"O": (4.0, 4.0)}, path, rows)
    >>> len(draw_scene_views(Figure().subplots(1, 2), views))
    1
    """
    titles = ("Baxter, the table and the obstacle O", "pen at rest on O; the task path A → O → B → O → C → O")
    axes = _draw_renders(axes, views, titles)
    if views.path_px is not None:
        axes[1].plot(views.path_px[:, 0], views.path_px[:, 1], color="cyan", lw=1.2, alpha=0.9)
    for name, (u, v) in views.labels.items():
        axes[1].annotate(
            name,
            (u, v),
            xytext=(8, 8 if name != "O" else -14),
            textcoords="offset points",
            color="w",
            fontsize=10,
            weight="bold",
            bbox=dict(fc="k", alpha=0.55, lw=0, pad=1.5),
        )
    image = list(views.renders.values())[1].image
    axes[1].set_xlim(0, image.shape[1])
    axes[1].set_ylim(image.shape[0], 0)
    return views.rows
