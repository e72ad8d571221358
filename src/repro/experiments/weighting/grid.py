"""Paper 1's weighting grid (App. 2) run, summarised and stored: :func:`weighting_grid` sweeps
:func:`repro.experiments.weighting.point.weighting_point`, :func:`ratio_table` and
:func:`weighting_summary` compare the schemes with equal weights, and :func:`save_dataset` /
:func:`load_dataset` keep the grid in ``data/sweeps/`` with the :func:`code_hash` that marks it stale.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int, as_positive_float
from repro._constraints import PATH, Collection, Instance, validate_params
from repro.experiments.selection import _count
from repro.experiments.weighting.point import _SWEEP, KS, ROW_COLUMNS, weighting_point
from repro.runner import code_hash as runner_code_hash
from repro.runner import sweep

__all__ = ["weighting_grid", "weighting_summary", "ratio_table", "code_hash", "save_dataset", "load_dataset"]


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
