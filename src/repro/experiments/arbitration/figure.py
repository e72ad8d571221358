"""A closed-loop figure's set-up as one call: :func:`figure_run` turns a notebook's parameters into
the figure's configuration, FSM setting and (cached) run, and :class:`FigureRun` holds them with
the helpers the notebooks use for the text and the sidecar.

Part of :mod:`repro.experiments.arbitration` (its names are re-exported there).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import SimpleNamespace

import pandas as pd

from repro._checks import as_int
from repro._constraints import Boolean, Instance, Options, validate_params
from repro.experiments.arbitration.claim_rows import claims
from repro.experiments.arbitration.runs import _fsm_settings, cached_run, figure_config, run_summary
from repro.experiments.arbitration.sidecars import control_frame, emg_frame
from repro.experiments.claims import claims_frame
from repro.experiments.closed_loop import ClosedLoopResult, ExperimentConfig
from repro.experiments.closed_loop.config import EXPERIMENTS

__all__ = ["FigureRun", "figure_run", "RUN_PARAMETERS", "FSM_PARAMETERS"]

#: The notebook parameters :func:`figure_run` passes to :func:`figure_config` (when present).
RUN_PARAMETERS = (
    "quick",
    "quick_duration_s",
    "duration_s",
    "repetitions",
    "recovery_rate",
    "activation_threshold",
    "mvc",
    "t_end_s",
)
#: The notebook parameters that set the FSM (:class:`repro.arbitration.Arbiter`).
FSM_PARAMETERS = ("low", "high", "dwell_s", "transition_s")


@dataclass(frozen=True)
class FigureRun:
    """One closed-loop run of a figure (:func:`figure_run`).

    Attributes
    ----------
    config : ExperimentConfig
        The configuration that ran (:func:`figure_config` of the figure's parameters).
    fsm : dict
        The FSM's ``low``, ``high``, ``dwell_s`` and ``transition_s``, defaults filled in.
    result : ClosedLoopResult
        The run (:func:`cached_run`).

    Examples
    --------
    >>> run = figure_run("multi_metric", {"quick": True, "quick_duration_s": 1.0}, cache=False)
    >>> run.emg_frame().shape, run.claims_frame().columns[0]
    ((100, 4), 'paper')
    """

    config: ExperimentConfig
    fsm: dict
    result: ClosedLoopResult

    @property
    def summary(self) -> str:
        """Simulated seconds, wall seconds and the real-time factor (:func:`run_summary`)."""
        return run_summary(self.result)

    def control_frame(self, every_s: float = 0.05) -> pd.DataFrame:
        """The control log sampled every ``every_s`` s (:func:`control_frame`)."""
        return control_frame(self.result, every_s)

    def emg_frame(self, every_s: float = 0.01) -> pd.DataFrame:
        """The EMG log sampled every ``every_s`` s (:func:`emg_frame`)."""
        return emg_frame(self.result, every_s)

    def claims_frame(self, figure: str | None = None) -> pd.DataFrame:
        """The claims measured on the run (:func:`claims`), as the sidecar's ``claims`` panel."""
        return claims_frame(claims(self.result, figure))


def _parameters(parameters) -> dict:
    if parameters is None:
        return {}
    if isinstance(parameters, SimpleNamespace):
        return vars(parameters)
    if isinstance(parameters, Mapping):
        return dict(parameters)
    raise TypeError(
        "parameters must be the notebook's checked parameters (repro.notebook.check_parameters), "
        f"a mapping or None, got {type(parameters).__name__}"
    )


@validate_params(
    {
        "experiment": [Options(tuple(EXPERIMENTS)), Instance(ExperimentConfig)],
        "parameters": [Instance(SimpleNamespace, Mapping), None],
        "cache": Boolean(),
    }
)
def figure_run(experiment, parameters=None, *, cache: bool = True, **changes) -> FigureRun:
    """A closed-loop figure's set-up in one call: configuration, FSM setting and the cached run.

    Parameters
    ----------
    experiment : str or ExperimentConfig
        A name of :data:`repro.experiments.closed_loop.EXPERIMENTS` (configured by
        :func:`figure_config`), or a configuration to run as it is.
    parameters : SimpleNamespace, mapping or None, default None
        The notebook's parameters (what :func:`repro.notebook.check_parameters` returns): ``seed``
        (default 0), those of :data:`RUN_PARAMETERS` (with a name) and :data:`FSM_PARAMETERS`;
        others (``output_dir``, ...) are not read, absent ones keep the defaults.
    cache : bool, default True
        Read and store the run in the cache (:func:`cached_run`).
    **changes
        :func:`figure_config` arguments or :class:`ExperimentConfig` fields that override
        ``parameters`` (e.g. ``recovery_rate=0.5`` for one of several runs, ``quick_lift``).

    Returns
    -------
    FigureRun

    Examples
    --------
    >>> run = figure_run("multi_metric", {"quick": True, "quick_duration_s": 1.0}, cache=False)
    >>> run.config.duration_s, run.fsm["low"], list(run.control_frame().columns[:3])
    (1.0, 0.3, ['t_s', 'pose', 'a'])
    """
    values = _parameters(parameters)
    seed = as_int(values.get("seed", 0), "seed", minimum=0)
    fsm = _fsm_settings({k: values[k] for k in FSM_PARAMETERS if k in values})
    if isinstance(experiment, ExperimentConfig):
        config = experiment.replace(**changes) if changes else experiment
    elif isinstance(experiment, str):
        knobs = {k: values[k] for k in RUN_PARAMETERS if k in values}
        config = figure_config(experiment, **{**knobs, **changes})
    else:
        raise TypeError(f"experiment must be a name or an ExperimentConfig, got {type(experiment).__name__}")
    return FigureRun(config=config, fsm=fsm, result=cached_run(config, seed, fsm, cache=cache))
