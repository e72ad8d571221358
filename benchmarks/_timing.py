"""Timing helpers shared by the benchmarks: best-of-N wall time and a uniform result row."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path


def best_time(fn: Callable[[], object], *, repeat: int = 5, number: int = 1) -> float:
    """Best wall time of ``number`` calls of ``fn`` over ``repeat`` rounds, seconds per call."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def cpu_ticks() -> tuple[int, int]:
    """(all, steal) CPU ticks of the machine so far (``/proc/stat``; (0, 0) where there is none).

    On a virtual machine the host may run other guests on our cores ("steal"): a timing taken
    while it does is slower for reasons of the host, so the rows whose goal is absolute say how
    much was stolen while they ran (:func:`steal_share`)."""
    try:
        fields = Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]
    except OSError:
        return 0, 0
    ticks = [int(v) for v in fields[:8]]
    return sum(ticks), ticks[7] if len(ticks) > 7 else 0


def steal_share(before: tuple[int, int], after: tuple[int, int]) -> float:
    """Share of the CPU time between two :func:`cpu_ticks` readings the host took, in [0, 1]."""
    total = after[0] - before[0]
    return (after[1] - before[1]) / total if total > 0 else 0.0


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
