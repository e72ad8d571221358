"""The runs paper 2's figures draw: each figure's configuration (full and quick), the cached
closed-loop run (:func:`cached_run`), App. Fig. 8's person models, and a one-line summary of a run.

Part of :mod:`repro.experiments.arbitration` (its names are re-exported there).
"""

from __future__ import annotations

import dataclasses
import json
import math
import os

from repro import limits
from repro._checks import as_positive_float
from repro._constraints import (
    DURATION_S,
    SEED,
    Boolean,
    Instance,
    Interval,
    Options,
    Vector,
    validate_params,
)
from repro.arbitration import Arbiter
from repro.experiments.arbitration.sidecars import _check
from repro.experiments.closed_loop import (
    SHARED_FROM_S,
    ClosedLoopResult,
    ExperimentConfig,
    experiment,
    run_experiment,
)
from repro.experiments.closed_loop.config import EXPERIMENTS
from repro.experiments.closed_loop.result import RESULT

_FRACTION = Interval(float, 0.0, 1.0)
_RECOVERY = Interval(float, 0.0, 100.0)

__all__ = [
    "FIGURES",
    "figure_config",
    "cached_run",
    "run_summary",
    "adaptation_configs",
]

#: The paper-2 figure each experiment of Sec. III is shown in (the ``figure`` of its claims).
FIGURES = {
    "manipulability": "Fig. 8",
    "fatigue": "Fig. 9",
    "multi_metric": "Fig. 10",
    "high_manipulability": "Fig. 11",
}


@validate_params(
    {
        "name": Options(tuple(EXPERIMENTS)),
        "quick": Boolean(),
        "quick_duration_s": DURATION_S,
        "repetitions": Interval(int, 1, limits.MAX_TRIALS),
        "quick_lift": Vector(2, 0.0, limits.MAX_DURATION_S),  # (start s, duration s)
        "recovery_rate": [_RECOVERY, None],
        "activation_threshold": [_FRACTION, None],
        "mvc": [Interval(float, 0.0, limits.MAX_MAGNITUDE, closed="neither"), None],
        "t_end_s": [DURATION_S, None],
    }
)
def figure_config(
    name: str,
    *,
    quick: bool = False,
    quick_duration_s: float = 20.0,
    repetitions: int = 1,
    quick_lift: tuple = (2.0, 10.0),
    recovery_rate: float | None = None,
    activation_threshold: float | None = None,
    mvc: float | None = None,
    t_end_s: float | None = None,
    **changes,
) -> ExperimentConfig:
    """The configuration a figure runs: the named experiment of Sec. III, full or quick.

    Parameters
    ----------
    name : str
        A key of :data:`repro.experiments.closed_loop.EXPERIMENTS` (``"manipulability"``,
        ``"fatigue"``, ``"multi_metric"``, ``"high_manipulability"``).
    quick : bool, default False
        A short run of ``quick_duration_s`` that still shows the figure's features: the
        manipulability schedule is compressed so every pose appears once; the fatigue experiment
        gets one lift ``quick_lift`` early on; the others are cut short.
    quick_duration_s : float, default 20.0
        Duration of the quick run, s.
    repetitions : int, default 1
        How many times the experiment's duration (and pose schedule) is run in a row.
    quick_lift : tuple of float, default (2.0, 10.0)
        (start s, duration s) of the quick fatigue experiment's one lift.
    recovery_rate : float, optional
        R of Eq. (10), 1/s; None keeps the experiment's value.
    activation_threshold : float, optional
        A_th of Eq. (10), in [0, 1]; None keeps the experiment's value.
    mvc : float, optional
        The MVC of Eq. (11), mV; None keeps the experiment's value.
    t_end_s : float, optional
        T_end of Eq. (12), s; None keeps the experiment's value.
    **changes
        Other :class:`~repro.experiments.closed_loop.ExperimentConfig` fields (e.g. ``duration_s``).

    Returns
    -------
    ExperimentConfig

    Examples
    --------
    >>> c = figure_config("fatigue", quick=True)
    >>> c.duration_s, c.lifts, c.recovery_rate
    (20.0, ((2.0, 10.0),), 0.1)
    >>> figure_config("multi_metric", recovery_rate=0.5, duration_s=60.0).recovery_rate
    0.5
    """
    knobs = dict(
        recovery_rate=recovery_rate, activation_threshold=activation_threshold, mvc=mvc, t_end_s=t_end_s
    )
    config = experiment(name, **changes, **{k: v for k, v in knobs.items() if v is not None})
    reps = int(repetitions)
    if reps != repetitions or reps < 1:
        raise ValueError(f"repetitions must be a positive integer, got {repetitions!r}")
    if reps != 1:
        config = config.replace(duration_s=config.duration_s * reps)
    if not quick:
        return config
    quick_duration_s = as_positive_float(quick_duration_s, "quick_duration_s")
    if name == "manipulability":
        scale = quick_duration_s / config.duration_s
        poses = tuple((pose, d * scale * reps) for pose, d in config.poses)
        return config.replace(duration_s=quick_duration_s, poses=poses)
    if name == "fatigue":
        return config.replace(duration_s=quick_duration_s, lifts=(tuple(quick_lift),), lift_period_s=0.0)
    return config.replace(duration_s=quick_duration_s)


