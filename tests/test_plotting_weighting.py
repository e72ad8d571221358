"""Paper 1's weighting-sensitivity figure (repro.plotting.weighting): draw_weighting draws the stored
grid on a 5 x 4 grid of axes and returns the tables it drew."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest

from repro.experiments.weighting import weighting_summary
from repro.experiments.weighting_report import dilution_table, stored_grid
from repro.plotting import figure_grid, sidecar_frame
from repro.plotting.weighting import draw_weighting


@pytest.fixture(scope="module")
def grid():
    rows, floor, _, _ = stored_grid()  # the stored numbers (stale or not: only their drawing is tested)
    return weighting_summary(rows), floor, dilution_table(rows, floor)


def test_draw_weighting_draws_the_grid_and_returns_its_tables(grid):
    summary, floor, dilution = grid
    fig, axes = figure_grid((5, 4), engine="constrained")
    data = draw_weighting(axes, summary, floor, title="stored grid", dilution=dilution)
    assert data.equals(sidecar_frame({"summary": summary, "floor": floor, "dilution": dilution}))
    # the floor axes: every seed's point (mm) and the median per K
    seeds, median = axes[4, 0].get_lines()
    np.testing.assert_allclose(seeds.get_ydata(), 1e3 * floor.pen_rmse_m)
    np.testing.assert_allclose(median.get_ydata(), 1e3 * floor.groupby("n_components").pen_rmse_m.median())
    # a heat map cell is the summary's median ratio of its severity and K
    cell = summary[(summary.method == "pipeline") & (summary.scheme == "paper") & ~summary.systematic]
    image = axes[0, 0].get_images()[0].get_array()
    want = cell.pivot_table(index="severity", columns="n_components", values="median_ratio_pen")
    np.testing.assert_allclose(np.ma.filled(image, np.nan), want.to_numpy(float))
    assert fig.get_suptitle() == "stored grid" and len(fig.axes) == 20 + 2  # two colour bars
    plt.close(fig)


def test_draw_weighting_without_dilution_and_bad_input(grid):
    summary, floor, _ = grid
    fig, axes = figure_grid((5, 4))
    data = draw_weighting(axes, summary, floor, title="t")
    assert list(dict.fromkeys(data.panel)) == ["summary", "floor"] and not axes[4, 3].axison
    with pytest.raises(TypeError, match="5 x 4"):
        draw_weighting(axes[:4], summary, floor, title="t")
    with pytest.raises(
        TypeError, match="draw_weighting: floor=.floor. is not allowed; it must be an instance of DataFrame"
    ):
        draw_weighting(axes, summary, "floor", title="t")
    plt.close(fig)
