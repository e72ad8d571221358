"""Paper 1, Fig. 10: the pen tip of the learned task on Baxter, in 3-D with the obstacle O and the
circles, and from above beside equal weights and the clean reference
(:mod:`repro.experiments.fatigue_learning.pen_path`)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from repro._constraints import Instance, validate_params
from repro.experiments.fatigue_learning.pen_path import CLAIM, SessionClaim, pen_path_figure_data
from repro.plotting.fatigue_learning._common import _check_axes
from repro.sim.scene import CIRCLES


def _draw_obstacle_and_circles(ax3, ax2, scene) -> None:
    angle = np.linspace(0, 2 * np.pi, 60)
    ox, oy = scene.obstacle_xy
    for r, z0, z1 in scene.cylinders():  # the obstacle O
        for z in (z0, z1):
            ax3.plot(
                ox + r * np.cos(angle), oy + r * np.sin(angle), np.full_like(angle, z), color="0.4", lw=0.8
            )
        for a in angle[::10]:
            ax3.plot([ox + r * np.cos(a)] * 2, [oy + r * np.sin(a)] * 2, [z0, z1], color="0.6", lw=0.5)
    ax2.add_patch(plt.Circle((ox, oy), scene.obstacle_radii[0], color="0.6", alpha=0.5, label="obstacle O"))
    for c in CIRCLES:
        cx, cy, cz = scene.circle_centers[c]
        ring = scene.circle_radius * np.column_stack([np.cos(angle), np.sin(angle)])
        ax3.plot(cx + ring[:, 0], cy + ring[:, 1], np.full_like(angle, cz), color="tab:green", lw=1.2)
        ax3.text(cx, cy, cz + 0.01, c, color="tab:green")
        ax2.add_patch(plt.Circle((cx, cy), scene.circle_radius, fill=False, color="tab:green", lw=1.2))
        ax2.text(cx + 0.035, cy, c, color="tab:green", va="center")
    ax2.text(ox, oy, "O", ha="center", va="center")


def _example_axes() -> list:
    """A 3-D and a plain axes of a new figure (for the parameter test)."""
    fig = Figure()
    return [fig.add_subplot(1, 2, 1, projection="3d"), fig.add_subplot(1, 2, 2)]


@validate_params(
    {
        "axes": Instance(Axes, list, tuple, np.ndarray, example=_example_axes),
        "claim": CLAIM,
        "scheme": Instance(str),
    }
)
def draw_pen_path(axes, claim: SessionClaim, scheme: str = "paper") -> pd.DataFrame:
    """Fig. 10 on two axes: the learned pen tip in 3-D with O and the circles, and its top view.

    (a) on the first, 3-D axes (``projection="3d"``) the pen tip of the learned task with the
    obstacle O and the circles, (b) on the second its top view beside equal weights and the clean
    reference.

    Parameters
    ----------
    axes : sequence of matplotlib.axes.Axes
        Two axes, the first 3-D.
    claim : SessionClaim
        :func:`repro.experiments.fatigue_learning.session_claim`.
    scheme : str, default "paper"
        Only labels the weighted curve.

    Returns
    -------
    pandas.DataFrame
        The rows of :func:`repro.experiments.fatigue_learning.pen_path_figure_data`.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import session_claim
    >>> fig = Figure()
    >>> axes = [fig.add_subplot(1, 2, 1, projection="3d"), fig.add_subplot(1, 2, 2)]
    >>> claim = session_claim(0, fs=25.0, check_obstacle=False, selected_only=True)  # doctest: +SKIP
    >>> len(draw_pen_path(axes, claim)) > 0  # doctest: +SKIP
    True
    >>> axes[0].name
    '3d'
    """
    if not isinstance(claim, SessionClaim):
        raise TypeError(f"claim must be a SessionClaim, got {type(claim).__name__}")
    ax3, ax2 = _check_axes(axes, 2)
    if not hasattr(ax3, "plot3D"):
        raise TypeError("the first of axes must be 3-D axes (projection='3d')")
    _draw_obstacle_and_circles(ax3, ax2, claim.demonstrations.scene)
    styles = {
        "reference": dict(color="0.3", lw=2.4, alpha=0.5, label="clean reference"),
        "equal": dict(color="tab:blue", lw=0.9, label="equal weights"),
        "weighted": dict(color="tab:red", lw=1.3, label=f"weighted ({scheme}, learned)"),
    }
    for name, style in styles.items():
        tip = claim.tips[name]
        if name != "equal":
            ax3.plot(tip[:, 0], tip[:, 1], tip[:, 2], **style)
        ax2.plot(tip[:, 0], tip[:, 1], **style)
    ax3.set_xlabel("x (m)")
    ax3.set_ylabel("y (m)")
    ax3.set_zlabel("z (m)")
    ax3.set_title("(a) pen tip executing the learned task")
    ax3.view_init(elev=28, azim=-125)
    ax2.set_aspect("equal")
    ax2.set_xlabel("x (m)")
    ax2.set_ylabel("y (m)")
    ax2.set_title("(b) top view")
    ax2.legend(loc="upper left", fontsize=7)
    return pen_path_figure_data(claim)
