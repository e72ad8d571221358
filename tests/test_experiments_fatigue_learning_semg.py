"""Paper 1, Sec. 2 (repro.experiments.fatigue_learning.semg): the example signals of Figs. 1-2, the
whole-contraction AIE/AIF per band and the tables built on them."""

from __future__ import annotations

import numpy as np
import pytest

from repro.emg import aie_aif
from repro.experiments.fatigue_learning import semg as fl
from repro.experiments.fatigue_learning.frequency import aif_comparison
from repro.experiments.fatigue_learning.subbands import aie_comparison, band_segment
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


def test_band_summary_and_tables_are_window_means(signals):
    s = signals[0]
    ref = aie_aif(s.contractions[0], s.fs)
    summary = fl.band_summary(s.contractions, s.fs, channel=1)
    np.testing.assert_allclose(summary.aie, ref[ref.channel == 1].groupby("band").aie.mean())
    table = aie_comparison(s)
    np.testing.assert_allclose(table["ours AIE ch2"], summary.aie.round(2))
    np.testing.assert_allclose(table["ours AIE all ch"], ref.groupby("band").aie.mean().round(2))
    assert list(table["paper AIE"]) == list(fl.PAPER_BAND_AIE)
    aif = aif_comparison(s)
    np.testing.assert_allclose(aif["ours DESA-1 (Hz)"], summary.aif.round(2))
    with pytest.raises(ValueError, match="channel=9"):
        fl.band_summary(s.contractions, s.fs, channel=9)


@pytest.mark.parametrize(
    "call, error, match",
    [
        (
            lambda: band_segment(np.ones(2000), 200.0, start_s=1e308),
            ValueError,
            r"band_segment: start_s=1e\+308 is not allowed",
        ),
        (lambda: band_segment(np.ones(2000), 200.0, start_s=np.nan), ValueError, "start_s"),
        (lambda: band_segment(np.ones(2000), 200.0, start_s=0.0, segment_s=0.01), ValueError, "segment_s"),
        (
            lambda: band_segment(np.ones(2000), 200.0, start_s=0.0, method=np.zeros(2)),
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
