"""The learner's own error floor under paper 1's weighting grid (App. 2): the pipeline learned from
demonstrations that differ only in timing (:func:`learner_floor`, per seed and K) and from six copies
of the clean reference (:func:`gmr_floor_by_k`).
"""

from __future__ import annotations

import inspect

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int
from repro._constraints import RATE_HZ, SEED, Collection, validate_params
from repro.experiments.selection import _count
from repro.experiments.weighting.point import (
    _AMPLITUDES,
    _SWEEP,
    KS,
    _position,
    _selection,
    demonstrations_at,
)
from repro.learning import aligned_rmse, learn_trajectory
from repro.runner import sweep
from repro.sim.baxter import Baxter
from repro.synthetic.demonstrations import Demonstrations, make_demonstrations
from repro.synthetic.session import make_session

__all__ = ["clean_demonstrations", "learner_floor", "learner_floor_grid", "gmr_floor_by_k"]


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
