"""Paper 1's sEMG experiment rows (Figs. 1, 2, 6, App. 3): the library behind the notebooks."""

from __future__ import annotations

import warnings

import matplotlib
import numpy as np
import pandas as pd
import pytest

from repro.emg import aie_aif, energy_separation, hilbert_am_fm, subbands
from repro.experiments import fatigue_learning as fl
from repro.fatigue import OnsetWarning, fatigue_onset, feature_by_trial
from repro.paths import MYO_SESSION
from repro.plotting import fatigue_learning as plots
from repro.synthetic.semg import semg_session

matplotlib.use("Agg")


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


def test_onset_trials_synthetic_default_is_the_session_and_severity_zero_removes_the_trend():
    tr = fl.onset_trials(quick=True)
    ref = semg_session(0, max_duration_s=10.0)
    assert tr.source == "synthetic" and tr.true_onset == ref.onset_trial
    for a, b in zip(tr.recordings, ref.recordings):
        np.testing.assert_array_equal(a, b)
    flat = fl.onset_trials(quick=True, severity=0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", OnsetWarning)
        strong = fl.onset_analysis(tr)
        none = fl.onset_analysis(flat)
    assert strong.onset.trusted
    assert none.onset.r_squared < strong.onset.r_squared


def test_onset_trials_real_one_trial_per_file():
    tr = fl.onset_trials("real", quick=True)
    assert tr.source == "real" and tr.truth is None and np.isnan(tr.true_onset)
    assert len(tr.recordings) == 8 and all(r.shape == (2000, 8) for r in tr.recordings)
    np.testing.assert_array_equal(tr.trials, np.arange(1, 9))


def test_onset_analysis_is_the_paper_chain_and_its_sidecar():
    tr = fl.onset_trials(quick=True)
    a = fl.onset_analysis(tr, channel=1, band="low", window_s=2.0)
    feature = feature_by_trial(tr.recordings, tr.fs, channel=1, band=0, window_s=2.0)
    pd.testing.assert_frame_equal(a.feature, feature)
    ref = fatigue_onset(feature.trial, feature.value)
    assert a.onset.onset == ref.onset
    assert a.weights is not None and a.weights.trials.size == 6
    np.testing.assert_array_equal(a.paper.weights, [0.9, 0.8, 0.7, 0.4, 0.3, 0.2])
    side = fl.onset_sidecar(a, tr)
    assert set(side) == {"windows", "fit", "selected"}
    assert side["fit"].onset_trial.iloc[0] == a.onset.onset
    np.testing.assert_allclose(side["fit"].truth_fatigue, tr.truth.fatigue)
    mid = fl.onset_analysis(tr, band="mid", window_s=1.0)
    assert mid.band == 1 and mid.feature.shape[0] == 2 * a.feature.shape[0]


def test_onset_analysis_of_a_gesture_session_reports_its_trust():
    tr = fl.onset_trials("real", quick=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", OnsetWarning)
        a = fl.onset_analysis(tr)
    side = fl.onset_sidecar(a, tr)
    assert side["fit"].truth_fatigue.isna().all()
    assert isinstance(a.onset.trusted, bool)


def test_onset_analysis_rejects_bad_knobs():
    tr = fl.onset_trials(quick=True)
    with pytest.raises(ValueError, match="band"):
        fl.onset_analysis(tr, band="top")
    with pytest.raises(ValueError, match="channel"):
        fl.onset_analysis(tr, channel=8)
    with pytest.raises(TypeError, match="trials"):
        fl.onset_analysis([np.zeros((400, 8))])
    with pytest.raises(ValueError, match="data_source"):
        fl.onset_trials("both")


def test_feature_noise_ratio_of_the_default_session():
    tr = fl.onset_trials(quick=True)
    a = fl.onset_analysis(tr)
    ratio = fl.feature_noise_ratio(a, tr)
    assert 0.05 < ratio < 2.0
    with pytest.raises(ValueError, match="truth"):
        fl.feature_noise_ratio(a, fl.onset_trials("real", quick=True))


def test_onset_error_grid_is_deterministic_and_measures_the_end_bias():
    runs = fl.onset_error_grid([5.0, 15.0, 25.0], [2.0], [0.2], n_seeds=20, seed=0)
    again = fl.onset_error_grid([5.0, 15.0, 25.0], [2.0], [0.2], n_seeds=20, seed=0)
    pd.testing.assert_frame_equal(runs, again)
    assert len(runs) == 60
    summary = fl.onset_error_summary(runs).set_index("true_onset_trial")
    # measured, could fail: the cubic's inflection recovers a mid-session onset, not one near the ends
    assert summary.loc[15.0, "median_abs_error_trials"] < 1.0
    assert summary.loc[5.0, "median_abs_error_trials"] > 3.0
    assert summary.loc[25.0, "median_abs_error_trials"] > 3.0
    assert summary.loc[15.0, "share_trusted"] == 1.0
    assert (summary.runs == 20).all()


def test_onset_error_grid_truth_matches_a_direct_fit():
    runs = fl.onset_error_grid([12.0], [3.0], [0.0], n_seeds=1)
    from repro.synthetic.session import latent_fatigue

    t = np.repeat(np.arange(1, 31), 10)
    direct = fatigue_onset(t, np.repeat(latent_fatigue(np.arange(1, 31), 12.0, 3.0), 10), warn=False)
    assert runs.onset_trial.iloc[0] == pytest.approx(direct.onset)
    assert runs.error_trials.iloc[0] == pytest.approx(direct.onset - 12.0)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(onsets=[0.5], widths=[2], noises=[0.1]), "onsets"),
        (dict(onsets=[10], widths=[0], noises=[0.1]), "widths"),
        (dict(onsets=[10], widths=[2], noises=[np.nan]), "noises"),
        (dict(onsets=[], widths=[2], noises=[0.1]), "onsets"),
    ],
)
def test_onset_error_grid_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        fl.onset_error_grid(**kwargs, n_seeds=1)


