"""Paper 2's calibrations (App. C.3): the MVC and T_end recovered from synthetic sessions with known truth."""

import numpy as np
import pytest

from repro.emg import linear_envelope
from repro.fatigue import (
    calibrate_endurance,
    calibrate_mvc,
    fatigue_capacity,
)
from repro.synthetic.human import MUSCLES, endurance_session, mvc_session


def test_calibrate_mvc_recovers_truth():
    for name in ("triceps", "latissimus_dorsi"):
        ses = mvc_session(name, seed=1)
        cal = calibrate_mvc(ses.trials, ses.fs)
        assert len(cal.peaks) == 3
        # the paper's rule (max of each trial's envelope) reads the envelope's noise peaks, so it
        # sits slightly above the true MVC; stated tolerance: -5 % .. +15 %
        assert 0.95 * ses.mvc < cal.mvc < 1.15 * ses.mvc, (cal.mvc, ses.mvc)
        assert np.all(cal.peak_times_s > 0.3)


def test_calibrate_endurance_recovers_truth():
    ses = endurance_session("latissimus_dorsi", seed=2)
    assert ses.t_end_s == pytest.approx(MUSCLES["latissimus_dorsi"].t_end_s, abs=1.5)
    envs = [linear_envelope(x, ses.fs) for x in ses.takes]
    cal = calibrate_endurance(envs, ses.fs, ses.mvc, target=0.3, band=0.1)
    # both band crossings are delayed by the same ~0.1 s low-pass lag: durations within 0.5 s
    np.testing.assert_allclose(cal.durations_s, ses.hold_s, atol=0.5)
    assert cal.t_end_s == pytest.approx(ses.t_end_s, abs=0.5)
    assert not cal.censored.any()
    assert cal.capacity == pytest.approx(fatigue_capacity(cal.t_end_s))


def test_calibrate_mvc_ignores_a_dc_offset():
    ses = mvc_session("latissimus_dorsi", seed=0)
    clean = calibrate_mvc(ses.trials, ses.fs)
    offset = calibrate_mvc([t + 5.0 for t in ses.trials], ses.fs)
    # before the offset was removed, the high-pass transient of the +5 step read 0.214 mV
    assert offset.mvc == pytest.approx(clean.mvc, rel=1e-9)
    assert 0.95 * ses.mvc < offset.mvc < 1.15 * ses.mvc
    raw = calibrate_mvc([t + 5.0 for t in ses.trials], ses.fs, remove_offset=False)
    assert raw.mvc > 2 * ses.mvc  # the defect the offset removal fixes, still visible without it
    with pytest.raises(TypeError, match="remove_offset"):
        calibrate_mvc(ses.trials, ses.fs, remove_offset="yes")
