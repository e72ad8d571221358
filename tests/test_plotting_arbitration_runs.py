"""Paper 2's panels of a run (repro.plotting.arbitration.runs): each draws on the axes it is given and
returns the sidecar rows of what it drew."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd
import pytest
from test_experiments_arbitration import _result

from repro.experiments.arbitration import control_frame
from repro.plotting.arbitration.runs import (
    POSE_LABELS,
    draw_forces,
    draw_forces_compare,
    draw_metrics,
    draw_poses,
)


def test_pose_labels_fit_their_spans_and_are_spelled_out():
    """Fig. 10's pose bar: every label inside its 20 s span; no raw 'MMP_SIDEWAYS' name."""
    fig, ax = plt.subplots(figsize=(10, 1.0))
    spans = draw_poses(ax, _result())
    assert list(spans.columns) == ["pose", "start_s", "end_s"] and len(spans) == 12  # 240 s, 20 s per pose
    ax.set_xlim(0, 240)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    texts = [t for t in ax.texts if t.get_text()]
    assert {t.get_text() for t in texts} == {POSE_LABELS[p] for p in ("LMP", "MMP", "MMP_SIDEWAYS", "HMP")}
    span_px = ax.transData.transform((20.0, 0))[0] - ax.transData.transform((0.0, 0))[0]
    for t in texts:
        assert "_" not in t.get_text()
        assert t.get_window_extent(renderer).width < span_px, t.get_text()
    plt.close(fig)


def test_force_panel_shows_both_forces_above_the_legend():
    """Fig. 9: the calculated force is drawn on top of the measured one, and the legend sits in
    headroom above every curve."""
    fig, ax = plt.subplots()
    r = _result("fatigue", 60.0, poses=["HMP"], pushes=False)
    drawn = draw_forces(ax, r, desired=False)
    # the sidecar rows of what was drawn: no desired force, no push (this person does not push)
    assert list(drawn.columns) == ["t_s", "measured_force_N", "robot_force_N"]
    pd.testing.assert_frame_equal(drawn, control_frame(r)[list(drawn.columns)])
    labels = [ln.get_label() for ln in ax.get_lines()]
    assert labels.index("robot (calculated)") > labels.index("measured (load cell)")
    calc = ax.get_lines()[labels.index("robot (calculated)")]
    assert calc.get_linestyle() == "--"
    fig.canvas.draw()
    legend_bottom = ax.transData.inverted().transform(ax.get_legend().get_window_extent().p0)[1]
    assert legend_bottom > r.control["measured_force_N"].max()
    plt.close(fig)


def test_compare_panel_and_metrics_panel():
    fig, (ax1, ax2) = plt.subplots(2)
    runs = {"R = 0.1": _result(seconds=20.0), "R = 0.5": _result(seconds=20.0)}
    compared = draw_forces_compare(ax1, runs, desired=50.0)
    assert len(ax1.get_lines()) == 5  # desired + 2 x (calculated, measured)
    assert list(compared["run"].unique()) == list(runs) and len(compared) == 2 * len(
        control_frame(runs["R = 0.1"])
    )
    metrics = draw_metrics(ax2, runs["R = 0.1"])
    assert list(metrics.columns) == ["t_s", "m", "f", "a"]
    assert [ln.get_label() for ln in ax2.get_lines()] == ["m", "f", "a"]
    with pytest.raises(ValueError, match="results"):
        draw_forces_compare(ax1, {})
    with pytest.raises(TypeError, match="result"):
        draw_metrics(ax2, runs["R = 0.1"].control)
    plt.close(fig)
