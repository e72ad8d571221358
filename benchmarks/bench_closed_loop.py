"""Real-time factor of paper 2's full closed loop, with a breakdown per step of the loop.

One run of the multi-metric experiment (240 s simulated: EMG 1500 Hz, skeleton 30 Hz, FSM and
impedance control 200 Hz, PyBullet physics 1200 Hz, simulated person).  The "peer" is real time:
``speedup_vs_peer`` = simulated seconds / wall seconds = the real-time factor (goal >= 10x, i.e. the
4-minute experiment in <= 24 s).  The breakdown rows give the wall seconds of each part of the loop.
"""

from __future__ import annotations

from _timing import row

from repro.experiments.closed_loop import experiment, run_experiment

PARTS = {
    "precompute": "skeleton stream + manipulability chain + EMG carrier (vectorised, up front)",
    "physics": "IiwaScene.advance (torques + push + stepSimulation x6), contact forces",
    "control": "impedance law: FK, Jacobian, inverse dynamics, null space",
    "person": "simulated person (delayed first-order force, activation)",
    "arbitration": "FSM step",
    "emg_chain": "sensing: EMG block -> EmgFatigueChain (envelope, fatigue), reading m (30 Hz)",
    "logging": "writing the 200 Hz log",
}


def run() -> list[dict]:
    config = experiment("multi_metric")
    result = run_experiment(config, seed=0)
    total = result.timing["total"]
    rtf = result.real_time_factor
    rows = [
        row(
            f"closed loop multi_metric {config.duration_s:g} s (wall)",
            total,
            peer="real time",
            peer_s=config.duration_s,
            goal=">= 10x real time (<= 24 s)",
            met=rtf >= 10.0,
            note=f"real-time factor {rtf:.1f}x; physics {config.physics_hz:g} Hz, control {config.control_hz:g} Hz",
        )
    ]
    accounted = 0.0
    for part, what in PARTS.items():
        secs = result.timing.get(part, 0.0)
        accounted += secs
        rows.append(row(f"  {part}", secs, note=f"{100 * secs / total:.0f} % - {what}"))
    rows.append(
        row(
            "  loop overhead (rest)",
            max(total - accounted, 0.0),
            note=f"{100 * max(total - accounted, 0.0) / total:.0f} % - Python loop, scene set-up",
        )
    )
    return rows
