"""Fig. 11's loops and Fig. 10's rest as mechanisms: what sets them, swept (paper 2, App. Fig. 8).

Discussion A reads Fig. 11 (high manipulability pose, R = 0.5): "the fatigue level only reaches the
maximum state in two loops.  Afterward, it only gets to the intermediate state in every loop".
Discussion D reads Fig. 10: after the sideways pose the robot keeps maximum assistance in the high
pose, "providing additional 5 seconds of rest".

**The structural result.**  For a time-invariant person (the same activation for the same FSM
level, no noise), every loop that starts from f = 0.3 starts from the same state (f at the
threshold, the FSM at the minimum-assistance level), so every such loop is the same loop: "two high
loops, then intermediate ones" needs something that changes over time.  :func:`noise_free_loops`
runs Eq. (10) on the true activation with the FSM (no EMG, no motor noise) and shows it; the test
holds every loop after the first to the same duration and peak.

**The sweeps.**  :func:`loop_point` runs Fig. 11's experiment with the ideal force split
(:func:`repro.experiments.ideal_loop.run_ideal_loop`: EMG noise, the envelope, recovery and the
person's motor noise kept) at an activation threshold A_th and an effort factor (the person's
activation per newton scaled after each rest, :class:`repro.experiments.closed_loop.PersonConfig`);
:func:`loop_grid` sweeps both over seeds.  :func:`rest_point` measures, on Fig. 10's schedule, how
long a stays at 0.9 after the change from the sideways pose to the high pose, at a recovery rate
R; :func:`rest_grid` sweeps R.  The stored grids are in ``data/sweeps/`` (``make sweeps``).
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pandas as pd

from repro import limits, paths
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
from repro.experiments.arbitration.loops import _rest_into_next_pose, _targets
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
    "rest_point",
    "rest_grid",
    "rest_summary",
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


#: The stored grids' settings (``make sweeps``): A_th x effort factor for Fig. 11, R for Fig. 10.
LOOP_THRESHOLDS = (0.03, 0.05, 0.07, 0.09)
LOOP_FACTORS = (0.6, 0.65, 0.7, 0.8, 1.0)
REST_RATES = (0.1, 0.2, 0.3, 0.4, 0.5)
NOISE_FREE_THRESHOLDS = (0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11)
NOISE_FREE_FACTORS = (0.5, 0.55, 0.6, 0.64, 0.68, 0.72, 0.76, 0.8, 0.9, 1.0)


def noise_free_grid(
    thresholds=NOISE_FREE_THRESHOLDS, factors=NOISE_FREE_FACTORS, *, duration_s=LOOP_DURATION_S
):
    """:func:`loop_outcome` of :func:`noise_free_loops` on every threshold x factor (one row each)."""
    rows = []
    for a in thresholds:
        for k in factors:
            out = loop_outcome(noise_free_loops(float(a), float(k), duration_s=duration_s))
            rows.append(dict(activation_threshold=float(a), effort_adaptation=float(k), **out))
    return pd.DataFrame(rows)


def code_hash() -> str:
    """SHA-256 of the code that runs a swept loop (:func:`run_ideal_loop` and its imports, comments and
    docstrings left out: :func:`repro.runner.code_hash`)."""
    from repro.runner import code_hash as runner_code_hash  # noqa: PLC0415

    return runner_code_hash(run_ideal_loop, skip=("runner.py", "paths.py"))


_FILES = {"loops": "fig11_loops.csv", "noise_free": "fig11_noise_free.csv", "rest": "fig10_rest.csv"}


def save_loops(tables: dict, params: dict, folder) -> Path:
    """Write the grids ``tables`` (keys ``loops``, ``noise_free``, ``rest``) and ``loops.json``
    (``params``, the code hash) into ``folder``; returns the JSON's path."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for key, name in _FILES.items():
        tables[key].to_csv(folder / name, index=False, float_format="%.6g")
    meta = dict(params=params, code_sha256=code_hash(), rows={k: len(v) for k, v in tables.items()})
    (folder / "loops.json").write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    return folder / "loops.json"


def load_loops(folder=None) -> tuple[dict, dict, bool]:
    """(tables, metadata, stale) of the stored grids (default ``data/sweeps``)."""
    folder = paths.DATA / "sweeps" if folder is None else Path(folder)
    meta_path = folder / "loops.json"
    if not meta_path.is_file():
        raise ValueError(f"folder {folder} holds no loops.json (run make sweeps)")
    meta = json.loads(meta_path.read_text())
    tables = {key: pd.read_csv(folder / name) for key, name in _FILES.items()}
    return tables, meta, meta.get("code_sha256") != code_hash()


