"""The offline chain on a recorded live session (``repro replay DIR``), and how it compares.

From the recorded raw streams alone (``repro-emg``, ``repro-skeleton``) the chain is run again:
EMG in the same 50-sample blocks through :class:`repro.fatigue.chain.EmgFatigueChain`, skeleton
frames through the streaming manipulability estimator, and the FSM
(:class:`repro.arbitration.Arbiter`) at the recorded 200 Hz control periods.  Two timings:

* ``a_replay``: each control period is given the metric samples that the live arbitration module
  used in that period (the ``emg_t`` / ``skeleton_t`` channels name them; ``m_measured`` /
  ``f_measured`` say whether it had one).  With no sample lost on the way, this is a(t) number for
  number: it checks that the processes computed what the offline chain computes.
* ``a_offline``: the ideal timing of an offline run: a metric sample counts from its own timestamp
  (zero latency), and a metric is "not measured" when its last sample is older than ``stale_s``;
  only the samples the live modules produced count (a module that was down produced none).
  It differs from the live a(t) by timing alone: a metric sample reaches the FSM one control
  period later when its latency (a few ms) carries it past a period boundary, which shifts a state
  change by one period (5 ms) and the sigmoid after it; the summary reports by how much.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro._constraints import DURATION_S, Instance, validate_params
from repro.live.record import LiveRecording, example_recording, read_session

__all__ = ["ReplayResult", "replay"]


@dataclass(frozen=True)
class ReplayResult:
    """``control`` (per control period: ``t`` s from the first period, ``timestamp``, ``a_live``,
    ``a_replay``, ``a_offline``, ``state_live`` / ``state_replay`` / ``state_offline`` (codes of
    :data:`repro.live.streams.STATE_NAMES`)); ``fatigue`` (per EMG block: ``timestamp``, ``f``,
    ``activation``, and ``f_live`` when recorded); ``manipulability`` (per frame: ``timestamp``,
    ``m``, ``m_live``); ``summary`` (dict of the comparisons).

    Examples
    --------
    >>> from repro.live.record import example_recording
    >>> from repro.live.replay import replay
    >>> result = replay(example_recording(duration_s=1.0))
    >>> list(result.control.columns)
    ['t', 'timestamp', 'a_offline', 'state_offline']
    >>> len(result.fatigue), len(result.manipulability)
    (30, 30)
    """

    control: pd.DataFrame
    fatigue: pd.DataFrame
    manipulability: pd.DataFrame
    summary: dict


def _starts(stamps: np.ndarray, live, per: int) -> list:
    """Indices (into the raw stream with timestamps ``stamps``) where a live module instance
    started: from each output's ``n`` (outputs of this instance so far), ``per`` raw samples each.
    A restarted module starts from rest; outputs the recorder missed change nothing."""
    if live is None or not len(live) or "n" not in live:
        return [0]
    index = {t: i for i, t in enumerate(stamps)}
    starts = set()
    for t, n in zip(live["timestamp"].to_numpy(float), live["n"].to_numpy(float)):
        if t in index:
            starts.add(index[t] - per * int(n) + 1)
    return sorted(starts) or [0]


def _fatigue(rec, fat: dict) -> pd.DataFrame:
    """f per 50-sample block, with a fresh chain where a live fatigue module (re)started."""
    from repro.fatigue.chain import EmgFatigueChain  # noqa: PLC0415

    emg = rec.streams.get("emg")
    if emg is None or not len(emg) or fat.get("mvc") is None:
        return pd.DataFrame(columns=["timestamp", "f", "activation"])
    x, ts, n = emg["emg"].to_numpy(float), emg["timestamp"].to_numpy(float), 50
    starts = _starts(ts, rec.streams.get("fatigue"), n)
    threshold = fat.get("activation_threshold", fat.get("threshold", 0.05))  # "threshold": older recordings
    rows = []
    for lo, hi in zip(starts, [*starts[1:], len(x)]):
        chain = EmgFatigueChain(1500.0, fat["mvc"], fat["t_end_s"], fat.get("recovery_rate", 0.1), threshold)
        for b in range((hi - lo) // n):
            out = chain.process(x[lo + b * n : lo + (b + 1) * n])
            rows.append((ts[lo + (b + 1) * n - 1], float(out.fatigue[-1]), float(out.activation[-1])))
    return pd.DataFrame(rows, columns=["timestamp", "f", "activation"])


def _manipulability(rec) -> pd.DataFrame:
    """m per frame, with a fresh estimator where a live manipulability module (re)started."""
    from repro.live.modules import ManipulabilityModule  # noqa: PLC0415

    sk = rec.streams.get("skeleton")
    if sk is None or not len(sk):
        return pd.DataFrame(columns=["timestamp", "m"])
    stamps, frames = sk["timestamp"].to_numpy(float), sk.drop(columns="timestamp").to_numpy(float)
    starts = set(_starts(stamps, rec.streams.get("manipulability"), 1))
    m = []
    for i, frame in enumerate(frames):
        if i in starts or i == 0:
            module = ManipulabilityModule({"session": "replay"})  # its estimator only: no stream
        m.append(module.process(frame)[0])
    return pd.DataFrame({"timestamp": stamps, "m": m})


def _as_live(arb: pd.DataFrame, table: pd.DataFrame, stamp_col: str, flag_col: str, value: str) -> list:
    """The metric value each live control period used (None: not measured)."""
    lookup = dict(zip(table["timestamp"].to_numpy(float), table[value].to_numpy(float)))
    out = []
    for t, ok in zip(arb[stamp_col].to_numpy(float), arb[flag_col].to_numpy(float)):
        v = lookup.get(t, math.nan) if ok else math.nan
        out.append(None if math.isnan(v) else v)
    return out


def _published(table: pd.DataFrame, rec, key: str) -> pd.DataFrame:
    """The rows of ``table`` whose sample the live module also produced (all without a live
    stream): a module that was down produced nothing, which is a fault, not a timing effect."""
    live = rec.streams.get(key)
    if live is None or not len(live) or not len(table):
        return table
    return table[table["timestamp"].isin(live["timestamp"])]


def _ideal(ticks: np.ndarray, table: pd.DataFrame, value: str, stale_s: float) -> list:
    """The metric in effect at each tick under zero latency (None: none yet, stale or NaN)."""
    if not len(table):
        return [None] * len(ticks)
    stamps, values = table["timestamp"].to_numpy(float), table[value].to_numpy(float)
    idx = np.searchsorted(stamps, ticks, side="right") - 1
    out = []
    for t, i in zip(ticks, idx):
        ok = i >= 0 and t - stamps[i] <= stale_s and not math.isnan(values[i])
        out.append(float(values[i]) if ok else None)
    return out


def _run_fsm(m_seq, f_seq, arbiter: dict) -> tuple[np.ndarray, np.ndarray]:
    from repro.arbitration import Arbiter  # noqa: PLC0415
    from repro.live.streams import STATE_NAMES  # noqa: PLC0415

    arb = Arbiter(rate_hz=200.0, **arbiter)
    code = {name: i for i, name in enumerate(STATE_NAMES)}
    a, s = np.empty(len(m_seq)), np.empty(len(m_seq))
    for i, (m, f) in enumerate(zip(m_seq, f_seq)):
        a[i] = arb.step(m, f)
        s[i] = code[arb.state]
    return a, s


def _state_lag_s(t: np.ndarray, live: np.ndarray, other: np.ndarray) -> float:
    """Longest stretch of consecutive control periods in which the two FSM states differ, s: a
    state change that happens a few periods later in one run than in the other shows as such a
    stretch, a state one run has and the other not as a long one."""
    differs = np.r_[False, live != other, False]
    edges = np.flatnonzero(np.diff(differs.astype(np.int8)))
    if not edges.size:
        return 0.0
    starts, ends = edges[::2], edges[1::2]  # [start, end) of each stretch
    period = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    return float((ends - starts).max()) * period


@validate_params(
    {
        "recording": Instance(str, os.PathLike, LiveRecording, example=lambda: example_recording(1.0)),
        "stale_s": [DURATION_S, None],
    }
)
def replay(recording, stale_s: float | None = None) -> ReplayResult:
    """Run the offline chain on a recorded session and compare it with the live one.

    Parameters
    ----------
    recording : a folder written by ``--record`` or a :class:`repro.live.record.LiveRecording`.
    stale_s : the "not measured" age of the ideal timing, s (default: the session's).

    Returns
    -------
    ReplayResult
        a(t) per control period (live, replayed, ideal offline timing), f per EMG block, m per
        frame, and their comparison (``summary``).

    Examples
    --------
    A recording of the source streams alone (no module ran) gets the ideal offline timing only:

    >>> from repro.live.record import example_recording
    >>> from repro.live.replay import replay
    >>> result = replay(example_recording(duration_s=1.0))
    >>> result.summary
    {'n_periods': 200, 'fatigue_blocks': 30, 'skeleton_frames': 30}
    >>> float(result.fatigue["f"].iloc[-1]) > 0  # 1 s at 0.3 MVC
    True

    A live session's recording replays to the live a(t) exactly:

    >>> replay("build/live").summary["max_abs_a_replay"]  # doctest: +SKIP
    0.0
    """
    rec = recording if isinstance(recording, LiveRecording) else read_session(recording)
    cfg = rec.config
    fat, arbiter = cfg.get("fatigue", {}), cfg.get("arbiter", {})
    stale = float(cfg.get("stale_s", 0.5) if stale_s is None else stale_s)
    fatigue, manip = _fatigue(rec, fat), _manipulability(rec)
    arb = rec.streams.get("arbitration")
    if arb is not None and len(arb):
        ticks = arb["timestamp"].to_numpy(float)
    else:
        first = min(
            float(d["timestamp"].iloc[0])
            for k, d in rec.streams.items()
            if k in ("emg", "skeleton") and len(d)
        )
        last = max(
            float(d["timestamp"].iloc[-1])
            for k, d in rec.streams.items()
            if k in ("emg", "skeleton") and len(d)
        )
        ticks, arb = first + np.arange(int((last - first) * 200.0) + 1) / 200.0, None
    use_m, use_f = fat.get("use_manipulability", True), fat.get("use_fatigue", True)
    m_ideal = (
        _ideal(ticks, _published(manip, rec, "manipulability"), "m", stale) if use_m else [None] * len(ticks)
    )
    f_ideal = _ideal(ticks, _published(fatigue, rec, "fatigue"), "f", stale) if use_f else [None] * len(ticks)
    a_off, s_off = _run_fsm(m_ideal, f_ideal, arbiter)
    control = pd.DataFrame(
        {"t": ticks - ticks[0], "timestamp": ticks, "a_offline": a_off, "state_offline": s_off}
    )
    summary = {"n_periods": len(ticks), "fatigue_blocks": len(fatigue), "skeleton_frames": len(manip)}
    if arb is not None:
        m_live = _as_live(arb, manip, "skeleton_t", "m_measured", "m")
        f_live = _as_live(arb, fatigue, "emg_t", "f_measured", "f")
        a_rep, s_rep = _run_fsm(m_live, f_live, arbiter)
        control = control.assign(a_live=arb["a"].to_numpy(float), state_live=arb["state"].to_numpy(float))
        control = control.assign(a_replay=a_rep, state_replay=s_rep)
        summary.update(_compare(control, rec, fatigue, manip))
    return ReplayResult(control, fatigue, manip, summary)


def _compare(control: pd.DataFrame, rec, fatigue: pd.DataFrame, manip: pd.DataFrame) -> dict:
    a_live, t = control["a_live"].to_numpy(), control["t"].to_numpy()
    out = {
        "max_abs_a_replay": float(np.max(np.abs(a_live - control["a_replay"]))),
        "max_abs_a_offline": float(np.max(np.abs(a_live - control["a_offline"]))),
        "mean_abs_a_offline": float(np.mean(np.abs(a_live - control["a_offline"]))),
        "state_differs_offline": float(np.mean(control["state_live"] != control["state_offline"])),
        "state_lag_offline_s": _state_lag_s(
            t, control["state_live"].to_numpy(), control["state_offline"].to_numpy()
        ),
    }
    for key, table, col in (("fatigue", fatigue, "f"), ("manipulability", manip, "m")):
        live = rec.streams.get(key)
        if live is None or not len(live) or not len(table):
            continue
        merged = table.merge(live[["timestamp", col]], on="timestamp", suffixes=("", "_live"))
        diff = np.abs(merged[col] - merged[f"{col}_live"]).to_numpy()
        both_nan = merged[col].isna() & merged[f"{col}_live"].isna()
        out[f"max_abs_{col}"] = float(np.nanmax(np.where(both_nan, 0.0, diff))) if len(diff) else math.nan
        out[f"{col}_matched"] = int(len(merged))
        out[f"{col}_live_samples"] = int(len(live))
    return out
