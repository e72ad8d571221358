"""PyBullet simulations (DIRECT mode, headless): ``repro.sim.baxter`` (paper 1) and
``repro.sim.iiwa`` (paper 2).  Import the submodule you need; ``import repro.sim`` loads no physics.
"""
