"""Paper 1, Figs. 3, 5 and App. 1 (repro.experiments.fatigue_learning.views): the demonstrations'
summary and traces against the generator's truth, the rendered views and their rows."""

from __future__ import annotations

import numpy as np
import pytest

from repro.experiments.fatigue_learning.views import (
    baxter_views,
    demonstration_summary,
    demonstration_traces,
    image_stats,
    scene_views,
)
from repro.synthetic.session import make_session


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


def test_demonstration_summary_and_traces_of_a_subset():
    from repro.synthetic.demonstrations import make_demonstrations

    session = make_session(0, n_trials=4)
    full = demonstration_summary(make_demonstrations(session, fs=25.0)).table.set_index("trial")
    # a non-contiguous subset, out of order: each row is its trial's row of the full session
    demos = make_demonstrations(session, fs=25.0, trials=[4, 2])
    summary = demonstration_summary(demos)
    assert list(summary.table.trial) == [0, 4, 2]
    np.testing.assert_allclose(summary.table.set_index("trial").to_numpy(), full.loc[[0, 4, 2]].to_numpy())
    np.testing.assert_allclose(summary.tremor_rms_mm, full.tremor_rms_measured_m.loc[[4, 2]] * 1e3)
    traces = demonstration_traces(demos, 5)
    fatigue = traces.groupby("trial").fatigue.first()
    assert fatigue.to_dict() == {0: 0.0, 2: session.fatigue[1], 4: session.fatigue[3]}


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


def test_rendered_views_of_baxter_and_the_scene():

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
    scene = scene_views(64, 48)
    assert set(scene.labels) == {"O", "A", "B", "C"}
    ik = scene.rows[scene.rows.quantity == "ik_error_m"].value.iloc[0]
    assert ik < 1e-3  # the pen rests on O within 1 mm
    path = scene.rows[scene.rows.panel == "path"]
    assert set(path.quantity) == {"x_m", "y_m", "z_m", "u_px", "v_px"}
    assert "foreground_fraction" not in set(scene.rows.quantity)
    with pytest.raises(ValueError, match="width"):
        baxter_views(0, 10)


@pytest.mark.parametrize("views", [baxter_views, scene_views])
@pytest.mark.parametrize("size", [dict(width=20000, height=20000), dict(width=64, height=10**6)])
def test_huge_renders_are_refused_before_pybullet_starts(views, size):
    # one cap for both robots' renders (issue 22): Baxter's render used to end in SIGSEGV
    name = next(k for k, v in size.items() if v > 4096)
    with pytest.raises(ValueError, match=rf"{views.__name__}: {name}=\d+ is not allowed; .*\[1, 4096\]"):
        views(**size)
    with pytest.raises(TypeError, match="width"):
        views(width=64.0)
