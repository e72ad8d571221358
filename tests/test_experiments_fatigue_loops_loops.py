"""Fig. 11's loops as a mechanism (repro.experiments.fatigue_loops.loops)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from repro.experiments import fatigue_loops as fl


def test_structural_result_every_loop_after_the_first_is_the_same():
    """A time-invariant person without noise: loops 2, 3, ... have one duration and one peak."""
    loops = fl.noise_free_loops(0.05, 1.0, duration_s=600.0)
    done = loops[loops.complete]
    assert len(done) >= 4
    spans = (done.end_s - done.start_s).to_numpy()[1:]
    assert np.ptp(spans) <= 0.01  # two control periods
    assert np.ptp(done.peak_f.to_numpy()[1:]) <= 1e-4
    assert (done.high_entries > 0).all()  # and every one reaches the high state


def test_a_change_over_time_can_give_the_papers_account():
    """Without noise, an effort that drops after each rest gives two high loops, then intermediate
    ones, in a band of factors; the unchanging person never does (noise-free arithmetic:
    0.0975 k > A_th > 0.0975 k^2 and 0.1225 k^2 > A_th at A_th = 0.05)."""
    at = fl.loop_outcome(fl.noise_free_loops(0.05, 0.6, duration_s=360.0))
    assert at["matches_paper"] and at["high_in_first_two"] == 2 and at["high_after_second"] == 0
    assert not fl.loop_outcome(fl.noise_free_loops(0.05, 1.0, duration_s=360.0))["matches_paper"]
    assert not fl.loop_outcome(fl.noise_free_loops(0.05, 0.5, duration_s=360.0))["matches_paper"]


def test_loop_outcome_counts():
    loops = pd.DataFrame(
        dict(
            judged=[True, True, True, True, False],
            high_entries=[1, 1, 0, 0, 0],
            start_s=[10, 70, 130, 170, 230],
        )
    )
    out = fl.loop_outcome(loops)
    assert out == dict(
        high_in_first_two=2, high_after_second=0, judged_after_second=2, matches_paper=True, loops_within=4
    )
    with pytest.raises(TypeError, match="loops"):
        fl.loop_outcome(pd.DataFrame({"x": [1]}))
