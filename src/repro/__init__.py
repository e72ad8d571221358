"""repro: a thin, tested library reproducing two papers on fatigue-aware human-robot interaction.

Paper 1 (``fatigue_learning``): Wang et al., sEMG fatigue features (subband AIE/AIF), onset of
fatigue, DTW, DMP, fatigue-weighted GMM and GMR on a Baxter arm.
Paper 2 (``arbitration``): manipulability and fatigue authority arbitration of a KUKA iiwa pressing
task.

Modules are imported on demand (``import repro.arbitration``); nothing heavy (PyBullet) is imported
by ``import repro``.
"""

__version__ = "0.1.0"
