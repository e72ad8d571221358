"""Paper 1, Fig. 10 over seeds: the claim of :func:`~repro.experiments.fatigue_learning.session_claim`
on every seed, its summary, and Fig. 10's claims rows (the default seed and the sweep)."""

from __future__ import annotations

import pandas as pd

from repro import limits
from repro._checks import as_int, as_positive_float
from repro._constraints import RATE_HZ, Boolean, Collection, Instance, validate_params
from repro.experiments.fatigue_learning._common import _BUILT_IN, _GOAL_SEED, _claim
from repro.experiments.fatigue_learning.pen_path import CLAIM, SessionClaim, claim_summary
from repro.experiments.selection import JOBS, _count, _flag


@validate_params({"seeds": Collection(), "jobs": JOBS, "cache": Boolean()})
def claim_over_seeds(seeds, *, jobs: int | None = None, cache: bool = True, **kwargs) -> pd.DataFrame:
    """:func:`session_claim` on every seed; one :meth:`SessionClaim.summary` row per seed.

    The seeds run in parallel through :func:`repro.runner.sweep` and, with ``cache``, each seed's
    row is stored under ``build/cache/`` keyed by its arguments and the library source it runs.

    Parameters
    ----------
    seeds : iterable of int
        Session seeds.
    jobs : int, optional
        Parallel workers (None: ``$REPRO_JOBS`` or all cores).
    cache : bool, default True
        Reuse and store the rows in the run cache.
    **kwargs
        Passed to :func:`session_claim`.

    Returns
    -------
    pandas.DataFrame
        :data:`SWEEP_COLUMNS`, one row per seed.

    Examples
    --------
    >>> sweep = claim_over_seeds([0, 1], jobs=1, cache=False, fs=25.0)  # doctest: +SKIP
    >>> len(sweep)  # doctest: +SKIP
    2
    >>> from repro.experiments.fatigue_learning import SWEEP_COLUMNS
    >>> SWEEP_COLUMNS[-3:]   # what each seed's summary row holds, among others
    ['pen_rmse_equal_m', 'ratio_pen', 'worst_poke_weighted_m']
    """
    from repro.runner import sweep  # noqa: PLC0415 (joblib workers start only when a sweep runs)

    seeds = [
        as_int(s, "seeds", minimum=0) for s in _count("claim_over_seeds", "seeds", seeds, limits.MAX_SEEDS)
    ]
    rows = sweep(claim_summary, [{"seed": s, **kwargs} for s in seeds], jobs=jobs, cache=cache, desc="seeds")
    return pd.DataFrame(rows)


#: Columns of the sweep table of Fig. 10.
SWEEP_COLUMNS = [
    "seed",
    "onset",
    "joint_rmse_weighted_rad",
    "joint_rmse_equal_rad",
    "ratio_joint",
    "pen_rmse_weighted_m",
    "pen_rmse_equal_m",
    "ratio_pen",
    "worst_poke_weighted_m",
]


def _example_sweep() -> pd.DataFrame:
    """Two made-up sweep rows (the columns :func:`sweep_summary` reads) for the parameter test."""
    return pd.DataFrame(
        {"ratio_joint": [0.9, 1.1], "ratio_pen": [0.95, 1.05], "worst_poke_weighted_m": [0.004, 0.006]}
    )


@validate_params({"sweep": Instance(pd.DataFrame, example=_example_sweep)})
def sweep_summary(sweep: pd.DataFrame) -> pd.Series:
    """The claim over seeds in a few numbers.

    Parameters
    ----------
    sweep : pandas.DataFrame
        :func:`claim_over_seeds` rows (at least ``ratio_joint``, ``ratio_pen``,
        ``worst_poke_weighted_m``).

    Returns
    -------
    pandas.Series
        ``seeds``, ``joint ratio < 1``, ``pen ratio < 1`` (counts of seeds), ``median joint
        ratio``, ``median pen ratio`` and ``worst poke, weighted (m)``.

    Examples
    --------
    >>> import pandas as pd
    >>> sweep = pd.DataFrame({"ratio_joint": [0.9, 1.1, 0.95], "ratio_pen": [0.97, 1.02, 0.99],
    ...                       "worst_poke_weighted_m": [0.004, 0.006, 0.005]})
    >>> s = sweep_summary(sweep)
    >>> int(s["seeds"]), int(s["pen ratio < 1"]), float(s["median pen ratio"]), float(s.iloc[-1])
    (3, 2, 0.99, 0.006)
    """
    if not isinstance(sweep, pd.DataFrame) or len(sweep) == 0:
        raise ValueError("sweep must be a non-empty DataFrame of claim_over_seeds")
    missing = {"ratio_joint", "ratio_pen", "worst_poke_weighted_m"} - set(sweep.columns)
    if missing:
        raise ValueError(f"sweep lacks the columns {sorted(missing)}")
    return pd.Series(
        {
            "seeds": len(sweep),
            "joint ratio < 1": int((sweep.ratio_joint < 1).sum()),
            "pen ratio < 1": int((sweep.ratio_pen < 1).sum()),
            "median joint ratio": float(sweep.ratio_joint.median()),
            "median pen ratio": float(sweep.ratio_pen.median()),
            "worst poke, weighted (m)": float(sweep.worst_poke_weighted_m.max()),
        }
    )


