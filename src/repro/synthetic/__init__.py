"""Synthetic datasets with known ground truth.

Every generator is deterministic from a seed (a ``numpy.random.Generator``) and returns the truth
beside the data.  A submodule that defines ``write_cache(data_dir: pathlib.Path, seed: int) ->
list[pathlib.Path]`` has its datasets written by ``make data`` (``python -m repro.synthetic.cache``).

Submodules:

* ``session`` -- the latent fatigue, onset and trial durations of a 30-trial teaching session of
  paper 1, with one independent random stream per signal and trial;
* ``semg`` -- MYO-like 8-channel sEMG at 200 Hz of a session (paper 1);
* ``demonstrations`` -- Baxter joint trajectories of a session, with the clean reference (paper 1);
* ``human`` -- Kinect-like skeleton streams, EMG of named muscles, calibration sessions (paper 2);
* ``metrics`` -- the metric profiles of paper 2's pre-experiment.
"""
