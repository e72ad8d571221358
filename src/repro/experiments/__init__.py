"""The experiments as the papers run them, one module per paper, above every other layer.

- :mod:`repro.experiments.fatigue_learning`: paper 1's pipeline (sEMG onset -> six trials ->
  DTW, W-GMM/GMR, DMP on Baxter), its figure rows and its measured claim.
- :mod:`repro.experiments.closed_loop`: paper 2's closed loop (simulated person + iiwa + FSM).
- :mod:`repro.experiments.arbitration`: paper 2's figure rows and measured claims.

Nothing here is imported by ``import repro.experiments``: each module pulls in PyBullet.
"""