def _claim(fig, claim, paper_value, ours, tolerance, kind, because, source):
    from repro.experiments.claims import Claim  # noqa: PLC0415 (same layer)

    return Claim("arbitration", fig, claim, paper_value, float(ours), tolerance, kind, because, source)


_ACCOUNT = "two loops reach the maximum state, then only the intermediate one (Discussion A)"
_QUOTE = (
    "paper: 'the fatigue level only reaches the maximum state in two loops. Afterward, it only gets to the "
    "intermediate state in every loop'"
)
#: App. Fig. 8's goal for a region: the account holds on at least this share of the seeds.
REGION_SHARE = 0.5


def structural_claim(duration_s: float = 600.0) -> object:
    """The structural result (``consistency``): for the unchanging person without noise, every loop
    after the first lasts as long as the second, to the control period."""
    loops = noise_free_loops(0.05, 1.0, duration_s=duration_s)
    done = loops[loops.complete]
    if len(done) < 3:
        raise ValueError(f"duration_s={duration_s:g} s holds fewer than three complete loops")
    span = (done.end_s - done.start_s).to_numpy()[1:]
    return _claim(
        "App. Fig. 8",
        f"largest difference in duration between the loops after the first (s), unchanging person, no noise, "
        f"A_th = 0.05, {len(done)} loops in {duration_s:g} s",
        "two loops reach the maximum state, then only the intermediate one: needs a change over time",
        float(span.max() - span.min()),
        "<= 0.01",
        "consistency",
        "holds by: a time-invariant person restarts every loop from the same state (f = 0.3, level 0.1)",
        "model: two control periods (0.005 s each) of discretisation at the loop's ends",
    )


def region_claims(regions: pd.DataFrame, noise_free: pd.DataFrame) -> list:
    """App. Fig. 8's regions (``finding``): where in A_th x effort factor the paper's account holds."""
    if not isinstance(regions, pd.DataFrame) or "share_matching" not in regions.columns:
        raise ValueError("regions must be a loop_regions table")
    seeds = int(regions.seeds.min())
    holds = regions[regions.share_matching >= REGION_SHARE]
    unchanging = regions[np.isclose(regions.effort_adaptation, 1.0)]
    chosen = regions[
        np.isclose(regions.activation_threshold, 0.05) & np.isclose(regions.effort_adaptation, 0.6)
    ]
    nf = noise_free[np.isclose(noise_free.activation_threshold, 0.05)]
    band = nf[nf.matches_paper].effort_adaptation
    rows = [
        (
            f"cells of A_th x effort factor ({len(regions)} cells) where the account holds on >= "
            f"{REGION_SHARE:.0%} of {seeds} seeds (EMG noise, recovery)",
            float(len(holds)),
            ">= 1",
            "could fail: the EMG envelope's noise can blur the thresholds' crossings in every cell",
            f"goal: the account holds on at least {REGION_SHARE:.0%} of seeds for some A_th and effort factor"
            " (>= 1 cell)",
        ),
        (
            f"largest share of {seeds} seeds matching the account for the unchanging person (effort factor 1), "
            "over A_th",
            float(unchanging.share_matching.max()) if len(unchanging) else np.nan,
            "<= 0.1",
            "could fail: noise could make a time-invariant person's loops differ by chance",
            "goal: no A_th reproduces the account without a change over time (share <= 0.1)",
        ),
        (
            f"share of {seeds} seeds matching the account at hypothesis (a)'s A_th = 0.05, effort x0.6 per rest",
            float(chosen.share_matching.iloc[0]) if len(chosen) else np.nan,
            ">= 0.9",
            "could fail: after two rests the activation at the 70 % share lies close to A_th (knife-edge)",
            "goal: hypothesis (a) holds on at least 90% of seeds (share >= 0.9)",
        ),
        (
            f"width of the band of effort factors reproducing the account without noise at A_th = 0.05 "
            f"(factors {', '.join(f'{k:g}' for k in band) or 'none'} of the grid; its spacing there is 0.04)",
            float(band.max() - band.min()) if len(band) else 0.0,
            ">= 0.05",
            "could fail: without noise the band could be a single value, or narrower than the grid resolves",
            "goal: a band of effort factors at least 0.05 wide reproduces the account at A_th = 0.05",
        ),
    ]
    return [_claim("App. Fig. 8", t, _ACCOUNT, o, tol, "finding", why, src) for t, o, tol, why, src in rows]


