"""Median and mean frequency over sliding windows (repro.emg.spectral), against a per-window scipy loop."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from repro.emg import mean_frequency, median_frequency

FS = 200.0


def _loop_reference(x, fs, window_s, nperseg):
    length = int(round(window_s * fs))
    med, mnf = [], []
    for start in range(0, x.shape[0] - length + 1, length):
        f, p = signal.welch(x[start : start + length], fs=fs, nperseg=nperseg, axis=0)
        c = np.cumsum(p, axis=0)
        m = [
            np.interp(c[-1, j] / 2, np.concatenate([[0], c[:, j]]), np.concatenate([[f[0]], f]))
            for j in range(x.shape[1])
        ]
        med.append(m)
        mnf.append((f[:, None] * p).sum(0) / p.sum(0))
    return np.array(med), np.array(mnf)


def test_median_and_mean_frequency_equal_a_per_window_scipy_loop():
    x = np.random.default_rng(5).standard_normal((6000, 3)) * [1, 2, 3]
    x[:, 1] = signal.lfilter(*signal.butter(2, 30, fs=FS), x[:, 1])
    ref_med, ref_mnf = _loop_reference(x, FS, 2.0, 128)
    med = median_frequency(x, FS, window_s=2.0, nperseg=128)
    mnf = mean_frequency(x, FS, window_s=2.0, nperseg=128)
    np.testing.assert_allclose(med.frequency, ref_med, rtol=1e-10)
    np.testing.assert_allclose(mnf.frequency, ref_mnf, rtol=1e-10)
    np.testing.assert_allclose(med.t_start, np.arange(15) * 2.0)


def test_median_frequency_of_a_tone_and_of_white_noise():
    tone = np.cos(2 * np.pi * 40.0 * np.arange(8000) / FS)
    med = median_frequency(tone, FS, window_s=4.0, nperseg=400)
    assert med.frequency.shape == (10,)
    assert med.frequency == pytest.approx(40.0, abs=0.5)
    white = np.random.default_rng(6).standard_normal(20000)
    assert median_frequency(white, FS, window_s=10.0).frequency == pytest.approx(50.0, abs=3.0)
    assert mean_frequency(white, FS, window_s=10.0).frequency == pytest.approx(50.0, abs=3.0)
