"""Paper 1, Fig. 7 (repro.experiments.fatigue_learning.dtw): the DTW example of three selected
trials."""

from __future__ import annotations

import numpy as np

from repro.experiments.fatigue_learning.dtw import dtw_example
from repro.experiments.selection import select_trials
from repro.synthetic.session import make_session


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
