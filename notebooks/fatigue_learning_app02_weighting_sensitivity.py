# ---
# jupyter:
#   jupytext:
#     cell_metadata_filter: tags,-all
#     formats: ipynb,py:percent
#     notebook_metadata_filter: kernelspec,jupytext
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.7
#   kernelspec:
#     display_name: Python (repro)
#     language: python
#     name: repro
# ---

# %% [markdown]
# # Paper 1, App. 2 — when does fatigue weighting help? A sensitivity grid
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 5.3,
# weights the six selected demonstrations by their fatigue factors (preset 0.9 ... 0.2) so that the
# learned trajectory (DTW -> W-GMM/GMR -> DMP) is "less affected by fatigue". Our Fig. 10 shows that
# claim on one setting where it can hardly be judged: the synthetic fatigue effects that reach the
# measured error are mostly zero-mean (averaging already cancels them), and with K = 16 the GMR's own
# error is as large as the fatigue effect. This notebook measures the claim where it can fail, on a
# grid (`repro.experiments.weighting`):
#
# - **fatigue severity** (a scale of the generator's fatigue-driven increases; 0 none, 1 our default),
#   with and without a **systematic** fatigue error that averaging cannot cancel (sag of the lifted
#   segments, shortfall of the pokes, growing with the trial's fatigue,
#   `make_demonstrations(systematic=...)`, at the same severity);
# - **K** Gaussians per joint, and four **schemes**: `paper` preset weights, `factor` our fatigue
#   factors, `equal`, and `oracle` (inverse-variance weights from the known truth of each trial's
#   offset from the clean reference);
# - the full **pipeline** and the **no-model** weighted average of the aligned trials.
#
# Metrics: pen-path RMSE after DTW against the clean reference (heat maps), joint RMSE without W3
# (bottom row), each as a per-seed ratio weighted/equal; the **GMR floor** per K (the pipeline learned
# from six clean copies); and the paper's **literal claim** (the weighted model is closer to the
# high-weight trials than the equal one: the weight-averaged pen distance to the six trials, as a
# ratio weighted/equal model).
#
# **Where we differ / what was sized.** The full grid is stored in `data/sweeps/` (`make sweeps`, with
# its parameters and the hash of the code that made it); the notebook draws from it in full mode and
# says so plainly when it is stale against the current code. In the pipeline K = 32 and 64 are in the
# GMR floor only: one fit costs 2.6 s and 23 s against 0.7 s and 1.3 s for K = 8 and 16 (7 joints,
# 2-core machine); the no-model average is the many-components limit. Quick mode computes a tiny
# grid live (one seed, severities 0 and 1, K = 16).

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored), make figures passes figures/

# %%
from repro.experiments.claims import claims_frame
from repro.experiments.weighting import gmr_floor_by_k, weighting_grid, weighting_summary
from repro.experiments.weighting_report import (
    quick_grid,
    staleness_note,
    stored_grid,
    weighting_claims,
    weighting_conclusion,
)
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.plotting.weighting import weighting_figure

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir)
use_style()
if p.quick:
    grid = quick_grid(p.seed)
    rows = weighting_grid(
        grid["seeds"], grid["severities"], n_components=grid["n_components"], progress=False
    )
    floor = gmr_floor_by_k(grid["n_components"])
    note = "quick mode: tiny grid computed live"
else:
    rows, floor, meta, stale = stored_grid()
    note = staleness_note(meta, stale)
summary = weighting_summary(rows)
claims = claims_frame(weighting_claims(summary))
print(note)
print(f"{rows.seed.nunique()} seeds, severities {sorted(rows.severity.unique().tolist())}, {len(rows)} rows")
print(weighting_conclusion(summary))

# %%
fig = weighting_figure(summary, floor, title=f"Paper 1, weighting sensitivity ({note})")
save_figure(
    fig,
    "fatigue_learning_app02_weighting_sensitivity",
    {"summary": summary, "floor": floor, "claims": claims},
    p.output_dir,
)

# %% [markdown]
# The claims at the paper's setting (K = 16, preset weights, severity 1) and the GMR floor per K:

# %%
print(floor.to_string(index=False))
claims

# %% [markdown]
# **Conclusion** (the numbers are in the sentence printed above and in the heat maps): fatigue
# weighting helps only where the fatigue effect is larger than the learner's own error — with K = 8
# (the GMR floor is the largest error) the ratio stays at 1 at every severity, with K = 16 it drops
# below 1 as the severity grows, and without a model (the many-components limit) every weighting cuts
# the pen-path error at every severity above 0, the oracle most — while at severity 0 it cannot be seen,
# and the systematic error, which grows with fatigue as the zero-mean effects do, changes the picture
# little.
