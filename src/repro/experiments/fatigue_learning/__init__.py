"""Paper 1's experiment as the paper runs it: the sEMG chain to the onset of fatigue and the six
selected trials, then DTW, W-GMM/GMR and DMP on Baxter; the figure rows and the measured claims.

One module per figure family, each with its claims rows beside it:

- :mod:`~repro.experiments.fatigue_learning.semg`: Sec. 2 (the example signals of Figs. 1-2, the
  AIE/AIF per band, each band's rise over a session).
- :mod:`~repro.experiments.fatigue_learning.subbands`: Fig. 1 (subbands, envelopes, AIE per band).
- :mod:`~repro.experiments.fatigue_learning.frequency`: Fig. 2 (instantaneous frequencies, AIF).
- :mod:`~repro.experiments.fatigue_learning.onset`: Fig. 6 (onset of fatigue, the six trials).
- :mod:`~repro.experiments.fatigue_learning.onset_limits`: App. 3 (where the onset is reliable).
- :mod:`~repro.experiments.fatigue_learning.dtw`: Fig. 7 (DTW of three demonstrations).
- :mod:`~repro.experiments.fatigue_learning.learning`: Figs. 8-9 (the learned session, its joints).
- :mod:`~repro.experiments.fatigue_learning.wgmm`: Fig. 8 (the W-GMM, Eq. (9), against sklearn).
- :mod:`~repro.experiments.fatigue_learning.pen_path`: Fig. 10 on one seed (Baxter's pen path).
- :mod:`~repro.experiments.fatigue_learning.seed_sweep`: Fig. 10 over seeds and its claims rows.
- :mod:`~repro.experiments.fatigue_learning.views`: Figs. 3, 5 and App. 1 (renders, demonstrations).

Every public name is re-exported here, with the trial selection of :mod:`repro.experiments.selection`
and :func:`repro.experiments.claims.panels_with_claims` that the notebooks use beside them.
"""

from __future__ import annotations

from repro.experiments.claims import panels_with_claims
from repro.experiments.fatigue_learning.dtw import (  # Fig. 7
    DTW_GOAL,
    DTWExample,
    dtw_claims,
    dtw_example,
    timing_errors,
)
from repro.experiments.fatigue_learning.frequency import (  # Fig. 2
    AIF_RELATIVE,
    aif_comparison,
    example_frequencies,
    frequency_claims,
    frequency_segment,
)
from repro.experiments.fatigue_learning.learning import (  # Figs. 8-9
    SessionLearning,
    joint_claims,
    joint_errors,
    joints_figure_data,
    learn_session,
)
from repro.experiments.fatigue_learning.onset import (  # Fig. 6
    ONSET_TOLERANCE_TRIALS,
    PAPER_WEIGHTS,
    OnsetAnalysis,
    OnsetTrials,
    onset_analysis,
    onset_claims,
    onset_report,
    onset_sidecar,
    onset_summary,
    onset_trials,
    selection_claims,
)
from repro.experiments.fatigue_learning.onset_limits import (  # App. 3
    DEFAULT_ONSET_RANGE,
    feature_noise_ratio,
    onset_error_grid,
    onset_error_summary,
    onset_grid_axes,
    onset_limits_claims,
    reliable_onsets,
)
from repro.experiments.fatigue_learning.pen_path import (  # Fig. 10 on one seed
    CONTACT_TOLERANCE_M,
    REST_ZONE_M,
    SessionClaim,
    claim_summary,
    gmr_floor,
    pen_path_figure_data,
    session_claim,
)
from repro.experiments.fatigue_learning.seed_sweep import (  # Fig. 10 over seeds
    SEED_RATIO_GOAL,
    SEED_SHARE_GOAL,
    SWEEP_COLUMNS,
    claim_over_seeds,
    pen_path_claims,
    sweep_summary,
)
from repro.experiments.fatigue_learning.semg import (  # Sec. 2, the signals of Figs. 1-2
    FIST,
    PAPER_BAND_AIE,
    PAPER_BAND_AIF,
    ExampleSignal,
    band_claims,
    band_rise,
    band_summary,
    example_signals,
)
from repro.experiments.fatigue_learning.subbands import (  # Fig. 1
    AIE_FACTOR,
    aie_comparison,
    band_segment,
    example_bands,
    segment_aie,
    subband_claims,
)
from repro.experiments.fatigue_learning.views import (  # Figs. 3, 5, App. 1
    DemonstrationSummary,
    RenderedViews,
    baxter_views,
    demonstration_summary,
    demonstration_traces,
    image_stats,
    scene_views,
)
from repro.experiments.fatigue_learning.wgmm import (  # Fig. 8
    high_weight_ratio,
    literal_eq9_change,
    wgmm_claims,
    wgmm_figure_data,
)
from repro.experiments.selection import BAND_INDEX, SCHEMES, band_index, select_trials

__all__ = [
    "AIE_FACTOR",
    "AIF_RELATIVE",
    "BAND_INDEX",
    "CONTACT_TOLERANCE_M",
    "DEFAULT_ONSET_RANGE",
    "DTWExample",
    "DTW_GOAL",
    "DemonstrationSummary",
    "ExampleSignal",
    "FIST",
    "ONSET_TOLERANCE_TRIALS",
    "OnsetAnalysis",
    "OnsetTrials",
    "PAPER_BAND_AIE",
    "PAPER_BAND_AIF",
    "PAPER_WEIGHTS",
    "REST_ZONE_M",
    "RenderedViews",
    "SCHEMES",
    "SEED_RATIO_GOAL",
    "SEED_SHARE_GOAL",
    "SWEEP_COLUMNS",
    "SessionClaim",
    "SessionLearning",
    "aie_comparison",
    "aif_comparison",
    "band_claims",
    "band_index",
    "band_rise",
    "band_segment",
    "band_summary",
    "baxter_views",
    "claim_over_seeds",
    "claim_summary",
    "demonstration_summary",
    "demonstration_traces",
    "dtw_claims",
    "dtw_example",
    "example_bands",
    "example_frequencies",
    "example_signals",
    "feature_noise_ratio",
    "frequency_claims",
    "frequency_segment",
    "gmr_floor",
    "high_weight_ratio",
    "image_stats",
    "joint_claims",
    "joint_errors",
    "joints_figure_data",
    "learn_session",
    "literal_eq9_change",
    "onset_analysis",
    "onset_claims",
    "onset_error_grid",
    "onset_error_summary",
    "onset_grid_axes",
    "onset_limits_claims",
    "onset_report",
    "onset_sidecar",
    "onset_summary",
    "onset_trials",
    "panels_with_claims",
    "pen_path_claims",
    "pen_path_figure_data",
    "reliable_onsets",
    "scene_views",
    "segment_aie",
    "select_trials",
    "selection_claims",
    "session_claim",
    "subband_claims",
    "sweep_summary",
    "timing_errors",
    "wgmm_claims",
    "wgmm_figure_data",
]
