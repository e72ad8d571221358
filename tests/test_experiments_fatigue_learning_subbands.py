"""Paper 1, Fig. 1 (repro.experiments.fatigue_learning.subbands): the subbands of the example signals
against the signal chain, the segment's AIE and the claims rows."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from _fatigue_learning import frame

from repro.emg import energy_separation, subbands
from repro.experiments.fatigue_learning import subbands as fl
from repro.experiments.fatigue_learning.frequency import frequency_segment
from repro.experiments.fatigue_learning.semg import PAPER_BAND_AIE, band_summary, example_signals
from repro.experiments.fatigue_learning.subbands import subband_claims


@pytest.fixture(scope="module")
def signals():
    return example_signals("real", quick=True)


def test_band_segment_is_the_subband_chain_cut_after_filtering(signals):
    s = signals[0]
    table = fl.band_segment(s.x, s.fs, start_s=s.start_s, segment_s=2.0, label="x")
    assert list(table.columns) == ["source", "band", "t_s", "x_counts", "envelope_counts", "aie_counts"]
    assert sorted(table.band.unique()) == [-1, 0, 1, 2] and (table.groupby("band").size() == 400).all()
    centred = s.x - s.x.mean()
    cut = slice(200, 600)
    low = subbands(centred, s.fs)[0]
    env = energy_separation(low, s.fs).amplitude[cut]
    band0 = table[table.band == 0]
    np.testing.assert_allclose(band0.x_counts, low[cut])
    np.testing.assert_allclose(band0.envelope_counts, env)
    assert band0.aie_counts.iloc[0] == pytest.approx(np.nanmean(env))
    np.testing.assert_allclose(table[table.band == -1].x_counts, centred[cut])


def test_segment_outside_the_signal_is_refused(signals):
    s = signals[0]
    with pytest.raises(ValueError, match="outside the signal"):
        fl.band_segment(s.x, s.fs, start_s=s.x.size / s.fs - 1.0)
    with pytest.raises(ValueError, match="dimension"):
        frequency_segment(np.zeros((500, 2)), 200.0, start_s=0.0)


def test_segment_aie_differs_from_the_whole_contraction_value(signals):
    bands = fl.example_bands(signals)
    seg = fl.segment_aie(bands)
    assert seg.shape == (2, 3)
    whole = band_summary(signals[0].contractions, signals[0].fs, channel=1).aie.to_numpy()
    # the segment is one draw of a noisy feature: close to, but not equal to, the mean
    assert not np.allclose(seg.iloc[0].to_numpy(), whole)
    assert np.all(np.abs(seg.iloc[0].to_numpy() / whole - 1) < 1.0)


def test_subband_claims_paper_values_hold_and_far_values_fail():
    table = pd.DataFrame({"ours AIE ch2": list(PAPER_BAND_AIE)})
    rows = frame(subband_claims(table.assign(x=0), "test"))
    assert list(rows.status) == ["holds"] * 3
    assert (rows.kind == "not comparable").all()
    far = frame(subband_claims(pd.DataFrame({"ours AIE ch2": [39.55 * 2.5, 22.29, 16.81 / 3]})))
    assert list(far.status) == ["fails", "holds", "fails"]


@pytest.mark.parametrize(
    "table",
    [pd.DataFrame({"ours AIE ch2": [1.0, 2.0]}), pd.DataFrame({"other": [1.0, 2.0, 3.0]}), [1, 2, 3]],
)
def test_subband_claims_reject_bad_tables(table):
    with pytest.raises((TypeError, ValueError)):
        subband_claims(table)


def test_subband_claims_reject_nan():
    with pytest.raises(ValueError, match="finite"):
        subband_claims(pd.DataFrame({"ours AIE ch2": [1.0, np.nan, 3.0]}))
