"""What a recorded live session measured: latencies, samples dropped, CPU per module, overruns.

* End-to-end latency, EMG: for each EMG block, the first arbitration sample whose ``emg_t`` is
  the block's last EMG sample, minus that sample's timestamp (the EMG sample that closes the block:
  the block's earlier samples wait up to 33 ms more by design, "one every 50 samples", App. C).
  Skeleton: the first arbitration sample whose ``skeleton_t`` is the frame's timestamp, minus it.
  It includes the source publishing the sample (at its time), LSL transport, the module's
  processing, LSL again and the wait for the control period that takes it (the arbitration runs
  a period early when a metric arrives inside the period's window, else at its time).
* ``arrival``: the same up to the arbitration module's receipt of the metric sample (before the
  control-period wait), as the module measured it.
* Dropped samples: per source stream, samples the source sent minus those the recorder received,
  and EMG samples the fatigue module received against those sent.
* CPU share: each module's CPU time (all its threads, liblsl's included) over its running time.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._constraints import HasAttributes, validate_params
from repro.live.record import example_recording

__all__ = ["latency_table", "session_metrics"]

#: A recorded session (:class:`repro.live.record.LiveRecording`, or any object with its streams
#: and stats).
RECORDING = HasAttributes("streams", "stats", what="a LiveRecording", example=lambda: example_recording(1.0))


@validate_params({"recording": RECORDING})
def latency_table(recording) -> pd.DataFrame:
    """One row per metric sample that reached the FSM: ``stream`` (``emg`` / ``skeleton``),
    ``stamp`` (its LSL timestamp, s) and ``latency_ms``.

    Examples
    --------
    Without an arbitration stream (the source streams alone) nothing reached an FSM:

    >>> from repro.live.analysis import latency_table
    >>> from repro.live.record import example_recording, read_session
    >>> latency_table(example_recording(duration_s=1.0)).empty
    True
    >>> latency_table(read_session("build/live")).groupby("stream")["latency_ms"].median()  # doctest: +SKIP
    """
    arb = recording.streams.get("arbitration")
    rows = []
    if arb is None or not len(arb):
        return pd.DataFrame(columns=["stream", "stamp", "latency_ms"])
    t = arb["timestamp"].to_numpy(float)
    for stream, col in (("emg", "emg_t"), ("skeleton", "skeleton_t")):
        v = arb[col].to_numpy(float)
        new = np.isfinite(v) & np.r_[True, v[1:] != v[:-1]]
        rows.append(pd.DataFrame({"stream": stream, "stamp": v[new], "latency_ms": 1e3 * (t[new] - v[new])}))
    return pd.concat(rows, ignore_index=True)


def _quantiles(x) -> dict:
    x = np.asarray(x, dtype=float)
    if not x.size:
        return {"n": 0, "p50": np.nan, "p99": np.nan, "max": np.nan}
    p50, p99 = np.percentile(x, [50, 99])
    return {"n": int(x.size), "p50": float(p50), "p99": float(p99), "max": float(x.max())}


@validate_params({"recording": RECORDING})
def session_metrics(recording) -> dict:
    """Latency quantiles (ms), samples dropped, CPU share and overruns of a recorded session.

    Returns a dict with ``latency_emg_ms`` / ``latency_skeleton_ms`` (n, p50, p99, max),
    ``arrival_emg_ms`` / ``arrival_skeleton_ms`` (the arbitration module's own measurement),
    ``dropped`` (stream -> count), ``cpu_share`` (module -> fraction of one core),
    ``robot_overruns``, ``robot_periods``, ``arbitration_overruns``, ``source_gap_samples``,
    ``arbitration_early_periods`` (periods run early because a metric arrived),
    ``source_late_wakes`` (the synthetic source woke over 1 ms late) and ``realtime`` (module ->
    what :func:`repro.live.streams.realtime` did in it).

    Examples
    --------
    >>> from repro.live.analysis import session_metrics
    >>> from repro.live.record import example_recording, read_session
    >>> m = session_metrics(example_recording(duration_s=1.0))
    >>> m["latency_emg_ms"]["n"], m["dropped"], m["robot_periods"]
    (0, {}, 0)
    >>> session_metrics(read_session("build/live"))["latency_emg_ms"]["p99"] < 5.0  # doctest: +SKIP
    True
    """
    lat = latency_table(recording)
    stats = recording.stats
    out = {
        f"latency_{s}_ms": _quantiles(lat.loc[lat["stream"] == s, "latency_ms"]) for s in ("emg", "skeleton")
    }
    arb = stats.get("arbitration", {})
    out["arrival_emg_ms"] = arb.get("arrival_ms_f", {})
    out["arrival_skeleton_ms"] = arb.get("arrival_ms_m", {})
    sent = stats.get("source", {}).get("sent", {})
    dropped = {k: int(n - len(recording.streams[k])) for k, n in sent.items() if k in recording.streams}
    if "emg" in sent and "fatigue" in stats:
        dropped["emg_at_fatigue_module"] = int(sent["emg"] - stats["fatigue"].get("emg_samples", 0))
    out["dropped"] = dropped
    out["cpu_share"] = {name: float(s.get("cpu_share", np.nan)) for name, s in stats.items()}
    out["robot_overruns"] = int(stats.get("robot", {}).get("overruns", -1))
    out["robot_periods"] = int(stats.get("robot", {}).get("ticks", 0))
    out["arbitration_overruns"] = int(arb.get("overruns", -1))
    out["source_gap_samples"] = int(stats.get("source", {}).get("gap_samples", 0))
    out["arbitration_early_periods"] = int(arb.get("early_periods", 0))
    out["source_late_wakes"] = int(stats.get("source", {}).get("late_wakes", 0))
    out["realtime"] = {name: s.get("realtime", "") for name, s in stats.items()}
    return out