def rest_claims(summary: pd.DataFrame, *, paper_s: float = 5.0) -> list:
    """App. Fig. 8's R sweep (``finding``): the recovery rates at which the rest carried into the
    high pose is the paper's 5 s (+/- 50 %), and the rest at the paper's preferred R = 0.1."""
    need = {"recovery_rate", "median_rest_s"}
    if not isinstance(summary, pd.DataFrame) or not need <= set(summary.columns):
        raise ValueError("summary must be a rest_summary table")
    near = summary[(summary.median_rest_s >= paper_s / 2) & (summary.median_rest_s <= 1.5 * paper_s)]
    at_01 = summary[np.isclose(summary.recovery_rate, 0.1)]
    seeds = int(summary.seeds.min())
    paper = "additional 5 s of rest in the high pose (Discussion D)"
    quote = "paper: 'providing additional 5 seconds of rest' (read as 5 s +/- 50 %)"
    return [
        _claim(
            "App. Fig. 8, Fig. 10",
            f"lowest R in [0.1, 0.5] whose median rest over {seeds} seeds is 5 s +/- 50 % (rates "
            f"{', '.join(f'{r:g}' for r in summary.recovery_rate)}; 1 = none)",
            paper,
            float(near.recovery_rate.min()) if len(near) else 1.0,  # 1: no swept R
            "<= 0.5",
            "finding",
            "could fail: the rest falls as C_F / R; no R of the paper's two could give 5 s",
            "goal: 5 s +/- 50 % is reached for some R in [0.1, 0.5]",
        ),
        _claim(
            "App. Fig. 8, Fig. 10",
            f"median rest carried into the high pose at the paper's preferred R = 0.1, {seeds} seeds, s",
            paper,
            float(at_01.median_rest_s.iloc[0]) if len(at_01) else np.nan,
            f"in [{paper_s / 2:g}, {1.5 * paper_s:g}]",
            "finding",
            "could fail: the rest at R = 0.1 is about C_F / R ln(f / 0.3), 22 s from f = 0.75",
            quote,
        ),
    ]


def loop_sentences(regions: pd.DataFrame, noise_free: pd.DataFrame, rest: pd.DataFrame) -> list[str]:
    """App. Fig. 8's conclusions as sentences, every number from the grids (:func:`loop_regions`,
    :func:`noise_free_grid`, :func:`rest_summary`)."""
    seeds = int(regions.seeds.min())
    holds = regions[regions.share_matching >= REGION_SHARE]
    cells = "; ".join(
        f"A_th = {r.activation_threshold:g}, factor {r.effort_adaptation:g} ({r.share_matching:.0%})"
        for r in holds.itertuples()
    )
    unchanging = regions[np.isclose(regions.effort_adaptation, 1.0)].share_matching.max()
    chosen = regions[
        np.isclose(regions.activation_threshold, 0.05) & np.isclose(regions.effort_adaptation, 0.6)
    ]
    nf = noise_free[noise_free.matches_paper]
    nf_cells = ", ".join(f"({r.activation_threshold:g}, {r.effort_adaptation:g})" for r in nf.itertuples())
    near = rest[(rest.median_rest_s >= 2.5) & (rest.median_rest_s <= 7.5)]
    near_r = ", ".join(f"{r:g}" for r in near.recovery_rate)
    by_r = ", ".join(f"{r.median_rest_s:.1f} s at R = {r.recovery_rate:g}" for r in rest.itertuples())
    chosen_share = float(chosen.share_matching.iloc[0]) if len(chosen) else float("nan")
    return [
        "For a time-invariant person every loop from f = 0.3 on is the same loop (the structural result,"
        " tested without noise), so the paper's account of Fig. 11 (two loops reaching the maximum state,"
        " then intermediate ones) needs a change over time: the unchanging person matches it on "
        + (f"none of {seeds} seeds" if unchanging == 0 else f"at most {unchanging:.0%} of {seeds} seeds")
        + " at each A_th swept.",
        f"With the effort scaled after each rest, the account holds on at least {REGION_SHARE:.0%} of {seeds}"
        f" seeds in {len(holds)} of {len(regions)} cells of A_th x effort factor"
        + (f" ({cells})" if len(holds) else "")
        + f"; hypothesis (a) (A_th = 0.05, factor 0.6) matches on {chosen_share:.0%} of seeds.",
        "Without noise the account holds at (A_th, factor) = " + (nf_cells or "no cell of the grid") + ".",
        f"The rest carried into the high pose of Fig. 10 falls with R: median {by_r};"
        + (
            f" the paper's 5 s (+/- 50 %) is met at R = {near_r} only"
            + (", not at the preferred R = 0.1." if 0.1 not in set(near.recovery_rate) else ".")
            if len(near)
            else " no swept R gives the paper's 5 s (+/- 50 %)."
        ),
    ]
