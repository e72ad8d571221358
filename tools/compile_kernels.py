"""Compile the library's numba kernels once, into their on-disk cache (``make setup`` runs it).

The three compiled hot paths (``docs/developing.md``, "Compiled hot paths") are built at their
first call in a process and cached next to their source.  Building them here, through the public
objects that call them, means no test, notebook or live module pays the compilation (up to 7 s
for the skeleton chain) the first time it runs on a fresh clone.  Prints what it built and how
long it took; a source edited later is recompiled at its next call, as numba checks the file.
"""

from __future__ import annotations

import time

import numpy as np


def main() -> int:
    from repro.emg import StreamingEnvelope
    from repro.fatigue import FatigueModel, fatigue_capacity
    from repro.fatigue.chain import EmgFatigueChain
    from repro.manipulability import MMP_Q, ManipulabilityEstimator, arm_positions

    t0 = time.perf_counter()
    x = np.random.default_rng(0).normal(0.0, 0.05, (16, 2))
    StreamingEnvelope(1500.0, 2, mvc=0.1).process_activation(x)  # (samples, channels) blocks
    StreamingEnvelope(1500.0).process(x[:, 0])  # one channel, envelope only
    EmgFatigueChain(1500.0, 0.1, 40.0).process(x[:, 0])  # the closed loop's and fatigue module's
    model = FatigueModel(fatigue_capacity(40.0), 0.1, state=np.zeros(2))
    model.update(np.array([0.2, 0.01]), rate_hz=200.0)
    elbow, wrist = arm_positions(np.array(MMP_Q))
    ManipulabilityEstimator().update(np.zeros(3), elbow, wrist, np.array([-0.36, 0.0, 0.0]))
    ManipulabilityEstimator().update(np.zeros(3), elbow, wrist)
    print(
        f"compile_kernels: envelope, fatigue step and skeleton chain ready in {time.perf_counter() - t0:.1f} s"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
