"""Paper 1's weighting claim measured on a grid, where it can fail (Sec. 5.3).

Does weighting the six selected demonstrations by their fatigue factors bring the learned trajectory
closer to the clean (unfatigued) reference than equal weights?  One grid point is one synthetic
session (``seed``) at one fatigue ``severity`` (a scale of the generator's fatigue-driven increases:
0 none, 1 the defaults), with or without the systematic error of
:func:`repro.synthetic.demonstrations.make_demonstrations` (``systematic`` at the same severity).
What the schemes and K share is computed once per point: the demonstrations, the trial selection
and one DTW alignment (onto the trial with the largest preset weight, the same for every scheme);
then per K (GMM components) x scheme one W-GMM/GMR/DMP fit (:func:`repro.learning.learn_trajectory`
on the aligned trials), and per scheme the no-model weighted average of the aligned trials.

Schemes: ``paper`` (preset 0.9 ... 0.2), ``factor`` (our fatigue factors from the cubic), ``equal``
and ``oracle`` (inverse-variance weights from the truth: 1 / mean squared offset of the trial's pen
path from the clean reference, path deviation plus systematic error; the tremor is left out because
the pipeline's 3 Hz low-pass removes it).

Metrics per row: ``pen_rmse_m`` (pen path from Baxter's forward kinematics, RMSE after DTW onto the
clean reference's tip path; first), ``joint_rmse_rad`` (joints S0..W2, W3 left out since its turn
leaves the pen in place; second), and for the paper's literal claim ``closeness_m``: the mean pen
distance of the model to the six aligned trials, weighted by the scheme's weights, with
``closeness_equal_m`` the same for the equal-weight model (ratio < 1: the weighted model is closer to
the high-weight trials).  :func:`weighting_summary` gives ratios against ``equal`` per seed, their
medians and the share of seeds below 1.
"""

from __future__ import annotations

import inspect
import json
from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int, as_positive_float
from repro._constraints import PATH, RATE_HZ, SEED, Boolean, Collection, Instance, Interval, validate_params
from repro.experiments.selection import JOBS, SEVERITY, _count, select_trials
from repro.learning import aligned_rmse, learn_trajectory
from repro.runner import code_hash as runner_code_hash
from repro.runner import sweep
from repro.sim.baxter import Baxter
from repro.synthetic.demonstrations import Demonstrations, make_demonstrations
from repro.synthetic.session import make_session

__all__ = [
    "SCHEMES",
    "KS",
    "ROW_COLUMNS",
    "demonstrations_at",
    "oracle_weights",
    "weighting_point",
    "weighting_grid",
    "clean_demonstrations",
    "learner_floor",
    "learner_floor_grid",
    "gmr_floor_by_k",
    "weighting_summary",
    "ratio_table",
    "code_hash",
    "save_dataset",
    "load_dataset",
]

SCHEMES = ("paper", "factor", "equal", "oracle")
KS = (8, 16, 32, 64)
ROW_COLUMNS = [
    "severity",
    "systematic",
    "seed",
    "method",
    "n_components",
    "scheme",
    "pen_rmse_m",
    "joint_rmse_rad",
    "closeness_m",
    "closeness_equal_m",
]
_AMPLITUDES = ("tremor_m", "deviation_m", "warp", "twist_rad")


#: The K values of a grid point: a collection of counts (or one count).
_KS = [Collection(), Interval(int, 1, limits.MAX_COMPONENTS)]
_TRIALS = [Collection(), Interval(int, 1, limits.MAX_TRIALS)]


