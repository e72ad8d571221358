"""Measurements on demonstrations used by the tests: tremor band power and path deviation."""

from __future__ import annotations

import numpy as np

from repro._checks import as_float_array, check_sampling_rate

__all__ = ["TREMOR_BAND_HZ", "tremor_band_power", "path_deviation"]

TREMOR_BAND_HZ = (8.0, 12.0)


def tremor_band_power(x, fs: float, band=TREMOR_BAND_HZ) -> np.ndarray:
    """Mean power (units^2) of ``x`` (samples, channels) in ``band`` (Hz), per channel (Welch).

    Used to check that fatigue raises tremor: apply it to joint angles or to the tip path.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.demonstrations import tremor_band_power
    >>> t = np.arange(1000) / 100.0
    >>> x = np.column_stack([np.sin(2 * np.pi * 10 * t), np.sin(2 * np.pi * 3 * t)])  # 10 Hz and 3 Hz
    >>> np.round(tremor_band_power(x, fs=100.0), 3) + 0.0
    array([0.5, 0. ])
    """
    from scipy.signal import welch  # noqa: PLC0415

    x = as_float_array(x, "x", ndim=(1, 2), min_samples=16)
    fs = check_sampling_rate(fs, "fs", above_hz=band[1])
    x2 = x if x.ndim == 2 else x[:, None]
    f, pxx = welch(x2 - x2.mean(axis=0), fs=fs, nperseg=min(256, len(x2)), axis=0)
    sel = (f >= band[0]) & (f <= band[1])
    return np.trapezoid(pxx[sel], f[sel], axis=0)


def path_deviation(tip_path, reference_tip) -> np.ndarray:
    """Distance (m) from each point of ``tip_path`` (samples, 3) to the nearest point of the
    ``reference_tip`` polyline samples (reference, 3): a time-free measure of path deviation.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.demonstrations import path_deviation
    >>> ref = np.column_stack([np.linspace(0.0, 1.0, 101), np.zeros(101), np.zeros(101)])
    >>> np.round(path_deviation(np.array([[0.5, 0.01, 0.0], [0.2, 0.0, 0.003]]), ref), 4)
    array([0.01 , 0.003])
    """
    a = as_float_array(tip_path, "tip_path", ndim=2)
    b = as_float_array(reference_tip, "reference_tip", ndim=2)
    if a.shape[1] != 3 or b.shape[1] != 3:
        raise ValueError("tip_path and reference_tip must have 3 columns")
    from scipy.spatial import cKDTree  # noqa: PLC0415

    return cKDTree(b).query(a)[0]
