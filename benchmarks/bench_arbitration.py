"""Arbitration FSM: per-step cost against the 5 ms budget of a 200 Hz loop, and a 4-minute run.

No peer library implements this FSM; the reference is the real-time budget itself.
"""

from __future__ import annotations

import numpy as np
from _timing import best_time, row

from repro.arbitration import Arbiter, simulate

RATE = 200.0


def run() -> list[dict]:
    rng = np.random.default_rng(0)
    n = int(4 * 60 * RATE)  # a 4-minute experiment
    m = np.clip(0.5 + 0.4 * np.sin(np.arange(n) / 900.0) + rng.normal(0, 0.02, n), 0, 1)
    f = np.clip(np.linspace(0, 1, n) + rng.normal(0, 0.02, n), 0, 1)
    ms, fs = m.tolist(), f.tolist()

    def stepping():
        arb = Arbiter(rate_hz=RATE)
        step = arb.step
        for mm, ff in zip(ms, fs):
            step(mm, ff)

    per_step = best_time(stepping, repeat=3) / n
    whole = best_time(lambda: simulate(m, f, rate_hz=RATE), repeat=5)
    budget = 1.0 / RATE
    return [
        row(
            "Arbiter.step, per step (200 Hz budget 5 ms)",
            per_step,
            peer="real-time budget",
            peer_s=budget,
            goal="<= 20 us (>= 250x real time)",
            met=per_step <= 20e-6,
            note=f"{budget / per_step:.0f}x real time",
        ),
        row(
            "simulate, 4-minute run (48000 steps)",
            whole,
            peer="real time (240 s)",
            peer_s=240.0,
            goal="<= 50 ms",
            met=whole <= 0.05,
        ),
    ]