@validate_params(
    {"seed": SEED, "severity": SEVERITY, "systematic": Boolean(), "fs": RATE_HZ, "trials": [*_TRIALS, None]}
)
def demonstrations_at(
    seed: int, severity: float, systematic: bool = False, fs: float = 50.0, trials=None
) -> Demonstrations:
    """Session ``seed``'s demonstrations at one fatigue severity.

    Parameters
    ----------
    seed : int
        Session seed (:func:`repro.synthetic.session.make_session`).
    severity : float
        Scale of the fatigue-driven increases of tremor, path deviation, timing warp and wrist
        twist (dimensionless, >= 0; 0 none, 1 the generator's defaults).
    systematic : bool, default False
        Add the systematic error of :func:`repro.synthetic.demonstrations.make_demonstrations` at
        the same severity.
    fs : float, default 50.0
        Joint-recording rate, Hz.
    trials : iterable of int, optional
        Only these 1-based trials (as in ``make_demonstrations``); default all 30.

    Returns
    -------
    Demonstrations
        Joint trajectories (samples, 7) per trial with their truth.

    Examples
    --------
    >>> demos = demonstrations_at(0, 1.0, fs=25.0, trials=[1, 30])  # doctest: +SKIP
    >>> demos.n_trials, demos.joints[0].shape  # doctest: +SKIP
    (2, (523, 7))
    >>> from repro.experiments.weighting import KS
    >>> KS   # the GMM sizes every grid point fits
    (8, 16, 32, 64)
    """
    severity = as_positive_float(severity, "severity", allow_zero=True)
    if not isinstance(systematic, (bool, np.bool_)):
        raise TypeError(f"systematic must be a bool, got {type(systematic).__name__}")
    defaults = inspect.signature(make_demonstrations).parameters
    amps = {k: (defaults[k].default[0], defaults[k].default[1] * severity) for k in _AMPLITUDES}
    session = make_session(as_int(seed, "seed", minimum=0))
    return make_demonstrations(
        session, fs=fs, systematic=severity if systematic else 0.0, trials=trials, **amps
    )


def _position(demos: Demonstrations, trial: int) -> int:
    """Index into the per-trial lists of ``demos`` of the 1-based ``trial``."""
    numbers = demos.params.get("trials", range(1, demos.n_trials + 1))
    if trial not in numbers:
        raise ValueError(f"trials must be among the generated trials {list(numbers)}, got {trial}")
    return list(numbers).index(trial)


@lru_cache(maxsize=64)
def _selection(seed: int) -> tuple:
    """The six trials of session ``seed`` (from its sEMG onset) with the paper and factor weights."""
    session = make_session(seed)
    paper = select_trials(session, scheme="paper")
    factor = select_trials(session, scheme="factor")
    if not np.array_equal(paper.trials, factor.trials):
        raise RuntimeError("the paper and factor schemes selected different trials")
    return paper.trials.astype(int), np.asarray(paper.weights, float), np.asarray(factor.weights, float)


@lru_cache(maxsize=1)
def _example_demonstrations() -> Demonstrations:
    """Session 0's six selected trials at 25 Hz (for the parameter test)."""
    return demonstrations_at(0, 1.0, fs=25.0, trials=_selection(0)[0])


@validate_params({"demos": Instance(Demonstrations, example=_example_demonstrations), "trials": _TRIALS})
def oracle_weights(demos: Demonstrations, trials) -> np.ndarray:
    """Inverse-variance weights of the selected trials from the truth (the ``oracle`` scheme).

    Parameters
    ----------
    demos : Demonstrations
        As :func:`demonstrations_at` returns.
    trials : iterable of int
        1-based trial numbers, among those ``demos`` holds.

    Returns
    -------
    numpy.ndarray
        (len(trials),) ``1 / mean squared (path deviation + systematic error)`` of each trial's
        pen path, m^-2.

    Examples
    --------
    >>> demos = demonstrations_at(0, 1.0, fs=25.0, trials=[1, 30])  # doctest: +SKIP
    >>> w = oracle_weights(demos, [1, 30])  # doctest: +SKIP
    >>> bool(w[0] > w[1])  # doctest: +SKIP
    True
    >>> from repro.experiments.weighting import SCHEMES
    >>> SCHEMES
    ('paper', 'factor', 'equal', 'oracle')
    """
    if not isinstance(demos, Demonstrations):
        raise TypeError(f"demos must be a Demonstrations, got {type(demos).__name__}")
    out = []
    for t in np.atleast_1d(np.asarray(trials, dtype=int)):
        i = _position(demos, int(t))
        offset = demos.deviation[i] + (demos.systematic[i] if demos.systematic else 0.0)
        out.append(1.0 / max(float(np.mean(np.sum(offset**2, axis=1))), 1e-12))
    return np.array(out)


