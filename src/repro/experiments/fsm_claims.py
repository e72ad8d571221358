"""Paper 2's statements about the arbitration FSM itself (Sec. II-A, Fig. 3, Fig. 6), checked.

Eq. (1)-(2) read literally (:func:`literal_transition`), the levels and intervals of Fig. 3, the
5 s dwell and transition, and the pre-experiment's statements (Sec. III-A and Discussion C-E:
fatigue rising 0 -> 1 in 50 s, maximum assistance for an extended period while fatigue falls,
single-metric levels in the last row, conservative behaviour at (0,0)).  Apart from the literal
reading, every row holds by construction of :mod:`repro.arbitration.fsm`: they are consistency
checks that the FSM does what the paper describes, not evidence that the paper's FSM does.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int, as_positive_float, as_unit_interval, check_count
from repro._constraints import DURATION_S, RATE_HZ, Instance, Interval, validate_params
from repro.arbitration.fsm import interval
from repro.experiments.claims import Claim

__all__ = ["LEVELS", "literal_transition", "dwell_probe", "fsm_claims", "pre_experiment_claims"]

#: The FSM's levels (Sec. II-A).
LEVELS = (0.1, 0.3, 0.5, 0.6, 0.9)


@validate_params(
    {
        "a0": Interval(float, 0.0, 1.0),
        "at": Interval(float, 0.0, 1.0),
        "n_steps": Interval(int, 1, limits.MAX_SAMPLES),
    }
)
def literal_transition(a0: float = 0.1, at: float = 0.9, n_steps: int = 2000) -> np.ndarray:
    """Eq. (1)-(2) iterated as written: ``a(t + dt)`` from ``a(t)`` with
    ``E(t) = -((a0 + at) / 2 - (a(t) + (at - a0) / 1000)) / 0.02``, from ``a(0) = a0``.

    Parameters
    ----------
    a0, at : float
        Initial and target level, in [0, 1].
    n_steps : int, default 2000
        Steps (at 200 Hz, 1000 steps are the 5 s the paper states).

    Returns
    -------
    numpy.ndarray
        (n_steps + 1,) the levels, ``a(0) = a0`` first.

    Examples
    --------
    >>> a = literal_transition(0.1, 0.9, 2000)
    >>> bool(a[-1] - 0.1 < 1e-8)   # the step never leaves a0
    True
    """
    a0, at = as_unit_interval(a0, "a0"), as_unit_interval(at, "at")
    n_steps = as_int(n_steps, "n_steps", minimum=1)
    check_count(n_steps, f"n_steps={n_steps}")
    a = np.empty(n_steps + 1)
    a[0] = a0
    for i in range(n_steps):
        x = a[i]
        e = -((a0 + at) / 2 - (x + (at - a0) / 1000)) / 0.02
        s = 1.0 - 1.0 / (1.0 + math.exp(min(e, 700.0)))
        if x < at:
            a[i + 1] = a0 + (at - a0) * s
        elif x > at:
            a[i + 1] = at + (a0 - at) * s
        else:
            a[i + 1] = x
    return a


def _claim(fig, claim, paper_value, ours, tolerance, kind, because, source) -> Claim:
    return Claim("arbitration", fig, claim, paper_value, float(ours), tolerance, kind, because, source)


@validate_params({"rate_hz": RATE_HZ})
def fsm_claims(rate_hz: float = 200.0) -> list[Claim]:
    """Fig. 3 and Eq. (1)-(2): the literal transition (``measured``), the intervals (``consistency``).

    Parameters
    ----------
    rate_hz : float, default 200.0
        Arbitration rate, Hz; the literal transition runs ``5 s * rate_hz`` steps.

    Returns
    -------
    list of Claim
        The literal Eq. (1)-(2) step from 0.1 to 0.9 (``measured``: it never leaves 0.1, so the row
        fails) and the level intervals' edges (``consistency``).

    Examples
    --------
    >>> [(c.kind, c.status) for c in fsm_claims()]
    [('measured', 'fails'), ('consistency', 'holds')]
    """
    rate_hz = as_positive_float(rate_hz, "rate_hz")
    steps = int(round(5.0 * rate_hz))
    a = literal_transition(0.1, 0.9, steps)
    edges = [(0.2999, "low"), (0.3, "middle"), (0.6999, "middle"), (0.7, "high"), (0.0, "low"), (1.0, "high")]
    right = sum(interval(v) == name for v, name in edges)
    return [
        _claim(
            "Sec. II-A (Eq. 1-2)",
            f"share of a 0.1 -> 0.9 step covered after 5 s ({steps} steps at {rate_hz:g} Hz), Eq. (1)-(2) "
            "read literally",
            "the denominator 1000 was set so the transition takes 5 seconds in total",
            (a[-1] - 0.1) / 0.8,
            ">= 0.99",
            "measured",
            "could fail: the recursion of Eq. (1) could converge to a_t within the 1000 steps",
            "paper: 'the denominator 1000 was set so the transition takes 5 seconds in total'",
        ),
        _claim(
            "Fig. 3",
            "boundary values 0, 0.2999, 0.3, 0.6999, 0.7, 1 in their interval [0, 0.3), [0.3, 0.7), [0.7, 1]",
            "intervals [0, 0.3), [0.3, 0.7) or [0.7, 1] (Sec. II-A)",
            float(right),
            f"== {len(edges)}",
            "consistency",
            "holds by: repro.arbitration.fsm.interval implements the half-open intervals",
            "paper: 'which interval contains m and f : $[0, 0.3)$, $[0.3, 0.7)$ or $[0.7, 1]$'",
        ),
    ]


def _transitions(a: np.ndarray, level: np.ndarray, rate_hz: float) -> pd.DataFrame:
    """Each change of the target level: its start (s) and how long a took to reach the new level (s)."""
    starts = np.flatnonzero(np.diff(level) != 0) + 1
    rows = []
    for k, i in enumerate(starts):
        end = starts[k + 1] if k + 1 < len(starts) else len(level)
        reached = np.flatnonzero(np.isclose(a[i:end], level[i], atol=1e-12))
        rows.append(
            dict(
                start_s=i / rate_hz,
                reach_s=(reached[0] + 1) / rate_hz if reached.size else np.nan,
            )
        )
    return pd.DataFrame(rows, columns=["start_s", "reach_s"])


@validate_params({"rate_hz": RATE_HZ, "duration_s": DURATION_S})
def dwell_probe(rate_hz: float = 200.0, duration_s: float = 60.0) -> float:
    """The shortest time between the starts of two FSM transitions under fast-switching fatigue.

    The fatigue f switches between 0.2 and 0.5 every second (m not measured); the result is the
    dwell the FSM enforces against fast input.

    Parameters
    ----------
    rate_hz : float, default 200.0
        Arbitration rate, Hz.
    duration_s : float, default 60.0
        Length of the probe, s.

    Returns
    -------
    float
        Shortest interval between transition starts, s (``inf`` if fewer than two transitions).

    Examples
    --------
    >>> dwell_probe()   # the 5 s transition of Sec. II-A
    5.0
    """
    from repro.arbitration import Arbiter  # noqa: PLC0415

    rate_hz = as_positive_float(rate_hz, "rate_hz")
    n = as_int(
        round(as_positive_float(duration_s, "duration_s") * rate_hz), "duration_s * rate_hz", minimum=2
    )
    check_count(n, f"duration_s={duration_s:g} s at rate_hz={rate_hz:g} Hz")
    arbiter = Arbiter(rate_hz=rate_hz)
    level = np.empty(n)
    for i in range(n):
        arbiter.step(None, 0.2 if (i // int(rate_hz)) % 2 == 0 else 0.5)
        level[i] = arbiter.level
    starts = np.flatnonzero(np.diff(level) != 0)
    return float(np.min(np.diff(starts)) / rate_hz) if starts.size > 1 else float("inf")


def _panel_facts(data: pd.DataFrame, rate_hz: float) -> dict:
    """What Fig. 6's rows read from the eight runs: transitions, the stretches at 0.9 while f
    falls (left column, rows 0-2), the single-metric levels and panel (0,0)'s share at 0.9."""
    trans, held_down, single, conservative = [], [], set(), np.nan
    for (row, column), g in data.groupby(["row", "column"]):
        a, level, f = g.a.to_numpy(), g.level.to_numpy(), g.f.to_numpy()
        trans.append(_transitions(a, level, rate_hz))
        if column == 0 and row < 3:
            falling = np.r_[False, np.diff(f) < 0]
            held_down.append(np.count_nonzero(falling & np.isclose(level, 0.9)) / rate_hz)
        if row == 3:
            single |= set(np.round(np.unique(level), 2))
        if (row, column) == (0, 0):
            conservative = float(np.mean(np.isclose(level[int(5 * rate_hz) :], 0.9)))
    rise = data[data.column == 0]
    f_rise = rise.groupby("row").apply(
        lambda g: g.t[g.f >= 1.0 - 1e-12].min() - g.t[g.f > 0].min() + 1 / rate_hz
    )
    return dict(
        transitions=pd.concat(trans, ignore_index=True),
        held_down=min(held_down),
        single=single,
        conservative=conservative,
        visited=sorted(set(np.round(np.unique(data.level), 2)) - {0.0}),
        f_rise=float(f_rise.max()),
    )


