"""The live system end to end (paper 2 online, repro.live): latency, drops, CPU, robot overruns.

A synthetic session at the paper's rates (EMG 1500 Hz, skeleton 30 Hz, FSM and robot 200 Hz,
physics 1200 Hz), 600 s by default (the issue's 10 minutes; ``REPRO_LIVE_BENCH_S`` for `make
bench`, ``--duration`` when run as a script), in a network namespace of its own where ``unshare
-n`` is allowed (else on the host, machine-scoped), with the source and the four modules at
``SCHED_FIFO`` priority 50 where the kernel allows it (``REPRO_LIVE_BENCH_RT=none`` / ``--realtime
none``: normal priority).  Rows: latency from an EMG sample's / a skeleton frame's timestamp to
the arbitration value that includes it (p50, p99, max; goal p99 < 5 ms, one 200 Hz period; also
per minute of the session), samples dropped (goal 0) and the EMG samples the source skipped after
a stall (it never sends a stall's backlog in a burst), CPU share of each module, control periods
overrun.

``python benchmarks/bench_live.py [--duration S] [--realtime PRIO|none] [--output JSON]`` runs one
session and prints (or stores, with the machine, date and load) what it measured;
``data/bench/live.json`` is such a run, cited by docs/live.md.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from datetime import UTC, datetime
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import cpu_ticks, row, steal_share

SCRIPT = """
import json, sys
from repro.live.analysis import latency_table, session_metrics
from repro.live.session import LiveConfig, run_session
rt = None if sys.argv[3] == "none" else int(sys.argv[3])
r = run_session(LiveConfig(duration_s=float(sys.argv[1]), record_dir=sys.argv[2], realtime=rt))
m = session_metrics(r.recording)
lat = latency_table(r.recording)
lat["minute"] = ((lat["stamp"] - lat["stamp"].min()) // 60).astype(int)
q = lat.groupby(["minute", "stream"])["latency_ms"].quantile([0.5, 0.99]).unstack()
m["latency_by_minute_ms"] = [
    {"minute": int(k[0]), "stream": k[1], "p50": float(v[0.5]), "p99": float(v[0.99])} for k, v in q.iterrows()
]
print(json.dumps(m))
"""


def _load() -> dict:
    one, five, fifteen = os.getloadavg()
    return {"loadavg_1_5_15": [one, five, fifteen], "cpus": os.cpu_count()}


def measure(duration_s: float, realtime: int | None = 50) -> dict:
    """session_metrics of a synthetic live session of ``duration_s`` s, with the machine, the
    date, the load average before and after, and each module's real-time setup."""
    from repro.live.session import netns_command

    with tempfile.TemporaryDirectory(prefix="repro-bench-live-") as tmp:
        cmd = [sys.executable, "-c", SCRIPT, str(duration_s), str(Path(tmp) / "rec"), str(realtime or "none")]
        probe = subprocess.run(netns_command(["true"]), capture_output=True)
        if probe.returncode == 0:
            cmd = netns_command(cmd)
        before, t0, ticks = _load(), time.time(), cpu_ticks()
        out = subprocess.run(cmd, capture_output=True, text=True, check=True, timeout=duration_s + 300)
        steal = steal_share(ticks, cpu_ticks())
    m = json.loads(out.stdout.strip().splitlines()[-1])
    m["session"] = {
        "duration_s": duration_s,
        "netns": probe.returncode == 0,
        "realtime_priority": realtime,
        "date_utc": datetime.fromtimestamp(t0, UTC).isoformat(timespec="seconds"),
        "machine": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "python": platform.python_version(),
        "load_before": before,
        "load_after": _load(),
        # the share of the CPU time the virtual machine's host took for other guests while the
        # session ran: our processes' latency includes the waits it caused
        "host_steal_share": steal,
    }
    return m


def rows_of(m: dict) -> list[dict]:
    """The bench table's rows for one measured session."""
    s = m["session"]
    where = f"over {s['duration_s']:g} s, FIFO {s['realtime_priority'] or 'off'}"
    if "host_steal_share" in s:
        where += f", host steal {100 * s['host_steal_share']:.0f} %"
    rows = []
    for key, label in (("latency_emg_ms", "EMG sample"), ("latency_skeleton_ms", "skeleton frame")):
        q = m[key]
        rows.append(
            row(
                f"live: {label} -> a(t) latency, p99",
                q["p99"] / 1e3,
                goal="p99 < 5 ms",
                met=q["p99"] < 5.0,
                note=f"p50 {q['p50']:.2f} ms, max {q['max']:.2f} ms, n={q['n']} {where}",
            )
        )
    dropped = sum(m["dropped"].values())
    note = f"{json.dumps(m['dropped'])}; skipped by the source after stalls: {m['source_gap_samples']} EMG"
    rows.append(row("live: samples dropped", float("nan"), goal="0", met=dropped == 0, note=note))
    cpu = ", ".join(f"{k} {100 * v:.1f} %" for k, v in sorted(m["cpu_share"].items()))
    rows.append(row("live: CPU share per module", float("nan"), note=cpu))
    share = m["robot_overruns"] / max(m["robot_periods"], 1)
    rows.append(
        row(
            "live: robot control periods overrun",
            float("nan"),
            goal="0",
            met=m["robot_overruns"] == 0,
            note=f"{m['robot_overruns']} of {m['robot_periods']} ({100 * share:.2f} %); "
            f"FSM {m['arbitration_overruns']}",
        )
    )
    return rows


def _priority(text: str) -> int | None:
    return None if text == "none" else int(text)


def run() -> list[dict]:
    duration = float(os.environ.get("REPRO_LIVE_BENCH_S", "600"))
    return rows_of(measure(duration, _priority(os.environ.get("REPRO_LIVE_BENCH_RT", "50"))))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=600.0, help="seconds (default 600, 10 minutes)")
    p.add_argument("--realtime", type=_priority, default=50, help="SCHED_FIFO priority or none")
    p.add_argument("--output", default=None, help="store the measurement as JSON (data/bench/live.json)")
    args = p.parse_args(argv)
    m = measure(args.duration, args.realtime)
    text = json.dumps(m, indent=1, sort_keys=True) + "\n"
    if args.output:
        Path(args.output).write_text(text)
    for r in rows_of(m):
        print(f"{r['benchmark']}: {r['note']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