def _errors(robot, joints, demos, aligned_tips, w) -> dict:
    """The row's metrics for one learned (or averaged) joint trajectory on the reference clock."""
    tip = robot.tip_path(joints)
    dist = np.sqrt(np.mean(np.sum((aligned_tips - tip[None]) ** 2, axis=2), axis=1))
    return dict(
        pen_rmse_m=aligned_rmse(tip, demos.reference_tip),
        joint_rmse_rad=aligned_rmse(joints[:, :6], demos.reference_joints[:, :6]),
        closeness=dist,
    )


def _close(rows: list, weights: dict) -> None:
    """Fill ``closeness_m`` (scheme weights on the model's distances) and its equal-model twin."""
    by_key = {(r["method"], r["n_components"], r["scheme"]): r for r in rows}
    for r in rows:
        w = weights[r["scheme"]] / weights[r["scheme"]].sum()
        r["closeness_equal_m"] = float(w @ by_key[(r["method"], r["n_components"], "equal")]["closeness"])
    for r in rows:
        w = weights[r["scheme"]] / weights[r["scheme"]].sum()
        r["closeness_m"] = float(w @ r.pop("closeness"))


@validate_params(
    {"seed": SEED, "severity": SEVERITY, "systematic": Boolean(), "n_components": _KS, "fs": RATE_HZ}
)
def weighting_point(
    seed: int, severity: float, systematic: bool = False, *, n_components=KS, fs: float = 50.0
) -> pd.DataFrame:
    """One grid point: every K x scheme of the pipeline and every scheme of the no-model average.

    Parameters
    ----------
    seed : int
        Session seed.
    severity : float
        Fatigue severity (>= 0; 1 = the generator's defaults).
    systematic : bool, default False
        Add the systematic error at ``severity``.
    n_components : int or iterable of int, default :data:`KS`
        The K values (Gaussians per joint, Eq. 6).
    fs : float, default 50.0
        Joint-recording rate, Hz.

    Returns
    -------
    pandas.DataFrame
        One row per (method, K, scheme) with :data:`ROW_COLUMNS` (K = 0 for the average); errors
        in m (pen) and rad (joints).

    Examples
    --------
    >>> rows = weighting_point(0, 1.0, n_components=(8,), fs=25.0)  # doctest: +SKIP
    >>> rows.shape  # doctest: +SKIP
    (8, 10)
    >>> from repro.experiments.weighting import ROW_COLUMNS
    >>> ROW_COLUMNS[-4:]
    ['pen_rmse_m', 'joint_rmse_rad', 'closeness_m', 'closeness_equal_m']
    """
    ks = _count("weighting_point", "n_components", np.atleast_1d(n_components), limits.MAX_COMPONENTS)
    ks = [as_int(k, "n_components", minimum=1) for k in ks]
    trials, paper, factor = _selection(as_int(seed, "seed", minimum=0))
    demos = demonstrations_at(seed, severity, systematic, fs, trials=trials)
    weights = {"paper": paper, "factor": factor, "equal": np.ones(len(trials))}
    weights["oracle"] = oracle_weights(demos, trials)
    chosen = [demos.joints[_position(demos, int(t))] for t in trials]
    first = learn_trajectory(chosen, weights["equal"], demos.fs, reference=0, n_components=ks[0])
    aligned = list(first.aligned)
    rows = []
    with Baxter(pen_offset=demos.pen_offset) as robot:
        aligned_tips = np.stack([robot.tip_path(a) for a in aligned])
        for k in ks:
            for scheme in SCHEMES:
                if k == ks[0] and scheme == "equal":
                    learned = first
                else:
                    learned = learn_trajectory(
                        aligned, weights[scheme], demos.fs, n_components=k, align=False, lowpass_hz=None
                    )
                rows.append(
                    dict(method="pipeline", n_components=k, scheme=scheme)
                    | _errors(robot, learned.joints, demos, aligned_tips, weights[scheme])
                )
        for scheme in SCHEMES:
            w = weights[scheme] / weights[scheme].sum()
            avg = np.einsum("i,inj->nj", w, first.aligned)
            rows.append(
                dict(method="average", n_components=0, scheme=scheme)
                | _errors(robot, avg, demos, aligned_tips, weights[scheme])
            )
    _close(rows, weights)
    frame = pd.DataFrame(rows).assign(severity=float(severity), systematic=bool(systematic), seed=int(seed))
    return frame[ROW_COLUMNS]


