"""Tremor band power and path deviation (repro.synthetic.demonstrations.measures)."""

from __future__ import annotations

import numpy as np
import pytest

from repro.synthetic.demonstrations import path_deviation, tremor_band_power

FS = 50.0


def test_tremor_band_power_of_a_sine():
    t = np.arange(2000) / FS
    x = 0.002 * np.sin(2 * np.pi * 10 * t)
    assert tremor_band_power(x, FS)[0] == pytest.approx(0.002**2 / 2, rel=0.05)
    assert tremor_band_power(0.002 * np.sin(2 * np.pi * 3 * t), FS)[0] < 1e-3 * 0.002**2


def test_path_deviation_matches_brute_force():
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(40, 3)), rng.normal(size=(70, 3))
    brute = np.linalg.norm(a[:, None] - b[None], axis=2).min(axis=1)
    np.testing.assert_allclose(path_deviation(a, b), brute, atol=1e-12)
