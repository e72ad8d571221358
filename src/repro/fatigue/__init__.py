"""Muscle fatigue.

``repro.fatigue.onset`` -- paper 1: cubic fit of a fatigue feature over trials, onset of fatigue,
trial weights.
``repro.fatigue.model`` -- paper 2: the Peternel fatigue/recovery model and its capacity.
``repro.fatigue.calibration`` -- paper 2: the MVC and T_end calibrations (App. C.3).

Everything public in both is re-exported here.
"""

from repro.fatigue.calibration import *  # noqa: F403
from repro.fatigue.calibration import __all__ as _calibration_all
from repro.fatigue.model import *  # noqa: F403
from repro.fatigue.model import __all__ as _model_all
from repro.fatigue.onset import *  # noqa: F403
from repro.fatigue.onset import __all__ as _onset_all

__all__ = [*_onset_all, *_model_all, *_calibration_all]