@validate_params(
    {
        "config": Instance(ExperimentConfig, example=lambda: EXPERIMENTS["fatigue"]),
        "seed": SEED,
        "fsm": [Instance(dict), None],
        "cache": Boolean(),
    }
)
def cached_run(
    config: ExperimentConfig, seed: int = 0, fsm: dict | None = None, *, cache: bool = True
) -> ClosedLoopResult:
    """Run a figure's configuration in closed loop, once per configuration, seed and FSM setting.

    With ``cache`` (the default) the run is stored under ``build/cache/``
    (:func:`repro.runner.cached`, keyed also by the source of the library code it runs), so
    figures drawing the same run (Fig. 10 and App. Fig. 7; Fig. 9 and App. Fig. 2's R = 0.1) share
    it.  A run of at least :data:`~repro.experiments.closed_loop.SHARED_FROM_S` s is also read from
    a stored *longer* run of the same experiment, seed and FSM setting, as its first
    ``duration_s`` s (the same numbers: :meth:`ClosedLoopResult.first`): Fig. 11 (180 s) and App.
    Fig. 3's R = 0.5 (300 s) are the start of App. Fig. 8's 360 s run.  The stored ``timing`` is
    the one of the run that made it (scaled to the part read).

    Parameters
    ----------
    config : ExperimentConfig
        What to run (:func:`figure_config`).
    seed : int, default 0
        Seeds every random draw of the run.
    fsm : dict, optional
        The FSM's ``low``, ``high``, ``dwell_s`` and ``transition_s``
        (:class:`repro.arbitration.Arbiter`); None: the paper's.
    cache : bool, default True
        Read and store the run in the cache; False always computes it.

    Returns
    -------
    ClosedLoopResult

    Examples
    --------
    >>> config = figure_config("multi_metric", quick=True, quick_duration_s=1.0)
    >>> r = cached_run(config, seed=0, fsm={"dwell_s": 5.0}, cache=False)
    >>> r.config.duration_s, len(r.control)
    (1.0, 200)
    """
    if not isinstance(config, ExperimentConfig):
        raise TypeError(f"config must be an ExperimentConfig, got {type(config).__name__}")
    arbiter_kwargs = _fsm_settings(fsm)
    if not cache:
        return run_experiment(config, seed=seed, arbiter_kwargs=arbiter_kwargs)
    from repro.runner import cached, is_cached  # noqa: PLC0415 (joblib only when a figure runs)

    run = dict(seed=seed, arbiter_kwargs=arbiter_kwargs)
    if config.duration_s < SHARED_FROM_S:
        return cached(run_experiment, config, **run)
    family = _RunFamily(config, run)
    for longer in family.durations():  # the shortest stored run that covers this one
        if longer >= config.duration_s and is_cached(
            run_experiment, config.replace(duration_s=longer), **run
        ):
            result = cached(run_experiment, config.replace(duration_s=longer), **run)
            return result if longer == config.duration_s else result.first(config.duration_s)
    result = cached(run_experiment, config, **run)
    family.add(config.duration_s)
    return result


def _fsm_settings(fsm) -> dict:
    """The FSM's ``low``, ``high``, ``dwell_s``, ``transition_s`` with the paper's defaults filled
    in, so that ``fsm=None`` and the defaults spelled out are the same run (one cache entry)."""
    import inspect  # noqa: PLC0415

    if fsm is not None and not isinstance(fsm, dict):
        raise TypeError(f"fsm must be a dict of Arbiter settings or None, got {type(fsm).__name__}")
    defaults = {
        name: par.default
        for name, par in inspect.signature(Arbiter).parameters.items()
        if name in ("low", "high", "dwell_s", "transition_s")
    }
    return {**defaults, **(fsm or {})}


