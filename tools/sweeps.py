"""Compute paper 1's weighting-sensitivity grid and store it in data/sweeps/ (``make sweeps``).

Runs :func:`repro.experiments.weighting.weighting_grid` through the parallel, cached sweep runner
(``$REPRO_JOBS`` workers) on every seed x severity x systematic x K, the learner's floor per seed
and K (:func:`repro.experiments.weighting.learner_floor_grid`), and writes the per-seed rows, the
floor and a JSON with the parameters, the hash of the code that made them and the time it took.

K = 64 is run on the first ``--k64-seeds`` seeds without the systematic error only: measured here
(2 cores), one K = 64 point (four W-GMM fits of 7 joints) costs about 120 s against 2 / 3 / 6 s for
K = 8 / 16 / 32, so the full 140-point grid at K = 64 would cost about 4.7 CPU-hours (2.3 h on 2
cores), beyond the 30-minute budget of ``make sweeps``.
"""

from __future__ import annotations

import argparse
import time

import pandas as pd

from repro import paths
from repro.experiments.weighting import learner_floor_grid, save_dataset, weighting_grid


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=20, help="number of seeds (0 .. n-1)")
    parser.add_argument("--severities", type=float, nargs="+", default=[0.0, 0.5, 1.0, 2.0])
    parser.add_argument("--ks", type=int, nargs="+", default=[8, 16, 32], help="GMM components K")
    parser.add_argument("--k64-seeds", type=int, default=4, help="seeds of the reduced K = 64 grid (0: none)")
    parser.add_argument("--out", default=str(paths.DATA / "sweeps"))
    args = parser.parse_args(argv)
    start = time.perf_counter()
    rows = weighting_grid(range(args.seeds), args.severities, n_components=args.ks)
    floor_ks = list(args.ks)
    if args.k64_seeds:
        k64 = weighting_grid(range(args.k64_seeds), args.severities, systematic=(False,), n_components=[64])
        rows = pd.concat([rows, k64[k64.method == "pipeline"]], ignore_index=True)
        floor_ks.append(64)
    floor = learner_floor_grid(range(args.seeds), args.ks)
    if args.k64_seeds:
        floor = pd.concat([floor, learner_floor_grid(range(args.k64_seeds), [64])], ignore_index=True)
    elapsed = time.perf_counter() - start
    params = dict(
        seeds=args.seeds,
        severities=args.severities,
        n_components=args.ks,
        k64_seeds=args.k64_seeds,
        floor_n_components=floor_ks,
        systematic=[False, True],
        elapsed_s=round(elapsed, 1),
    )
    path = save_dataset(rows, floor, params, args.out)
    print(f"weighting grid: {len(rows)} rows in {elapsed:.0f} s -> {path.parent}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
