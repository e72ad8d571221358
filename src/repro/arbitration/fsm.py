"""Paper 2's authority arbitration: a finite state machine from manipulability and fatigue to a(t).

Paper 2 (``arbitration``), Sec. II-A, Fig. 3, Eq. (1)-(2), Discussion C-E.  The arbitration value
``a`` in [0, 1] is the fraction of the desired force that the robot exerts.

The intervals, the states and their levels, and the rules from (m, f) to a target level are in
:mod:`repro.arbitration.levels` (re-exported here); this module steps them in time.

Fatigue hysteresis (Discussion D): once f reaches the high interval the target is 0.9 whatever m
is, and it stays there until f falls below ``low`` (skipping the intermediate states).  The latch
is released if fatigue stops being measured (we cannot know that the muscle is still fatigued).

Timing: after a transition starts, the state is held for at least ``dwell_s``; a transition to a
new level is smoothed over ``transition_s`` by the sigmoid of Eq. (1)-(2).  The paper does not say
from when the dwell is counted; we count it from the *start* of a transition (not from its end),
so with the paper's 5 s dwell and 5 s transition a new transition can begin as soon as the
previous one has completed.

Where we differ from the paper (tested in tests/test_arbitration_fsm.py):

* Eq. (1) read literally feeds the output a(t) back into E(t) (Eq. 2); since a(t) starts at a_0,
  E stays near -(a_t - a_0)/0.04 and a never leaves a_0 (a 0.1 -> 0.9 step is still 0.1000000017
  after 2000 steps).  The reading that works advances a linear ramp ``r`` from a_0 by
  (a_t - a_0) / n per step, n = transition_s * rate_hz (= 1000 at the paper's 200 Hz and 5 s), and
  outputs a_0 + (a_t - a_0) * sigma((r - (a_0 + a_t)/2) / 0.02) for rising steps.
* We write the same sigmoid in the progress p = (r - a_0)/(a_t - a_0) in [0, 1] so that falling
  steps mirror rising ones: ``sigma(abs(a_t - a_0) (p - 1/2) / 0.02)``.  The paper's sigmoid does not
  reach 0 and 1 at the ends of the ramp (for a 0 -> 0.1 step it starts at 7.6 % of the step),
  so we rescale it affinely to run exactly from 0 to 1 over the ramp; the output is continuous
  and every transition ends exactly at a_t after ``transition_s``.  For the paper's 0.1 -> 0.9
  step the difference from the unscaled form is below 3e-9.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import (
    as_float_array,
    check_count,
    sample_count,
)
from repro._constraints import (
    DURATION_S,
    RATE_HZ,
    Array,
    Collection,
    Interval,
    declare_params,
    validate_params,
)
from repro.arbitration.levels import *  # noqa: F403 (the levels, re-exported as before they moved)
from repro.arbitration.levels import (
    _LEVELS_LIST,
    _STATE_OF_LEVEL,
    HIGH,
    LOW,
    METRIC,
    MID,
    NONE,
    THRESHOLD,
    _check_metric,
    _code,
    _thresholds,
)
from repro.arbitration.levels import __all__ as _levels_all

__all__ = ["Arbiter", "simulate", "pre_experiment", *_levels_all]


class Arbiter:
    """The arbitration FSM of paper 2, stepped at the control rate.

    Parameters
    ----------
    rate_hz : float, default 200.0
        Control rate, Hz (paper: 200).
    low : float, default 0.3
        Lower interval threshold for both metrics (paper: 0.3); 0 < low < high.
    high : float, default 0.7
        Upper interval threshold for both metrics (paper: 0.7); high < 1.
    dwell_s : float, default 5.0
        Minimum time in a state, s (paper: 5), counted from the start of the transition into it
        (our reading; the paper does not say).
    transition_s : float, default 5.0
        Duration of the sigmoid transition, s (paper: 5; Eq. 1-2).
    steepness : float, default 0.02
        The sigmoid's denominator of Eq. (2), in units of a (paper: 0.02).

    ``step(m, f)`` takes one sample of each metric (in [0, 1], or ``None``/NaN when not measured)
    and returns a(t).  ``level`` is the target level of the current state, ``state`` its name.

    Examples
    --------
    A good pose and a rested muscle: the FSM leaves the initial state (a = 0) for minimum
    assistance and reaches it after the 5 s transition; fatigue in the high interval then starts
    the move to maximum assistance:

    >>> from repro.arbitration import Arbiter
    >>> arb = Arbiter(rate_hz=200.0)
    >>> a = [arb.step(0.9, 0.1) for _ in range(1000)]  # 5 s
    >>> arb.state, round(a[499], 3), a[-1]
    ('minimum assistance', 0.05, 0.1)
    >>> a = [arb.step(0.9, 0.8) for _ in range(1000)]
    >>> arb.state, arb.latched, round(a[-1], 3)
    ('maximum assistance', True, 0.9)
    """

    @validate_params(
        {
            "rate_hz": RATE_HZ,
            "low": THRESHOLD,
            "high": THRESHOLD,
            "dwell_s": Interval(float, 0.0, limits.MAX_DURATION_S),
            "transition_s": DURATION_S,
            "steepness": Interval(float, 0.0, None, closed="neither"),
        }
    )
    def __init__(
        self,
        rate_hz: float = 200.0,
        low: float = 0.3,
        high: float = 0.7,
        dwell_s: float = 5.0,
        transition_s: float = 5.0,
        steepness: float = 0.02,
    ):
        self.rate_hz = float(rate_hz)
        self.low, self.high = _thresholds("Arbiter", low, high)
        self.dwell_s = float(dwell_s)
        self.transition_s = float(transition_s)
        self.steepness = float(steepness)
        self._dwell_steps = int(round(self.dwell_s * self.rate_hz))
        self._ramp_steps = max(1, int(round(self.transition_s * self.rate_hz)))
        self.reset()

    def reset(self) -> None:
        """Back to the initial state (a = 0, no metric seen)."""
        self._a = 0.0  # output
        self._level = 0.0  # target level of the current state
        self._a0 = 0.0  # where the current transition started
        self._k = self._ramp_steps  # steps into the current transition (== ramp_steps: done)
        self._since = self._dwell_steps  # steps since the last transition started
        self._latched = False
        self._sig0 = 0.0
        self._sig_span = 1.0
        self._gain = 0.0

    @property
    def level(self) -> float:
        """Target level of the current state (read-only)."""
        return self._level

    @property
    def state(self) -> str:
        """Name of the current state (see :data:`STATES`)."""
        return _STATE_OF_LEVEL[self._level]

    @property
    def value(self) -> float:
        """The last output a(t)."""
        return self._a

    @property
    def latched(self) -> bool:
        """True while fatigue hysteresis holds the maximum-assistance state."""
        return self._latched

    @property
    def in_transition(self) -> bool:
        return self._k < self._ramp_steps

    @declare_params({"m": METRIC, "f": METRIC})
    def step(self, m, f) -> float:
        """Advance one control period with metrics ``m``, ``f`` (None/NaN: not measured); return a."""
        # the hot path: a plain float in [0, 1] costs two comparisons; anything else (NaN, None,
        # numpy scalars, text, bools) takes the named check
        low, high = self.low, self.high
        if type(m) is float and 0.0 <= m <= 1.0:
            mi = LOW if m < low else MID if m < high else HIGH
        else:
            mv = _check_metric(m, "m", "Arbiter.step")
            mi = NONE if mv is None else _code(mv, low, high)
        if type(f) is float and 0.0 <= f <= 1.0:
            fi = LOW if f < low else MID if f < high else HIGH
        else:
            fv = _check_metric(f, "f", "Arbiter.step")
            fi = NONE if fv is None else _code(fv, low, high)
        return self._advance(mi, fi)

    def _advance(self, mi: int, fi: int) -> float:
        # Hysteresis latch: set when f enters high, released when f drops below low or is lost.
        if fi == HIGH:
            self._latched = True
        elif fi == LOW or fi == NONE:
            self._latched = False
        desired = 0.9 if self._latched else _LEVELS_LIST[mi][fi]
        self._since += 1
        if desired != self._level and self._since >= self._dwell_steps:
            self._start_transition(desired)
        if self._k < self._ramp_steps:
            self._k += 1
            p = self._k / self._ramp_steps
            z = self._gain * (p - 0.5)
            # A very steep sigmoid (small steepness) would overflow exp(); below -700 it is 0 to
            # within 1e-304, so the step form is exact there.
            s = 1.0 / (1.0 + math.exp(-z)) if z > -700.0 else 0.0
            frac = (s - self._sig0) / self._sig_span
            self._a = (
                self._level if self._k == self._ramp_steps else self._a0 + (self._level - self._a0) * frac
            )
        return self._a

    def _start_transition(self, level: float) -> None:
        self._a0 = self._a  # a transition may start mid-way through another (if dwell < transition)
        self._level = level
        self._k = 0
        self._since = 0
        self._gain = abs(level - self._a0) / self.steepness
        lo = 1.0 / (1.0 + math.exp(0.5 * self._gain)) if 0.5 * self._gain < 700.0 else 0.0
        self._sig0 = lo
        # the logistic is symmetric: sigma(g/2) = 1 - sigma(-g/2); a zero-height step (a == level
        # already) has a flat sigmoid, whose span is set to 1 to avoid 0 / 0
        self._sig_span = 1.0 - 2.0 * lo if lo < 0.5 else 1.0


#: Metric samples stepped one by one through the FSM (NaN: not measured).
METRIC_SAMPLES = Array(1, allow_nan=True, max_size=limits.MAX_SAMPLES)


def _metric_codes(x, name: str, n: int | None, low: float, high: float) -> np.ndarray:
    arr = as_float_array(x, name, finite=False)  # NaN: not measured
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array of samples, got shape {arr.shape}")
    if n is not None and arr.shape[0] != n:
        raise ValueError(f"{name} must have the same length as m ({n}), got {arr.shape[0]}")
    if np.isinf(arr).any():
        raise ValueError(f"{name} contains infinite values; use NaN for 'not measured'")
    measured = ~np.isnan(arr)
    if ((arr[measured] < 0) | (arr[measured] > 1)).any():
        raise ValueError(
            f"{name} must lie in [0, 1] (NaN where not measured); "
            f"got values in [{np.nanmin(arr):g}, {np.nanmax(arr):g}]"
        )
    codes = np.full(arr.shape, NONE, dtype=np.int64)
    codes[measured] = np.where(arr[measured] < low, LOW, np.where(arr[measured] < high, MID, HIGH))
    return codes


@validate_params({"m": METRIC_SAMPLES, "f": METRIC_SAMPLES, "rate_hz": RATE_HZ})
def simulate(m, f, rate_hz: float = 200.0, **arbiter_kwargs) -> np.ndarray:
    """Run a fresh :class:`Arbiter` over metric arrays and return a(t).

    Parameters
    ----------
    m : array_like, shape (samples,)
        Manipulability in [0, 1] at ``rate_hz``; NaN where not measured.
    f : array_like, shape (samples,)
        Fatigue in [0, 1] at ``rate_hz``; NaN where not measured.
    rate_hz : float, default 200.0
        Sample (control) rate, Hz.
    **arbiter_kwargs
        The other :class:`Arbiter` parameters.

    Returns
    -------
    ndarray, shape (samples,)
        Arbitration value a after each step.

    Examples
    --------
    Fatigue only (m not measured), rising from 0 to 1 over 20 s at 200 Hz: minimum assistance
    after the first 5 s transition, the intermediate level once f passes 0.3 (at 6 s), maximum
    assistance 5 s after f passes 0.7 (at 14 s):

    >>> import numpy as np
    >>> from repro.arbitration import simulate
    >>> f = np.linspace(0.0, 1.0, 4000)
    >>> a = simulate(np.full(4000, np.nan), f)
    >>> a[[999, 2399, 3999]].round(3)  # at 5 s, 12 s, 20 s
    array([0.1, 0.5, 0.9])
    """
    a, _ = _run(Arbiter(rate_hz=rate_hz, **arbiter_kwargs), m, f)
    return a


def _run(arb: Arbiter, m, f) -> tuple[np.ndarray, np.ndarray]:
    """Step ``arb`` over metric arrays; return (a, level) after each step."""
    mc = _metric_codes(m, "m", None, arb.low, arb.high)
    fc = _metric_codes(f, "f", mc.shape[0], arb.low, arb.high)
    a = np.empty(mc.shape[0])
    level = np.empty(mc.shape[0])
    advance = arb._advance
    for i, (mi, fi) in enumerate(zip(mc.tolist(), fc.tolist())):
        a[i] = advance(mi, fi)
        level[i] = arb._level
    return a, level


@validate_params(
    {
        "rate_hz": RATE_HZ,
        "ramp_s": DURATION_S,
        "hold_s": Interval(float, 0.0, limits.MAX_DURATION_S),
        "held_values": Collection(),
    }
)
def pre_experiment(
    rate_hz: float = 200.0,
    ramp_s: float = 50.0,
    hold_s: float = 15.0,
    held_values=(0.15, 0.5, 0.85, None),
    **arbiter_kwargs,
) -> pd.DataFrame:
    """The pre-experiment of paper 2 (Sec. III-A, Fig. 6): eight simulated runs of the FSM.

    Left column (column 0): m held at each of ``held_values`` (None: m not measured) while f rises
    uniformly 0 -> 1 over ``ramp_s`` and falls back over ``ramp_s``; right column (column 1) the mirror.
    ``hold_s`` of constant 0 precede the ramp and of constant 0 follow it.

    Parameters
    ----------
    rate_hz : float, default 200.0
        Control rate, Hz.
    ramp_s : float, default 50.0
        Duration of each ramp (up, then down), s.
    hold_s : float, default 15.0
        Duration of the constant 0 before and after the ramps, s.
    held_values : sequence of float or None, default (0.15, 0.5, 0.85, None)
        The values the held metric takes, one per row (None: not measured).
    **arbiter_kwargs
        The other :class:`Arbiter` parameters.

    Returns
    -------
    DataFrame
        Long format: ``row``, ``column``, ``panel`` ('(row,col)'), ``t`` (s), ``m``, ``f``
        (NaN where not measured), ``a`` and ``level`` (the target level of the current state).

    Examples
    --------
    A short version (10 s ramps, 10 s holds).  Each run ends at the level of its last metrics:
    in column 0, f back at 0 with m held at 0.15, 0.5, 0.85 or not measured (0.9, 0.3, 0.1, 0.1);
    in column 1, m back at 0, which is maximum assistance whatever f is:

    >>> from repro.arbitration import pre_experiment
    >>> runs = pre_experiment(ramp_s=10.0, hold_s=10.0)
    >>> runs.panel.nunique(), len(runs)
    (8, 64000)
    >>> runs.groupby("panel").a.last().round(2).to_dict()
    {'(0,0)': 0.9, '(0,1)': 0.3, '(0,2)': 0.1, '(0,3)': 0.1, '(1,0)': 0.9, '(1,1)': 0.9, '(1,2)': 0.9, '(1,3)': 0.9}
    """
    rate_hz, ramp_s, hold_s = float(rate_hz), float(ramp_s), float(hold_s)
    held_values = list(held_values)
    for value in held_values:
        _check_metric(value, "held_values", "pre_experiment")
    # the runs step the FSM sample by sample: bound all of them together, not one run
    n_runs = 2 * len(held_values)
    check_count(
        n_runs * 2.0 * (hold_s + ramp_s) * rate_hz,
        f"{n_runs} runs of 2 * (hold_s={hold_s:g} s + ramp_s={ramp_s:g} s) at rate_hz={rate_hz:g} Hz",
    )
    n_hold = int(round(hold_s * rate_hz))
    n_ramp = sample_count(ramp_s, rate_hz, "ramp_s", fs_name="rate_hz", minimum=1)
    sweep = np.concatenate(
        [np.zeros(n_hold), np.linspace(0, 1, n_ramp), np.linspace(1, 0, n_ramp), np.zeros(n_hold)]
    )
    t = np.arange(sweep.size) / rate_hz
    frames = []
    for column, held in enumerate(("m", "f")):
        for row, value in enumerate(held_values):
            const = np.full(sweep.size, np.nan if value is None else float(value))
            m, f = (const, sweep) if held == "m" else (sweep, const)
            a, level = _run(Arbiter(rate_hz=rate_hz, **arbiter_kwargs), m, f)
            frames.append(
                pd.DataFrame(
                    {
                        "row": row,
                        "column": column,
                        "panel": f"({column},{row})",
                        "t": t,
                        "m": m,
                        "f": f,
                        "a": a,
                        "level": level,
                    }
                )
            )
    return pd.concat(frames, ignore_index=True)
