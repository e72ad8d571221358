"""Synthetic datasets with known ground truth.

Every generator is deterministic from a seed (a ``numpy.random.Generator``) and returns the truth
beside the data.  A submodule that defines ``write_cache(data_dir: pathlib.Path, seed: int) ->
list[pathlib.Path]`` has its datasets written by ``make data`` (``python -m repro.synthetic.cache``).

Submodules: ``session`` (the latent fatigue of a 30-trial teaching session, shared by the sEMG and
the demonstrations of paper 1), ``metrics`` (paper 2's pre-experiment metric profiles), and the
generators of each paper's signals.
"""