#: The (row, column) runs of :func:`repro.arbitration.pre_experiment` the claims read.
_RUNS = tuple((row, column) for row in range(4) for column in range(2))


def _check_runs(data: pd.DataFrame, rate_hz: float) -> None:
    """Refuse a frame whose claims would be undefined, naming ``data`` and what it lacks."""
    have = set(zip(data["row"].tolist(), data["column"].tolist(), strict=True))
    missing = [run for run in _RUNS if run not in have]
    if missing:
        raise ValueError(
            f"pre_experiment_claims: data lacks the runs (row, column) {missing}; it must hold the "
            "eight runs of repro.arbitration.pre_experiment"
        )
    shortest = data.groupby(["row", "column"]).size().min() / rate_hz
    if shortest <= 5.0:
        raise ValueError(
            f"pre_experiment_claims: data is too short: its shortest run lasts {shortest:g} s at "
            f"rate_hz={rate_hz:g} Hz, the claims need every run longer than the FSM's 5 s transition"
        )


def _check_facts(facts: dict, data: pd.DataFrame, rate_hz: float) -> None:
    """Refuse runs too short for a claim to have a number (no completed transition, no full ramp)."""
    length = data.groupby(["row", "column"]).size().max() / rate_hz
    if not np.isfinite(facts["transitions"].reach_s.to_numpy(float)).any():
        raise ValueError(
            f"pre_experiment_claims: data is too short: in runs of up to {length:g} s no FSM transition "
            "completes (each takes 5 s, and the state is held 5 s after it starts); use longer ramps "
            "(pre_experiment's default ramp_s is 50 s)"
        )
    if not math.isfinite(facts["f_rise"]):
        raise ValueError(
            "pre_experiment_claims: data is too short: f never reaches 1 in its left-column runs"
        )


