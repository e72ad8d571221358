"""App. C.3's calibration sessions of the synthetic person (repro.synthetic.human.calibration)."""

import pytest

from repro.synthetic.human import endurance_session, mvc_session


def test_calibration_sessions_truth():
    ses = mvc_session("triceps", seed=0)
    assert len(ses.trials) == 3 and all(t.size == 4500 for t in ses.trials)
    assert ses.mvc == 0.17
    end = endurance_session("triceps", n_takes=3, seed=0)
    assert len(end.takes) == 3 and end.hold_s.shape == (3,)
    assert end.t_end_s == pytest.approx(94.6, abs=1.5)
