"""What the weighting-sensitivity grid says (paper 1, Sec. 5.3): the stored dataset, its claims and
the one-sentence conclusion, apart from :mod:`repro.experiments.weighting`.

Kept apart on purpose: the stored grid is stale when the code that computes a grid point changes
(:func:`repro.experiments.weighting.code_hash`); reading and reporting it is not part of that code,
so editing this module does not invalidate the dataset.
"""

from __future__ import annotations

import functools

import numpy as np
import pandas as pd

from repro import paths
from repro._checks import as_int
from repro._constraints import PATH, SEED, Boolean, Instance, Options, validate_params
from repro.experiments.claims import Claim
from repro.experiments.weighting import SCHEMES, load_dataset, ratio_table, weighting_summary

__all__ = [
    "DATASET",
    "PAPER_SETTING",
    "quick_grid",
    "stored_grid",
    "staleness_note",
    "setting_row",
    "weighting_claims",
    "dilution_table",
    "dilution_fit",
    "weighting_facts",
    "weighting_sentences",
]

#: Folder of the stored grid (``make sweeps``).
DATASET = paths.DATA / "sweeps"
#: The paper's setting: K = 16 Gaussians, preset weights, our default fatigue (severity 1).
PAPER_SETTING = dict(n_components=16, scheme="paper", severity=1.0)


@validate_params({"seed": SEED})
def quick_grid(seed: int = 0) -> dict:
    """The tiny live grid of quick mode: seed ``seed``, severities 0 and 1, K = 16 (three points).

    Parameters
    ----------
    seed : int, default 0
        The one session seed.

    Returns
    -------
    dict
        Keyword arguments of :func:`repro.experiments.weighting.weighting_grid`: ``seeds``,
        ``severities``, ``n_components``.

    Examples
    --------
    >>> quick_grid(3)
    {'seeds': [3], 'severities': [0.0, 1.0], 'n_components': [16]}
    """
    seed = as_int(seed, "seed", minimum=0)
    return dict(seeds=[seed], severities=[0.0, 1.0], n_components=[16])


@validate_params({"folder": [PATH, None]})
def stored_grid(folder=None):
    """The stored grid of ``make sweeps``.

    Parameters
    ----------
    folder : str or pathlib.Path, optional
        Where it is stored (default :data:`DATASET`).

    Returns
    -------
    tuple
        (rows, floor, metadata, stale), as :func:`repro.experiments.weighting.load_dataset`.

    Examples
    --------
    >>> rows, floor, meta, stale = stored_grid()  # doctest: +SKIP
    >>> rows.shape, floor.shape, stale  # doctest: +SKIP
    ((2304, 10), (64, 4), False)
    >>> DATASET.name, sorted(p.name for p in DATASET.glob("weighting*.csv"))
    ('sweeps', ['weighting.csv', 'weighting_floor.csv'])
    """
    return load_dataset(DATASET if folder is None else folder)


@functools.cache
def _example_grid() -> tuple:
    """The stored grid (rows, floor, meta, stale) and its summary, for the parameter test."""
    rows, floor, meta, stale = stored_grid()
    return rows, floor, meta, stale, weighting_summary(rows)


_SUMMARY = Instance(pd.DataFrame, example=lambda: _example_grid()[4])
_ROWS = Instance(pd.DataFrame, example=lambda: _example_grid()[0])
_FLOOR = Instance(pd.DataFrame, example=lambda: _example_grid()[1])


@validate_params({"meta": Instance(dict, example=lambda: _example_grid()[2]), "stale": Boolean()})
def staleness_note(meta: dict, stale: bool) -> str:
    """One line saying where the grid comes from and whether it is stale against the current code.

    Parameters
    ----------
    meta : dict
        The grid's metadata (``code_sha256``, optionally ``reverified``).
    stale : bool
        Whether the stored code hash differs from the library's.

    Returns
    -------
    str
        The note the notebooks print under the figure.

    Examples
    --------
    >>> staleness_note({"code_sha256": "6add89cd347518936d"}, False)
    'stored grid, current code 6add89cd3475'
    >>> staleness_note({"code_sha256": "6add89cd347518936d"}, True)[:6]
    'STALE:'
    """
    if not isinstance(meta, dict):
        raise TypeError(f"meta must be a dict, got {type(meta).__name__}")
    code = str(meta.get("code_sha256", "?"))[:12]
    if stale:
        return f"STALE: stored grid made by code {code}, the library has changed since (run make sweeps)"
    check = meta.get("reverified")
    if isinstance(check, dict):
        return (
            f"stored grid, current code {code} (re-verified on {check.get('date', '?')}: every point of "
            f"seeds {check.get('seeds')} recomputed, {check.get('rows_compared')} rows identical)"
        )
    return f"stored grid, current code {code}"


