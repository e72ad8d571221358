"""Compute paper 2's loop and rest grids and store them in data/sweeps/ (``make sweeps``).

Fig. 11's loops over the activation threshold x effort factor (:func:`repro.experiments.fatigue_loops.loop_grid`,
the ideal force split with EMG noise), the same without noise (:func:`noise_free_grid`), and
Fig. 10's rest in the high pose over R (:func:`rest_grid`), through the parallel, cached sweep
runner (``$REPRO_JOBS`` workers); prints the time it took.
"""

from __future__ import annotations

import argparse
import time

from repro import paths
from repro.experiments import fatigue_loops as fl


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=20, help="number of seeds (0 .. n-1)")
    parser.add_argument("--out", default=str(paths.DATA / "sweeps"))
    args = parser.parse_args(argv)
    start = time.perf_counter()
    seeds = range(args.seeds)
    tables = dict(
        noise_free=fl.noise_free_grid(),
        rest=fl.rest_grid(seeds, fl.REST_RATES),
        loops=fl.loop_grid(seeds, fl.LOOP_THRESHOLDS, fl.LOOP_FACTORS),
    )
    elapsed = time.perf_counter() - start
    params = dict(
        seeds=args.seeds,
        thresholds=list(fl.LOOP_THRESHOLDS),
        factors=list(fl.LOOP_FACTORS),
        rates=list(fl.REST_RATES),
        duration_s=fl.LOOP_DURATION_S,
        elapsed_s=round(elapsed, 1),
    )
    path = fl.save_loops(tables, params, args.out)
    print(
        f"loop grids: {', '.join(f'{k} {len(v)} rows' for k, v in tables.items())} in {elapsed:.0f} s -> {path.parent}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
