"""Shared helpers of the synthetic human: named random streams and name normalisation."""

from __future__ import annotations

import zlib

import numpy as np

from repro._checks import as_int


def _rng(seed, *stream) -> np.random.Generator:
    seed = as_int(seed, "seed", minimum=0)
    key = [zlib.crc32(str(s).encode()) for s in stream]
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=key))


def _key(name: str) -> str:
    if not isinstance(name, str):
        raise TypeError(f"name must be a string, got {type(name).__name__}")
    return name.strip().lower().replace(" ", "_").replace("-", "_")
