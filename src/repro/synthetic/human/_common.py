"""Shared helpers of the synthetic human: named random streams and name normalisation."""

from __future__ import annotations

import zlib

import numpy as np

from repro import limits
from repro._checks import as_int
from repro._constraints import Interval

#: An MVC, mV (the presets have 0.09-0.25 mV; far beyond, the EMG overflows what the envelope takes).
MVC_MV = Interval(float, 0.0, 1000.0, closed="right")
#: A count of contractions or takes of one session.
TRIALS = Interval(int, 1, limits.MAX_TRIALS)


def _rng(seed, *stream) -> np.random.Generator:
    seed = as_int(seed, "seed", minimum=0)
    key = [zlib.crc32(str(s).encode()) for s in stream]
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=key))


def _key(name: str) -> str:
    if not isinstance(name, str):
        raise TypeError(f"name must be a string, got {type(name).__name__}")
    return name.strip().lower().replace(" ", "_").replace("-", "_")