@validate_params({"summary": _SUMMARY, "systematic": Boolean(), "method": Options(("pipeline", "average"))})
def setting_row(summary: pd.DataFrame, *, systematic: bool, method: str = "pipeline", **setting) -> pd.Series:
    """The row of a weighting summary at one setting.

    Parameters
    ----------
    summary : pandas.DataFrame
        A :func:`repro.experiments.weighting.weighting_summary` table.
    systematic : bool
        With or without the systematic error.
    method : {"pipeline", "average"}, default "pipeline"
        The learned pipeline or the no-model average (``n_components`` is then 0).
    **setting
        Overrides of :data:`PAPER_SETTING` (``n_components``, ``scheme``, ``severity``).

    Returns
    -------
    pandas.Series
        The one matching row (``ValueError`` when not exactly one matches).

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")   # the stored grid (make sweeps)
    >>> floor = pd.read_csv(paths.DATA / "sweeps" / "weighting_floor.csv")
    >>> from repro.experiments.weighting import weighting_summary
    >>> summary = weighting_summary(rows)
    >>> row = setting_row(summary, systematic=False)   # K = 16, preset weights, severity 1
    >>> int(row.seeds), round(float(row.median_ratio_pen), 2)
    (20, 0.9)
    """
    if not isinstance(summary, pd.DataFrame):
        raise TypeError(f"summary must be a DataFrame, got {type(summary).__name__}")
    want = {**PAPER_SETTING, **setting, "systematic": bool(systematic), "method": method}
    if method == "average":
        want["n_components"] = 0
    sel = np.ones(len(summary), dtype=bool)
    for key, value in want.items():
        if key not in summary.columns:
            raise ValueError(f"summary lacks the column {key!r}")
        sel &= summary[key].to_numpy() == value
    if sel.sum() != 1:
        raise ValueError(f"summary has {int(sel.sum())} rows at {want}, expected 1")
    return summary[sel].iloc[0]


@validate_params({"summary": _SUMMARY, "rows": [_ROWS, None], "floor": [_FLOOR, None]})
def weighting_claims(
    summary: pd.DataFrame, rows: pd.DataFrame | None = None, floor: pd.DataFrame | None = None
):
    """Paper 1's weighting statements on the grid (Sec. 5.3), each with the kind its definition supports.

    At the paper's setting (K = 16, preset weights, severity 1), without and with the systematic
    error: the pipeline's median pen ratio weighted/equal (``finding``: the generator builds the
    direction in, the learner's error can hide it) and the literal claim (``consistency``: it
    holds without fatigue too).  With ``rows`` and ``floor`` (the full grid): the no-model average
    at severity 1 (``consistency``), the cost at severity 0 and the quadrature dilution model's
    residual (``finding``).

    Parameters
    ----------
    summary : pandas.DataFrame
        A :func:`repro.experiments.weighting.weighting_summary` table.
    rows : pandas.DataFrame, optional
        The grid's rows (:func:`repro.experiments.weighting.weighting_grid`).
    floor : pandas.DataFrame, optional
        The learner floor (:func:`repro.experiments.weighting.learner_floor_grid`).

    Returns
    -------
    list of Claim
        Four rows from ``summary``; seven with ``rows`` and ``floor``.

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")   # the stored grid (make sweeps)
    >>> floor = pd.read_csv(paths.DATA / "sweeps" / "weighting_floor.csv")
    >>> from repro.experiments.weighting import weighting_summary
    >>> summary = weighting_summary(rows)
    >>> [c.kind for c in weighting_claims(summary)]
    ['finding', 'consistency', 'finding', 'consistency']
    >>> len(weighting_claims(summary, rows, floor))
    7
    """
    claims = []
    zero = summary[(summary.severity == 0) & (summary.method == "pipeline") & (summary.scheme == "paper")]
    zero = zero[(zero.n_components == 16) & ~zero.systematic]
    without = f"median {zero.median_ratio_literal.iloc[0]:.3f} at severity 0" if len(zero) else "App. 2"
    for systematic in (False, True):
        row = setting_row(summary, systematic=systematic)
        where = "with" if systematic else "without"
        claims.append(
            Claim(
                "fatigue_learning",
                "Sec. 5.3",
                f"median pen-path RMSE ratio weighted/equal, K = 16, preset weights, severity 1, {where}"
                f" systematic error ({int(row.seeds)} seeds)",
                "the regenerated trajectory is much closer to the desirable condition where little fatigue exists",
                float(row.median_ratio_pen),
                "< 1",
                "finding",
                "could fail: the generator makes later trials worse with the same fatigue factor that lowers "
                "their weights (built in); the learner's own error can hide it",
                "goal: weighted / equal below 1",
            )
        )
        claims.append(
            Claim(
                "fatigue_learning",
                "Sec. 5.3",
                f"literal claim: median ratio of the weight-averaged pen distance to the six trials,"
                f" weighted/equal model, K = 16, severity 1, {where} systematic error",
                "the training data with larger weights counts more in the training results",
                float(row.median_ratio_literal),
                "< 1",
                "consistency",
                f"holds by: any weighted fit is pulled toward its heavy data; it holds without fatigue ({without})",
                "paper: 'the training data with larger weights counts more in the training results'",
            )
        )
    if rows is not None and floor is not None:
        claims += _grid_claims(summary, rows, floor)
    return claims


