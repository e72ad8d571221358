"""Eq. (10) of paper 2 has no equilibrium below 1 while the activation stays above the threshold.

This is why an unchanging simulated person reaches the high-fatigue state in every loop of the
Fig. 11 experiment: whatever constant activation A > A_th the person holds, V rises monotonically
towards 1 (it only recovers when A drops below A_th).  The test is on the model, so it can fail only
if the model's dynamics change.
"""

from __future__ import annotations

import numpy as np
import pytest

from repro.fatigue.model import FatigueModel, fatigue_capacity


@pytest.mark.parametrize("activation", [0.051, 0.1, 0.3, 0.6, 1.0])
@pytest.mark.parametrize("recovery_rate", [0.1, 0.5])
def test_v_rises_monotonically_to_one_above_threshold(activation, recovery_rate):
    fs = 50.0
    model = FatigueModel(fatigue_capacity(60.0), recovery_rate, activation_threshold=0.05)
    # Long enough for V to pass 0.999 at the weakest activation: t = -C_F ln(1e-3) / A.
    duration_s = -model.capacity * np.log(1e-3) / activation
    v = model.simulate(np.full(int(duration_s * fs) + 2, activation), fs, v0=0.2)
    assert np.all(np.diff(v) > 0), "V must rise at every step while A > A_th"
    assert v[-1] > 0.999
    assert v[-1] < 1.0


@pytest.mark.parametrize("activation", [0.0, 0.02, 0.049])
def test_v_decays_below_threshold(activation):
    model = FatigueModel(fatigue_capacity(60.0), 0.5, activation_threshold=0.05)
    v = model.simulate(np.full(2000, activation), 50.0, v0=0.8)
    assert np.all(np.diff(v) < 0) and v[-1] < 0.8
