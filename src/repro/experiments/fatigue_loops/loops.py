"""Fig. 11's loops as a mechanism (paper 2, App. Fig. 8): :func:`noise_free_loops` (the structural
result), :func:`loop_point` / :func:`loop_grid` (A_th x effort factor over seeds, with the ideal force
split of :func:`repro.experiments.ideal_loop.run_ideal_loop`) and :func:`loop_regions`.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int, as_positive_float
from repro._constraints import (
    DURATION_S,
    SEED,
    Boolean,
    Collection,
    Instance,
    Interval,
    Options,
    check_value,
    validate_params,
)
from repro.arbitration import HIGH_ASSISTANCE, Arbiter
from repro.experiments.arbitration import figure_config, high_state_entries, loops_from_levels
from repro.experiments.closed_loop import share_activation
from repro.experiments.ideal_loop import run_ideal_loop
from repro.fatigue.model import FatigueModel
from repro.runner import sweep

__all__ = [
    "LOOP_DURATION_S",
    "PAPER_LOOPS_S",
    "loop_outcome",
    "noise_free_loops",
    "loop_point",
    "loop_grid",
    "loop_regions",
]


#: Length of each swept run, s: three loops of about 70 s at R = 0.5 and the start of a fourth.
LOOP_DURATION_S = 240.0
#: Fig. 11 shows 3 minutes.
PAPER_LOOPS_S = 180.0


_THRESHOLD = Interval(float, 0.0, 1.0)
_EFFORT = Interval(float, 0.0, 1.0, closed="right")
_RECOVERY = Interval(float, 0.0, 100.0)
_JOBS = [Interval(int, 1, 256), Options((-1,)), None]  # -1: all cores
_GRID_FLAGS = {"jobs": _JOBS, "cache": Boolean(), "progress": Boolean()}


def _example_loops() -> pd.DataFrame:
    # only the common parameter test's example: the loops of a level series with one loop
    t = np.arange(0.0, 60.0, 0.5)
    return loops_from_levels(t, np.where((t > 10) & (t < 30), HIGH_ASSISTANCE, 0.1))


def _grid_items(owner: str, name: str, values, declared) -> list:
    """The values of one grid axis, each checked, at most :data:`repro.limits.MAX_SEEDS` of them."""
    items = list(values)
    if len(items) > limits.MAX_SEEDS:
        raise ValueError(
            f"{owner}: {name} holds {len(items)} values, more than {limits.MAX_SEEDS} (repro.limits)"
        )
    for value in items:
        check_value(owner, name, value, declared)
    return items


@validate_params({"loops": Instance(pd.DataFrame, example=_example_loops), "within_s": DURATION_S})
def loop_outcome(loops: pd.DataFrame, *, within_s: float = PAPER_LOOPS_S) -> dict:
    """The numbers of Discussion A from a loops table.

    Parameters
    ----------
    loops : pandas.DataFrame
        A :func:`repro.experiments.arbitration.high_state_entries` table (columns ``judged``,
        ``high_entries``, ``start_s``).
    within_s : float, default 180.0
        Count the loops started before this time, s (Fig. 11's 3 minutes).

    Returns
    -------
    dict
        ``high_in_first_two`` and ``high_after_second`` (judged loops reaching the high state),
        ``judged_after_second``, ``matches_paper`` (two high loops first, none after, at least one
        judged after) and ``loops_within``.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.experiments.arbitration import loops_from_levels
    >>> t = np.arange(0.0, 60.0, 0.5)
    >>> loop_outcome(loops_from_levels(t, np.where((t > 10) & (t < 30), 0.9, 0.1)))["loops_within"]
    1
    """
    if not isinstance(loops, pd.DataFrame) or not {"judged", "high_entries", "start_s"} <= set(loops.columns):
        raise TypeError("loops must be a high_state_entries table")
    reached = loops.loc[loops["judged"], "high_entries"].to_numpy() > 0
    first, later, judged = int(reached[:2].sum()), int(reached[2:].sum()), int(reached[2:].size)
    return dict(
        high_in_first_two=first,
        high_after_second=later,
        judged_after_second=judged,
        matches_paper=bool(first == 2 and later == 0 and judged >= 1),
        loops_within=int((loops["start_s"] < as_positive_float(within_s, "within_s")).sum()),
    )


def _config(activation_threshold: float, effort_adaptation: float, duration_s: float, recovery_rate=None):
    base = figure_config(
        "high_manipulability",
        duration_s=as_positive_float(duration_s, "duration_s"),
        activation_threshold=activation_threshold,
        recovery_rate=recovery_rate,
    )
    return base.replace(person=dataclasses.replace(base.person, effort_adaptation=effort_adaptation))


@validate_params(
    {
        "activation_threshold": _THRESHOLD,
        "effort_adaptation": _EFFORT,
        "duration_s": DURATION_S,
        "recovery_rate": [_RECOVERY, None],
    }
)
def noise_free_loops(
    activation_threshold: float = 0.05,
    effort_adaptation: float = 1.0,
    *,
    duration_s: float = 600.0,
    recovery_rate: float | None = None,
) -> pd.DataFrame:
    """Fig. 11's loops with no noise: Eq. (10) on the true activation of the FSM's level (no EMG,
    no motor noise, the person pushing exactly the share ``1 - a``), stepped at 200 Hz with the FSM.

    Returns the loops table of :func:`repro.experiments.arbitration.high_state_entries` (``loop``,
    ``start_s``, ``end_s``, ``complete``, ``peak_level``, ``high_entries``, ``judged``) with
    ``peak_f``.

    Examples
    --------
    >>> loops = noise_free_loops(0.05, 1.0, duration_s=300.0)
    >>> complete = loops[loops.complete]
    >>> len(complete), bool((complete.high_entries > 0).all())  # the unchanging person: each reaches 0.9
    (4, True)
    """
    c = _config(activation_threshold, effort_adaptation, duration_s, recovery_rate)
    model = FatigueModel.from_endurance(c.t_end_s, c.recovery_rate, c.activation_threshold)
    arbiter = Arbiter(rate_hz=c.control_hz)
    # the person's activation at each share, per unit effort (rest part separated)
    rest = c.person.rest_activation
    per_share = share_activation(c, 1.0) - rest
    n = int(round(c.duration_s * c.control_hz))
    t = np.arange(n) / c.control_hz
    level, fatigue = np.empty(n), np.empty(n)
    f, effort, resting = 0.0, 1.0, False
    m_high = 1.0
    for i in range(n):
        a = arbiter.step(m_high, f)
        now_resting = arbiter.level >= HIGH_ASSISTANCE - 1e-9
        if resting and not now_resting:
            effort *= c.person.effort_adaptation
        resting = now_resting
        f = float(model.update(rest + effort * per_share * (1.0 - a), rate_hz=c.control_hz))
        level[i], fatigue[i] = arbiter.level, f
    loops = loops_from_levels(t, level)
    ends = np.where(np.isfinite(loops.end_s), loops.end_s, np.inf)
    return loops.assign(
        peak_f=[float(fatigue[(t >= s) & (t < e)].max()) for s, e in zip(loops.start_s, ends)]
    )


@validate_params(
    {
        "seed": SEED,
        "activation_threshold": _THRESHOLD,
        "effort_adaptation": _EFFORT,
        "duration_s": DURATION_S,
    }
)
def loop_point(
    seed: int, activation_threshold: float, effort_adaptation: float, *, duration_s: float = LOOP_DURATION_S
) -> dict:
    """One run of Fig. 11's experiment (ideal force split, EMG noise and recovery kept).

    Parameters
    ----------
    seed : int
        Seeds the run (:func:`repro.experiments.ideal_loop.run_ideal_loop`).
    activation_threshold : float
        A_th of the fatigue model, in [0, 1].
    effort_adaptation : float
        The person's effort factor, in (0, 1].
    duration_s : float, default 240.0
        Length of the run, s (:data:`LOOP_DURATION_S`).

    Returns
    -------
    dict
        ``seed``, ``activation_threshold``, ``effort_adaptation`` and the numbers of
        :func:`loop_outcome`.

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> p = loop_point(0, 0.05, 0.7)  # doctest: +SKIP
    >>> grid = pd.read_csv(paths.DATA / "sweeps" / "fig11_loops.csv")   # make sweeps stored it
    >>> row = grid.query("seed == 0 and activation_threshold == 0.05 and effort_adaptation == 0.7")
    >>> int(row.high_in_first_two.iloc[0]), int(row.loops_within.iloc[0])
    (2, 2)
    """
    c = _config(activation_threshold, effort_adaptation, duration_s)
    r = run_ideal_loop(c, as_int(seed, "seed", minimum=0))
    out = loop_outcome(high_state_entries(r))
    return dict(
        seed=int(seed),
        activation_threshold=float(activation_threshold),
        effort_adaptation=float(effort_adaptation),
        **out,
    )


@validate_params({"seeds": Collection(), "thresholds": Collection(), "factors": Collection(), **_GRID_FLAGS})
def loop_grid(seeds, thresholds, factors, *, jobs=None, cache=True, progress=True) -> pd.DataFrame:
    """:func:`loop_point` on every seed x threshold x factor, in parallel (:func:`repro.runner.sweep`).

    Parameters
    ----------
    seeds, thresholds, factors : iterable
        The grid's axes (seeds >= 0; A_th in [0, 1]; effort factors in (0, 1]), each at most
        :data:`repro.limits.MAX_SEEDS` values.
    jobs : int, optional
        Parallel workers (-1: every core; None: ``$REPRO_JOBS`` or all cores).
    cache : bool, default True
        Reuse and store points in the run cache.
    progress : bool, default True
        Show a progress bar.

    Returns
    -------
    pandas.DataFrame
        One :func:`loop_point` row per grid point (as the stored ``data/sweeps/fig11_loops.csv``).

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> grid = loop_grid([0], [0.05], [0.7], jobs=1, cache=False)  # doctest: +SKIP
    >>> stored = pd.read_csv(paths.DATA / "sweeps" / "fig11_loops.csv")   # 20 seeds x 4 x 5
    >>> len(stored), list(stored.columns[:3])
    (400, ['seed', 'activation_threshold', 'effort_adaptation'])
    """
    seeds = _grid_items("loop_grid", "seeds", seeds, SEED)
    thresholds = _grid_items("loop_grid", "thresholds", thresholds, _THRESHOLD)
    factors = _grid_items("loop_grid", "factors", factors, _EFFORT)
    points = [
        dict(seed=as_int(s, "seeds", minimum=0), activation_threshold=float(a), effort_adaptation=float(k))
        for a in thresholds
        for k in factors
        for s in seeds
    ]
    if not points:
        raise ValueError("seeds, thresholds and factors must not be empty")
    return pd.DataFrame(
        sweep(loop_point, points, jobs=jobs, cache=cache, progress=progress, desc="fig11 loops")
    )


@validate_params({"grid": Instance(pd.DataFrame, example=pd.DataFrame)})
def loop_regions(grid: pd.DataFrame) -> pd.DataFrame:
    """Per (activation_threshold, effort_adaptation): how often the paper's account holds.

    Parameters
    ----------
    grid : pandas.DataFrame
        A :func:`loop_grid` table.

    Returns
    -------
    pandas.DataFrame
        One row per setting: ``seeds``, ``share_matching`` (share of seeds whose loops match the
        paper's account) and ``median_loops_in_3_min``.

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> regions = loop_regions(pd.read_csv(paths.DATA / "sweeps" / "fig11_loops.csv"))
    >>> len(regions), list(regions.columns[2:])
    (20, ['seeds', 'share_matching', 'median_loops_in_3_min'])
    """
    need = {"activation_threshold", "effort_adaptation", "matches_paper", "loops_within"}
    if not isinstance(grid, pd.DataFrame) or not need <= set(grid.columns):
        raise ValueError(f"grid must be a loop_grid table with the columns {sorted(need)}")
    g = grid.groupby(["activation_threshold", "effort_adaptation"])
    return pd.DataFrame(
        {
            "seeds": g.size(),
            "share_matching": g.matches_paper.mean(),
            "median_loops_in_3_min": g.loops_within.median(),
        }
    ).reset_index()
