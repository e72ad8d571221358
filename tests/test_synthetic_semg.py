"""Synthetic MYO sEMG: shape, determinism, and fatigue showing as its truth says."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from repro.emg import aie_aif, median_frequency
from repro.synthetic.semg import (
    BICEPS_CHANNEL,
    N_CHANNELS,
    SemgParams,
    model_psd,
    semg_session,
    semg_trial,
    spectral_truth,
    write_cache,
)
from repro.synthetic.session import make_session

FS = 200.0


@pytest.fixture(scope="module")
def data():
    return semg_session(3)


def test_shapes_dtype_and_device_range(data):
    assert len(data.recordings) == 30 == data.session.n_trials
    for t, rec in zip(data.trials, data.recordings):
        assert rec.dtype == np.int8
        assert rec.shape == (int(round(data.session.durations_s[t - 1] * FS)), N_CHANNELS)
    raw = semg_trial(data.session, 5, quantize=False)
    assert raw.dtype == np.float64
    np.testing.assert_array_equal(np.clip(np.round(raw), -128, 127).astype(np.int8), data.recordings[4])
    assert BICEPS_CHANNEL == 1
    rms = np.sqrt(np.mean(raw**2, axis=0))
    assert np.argmax(rms) == BICEPS_CHANNEL


def test_deterministic_per_seed_and_trial():
    s = make_session(11)
    a = semg_trial(s, 7)
    np.testing.assert_array_equal(a, semg_trial(make_session(11), 7))
    np.testing.assert_array_equal(a, semg_session(11).recordings[6])
    assert not np.array_equal(semg_trial(make_session(12), 7)[:100], a[:100])
    # the sEMG stream is its own: drawing other streams first changes nothing
    s.rng("joints", 7).standard_normal(1000)
    np.testing.assert_array_equal(semg_trial(s, 7), a)


def test_truth_matches_the_session(data):
    truth = data.truth
    np.testing.assert_array_equal(truth.trial, data.trials)
    np.testing.assert_allclose(truth.fatigue, data.session.fatigue)
    assert data.onset_trial == data.session.onset_trial
    assert np.all(np.diff(truth.median_frequency_hz) < 0)  # fatigue rises monotonically
    assert np.all(np.diff(truth.band_rms_0) > 0)
    assert truth.filter(like="band_fraction").sum(axis=1).to_numpy() == pytest.approx(1.0)


def test_model_psd_integrates_to_one_and_band_fractions_are_myo_like():
    f = np.linspace(0, FS / 2, 20001)
    for fat in (0.0, 0.5, 1.0):
        assert np.trapezoid(model_psd(f, fat, FS), f) == pytest.approx(1.0, rel=1e-3)
    t = spectral_truth(make_session(0)).iloc[0]
    # the real MYO fist recording: about 3 % / 25 % / 72 % below 10 / 10-50 / above 50 Hz
    assert t.band_fraction_0 == pytest.approx(0.03, abs=0.01)
    assert t.band_fraction_1 == pytest.approx(0.26, abs=0.03)
    assert t.band_fraction_2 == pytest.approx(0.71, abs=0.03)


def test_measured_spectrum_matches_the_model_psd():
    s = make_session(4, base_duration_s=200.0)  # long trial: Welch variance ~ 6 % per bin
    x = semg_trial(s, 1, quantize=False)[:, BICEPS_CHANNEL]
    # the activation envelope only scales power; normalise both to unit area
    f, p = signal.welch(x / np.std(x), FS, nperseg=128)
    model = model_psd(f, float(s.fatigue[0]), FS)
    p, model = p / np.trapezoid(p, f), model / np.trapezoid(model, f)
    mid = (f > 2) & (f < 95)
    assert np.median(np.abs(p[mid] / model[mid] - 1)) < 0.08


def test_median_frequency_falls_with_fatigue_as_the_truth_says(data):
    measured = np.array(
        [
            median_frequency(rec[:, BICEPS_CHANNEL], FS, window_s=len(rec) / FS).frequency[0]
            for rec in data.recordings
        ]
    )
    truth = data.truth.median_frequency_hz.to_numpy()
    assert np.corrcoef(measured, truth)[0, 1] > 0.9
    assert np.median(np.abs(measured - truth)) < 1.5  # Hz (Welch of a 20-27 s trial)
    assert measured[:5].mean() - measured[-5:].mean() > 0.6 * (truth[:5].mean() - truth[-5:].mean())
    assert np.corrcoef(measured, data.truth.fatigue)[0, 1] < -0.9


def test_low_band_amplitude_rises_with_fatigue(data):
    aie = np.array(
        [aie_aif(rec[:, [BICEPS_CHANNEL]], FS).query("band == 0").aie.mean() for rec in data.recordings]
    )
    truth = data.truth.band_rms_0.to_numpy()
    measured_ratio = aie[-5:].mean() / aie[:5].mean()
    truth_ratio = truth[-5:].mean() / truth[:5].mean()
    assert measured_ratio > 1.5
    assert measured_ratio == pytest.approx(truth_ratio, rel=0.2)
    assert np.corrcoef(aie, truth)[0, 1] > 0.9


def test_max_duration_truncates_and_params_validate():
    short = semg_session(0, max_duration_s=3.0)
    assert all(len(r) == 600 for r in short.recordings)
    with pytest.raises(ValueError, match="channel_gains"):
        SemgParams(channel_gains=(1.0, 2.0))
    with pytest.raises(ValueError, match="kappa"):
        SemgParams(kappa=1.0)


def test_write_cache_is_small_and_byte_stable(tmp_path):
    first = write_cache(tmp_path / "a", seed=0)
    second = write_cache(tmp_path / "b", seed=0)
    assert sum(p.stat().st_size for p in first) < 5e6
    for p, q in zip(first, second):
        assert p.read_bytes() == q.read_bytes()
    arr = np.load(first[0])
    assert arr.dtype == np.int8 and arr.shape[1] == 9
    assert sorted(np.unique(arr[:, 8])) == list(range(1, 31))


def test_bad_input():
    s = make_session(0)
    with pytest.raises(TypeError, match="session"):
        semg_trial(object(), 1)
    with pytest.raises(ValueError, match="trial"):
        semg_trial(s, 31)
    with pytest.raises(ValueError, match="fs"):
        semg_trial(s, 1, fs=0.0)
    with pytest.raises(ValueError, match="fatigue"):
        model_psd([10.0], 1.5)
    with pytest.raises(ValueError, match="max_duration_s"):
        semg_session(0, max_duration_s=0.01)
