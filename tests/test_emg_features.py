"""Paper 1 sEMG features against ground truth (AM-FM signals with known A and Omega) and scipy."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import signal

from repro.emg import (
    aie_aif,
    band_limits,
    energy_separation,
    hilbert_am_fm,
    mean_frequency,
    median_frequency,
    subbands,
    teager_kaiser,
)

FS = 200.0
N = np.arange(4000)
ROOT = Path(__file__).resolve().parents[1]
# one carrier in each band of the MYO split: (carrier Hz, AM rate Hz, AM depth, FM rate Hz, FM deviation Hz)
CARRIERS = [(5.0, 0.3, 0.3, 0.2, 1.0), (30.0, 1.0, 0.3, 0.5, 5.0), (70.0, 1.0, 0.3, 0.5, 8.0)]


def am_fm(fc, fa, depth, fm, dev, phi=0.3):
    """x(n) = A(n) cos(Theta(n)) with Theta(n) - Theta(n-1) = Omega(n) exactly (paper 1, Eq. 1)."""
    amp = 1.5 * (1.0 + depth * np.cos(2 * np.pi * fa * N / FS))
    freq = fc + dev * np.sin(2 * np.pi * fm * N / FS)
    theta = np.cumsum(2 * np.pi * freq / FS) + phi
    return amp * np.cos(theta), amp, freq


def band_noise(lo, hi, n=40000, channels=2, seed=0):
    """White Gaussian noise with an ideal (FFT-mask) pass band [lo, hi] Hz."""
    rng = np.random.default_rng(seed)
    spec = np.fft.rfft(rng.standard_normal((n, channels)), axis=0)
    f = np.fft.rfftfreq(n, 1 / FS)
    spec[(f < lo) | (f > hi)] = 0
    return np.fft.irfft(spec, n=n, axis=0)


# ---------------------------------------------------------------- subbands


def test_subbands_shapes_and_limits():
    x = np.random.default_rng(1).standard_normal((1000, 3))
    assert subbands(x, FS).shape == (3, 1000, 3)
    assert subbands(x[:, 0], FS).shape == (3, 1000)
    assert subbands(x, FS, edges=(5.0, 20.0, 60.0)).shape == (4, 1000, 3)
    assert band_limits(FS) == [(0.0, 10.0), (10.0, 50.0), (50.0, 100.0)]


@pytest.mark.parametrize("band,f0", [(0, 3.0), (1, 30.0), (2, 80.0)])
def test_subbands_route_each_tone_to_its_band(band, f0):
    x = np.cos(2 * np.pi * f0 * N / FS)
    bands = subbands(x, FS)
    mid = slice(500, -500)  # away from the filtfilt edge transients
    rms = np.sqrt(np.mean(bands[:, mid] ** 2, axis=1)) / np.sqrt(0.5)
    assert rms[band] == pytest.approx(1.0, abs=0.01)
    assert np.all(np.delete(rms, band) < 0.05)


def test_subbands_equal_scipy_sosfiltfilt():
    x = np.random.default_rng(2).standard_normal(2000)
    sos = signal.butter(4, [10.0, 50.0], btype="bandpass", fs=FS, output="sos")
    np.testing.assert_allclose(subbands(x, FS)[1], signal.sosfiltfilt(sos, x), atol=1e-12)


# ---------------------------------------------------------------- Teager-Kaiser and energy separation


@pytest.mark.parametrize("f0", [2.0, 30.0, 70.0, 95.0])
def test_teager_kaiser_of_a_tone_is_a2_sin2_omega(f0):
    omega = 2 * np.pi * f0 / FS
    x = 1.7 * np.cos(omega * N + 0.4)
    np.testing.assert_allclose(teager_kaiser(x), 1.7**2 * np.sin(omega) ** 2, atol=1e-9)


@pytest.mark.parametrize("fc,fa,depth,fm,dev", CARRIERS)
def test_desa1_recovers_am_fm_noise_free(fc, fa, depth, fm, dev):
    x, amp, freq = am_fm(fc, fa, depth, fm, dev)
    est = energy_separation(x, FS, "desa1")
    v = est.valid
    assert est.invalid_fraction < 0.01  # only the edge samples
    assert np.median(np.abs(est.amplitude[v] / amp[v] - 1)) <= 0.01
    assert np.median(np.abs(est.frequency[v] - freq[v])) <= 0.5


@pytest.mark.parametrize("band", [0, 1, 2])
def test_desa1_at_20_db_snr_within_stated_bounds(band):
    # the pipeline's way: white noise at 20 dB SNR, then the carrier's subband, then DESA-1.
    # Measured worst case over 5 draws: amplitude 3.0 %, frequency 0.44 Hz; bounds 5 % and 1 Hz.
    x, amp, freq = am_fm(*CARRIERS[band])
    rng = np.random.default_rng(10 + band)
    for _ in range(5):
        noise = rng.standard_normal(x.size) * np.sqrt(np.mean(x**2) / 10 ** (20 / 10))
        est = energy_separation(subbands(x + noise, FS)[band], FS, "desa1")
        v = est.valid
        assert np.median(np.abs(est.amplitude[v] / amp[v] - 1)) <= 0.05
        assert np.median(np.abs(est.frequency[v] - freq[v])) <= 1.0


def test_desa2_aliases_above_fs_over_4_and_desa1_does_not():
    for f0, desa2_reads in [(30.0, 30.0), (70.0, 30.0), (90.0, 10.0)]:
        x = np.cos(2 * np.pi * f0 * N / FS + 0.2)
        d1 = energy_separation(x, FS, "desa1")
        d2 = energy_separation(x, FS, "desa2")
        assert np.nanmedian(d1.frequency) == pytest.approx(f0, abs=1e-6)
        assert np.nanmedian(d2.frequency) == pytest.approx(desa2_reads, abs=1e-6)
        assert np.nanmedian(d2.amplitude) == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize("fc,fa,depth,fm,dev", CARRIERS)
def test_desa1_amplitude_agrees_with_scipy_hilbert_envelope(fc, fa, depth, fm, dev):
    x, amp, _ = am_fm(fc, fa, depth, fm, dev)
    est = energy_separation(x, FS, "desa1")
    env = np.abs(signal.hilbert(x))
    mid = slice(200, -200)
    v = est.valid[mid]
    assert np.median(np.abs(est.amplitude[mid][v] / env[mid][v] - 1)) <= 0.01


def test_hilbert_am_fm_matches_scipy_and_truth():
    x, amp, freq = am_fm(*CARRIERS[1])
    est = hilbert_am_fm(x, FS)
    analytic = signal.hilbert(x)
    np.testing.assert_allclose(est.amplitude, np.abs(analytic))
    mid = slice(200, -200)
    assert np.median(np.abs(est.frequency[mid] - freq[mid])) <= 0.5
    assert est.valid.all() and est.invalid_fraction == 0.0


def test_energy_separation_masks_invalid_samples_never_clips():
    x = np.random.default_rng(3).standard_normal((5000, 2))  # broadband: DESA often undefined
    for method in ("desa1", "desa2"):
        est = energy_separation(x, FS, method)
        assert est.amplitude.shape == x.shape and est.valid.shape == x.shape
        assert 0.05 < est.invalid_fraction < 0.9
        assert np.all(np.isnan(est.frequency[~est.valid])) and np.all(np.isnan(est.amplitude[~est.valid]))
        f = est.frequency[est.valid]
        assert np.all(np.isfinite(f)) and np.all(est.amplitude[est.valid] > 0)
        # masked, not clipped: no valid sample sits exactly at 0 or the arccos limit
        limit = FS / 2 if method == "desa1" else FS / 4
        assert np.all((f > 0) & (f < limit + 1e-9))
        assert not est.valid[:2].any() and not est.valid[-2:].any()


# ---------------------------------------------------------------- AIE / AIF


def test_aie_aif_layout_and_tone_values():
    tones = [(4.0, 2.0), (30.0, 1.0), (70.0, 0.5)]  # (Hz, amplitude)
    x = sum(a * np.cos(2 * np.pi * f * N / FS) for f, a in tones)
    x = np.column_stack([x, 2 * x])
    table = aie_aif(x, FS, window_s=2.0)
    assert list(table.columns) == ["t_start", "band", "channel", "aie", "aif", "invalid_fraction"]
    assert len(table) == (4000 // 400) * 3 * 2
    inner = table[(table.t_start > 1) & (table.t_start < 17)]  # away from filter transients
    for band, (f0, a) in enumerate(tones):
        for ch, gain in ((0, 1.0), (1, 2.0)):
            rows = inner[(inner.band == band) & (inner.channel == ch)]
            assert rows.aie.to_numpy() == pytest.approx(a * gain, rel=0.02)
            assert rows.aif.to_numpy() == pytest.approx(f0, abs=0.3)
    assert (inner.invalid_fraction == 0).all()  # a clean tone: only the edge samples masked
    assert table.invalid_fraction.max() <= 0.03


@pytest.mark.parametrize("method", ["desa1", "hilbert"])
def test_aif_of_band_limited_noise_lies_inside_its_band(method):
    limits = band_limits(FS)
    for band, (lo, hi) in enumerate(limits):
        x = band_noise(max(lo, 1.0), min(hi, 99.0), seed=band)
        table = aie_aif(x, FS, window_s=2.0, method=method)
        own = table[table.band == band]
        assert own.aif.between(lo, hi).all(), (band, own.aif.describe())
        # it carries the power: its AIE dominates the other bands'
        assert own.aie.mean() > 5 * table[table.band != band].aie.mean()


def test_aie_aif_desa_on_real_like_noise_reports_invalid_fraction():
    x = np.random.default_rng(4).standard_normal((4000, 1)) * 10
    table = aie_aif(x, FS)
    assert table.invalid_fraction.between(0.0, 1.0).all()
    assert table.invalid_fraction.max() > 0.0
    assert table[["aie", "aif"]].notna().all().all()


def test_real_myo_subbands_masked_share_and_band_frequencies():
    """On the real MYO recording: DESA masks 5-35 % of subband samples; DESA-1 AIF stays in its band."""
    from repro.io import read_myo

    rec = read_myo(ROOT / "data" / "myo-readings-12345-1" / "7.txt")
    x = np.concatenate([rec.emg[s] for s in rec.segments(7)]).astype(float)
    limits = band_limits(rec.fs)
    for method in ("desa1", "desa2"):
        table = aie_aif(x, rec.fs, method=method)
        share = table.groupby("band").invalid_fraction.mean()
        assert share.between(0.05, 0.35).all(), share  # measured: 9.5-22 % (DESA-1), 10-32 % (DESA-2)
    table = aie_aif(x, rec.fs, method="desa1")
    for band, (lo, hi) in enumerate(limits):
        aif = table[table.band == band].aif
        # every window's mean lies in its band up to the filters' transition (measured max 10.24 Hz
        # for band 0); 95 % of windows lie strictly inside
        assert aif.between(lo, hi + 1.0).all() and aif.quantile(0.95) < hi


# ---------------------------------------------------------------- median / mean frequency


def test_overlapping_windows():
    x = np.random.default_rng(7).standard_normal(2000)
    track = median_frequency(x, FS, window_s=2.0, step_s=1.0)
    assert track.t_start.tolist() == list(np.arange(9) * 1.0)


# ---------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    "call,match",
    [
        (lambda x: subbands(x, 90.0), "fs"),  # 50 Hz edge >= fs/2
        (lambda x: subbands(x, FS, edges=(10.0, 100.0)), "fs"),  # edge at Nyquist
        (lambda x: subbands(x[:20], FS), "padding"),  # shorter than filtfilt padding
        (lambda x: subbands(x, FS, edges=(50.0, 10.0)), "edges"),
        (lambda x: subbands(x, FS, edges=()), "edges"),
        (lambda x: subbands(x, -1.0), "fs"),
        (lambda x: energy_separation(x, FS, "desa3"), "method"),
        (lambda x: energy_separation(x[:4], FS), "x"),
        (lambda x: aie_aif(x, FS, window_s=100.0), "window"),
        (lambda x: aie_aif(x, FS, method="teo"), "method"),
        (lambda x: median_frequency(x, FS, window_s=0.0), "window_s"),
        (lambda x: median_frequency(x, FS, window_s=1.0, nperseg=500), "nperseg"),
        (lambda x: median_frequency(np.zeros(1000), FS), "no power"),
        (lambda x: aie_aif(np.zeros((10, 2, 2)), FS), "dimension"),
        (lambda x: aie_aif(np.empty((0, 8)), FS), "at least 1 samples|fewer than 1"),
    ],
)
def test_bad_input_raises_value_error(call, match):
    x = np.random.default_rng(8).standard_normal(1000)
    with pytest.raises(ValueError, match=match):
        call(x)


@pytest.mark.parametrize("bad", [np.nan, np.inf])
@pytest.mark.parametrize(
    "fn",
    [
        lambda x: subbands(x, FS),
        lambda x: teager_kaiser(x),
        lambda x: energy_separation(x, FS),
        lambda x: hilbert_am_fm(x, FS),
        lambda x: aie_aif(x, FS),
        lambda x: median_frequency(x, FS),
    ],
)
def test_nan_or_inf_rejected(fn, bad):
    x = np.random.default_rng(9).standard_normal(1000)
    x[500] = bad
    with pytest.raises(ValueError, match="NaN or infinite"):
        fn(x)


def test_non_numeric_input_is_a_type_error():
    with pytest.raises(TypeError, match="x"):
        subbands("emg", FS)
    with pytest.raises(TypeError, match="fs"):
        subbands(np.ones(1000), "200")
    assert isinstance(aie_aif(np.ones(1000) + np.arange(1000) % 3, FS), pd.DataFrame)


# ---------------------------------------------------------------- recordings in place of arrays


def _recording(seconds=6.0):
    from repro.io import read_myo
    from repro.paths import MYO_SESSION

    rec = read_myo(MYO_SESSION / "7.txt")
    n = int(seconds * rec.fs)
    return type(rec)(emg=rec.emg[:n], labels=rec.labels[:n], fs=rec.fs, path=rec.path)


@pytest.mark.parametrize(
    "fn",
    [
        lambda x, fs: aie_aif(x, fs),
        lambda x, fs: subbands(x, fs),
        lambda x, fs: energy_separation(x, fs).amplitude,
        lambda x, fs: hilbert_am_fm(x, fs).frequency,
        lambda x, fs: median_frequency(x, fs).frequency,
        lambda x, fs: mean_frequency(x, fs).frequency,
    ],
    ids=["aie_aif", "subbands", "energy_separation", "hilbert_am_fm", "median_frequency", "mean_frequency"],
)
def test_feature_functions_accept_a_recording(fn):
    rec = _recording()
    from_rec, from_arr = fn(rec, None), fn(rec.emg, rec.fs)
    if isinstance(from_arr, pd.DataFrame):
        pd.testing.assert_frame_equal(from_rec, from_arr)
    else:
        np.testing.assert_array_equal(from_rec, from_arr)


def test_teager_kaiser_accepts_a_recording():
    rec = _recording()
    np.testing.assert_array_equal(teager_kaiser(rec), teager_kaiser(rec.emg))


def test_recording_rate_must_agree_and_arrays_need_fs():
    rec = _recording()
    with pytest.raises(ValueError, match="disagrees with x.fs"):
        aie_aif(rec, 100.0)
    with pytest.raises(TypeError, match="fs .Hz. is required"):
        aie_aif(rec.emg)
    with pytest.raises(ValueError, match="Recording: fs=nan"):  # refused when it is built
        type(rec)(emg=rec.emg, labels=rec.labels, fs=float("nan"), path=rec.path)


def test_absurd_rates_and_windows_are_clear_errors():
    x = np.ones((2000, 2))
    with pytest.raises(ValueError, match=r"too high for the band edge|fs=1e\+308 is (beyond|not allowed)"):
        subbands(x, 1e308)
    with pytest.raises(ValueError, match=r"shorter than one window|window_s=1e\+308 is (beyond|not allowed)"):
        aie_aif(x, 200.0, window_s=1e308)
    with pytest.raises(TypeError, match="method"):
        aie_aif(x, 200.0, method=np.array(["desa1", "desa2"]))