def _example_pre_experiment() -> pd.DataFrame:
    from repro.arbitration import pre_experiment  # noqa: PLC0415

    return pre_experiment(ramp_s=10.0, hold_s=2.0)


@validate_params(
    {
        "data": Instance(pd.DataFrame, example=_example_pre_experiment),
        "rate_hz": RATE_HZ,
        "ramp_s": DURATION_S,
    }
)
def pre_experiment_claims(data: pd.DataFrame, *, rate_hz: float = 200.0, ramp_s: float = 50.0) -> list[Claim]:
    """Fig. 6's statements on :func:`repro.arbitration.pre_experiment`'s runs (all ``consistency``).

    The levels visited (Fig. 3's five), the dwell (:func:`dwell_probe`) and transition time (5 s,
    Sec. II-A), the swept ramp (0 -> 1 in ``ramp_s``, Sec. III-A), the shortest stretch at 0.9
    while f falls (Discussion D), the last row's single-metric levels (Discussion C), panel
    (0,0)'s conservatism.

    Parameters
    ----------
    data : pandas.DataFrame
        A :func:`repro.arbitration.pre_experiment` frame (columns ``panel``, ``row``, ``column``,
        ``t``, ``f``, ``a``, ``level``).
    rate_hz : float, default 200.0
        The rate ``data`` was sampled at, Hz.
    ramp_s : float, default 50.0
        Duration of the swept ramp in ``data``, s.

    Returns
    -------
    list of Claim
        Seven ``consistency`` rows.

    Raises
    ------
    ValueError
        When ``data`` lacks one of the eight runs or is too short for a claim to have a number:
        a run not longer than the 5 s transition, no completed transition, f never reaching 1.

    Examples
    --------
    >>> from repro.arbitration import pre_experiment
    >>> rows = pre_experiment_claims(pre_experiment())
    >>> len(rows), {r.status for r in rows}
    (7, {'holds'})
    """
    need = {"panel", "row", "column", "t", "f", "a", "level"}
    if not isinstance(data, pd.DataFrame) or not need <= set(data.columns):
        raise ValueError(f"data must be a pre_experiment frame with the columns {sorted(need)}")
    rate_hz = as_positive_float(rate_hz, "rate_hz")
    ramp_s = as_positive_float(ramp_s, "ramp_s")
    _check_runs(data, rate_hz)
    facts = _panel_facts(data, rate_hz)
    _check_facts(facts, data, rate_hz)
    t, visited, single = facts["transitions"], facts["visited"], facts["single"]
    held_down, conservative, f0 = facts["held_down"], facts["conservative"], facts["f_rise"]
    why = "holds by: the Arbiter's rules (repro.arbitration.fsm)"
    rows = [
        (
            "Fig. 3",
            "distinct levels visited over the eight runs",
            "0.1, 0.3, 0.5, 0.6, 0.9 (Sec. II-A)",
            len(visited),
            "== 5",
            "paper: '$a = 0.6$ providing a robot-dominated intermediate assistance'",
        ),
        (
            "Fig. 6",
            "shortest time between the starts of two transitions, f switching between 0.2 and 0.5 every 1 s "
            "(m not measured), s",
            "minimum time in a state 5 s",
            dwell_probe(rate_hz),
            ">= 5",
            "paper: 'The minimum time in each state after a transition is'",
        ),
        (
            "Fig. 6",
            "longest time a takes to reach a new level, s",
            "the transition takes 5 seconds in total",
            float(np.nanmax(t.reach_s)),
            "<= 5.005",
            "paper: 'to have the sigmoid function fit a 5s transition'",
        ),
        (
            "Fig. 6",
            "time f takes to rise from 0 to 1 in the left column, s",
            "f increases from 0 to 1 in 50 s",
            f0,
            f"in [{ramp_s - 0.01:g}, {ramp_s + 0.01:g}]",
            "paper: 'fatigue increases uniformly from 0 to 1 in 50 seconds'",
        ),
        (
            "Fig. 6",
            "shortest stretch at a = 0.9 while f falls, panels (0,0)-(0,2), s",
            "maximum assistance for an extended period in every case",
            float(held_down),
            "> 5",
            "paper: 'the system provides maximum assistance level for an extended period in every case' "
            "(read as longer than the 5 s dwell)",
        ),
        (
            "Fig. 6",
            "levels of the single-metric runs (last row) outside {0.1, 0.5, 0.9}",
            "three states 0.1, 0.5 and 0.9 for single-metric arbitration",
            float(len(single - {0.0, 0.1, 0.5, 0.9})),
            "== 0",
            "paper: 'Three states contemplate the first scenario, leading a to converge to 0.1, 0.5 and 0.9'",
        ),
        (
            "Fig. 6",
            "share of panel (0,0) after its first 5 s at a = 0.9 (m low)",
            "conservative behavior in position (0, 0)",
            conservative,
            "== 1",
            "paper: 'We can see proof of *Conservative behavior* in the positions (0, 0)'",
        ),
    ]
    return [
        _claim(fig, text, paper, ours, tol, "consistency", why, src)
        for fig, text, paper, ours, tol, src in rows
    ]
