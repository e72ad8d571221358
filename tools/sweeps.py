"""Compute paper 1's weighting-sensitivity grid and store it in data/sweeps/ (``make sweeps``).

Runs :func:`repro.experiments.weighting.weighting_grid` through the parallel, cached sweep runner
(``$REPRO_JOBS`` workers), the GMR floor per K, and writes the per-seed rows, the floor and a JSON
with the parameters and the hash of the code that made them; prints the time it took.
"""

from __future__ import annotations

import argparse
import time

from repro import paths
from repro.experiments.weighting import KS, gmr_floor_by_k, save_dataset, weighting_grid


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=20, help="number of seeds (0 .. n-1)")
    parser.add_argument("--severities", type=float, nargs="+", default=[0.0, 0.5, 1.0, 2.0])
    # K = 32 and 64 cost 2.6 s and 23 s per fit (7 joints) against 0.7 s and 1.3 s for 8 and 16:
    # the whole grid with them would take hours on 2 cores, so by default they are in the GMR floor
    # only (and the no-model average is the many-components limit).
    parser.add_argument("--ks", type=int, nargs="+", default=[8, 16], help="GMM components K")
    parser.add_argument("--out", default=str(paths.DATA / "sweeps"))
    args = parser.parse_args(argv)
    start = time.perf_counter()
    rows = weighting_grid(range(args.seeds), args.severities, n_components=args.ks)
    floor = gmr_floor_by_k(KS)
    elapsed = time.perf_counter() - start
    params = dict(
        seeds=args.seeds,
        severities=args.severities,
        n_components=args.ks,
        floor_n_components=list(KS),
        systematic=[False, True],
        elapsed_s=round(elapsed, 1),
    )
    path = save_dataset(rows, floor, params, args.out)
    print(f"weighting grid: {len(rows)} rows in {elapsed:.0f} s -> {path.parent}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