_SWEEP = {"jobs": JOBS, "cache": Boolean(), "progress": Boolean()}


@validate_params(
    {
        "seeds": Collection(),
        "severities": Collection(),
        "systematic": Collection(),
        "n_components": Collection(),
        **_SWEEP,
    }
)
def weighting_grid(
    seeds, severities, systematic=(False, True), *, n_components=KS, jobs=None, cache=True, progress=True
) -> pd.DataFrame:
    """:func:`weighting_point` on every seed x severity x systematic x K, in parallel.

    Systematic at severity 0 is the same as without, so it is skipped.  One sweep point
    (:func:`repro.runner.sweep`) per K, so that the costly K = 64 fits spread over the workers and
    a grid extended by a K reuses the cached points of the others; the no-model average rows
    (K = 0), the same at every K, are kept once (from the first K).

    Parameters
    ----------
    seeds, severities : iterable
        Session seeds (>= 0) and fatigue severities (>= 0), each at most
        :data:`repro.limits.MAX_SEEDS` values.
    systematic : iterable of bool, default (False, True)
        With and/or without the systematic error.
    n_components : iterable of int, default :data:`KS`
        The K values.
    jobs : int, optional
        Parallel workers (None: ``$REPRO_JOBS`` or all cores).
    cache : bool, default True
        Reuse and store points in the run cache.
    progress : bool, default True
        Show a progress bar.

    Returns
    -------
    pandas.DataFrame
        The rows of every point (:data:`ROW_COLUMNS`), sorted by setting, seed, method and K.

    Examples
    --------
    >>> grid = weighting_grid([0], [1.0], (False,), n_components=(8,), jobs=1, cache=False)  # doctest: +SKIP
    >>> import pandas as pd
    >>> from repro import paths
    >>> rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")   # the stored grid (make sweeps)
    >>> rows.shape, sorted(rows.severity.unique().tolist())[:2]
    ((2304, 10), [0.0, 0.5])
    """
    seeds = [
        as_int(s, "seeds", minimum=0) for s in _count("weighting_grid", "seeds", seeds, limits.MAX_SEEDS)
    ]
    sevs = _count("weighting_grid", "severities", severities, limits.MAX_SEEDS)
    sevs = [as_positive_float(s, "severities", allow_zero=True) for s in sevs]
    ks = _count("weighting_grid", "n_components", n_components, limits.MAX_COMPONENTS)
    ks = [as_int(k, "n_components", minimum=1) for k in ks]
    systematic = _count("weighting_grid", "systematic", systematic, 2)
    points = [
        dict(seed=s, severity=v, systematic=bool(y), n_components=(k,))
        for k in ks
        for y in systematic
        for v in sevs
        for s in seeds
        if not (y and v == 0)
    ]
    frames = sweep(weighting_point, points, jobs=jobs, cache=cache, progress=progress, desc="weighting")
    frames = [
        f if p["n_components"][0] == ks[0] else f[f.method != "average"] for f, p in zip(frames, points)
    ]
    rows = pd.concat(frames, ignore_index=True)
    return rows.sort_values(
        ["systematic", "severity", "seed", "method", "n_components"], kind="stable"
    ).reset_index(drop=True)


