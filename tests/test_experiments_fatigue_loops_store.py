"""App. Fig. 8's stored grids (repro.experiments.fatigue_loops._store)."""

from __future__ import annotations

from repro import paths
from repro.experiments import fatigue_loops as fl
from repro.runner import source_files


def test_stored_grids_have_their_stated_size():
    tables, meta, _ = fl.load_loops()
    params = meta["params"]
    assert params["seeds"] >= 20
    assert len(tables["loops"]) == params["seeds"] * len(params["thresholds"]) * len(params["factors"])
    assert len(tables["rest"]) == params["seeds"] * len(params["rates"])
    regions = fl.loop_regions(tables["loops"])
    assert (regions.seeds == params["seeds"]).all()


def test_code_hash_covers_every_module_of_the_package_and_the_ideal_loop():
    """A change to any module of the package, or to the ideal loop it runs, marks the grids stale."""
    files = {p.relative_to(paths.ROOT / "src" / "repro").as_posix() for p in source_files(fl.loop_point)}
    package = {
        f"experiments/fatigue_loops/{m}.py" for m in ("__init__", "loops", "rest", "_store", "_claims")
    }
    assert package | {"experiments/ideal_loop.py"} <= files
