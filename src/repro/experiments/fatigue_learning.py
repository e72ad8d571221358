"""Paper 1's experiment as the paper runs it: the sEMG chain to the onset of fatigue and the six
selected trials, then DTW, W-GMM/GMR and DMP on Baxter; the figure rows and the measured claims.
"""

from __future__ import annotations

# --- sEMG features and the onset of fatigue (Figs. 1, 2, 6) -------------------------------------


# --- robot learning: trial selection, the pipeline, the claims (Figs. 7-10, App. 1) -------------
