"""``make bench``: run every ``benchmarks/bench_*.py`` and print one table.

Each module defines ``run() -> list[dict]`` returning rows made by ``_timing.row``.  Times are
seconds per call (best of several rounds); ``speedup_vs_peer`` is peer time / our time, measured in
the same run.  Usage: ``python benchmarks/run.py [NAME ...]`` (``NAME`` as in ``bench_NAME.py``).
"""

from __future__ import annotations

import importlib.util
import sys
import time
from pathlib import Path

import pandas as pd

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))


def _fmt_time(v):
    if v is None or v != v:
        return ""
    if v < 1e-3:
        return f"{v * 1e6:.2f} us"
    if v < 1:
        return f"{v * 1e3:.2f} ms"
    return f"{v:.2f} s"


def main(argv=None) -> int:
    names = argv if argv is not None else sys.argv[1:]
    files = sorted(HERE.glob("bench_*.py"))
    if names:
        files = [f for f in files if f.stem.removeprefix("bench_") in names]
    rows = []
    for path in files:
        spec = importlib.util.spec_from_file_location(path.stem, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        t0 = time.perf_counter()
        module_rows = module.run()
        print(f"[{path.stem}: {time.perf_counter() - t0:.1f} s]", file=sys.stderr, flush=True)
        rows += module_rows
    table = pd.DataFrame(rows)
    if table.empty:
        print("no benchmarks")
        return 0
    for col in ("ours", "peer_time"):
        table[col] = table[col].map(_fmt_time)
    table["speedup_vs_peer"] = table["speedup_vs_peer"].map(
        lambda v: "" if v is None or v != v else f"{v:.2f}x"
    )
    table["met"] = table["met"].map(lambda v: "" if v is None else ("yes" if v else "NO"))
    with pd.option_context("display.max_colwidth", 60, "display.width", 250):
        print(table.fillna("").to_string(index=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
