"""One point of paper 1's weighting grid (App. 2): the demonstrations at a fatigue severity, the
four weighting schemes and the K x scheme rows of :func:`weighting_point`.

Schemes: ``paper`` (preset 0.9 ... 0.2), ``factor`` (our fatigue factors from the cubic), ``equal``
and ``oracle`` (inverse-variance weights from the truth: 1 / mean squared offset of the trial's pen
path from the clean reference, path deviation plus systematic error; the tremor is left out because
the pipeline's 3 Hz low-pass removes it).  The metrics of a row are described in
:mod:`repro.experiments.weighting`.
"""

from __future__ import annotations

import inspect
from functools import lru_cache

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int, as_positive_float
from repro._constraints import RATE_HZ, SEED, Boolean, Collection, Instance, Interval, validate_params
from repro.experiments.selection import JOBS, SEVERITY, _count, select_trials
from repro.learning import aligned_rmse, learn_trajectory
from repro.sim.baxter import Baxter
from repro.synthetic.demonstrations import Demonstrations, make_demonstrations
from repro.synthetic.session import make_session

__all__ = ["SCHEMES", "KS", "ROW_COLUMNS", "demonstrations_at", "oracle_weights", "weighting_point"]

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


#: The sweep flags of the grids built on these points (``weighting_grid``, ``learner_floor_grid``).
_SWEEP = {"jobs": JOBS, "cache": Boolean(), "progress": Boolean()}
