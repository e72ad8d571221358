"""Paper 1, Fig. 2 (repro.experiments.fatigue_learning.frequency): the instantaneous frequencies of the
example signals against DESA-1 and Hilbert, and the claims rows."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from _fatigue_learning import frame

from repro.emg import energy_separation, hilbert_am_fm, subbands
from repro.experiments.fatigue_learning import frequency as fl
from repro.experiments.fatigue_learning.frequency import frequency_claims
from repro.experiments.fatigue_learning.semg import PAPER_BAND_AIF, example_signals


@pytest.fixture(scope="module")
def signals():
    return example_signals("real", quick=True)


def test_frequency_segment_matches_desa_and_hilbert(signals):
    s = signals[1]
    table = fl.frequency_segment(s.x, s.fs, start_s=s.start_s, label="y")
    mid = subbands(s.x - s.x.mean(), s.fs)[1]
    cut = slice(int(round(s.start_s * s.fs)), int(round(s.start_s * s.fs)) + 400)
    b1 = table[table.band == 1]
    np.testing.assert_allclose(b1.f_desa1_hz, energy_separation(mid, s.fs).frequency[cut])
    np.testing.assert_allclose(b1.f_hilbert_hz, hilbert_am_fm(mid, s.fs).frequency[cut])
    assert 10 <= b1.aif_hz.iloc[0] <= 50  # the dominant frequency lies in its band
    assert 0 <= b1.invalid_fraction.iloc[0] < 1


def test_frequency_claims_within_twenty_percent():
    ours = [4.57 * 1.19, 31.36 * 0.7, 62.95]
    rows = frame(frequency_claims(pd.DataFrame({"ours DESA-1 (Hz)": ours})))
    assert list(rows.status) == ["holds", "fails", "holds"]
    assert rows.paper_value.tolist() == [f"{v:g} Hz" for v in PAPER_BAND_AIF]