def _grid_claims(summary, rows, floor) -> list:
    avg = setting_row(summary, systematic=False, method="average")
    avg0 = setting_row(summary, systematic=False, method="average", severity=0.0)
    fit = dilution_fit(dilution_table(rows, floor).query("not systematic")).set_index("n_components")
    paper = "the regenerated trajectory is much closer to the desirable condition where little fatigue exists"
    out = [
        Claim(
            "fatigue_learning",
            "Sec. 5.3",
            f"no-model weighted average of the aligned trials: median pen ratio weighted/equal, preset"
            f" weights, severity 1 ({int(avg.seeds)} seeds)",
            paper,
            float(avg.median_ratio_pen),
            "< 1",
            "consistency",
            "holds by: the generator's trial noise grows with the fatigue factor the weights fall with "
            "(the ratio follows in closed form)",
            "model: inverse weights on noisier trials",
        ),
        Claim(
            "fatigue_learning",
            "App. 2",
            f"cost without fatigue: median pen ratio weighted/equal of the no-model average at severity 0,"
            f" preset weights ({int(avg0.seeds)} seeds)",
            "",
            float(avg0.median_ratio_pen),
            f"<= {NO_COST_GOAL:g}",
            "finding",
            "could fail: unequal weights average fewer effective trials, so without fatigue they add noise",
            f"goal: weighting costs nothing without fatigue (ratio <= {NO_COST_GOAL:g})",
        ),
    ]
    if 16 in fit.index:
        out.append(
            Claim(
                "fatigue_learning",
                "App. 2",
                "quadrature dilution model of the pipeline's pen ratio, K = 16, preset weights: per-seed RMS"
                f" residual ({int(fit.loc[16, 'seeds'])} seeds, severities > 0)",
                "",
                float(fit.loc[16, "rms_residual"]),
                f"<= {DILUTION_GOAL:g}",
                "finding",
                "could fail: the learner's error and the trials' need not add in quadrature",
                f"goal: the quadrature dilution predicts the pipeline ratio within {DILUTION_GOAL:g} (RMS)",
            )
        )
    return out


# --- the dilution model of the ratio and the sentences of the conclusion ------------------------

#: The goal of the dilution model, stated before the fit: per-seed RMS residual of the ratio.
DILUTION_GOAL = 0.05
#: The goal at severity 0: weighting costs nothing without fatigue (median ratio at most this).
NO_COST_GOAL = 1.01


def _floor_at(floor: pd.DataFrame) -> pd.Series:
    """The learner's floor (pen RMSE, m) indexed by (seed, n_components)."""
    need = {"seed", "n_components", "pen_rmse_m"}
    if not isinstance(floor, pd.DataFrame) or not need <= set(floor.columns):
        raise ValueError(f"floor must be a DataFrame with the columns {sorted(need)} (learner_floor_grid)")
    return floor.set_index(["seed", "n_components"]).pen_rmse_m


