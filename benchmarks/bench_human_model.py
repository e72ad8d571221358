"""Paper 2 human model: streaming EMG chain + fatigue, batch envelope, manipulability per frame."""

from __future__ import annotations

import numpy as np
from _timing import best_time, cpu_ticks, row, steal_share
from scipy import signal

from repro.emg import StreamingEnvelope, linear_envelope
from repro.fatigue import FatigueModel, fatigue_capacity
from repro.manipulability import arm_jacobian, arm_joint_angles, skeleton_manipulability
from repro.synthetic.human import skeleton_stream

FS = 1500.0
CH = 8


def _streaming_rtf(chunk: int, seconds: float = 6.0) -> tuple[float, float]:
    """(ours, peer) wall time per simulated second: envelope + activation + fatigue, 8 channels."""
    x = np.random.default_rng(0).standard_normal((int(seconds * FS), CH)) * 0.1
    edges = list(range(0, x.shape[0] + 1, chunk))
    chunks = [x[a:b] for a, b in zip(edges[:-1], edges[1:])]
    rate_hz = FS / chunk  # one update per chunk
    mvc = np.full(CH, 0.2)

    # built once, outside the timing, as the peer's filters are: a run of a few chunks would
    # otherwise time the filter design (two Butterworth designs, about 1 ms) and not the stream
    env = StreamingEnvelope(FS, CH, mvc=mvc)
    model = FatigueModel(fatigue_capacity(40.0), 0.1)

    def ours():
        env.reset()
        model.reset(np.zeros(CH))
        for c in chunks:
            model.update(env.process_activation(c)[-1], rate_hz=rate_hz)

    hp = signal.butter(2, 20.0, "highpass", fs=FS, output="sos")
    lp = signal.butter(2, 2.0, "lowpass", fs=FS, output="sos")

    def peer():  # the plain scipy chain with filter state, per chunk, with the same output
        zh = np.zeros((1, 2, CH))
        zl = np.zeros((1, 2, CH))
        v = np.zeros(CH)
        cap = fatigue_capacity(40.0)
        for c in chunks:
            y, zh = signal.sosfilt(hp, c, axis=0, zi=zh)
            e, zl = signal.sosfilt(lp, np.abs(y), axis=0, zi=zl)
            a = np.clip(e / mvc, 0, 1)[-1]  # every sample's activation, as ours returns
            f = a >= 0.05
            k = np.exp(-np.where(f, a, 0.1) / (rate_hz * cap))
            v = np.where(f, 1 - (1 - v) * k, v * k)

    return best_time(ours, repeat=3) / seconds, best_time(peer, repeat=3) / seconds


def run() -> list[dict]:
    rows = []
    for chunk, label in (
        (8, "200 Hz control period, 8 samples"),
        (50, "30 Hz Kinect frame, 50 samples"),
        (1500, "1 s chunks (sosfilt path)"),
    ):
        ticks = cpu_ticks()
        ours, peer = _streaming_rtf(chunk)
        steal = steal_share(ticks, cpu_ticks())
        rate_hz = FS / chunk
        rows.append(
            row(
                f"streaming envelope+activation+fatigue, 8 ch @1500 Hz, chunks of {chunk}",
                ours,
                peer="scipy sosfilt(zi) per chunk",
                peer_s=peer,
                goal=">= 1000x real time",
                met=(1.0 / ours) >= 1000,
                note=(
                    f"{label}; real-time factor {1.0 / ours:.0f}x (time is per simulated second); "
                    f"{ours / rate_hz * 1e6:.1f} us per chunk, {1e6 / (1000 * rate_hz):.1f} us at 1000x; "
                    f"host steal during the row {100 * steal:.0f} % of the CPU time"
                ),
            )
        )
    x = np.random.default_rng(1).standard_normal((int(600 * FS), CH))
    hp = signal.butter(2, 20.0, "highpass", fs=FS, output="sos")
    lp = signal.butter(2, 2.0, "lowpass", fs=FS, output="sos")
    ours, peer = float("inf"), float("inf")
    for _ in range(3):  # interleaved, so both see the same machine load
        ours = min(ours, best_time(lambda: linear_envelope(x, FS), repeat=1))
        peer = min(
            peer,
            best_time(lambda: signal.sosfilt(lp, np.abs(signal.sosfilt(hp, x, axis=0)), axis=0), repeat=1),
        )
    rows.append(
        row(
            "batch linear envelope, 10 min x 8 ch @1500 Hz",
            ours,
            peer="plain scipy chain",
            peer_s=peer,
            goal="~ plain scipy (311 ms elsewhere)",
            met=ours <= 1.2 * peer,
            note="same filters; ours checks the input once (two reductions) and rectifies in place",
        )
    )

    sk = skeleton_stream([("MMP", 60), ("LMP", 60), ("HMP", 60)], seed=0)  # 5400 frames
    j = sk.joints
    n = sk.n_frames
    ours = (
        best_time(
            lambda: skeleton_manipulability(
                j["shoulder_right"], j["elbow_right"], j["wrist_right"], j["shoulder_left"]
            ),
            repeat=3,
        )
        / n
    )
    ok = ~sk.dropout
    s, e, w = (j[k][ok] - j["shoulder_right"][ok] for k in ("shoulder_right", "elbow_right", "wrist_right"))

    def peer_loop():  # per-frame: joint angles, Jacobian, explicit (J J^T)^-1 and its SVD
        for k in range(0, len(s)):
            q = arm_joint_angles(s[k], e[k], w[k])
            J = arm_jacobian(q)
            u, sig, _ = np.linalg.svd(np.linalg.pinv(J @ J.T))
            float(np.sum(np.abs(u[2]) * np.sqrt(sig)))

    peer = best_time(peer_loop, repeat=1) / len(s)
    rows.append(
        row(
            "manipulability per skeleton frame (whole chain, vectorised)",
            ours,
            peer="per-frame loop",
            peer_s=peer,
            goal="<= 20 us per frame",
            met=ours <= 20e-6,
            note=f"{n} frames incl. Kinect->robot frame, moving average, dropouts",
        )
    )
    return rows
