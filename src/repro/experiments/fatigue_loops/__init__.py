"""Fig. 11's loops and Fig. 10's rest as mechanisms: what sets them, swept (paper 2, App. Fig. 8).

Discussion A reads Fig. 11 (high manipulability pose, R = 0.5): "the fatigue level only reaches the
maximum state in two loops.  Afterward, it only gets to the intermediate state in every loop".
Discussion D reads Fig. 10: after the sideways pose the robot keeps maximum assistance in the high
pose, "providing additional 5 seconds of rest".

**The structural result.**  For a time-invariant person (the same activation for the same FSM
level, no noise), every loop that starts from f = 0.3 starts from the same state (f at the
threshold, the FSM at the minimum-assistance level), so every such loop is the same loop: "two high
loops, then intermediate ones" needs something that changes over time.  :func:`noise_free_loops`
runs Eq. (10) on the true activation with the FSM (no EMG, no motor noise) and shows it; the test
holds every loop after the first to the same duration and peak.

**The sweeps.**  :func:`loop_point` runs Fig. 11's experiment with the ideal force split
(:func:`repro.experiments.ideal_loop.run_ideal_loop`: EMG noise, the envelope, recovery and the
person's motor noise kept) at an activation threshold A_th and an effort factor (the person's
activation per newton scaled after each rest, :class:`repro.experiments.closed_loop.PersonConfig`);
:func:`loop_grid` sweeps both over seeds.  :func:`rest_point` measures, on Fig. 10's schedule, how
long a stays at 0.9 after the change from the sideways pose to the high pose, at a recovery rate
R; :func:`rest_grid` sweeps R.  The stored grids are in ``data/sweeps/`` (``make sweeps`

The package's modules: :mod:`~repro.experiments.fatigue_loops.loops` (Fig. 11),
:mod:`~repro.experiments.fatigue_loops.rest` (Fig. 10), :mod:`~repro.experiments.fatigue_loops._store`
(the stored grids and their code hash) and :mod:`~repro.experiments.fatigue_loops._claims`; every
name is re-exported here.  :func:`code_hash` is the code of :func:`loop_point` and its imports,
which take in this ``__init__`` and so every module of the package, and
:func:`repro.experiments.ideal_loop.run_ideal_loop`'s closure.
"""

from repro.experiments.fatigue_loops._claims import REGION_SHARE as REGION_SHARE
from repro.experiments.fatigue_loops._claims import loop_sentences as loop_sentences
from repro.experiments.fatigue_loops._claims import region_claims as region_claims
from repro.experiments.fatigue_loops._claims import rest_claims as rest_claims
from repro.experiments.fatigue_loops._claims import structural_claim as structural_claim
from repro.experiments.fatigue_loops._store import LOOP_FACTORS as LOOP_FACTORS
from repro.experiments.fatigue_loops._store import LOOP_THRESHOLDS as LOOP_THRESHOLDS
from repro.experiments.fatigue_loops._store import NOISE_FREE_FACTORS as NOISE_FREE_FACTORS
from repro.experiments.fatigue_loops._store import NOISE_FREE_THRESHOLDS as NOISE_FREE_THRESHOLDS
from repro.experiments.fatigue_loops._store import REST_RATES as REST_RATES
from repro.experiments.fatigue_loops._store import code_hash as code_hash
from repro.experiments.fatigue_loops._store import load_loops as load_loops
from repro.experiments.fatigue_loops._store import noise_free_grid as noise_free_grid
from repro.experiments.fatigue_loops._store import save_loops as save_loops
from repro.experiments.fatigue_loops.loops import *  # noqa: F403
from repro.experiments.fatigue_loops.loops import __all__ as _loops_all
from repro.experiments.fatigue_loops.rest import *  # noqa: F403
from repro.experiments.fatigue_loops.rest import __all__ as _rest_all

__all__ = [*_loops_all, *_rest_all]