@validate_params({"rows": _ROWS, "floor": _FLOOR, "scheme": Options(SCHEMES)})
def dilution_table(rows: pd.DataFrame, floor: pd.DataFrame, scheme: str = "paper") -> pd.DataFrame:
    """The observed pipeline ratio against the quadrature dilution of the no-model effect.

    Per seed, severity > 0, systematic and K: the observed pipeline pen ratio weighted/equal
    (``observed``) against

        ``predicted = sqrt(L^2 + r^2 E^2) / sqrt(L^2 + E^2)``,

    with ``L`` the seed's learner floor at K (:func:`repro.experiments.weighting.learner_floor`),
    ``E`` the equal-weight no-model pen error and ``r`` the no-model ratio of ``scheme`` (errors
    that add in quadrature: the learner's own and the one the weights can reduce).

    Parameters
    ----------
    rows : pandas.DataFrame
        The grid's rows.
    floor : pandas.DataFrame
        The learner floor per (seed, n_components), with ``pen_rmse_m``.
    scheme : {"paper", "factor", "equal", "oracle"}, default "paper"
        The weighting scheme compared with equal weights.

    Returns
    -------
    pandas.DataFrame
        Columns ``systematic``, ``severity``, ``seed``, ``n_components``, ``L_m``, ``E_m`` (m),
        ``r``, ``observed``, ``predicted``, ``residual`` (observed - predicted).

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")   # the stored grid (make sweeps)
    >>> floor = pd.read_csv(paths.DATA / "sweeps" / "weighting_floor.csv")
    >>> table = dilution_table(rows, floor)
    >>> list(table.columns[4:])
    ['L_m', 'E_m', 'r', 'observed', 'predicted', 'residual']
    """
    table = ratio_table(rows)
    table = table[(table.scheme == scheme) & (table.severity > 0)]
    avg = table[table.method == "average"].set_index(["systematic", "severity", "seed"])
    pipe = table[table.method == "pipeline"]
    if pipe.empty or avg.empty:
        raise ValueError(f"rows hold no pipeline and no-model rows of scheme {scheme!r} above severity 0")
    at = _floor_at(floor)
    key = list(zip(pipe.systematic, pipe.severity, pipe.seed))
    E = avg.pen_rmse_m_equal.reindex(key).to_numpy()
    r = avg.ratio_pen.reindex(key).to_numpy()
    L = at.reindex(list(zip(pipe.seed, pipe.n_components))).to_numpy()
    out = pipe[["systematic", "severity", "seed", "n_components"]].assign(L_m=L, E_m=E, r=r)
    out = out.assign(
        observed=pipe.ratio_pen.to_numpy(), predicted=np.sqrt((L**2 + (r * E) ** 2) / (L**2 + E**2))
    )
    out = out.dropna(subset=["L_m"])
    return out.assign(residual=out.observed - out.predicted).reset_index(drop=True)


@validate_params(
    {
        "table": Instance(
            pd.DataFrame, example=lambda: dilution_table(*_example_grid()[:2]).query("not systematic")
        )
    }
)
def dilution_fit(table: pd.DataFrame) -> pd.DataFrame:
    """Per K: how well the quadrature dilution model fits, as written and with a fitted floor scale.

    Parameters
    ----------
    table : pandas.DataFrame
        A :func:`dilution_table` (usually its rows without the systematic error).

    Returns
    -------
    pandas.DataFrame
        Per ``n_components``: ``seeds``, ``rms_residual`` (the model as written), ``alpha`` (the
        least-squares factor on the learner's floor) and ``rms_residual_fitted``.

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")   # the stored grid (make sweeps)
    >>> floor = pd.read_csv(paths.DATA / "sweeps" / "weighting_floor.csv")
    >>> table = dilution_table(rows, floor)
    >>> fit = dilution_fit(table[~table.systematic])
    >>> fit.n_components.tolist(), list(fit.columns[2:])
    ([8, 16, 32, 64], ['rms_residual', 'alpha', 'rms_residual_fitted'])
    """
    from scipy.optimize import minimize_scalar  # noqa: PLC0415 (only the fit needs it)

    rows = []
    for k, g in table.groupby("n_components"):
        L, E, r, obs = (g[c].to_numpy() for c in ("L_m", "E_m", "r", "observed"))

        def sse(log_a, L=L, E=E, r=r, obs=obs):
            La = np.exp(log_a) * L
            return float(np.sum((obs - np.sqrt((La**2 + (r * E) ** 2) / (La**2 + E**2))) ** 2))

        fit = minimize_scalar(sse, bounds=(-5.0, 5.0), method="bounded")
        rows.append(
            dict(
                n_components=int(k),
                seeds=int(g.seed.nunique()),
                rms_residual=float(np.sqrt(np.mean(g.residual**2))),
                alpha=float(np.exp(fit.x)),
                rms_residual_fitted=float(np.sqrt(fit.fun / len(g))),
            )
        )
    return pd.DataFrame(rows)


