"""Paper 1's plot helpers (repro.plotting.fatigue_learning): each draw_* draws every panel on the
axes it is given (made by repro.plotting.figure_grid) and returns the rows it drew."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from repro.experiments import fatigue_learning as fl
from repro.plotting import figure_grid, sidecar_frame
from repro.plotting.fatigue_learning import (
    draw_baxter_views,
    draw_demonstrations,
    draw_dtw_example,
    draw_frequency,
    draw_learned_joints,
    draw_onset,
    draw_onset_limits,
    draw_pen_path,
    draw_scene_views,
    draw_subbands,
    draw_wgmm,
)


@pytest.fixture(scope="module")
def signals():
    return fl.example_signals("real", quick=True)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_draw_subbands_and_frequency_draw_every_row(signals):
    bands = fl.example_bands(signals)
    fig, axes = figure_grid((4, len(signals)), sharex=True)
    assert draw_subbands(axes, bands) is bands
    # column 2 (synthetic), band 1: the drawn signal is the band's rows
    rows = bands[(bands.source == signals[1].label) & (bands.band == 1)]
    np.testing.assert_array_equal(axes[2, 1].get_lines()[0].get_ydata(), rows.x_counts)
    assert f"{rows.aie_counts.iloc[0]:.2f}" in axes[2, 1].get_legend().get_texts()[1].get_text()
    freqs = fl.example_frequencies(signals[1:])
    fig, axes = figure_grid((3, 1))
    assert draw_frequency(axes, freqs, signals[1].fs) is freqs
    desa = freqs[freqs.band == 2].f_desa1_hz.to_numpy()
    np.testing.assert_array_equal(axes[2, 0].get_lines()[1].get_ydata(), desa)
    with pytest.raises(TypeError, match="8 matplotlib axes"):
        draw_subbands(axes, bands)  # 3 axes for 2 sources x 4 rows
    with pytest.raises(ValueError, match="aie_counts"):
        draw_subbands(axes, bands.drop(columns="aie_counts"))


def test_draw_onset_returns_the_onset_sidecar_it_draws():
    trials = fl.onset_trials(quick=True)
    analysis = fl.onset_analysis(trials)
    fig, axes = figure_grid((2, 1), sharex=True)
    data = draw_onset(axes, analysis, trials)
    pd.testing.assert_frame_equal(data, sidecar_frame(fl.onset_sidecar(analysis, trials)))
    assert list(dict.fromkeys(data.panel)) == ["windows", "fit", "selected"]
    top, bottom = axes[:, 0]
    np.testing.assert_array_equal(top.collections[0].get_offsets()[:, 1], analysis.feature.value)
    factors = bottom.get_lines()[0].get_ydata()
    np.testing.assert_array_equal(factors, data[data.panel == "fit"].factor)
    with pytest.raises(TypeError, match="OnsetAnalysis"):
        draw_onset(axes, trials, analysis)
    with pytest.raises(TypeError, match="2 matplotlib axes"):
        draw_onset(axes[0, 0], analysis, trials)


def test_draw_onset_limits_one_cell_per_summary_row():
    summary = fl.onset_error_summary(fl.onset_error_grid([5.0, 15.0], [2.0, 4.0], [0.1, 0.5], n_seeds=2))
    fig, axes = figure_grid((3, 2), engine="constrained")
    assert draw_onset_limits(axes, summary, noise_mark=0.3) is summary
    assert len(fig.axes) == 6 + 3  # 3 rows x 2 noise levels, one colour bar per row
    cells = axes[1, 0].collections[0].get_array()  # share trusted, noise 0.1: widths x onsets
    want = summary[summary.noise == 0.1].pivot(index="width_trials", columns="true_onset_trial")
    np.testing.assert_array_equal(np.ravel(cells), want.share_trusted.to_numpy().ravel())
    assert "0.30" in fig.get_suptitle()
    with pytest.raises(ValueError, match="share_trusted"):
        draw_onset_limits(axes, summary.drop(columns="share_trusted"))


def test_draw_wgmm_and_joints(learning):
    fig, axes = figure_grid((1, 3))
    data = draw_wgmm(axes, learning, "E1", "paper")
    j = learning.demonstrations.paper_joint_names.index("E1")
    drawn = axes[0, 2].get_lines()[-1].get_ydata()
    np.testing.assert_array_equal(drawn, learning.weighted.joints[:, j])
    np.testing.assert_array_equal(data[data.panel == "c_weighted"].y_rad_or_f, drawn)
    assert len(axes[0, 1].patches) == 16  # one ellipse per component
    assert "dimensionless" in axes[0, 1].get_ylabel()
    fig.canvas.draw()  # the layout engine runs when the figure is drawn
    # the legend of (c) sits below its axes, off the curves
    assert axes[0, 2].get_legend().get_window_extent().y1 < axes[0, 2].get_window_extent().y0
    with pytest.raises(TypeError, match="axes"):
        draw_wgmm(axes[0, :2], learning)
    fig, axes = figure_grid((4, 2))
    data = draw_learned_joints(axes, learning)
    assert len(data) == 7 * len(learning.weighted.t)
    assert not axes[3, 1].axison


def test_draw_dtw_pen_path_and_demonstrations(claim):
    fig, axes = figure_grid((1, 2))
    ex = fl.dtw_example(0, fs=25.0)
    assert draw_dtw_example(axes, ex) is ex.data
    assert len(axes[0, 0].get_lines()) == len(axes[0, 1].get_lines()) == 3
    fig, axes = figure_grid([["path", "top"]], projections={"path": "3d"})
    data = draw_pen_path(axes, claim)
    weighted = data[data.model == "weighted"]
    np.testing.assert_array_equal(axes[1].get_lines()[-1].get_xdata(), weighted.x_m)
    with pytest.raises(TypeError, match="3-D"):
        draw_pen_path(axes[::-1], claim)
    demos = claim.demonstrations
    layout = [["a", "b", "c", "d"], ["e", "f", "g", "top"], ["front", "front", "tremor", "distance"]]
    fig, axes = figure_grid(layout, engine="constrained")
    summary = fl.demonstration_summary(demos)
    data = draw_demonstrations(axes, demos, summary, 5)
    assert len(fig.axes) == 12  # 7 joints, 2 pen views, tremor, deviation, colour bar
    assert set(data.trial) == set(range(demos.n_trials + 1))
    np.testing.assert_allclose(axes[9].collections[0].get_offsets()[:, 1], summary.tremor_rms_mm)
    assert "poke_A_m" in data.columns
    with pytest.raises(TypeError, match="11 matplotlib axes"):
        draw_demonstrations(axes[:7], demos, summary, 5)


def test_draw_demonstrations_of_a_subset():
    from repro.synthetic.demonstrations import make_demonstrations
    from repro.synthetic.session import make_session

    session = make_session(0)
    demos = make_demonstrations(session, fs=25.0, trials=[29, 3, 17])  # non-contiguous, out of order
    summary = fl.demonstration_summary(demos)
    fig, axes = figure_grid((3, 4))
    data = draw_demonstrations(axes.ravel()[:11], demos, summary, 10)
    assert set(data.trial) == {0, 3, 17, 29}
    dots = axes.ravel()[9].collections[0]
    np.testing.assert_array_equal(dots.get_offsets()[:, 0], [29, 3, 17])
    np.testing.assert_allclose(dots.get_offsets()[:, 1], summary.tremor_rms_mm)
    np.testing.assert_allclose(dots.get_array(), session.fatigue[[28, 2, 16]])
    truth = axes.ravel()[9].get_lines()[0]
    np.testing.assert_array_equal(truth.get_xdata(), [3, 17, 29])
    other = fl.demonstration_summary(make_demonstrations(session, fs=25.0, trials=[1, 2]))
    with pytest.raises(ValueError, match="summary must be demonstration_summary"):
        draw_demonstrations(axes.ravel()[:11], demos, other, 10)


def test_draw_baxter_views_labels_every_joint():
    views = fl.baxter_views(width=96, height=96)
    fig, axes = figure_grid((1, 2))
    assert draw_baxter_views(axes, views) is views.rows
    labels = [t.get_text() for t in axes[0, 1].texts]
    assert labels == list(views.labels)
    assert axes[0, 0].get_images()[0].get_array().shape[:2] == (96, 96)


def test_draw_scene_views_draws_the_path_and_the_points():
    scene = fl.scene_views(64, 48)
    fig, axes = figure_grid((1, 2))
    assert draw_scene_views(axes, scene) is scene.rows
    (line,) = axes[0, 1].get_lines()
    np.testing.assert_array_equal(line.get_xdata(), scene.path_px[:, 0])
    assert [t.get_text() for t in axes[0, 1].texts] == list(scene.labels)
    with pytest.raises(TypeError, match="views"):
        draw_scene_views(axes, "views")
