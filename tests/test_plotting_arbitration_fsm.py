"""Paper 2's FSM drawn (repro.plotting.arbitration.fsm): Fig. 3's diagram and Fig. 6's panels."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pytest

from repro.arbitration import pre_experiment, state_conditions
from repro.experiments.arbitration import pre_experiment_frame
from repro.plotting.arbitration.fsm import draw_fsm, draw_pre_experiment


def test_fsm_diagram_and_pre_experiment_panels_draw_from_the_library():
    fig, ax = plt.subplots()
    conditions = state_conditions()
    assert draw_fsm(ax, conditions) is conditions
    drawn = {t.get_text() for t in ax.texts}
    assert set(conditions[conditions["mode"] != "hysteresis"]["condition"]) <= drawn
    plt.close(fig)
    fig, axes = plt.subplots(4, 2)
    shown = pre_experiment_frame(pre_experiment(ramp_s=10.0))
    assert draw_pre_experiment(axes, shown) is shown
    assert all(len(ax.get_lines()) == 3 for ax in axes.ravel())
    with pytest.raises(ValueError, match="4 x 2"):
        draw_pre_experiment(axes[:2], pre_experiment_frame(pre_experiment(ramp_s=10.0)))
    plt.close(fig)
