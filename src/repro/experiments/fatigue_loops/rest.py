"""Fig. 10's rest as a mechanism (paper 2, App. Fig. 8): how long the assistance stays at 0.9 after
the change from the sideways pose to the high pose, at a recovery rate R (:func:`rest_point`), swept
over seeds and R (:func:`rest_grid`) and summarised (:func:`rest_summary`).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._checks import as_int, as_positive_float
from repro._constraints import (
    DURATION_S,
    SEED,
    Collection,
    Instance,
    Interval,
    validate_params,
)
from repro.experiments.arbitration import figure_config
from repro.experiments.arbitration.loops import _rest_into_next_pose, _targets
from repro.experiments.fatigue_loops.loops import _GRID_FLAGS, _RECOVERY, _grid_items
from repro.experiments.ideal_loop import run_ideal_loop
from repro.runner import sweep

__all__ = ["rest_point", "rest_grid", "rest_summary"]


@validate_params({"seed": SEED, "recovery_rate": _RECOVERY})
def rest_point(seed: int, recovery_rate: float) -> dict:
    """Fig. 10's schedule (ideal force split) at one recovery rate R: the rest carried into the high pose.

    Parameters
    ----------
    seed : int
        Seeds the run.
    recovery_rate : float
        R of the fatigue model, 1/s (in [0, 100]).

    Returns
    -------
    dict
        ``seed``, ``recovery_rate``, ``rest_s`` (seconds a stays at 0.9 after the first change from
        the sideways pose to the high pose that finds it there; NaN when none does) and
        ``f_at_change`` (f at that change).

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> p = rest_point(0, 0.3)  # doctest: +SKIP
    >>> grid = pd.read_csv(paths.DATA / "sweeps" / "fig10_rest.csv")   # make sweeps stored it
    >>> float(grid.query("seed == 0 and recovery_rate == 0.3").rest_s.iloc[0])
    2.335
    """
    c = figure_config("multi_metric", recovery_rate=as_positive_float(recovery_rate, "recovery_rate"))
    r = run_ideal_loop(c, as_int(seed, "seed", minimum=0))
    ctrl = r.control
    targets = _targets(r)
    level, t, f = ctrl["level"].to_numpy(), ctrl["t_s"].to_numpy(), ctrl["f"].to_numpy()
    held = _rest_into_next_pose(targets, level, t, "D_MMP_SIDEWAYS", "D_HMP")
    change = np.flatnonzero((targets[1:] == "D_HMP") & (targets[:-1] == "D_MMP_SIDEWAYS")) + 1
    f_change = float(f[change[0]]) if change.size else np.nan
    return dict(
        seed=int(seed),
        recovery_rate=float(recovery_rate),
        rest_s=np.nan if held is None else held,
        f_at_change=f_change,
    )


@validate_params({"seeds": Collection(), "rates": Collection(), **_GRID_FLAGS})
def rest_grid(seeds, rates, *, jobs=None, cache=True, progress=True) -> pd.DataFrame:
    """:func:`rest_point` on every seed x R, in parallel (:func:`repro.runner.sweep`).

    Parameters
    ----------
    seeds, rates : iterable
        Seeds (>= 0) and recovery rates R (1/s), each at most :data:`repro.limits.MAX_SEEDS`.
    jobs : int, optional
        Parallel workers (-1: every core; None: ``$REPRO_JOBS`` or all cores).
    cache : bool, default True
        Reuse and store points in the run cache.
    progress : bool, default True
        Show a progress bar.

    Returns
    -------
    pandas.DataFrame
        One :func:`rest_point` row per point (as the stored ``data/sweeps/fig10_rest.csv``).

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> grid = rest_grid([0, 1], [0.2, 0.3], jobs=1, cache=False)  # doctest: +SKIP
    >>> list(pd.read_csv(paths.DATA / "sweeps" / "fig10_rest.csv").columns)
    ['seed', 'recovery_rate', 'rest_s', 'f_at_change']
    """
    seeds = _grid_items("rest_grid", "seeds", seeds, SEED)
    rates = _grid_items("rest_grid", "rates", rates, _RECOVERY)
    points = [dict(seed=as_int(s, "seeds", minimum=0), recovery_rate=float(r)) for r in rates for s in seeds]
    if not points:
        raise ValueError("seeds and rates must not be empty")
    return pd.DataFrame(
        sweep(rest_point, points, jobs=jobs, cache=cache, progress=progress, desc="fig10 rest")
    )


@validate_params(
    {
        "grid": Instance(pd.DataFrame, example=pd.DataFrame),
        "paper_s": DURATION_S,
        "band": Interval(float, 0.0, 1.0, closed="neither"),
    }
)
def rest_summary(grid: pd.DataFrame, *, paper_s: float = 5.0, band: float = 0.5) -> pd.DataFrame:
    """Per recovery rate R: the median rest carried into the high pose and how often it is near the paper's.

    Parameters
    ----------
    grid : pandas.DataFrame
        A :func:`rest_grid` table.
    paper_s : float, default 5.0
        The paper's rest, s.
    band : float, default 0.5
        Relative band around ``paper_s`` that counts as near (in (0, 1)).

    Returns
    -------
    pandas.DataFrame
        One row per R: ``seeds``, ``median_rest_s`` (over the seeds where a was at 0.9 at the
        change), ``share_near_paper`` (rest within ``paper_s * (1 +/- band)``) and
        ``median_f_at_change``.

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> s = rest_summary(pd.read_csv(paths.DATA / "sweeps" / "fig10_rest.csv"))
    >>> s[["recovery_rate", "share_near_paper"]].iloc[1].tolist()   # R = 0.2: every seed near 5 s
    [0.2, 1.0]
    """
    need = {"recovery_rate", "rest_s", "f_at_change"}
    if not isinstance(grid, pd.DataFrame) or not need <= set(grid.columns):
        raise ValueError(f"grid must be a rest_grid table with the columns {sorted(need)}")
    lo, hi = paper_s * (1 - band), paper_s * (1 + band)
    g = grid.groupby("recovery_rate")
    return pd.DataFrame(
        {
            "seeds": g.size(),
            "median_rest_s": g.rest_s.median(),
            "share_near_paper": g.rest_s.apply(lambda r: float(((r >= lo) & (r <= hi)).mean())),
            "median_f_at_change": g.f_at_change.median(),
        }
    ).reset_index()
