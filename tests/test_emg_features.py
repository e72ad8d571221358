"""Paper 1 sEMG features against ground truth (AM-FM signals with known A and Omega) and scipy."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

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
