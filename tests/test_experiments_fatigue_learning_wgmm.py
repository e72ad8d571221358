"""Paper 1, Fig. 8 (repro.experiments.fatigue_learning.wgmm): Eq. (9) read literally and the W-GMM's
claims rows."""

from __future__ import annotations

import pytest
from _fatigue_learning import frame

from repro.experiments.fatigue_learning.wgmm import literal_eq9_change, wgmm_claims


def test_eq9_read_literally_cancels_the_weights(learning):
    assert literal_eq9_change(learning, "S0") < 1e-12
    assert literal_eq9_change(learning, "W3") < 1e-12


def test_wgmm_claims(learning):
    rows = frame(wgmm_claims(learning, "S0", max_iter=5))
    # the high-weight ratio holds by construction (any weighted fit leans to its heavy data)
    assert rows.kind.tolist() == ["consistency"] * 4
    assert rows.ours[3] == 16 and rows.status[3] == "holds"
    # Eq. (9) read literally cancels the weights; equal weights reproduce sklearn's EM
    assert rows.status[0] == "holds" and rows.status[1] == "holds"
    assert rows.ours[2] > 0
    with pytest.raises(TypeError):
        wgmm_claims("S0")
