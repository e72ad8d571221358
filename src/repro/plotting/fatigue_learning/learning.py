"""Paper 1, Figs. 7-9: three demonstrations before and after DTW, the W-GMM of one joint with its
GMR and regenerated trajectory, every learned joint (:mod:`repro.experiments.fatigue_learning.dtw`,
:mod:`repro.experiments.fatigue_learning.wgmm`, :mod:`repro.experiments.fatigue_learning.learning`)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.patches import Ellipse

from repro._constraints import Instance, validate_params
from repro.experiments.fatigue_learning.dtw import EXAMPLE, DTWExample
from repro.experiments.fatigue_learning.learning import JOINT, LEARNING, SessionLearning, joints_figure_data
from repro.experiments.fatigue_learning.wgmm import wgmm_figure_data
from repro.plotting.core import _axes_param
from repro.plotting.fatigue_learning._common import _check_axes

#: The weighting scheme's name (it only labels the weighted curve).
_LABEL = Instance(str)


@validate_params({"axes": _axes_param(2), "example": EXAMPLE, "joint": JOINT})
def draw_dtw_example(axes, example: DTWExample, joint: str = "S0") -> pd.DataFrame:
    """Fig. 7 on two axes: (a) the raw joint of three trials on their own clocks, (b) after DTW.

    (b) shows them on the first one's time base.

    Parameters
    ----------
    axes : array_like of matplotlib.axes.Axes
        Two axes.
    example : DTWExample
        :func:`repro.experiments.fatigue_learning.dtw_example`.
    joint : str, default "S0"
        The paper's joint name drawn.

    Returns
    -------
    pandas.DataFrame
        The plotted rows (``example.data``).

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import dtw_example
    >>> example = dtw_example(0, fs=25.0)  # doctest: +SKIP
    >>> draw_dtw_example(Figure().subplots(1, 2), example).shape[1]  # doctest: +SKIP
    4
    >>> Figure().subplots(1, 2).shape   # the two axes it takes
    (2,)
    """
    axes = _check_axes(axes, 2)
    if not isinstance(example, DTWExample):
        raise TypeError(f"example must be a DTWExample, got {type(example).__name__}")
    column = f"{joint}_rad"
    if column not in example.data.columns:
        raise ValueError(f"joint {joint!r} is not in the example (columns {list(example.data.columns)})")
    fatigue = dict(zip(example.table.trial, example.table.fatigue))
    for (panel, trial), part in example.data.groupby(["panel", "trial"]):
        raw = panel == "a_raw"
        label = (
            f"trial {trial} (F = {fatigue[trial]:.2f}, {part.t_s.max():.1f} s)" if raw else f"trial {trial}"
        )
        axes[0 if raw else 1].plot(part.t_s, part[column], lw=1.2, label=label)
    axes[0].set_title(f"(a) raw demonstrations, joint {joint}")
    axes[1].set_title(f"(b) after DTW onto trial {example.trials[0]}'s time base")
    for ax in axes:
        ax.set_xlabel("time (s)")
        ax.legend(loc="best")
    axes[0].set_ylabel(f"{joint} (rad)")
    return example.data


def _draw_components(ax, model) -> None:
    """2-sigma ellipses of a 2-D mixture's components, shaded by prior."""
    for k in range(len(model.weights_)):
        vals, vecs = np.linalg.eigh(model.covariances_[k])
        angle = np.degrees(np.arctan2(vecs[1, -1], vecs[0, -1]))
        ax.add_patch(
            Ellipse(
                model.means_[k],
                4 * np.sqrt(vals[-1]),
                4 * np.sqrt(vals[0]),
                angle=angle,
                facecolor="tab:red",
                alpha=min(1.0, 0.15 + 2 * model.weights_[k]),
                edgecolor="tab:red",
            )
        )