def _median(summary, **where) -> float:
    return float(setting_row(summary, **where).median_ratio_pen)


@validate_params({"rows": _ROWS, "floor": _FLOOR})
def weighting_facts(rows: pd.DataFrame, floor: pd.DataFrame) -> dict:
    """The numbers the conclusion states, each read from the grid.

    Medians at the paper's setting, at K = 8, of the no-model average, at severity 0, of the literal
    claim, the learner's floor and the dilution model (a test checks :func:`weighting_sentences`
    against them).

    Parameters
    ----------
    rows : pandas.DataFrame
        The grid's rows.
    floor : pandas.DataFrame
        The learner floor.

    Returns
    -------
    dict
        Keys ``seeds``, ``severities``, ``ks``, ``paper``, ``k8``, ``average``, ``sev0_*``,
        ``literal_0``, ``literal_1``, ``floor_m``, ``dilution``, ``dilution_by_severity`` ...

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")   # the stored grid (make sweeps)
    >>> floor = pd.read_csv(paths.DATA / "sweeps" / "weighting_floor.csv")
    >>> facts = weighting_facts(rows, floor)
    >>> facts["seeds"], facts["ks"], [round(v, 2) for v in facts["paper"]]
    (20, [8, 16, 32, 64], [0.95, 0.9, 0.88])
    """
    summary = weighting_summary(rows)
    table = dilution_table(rows, floor)
    fit = dilution_fit(table[~table.systematic])
    sev = sorted(v for v in rows.severity.unique() if v > 0)
    ks = sorted(int(k) for k in rows[rows.method == "pipeline"].n_components.unique())
    pipe0 = summary[(summary.severity == 0) & (summary.method == "pipeline") & (summary.scheme == "paper")]
    sev0_pipe = {int(k): float(v) for k, v in zip(pipe0.n_components, pipe0.median_ratio_pen)}
    ratio = ratio_table(rows)
    eq0 = ratio[(ratio.severity == 0) & (ratio.method == "pipeline") & (ratio.scheme == "equal")]
    return dict(
        seeds=int(rows.seed.nunique()),
        severities=sev,
        ks=ks,
        paper=[_median(summary, systematic=False, severity=v) for v in sev],
        paper_share_1=float(setting_row(summary, systematic=False).share_pen_below_1),
        k8=[_median(summary, systematic=False, severity=v, n_components=8) for v in sev],
        average=[_median(summary, systematic=False, severity=v, method="average") for v in sev],
        sev0_average=_median(summary, systematic=False, severity=0.0, method="average"),
        sev0_average_factor=_median(
            summary, systematic=False, severity=0.0, method="average", scheme="factor"
        ),
        sev0_pipeline=sev0_pipe,
        literal_0=float(setting_row(summary, systematic=False, severity=0.0).median_ratio_literal),
        literal_1=float(setting_row(summary, systematic=False).median_ratio_literal),
        floor_m={int(k): float(v) for k, v in floor.groupby("n_components").pen_rmse_m.median().items()},
        sev0_error_m={int(k): float(v) for k, v in eq0.groupby("n_components").pen_rmse_m.median().items()},
        dilution=fit,
        dilution_by_severity={
            v: (float(g.observed.median()), float(g.predicted.median()))
            for v, g in table[(~table.systematic) & (table.n_components == 16)].groupby("severity")
        },
    )


def _list(values, fmt="{:.2f}") -> str:
    return " / ".join(fmt.format(v) for v in values)


def _versus(observed: float, predicted: float, close: float = 0.02) -> str:
    gap = observed - predicted
    if abs(gap) <= close:
        return f"{observed:.3f} observed vs {predicted:.3f} predicted"
    return f"{observed:.3f} observed vs {predicted:.3f} predicted ({'above' if gap > 0 else 'below'} by {abs(gap):.3f})"


