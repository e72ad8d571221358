"""The explorer notebooks' library: callbacks that take the knobs as arguments and return a
matplotlib Figure with the numbers it drew (tested without a front end), and one widget layer that
turns a callback and its knob table into a panel.

- :mod:`repro.explore.arbitration`: FSM thresholds/dwell/transition -> a(t); activation schedule,
  MVC, T_end, R, threshold -> f(t); arm joint angles -> force ellipsoid and m (paper 2).
- :mod:`repro.explore.fatigue_learning`: session seed, severity, channel, band, window -> AIE trend,
  cubic and onset; K, scheme, severity -> learned vs reference path (paper 1).
- :func:`explorer` with :class:`Slider` / :class:`Choice` knobs: the panel both notebooks show.

Examples
--------
>>> from repro.explore import explorer
>>> from repro.explore.arbitration import ARM_KNOBS, explore_arm
>>> panel = explorer(explore_arm, ARM_KNOBS, elbow_deg=45.0)  # displayed when run in a notebook
>>> panel.calls, panel.last.interval
(1, 'low')
>>> panel.controls["elbow_deg"].value = 10.0  # what moving the slider does
>>> panel.calls
2
"""

from repro.explore._widgets import Choice, Explorer, Slider, explorer

__all__ = ["Choice", "Explorer", "Slider", "explorer"]
