"""Baxter benchmarks: kinematic replay real-time factor and the 30-trial session generation time.

* replay: ``Baxter.replay`` of the clean 20 s reference (50 Hz) vs the textbook PyBullet loop
  (seven ``resetJointState`` calls and ``getLinkState`` per sample, tip offset rotated per sample);
  goal >= 100x real time in DIRECT mode.
* tip path: ``Baxter.tip_path`` (forward kinematics vectorised over the samples in numpy) vs the
  PyBullet loop it replaced (``resetJointStatesMultiDof`` + ``getLinkState`` per sample, the
  offset rotated vectorised), on the same reference and on 2000 random configurations; goal
  >= 10x.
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
from repro.synthetic.demonstrations import make_demonstrations, reference_joint_path
from repro.synthetic.demonstrations import reference as demo_reference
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


def _pybullet_loop(robot: Baxter, joints: np.ndarray) -> np.ndarray:
    # Baxter.tip_path before the vectorised forward kinematics, verbatim.
    body, idx, link, c = robot.body, robot._arm_idx, robot._tip_link, robot.client
    pos = np.empty((len(joints), 3))
    quat = np.empty((len(joints), 4))
    for i, qi in enumerate(joints.tolist()):
        p.resetJointStatesMultiDof(body, idx, [[v] for v in qi], physicsClientId=c)
        st = p.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=c)
        pos[i] = st[4]
        quat[i] = st[5]
    u, w = quat[:, :3], quat[:, 3:4]
    t = 2 * np.cross(u, robot.pen_offset)
    return pos + robot.pen_offset + w * t + np.cross(u, t)


def _tip_path_rows(robot: Baxter, joints: np.ndarray) -> list[dict]:
    rows = []
    rng = np.random.default_rng(0)
    for name, q in [
        ("20 s reference at 50 Hz", joints),
        ("2000 random configurations", rng.uniform(robot.lower, robot.upper, (2000, 7))),
    ]:
        ours = best_time(lambda q=q: robot.tip_path(q), repeat=7)
        peer = best_time(lambda q=q: _pybullet_loop(robot, q), repeat=3)
        # The loop's link frame is single precision inside PyBullet: equal to ~1e-7 m only.
        diff = np.abs(robot.tip_path(q) - _pybullet_loop(robot, q)).max()
        ref = np.abs(robot.tip_path(q) - robot._tip_path_pybullet(q)).max()
        rows.append(
            row(
                f"baxter tip_path (vectorised FK), {name}",
                ours,
                peer="PyBullet loop (resetJointStatesMultiDof + getLinkState)",
                peer_s=peer,
                goal=">= 10x",
                met=peer / ours >= 10,
                note=f"max diff {ref:.1e} m vs PyBullet's double-precision state, {diff:.1e} m vs the loop",
            )
        )
    return rows


def run() -> list[dict]:
    rows = []
    path, joints, _ = reference_joint_path()
    duration = float(path.times[-1])
    with Baxter() as robot:
        ours = best_time(lambda: robot.replay(joints), repeat=5)
        peer = best_time(lambda: _naive_replay(robot, joints), repeat=3)
        # The naive loop reads PyBullet's single-precision link frame.
        np.testing.assert_allclose(robot.replay(joints), _naive_replay(robot, joints), atol=2e-7)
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
        rows += _tip_path_rows(robot, joints)

        session = make_session(0)
        demo_reference._joint_reference.cache_clear()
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