def _floor_sentence(facts: dict) -> str:
    floor, sev0 = facts["floor_m"], facts["sev0_error_m"]
    ks = sorted(set(floor) & set(sev0))
    below = [k for k in ks if sev0[k] < floor[k]]
    above = [k for k in ks if sev0[k] >= floor[k]]
    pairs = ", ".join(f"{1e3 * sev0[k]:.1f} vs {1e3 * floor[k]:.1f} mm at K = {k}" for k in ks)
    parts = []
    if below:
        parts.append(f"below it at K = {', '.join(map(str, below))}")
    if above:
        parts.append(f"above it at K = {', '.join(map(str, above))}")
    return (
        "The learner's floor (the pipeline on the seed's six trials with every spatial error removed, so"
        f" that they differ only in timing; median over seeds) against its error at severity 0: {pairs}:"
        f" the error without fatigue is {' and '.join(parts)}, so the learner's error is not a fixed floor"
        " that the trials' own errors add to."
    )


@validate_params({"facts": Instance(dict, example=lambda: weighting_facts(*_example_grid()[:2]))})
def weighting_sentences(facts: dict) -> list[str]:
    """The conclusion of the grid as sentences (the README's and App. 2's).

    Every number comes from ``facts``; a qualitative word (worse, costs, holds) is written only
    where the number it rests on says so.

    Parameters
    ----------
    facts : dict
        As :func:`weighting_facts` returns.

    Returns
    -------
    list of str
        The sentences, in reading order.

    Examples
    --------
    >>> import pandas as pd
    >>> from repro import paths
    >>> rows = pd.read_csv(paths.DATA / "sweeps" / "weighting.csv")   # the stored grid (make sweeps)
    >>> floor = pd.read_csv(paths.DATA / "sweeps" / "weighting_floor.csv")
    >>> sentences = weighting_sentences(weighting_facts(rows, floor))
    >>> sentences[0][:60]
    "At the paper's setting (K = 16, preset weights) the median p"
    """
    sev = _list(facts["severities"], "{:g}")
    fit = facts["dilution"].set_index("n_components")
    fit16 = fit.loc[16]
    by_sev = "; ".join(
        f"{_versus(o, p)} at severity {v:g}" for v, (o, p) in facts["dilution_by_severity"].items()
    )
    k8 = dict(zip(facts["severities"], facts["k8"]))
    k8_1 = k8.get(1.0, float("nan"))
    sev0_pipe = _list([facts["sev0_pipeline"][k] for k in sorted(facts["sev0_pipeline"])], "{:.3f}")
    k64 = int(fit.loc[64, "seeds"]) if 64 in fit.index else 0
    cost = facts["sev0_average"] > 1.0
    out = [
        f"At the paper's setting (K = 16, preset weights) the median pen-path ratio weighted/equal over"
        f" {facts['seeds']} seeds is {_list(facts['paper'])} at fatigue severity {sev}"
        f" ({facts['paper_share_1']:.0%} of seeds below 1 at severity 1); without a model, the weighted"
        f" average of the aligned trials gives {_list(facts['average'])}.",
        "Errors that add in quadrature, sqrt(L^2 + r^2 E^2) / sqrt(L^2 + E^2) with L the seed's learner floor"
        f" and E, r the no-model error and ratio, give at K = 16 {by_sev}; per seed the model misses by"
        f" {fit16.rms_residual:.3f} RMS ({fit16.rms_residual_fitted:.3f} with L scaled by a fitted"
        f" {fit16.alpha:.2f}), {'within' if fit16.rms_residual <= DILUTION_GOAL else 'above'} the goal of"
        f" {DILUTION_GOAL:g}.",
        f"With K = 8 the preset weights give {_list(facts['k8'])}"
        + (": at severity 1 the weighted path is worse on the median." if k8_1 > 1 else "."),
        f"At severity 0 the no-model weighted average is {facts['sev0_average']:.3f} (preset) and"
        f" {facts['sev0_average_factor']:.3f} (factor weights) of the equal one"
        + (" (weighting costs without fatigue)" if cost else "")
        + f", and the pipeline {sev0_pipe} at K = {_list(sorted(facts['sev0_pipeline']), '{:d}')}"
        + (f" (K = 64 on {k64} seeds)." if k64 else "."),
        _floor_sentence(facts),
    ]
    if facts["literal_1"] < 1 and facts["literal_0"] < 1:
        out.append(
            f"The paper's literal claim (the weighted model is closer to the high-weight trials) holds with a"
            f" median ratio of {facts['literal_1']:.3f} at severity 1 and {facts['literal_0']:.3f} at"
            " severity 0, without fatigue: any weighted fit is pulled toward its heavy data, so it is a"
            " consistency check."
        )
    else:
        out.append(
            f"The paper's literal claim has a median ratio of {facts['literal_1']:.3f} at severity 1 and"
            f" {facts['literal_0']:.3f} at severity 0."
        )
    return out
