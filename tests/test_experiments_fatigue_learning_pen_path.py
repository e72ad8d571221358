"""Paper 1, Fig. 10 on one seed (repro.experiments.fatigue_learning.pen_path): the claim on Baxter,
its summary row, the figure rows and the GMR floor."""

from __future__ import annotations

import numpy as np

from repro.experiments.fatigue_learning.pen_path import gmr_floor, pen_path_figure_data, session_claim
from repro.fatigue.onset import PAPER_WEIGHTS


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
    from repro.experiments.fatigue_learning.pen_path import claim_summary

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


def test_claim_figure_rows_and_floor(claim):
    fig = pen_path_figure_data(claim)
    assert set(fig.model) == {"weighted", "equal", "reference", "circle_A", "circle_B", "circle_C"}
    floor = gmr_floor(claim)
    assert len(floor) == 3 and floor.what.iloc[0].startswith("GMR-16 floor")
    # the floor (six clean copies) is below the learned error, and larger than zero
    assert 0 < floor.joint_rmse_rad.iloc[0] < claim.comparison.errors.joint_rmse_rad.max()