@validate_params({"seed": SEED, "fs": RATE_HZ})
def clean_demonstrations(seed: int, fs: float = 50.0) -> tuple[Demonstrations, np.ndarray]:
    """The six selected trials of session ``seed`` with every spatial error removed.

    No tremor, path deviation or wrist twist; the timing warp kept at its fatigue-free level: what
    the learner gets when the demonstrations differ only in timing.

    Parameters
    ----------
    seed : int
        Session seed.
    fs : float, default 50.0
        Joint-recording rate, Hz.

    Returns
    -------
    demos : Demonstrations
        The six trials.
    trials : numpy.ndarray
        Their 1-based trial numbers.

    Examples
    --------
    >>> demos, trials = clean_demonstrations(0, fs=25.0)  # doctest: +SKIP
    >>> trials.tolist()  # doctest: +SKIP
    [1, 8, 15, 16, 23, 30]
    >>> from repro.experiments.selection import select_trials
    >>> from repro.synthetic.session import make_session
    >>> select_trials(make_session(0), onset_from="truth").trials.tolist()   # same six from the truth
    [1, 8, 15, 16, 23, 30]
    """
    trials, _, _ = _selection(as_int(seed, "seed", minimum=0))
    defaults = inspect.signature(make_demonstrations).parameters
    amps = {k: (0.0, 0.0) for k in _AMPLITUDES if k != "warp"}
    amps["warp"] = (defaults["warp"].default[0], 0.0)
    return make_demonstrations(make_session(seed), fs=fs, trials=trials, **amps), trials


@validate_params({"seed": SEED, "n_components": Collection(), "fs": RATE_HZ})
def learner_floor(seed: int, n_components=KS, fs: float = 50.0) -> pd.DataFrame:
    """The learner's own error on session ``seed``, per K.

    The pipeline (DTW, W-GMM/GMR, DMP) learned with equal weights from
    :func:`clean_demonstrations`, measured as in :func:`weighting_point`.

    Parameters
    ----------
    seed : int
        Session seed.
    n_components : iterable of int, default :data:`KS`
        The K values.
    fs : float, default 50.0
        Joint-recording rate, Hz.

    Returns
    -------
    pandas.DataFrame
        Columns ``seed``, ``n_components``, ``pen_rmse_m`` (m), ``joint_rmse_rad`` (S0..W2, rad).

    Examples
    --------
    >>> floor = learner_floor(0, n_components=(8,), fs=25.0)  # doctest: +SKIP
    >>> import pandas as pd
    >>> from repro import paths
    >>> list(pd.read_csv(paths.DATA / "sweeps" / "weighting_floor.csv").columns)
    ['seed', 'n_components', 'pen_rmse_m', 'joint_rmse_rad']
    """
    demos, trials = clean_demonstrations(seed, fs)
    chosen = [demos.joints[_position(demos, int(t))] for t in trials]
    rows = []
    with Baxter(pen_offset=demos.pen_offset) as robot:
        for k in n_components:
            k = as_int(k, "n_components", minimum=1)
            learned = learn_trajectory(chosen, np.ones(len(chosen)), demos.fs, reference=0, n_components=k)
            rows.append(
                dict(
                    seed=int(seed),
                    n_components=k,
                    pen_rmse_m=aligned_rmse(robot.tip_path(learned.joints), demos.reference_tip),
                    joint_rmse_rad=aligned_rmse(learned.joints[:, :6], demos.reference_joints[:, :6]),
                )
            )
    return pd.DataFrame(rows)