class _RunFamily:
    """The durations stored in the cache for one experiment, seed and FSM setting (everything but
    the duration): a small JSON index beside the joblib entries, so that a shorter run is read as
    the start of a longer one (:meth:`ClosedLoopResult.first`).  A lost or stale index only costs
    a recomputation: every entry it names is checked with :func:`repro.runner.is_cached`."""

    def __init__(self, config: ExperimentConfig, run: dict):
        import joblib  # noqa: PLC0415

        from repro.runner import cache_dir, source_hash  # noqa: PLC0415

        fields = dataclasses.asdict(config)
        fields.pop("duration_s")
        key = joblib.hash((fields, run, source_hash(run_experiment)))
        self.path = cache_dir() / "run_families" / f"{key}.json"

    def durations(self) -> list[float]:
        try:
            return sorted(float(d) for d in json.loads(self.path.read_text())["durations_s"])
        except (OSError, ValueError, KeyError, TypeError):
            return []

    def add(self, duration_s: float) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps({"durations_s": sorted({*self.durations(), float(duration_s)})}))
        os.replace(tmp, self.path)  # atomic: a reader sees the old or the new index, never half


@validate_params({"result": RESULT})
def run_summary(result: ClosedLoopResult) -> str:
    """One line: simulated seconds, wall seconds and the real-time factor of a run.

    A run with no wall-clock time (an ideal-loop run is not timed: its ``timing["total"]`` is NaN)
    reads "n/a" with that reason instead of a number.

    Parameters
    ----------
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.closed_loop.run_experiment`,
        :func:`repro.experiments.ideal_loop.run_ideal_loop` or :func:`cached_run`).

    Returns
    -------
    str

    Examples
    --------
    >>> r = cached_run(figure_config("multi_metric", quick=True, quick_duration_s=1.0), cache=False)
    >>> run_summary(r)   # doctest: +ELLIPSIS
    'simulated 1 s in ... s (real-time factor ...)'
    """
    r = _check(result)
    total = r.timing.get("total", math.nan)
    if not (isinstance(total, (int, float)) and math.isfinite(total) and total > 0):
        return (
            f"simulated {r.config.duration_s:g} s (wall time and real-time factor n/a: the run was not "
            "timed, as repro.experiments.ideal_loop.run_ideal_loop's runs are not)"
        )
    return f"simulated {r.config.duration_s:g} s in {total:.1f} s (real-time factor {r.real_time_factor:.1f})"


@validate_params(
    {
        "quick": Boolean(),
        "duration_s": DURATION_S,
        "quick_duration_s": DURATION_S,
        "effort_adaptation": Interval(float, 0.0, 1.0, closed="right"),
        "threshold_weight": Interval(float, 0.0, 1.0, closed="neither"),
        "recovery_rate": [_RECOVERY, None],
    }
)
def adaptation_configs(
    *,
    quick: bool = False,
    duration_s: float = 360.0,
    quick_duration_s: float = 80.0,
    effort_adaptation: float = 0.6,
    threshold_weight: float = 0.5,
    recovery_rate: float | None = None,
) -> dict:
    """App. Fig. 8: Fig. 11's closed loop (high manipulability pose) for three person models.

    Parameters
    ----------
    quick : bool, default False
        Use ``quick_duration_s`` instead of ``duration_s``.
    duration_s : float, default 360.0
        Duration of the full runs, s.
    quick_duration_s : float, default 80.0
        Duration of the quick runs, s.
    effort_adaptation : float, default 0.6
        Hypothesis (a): the factor on the person's effort per newton after each high-assistance
        episode (:class:`repro.experiments.closed_loop.PersonConfig`), in (0, 1].
    threshold_weight : float, default 0.5
        Hypothesis (b): A_th of Eq. (10) from
        :func:`repro.experiments.closed_loop.calibrated_threshold` at this weight between the
        person's activations at 70 % and 90 % of the force, in (0, 1).
    recovery_rate : float, optional
        R, 1/s (None: the experiment's 0.5).

    Returns
    -------
    dict
        ``{label: ExperimentConfig}``: the unchanging person of the figures, hypothesis (a),
        hypothesis (b).

    Examples
    --------
    >>> configs = adaptation_configs(quick=True)
    >>> [(c.duration_s, round(c.activation_threshold, 2)) for c in configs.values()]
    [(80.0, 0.05), (80.0, 0.05), (80.0, 0.11)]
    """
    from repro.experiments.closed_loop import calibrated_threshold  # noqa: PLC0415

    base = figure_config(
        "high_manipulability",
        quick=quick,
        quick_duration_s=quick_duration_s,
        duration_s=duration_s,
        recovery_rate=recovery_rate,
    )
    adapting = base.replace(person=dataclasses.replace(base.person, effort_adaptation=effort_adaptation))
    threshold = calibrated_threshold(base, weight=threshold_weight)
    return {
        f"unchanging person, A_th = {base.activation_threshold:g}": base,
        f"(a) effort x{effort_adaptation:g} after each rest, A_th = {base.activation_threshold:g}": adapting,
        f"(b) A_th = {threshold:.3f}, between the activations at 70 % and 90 % of the force": base.replace(
            activation_threshold=threshold
        ),
    }
