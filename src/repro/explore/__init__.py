"""Callbacks of the explorer notebooks: each takes the knobs as arguments and returns a matplotlib
Figure with the numbers it drew, so the widget layer in the notebook is a few lines and a test can
drive every control without a front end.

- :mod:`repro.explore.arbitration`: FSM thresholds/dwell/transition -> a(t); activation schedule,
  MVC, T_end, R, threshold -> f(t); arm joint angles -> force ellipsoid and m (paper 2).
- :mod:`repro.explore.fatigue_learning`: session seed, severity, channel, band, window -> AIE trend,
  cubic and onset; K, scheme, severity -> learned vs reference path (paper 1).
"""
