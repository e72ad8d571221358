"""Cached experiment calls and parallel sweeps, on joblib (``Memory`` for the cache, ``Parallel`` for sweeps).

``cached(fn, *args, **kwargs)`` returns ``fn(*args, **kwargs)``, computed once per input and stored
under ``build/cache/`` (``$REPRO_CACHE`` if set).  An entry's key is the function, its arguments
(the configuration and the seed) and a SHA-256 of the source of the library modules the function
runs: its own module and every module of the same top-level package that it imports, directly or
through other modules (read from the ``import`` statements, also those inside functions), with
their packages' ``__init__.py``.  Editing one of those files invalidates the entry; editing any
other file does not.  Code reached only through ``importlib`` is not seen: pass it as
``sources=``.

Every stored result has a SHA-256 of its pickle beside it; an entry whose file does not match (cut
short, overwritten, or written by a process that died) is recomputed with a warning, never used.

An entry is computed under an exclusive lock on a file beside the cache (``fcntl.flock``): two
processes that ask for the same missing entry at once (``make -j2 figures`` running two notebooks
that draw the same closed-loop run, or paper 1's session learning) compute it once; the second
waits, then reads what the first stored.  The lock is released when its holder ends, however it
ends, so a killed build leaves nothing to clean up.

``sweep(fn, grid)`` runs ``fn(**point)`` for every point of the grid through joblib: ``loky``
processes on one machine, ``$REPRO_JOBS`` of them (all cores if unset); the results come back in
grid order.  The backend is joblib's: ``sweep(..., backend="dask")`` with a
``dask.distributed.Client`` connected (or the caller's ``joblib.parallel_config(backend="dask")``)
runs the same sweep on a cluster without another change.
"""

from __future__ import annotations

import ast
import contextlib
import functools
import hashlib
import importlib
import importlib.util
import logging
import os
import sys
import warnings
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any

import joblib
from tqdm import tqdm

from repro import paths
from repro._constraints import (
    PATH,
    Boolean,
    Collection,
    Instance,
    Interval,
    IsCallable,
    Options,
    validate_params,
)

_FN, _SOURCES, _LOCATION = IsCallable(), Collection(), [PATH, None]
_JOBS = [Interval(int, 1, 4096), Options((-1,)), None]  # -1: every core (joblib)

__all__ = [
    "cache_dir",
    "memory",
    "source_files",
    "source_hash",
    "code_hash",
    "cached",
    "is_cached",
    "resolve_jobs",
    "sweep",
]

_DIGEST = "repro.sha256"


def cache_dir() -> Path:
    """The cache folder: ``$REPRO_CACHE`` if set, else ``build/cache`` of the repository.

    Examples
    --------
    >>> import os
    >>> from repro import paths
    >>> from repro.runner import cache_dir
    >>> cache_dir() == (Path(os.environ["REPRO_CACHE"]).resolve() if "REPRO_CACHE" in os.environ else paths.CACHE)
    True
    """
    env = os.environ.get("REPRO_CACHE")
    return Path(env).expanduser().resolve() if env else paths.CACHE


@validate_params({"location": _LOCATION})
def memory(location: str | os.PathLike | None = None) -> joblib.Memory:
    """A joblib ``Memory`` on ``location`` (default: :func:`cache_dir`).

    Examples
    --------
    >>> import tempfile
    >>> from repro.runner import memory
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     mem = memory(tmp)
    ...     print(type(mem).__name__, mem.location == tmp)
    Memory True
    """
    return joblib.Memory(location=str(location or cache_dir()), verbose=0)


def _module_file(name: str) -> Path | None:
    try:
        spec = importlib.util.find_spec(name)
    except (ImportError, AttributeError, ValueError):
        return None  # a name imported from a module (a function, a class), not a module
    if spec is None or not spec.origin or not spec.origin.endswith(".py"):
        return None
    return Path(spec.origin).resolve()


def _imported_names(path: Path, module: str) -> set[str]:
    """Every module name an ``import`` in ``path`` may refer to (relative ones resolved)."""
    st = path.stat()
    # Parsing is the cost of a cache key; a file that changed (time or size) is parsed again.
    return set(_parsed_imports(path, module, st.st_mtime_ns, st.st_size))


