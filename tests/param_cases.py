"""The cases of the common parameter test, and the child process that runs them.

Every public entry point (a function or class named in a module's ``__all__`` and defined in that
module) is read for its declared constraints (:func:`repro._constraints.constraints_of`).  For
each declared parameter, every invalid value its constraints generate (and that none of them
accepts) becomes one case: the call with that value and valid values for the other required
parameters, which must raise ``TypeError`` or ``ValueError`` naming the parameter.

The cases run in one child process (``python tests/param_cases.py OUT``) with an address-space cap
and a per-case alarm, so that a declaration that lets a huge size through is reported as a hang or
a memory error of its case instead of taking the test run down.
"""

from __future__ import annotations

import functools
import importlib
import inspect
import json
import pkgutil
import resource
import signal
import sys
import warnings
from pathlib import Path

MEMORY_CAP_BYTES = 3 * 1024**3
CASE_ALARM_S = 20

#: Classes the library returns (results built from already-checked inputs), not constructed by
#: users: exempt from the census, listed one per line in this file.
RESULT_TYPES_FILE = Path(__file__).with_name("data") / "result_types.txt"


def _fit_example():
    import numpy as np

    x = np.linspace(0.0, 1.0, 60)
    return (np.column_stack([x, np.sin(3.0 * x)]),)


#: Estimators check their parameters in ``fit`` (scikit-learn's convention): their cases call
#: ``fit`` on this data after constructing them.
FIT_EXAMPLES = {"repro.mixture:WeightedGMM": _fit_example}


def _fit_dmp(dmp) -> None:
    import numpy as np

    dmp.fit(np.sin(np.linspace(0.0, 1.0, 101)), 100.0)  # one joint, rad, at 100 Hz


#: Classes whose methods need a prepared instance (a fitted primitive).
PREPARE = {"repro.dmp:DMP": _fit_dmp}


def _envelope():
    from repro.emg import StreamingEnvelope

    return StreamingEnvelope(1500.0, mvc=0.2)


def _chain():
    from repro.fatigue.chain import EmgFatigueChain

    return EmgFatigueChain(1500.0, 0.17, 94.6)


@functools.cache
def _replay_file() -> Path:
    """One second of EMG at 1500 Hz in a CSV file, written once per process in a temporary folder
    that is removed when the process exits (the cases only read it)."""
    import atexit
    import tempfile

    folder = tempfile.TemporaryDirectory(prefix="param-cases-")
    atexit.register(folder.cleanup)
    emg = Path(folder.name) / "emg.csv"
    emg.write_text("emg\n" + "0.01\n" * 1500, encoding="utf-8")
    return emg


def _replay_source():
    from repro.live.source import ReplaySource

    return ReplaySource({"session": "param-cases", "path": str(_replay_file()), "fs": 1500.0})


#: Classes whose methods are called on an instance built at the paper's rates (the generated
#: lowest valid rate, 1e-6 Hz, has no Nyquist room for the EMG filters), or from a real file.
INSTANCES = {
    "repro.emg.envelope:StreamingEnvelope": _envelope,
    "repro.fatigue.chain:EmgFatigueChain": _chain,
    "repro.live.source:ReplaySource": _replay_source,  # the generated example path is no recording
}


def has_parameters(obj) -> bool:
    """Whether ``obj`` takes any parameter to declare (``self`` and ``*args``/``**kwargs`` aside)."""
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return True
    return any(
        n not in ("self", "cls") and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
        for n, p in sig.parameters.items()
    )


def undeclared() -> list:
    """Public entry points with parameters but no declaration (results and parameterless calls aside)."""
    from repro._constraints import constraints_of

    results = result_types()
    entries = {**entry_points(), **method_entries()}
    return sorted(
        key
        for key, obj in entries.items()
        if key not in results and has_parameters(obj) and not constraints_of(obj)
    )


def result_types() -> set:
    lines = RESULT_TYPES_FILE.read_text(encoding="utf-8").splitlines()
    return {line.split("#")[0].strip() for line in lines if line.split("#")[0].strip()}


def public_modules() -> list:
    import repro

    out = []
    for info in pkgutil.walk_packages(repro.__path__, "repro."):
        if any(part.startswith("_") for part in info.name.split(".")[1:]):
            continue
        out.append(importlib.import_module(info.name))
    return out


def _public_names(module) -> list:
    """``__all__``, or (a module without one) every name not starting with ``_``."""
    names = getattr(module, "__all__", None)
    return list(names) if names is not None else [n for n in vars(module) if not n.startswith("_")]


def entry_points() -> dict:
    """``{"module:name": object}`` of every public function and class, each under its own module."""
    return dict(_entry_points())


@functools.cache
def _entry_points() -> dict:
    out = {}
    for module in public_modules():
        for name in _public_names(module):
            obj = getattr(module, name, None)
            if not (inspect.isfunction(obj) or inspect.isclass(obj)):
                continue
            if (
                getattr(obj, "__module__", None) != module.__name__
                or isinstance(obj, type)
                and issubclass(obj, BaseException)
            ):
                continue
            out[f"{module.__name__}:{name}"] = obj
    return dict(sorted(out.items()))


