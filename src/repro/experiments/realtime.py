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
    """Time :func:`repro.emg.aie_aif` on seeded sEMG-like noise, best of ``repeats``.

    Parameters
    ----------
    seconds : float, default 60.0
        Signal length, s.
    fs : float, default 200.0
        Sampling rate, Hz (the MYO's).
    channels : int, default 8
        Number of channels.
    repeats : int, default 5
        Timed repetitions; the fastest counts.

    Returns
    -------
    dict
        ``signal_s``, ``compute_s`` (s), ``real_time_factor`` (signal s per compute s), ``fs``,
        ``channels``.

    Examples
    --------
    >>> r = time_feature_chain(seconds=4.0, repeats=1)
    >>> sorted(r)
    ['channels', 'compute_s', 'fs', 'real_time_factor', 'signal_s']
    >>> bool(r["real_time_factor"] > 1)
    True
    """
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
    """Write a :func:`time_feature_chain` result with the machine's description to ``path`` (JSON).

    Parameters
    ----------
    result : dict
        A :func:`time_feature_chain` result.
    path : str or pathlib.Path, default :data:`STORED`
        The JSON file to write (its folder is created).

    Returns
    -------
    pathlib.Path
        ``path``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "realtime.json"
    >>> r = time_feature_chain(seconds=2.0, repeats=1)
    >>> sorted(load_timing(store_timing(r, out)))
    ['channels', 'compute_s', 'fs', 'machine', 'processor', 'real_time_factor', 'signal_s']
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    meta = dict(result, machine=platform.platform(), processor=platform.processor() or platform.machine())
    path.write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    return path


@validate_params({"path": PATH})
def load_timing(path=STORED) -> dict:
    """The stored measurement of ``tools/realtime.py``.

    Parameters
    ----------
    path : str or pathlib.Path, default :data:`STORED`
        The JSON file :func:`store_timing` wrote.

    Returns
    -------
    dict
        As :func:`store_timing` wrote it.

    Raises
    ------
    ValueError
        When ``path`` does not exist (``tools/realtime.py`` has not run).

    Examples
    --------
    >>> sorted(load_timing())[:3]
    ['channels', 'compute_s', 'fs']
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path} is missing: run python tools/realtime.py")
    return json.loads(path.read_text())


@validate_params({"timing": _TIMING})
def realtime_claim(timing: dict):
    """The ``measured`` row: the stored real-time factor of the sEMG chain against 1.

    Parameters
    ----------
    timing : dict
        A stored measurement (:func:`load_timing`).

    Returns
    -------
    Claim
        Paper 1, Sec. 1; tolerance ``> 1``.

    Examples
    --------
    >>> c = realtime_claim(load_timing())
    >>> c.kind, c.tolerance, c.status
    ('measured', '> 1', 'holds')
    """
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
