"""Timing helpers shared by the benchmarks: best-of-N wall time and a uniform result row."""

from __future__ import annotations

import time
from collections.abc import Callable


def best_time(fn: Callable[[], object], *, repeat: int = 5, number: int = 1) -> float:
    """Best wall time of ``number`` calls of ``fn`` over ``repeat`` rounds, seconds per call."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def row(
    benchmark: str,
    ours_s: float,
    *,
    peer: str = "",
    peer_s: float | None = None,
    goal: str = "",
    met: bool | None = None,
    note: str = "",
) -> dict:
    """One benchmark row; ``ratio`` is peer time / our time (> 1: we are faster)."""
    return {
        "benchmark": benchmark,
        "ours": ours_s,
        "peer": peer,
        "peer_time": peer_s,
        "speedup_vs_peer": (peer_s / ours_s) if peer_s else None,
        "goal": goal,
        "met": met,
        "note": note,
    }
