"""Figure rows and measured claims of paper 2's experiments (Sec. III, Figs. 1, 6, 8-11, App. Figs. 1-3, 7).

Shared by the notebooks, one module each, re-exported here: a figure's set-up as one call
(``figure``: :func:`figure_run`), the runs (``runs``: the configuration each figure runs, full
and quick, and the cached run), the downsampled data sidecars
with units in their column names (``sidecars``), episodes and loops of the FSM's level
(``loops``) and the claims we measure (``claim_rows``) on a
:class:`repro.experiments.closed_loop.ClosedLoopResult`.  The plots themselves are in
:mod:`repro.plotting.arbitration`.
"""

from __future__ import annotations

from repro.experiments.arbitration.claim_rows import (
    claims,
    loop_claims,
    loop_verdicts,
    recovery_transitions_claim,
    run_label,
)
from repro.experiments.arbitration.figure import FigureRun, figure_run
from repro.experiments.arbitration.loops import (
    fatigue_episodes,
    high_state_entries,
    loops_frame,
    loops_from_levels,
    transition_count,
)
from repro.experiments.arbitration.runs import (
    FIGURES,
    adaptation_configs,
    cached_run,
    figure_config,
    run_summary,
)
from repro.experiments.arbitration.sidecars import (
    CONTROL_COLUMNS,
    EMG_COLUMNS,
    control_frame,
    emg_frame,
    levels_visited,
    pre_experiment_frame,
)

__all__ = [
    "FIGURES",
    "CONTROL_COLUMNS",
    "EMG_COLUMNS",
    "figure_config",
    "figure_run",
    "FigureRun",
    "cached_run",
    "run_summary",
    "adaptation_configs",
    "levels_visited",
    "pre_experiment_frame",
    "control_frame",
    "emg_frame",
    "fatigue_episodes",
    "high_state_entries",
    "loops_from_levels",
    "loops_frame",
    "transition_count",
    "claims",
    "loop_claims",
    "loop_verdicts",
    "run_label",
    "recovery_transitions_claim",
]