@functools.lru_cache(maxsize=512)
def _parsed_imports(path: Path, module: str, mtime_ns: int, size: int) -> frozenset[str]:
    is_package = path.name == "__init__.py"
    parts = module.split(".") if is_package else module.split(".")[:-1]
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base_parts = parts[: len(parts) - node.level + 1] if node.level else []
            base = ".".join(base_parts + ([node.module] if node.module else []))
            if base:
                names.add(base)
            names.update(f"{base}.{alias.name}" if base else alias.name for alias in node.names)
    # importing a.b.c runs a/__init__.py and a/b/__init__.py first
    for name in list(names):
        pieces = name.split(".")
        names.update(".".join(pieces[:i]) for i in range(1, len(pieces)))
    return frozenset(names)


@validate_params({"fn": _FN})
def source_files(fn: Callable) -> list[Path]:
    """The source files of ``fn``'s module and of every module of its package that it imports (sorted).

    Examples
    --------
    >>> from repro import paths
    >>> from repro.fatigue import fatigue_capacity
    >>> from repro.runner import source_files
    >>> names = [f.relative_to(paths.ROOT / "src").as_posix() for f in source_files(fatigue_capacity)]
    >>> "repro/fatigue/model.py" in names, "repro/_checks.py" in names, "repro/runner.py" in names
    (True, True, False)
    """
    if not callable(fn):
        raise TypeError(f"fn must be callable, got {type(fn).__name__}")
    module = getattr(fn, "__module__", None)
    if not module or module == "__main__" or _module_file(module) is None:
        raise ValueError(f"fn must be defined in an importable module, not {module!r}")
    top = module.split(".")[0]
    seen: dict[str, Path] = {}
    todo = [module] + [".".join(module.split(".")[:i]) for i in range(1, module.count(".") + 1)]
    while todo:
        name = todo.pop()
        if name in seen or name.split(".")[0] != top:
            continue
        path = _module_file(name)
        if path is None:
            continue
        seen[name] = path
        todo.extend(_imported_names(path, name) - set(seen))
    return sorted(set(seen.values()))


@validate_params({"fn": _FN, "sources": _SOURCES})
def source_hash(fn: Callable, sources: Iterable[str | os.PathLike] = ()) -> str:
    """SHA-256 over the contents of :func:`source_files` of ``fn`` plus any extra ``sources``.

    Examples
    --------
    >>> from repro.fatigue import fatigue_capacity
    >>> from repro.runner import source_hash
    >>> digest = source_hash(fatigue_capacity)
    >>> len(digest), digest == source_hash(fatigue_capacity)
    (64, True)
    """
    digest = hashlib.sha256()
    for path in sorted({*source_files(fn), *(Path(s).resolve() for s in sources)}):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def _without_docstrings(tree: ast.AST) -> ast.AST:
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if (
            isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
            and body
            and isinstance(body[0], ast.Expr)
            and isinstance(getattr(body[0], "value", None), ast.Constant)
            and isinstance(body[0].value.value, str)
        ):
            node.body = body[1:] or [ast.Pass()]
    return tree


@validate_params({"fn": _FN, "skip": Collection()})
def code_hash(fn: Callable, *, skip: Iterable[str] = ()) -> str:
    """SHA-256 of the *code* of :func:`source_files` of ``fn``: each module's syntax tree without its
    comments and docstrings, so that a stored result is stale only when what computes it changed.

    ``skip`` : file names under ``src/repro/`` itself to leave out (e.g. ``"runner.py"``: modules that
    schedule or cache calls and compute nothing).

    Examples
    --------
    Docstrings and comments are not part of it, so this one differs from :func:`source_hash`:

    >>> from repro.fatigue import fatigue_capacity
    >>> from repro.runner import code_hash, source_hash
    >>> digest = code_hash(fatigue_capacity)
    >>> len(digest), digest == source_hash(fatigue_capacity)
    (64, False)
    """
    skip = set(skip)
    digest = hashlib.sha256()
    for path in sorted(source_files(fn)):
        if path.parent.name == "repro" and path.name in skip:
            continue
        tree = _without_docstrings(ast.parse(path.read_text(encoding="utf-8")))
        digest.update(path.name.encode())
        digest.update(ast.dump(tree, annotate_fields=False).encode())
    return digest.hexdigest()


def _resolve(target: str) -> Callable:
    module, _, qualname = target.partition(":")
    obj: Any = importlib.import_module(module)
    for part in qualname.split("."):
        obj = getattr(obj, part)
    return obj


def _call(target: str, code_sha256: str, args: tuple, kwargs: dict) -> Any:
    """What the cache stores: the call of ``target``; ``code_sha256`` is only part of the key."""
    return _resolve(target)(*args, **kwargs)