@validate_params(
    {"claim": CLAIM, "sweep": [Instance(pd.DataFrame), None], "quick": Boolean(), "sweep_fs": [RATE_HZ, None]}
)
def pen_path_claims(
    claim: SessionClaim,
    sweep: pd.DataFrame | None = None,
    *,
    quick: bool = False,
    sweep_fs: float | None = None,
) -> list:
    """Fig. 10: the weighting claim on one seed and over seeds, the pokes and the obstacle.

    All ``measured``: the synthetic fatigue does not decide whether the weighted model ends nearer
    the clean reference (App. 2 shows when it does).

    Parameters
    ----------
    claim : SessionClaim
        As :func:`session_claim` returns.
    sweep : pandas.DataFrame, optional
        :func:`claim_over_seeds` rows (None: no over-seeds rows).
    quick : bool, default False
        The run is the quick one (written into the rows).
    sweep_fs : float, optional
        The sweep's recording rate, Hz, when it differs from the seed's (written into the rows).

    Returns
    -------
    list of Claim

    Examples
    --------
    >>> claim = session_claim(0, fs=25.0, check_obstacle=False, selected_only=True)  # doctest: +SKIP
    >>> {c.kind for c in pen_path_claims(claim, quick=True)}  # doctest: +SKIP
    {'measured'}
    >>> from repro.experiments.fatigue_learning import SEED_SHARE_GOAL, SEED_RATIO_GOAL
    >>> SEED_SHARE_GOAL, SEED_RATIO_GOAL   # the goals the over-seeds and default-seed rows test
    (0.9, 0.8)
    """
    if not isinstance(claim, SessionClaim):
        raise TypeError(f"claim must be SessionClaim (session_claim), got {type(claim).__name__}")
    mode = ", quick run" if _flag(quick, "quick") else ""
    s = claim.summary()
    paper = "the regenerated trajectory is much closer to the desirable condition where little fatigue exists"
    radius = claim.demonstrations.scene.circle_radius
    rows = [
        _claim(
            "Fig. 10",
            f"pen-path RMSE weighted / equal, seed {claim.seed}{mode}",
            paper,
            s["ratio_pen"],
            f"<= {SEED_RATIO_GOAL:g}",
            "finding",
            _BUILT_IN,
            _GOAL_DEFAULT_SEED,
        ),
        _claim(
            "Fig. 10",
            f"joint RMSE weighted / equal, seed {claim.seed}{mode}",
            paper,
            s["ratio_joint"],
            f"<= {SEED_RATIO_GOAL:g}",
            "finding",
            _BUILT_IN,
            _GOAL_DEFAULT_SEED,
        ),
        _claim(
            "Fig. 10",
            f"worst poke of the weighted model, distance to the circle's centre (m), seed {claim.seed}{mode}; "
            f"inside the circle of radius {radius:g} m",
            "Baxter successfully accomplishes the taught task",
            s["worst_poke_weighted_m"],
            f"< {radius:g}",
            "not comparable",
            _POKE_NEEDS,
            f"goal: every poke inside our scene's circle of radius {radius:g} m",
        ),
    ]
    if len(claim.clearance):
        rows.append(
            _claim(
                "Fig. 10",
                f"the weighted model hits the obstacle O (1 = yes), seed {claim.seed}{mode}",
                "Baxter successfully accomplishes the taught task",
                float(s["hits_obstacle_weighted"]),
                "== 0",
                "measured",
                "could fail: the learned path can cut through the obstacle between the pokes",
                "paper: 'the Baxter robot then successfully accomplishes the taught task'",
            )
        )
    if sweep is not None:
        at = "" if sweep_fs is None else f" at {as_positive_float(sweep_fs, 'sweep_fs'):g} Hz"
        rows += _sweep_claims(sweep, paper, at + mode, radius)
    return rows


#: Fig. 10's goals: the share of seeds whose weighted model is nearer the clean reference, and the
#: default seed's ratio weighted / equal.
SEED_SHARE_GOAL = 0.9
SEED_RATIO_GOAL = 0.8


_GOAL_DEFAULT_SEED = f"goal: ratio <= {SEED_RATIO_GOAL:g} on the default seed"
_GOAL_SHARE = f"goal: at least 18 of 20 seeds below 1 (share >= {SEED_SHARE_GOAL:g})"
_POKE_NEEDS = "needs: the size of the paper's circles (not stated); ours are our scene's"


def _sweep_claims(sweep: pd.DataFrame, paper: str, mode: str, radius: float) -> list:
    summary = sweep_summary(sweep)
    n = int(summary["seeds"])
    seeds = f"over {n} seed{'s' if n != 1 else ''}{mode}"
    rows = []
    for what, column in (("pen-path", "ratio_pen"), ("joint", "ratio_joint")):
        rows.append(
            _claim(
                "Fig. 10",
                f"median {what} RMSE ratio weighted / equal, {seeds}",
                paper,
                float(sweep[column].median()),
                "< 1",
                "finding",
                _BUILT_IN,
                _GOAL_SEED,
            )
        )
        rows.append(
            _claim(
                "Fig. 10",
                f"share of seeds with {what} RMSE ratio weighted / equal < 1, {seeds}",
                paper,
                float((sweep[column] < 1).mean()),
                f">= {SEED_SHARE_GOAL:g}",
                "finding",
                _BUILT_IN,
                _GOAL_SHARE,
            )
        )
    rows.append(
        _claim(
            "Fig. 10",
            f"worst poke of the weighted model (m), {seeds}",
            "Baxter successfully accomplishes the taught task",
            float(summary["worst poke, weighted (m)"]),
            f"< {radius:g}",
            "not comparable",
            _POKE_NEEDS,
            f"goal: every poke inside our scene's circle of radius {radius:g} m",
        )
    )
    return rows
