"""Paper 1's "the computational costs required for fatigue scrutiny are manageable in real time"
(Sec. 1), measured: the sEMG chain (subbands, energy separation, AIE/AIF per 2 s window) on a
MYO-sized session, timed by ``tools/realtime.py`` and stored in ``data/bench/realtime.json`` (a
number of the machine that wrote it; figures read the stored file so that they stay reproducible).
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np

from repro import limits, paths
from repro._checks import as_int, as_positive_float, check_count
from repro._constraints import DURATION_S, PATH, RATE_HZ, Instance, Interval, validate_params
from repro.emg import aie_aif

__all__ = ["STORED", "time_feature_chain", "store_timing", "load_timing", "realtime_claim"]

#: Where ``tools/realtime.py`` stores its measurement.
STORED = paths.DATA / "bench" / "realtime.json"


@validate_params(
    {
        "seconds": DURATION_S,
        "fs": RATE_HZ,
        "channels": Interval(int, 1, limits.MAX_CHANNELS),
        "repeats": Interval(int, 1, limits.MAX_TRIALS),
    }
)
def time_feature_chain(
    *, seconds: float = 60.0, fs: float = 200.0, channels: int = 8, repeats: int = 5
) -> dict:
    """Time :func:`repro.emg.aie_aif` on ``seconds`` of ``channels``-channel sEMG at ``fs`` Hz
    (seeded noise shaped like sEMG), best of ``repeats``; returns the signal and compute seconds
    and their ratio (``real_time_factor``: signal seconds per compute second)."""
    seconds = as_positive_float(seconds, "seconds")
    fs = as_positive_float(fs, "fs")
    channels, repeats = as_int(channels, "channels", minimum=1), as_int(repeats, "repeats", minimum=1)
    n = int(round(seconds * fs))
    check_count(n * channels, f"seconds={seconds:g} at fs={fs:g} Hz x channels={channels}")
    x = np.random.default_rng(0).standard_normal((n, channels)) * 25.0
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        aie_aif(x, fs, window_s=2.0)
        best = min(best, time.perf_counter() - t0)
    return dict(signal_s=seconds, compute_s=best, real_time_factor=seconds / best, fs=fs, channels=channels)


def _example_timing() -> dict:
    return dict(
        signal_s=60.0, compute_s=0.5, real_time_factor=120.0, fs=200.0, channels=8, processor="x86_64"
    )


_TIMING = Instance(dict, example=_example_timing)


@validate_params({"result": _TIMING, "path": PATH})
def store_timing(result: dict, path=STORED) -> Path:
    """Write ``result`` with the machine's description to ``path`` (JSON)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    meta = dict(result, machine=platform.platform(), processor=platform.processor() or platform.machine())
    path.write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    return path


@validate_params({"path": PATH})
def load_timing(path=STORED) -> dict:
    """The stored measurement (raises ``ValueError`` when ``tools/realtime.py`` has not written it)."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path} is missing: run python tools/realtime.py")
    return json.loads(path.read_text())


@validate_params({"timing": _TIMING})
def realtime_claim(timing: dict):
    """The ``measured`` row: the stored real-time factor of the sEMG chain against 1."""
    from repro.experiments.claims import Claim  # noqa: PLC0415 (same layer)

    return Claim(
        "fatigue_learning",
        "Sec. 1",
        f"real-time factor of the sEMG chain (AIE/AIF, {int(timing['channels'])} channels at {timing['fs']:g} Hz,"
        f" 2 s windows), signal s per compute s, stored in data/bench/realtime.json ({timing['processor']})",
        "the computational costs required for fatigue scrutiny are manageable in real time",
        float(timing["real_time_factor"]),
        "> 1",
        "measured",
        "could fail: energy separation of three subbands per channel could cost more than the signal lasts",
        "paper: 'the computational costs required for fatigue scrutiny are manageable in real time'",
    )