def test_onset_error_summary_needs_grid_columns():
    with pytest.raises(ValueError, match="onset_error_grid"):
        fl.onset_error_summary(pd.DataFrame({"a": [1]}))


def test_figures_draw_every_panel(signals):
    fig = plots.subbands_figure(fl.example_bands(signals))
    assert len(fig.axes) == 8
    fig = plots.frequency_figure(fl.example_frequencies(signals[1:]))
    assert len(fig.axes) == 3
    tr = fl.onset_trials(quick=True)
    fig = plots.onset_figure(fl.onset_analysis(tr), tr)
    assert len(fig.axes) == 2
    summary = fl.onset_error_summary(fl.onset_error_grid([5.0, 15.0], [2.0, 4.0], [0.1, 0.5], n_seeds=2))
    fig = plots.onset_limits_figure(summary, noise_mark=0.3)
    assert len([a for a in fig.axes if a.get_label() != "<colorbar>"]) == 6  # 3 rows x 2 noise levels
    matplotlib.pyplot.close("all")


def test_onset_report_names_the_truth_only_when_known():
    synth = fl.onset_trials(quick=True)
    a = fl.onset_analysis(synth)
    s = fl.onset_summary(a, synth)
    assert s["error_trials"] == pytest.approx(a.onset.onset - synth.true_onset)
    assert s["masked_share"] == pytest.approx(a.feature.invalid_fraction.mean())
    text = fl.onset_report(a, synth)
    assert f"true {synth.true_onset:.2f}" in text and "trusted: True" in text
    real = fl.onset_trials("real", quick=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", OnsetWarning)
        b = fl.onset_analysis(real)
    text = fl.onset_report(b, real)
    assert "no true onset" in text and "nan" not in text.split(";")[0]
    assert all(f"not trusted: {r}" in text for r in b.onset.reasons)


@pytest.mark.parametrize(
    "call, error, match",
    [
        (
            lambda: fl.band_segment(np.ones(2000), 200.0, start_s=1e308),
            ValueError,
            r"outside the signal|start_s=1e\+308 is beyond",
        ),
        (lambda: fl.band_segment(np.ones(2000), 200.0, start_s=np.nan), ValueError, "start_s"),
        (lambda: fl.band_segment(np.ones(2000), 200.0, start_s=0.0, segment_s=0.01), ValueError, "segment_s"),
        (
            lambda: fl.band_segment(np.ones(2000), 200.0, start_s=0.0, method=np.zeros(2)),
            ValueError,
            "method",
        ),
        (lambda: fl.example_signals("real", session_dir=3), TypeError, "session_dir"),
        (lambda: fl.onset_trials("real", session_dir=np.zeros(2)), TypeError, "session_dir"),
        (lambda: fl.example_signals("synthetic", quick="yes"), TypeError, "quick"),
        (lambda: fl.band_summary(5.0, 200.0), TypeError, "contractions"),
        (lambda: fl.onset_error_grid("x", [2], [0.1]), TypeError, "onsets"),
        (lambda: fl.onset_trials(severity=-1.0), ValueError, "severity"),
    ],
)
def test_bad_input_names_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()


def test_reliable_onsets_checks_its_cell():
    summary = fl.onset_error_summary(fl.onset_error_grid([10.0, 15.0], [2.0], [0.1], n_seeds=3))
    assert list(fl.reliable_onsets(summary, width=2.0, noise=0.1)) == [15.0]
    with pytest.raises(ValueError, match="no cell"):
        fl.reliable_onsets(summary, width=3.0, noise=0.1)
    with pytest.raises(TypeError, match="width"):
        fl.reliable_onsets(summary, width="2", noise=0.1)
