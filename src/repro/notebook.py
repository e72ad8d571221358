"""The notebooks' parameters: one validator for the ``parameters`` cell of every notebook.

Each notebook's first code cell after the parameters cell is
``p = check_parameters(seed=seed, quick=quick, output_dir=output_dir, ...)``: every value papermill or
a user passes is checked here against the rule for its name (a non-bool ``quick``, a negative seed,
an unknown scheme give a ``TypeError``/``ValueError`` naming the parameter), paths are made absolute
from the repository's location (:mod:`repro.paths`), and the result is returned as attributes.
A parameter name without a rule is refused, so every knob of every notebook is checked.
"""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

from repro import paths
from repro._checks import as_int, as_positive_float, as_unit_interval

__all__ = ["check_parameters", "RULES", "CHOICES"]

#: Allowed values of the parameters that name a choice.  Written out rather than imported, so that
#: importing this module stays cheap for every notebook; tests/test_notebook.py checks
#: them against the library's constants (SCHEMES, BAND_INDEX, PAPER_JOINT_NAMES).
CHOICES = {
    "data_source": ("real", "synthetic"),
    "scheme": ("paper", "factor", "equal"),
    "band": ("low", "mid", "high"),
    "joint": ("S0", "S1", "E0", "E1", "W1", "W2", "W3"),
}


def _bool(value, name):
    if not isinstance(value, bool):
        raise TypeError(f"parameter {name} must be True or False, got {value!r} ({type(value).__name__})")
    return value


def _seed(value, name):
    return as_int(value, f"parameter {name}", minimum=0)


def _count(value, name):
    return as_int(value, f"parameter {name}", minimum=1)


def _index(value, name):
    return as_int(value, f"parameter {name}", minimum=0)


def _positive(value, name):
    return as_positive_float(value, f"parameter {name}")


def _nonnegative(value, name):
    return as_positive_float(value, f"parameter {name}", allow_zero=True)


def _unit(value, name):
    return as_unit_interval(value, f"parameter {name}")


def _choice(value, name):
    allowed = CHOICES[name]
    if not isinstance(value, str) or value not in allowed:
        raise ValueError(f"parameter {name} must be one of {list(allowed)}, got {value!r}")
    return value


def _pose_names(value, name):
    from repro.synthetic.human import POSES  # noqa: PLC0415

    if isinstance(value, str) or not isinstance(value, (list, tuple)) or not value:
        raise TypeError(f"parameter {name} must be a non-empty list of pose names, got {value!r}")
    unknown = [v for v in value if v not in POSES]
    if unknown:
        raise ValueError(f"parameter {name}: unknown pose(s) {unknown}; known: {list(POSES)}")
    return list(value)


def _muscle(value, name):
    from repro.synthetic.human import MUSCLES  # noqa: PLC0415

    if not isinstance(value, str) or value not in MUSCLES:
        raise ValueError(f"parameter {name} must be one of {sorted(MUSCLES)}, got {value!r}")
    return value


def _nonnegative_list(value, name):
    if isinstance(value, (str, bytes)) or not isinstance(value, (list, tuple)) or not value:
        raise TypeError(f"parameter {name} must be a non-empty list of numbers, got {value!r}")
    return tuple(as_positive_float(v, f"parameter {name}", allow_zero=True) for v in value)


def _folder(default: Path):
    def check(value, name):
        if not isinstance(value, (str, Path)) or isinstance(value, bool):
            raise TypeError(f"parameter {name} must be a path (str), got {type(value).__name__}")
        path = Path(value).expanduser() if str(value) else default
        # Relative paths are taken from the repository root, never from the working directory.
        return (path if path.is_absolute() else paths.ROOT / path).resolve()

    return check


def _existing_folder(default: Path):
    resolve = _folder(default)

    def check(value, name):
        path = resolve(value, name)
        if not path.is_dir():
            raise ValueError(f"parameter {name}: folder {path} does not exist")
        return path

    return check


#: One rule per parameter name used by any notebook.
RULES = {
    "seed": _seed,
    "quick": _bool,
    "interactive": _bool,
    "output_dir": _folder(paths.BUILD_FIGURES),
    "data_source": _choice,
    "session_dir": _existing_folder(paths.MYO_SESSION),
    "scheme": _choice,
    "band": _choice,
    "channel": _index,
    "window_s": _positive,
    "n_components": _count,
    "low": _unit,
    "high": _unit,
    "dwell_s": _nonnegative,
    "transition_s": _positive,
    "recovery_rate": _nonnegative,
    "activation_threshold": _unit,
    "mvc": _positive,
    "t_end_s": _positive,
    "severity": _nonnegative,
    "duration_s": _positive,
    "quick_duration_s": _positive,
    "repetitions": _count,
    "rate_hz": _positive,
    "ramp_s": _positive,
    "recovery_rates": _nonnegative_list,
    "fs": _positive,
    "sweep_fs": _positive,
    "n_seeds": _index,
    "n_trials": _count,
    "joint": _choice,
    "width": _count,
    "height": _count,
    "poses": _pose_names,
    "seconds_per_pose": _positive,
    "muscle": _muscle,
    "target": _unit,
    "hold_band": _unit,
    "low_value": _unit,
    "effort_adaptation": _unit,
    "threshold_weight": _unit,
}


def check_parameters(**values) -> SimpleNamespace:
    """Validate a notebook's parameters by name and return them as attributes.

    Parameters
    ----------
    **values
        The notebook's parameters, ``name=value``; each name must have a rule in :data:`RULES`.
        ``output_dir`` ``""`` means ``build/figures`` (git-ignored; ``make figures`` passes
        ``figures/``); ``session_dir`` ``""`` means the shipped MYO session.  Relative paths are
        taken from the repository root.

    Returns
    -------
    types.SimpleNamespace
        The checked values, as attributes.

    Raises ``TypeError``/``ValueError`` naming the parameter; ``low`` must be below ``high``.

    Examples
    --------
    >>> from repro import paths
    >>> from repro.notebook import check_parameters
    >>> p = check_parameters(seed=0, quick=True, output_dir="", scheme="paper")
    >>> p.seed, p.quick, p.scheme, p.output_dir == paths.BUILD_FIGURES
    (0, True, 'paper', True)
    >>> check_parameters(quick="yes")
    Traceback (most recent call last):
        ...
    TypeError: parameter quick must be True or False, got 'yes' (str)
    """
    unknown = sorted(set(values) - set(RULES))
    if unknown:
        raise TypeError(f"no rule for parameter(s) {unknown}: add one to repro.notebook.RULES")
    checked = {name: RULES[name](value, name) for name, value in values.items()}
    if "low" in checked and "high" in checked and not checked["low"] < checked["high"]:
        raise ValueError(f"parameter low ({checked['low']}) must be below high ({checked['high']})")
    return SimpleNamespace(**checked)
