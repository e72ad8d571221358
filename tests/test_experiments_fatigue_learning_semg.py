"""Paper 1, Figs. 1-2 (repro.experiments.fatigue_learning.semg): the example signals, their subbands
and frequencies against the signal chain, the AIE/AIF tables and their claims rows."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from repro.emg import aie_aif, energy_separation, hilbert_am_fm, subbands
from repro.experiments.claims import KINDS, claims_frame
from repro.experiments.fatigue_learning import semg as fl
from repro.experiments.fatigue_learning.semg import (
    PAPER_BAND_AIE,
    PAPER_BAND_AIF,
    frequency_claims,
    subband_claims,
)
from repro.paths import MYO_SESSION
from repro.synthetic.semg import semg_session


@pytest.fixture(scope="module")
def signals():
    return fl.example_signals("real", quick=True)


def test_example_signals_real_then_synthetic(signals):
    real, synth = signals
    assert real.label.startswith("real") and synth.label.startswith("synthetic")
    assert real.fs == synth.fs == 200.0
    assert len(real.contractions) == 1 and real.contractions[0].shape[1] == 8
    assert synth.x.size == 1600  # quick: 8 s of trial 1
    np.testing.assert_array_equal(synth.x, semg_session(0).recordings[0][:1600, 1].astype(float))
    only = fl.example_signals("synthetic", quick=True)
    assert len(only) == 1 and only[0].label == synth.label
    full = fl.example_signals("real")
    assert len(full[0].contractions) > 1  # every fist contraction of 7.txt


def test_example_signals_read_any_folder(tmp_path):
    (tmp_path / "7.txt").write_text((MYO_SESSION / "7.txt").read_text())
    a = fl.example_signals("real", session_dir=tmp_path, quick=True)[0]
    b = fl.example_signals("real", quick=True)[0]
    np.testing.assert_array_equal(a.x, b.x)
    (tmp_path / "7.txt").unlink()
    (tmp_path / "3.txt").write_text((MYO_SESSION / "3.txt").read_text())
    with pytest.raises(ValueError, match="7.txt"):
        fl.example_signals("real", session_dir=tmp_path)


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


def test_segment_outside_the_signal_is_refused(signals):
    s = signals[0]
    with pytest.raises(ValueError, match="outside the signal"):
        fl.band_segment(s.x, s.fs, start_s=s.x.size / s.fs - 1.0)
    with pytest.raises(ValueError, match="dimension"):
        fl.frequency_segment(np.zeros((500, 2)), 200.0, start_s=0.0)


def test_band_summary_and_tables_are_window_means(signals):
    s = signals[0]
    ref = aie_aif(s.contractions[0], s.fs)
    summary = fl.band_summary(s.contractions, s.fs, channel=1)
    np.testing.assert_allclose(summary.aie, ref[ref.channel == 1].groupby("band").aie.mean())
    table = fl.aie_comparison(s)
    np.testing.assert_allclose(table["ours AIE ch2"], summary.aie.round(2))
    np.testing.assert_allclose(table["ours AIE all ch"], ref.groupby("band").aie.mean().round(2))
    assert list(table["paper AIE"]) == list(fl.PAPER_BAND_AIE)
    aif = fl.aif_comparison(s)
    np.testing.assert_allclose(aif["ours DESA-1 (Hz)"], summary.aif.round(2))
    with pytest.raises(ValueError, match="channel=9"):
        fl.band_summary(s.contractions, s.fs, channel=9)


def test_segment_aie_differs_from_the_whole_contraction_value(signals):
    bands = fl.example_bands(signals)
    seg = fl.segment_aie(bands)
    assert seg.shape == (2, 3)
    whole = fl.band_summary(signals[0].contractions, signals[0].fs, channel=1).aie.to_numpy()
    # the segment is one draw of a noisy feature: close to, but not equal to, the mean
    assert not np.allclose(seg.iloc[0].to_numpy(), whole)
    assert np.all(np.abs(seg.iloc[0].to_numpy() / whole - 1) < 1.0)


def frame(rows):
    table = claims_frame(rows)
    assert set(table.kind) <= set(KINDS)
    assert (table.paper == "fatigue_learning").all()
    return table


def test_subband_claims_paper_values_hold_and_far_values_fail():
    table = pd.DataFrame({"ours AIE ch2": list(PAPER_BAND_AIE)})
    rows = frame(subband_claims(table.assign(x=0), "test"))
    assert list(rows.status) == ["holds"] * 3
    assert (rows.kind == "not comparable").all()
    far = frame(subband_claims(pd.DataFrame({"ours AIE ch2": [39.55 * 2.5, 22.29, 16.81 / 3]})))
    assert list(far.status) == ["fails", "holds", "fails"]


def test_frequency_claims_within_twenty_percent():
    ours = [4.57 * 1.19, 31.36 * 0.7, 62.95]
    rows = frame(frequency_claims(pd.DataFrame({"ours DESA-1 (Hz)": ours})))
    assert list(rows.status) == ["holds", "fails", "holds"]
    assert rows.paper_value.tolist() == [f"{v:g} Hz" for v in PAPER_BAND_AIF]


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


@pytest.mark.parametrize(
    "call, error, match",
    [
        (
            lambda: fl.band_segment(np.ones(2000), 200.0, start_s=1e308),
            ValueError,
            r"band_segment: start_s=1e\+308 is not allowed",
        ),
        (lambda: fl.band_segment(np.ones(2000), 200.0, start_s=np.nan), ValueError, "start_s"),
        (lambda: fl.band_segment(np.ones(2000), 200.0, start_s=0.0, segment_s=0.01), ValueError, "segment_s"),
        (
            lambda: fl.band_segment(np.ones(2000), 200.0, start_s=0.0, method=np.zeros(2)),
            TypeError,
            "method",
        ),
        (lambda: fl.example_signals("real", session_dir=3), TypeError, "session_dir"),
        (lambda: fl.example_signals("synthetic", quick="yes"), TypeError, "quick"),
        (lambda: fl.band_summary(5.0, 200.0), TypeError, "contractions"),
    ],
)
def test_bad_input_names_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()