@validate_params({"seeds": Collection(), "n_components": Collection(), **_SWEEP})
def learner_floor_grid(seeds, n_components=KS, *, jobs=None, cache=True, progress=True) -> pd.DataFrame:
    """:func:`learner_floor` for every seed, in parallel (one sweep point per seed and K).

    Parameters
    ----------
    seeds : iterable of int
        Session seeds (at most :data:`repro.limits.MAX_SEEDS`).
    n_components : iterable of int, default :data:`KS`
        The K values.
    jobs : int, optional
        Parallel workers (None: ``$REPRO_JOBS`` or all cores).
    cache : bool, default True
        Reuse and store points in the run cache.
    progress : bool, default True
        Show a progress bar.

    Returns
    -------
    pandas.DataFrame
        The :func:`learner_floor` rows, sorted by seed and K (as ``data/sweeps/weighting_floor.csv``).

    Examples
    --------
    >>> floor = learner_floor_grid([0, 1], (8,), jobs=1, cache=False)  # doctest: +SKIP
    >>> import pandas as pd
    >>> from repro import paths
    >>> pd.read_csv(paths.DATA / "sweeps" / "weighting_floor.csv").shape   # 16 seeds x 4 K
    (64, 4)
    """
    seeds = _count("learner_floor_grid", "seeds", seeds, limits.MAX_SEEDS)
    seeds = [as_int(s, "seeds", minimum=0) for s in seeds]
    ks = _count("learner_floor_grid", "n_components", n_components, limits.MAX_COMPONENTS)
    ks = [as_int(k, "n_components", minimum=1) for k in ks]
    points = [dict(seed=s, n_components=(k,)) for k in ks for s in seeds]
    frames = sweep(learner_floor, points, jobs=jobs, cache=cache, progress=progress, desc="learner floor")
    return pd.concat(frames, ignore_index=True).sort_values(["seed", "n_components"]).reset_index(drop=True)


@validate_params({"n_components": Collection(), "fs": RATE_HZ})
def gmr_floor_by_k(n_components=KS, fs: float = 50.0) -> pd.DataFrame:
    """The GMR floor per K: the pipeline learned from six copies of the clean reference.

    Parameters
    ----------
    n_components : iterable of int, default :data:`KS`
        The K values.
    fs : float, default 50.0
        Joint-recording rate, Hz.

    Returns
    -------
    pandas.DataFrame
        Columns ``n_components``, ``pen_rmse_m`` (m), ``joint_rmse_rad`` (S0..W2, rad), measured
        as in :func:`weighting_point`.

    Examples
    --------
    >>> floor = gmr_floor_by_k((8,), fs=25.0)  # doctest: +SKIP
    >>> round(float(floor.pen_rmse_m.iloc[0]), 3)  # doctest: +SKIP
    0.02
    >>> from repro.experiments.weighting import KS
    >>> len(KS)
    4
    """
    demos = demonstrations_at(0, 0.0, False, fs)
    ref = demos.reference_joints
    rows = []
    with Baxter(pen_offset=demos.pen_offset) as robot:
        for k in n_components:
            k = as_int(k, "n_components", minimum=1)
            learned = learn_trajectory([ref] * 6, np.ones(6), demos.fs, n_components=k)
            rows.append(
                dict(
                    n_components=k,
                    pen_rmse_m=aligned_rmse(robot.tip_path(learned.joints), demos.reference_tip),
                    joint_rmse_rad=aligned_rmse(learned.joints[:, :6], ref[:, :6]),
                )
            )
    return pd.DataFrame(rows)


_KEY = ["severity", "systematic", "seed", "method", "n_components"]
_GROUP = ["systematic", "severity", "method", "n_components", "scheme"]


def _example_rows() -> pd.DataFrame:
    """Three seeds of the stored grid's paper setting (for the parameter test)."""
    from repro import paths  # noqa: PLC0415 (only the parameter test reads the stored grid here)

    rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")
    return rows[rows.seed.isin([0, 1, 2]) & (rows.severity == 1.0) & ~rows.systematic]