def _target(fn: Callable) -> str:
    if not callable(fn):
        raise TypeError(f"fn must be callable, got {type(fn).__name__}")
    qualname = getattr(fn, "__qualname__", "")
    if not qualname or "<" in qualname:
        raise ValueError(f"fn must be a module-level function or method, got {qualname or fn!r}")
    target = f"{fn.__module__}:{qualname}"
    if _resolve(target) is not fn:
        raise ValueError(f"fn must be reachable as {target}")
    return target


def _file_sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _entry(mf, key: tuple) -> Path:
    # joblib stores a call in <location>/<func_id>/<args_id>/output.pkl; the args id is joblib's own
    # hash of the arguments (private, but stable within the pinned joblib version).
    return Path(mf.store_backend.location) / mf.func_id / mf._get_args_id(*key)


def _intact(entry: Path) -> bool:
    output, digest = entry / "output.pkl", entry / _DIGEST
    if not output.is_file() or not digest.is_file():
        return False
    return digest.read_text().strip() == _file_sha256(output)


@contextlib.contextmanager
def _locked(mf, entry: Path):
    """Hold an exclusive lock for one cache entry (blocks while another process holds it); the lock
    files live in ``locks/`` of the cache folder, beside joblib's own tree."""
    try:
        import fcntl  # noqa: PLC0415 (POSIX only; elsewhere entries are computed unlocked)
    except ImportError:
        yield
        return
    locks = Path(mf.store_backend.location).parent / "locks"
    locks.mkdir(parents=True, exist_ok=True)
    with open(locks / f"{entry.name}.lock", "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def _read(mf, key: tuple, entry: Path) -> Any:
    with _load_failures_as_warnings():
        value = mf(*key)  # joblib recomputes and stores if the pickle fails to load
    if not _intact(entry):
        (entry / _DIGEST).write_text(_file_sha256(entry / "output.pkl"))
    return value


@validate_params({"fn": _FN, "sources": _SOURCES, "location": _LOCATION})
def cached(fn: Callable, *args, sources: Iterable[str | os.PathLike] = (), location=None, **kwargs) -> Any:
    """``fn(*args, **kwargs)``, computed once per (arguments, library source) and kept on disk.

    ``fn``: a module-level function (or a class, e.g. a dataclass constructor) whose result pickles;
    ``args``/``kwargs``: its configuration and seed (hashed by joblib, so arrays and dataclasses are
    fine); ``sources``: extra files whose content is part of the key; ``location``: the cache folder
    (default :func:`cache_dir`).  A corrupt or partial entry is recomputed (with a warning); a
    missing one is computed under a lock, so concurrent callers compute it once.

    Examples
    --------
    The second call reads what the first stored (keyword arguments are part of the key too):

    >>> from tempfile import TemporaryDirectory
    >>> from repro import fatigue
    >>> from repro import runner
    >>> with TemporaryDirectory() as folder:
    ...     first = runner.cached(fatigue.fatigue_capacity, 94.6, location=folder, g_ref=0.3)
    ...     stored = runner.is_cached(fatigue.fatigue_capacity, 94.6, location=folder, g_ref=0.3)
    ...     second = runner.cached(fatigue.fatigue_capacity, 94.6, location=folder, g_ref=0.3)
    >>> round(first, 4), stored, second == first
    (5.7196, True, True)
    """
    mf = memory(location).cache(_call)
    key = (_target(fn), source_hash(fn, sources), tuple(args), dict(kwargs))
    entry = _entry(mf, key)
    if mf.check_call_in_cache(*key) and _intact(entry):
        return _read(mf, key, entry)
    with _locked(mf, entry):
        if mf.check_call_in_cache(*key):
            if _intact(entry):  # another process stored it while we waited
                return _read(mf, key, entry)
            warnings.warn(
                f"cache entry {entry} is corrupt or incomplete; recomputing", RuntimeWarning, stacklevel=2
            )
        value, _ = mf.call(*key)
        (entry / _DIGEST).write_text(_file_sha256(entry / "output.pkl"))
    return value


@validate_params({"fn": _FN, "sources": _SOURCES, "location": _LOCATION})
def is_cached(
    fn: Callable, *args, sources: Iterable[str | os.PathLike] = (), location=None, **kwargs
) -> bool:
    """Whether :func:`cached` with these arguments would read an intact stored entry (compute nothing).

    Examples
    --------
    Only the arguments already computed are there:

    >>> import tempfile
    >>> from repro.fatigue import fatigue_capacity
    >>> from repro.runner import cached, is_cached
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     _ = cached(fatigue_capacity, 40.0, location=tmp)
    ...     print([is_cached(fatigue_capacity, t, location=tmp) for t in (40.0, 41.0)])
    [True, False]
    """
    mf = memory(location).cache(_call)
    key = (_target(fn), source_hash(fn, sources), tuple(args), dict(kwargs))
    return bool(mf.check_call_in_cache(*key)) and _intact(_entry(mf, key))


class _WarnHandler(logging.Handler):
    def emit(self, record):
        message = f"cache entry unreadable, recomputed: {record.getMessage()[:300]}"
        warnings.warn(message, RuntimeWarning, stacklevel=2)


@contextlib.contextmanager
def _load_failures_as_warnings():
    """joblib logs a result that fails to load (and recomputes it); make that a warning instead."""
    logger, handler = logging.getLogger("joblib"), _WarnHandler()
    logger.addHandler(handler)
    propagate, logger.propagate = logger.propagate, False
    try:
        yield
    finally:
        logger.removeHandler(handler)
        logger.propagate = propagate


@validate_params({"n": _JOBS})
def resolve_jobs(n: int | None = None) -> int:
    """Number of worker processes: ``n`` if given, else ``$REPRO_JOBS``, else every core (joblib's -1).

    Examples
    --------
    >>> import os
    >>> from unittest import mock
    >>> from repro.runner import resolve_jobs
    >>> with mock.patch.dict(os.environ, {"REPRO_JOBS": "3"}):
    ...     print(resolve_jobs(2), resolve_jobs())
    2 3
    """
    if n is None:
        env = os.environ.get("REPRO_JOBS", "").strip()
        if not env:
            return -1
        try:
            n = int(env)
        except ValueError:
            raise ValueError(f"REPRO_JOBS must be an integer, got {env!r}") from None
    if isinstance(n, bool) or not isinstance(n, int):
        raise TypeError(f"jobs must be an int, got {type(n).__name__}")
    if n == 0 or n < -1:
        raise ValueError(f"jobs must be a positive number of processes or -1 (all cores), got {n}")
    return n


def _run_point(fn: Callable, point: Mapping, use_cache: bool, location: str | None) -> Any:
    if use_cache:
        return cached(fn, location=location, **point)
    return fn(**point)


@validate_params(
    {
        "fn": _FN,
        "grid": Collection(),
        "jobs": _JOBS,
        "backend": [Instance(str), None],
        "cache": Boolean(),
        "progress": Boolean(),
        "desc": [Instance(str), None],
    }
)
def sweep(
    fn: Callable,
    grid: Iterable[Mapping[str, Any]],
    *,
    jobs: int | None = None,
    backend: str | None = None,
    cache: bool = False,
    progress: bool = True,
    desc: str | None = None,
) -> list:
    """``[fn(**point) for point in grid]``, in grid order, run in parallel through joblib.

    ``grid``: keyword-argument mappings, one per run (e.g. ``[{"seed": s} for s in range(20)]``);
    ``jobs``: worker count (default ``$REPRO_JOBS``, else all cores; 1 runs in this process);
    ``backend``: a joblib backend name (``"loky"`` if neither this nor the caller's
    ``joblib.parallel_config`` says otherwise; ``"dask"`` needs a connected
    ``dask.distributed.Client``); ``cache``: run each point through :func:`cached`;
    ``progress``: a tqdm bar on stderr.

    Examples
    --------
    >>> from repro.fatigue import fatigue_capacity
    >>> from repro.runner import sweep
    >>> grid = [{"t_end_s": t} for t in (40.0, 60.0, 94.6)]
    >>> [round(c, 3) for c in sweep(fatigue_capacity, grid, jobs=1, progress=False)]
    [2.418, 3.628, 5.72]
    """
    if not callable(fn):
        raise TypeError(f"fn must be callable, got {type(fn).__name__}")
    if isinstance(grid, Mapping) or isinstance(grid, (str, bytes)):
        raise TypeError("grid must be an iterable of keyword-argument mappings, not a single mapping")
    points = list(grid)
    for i, point in enumerate(points):
        if not isinstance(point, Mapping) or not all(isinstance(k, str) for k in point):
            raise TypeError(f"grid[{i}] must be a mapping of argument names to values, got {point!r}")
    n_jobs = resolve_jobs(jobs)
    location = str(cache_dir()) if cache else None
    bar = tqdm(
        total=len(points),
        desc=desc or getattr(fn, "__name__", "sweep"),
        disable=not progress,
        file=sys.stderr,
    )
    config = joblib.parallel_config(backend=backend) if backend else contextlib.nullcontext()
    with config, bar:
        parallel = joblib.Parallel(n_jobs=n_jobs, return_as="generator")
        results = []
        for result in parallel(joblib.delayed(_run_point)(fn, p, cache, location) for p in points):
            results.append(result)
            bar.update(1)
    return results
