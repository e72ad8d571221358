"""Baxter benchmarks: kinematic replay real-time factor and the 30-trial session generation time.

* replay: ``Baxter.replay`` of the clean 20 s reference (50 Hz) vs the textbook PyBullet loop
  (seven ``resetJointState`` calls and ``getLinkState`` per sample, tip offset rotated per sample);
  goal >= 100x real time in DIRECT mode.
* generation: ``make_demonstrations`` of a 30-trial session from scratch (reference IK cache
  cleared) vs solving IK on every sample of every trial -- measured on one trial and scaled by
  the 30 trials' total sample count (running it in full would take minutes); goal <= 30 s.
"""

from __future__ import annotations

import time

import numpy as np
import pybullet as p
from _timing import best_time, row

from repro.sim.baxter import Baxter
from repro.synthetic import demonstrations as demo_module
from repro.synthetic.demonstrations import make_demonstrations, reference_joint_path
from repro.synthetic.session import make_session


def _naive_replay(robot: Baxter, joints: np.ndarray) -> np.ndarray:
    out = np.empty((len(joints), 3))
    for i, q in enumerate(joints):
        for j, v in zip(robot._arm_idx, q):
            p.resetJointState(robot.body, j, float(v), physicsClientId=robot.client)
        st = p.getLinkState(
            robot.body, robot._tip_link, computeForwardKinematics=True, physicsClientId=robot.client
        )
        rot = np.array(p.getMatrixFromQuaternion(st[5])).reshape(3, 3)
        out[i] = np.array(st[4]) + rot @ robot.pen_offset
    return out


def run() -> list[dict]:
    rows = []
    path, joints, _ = reference_joint_path()
    duration = float(path.times[-1])
    with Baxter() as robot:
        ours = best_time(lambda: robot.replay(joints), repeat=5)
        peer = best_time(lambda: _naive_replay(robot, joints), repeat=3)
        np.testing.assert_allclose(robot.replay(joints), _naive_replay(robot, joints), atol=1e-7)
        rtf = duration / ours
        rows.append(
            row(
                "baxter kinematic replay, 20 s at 50 Hz",
                ours,
                peer="resetJointState x7 + getLinkState loop",
                peer_s=peer,
                goal=">= 100x real time",
                met=rtf >= 100,
                note=f"real-time factor {rtf:.0f}x (peer {duration / peer:.0f}x)",
            )
        )

        session = make_session(0)
        demo_module._joint_reference.cache_clear()
        t0 = time.perf_counter()
        demos = make_demonstrations(session)
        ours = time.perf_counter() - t0
        # Peer: IK at every sample of one trial, scaled to the whole session's sample count.
        ref_tip = np.column_stack(
            [np.interp(demos.phase_s[0], demos.reference_times, demos.reference_tip[:, k]) for k in range(3)]
        )
        targets = ref_tip + demos.deviation[0] + demos.tremor[0]
        t0 = time.perf_counter()
        first = robot.inverse_kinematics(targets[0])
        robot.inverse_kinematics_path(targets, seed=first.joints)
        per_sample = (time.perf_counter() - t0) / len(targets)
        total = sum(len(q) for q in demos.joints)
        peer = per_sample * total
        rows.append(
            row(
                "30-trial demonstration session (IK once + derived trials)",
                ours,
                peer="IK on every trial sample (1 trial, scaled x samples)",
                peer_s=peer,
                goal="<= 30 s",
                met=ours <= 30,
                note=f"{total} samples in 30 trials at {demos.fs:g} Hz",
            )
        )
    return rows


if __name__ == "__main__":
    for r in run():
        print(r)
