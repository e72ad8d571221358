"""Plot helpers of paper 1's figures, one module per figure family (as
:mod:`repro.experiments.fatigue_learning`).

One convention: ``draw_<thing>(axes, data..., **style) -> pandas.DataFrame`` draws on the axes it
is given (one Axes or a sequence / grid of them, made with :func:`repro.plotting.figure_grid`) and
returns the rows it drew, the figure's sidecar for :func:`repro.plotting.save_figure`.

- :mod:`~repro.plotting.fatigue_learning.semg`: Figs. 1-2 (:func:`draw_subbands`, :func:`draw_frequency`).
- :mod:`~repro.plotting.fatigue_learning.onset`: Fig. 6 and App. 3 (:func:`draw_onset`, :func:`draw_onset_limits`).
- :mod:`~repro.plotting.fatigue_learning.learning`: Figs. 7-9 (:func:`draw_dtw_example`, :func:`draw_wgmm`,
  :func:`draw_learned_joints`).
- :mod:`~repro.plotting.fatigue_learning.pen_path`: Fig. 10 (:func:`draw_pen_path`).
- :mod:`~repro.plotting.fatigue_learning.views`: Figs. 3, 5 and App. 1 (:func:`draw_baxter_views`,
  :func:`draw_scene_views`, :func:`draw_demonstrations`).
"""

from __future__ import annotations

from repro.plotting.fatigue_learning.learning import draw_dtw_example, draw_learned_joints, draw_wgmm
from repro.plotting.fatigue_learning.onset import draw_onset, draw_onset_limits
from repro.plotting.fatigue_learning.pen_path import draw_pen_path
from repro.plotting.fatigue_learning.semg import draw_frequency, draw_subbands
from repro.plotting.fatigue_learning.views import draw_baxter_views, draw_demonstrations, draw_scene_views

__all__ = [
    "draw_baxter_views",
    "draw_demonstrations",
    "draw_dtw_example",
    "draw_frequency",
    "draw_learned_joints",
    "draw_onset",
    "draw_onset_limits",
    "draw_pen_path",
    "draw_scene_views",
    "draw_subbands",
    "draw_wgmm",
]
