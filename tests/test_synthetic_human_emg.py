"""Raw EMG of paper 2's synthetic person (repro.synthetic.human.emg): scaling, determinism, input."""

import numpy as np
import pytest

from repro.emg import linear_envelope
from repro.synthetic.human import hold_profile, synthesize_emg


def test_emg_is_deterministic_and_scaled_by_mvc():
    a = hold_profile([(2, 0.0), (6, 0.6)], 1500.0)
    r1 = synthesize_emg(a, 1500.0, "latissimus_dorsi", seed=7)
    r2 = synthesize_emg(a, 1500.0, "latissimus_dorsi", seed=7)
    np.testing.assert_array_equal(r1.emg, r2.emg)
    assert not np.array_equal(r1.emg, synthesize_emg(a, 1500.0, "latissimus_dorsi", seed=8).emg)
    np.testing.assert_array_equal(r1.activation, a)
    assert np.all(r1.emg[:100] == 0)  # zero activation, no sensor noise: silent
    env = linear_envelope(r1.emg, 1500.0)
    # expected envelope of a steady contraction = A * MVC (within the envelope's ripple)
    assert env[int(4 * 1500) :].mean() == pytest.approx(0.6 * 0.09, rel=0.05)
    multi = synthesize_emg(np.column_stack([a, a]), 1500.0, ["triceps", "anterior deltoid"], seed=1)
    assert multi.emg.shape == (a.size, 2) and multi.muscles == ("triceps", "anterior_deltoid")


def test_bad_input():
    with pytest.raises(ValueError, match="unknown muscle"):
        synthesize_emg(np.zeros(100), 1500.0, "biceps")
    with pytest.raises(ValueError, match="activation"):
        synthesize_emg(np.array([0.5, 1.5]), 1500.0)
    with pytest.raises(ValueError, match="fs"):
        synthesize_emg(np.zeros(10), 500.0)  # Nyquist 250 Hz below the 450 Hz EMG band
    with pytest.raises(ValueError, match="mvc"):
        synthesize_emg(np.zeros(10), 1500.0, mvc=0.0)
    with pytest.raises(ValueError, match="level"):
        hold_profile([(1.0, 2.0)])


def test_overflowing_mvc_is_refused():
    with pytest.raises(ValueError, match="mvc"):
        synthesize_emg(np.full(3000, 0.5), mvc=1e308)  # used to give inf EMG
