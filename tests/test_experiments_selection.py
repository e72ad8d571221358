"""Paper 1's trial selection (repro.experiments.selection): the onset from the synthetic sEMG, three
trials on each side of it."""

from __future__ import annotations

import numpy as np
import pytest

from repro.experiments.selection import (
    select_trials,
)
from repro.fatigue.onset import PAPER_WEIGHTS
from repro.synthetic.session import make_session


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
