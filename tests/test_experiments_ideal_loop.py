"""The closed loop with an ideal force split (repro.experiments.ideal_loop) against the full one."""

from __future__ import annotations

import numpy as np
import pytest

from repro.experiments.arbitration import figure_config
from repro.experiments.arbitration.loops import _rest_into_next_pose, _targets
from repro.experiments.closed_loop import run_experiment
from repro.experiments.ideal_loop import run_ideal_loop


@pytest.fixture(scope="module")
def both():
    # Fig. 10's schedule to just after the change into the high pose (the rest of Discussion D)
    config = figure_config("multi_metric", duration_s=90.0)
    return run_ideal_loop(config, seed=0), run_experiment(config, seed=0)


def test_same_fsm_path_as_the_physics_loop(both):
    ideal, full = both
    li, lf = ideal.control["level"].to_numpy(), full.control["level"].to_numpy()
    changes_i, changes_f = np.flatnonzero(np.diff(li)), np.flatnonzero(np.diff(lf))
    assert len(changes_i) == len(changes_f)
    # the FSM's transitions start within 0.5 s of the full loop's (tolerance: the person's
    # tracking differs by the impedance law's few 1e-6 and the EMG's threshold crossings)
    assert np.max(np.abs(changes_i - changes_f)) / 200.0 <= 0.5
    assert np.array_equal(li[changes_i + 1], lf[changes_f + 1])


def test_same_rest_into_the_high_pose(both):
    rests = [
        _rest_into_next_pose(
            _targets(r), r.control["level"].to_numpy(), r.control["t_s"].to_numpy(), "D_MMP_SIDEWAYS", "D_HMP"
        )
        for r in both
    ]
    assert rests[0] is not None and rests[0] == pytest.approx(rests[1], abs=0.05)


def test_fatigue_follows_the_full_loop(both):
    ideal, full = both
    fi, ff = ideal.control["f"].to_numpy(), full.control["f"].to_numpy()
    ok = np.isfinite(fi) & np.isfinite(ff)
    assert np.max(np.abs(fi[ok] - ff[ok])) < 0.01


def test_robot_share_is_exact_and_deterministic(both):
    ideal, _ = both
    c = ideal.control
    assert np.allclose(c["robot_force_N"], c["a"] * 50.0)
    again = run_ideal_loop(figure_config("multi_metric", duration_s=90.0), seed=0)
    assert again.control["f"].equals(c["f"])


def test_bad_config_is_refused():
    with pytest.raises(TypeError, match="config"):
        run_ideal_loop(3.0)
    with pytest.raises(ValueError, match="seed"):
        run_ideal_loop("high_manipulability", seed=-1)
