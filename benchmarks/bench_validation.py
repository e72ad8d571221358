"""What checking the declared parameters costs (issue 22): each public call with its
``validate_params`` wrapper against the same function without it (``fn.__wrapped__``), measured
interleaved in one run.  The hot paths (``Arbiter.step``, the streaming ``update``/``process``
methods, the physics loop) carry no wrapper; their own rows are in bench_arbitration and
bench_human_model."""

from __future__ import annotations

import numpy as np
from _timing import best_time, row

from repro.emg import aie_aif, linear_envelope, subbands
from repro.manipulability import directional_manipulability
from repro.sim.iiwa import IiwaScene

FS = 1500.0


def _pair(call, bare, *, repeat: int = 5, number: int = 1) -> tuple[float, float]:
    """(checked, unchecked) best times, measured in alternation so both see the same load."""
    checked, unchecked = float("inf"), float("inf")
    for _ in range(repeat):
        checked = min(checked, best_time(call, repeat=1, number=number))
        unchecked = min(unchecked, best_time(bare, repeat=1, number=number))
    return checked, unchecked


def run() -> list[dict]:
    rng = np.random.default_rng(3)
    long = rng.standard_normal((int(600 * FS), 8))  # 10 min x 8 channels at 1500 Hz
    myo = rng.standard_normal((200 * 60, 8))  # 1 min of MYO at 200 Hz
    jac = rng.standard_normal((500, 3, 4))
    scene = IiwaScene()
    q = scene.q_home
    cases = [
        (
            "linear_envelope, 10 min x 8 ch @1500 Hz",
            lambda: linear_envelope(long, FS),
            lambda: linear_envelope.__wrapped__(long, FS),
            3,
            1,
        ),
        (
            "subbands, 1 min x 8 ch @200 Hz",
            lambda: subbands(myo, 200.0),
            lambda: subbands.__wrapped__(myo, 200.0),
            5,
            1,
        ),
        (
            "aie_aif, 1 min x 8 ch @200 Hz",
            lambda: aie_aif(myo, 200.0),
            lambda: aie_aif.__wrapped__(myo, 200.0),
            5,
            1,
        ),
        (
            "directional_manipulability, 500 Jacobians",
            lambda: directional_manipulability(jac),
            lambda: directional_manipulability.__wrapped__(jac),
            5,
            20,
        ),
        (
            "IiwaScene.render 160 x 120",
            lambda: scene.render(160, 120),
            lambda: IiwaScene.render.__wrapped__(scene, 160, 120),
            3,
            1,
        ),
    ]
    rows = []
    for name, call, bare, repeat, number in cases:
        checked, unchecked = _pair(call, bare, repeat=repeat, number=number)
        rows.append(
            row(
                f"validation cost: {name}",
                checked,
                peer="same call without the declared checks",
                peer_s=unchecked,
                goal="checks cost <= 5 % of the call",
                met=checked <= 1.05 * unchecked,
                note=f"checks add {1e6 * (checked - unchecked):.1f} us per call",
            )
        )
    scene.reset(q)
    scene.close()
    return rows
