"""Plot helpers of paper 2's figures, in the convention both papers share:
``draw_<thing>(ax_or_axes, data..., **style) -> pandas.DataFrame`` draws on the axes it is given
and returns the sidecar rows of what it drew (columns named with their units).

The rows the paper plots (Figs. 8-11, App. Figs. 1-3): pose schedule, m / f / a against time,
calculated robot force against measured force, raw EMG with envelope and fatigue; the FSM
diagram of Fig. 3 (drawn from :func:`repro.arbitration.state_conditions`) and the pre-experiment
panels of Fig. 6.

Modules: :mod:`~repro.plotting.arbitration.runs` (a run against time),
:mod:`~repro.plotting.arbitration.fsm` (Figs. 3 and 6) and :mod:`~repro.plotting.arbitration.loops`
(Fig. 11, App. Fig. 8), on a private ``_common``; every name is re-exported here.
"""

from repro.plotting.arbitration._common import COLOURS
from repro.plotting.arbitration.fsm import PRE_EXPERIMENT_TITLES, draw_fsm, draw_pre_experiment
from repro.plotting.arbitration.loops import draw_loop_entries, draw_loop_regions, draw_rest_vs_rate
from repro.plotting.arbitration.runs import (
    POSE_CAPTION,
    POSE_LABELS,
    POSE_NAMES,
    draw_emg,
    draw_forces,
    draw_forces_compare,
    draw_metrics,
    draw_poses,
)

__all__ = [
    "COLOURS",
    "POSE_LABELS",
    "POSE_NAMES",
    "POSE_CAPTION",
    "PRE_EXPERIMENT_TITLES",
    "draw_metrics",
    "draw_forces",
    "draw_forces_compare",
    "draw_emg",
    "draw_poses",
    "draw_fsm",
    "draw_pre_experiment",
    "draw_loop_entries",
    "draw_loop_regions",
    "draw_rest_vs_rate",
]
