"""Fig. 10's rest as a mechanism (repro.experiments.fatigue_loops.rest)."""

from __future__ import annotations

import numpy as np

from repro.experiments import fatigue_loops as fl


def test_rest_falls_with_the_recovery_rate():
    rest = fl.rest_summary(fl.load_loops()[0]["rest"]).sort_values("recovery_rate")
    assert np.all(np.diff(rest.median_rest_s.to_numpy()) < 0)