_ROWS = Instance(pd.DataFrame, example=_example_rows)


@validate_params({"rows": _ROWS})
def ratio_table(rows: pd.DataFrame) -> pd.DataFrame:
    """``rows`` with per-seed ratios against ``equal`` weights.

    Parameters
    ----------
    rows : pandas.DataFrame
        :func:`weighting_point` or :func:`weighting_grid` rows (:data:`ROW_COLUMNS`), with one
        ``equal`` row per (severity, systematic, seed, method, K).

    Returns
    -------
    pandas.DataFrame
        ``rows`` joined with the equal-weight errors, plus ``ratio_pen``, ``ratio_joint`` and
        ``ratio_literal`` (``closeness_m / closeness_equal_m``); < 1: the scheme does better.

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")   # the stored grid (make sweeps)
    >>> table = ratio_table(rows[rows.seed.isin([0, 1, 2]) & (rows.severity == 1.0) & ~rows.systematic])
    >>> table.shape, bool((table[table.scheme == "equal"].ratio_pen == 1).all())
    ((60, 15), True)
    """
    if not isinstance(rows, pd.DataFrame) or len(rows) == 0:
        raise ValueError("rows must be a non-empty DataFrame of weighting_point rows")
    missing = set(ROW_COLUMNS) - set(rows.columns)
    if missing:
        raise ValueError(f"rows lacks the columns {sorted(missing)}")
    equal = rows[rows.scheme == "equal"].set_index(_KEY)[["pen_rmse_m", "joint_rmse_rad"]]
    if equal.index.has_duplicates:
        raise ValueError("rows has more than one equal-weight row per seed and setting")
    joined = rows.join(equal.add_suffix("_equal"), on=_KEY)
    if joined.pen_rmse_m_equal.isna().any():
        raise ValueError("rows lacks the equal-weight row of some seed and setting")
    return joined.assign(
        ratio_pen=joined.pen_rmse_m / joined.pen_rmse_m_equal,
        ratio_joint=joined.joint_rmse_rad / joined.joint_rmse_rad_equal,
        ratio_literal=joined.closeness_m / joined.closeness_equal_m,
    )


@validate_params({"rows": _ROWS})
def weighting_summary(rows: pd.DataFrame) -> pd.DataFrame:
    """Per (systematic, severity, method, K, scheme): medians of the ratios weighted/equal over seeds.

    Parameters
    ----------
    rows : pandas.DataFrame
        :func:`weighting_grid` rows (as :func:`ratio_table` takes).

    Returns
    -------
    pandas.DataFrame
        Columns ``seeds``, ``median_ratio_pen``, ``share_pen_below_1`` and the same for ``joint``
        and ``literal``, per setting and scheme (``equal`` left out).

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")   # the stored grid (make sweeps)
    >>> s = weighting_summary(rows[rows.seed.isin([0, 1, 2]) & (rows.severity == 1.0) & ~rows.systematic])
    >>> list(s.columns[5:8])
    ['seeds', 'median_ratio_pen', 'share_pen_below_1']
    """
    table = ratio_table(rows)
    table = table[table.scheme != "equal"]
    grouped = table.groupby(_GROUP)
    out = grouped.size().rename("seeds").to_frame()
    for m in ("pen", "joint", "literal"):
        out[f"median_ratio_{m}"] = grouped[f"ratio_{m}"].median()
        out[f"share_{m}_below_1"] = grouped[f"ratio_{m}"].apply(lambda r: float(np.mean(r < 1)))
    return out.reset_index()


#: Library files a grid point imports that compute nothing (scheduling and caching, folders): left out
#: of :func:`code_hash`, so that a change to how points are run does not make the stored grid stale.
_NOT_COMPUTING = ("runner.py", "paths.py")