def method_entries() -> dict:
    """``{"module:Class.method": function}`` of the public methods of every public class that
    users build (result types aside): their parameters are declared too, with
    :func:`repro._constraints.validate_params` or, on hot paths, ``declare_params``."""
    results = result_types()
    out = {}
    for key, cls in entry_points().items():
        if not inspect.isclass(cls) or key in results:
            continue
        for name, fn in vars(cls).items():
            if not name.startswith("_") and inspect.isfunction(fn) and has_parameters(fn):
                out[f"{key}.{name}"] = fn
    return out


def _owner_key(key: str) -> str | None:
    """The class entry of a method entry (None for a function or class)."""
    module, _, name = key.partition(":")
    return f"{module}:{name.split('.')[0]}" if "." in name else None


def _signature_target(obj):
    return obj.__init__ if inspect.isclass(obj) and not _is_config(obj) else obj


def _is_config(obj) -> bool:
    import dataclasses

    return inspect.isclass(obj) and dataclasses.is_dataclass(obj)


def _required(obj, declared) -> dict:
    """Valid values of the required parameters (LookupError when one has no example)."""
    sig = inspect.signature(obj)
    values = {}
    for name, p in sig.parameters.items():
        if p.default is not inspect.Parameter.empty or p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        if name in ("self", "cls"):
            continue
        for c in declared[name]:
            try:
                values[name] = c.valid()
                break
            except LookupError:
                continue
        else:
            raise LookupError(f"no example value for the required parameter {name}")
    return values


def cases() -> list:
    """``[(case_id, entry_key, parameter, value_index)]`` in a fixed order."""
    from repro._constraints import _accepts, constraints_of

    out = []
    for key, obj in {**entry_points(), **method_entries()}.items():
        declared = constraints_of(obj)
        if not declared:
            continue
        for param, constraints in declared.items():
            for i, value in enumerate(_invalid_values(constraints)):
                if not any(_accepts(c, value, None) for c in constraints):
                    out.append((f"{key}({param}#{i})", key, param, i))
    return out


def _invalid_values(constraints) -> list:
    values = []
    for c in constraints:
        values.extend(c.invalid())
    return values


def _entry(key: str):
    return entry_points()[key] if _owner_key(key) is None else method_entries()[key]


@functools.cache
def _required_of(key: str) -> dict:
    """The valid required values of one entry point, built once for all of its cases: every case
    must be refused before the call uses them, so sharing them changes no outcome."""
    from repro._constraints import constraints_of

    obj = _entry(key)
    return _required(obj, constraints_of(obj))


def _instance(class_key: str):
    """A fresh instance of a class entry for one case on a method: built from its examples (or by
    :data:`INSTANCES`), fitted for estimators and the classes :data:`PREPARE` names (a refused
    ``fit`` leaves an estimator unfitted, so instances are not shared)."""
    if class_key in INSTANCES:
        return INSTANCES[class_key]()
    made = entry_points()[class_key](**_required_of(class_key))
    if class_key in FIT_EXAMPLES:
        made.fit(*FIT_EXAMPLES[class_key]())
    if class_key in PREPARE:
        PREPARE[class_key](made)
    return made


def _call(key: str, kwargs: dict):
    owner = _owner_key(key)
    if owner is None:
        made = _entry(key)(**kwargs)
        if key in FIT_EXAMPLES:
            made.fit(*FIT_EXAMPLES[key]())
        return made
    method = key.rsplit(".", 1)[1]
    made = _instance(owner)
    try:
        return getattr(made, method)(**kwargs)
    finally:
        if callable(getattr(made, "close", None)):
            made.close()  # a simulator's physics client


def run_case(key: str, param: str, index: int) -> dict:
    from repro._constraints import constraints_of

    declared = constraints_of(_entry(key))
    value = _invalid_values(declared[param])[index]
    try:
        kwargs = dict(_required_of(key))
    except Exception as exc:  # no example, or an example that does not build
        return dict(outcome="no example", message=f"{type(exc).__name__}: {exc}"[:300])
    kwargs[param] = value
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            _call(key, kwargs)
    except (TypeError, ValueError) as exc:
        text = str(exc)
        named = f"{param}=" in text or f"{param} " in text
        return dict(outcome="refused" if named else "unnamed", kind=type(exc).__name__, message=text[:300])
    except MemoryError:
        return dict(outcome="memory", message="MemoryError")
    except BaseException as exc:
        return dict(outcome="other", kind=type(exc).__name__, message=str(exc)[:300])
    return dict(outcome="accepted", message=f"{param}={value!r:.60} was accepted")


def _alarm(signum, frame):
    raise TimeoutError(f"no answer within {CASE_ALARM_S} s")


def main(out_path: str) -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP_BYTES, MEMORY_CAP_BYTES))
    signal.signal(signal.SIGALRM, _alarm)
    with open(out_path, "w", encoding="utf-8") as out:
        for case_id, key, param, index in cases():
            out.write(json.dumps(dict(id=case_id, outcome="running")) + "\n")
            out.flush()
            signal.alarm(CASE_ALARM_S)
            try:
                result = run_case(key, param, index)
            except TimeoutError as exc:
                result = dict(outcome="hang", message=str(exc))
            finally:
                signal.alarm(0)
            out.write(json.dumps(dict(id=case_id, **result)) + "\n")
            out.flush()


def print_undeclared() -> None:
    """Print the entry points without declared constraints (the census list's new contents)."""
    for key in undeclared():
        print(key)


if __name__ == "__main__":
    if sys.argv[1] == "--undeclared":
        print_undeclared()
    else:
        main(sys.argv[1])
