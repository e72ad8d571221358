"""Paper 1's weighting claim measured on a grid, where it can fail (Sec. 5.3).

Does weighting the six selected demonstrations by their fatigue factors bring the learned trajectory
closer to the clean (unfatigued) reference than equal weights?  One grid point is one synthetic
session (``seed``) at one fatigue ``severity`` (a scale of the generator's fatigue-driven increases:
0 none, 1 the defaults), with or without the systematic error of
:func:`repro.synthetic.demonstrations.make_demonstrations` (``systematic`` at the same severity).
What the schemes and K share is computed once per point: the demonstrations, the trial selection
and one DTW alignment (onto the trial with the largest preset weight, the same for every scheme);
then per K (GMM components) x scheme one W-GMM/GMR/DMP fit (:func:`repro.learning.learn_trajectory`
on the aligned trials), and per scheme the no-model weighted average of the aligned trials.

Schemes: ``paper`` (preset 0.9 ... 0.2), ``factor`` (our fatigue factors from the cubic), ``equal``
and ``oracle`` (inverse-variance weights from the truth: 1 / mean squared offset of the trial's pen
path from the clean reference, path deviation plus systematic error; the tremor is left out because
the pipeline's 3 Hz low-pass removes it).

Metrics per row: ``pen_rmse_m`` (pen path from Baxter's forward kinematics, RMSE after DTW onto the
clean reference's tip path; first), ``joint_rmse_rad`` (joints S0..W2, W3 left out since its turn
leaves the pen in place; second), and for the paper's literal claim ``closeness_m``: the mean pen
distance of the model to the six aligned trials, weighted by the scheme's weights, with
``closeness_equal_m`` the same for the equal-weight model (ratio < 1: the weighted model is closer to
the high-weight trials).  :func:`weighting_summary` gives ratios against ``equal`` per seed, their
medians and the share of seeds below 1.

The package's modules: :mod:`~repro.experiments.weighting.point` (one grid point and the schemes),
:mod:`~repro.experiments.weighting.floor` (the learner's floor) and
:mod:`~repro.experiments.weighting.grid` (the grid, its summary and its stored copy).  All three are
imported here, so all three are part of the code hash of a grid point (:func:`code_hash`: the
closure of :func:`weighting_point` takes in its packages' ``__init__`` modules).
"""

from repro.experiments.weighting.floor import (
    clean_demonstrations,
    gmr_floor_by_k,
    learner_floor,
    learner_floor_grid,
)
from repro.experiments.weighting.grid import (
    code_hash,
    load_dataset,
    ratio_table,
    save_dataset,
    weighting_grid,
    weighting_summary,
)
from repro.experiments.weighting.point import (
    KS,
    ROW_COLUMNS,
    SCHEMES,
    demonstrations_at,
    oracle_weights,
    weighting_point,
)

__all__ = [
    "SCHEMES",
    "KS",
    "ROW_COLUMNS",
    "demonstrations_at",
    "oracle_weights",
    "weighting_point",
    "weighting_grid",
    "clean_demonstrations",
    "learner_floor",
    "learner_floor_grid",
    "gmr_floor_by_k",
    "weighting_summary",
    "ratio_table",
    "code_hash",
    "save_dataset",
    "load_dataset",
]
