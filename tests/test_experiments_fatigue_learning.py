"""Paper 1's experiment (repro.experiments.fatigue_learning, robot learning): trial selection, the
pipeline on a synthetic session, its claim on Baxter, and the numbers the notebooks print."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from repro.experiments.fatigue_learning import (
    SWEEP_COLUMNS,
    demonstration_summary,
    demonstration_traces,
    dtw_example,
    gmr_floor,
    image_stats,
    joint_errors,
    joints_figure_data,
    learn_session,
    literal_eq9_change,
    pen_path_figure_data,
    select_trials,
    session_claim,
    sweep_summary,
    wgmm_figure_data,
)
from repro.fatigue.onset import PAPER_WEIGHTS
from repro.synthetic.session import make_session


@pytest.fixture(scope="module")
def claim():
    # 25 Hz recording (the notebooks' quick mode) keeps this under ~10 s; same pipeline as 50 Hz.
    return session_claim(0, fs=25.0)


def test_session_claim_on_baxter(claim):
    # The learned task, replayed on Baxter, pokes A, B and C within 2 cm and does not hit O.
    weighted = claim.pokes[claim.pokes.model == "weighted"]
    assert list(weighted.circle) == ["A", "B", "C"]
    assert weighted.distance_m.max() < 0.02  # measured 1.9 mm
    cl = claim.clearance.set_index("model")
    assert not cl.hits_obstacle["weighted"]
    assert cl.arm_min_m["weighted"] > 0.01  # measured 4.1 cm
    assert cl.pen_min_m["weighted"] > 0.005  # measured 1.8 cm away from the rest place
    assert cl.rest_penetration_m["weighted"] < 0.01  # measured 3.6 mm pressed into O's top at rest
    # six trials, three each side of the onset, with the paper's weights
    assert np.all(claim.trials[:3] < claim.onset) and np.all(claim.trials[3:] > claim.onset)
    np.testing.assert_allclose(claim.weights, PAPER_WEIGHTS)
    # the replayed pen path is the forward kinematics of the learned joints
    assert claim.tips["weighted"].shape == (claim.comparison.weighted.joints.shape[0], 3)


def _same_row(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(a[k] == b[k] or (a[k] != a[k] and b[k] != b[k]) for k in a)


def test_claim_summary_from_the_selected_trials_only_equals_the_full_session(claim):
    from repro.experiments.fatigue_learning import claim_summary

    # The summary path generates the six selected trials only: the row is identical (==).
    assert _same_row(claim_summary(0, fs=25.0), claim.summary())
    kwargs = dict(fs=25.0, check_obstacle=False, n_components=16)
    for seed in (1, 2):
        full = session_claim(seed, **kwargs)
        short = session_claim(seed, selected_only=True, **kwargs)
        assert _same_row(claim_summary(seed, **kwargs), full.summary())
        assert _same_row(short.summary(), full.summary())
        # The shortcut's demonstrations are the selected trials, in the order of ``trials``.
        assert short.demonstrations.n_trials == 6 and full.demonstrations.n_trials == 30
        for k, trial in enumerate(full.trials):
            np.testing.assert_array_equal(
                short.demonstrations.joints[k], full.demonstrations.joints[trial - 1]
            )
    # Given demonstrations win over the shortcut.
    given = session_claim(0, fs=25.0, demonstrations=claim.demonstrations, selected_only=True)
    assert given.demonstrations is claim.demonstrations and _same_row(given.summary(), claim.summary())


def test_session_claim_errors_on_the_default_seed(claim):
    # Measured on seed 0 at 25 Hz: joint RMSE 0.0228 rad weighted vs 0.0264 equal (ratio 0.86);
    # pen 8.1 mm vs 8.6 mm (0.94; at 50 Hz 1.05): the 16-component GMR's own error (6 mm on the
    # clean reference) is as large as the fatigue effect on the pen path -- see the Fig. 10 notebook.
    assert claim.comparison.ratio_joint < 0.95
    errors = claim.comparison.errors.set_index("model")
    assert errors.pen_rmse_m.max() < 0.012
    assert errors.joint_rmse_rad.max() < 0.04


def test_select_trials_estimates_the_onset_from_semg_and_splits_three_and_three():
    session = make_session(0)
    measured = select_trials(session)
    truth = select_trials(session, onset_from="truth")
    assert abs(measured.onset - session.onset_trial) < 2.0  # the Fig. 6 chain on synthetic sEMG
    for sel in (measured, truth):
        assert len(sel.trials) == 6
        assert (sel.trials < sel.onset).sum() == 3 and (sel.trials > sel.onset).sum() == 3
        np.testing.assert_array_equal(sel.weights, PAPER_WEIGHTS)
    factors = select_trials(session, scheme="factor")
    assert np.all(np.diff(factors.weights) <= 0) and factors.weights.max() <= 1
    with pytest.raises(ValueError, match="onset_from"):
        select_trials(session, onset_from="guess")
    equal = select_trials(session, scheme="equal")
    np.testing.assert_array_equal(equal.trials, measured.trials)
    np.testing.assert_array_equal(equal.weights, np.ones(6))
    with pytest.raises(ValueError, match="scheme"):
        select_trials(session, scheme="factors")
    with pytest.raises(ValueError, match="band"):
        select_trials(session, band="lowest")
    with pytest.raises(TypeError, match="channel"):
        select_trials(session, channel=1.5)
    # another channel, band or window changes the measured onset (the knobs reach the chain)
    other = select_trials(session, band="high", window_s=1.0)
    assert other.onset != measured.onset


@pytest.fixture(scope="module")
def learning():
    return learn_session(0, fs=25.0)


def test_learn_session_and_its_figure_rows(learning):
    assert len(learning.trials) == 6
    np.testing.assert_allclose(learning.selection.weights, PAPER_WEIGHTS)
    assert learning.weighted.alignment.reference == learning.equal.alignment.reference
    n = len(learning.weighted.t)
    assert learning.clean_on_learned.shape == (n, 7)
    data = wgmm_figure_data(learning, "S0")
    assert list(data.columns[:5]) == ["panel", "trial", "weight", "x_t_s_or_phase", "y_rad_or_f"]
    sizes = data.groupby("panel").size()
    assert sizes["a_training"] == 6 * n and sizes["b_components"] == 16 and sizes["c_weighted"] == n
    comp = data[data.panel == "b_components"]
    assert comp.weight.sum() == pytest.approx(1.0)
    table = joint_errors(learning)
    assert list(table.joint)[-1] == "all (Euclidean)" and len(table) == 8
    # the last row is the Euclidean norm of the per-joint errors
    assert table.weighted_rad.iloc[-1] == pytest.approx(np.sqrt(np.sum(table.weighted_rad.iloc[:-1] ** 2)))
    np.testing.assert_allclose(table.ratio, table.weighted_rad / table.equal_rad)
    rows = joints_figure_data(learning)
    assert len(rows) == 7 * n and set(rows.joint) == set(learning.demonstrations.paper_joint_names)
    with pytest.raises(ValueError, match="joint"):
        wgmm_figure_data(learning, "S9")


def test_eq9_read_literally_cancels_the_weights(learning):
    assert literal_eq9_change(learning, "S0") < 1e-12
    assert literal_eq9_change(learning, "W3") < 1e-12


def test_knobs_reach_the_pipeline():
    k8 = learn_session(0, fs=25.0, n_components=8, scheme="equal")
    assert len(k8.weighted.models[0].weights_) == 8
    np.testing.assert_array_equal(k8.selection.weights, np.ones(6))
    # equal weights on both sides: the two learned trajectories coincide
    np.testing.assert_allclose(k8.weighted.joints, k8.equal.joints)


def test_dtw_example():
    ex = dtw_example(0, fs=25.0)
    assert len(ex.trials) == 3 and np.all(np.diff(ex.trials) > 0)
    selection = select_trials(make_session(0))
    assert set(ex.trials) <= set(selection.trials.astype(int))
    assert np.any(ex.trials < selection.onset) and np.any(ex.trials > selection.onset)
    assert ex.table.dtw_distance_rad.iloc[0] == 0.0  # the reference against itself
    assert not ex.table.touches_band.any() and not ex.alignment.any_touches_band
    b = ex.data[ex.data.panel == "b_dtw"]
    assert b.groupby("trial").size().nunique() == 1  # all on the reference's time base


def test_claim_floor_and_sweep_summary(claim):
    fig = pen_path_figure_data(claim)
    assert set(fig.model) == {"weighted", "equal", "reference", "circle_A", "circle_B", "circle_C"}
    floor = gmr_floor(claim)
    assert len(floor) == 3 and floor.what.iloc[0].startswith("GMR-16 floor")
    # the floor (six clean copies) is below the learned error, and larger than zero
    assert 0 < floor.joint_rmse_rad.iloc[0] < claim.comparison.errors.joint_rmse_rad.max()
    sweep = pd.DataFrame([claim.summary(), {**claim.summary(), "seed": 1, "ratio_joint": 1.5}])
    summary = sweep_summary(sweep)
    assert summary["seeds"] == 2 and summary["joint ratio < 1"] == 1
    assert set(SWEEP_COLUMNS) <= set(sweep.columns)
    with pytest.raises(ValueError, match="sweep"):
        sweep_summary(pd.DataFrame())


def test_demonstration_summary_and_traces():
    from repro.synthetic.demonstrations import make_demonstrations

    demos = make_demonstrations(make_session(0, n_trials=4), fs=50.0)
    summary = demonstration_summary(demos)
    assert list(summary.table.trial) == [0, 1, 2, 3, 4]
    assert summary.table.tremor_rms_true_m.iloc[0] == 0.0
    # the measured tremor follows the generator's truth
    measured, truth = summary.table.tremor_rms_measured_m[1:], summary.table.tremor_rms_true_m[1:]
    assert np.corrcoef(measured, truth)[0, 1] > 0.9
    assert summary.table[["poke_A_m", "poke_B_m", "poke_C_m"]].to_numpy().max() < 0.01
    traces = demonstration_traces(demos, 5)
    assert "S0_rad" in traces.columns and set(traces.trial) == {0, 1, 2, 3, 4}
    with pytest.raises(ValueError, match="step"):
        demonstration_traces(demos, 0)
    with pytest.raises(TypeError, match="demos"):
        demonstration_summary("demos")


def test_image_stats():
    from repro.sim.baxter import Render

    image = np.zeros((4, 5, 3), dtype=np.uint8)
    image[1:3, 1:3] = (255, 0, 0)
    render = Render(image=image, camera={"distance_m": 1.0}, view=np.eye(4), projection=np.eye(4))
    stats = image_stats(render)
    assert stats["mean_red"] == pytest.approx(255 * 4 / 20)
    assert stats["foreground_fraction"] == pytest.approx(4 / 20)
    assert stats["distance_m"] == 1.0
    assert "foreground_fraction" not in image_stats(render, foreground=False)
    with pytest.raises(TypeError, match="render"):
        image_stats("render")


# -- the plot helpers (repro.plotting.fatigue_learning) draw what the experiment computed ----------


def test_draw_wgmm_and_joints(learning):
    import matplotlib.pyplot as plt

    from repro.plotting.fatigue_learning import draw_learned_joints, draw_wgmm

    fig, axes = plt.subplots(1, 3)
    data = draw_wgmm(axes, learning, "E1", "paper")
    j = learning.demonstrations.paper_joint_names.index("E1")
    drawn = axes[2].get_lines()[-1].get_ydata()
    np.testing.assert_array_equal(drawn, learning.weighted.joints[:, j])
    np.testing.assert_array_equal(data[data.panel == "c_weighted"].y_rad_or_f, drawn)
    assert len(axes[1].patches) == 16  # one ellipse per component
    assert "dimensionless" in axes[1].get_ylabel()
    # the legend of (c) sits below its axes, off the curves
    assert axes[2].get_legend().get_bbox_to_anchor().y0 < axes[2].get_window_extent().y0
    with pytest.raises(TypeError, match="axes"):
        draw_wgmm(axes[:2], learning)
    plt.close(fig)
    fig, axes = plt.subplots(4, 2)
    data = draw_learned_joints(axes, learning)
    assert len(data) == 7 * len(learning.weighted.t)
    assert not axes[3, 1].axison
    plt.close(fig)


def test_draw_dtw_pen_path_and_demonstrations(claim):
    import matplotlib.pyplot as plt

    from repro.experiments.fatigue_learning import DemonstrationSummary
    from repro.plotting.fatigue_learning import draw_demonstrations, draw_dtw_example, draw_pen_path

    fig, axes = plt.subplots(1, 2)
    ex = dtw_example(0, fs=25.0)
    assert draw_dtw_example(axes, ex) is ex.data
    assert len(axes[0].get_lines()) == len(axes[1].get_lines()) == 3
    plt.close(fig)
    fig = plt.figure()
    ax3, ax2 = fig.add_subplot(1, 2, 1, projection="3d"), fig.add_subplot(1, 2, 2)
    data = draw_pen_path(ax3, ax2, claim)
    weighted = data[data.model == "weighted"]
    np.testing.assert_array_equal(ax2.get_lines()[-1].get_xdata(), weighted.x_m)
    with pytest.raises(TypeError, match="3-D"):
        draw_pen_path(ax2, ax2, claim)
    plt.close(fig)
    demos = claim.demonstrations
    fig = plt.figure()
    summary = demonstration_summary(demos)
    data = draw_demonstrations(fig, demos, summary, 5)
    assert isinstance(summary, DemonstrationSummary)
    assert len(fig.axes) == 12  # 7 joints, 2 pen views, tremor, deviation, colour bar
    assert set(data.trial) == set(range(demos.n_trials + 1))
    assert "poke_A_m" in data.columns
    plt.close(fig)


def test_a_given_session_replaces_the_seed(learning):
    session = make_session(0)
    again = learn_session(5, fs=25.0, session=session)  # the seed is not used
    np.testing.assert_array_equal(again.trials, learning.trials)
    np.testing.assert_allclose(again.weighted.joints, learning.weighted.joints)
    with pytest.raises(TypeError, match="session"):
        learn_session(0, session="session")
    with pytest.raises(ValueError, match="seed"):
        session_claim(-1)


def test_rendered_views_of_baxter_and_the_scene():
    import matplotlib.pyplot as plt

    from repro.experiments.fatigue_learning import baxter_views, scene_views
    from repro.plotting.fatigue_learning import draw_baxter_views, draw_scene_views

    views = baxter_views(64, 48)
    assert list(views.renders) == ["robot", "arm"]
    assert views.renders["arm"].image.shape == (48, 64, 3)
    assert len(views.labels) == 8 and "pen tip" in views.labels
    rows = views.rows
    assert list(rows.columns) == ["panel", "item", "quantity", "value"]
    angles = rows[(rows.panel == "joints") & (rows.quantity == "angle_rad")]
    assert len(angles) == 7 and np.all(np.isfinite(angles.value))
    fractions = rows[rows.quantity == "foreground_fraction"].value
    assert len(fractions) == 2 and np.all((fractions > 0) & (fractions < 1))
    fig, axes = plt.subplots(1, 2)
    assert draw_baxter_views(axes, views) is rows
    assert len(axes[1].texts) == 8
    plt.close(fig)

    scene = scene_views(64, 48)
    assert set(scene.labels) == {"O", "A", "B", "C"}
    ik = scene.rows[scene.rows.quantity == "ik_error_m"].value.iloc[0]
    assert ik < 1e-3  # the pen rests on O within 1 mm
    path = scene.rows[scene.rows.panel == "path"]
    assert set(path.quantity) == {"x_m", "y_m", "z_m", "u_px", "v_px"}
    assert "foreground_fraction" not in set(scene.rows.quantity)
    fig, axes = plt.subplots(1, 2)
    draw_scene_views(axes, scene)
    assert len(axes[1].get_lines()) == 1 and len(axes[1].texts) == 4
    plt.close(fig)
    with pytest.raises(ValueError, match="width"):
        baxter_views(0, 10)
    with pytest.raises(TypeError, match="views"):
        draw_scene_views(axes, "views")


def test_claim_over_seeds_parallel_and_cached_equals_serial(tmp_path, monkeypatch):
    """The Fig. 10 sweep through the runner (2 processes, cache) gives the serial rows exactly."""
    import numpy as np
    import pandas as pd

    from repro.experiments.fatigue_learning import claim_over_seeds, session_claim

    monkeypatch.setenv("REPRO_CACHE", str(tmp_path / "cache"))
    kwargs = dict(fs=25.0, check_obstacle=False)
    serial = pd.DataFrame([session_claim(s, **kwargs).summary() for s in (0, 1)])
    parallel = claim_over_seeds([0, 1], jobs=2, cache=True, **kwargs)
    pd.testing.assert_frame_equal(parallel, serial)
    again = claim_over_seeds([0, 1], jobs=1, cache=True, **kwargs)  # read back from the cache
    pd.testing.assert_frame_equal(again, serial)
    assert any((tmp_path / "cache").rglob("*")), "the sweep stored nothing in the cache"
    assert np.isfinite(serial["ratio_pen"]).all()


def test_learn_session_cache_returns_the_uncached_result(tmp_path, monkeypatch):
    """learn_session's disk cache (shared by Figs. 8 and 9) gives the numbers of an uncached run,
    and a second call reads the entry instead of learning again."""
    import repro.experiments.fatigue_learning.learning as fl

    monkeypatch.setenv("REPRO_CACHE", str(tmp_path))
    fresh = learn_session(1, fs=25.0, n_components=4, cache=False)
    first = learn_session(1, fs=25.0, n_components=4)
    calls = []
    monkeypatch.setattr(fl, "make_demonstrations", lambda *a, **k: calls.append(a))
    again = learn_session(1, fs=25.0, n_components=4)
    assert calls == []  # read from the cache: nothing was generated again
    for got in (first, again):
        np.testing.assert_array_equal(got.weighted.joints, fresh.weighted.joints)
        np.testing.assert_array_equal(got.equal.joints, fresh.equal.joints)
        np.testing.assert_array_equal(got.trials, fresh.trials)
    with pytest.raises(TypeError, match="cache"):
        learn_session(1, fs=25.0, cache="yes")