def code_hash() -> str:
    """SHA-256 of the code that computes a grid point.

    :func:`weighting_point` and its imports, their comments and docstrings and
    :data:`_NOT_COMPUTING` left out (:func:`repro.runner.code_hash`).

    Returns
    -------
    str
        64 hexadecimal digits; stored with the grid, which is stale when they differ.

    Examples
    --------
    >>> h = code_hash()  # doctest: +SKIP
    >>> import json
    >>> from repro import paths
    >>> len(json.loads((paths.DATA / "sweeps" / "weighting.json").read_text())["code_sha256"])
    64
    """
    return runner_code_hash(weighting_point, skip=_NOT_COMPUTING)


@validate_params(
    {
        "rows": _ROWS,
        "floor": Instance(pd.DataFrame, example=lambda: pd.DataFrame(columns=["seed", "n_components"])),
        "params": Instance(dict, example=dict),
        "folder": PATH,
    }
)
def save_dataset(rows: pd.DataFrame, floor: pd.DataFrame, params: dict, folder) -> Path:
    """Write a grid and its learner floor into ``folder``.

    Parameters
    ----------
    rows : pandas.DataFrame
        :func:`weighting_grid` rows, written to ``weighting.csv``.
    floor : pandas.DataFrame
        :func:`learner_floor_grid` rows, written to ``weighting_floor.csv``.
    params : dict
        The grid's settings, stored in ``weighting.json`` with :func:`code_hash` and the row count.
    folder : str or pathlib.Path
        Target folder (created).

    Returns
    -------
    pathlib.Path
        The JSON's path.

    Examples
    --------
    >>> import tempfile
    >>> from repro import paths
    >>> rows, floor, meta, stale = load_dataset(paths.DATA / "sweeps")   # doctest: +SKIP
    >>> save_dataset(rows, floor, meta["params"], tempfile.mkdtemp()).name  # doctest: +SKIP
    'weighting.json'
    >>> sorted(p.name for p in (paths.DATA / "sweeps").glob("weighting*"))
    ['weighting.csv', 'weighting.json', 'weighting_floor.csv']
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    rows[ROW_COLUMNS].to_csv(folder / "weighting.csv", index=False, float_format="%.6g")
    floor.to_csv(folder / "weighting_floor.csv", index=False, float_format="%.6g")
    meta = dict(params=params, code_sha256=code_hash(), rows=len(rows))
    (folder / "weighting.json").write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    return folder / "weighting.json"


@validate_params({"folder": PATH})
def load_dataset(folder) -> tuple[pd.DataFrame, pd.DataFrame, dict, bool]:
    """The stored grid of ``folder``.

    Parameters
    ----------
    folder : str or pathlib.Path
        A folder :func:`save_dataset` wrote.

    Returns
    -------
    rows, floor : pandas.DataFrame
        The grid's rows and its learner floor.
    meta : dict
        ``params``, ``code_sha256``, ``rows``.
    stale : bool
        True when the stored code hash differs from :func:`code_hash` of the current library.

    Examples
    --------
    >>> import json
    >>> from repro import paths
    >>> rows, floor, meta, stale = load_dataset(paths.DATA / "sweeps")  # doctest: +SKIP
    >>> len(rows) == meta["rows"], stale  # doctest: +SKIP
    (True, False)
    >>> sorted(json.loads((paths.DATA / "sweeps" / "weighting.json").read_text()))[:3]
    ['code_hash_note', 'code_sha256', 'params']
    """
    folder = Path(folder)
    meta_path = folder / "weighting.json"
    if not meta_path.is_file():
        raise ValueError(f"folder {folder} holds no weighting.json (run make sweeps)")
    meta = json.loads(meta_path.read_text())
    rows = pd.read_csv(folder / "weighting.csv")
    floor = pd.read_csv(folder / "weighting_floor.csv")
    return rows, floor, meta, meta.get("code_sha256") != code_hash()
