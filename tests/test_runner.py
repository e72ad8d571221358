"""repro.runner: the experiment cache (keyed by arguments and library source) and the sweep engine."""

from __future__ import annotations

import importlib
import os
import sys
import textwrap
import warnings

import numpy as np
import pytest

from repro import runner


def noisy_mean(seed: int, n: int = 1000, scale: float = 1.0) -> dict:
    """A generic seeded computation (module-level so workers and the cache can import it)."""
    rng = np.random.default_rng(seed)
    x = rng.normal(0.0, scale, n)
    return {"seed": seed, "mean": float(x.mean()), "x": x}


@pytest.fixture
def toylib(tmp_path, monkeypatch):
    """A throw-away package: toylib.entry imports toylib.helper; toylib.unrelated is not imported."""
    pkg = tmp_path / "toylib"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "helper.py").write_text("def offset():\n    return 1.0\n")
    (pkg / "unrelated.py").write_text("VALUE = 1\n")
    (pkg / "entry.py").write_text(
        textwrap.dedent(
            """
            import numpy as np

            COUNT = []


            def run(seed, n=5):
                from . import helper

                COUNT.append(seed)
                return np.random.default_rng(seed).normal(size=n) + helper.offset()
            """
        )
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    yield pkg
    for name in [m for m in sys.modules if m == "toylib" or m.startswith("toylib.")]:
        del sys.modules[name]


def _entry():
    importlib.invalidate_caches()
    return importlib.import_module("toylib.entry")


def test_source_files_follow_the_imports(toylib):
    files = {p.name for p in runner.source_files(_entry().run)}
    assert files == {"__init__.py", "entry.py", "helper.py"}


def test_source_files_of_a_library_function_stay_in_the_library():
    files = runner.source_files(runner.sweep)
    assert all("repro" in p.parts for p in files)
    assert {p.name for p in files} >= {"runner.py", "paths.py", "__init__.py"}


def test_cache_hits_and_is_invalidated_by_imported_source_only(toylib, tmp_path):
    loc = tmp_path / "cache"
    entry = _entry()
    first = runner.cached(entry.run, 3, location=loc)
    again = runner.cached(entry.run, 3, location=loc)
    assert np.array_equal(first, again) and entry.COUNT == [3], "second call must come from the cache"
    runner.cached(entry.run, 4, location=loc)
    assert entry.COUNT == [3, 4], "another seed is another entry"
    (toylib / "unrelated.py").write_text("VALUE = 2\n")
    runner.cached(entry.run, 3, location=loc)
    assert entry.COUNT == [3, 4], "a file the function does not import must not invalidate"
    (toylib / "helper.py").write_text("def offset():\n    return 1.0  # edited\n")
    runner.cached(entry.run, 3, location=loc)
    assert entry.COUNT == [3, 4, 3], "editing an imported module must invalidate"


def test_truncated_entry_is_recomputed_not_used(tmp_path):
    loc = tmp_path / "cache"
    good = runner.cached(noisy_mean, 7, n=50_000, location=loc)
    outputs = list(loc.rglob("output.pkl"))
    assert len(outputs) == 1
    data = outputs[0].read_bytes()
    outputs[0].write_bytes(data[: len(data) // 2])
    with pytest.warns(RuntimeWarning, match="corrupt or incomplete"):
        again = runner.cached(noisy_mean, 7, n=50_000, location=loc)
    assert np.array_equal(again["x"], good["x"])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        runner.cached(noisy_mean, 7, n=50_000, location=loc)  # repaired: a clean hit


def test_loadable_but_altered_entry_is_recomputed(tmp_path):
    loc = tmp_path / "cache"
    good = runner.cached(noisy_mean, 8, n=10_000, location=loc)
    out = next(loc.rglob("output.pkl"))
    data = bytearray(out.read_bytes())
    data[-100] ^= 0xFF  # flip bits inside the array data: still unpickles, wrong numbers
    out.write_bytes(bytes(data))
    with pytest.warns(RuntimeWarning, match="corrupt or incomplete"):
        again = runner.cached(noisy_mean, 8, n=10_000, location=loc)
    assert np.array_equal(again["x"], good["x"])


def test_unloadable_entry_with_a_matching_digest_is_recomputed(tmp_path):
    """Belt and braces: a pickle that fails to load is recomputed by joblib, and said so."""
    loc = tmp_path / "cache"
    good = runner.cached(noisy_mean, 9, n=100, location=loc)
    out = next(loc.rglob("output.pkl"))
    out.write_bytes(b"not a pickle")
    (out.parent / "repro.sha256").write_text(runner._file_sha256(out))
    with pytest.warns(RuntimeWarning, match="unreadable, recomputed"):
        again = runner.cached(noisy_mean, 9, n=100, location=loc)
    assert np.array_equal(again["x"], good["x"])
    assert runner._intact(out.parent), "the digest follows the recomputed entry"


def test_cached_rejects_what_it_cannot_key():
    with pytest.raises(TypeError, match="fn"):
        runner.cached(42)
    with pytest.raises(ValueError, match="fn"):
        runner.cached(lambda seed: seed, 1)


def test_cache_dir_honours_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("REPRO_CACHE", str(tmp_path / "elsewhere"))
    assert runner.cache_dir() == (tmp_path / "elsewhere").resolve()
    monkeypatch.delenv("REPRO_CACHE")
    assert runner.cache_dir().parts[-2:] == ("build", "cache")


def test_resolve_jobs(monkeypatch):
    monkeypatch.delenv("REPRO_JOBS", raising=False)
    assert runner.resolve_jobs() == -1
    monkeypatch.setenv("REPRO_JOBS", "2")
    assert runner.resolve_jobs() == 2
    assert runner.resolve_jobs(1) == 1
    monkeypatch.setenv("REPRO_JOBS", "two")
    with pytest.raises(ValueError, match="REPRO_JOBS"):
        runner.resolve_jobs()
    with pytest.raises(ValueError, match="jobs"):
        runner.resolve_jobs(0)
    with pytest.raises(TypeError, match="jobs"):
        runner.resolve_jobs(1.5)


GRID = [{"seed": s, "n": 200 + 10 * s} for s in range(6)]


def _means(results):
    return [(r["seed"], r["mean"]) for r in results]


def test_sweep_in_processes_equals_serial():
    serial = [noisy_mean(**p) for p in GRID]
    parallel = runner.sweep(noisy_mean, GRID, jobs=2, progress=False)
    assert _means(parallel) == _means(serial)


def test_sweep_honours_repro_jobs_and_caches(monkeypatch, tmp_path):
    monkeypatch.setenv("REPRO_JOBS", "1")
    monkeypatch.setenv("REPRO_CACHE", str(tmp_path / "cache"))
    first = runner.sweep(noisy_mean, GRID[:3], cache=True, progress=False)
    assert len(list((tmp_path / "cache").rglob("output.pkl"))) == 3
    assert _means(runner.sweep(noisy_mean, GRID[:3], cache=True, progress=False)) == _means(first)


def test_sweep_rejects_bad_grids():
    with pytest.raises(TypeError, match="grid"):
        runner.sweep(noisy_mean, {"seed": 1})
    with pytest.raises(TypeError, match=r"grid\[1\]"):
        runner.sweep(noisy_mean, [{"seed": 1}, 2])
    with pytest.raises(TypeError, match="fn"):
        runner.sweep(None, [])


def test_sweep_on_a_local_dask_cluster_equals_serial():
    distributed = pytest.importorskip("distributed")
    serial = [noisy_mean(**p) for p in GRID]
    with distributed.LocalCluster(n_workers=2, processes=False, dashboard_address=None) as cluster:
        with distributed.Client(cluster):
            on_dask = runner.sweep(noisy_mean, GRID, backend="dask", progress=False)
    assert _means(on_dask) == _means(serial)


def _slow_square(x):
    """Sleeps so that two processes ask for the entry at the same time; counts its calls in a file."""
    import time

    with open(os.environ["REPRO_TEST_CALLS"], "a") as fh:
        fh.write("call\n")
    time.sleep(1.5)
    return x * x


def test_concurrent_callers_compute_an_entry_once(tmp_path, monkeypatch):
    import multiprocessing

    calls = tmp_path / "calls.txt"
    monkeypatch.setenv("REPRO_TEST_CALLS", str(calls))
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(2) as pool:
        results = pool.starmap(_cached_in_child, [(str(tmp_path / "cache"), 7)] * 2)
    assert results == [49, 49]
    assert calls.read_text().count("call") == 1  # the second caller waited and read the entry
    assert (tmp_path / "cache" / "locks").is_dir()


def _cached_in_child(location, x):
    return runner.cached(_slow_square, x, location=location)


def test_code_hash_ignores_comments_and_docstrings(tmp_path, monkeypatch):
    import importlib
    import sys

    from repro.runner import code_hash

    pkg = tmp_path / "repro_hash_probe"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    mod = pkg / "m.py"
    mod.write_text('"""doc"""\n\ndef f(x):\n    """one"""\n    return x + 1  # comment\n')
    monkeypatch.syspath_prepend(str(tmp_path))
    import repro_hash_probe.m as m

    first = code_hash(m.f)
    mod.write_text('"""other doc"""\n\ndef f(x):\n    """two"""\n    # why\n    return x + 1\n')
    assert code_hash(importlib.reload(m).f) == first
    mod.write_text('"""doc"""\n\ndef f(x):\n    return x + 2\n')
    assert code_hash(importlib.reload(m).f) != first
    sys.modules.pop("repro_hash_probe.m", None)
