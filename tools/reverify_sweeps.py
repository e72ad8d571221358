"""Re-verify the stored sweep grids of data/sweeps/ against the current code on a sample of seeds.

A refactor that leaves the numbers alone still changes the code hash that marks a stored grid
stale.  Instead of recomputing hours of grid, this recomputes every point of the sample seeds
(``--seeds``, default the first and the last) through the same functions, writes them with the
same float format as the stored files, and compares them with the stored rows of those seeds,
value by value as written.  Identical: the metadata get the current code hash and a
``reverified`` record (previous hash, seeds, rows compared, date).  Any difference: nothing is
written, the differences are printed and the exit status is 1 (then run ``make sweeps``).

K = 64 points of the weighting grid (about 120 s each) are not part of the sample.
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
import tempfile
from pathlib import Path

import pandas as pd

from repro import paths
from repro.experiments import fatigue_loops as fl
from repro.experiments import weighting as wt


def _same(name: str, stored: pd.DataFrame, fresh: pd.DataFrame) -> int:
    """Rows compared; raises SystemExit(1) printing the first differences when they differ."""
    keys = list(stored.columns)
    a = stored.sort_values(keys).reset_index(drop=True)
    b = fresh[keys].sort_values(keys).reset_index(drop=True)
    if a.shape != b.shape or not a.equals(b):
        diff = a.compare(b) if a.shape == b.shape else f"{a.shape} rows stored, {b.shape} recomputed"
        print(f"{name}: the recomputed sample differs from the stored grid:\n{diff}", file=sys.stderr)
        raise SystemExit(1)
    return len(a)


def _written(frame: pd.DataFrame, tmp: Path, name: str) -> pd.DataFrame:
    frame.to_csv(tmp / name, index=False, float_format="%.6g")
    return pd.read_csv(tmp / name)


def _record(meta: dict, seeds: list, compared: int, new_hash: str) -> dict:
    previous = meta.get("code_sha256")
    meta["reverified"] = dict(
        previous_code_sha256=previous,
        seeds=seeds,
        rows_compared=compared,
        date=datetime.date.today().isoformat(),
        how="tools/reverify_sweeps.py: every point of these seeds recomputed and identical as written",
    )
    meta["code_sha256"] = new_hash
    return meta


def weighting(folder: Path, seeds: list, tmp: Path) -> None:
    rows, floor, meta, stale = wt.load_dataset(folder)
    if not stale:
        print("weighting grid: current code, nothing to do")
        return
    params = meta["params"]
    ks = list(params["n_components"])
    fresh = wt.weighting_grid(seeds, params["severities"], n_components=ks, cache=False, progress=False)
    fresh_floor = wt.learner_floor_grid(seeds, ks, cache=False, progress=False)
    keep = rows.seed.isin(seeds) & rows.n_components.isin([0, *ks])
    n = _same("weighting.csv", rows[keep], _written(fresh[wt.ROW_COLUMNS], tmp, "w.csv"))
    keep_floor = floor.seed.isin(seeds) & floor.n_components.isin(ks)
    n += _same("weighting_floor.csv", floor[keep_floor], _written(fresh_floor, tmp, "f.csv"))
    meta = _record(meta, seeds, n, wt.code_hash())
    (folder / "weighting.json").write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    print(f"weighting grid: {n} rows of seeds {seeds} identical; hash updated")


def loops(folder: Path, seeds: list, tmp: Path) -> None:
    tables, meta, stale = fl.load_loops(folder)
    if not stale:
        print("loop grids: current code, nothing to do")
        return
    params = meta["params"]
    fresh = dict(
        noise_free=fl.noise_free_grid(),
        rest=fl.rest_grid(seeds, params["rates"], cache=False, progress=False),
        loops=fl.loop_grid(seeds, params["thresholds"], params["factors"], cache=False, progress=False),
    )
    n = _same("fig11_noise_free.csv", tables["noise_free"], _written(fresh["noise_free"], tmp, "n.csv"))
    for key in ("rest", "loops"):
        stored = tables[key][tables[key].seed.isin(seeds)]
        n += _same(key, stored, _written(fresh[key], tmp, f"{key}.csv"))
    meta = _record(meta, seeds, n, fl.code_hash())
    (folder / "loops.json").write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    print(f"loop grids: {n} rows of seeds {seeds} (and the noise-free grid) identical; hash updated")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 19])
    parser.add_argument("--folder", default=str(paths.DATA / "sweeps"))
    parser.add_argument("--only", choices=("weighting", "loops"), default=None)
    args = parser.parse_args(argv)
    folder = Path(args.folder)
    with tempfile.TemporaryDirectory() as tmp:
        if args.only in (None, "weighting"):
            weighting(folder, args.seeds, Path(tmp))
        if args.only in (None, "loops"):
            loops(folder, args.seeds, Path(tmp))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
