"""sEMG signal processing.

``repro.emg.features`` -- paper 1: subbands, Teager-Kaiser energy, energy separation (DESA-1/2),
Hilbert AM-FM, windowed AIE/AIF, median/mean frequency.
``repro.emg.envelope`` -- paper 2: linear envelope, activation, streaming filters.
``repro.emg.smoothing`` -- generic causal moving average (batch and streaming).

Everything public in both is re-exported here (``repro.emg.subbands``, ``repro.emg.linear_envelope``).
"""

from repro.emg.envelope import *  # noqa: F403
from repro.emg.envelope import __all__ as _envelope_all
from repro.emg.features import *  # noqa: F403
from repro.emg.features import __all__ as _features_all
from repro.emg.smoothing import *  # noqa: F403
from repro.emg.smoothing import __all__ as _smoothing_all
from repro.emg.spectral import *  # noqa: F403
from repro.emg.spectral import __all__ as _spectral_all

__all__ = [*_features_all, *_spectral_all, *_envelope_all, *_smoothing_all]
