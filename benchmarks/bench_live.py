"""The live system end to end (paper 2 online, repro.live): latency, drops, CPU, robot overruns.

A synthetic session at the paper's rates (EMG 1500 Hz, skeleton 30 Hz, FSM and robot 200 Hz,
physics 1200 Hz) for ``REPRO_LIVE_BENCH_S`` seconds (default 600 s, the issue's 10 minutes; `make
bench` runs it), in a network namespace of its own where ``unshare -n`` is allowed (else on the
host, machine-scoped).  Rows: latency from an EMG sample's / a skeleton frame's timestamp to the
arbitration value that includes it (p50, p99, max; goal p99 < 5 ms, one 200 Hz period), samples
dropped (goal 0), CPU share of each module, robot control periods overrun.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from _timing import row

SCRIPT = """
import json, sys
from repro.live.analysis import session_metrics
from repro.live.session import LiveConfig, run_session
r = run_session(LiveConfig(duration_s=float(sys.argv[1]), record_dir=sys.argv[2]))
print(json.dumps(session_metrics(r.recording)))
"""


def measure(duration_s: float) -> dict:
    """session_metrics of a synthetic live session of ``duration_s`` seconds."""
    from repro.live.session import netns_command

    with tempfile.TemporaryDirectory(prefix="repro-bench-live-") as tmp:
        cmd = [sys.executable, "-c", SCRIPT, str(duration_s), str(Path(tmp) / "rec")]
        probe = subprocess.run(netns_command(["true"]), capture_output=True)
        if probe.returncode == 0:
            cmd = netns_command(cmd)
        out = subprocess.run(cmd, capture_output=True, text=True, check=True, timeout=duration_s + 300)
    return json.loads(out.stdout.strip().splitlines()[-1])


def run() -> list[dict]:
    duration = float(os.environ.get("REPRO_LIVE_BENCH_S", "600"))
    m = measure(duration)
    rows = []
    for key, label in (("latency_emg_ms", "EMG sample"), ("latency_skeleton_ms", "skeleton frame")):
        q = m[key]
        rows.append(
            row(
                f"live: {label} -> a(t) latency, p99",
                q["p99"] / 1e3,
                goal="p99 < 5 ms",
                met=q["p99"] < 5.0,
                note=f"p50 {q['p50']:.2f} ms, max {q['max']:.2f} ms, n={q['n']} over {duration:g} s",
            )
        )
    dropped = sum(m["dropped"].values())
    rows.append(
        row("live: samples dropped", float("nan"), goal="0", met=dropped == 0, note=json.dumps(m["dropped"]))
    )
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
