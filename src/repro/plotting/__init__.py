"""Figures: :func:`save_figure` (PNG + PDF + CSV sidecar, shown inline in a notebook), the shared
style, and one module of plot helpers per paper (:mod:`repro.plotting.fatigue_learning`,
:mod:`repro.plotting.arbitration`)."""

from repro.plotting.core import *  # noqa: F403
from repro.plotting.core import __all__ as __all__
