"""One point of paper 1's weighting grid (repro.experiments.weighting.point)."""

from __future__ import annotations

import numpy as np
import pytest

from repro.experiments.weighting.point import (
    ROW_COLUMNS,
    _selection,
    demonstrations_at,
    oracle_weights,
    weighting_point,
)
from repro.learning import aligned_rmse, learn_trajectory
from repro.sim.baxter import Baxter


@pytest.fixture(scope="module")
def point():
    return weighting_point(2, 1.0, True, n_components=(8,))


def test_point_matches_a_direct_learning_call(point):
    trials, paper, _ = _selection(2)
    demos = demonstrations_at(2, 1.0, True, trials=trials)
    learned = learn_trajectory(demos.joints, paper, demos.fs, reference=0, n_components=8)
    with Baxter(pen_offset=demos.pen_offset) as robot:
        pen = aligned_rmse(robot.tip_path(learned.joints), demos.reference_tip)
    joint = aligned_rmse(learned.joints[:, :6], demos.reference_joints[:, :6])
    row = point[(point.method == "pipeline") & (point.scheme == "paper")].iloc[0]
    assert row.pen_rmse_m == pytest.approx(pen, rel=1e-9)
    assert row.joint_rmse_rad == pytest.approx(joint, rel=1e-9)
    assert list(point.columns) == ROW_COLUMNS
    assert len(point) == 4 + 4  # one K x 4 schemes, and 4 schemes of the no-model average
    # the equal scheme's literal measure is its own reference
    eq = point[point.scheme == "equal"]
    assert np.allclose(eq.closeness_m, eq.closeness_equal_m)


def test_oracle_weights_are_inverse_variance_of_the_truth():
    trials, _, _ = _selection(2)
    demos = demonstrations_at(2, 1.0, True, trials=trials)
    w = oracle_weights(demos, trials)
    for k in range(len(trials)):
        offset = demos.deviation[k] + demos.systematic[k]
        assert w[k] == pytest.approx(1 / np.mean(np.sum(offset**2, axis=1)))
    # more fatigue, larger offsets: the last (most fatigued) trials get the smallest weights
    assert w[-1] < w[0]
    # the systematic error lowers the weight of the fatigued trials
    plain = oracle_weights(demonstrations_at(2, 1.0, False, trials=trials), trials)
    assert w[-1] < plain[-1]
    with pytest.raises(ValueError, match="trials"):
        oracle_weights(demos, [99])
    with pytest.raises(TypeError, match="demos"):
        oracle_weights("demos", trials)


def test_bad_input_names_the_argument():
    with pytest.raises(ValueError, match="seed"):
        weighting_point(-1, 1.0)
    with pytest.raises(ValueError, match="severity"):
        weighting_point(0, float("nan"))
    with pytest.raises(ValueError, match="severity"):
        weighting_point(0, -1.0)
    with pytest.raises(ValueError, match="n_components"):
        weighting_point(0, 1.0, n_components=(0,))
    with pytest.raises(TypeError, match="systematic"):
        weighting_point(0, 1.0, "yes")