@validate_params({"axes": _axes_param(3), "learning": LEARNING, "joint": JOINT, "scheme": _LABEL})
def draw_wgmm(axes, learning: SessionLearning, joint: str = "S0", scheme: str = "paper") -> pd.DataFrame:
    """Fig. 8 on three axes: training data, the weighted Gaussians, the regenerated joint.

    (a) aligned training data of ``joint``, (b) the weighted Gaussian components over the {s, f}
    samples with the GMR f(s), (c) the regenerated joint beside equal weights and the clean
    reference.

    Parameters
    ----------
    axes : array_like of matplotlib.axes.Axes
        Three axes.
    learning : SessionLearning
        :func:`repro.experiments.fatigue_learning.learn_session`.
    joint : str, default "S0"
        The paper's joint name.
    scheme : str, default "paper"
        Only labels the weighted curve.

    Returns
    -------
    pandas.DataFrame
        The rows of :func:`repro.experiments.fatigue_learning.wgmm_figure_data`.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import learn_session
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> draw_wgmm(Figure().subplots(1, 3), learning, "S1").panel.nunique() > 1  # doctest: +SKIP
    True
    >>> Figure().subplots(1, 3).shape
    (3,)
    """
    axes = _check_axes(axes, 3)
    data = wgmm_figure_data(learning, joint)  # checks learning and joint
    j = learning.demonstrations.paper_joint_names.index(joint)
    w, t, weights = learning.weighted, learning.weighted.t, learning.selection.weights
    cmap = plt.get_cmap("viridis")
    for i, trial in enumerate(learning.trials):
        colour = cmap(1 - weights[i] / max(weights.max(), 1.0))
        axes[0].plot(t, w.aligned[i, :, j], color=colour, lw=1, label=f"trial {trial}, w = {weights[i]:.1f}")
        axes[1].plot(w.s, w.forcing_targets[i, :, j], ".", ms=1.2, color=colour, alpha=0.5)
        axes[2].plot(t, w.aligned[i, :, j], ":", color=colour, lw=0.9)
    _draw_components(axes[1], w.models[j])
    axes[1].plot(w.s, w.forcing[:, j], color="k", lw=1.2, label="GMR f(s)")
    clean = learning.clean_on_learned[:, j]
    axes[2].plot(t, clean, color="0.5", lw=2.5, alpha=0.6, label="clean reference (DTW onto this clock)")
    axes[2].plot(t, learning.equal.joints[:, j], color="tab:blue", lw=1.2, label="equal weights")
    axes[2].plot(t, w.joints[:, j], color="tab:red", lw=1.6, label=f"weighted ({scheme})")
    axes[0].set_title(f"(a) training data, joint {joint} (DTW-aligned)")
    axes[1].set_title(f"(b) {len(w.models[j].weights_)} weighted Gaussian components")
    axes[2].set_title("(c) regenerated trajectory, training samples dotted")
    for ax, xlabel, ylabel in zip(
        axes,
        ("time (s)", "phase s (dimensionless)", "time (s)"),
        (f"{joint} (rad)", "forcing term f (dimensionless)", f"{joint} (rad)"),
    ):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
    axes[0].legend(loc="best", fontsize=7)
    axes[1].legend(loc="best")
    # Below the axes: inside, the legend covered the curves.
    axes[2].legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), fontsize=7, ncol=2, frameon=False)
    return data


@validate_params({"axes": _axes_param(8), "learning": LEARNING, "scheme": _LABEL})
def draw_learned_joints(axes, learning: SessionLearning, scheme: str = "paper") -> pd.DataFrame:
    """Fig. 9 on a 4 x 2 grid of axes: every learned joint with the scheme's and equal weights.

    Also the six aligned trials (thin) and the clean reference; the eighth axes is switched off.

    Parameters
    ----------
    axes : array_like of matplotlib.axes.Axes
        A 4 x 2 grid.
    learning : SessionLearning
        :func:`repro.experiments.fatigue_learning.learn_session`.
    scheme : str, default "paper"
        Only labels the weighted curve.

    Returns
    -------
    pandas.DataFrame
        The rows of :func:`repro.experiments.fatigue_learning.joints_figure_data`.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.fatigue_learning import learn_session
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> draw_learned_joints(Figure().subplots(4, 2), learning).joint.nunique()  # doctest: +SKIP
    7
    >>> Figure().subplots(4, 2).shape
    (4, 2)
    """
    grid = _check_axes(axes, 8)
    data = joints_figure_data(learning)
    w, t = learning.weighted, learning.weighted.t
    for j, name in enumerate(learning.demonstrations.paper_joint_names):
        ax = grid[j]
        for i in range(len(learning.trials)):
            ax.plot(t, w.aligned[i, :, j], color="0.75", lw=0.6)
        ax.plot(t, learning.clean_on_learned[:, j], color="0.35", lw=2.2, alpha=0.6, label="clean reference")
        ax.plot(t, learning.equal.joints[:, j], color="tab:blue", lw=1.0, label="equal weights")
        ax.plot(t, w.joints[:, j], color="tab:red", lw=1.4, label=f"weighted ({scheme})")
        ax.set_title(name)
        ax.set_ylabel("rad")
    grid[-1].axis("off")
    grid[0].legend(loc="best", fontsize=7)
    for ax in grid[-3:-1]:
        ax.set_xlabel("time (s)")
        ax.xaxis.set_tick_params(labelbottom=True)
    return data
