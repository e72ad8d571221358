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
# (bottom row), each as a per-seed ratio weighted/equal; the **learner's floor** per seed and K (the
# pipeline learned with equal weights from that seed's six selected trials with every spatial error
# removed: they differ only in timing, `learner_floor`); and the paper's **literal claim** (the
# weighted model is closer to the high-weight trials than the equal one: the weight-averaged pen
# distance to the six trials, as a ratio weighted/equal model).
#
# **A model of the ratio.** Errors that add in quadrature, the learner's own L (its floor at K) and
# the part E the weights can reduce (the no-model equal-weight error) with the no-model ratio r,
# predict the pipeline ratio sqrt(L^2 + r^2 E^2) / sqrt(L^2 + E^2): weighting is diluted by the
# learner's error, not switched off below a threshold.  The bottom-right panel shows observed
# against predicted per seed.  Goals, stated before the grid: weighted / equal below 1; weighting
# costs nothing without fatigue (ratio <= 1.01); the quadrature dilution predicts the pipeline
# ratio within 0.05 (RMS).
#
# **Where we differ / what was sized.** The full grid is stored in `data/sweeps/` (`make sweeps`, with
# its parameters and the hash of the code that made it); the notebook draws from it in full mode and
# says so plainly when it is stale against the current code.  K = 8, 16 and 32 run on every seed;
# K = 64 only on the first four seeds without the systematic error (one K = 64 point of four W-GMM
# fits costs about 120 s here against 2 / 3 / 6 s for K = 8 / 16 / 32, so the full grid at K = 64
# would cost about 4.7 CPU-hours).  Quick mode computes a tiny grid live (one seed, severities 0
# and 1, K = 16).

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored), make figures passes figures/

# %%
from repro.experiments.claims import claims_frame
from repro.experiments.weighting import learner_floor_grid, weighting_grid, weighting_summary
from repro.experiments.weighting_report import (
    dilution_table,
    quick_grid,
    staleness_note,
    stored_grid,
    weighting_claims,
    weighting_facts,
    weighting_sentences,
)
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.weighting import draw_weighting

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir)
use_style()
if p.quick:
    grid = quick_grid(p.seed)
    rows = weighting_grid(
        grid["seeds"], grid["severities"], n_components=grid["n_components"], progress=False
    )
    floor = learner_floor_grid(grid["seeds"], grid["n_components"], progress=False)
    note = "quick mode: tiny grid computed live"
else:
    rows, floor, meta, stale = stored_grid()
    note = staleness_note(meta, stale)
summary = weighting_summary(rows)
dilution = dilution_table(rows, floor)
claims = claims_frame(weighting_claims(summary, rows, floor))
print(note)
print(f"{rows.seed.nunique()} seeds, severities {sorted(rows.severity.unique().tolist())}, {len(rows)} rows")

# %% [markdown]
# **Conclusion**, written from the grid by `repro.experiments.weighting_report.weighting_sentences`
# (the README's "What the reproduction finds" prints the same sentences; a test checks both against
# the stored grid):

# %%
if not p.quick:
    for sentence in weighting_sentences(weighting_facts(rows, floor)):
        print("-", sentence)

# %%
fig, axes = figure_grid((5, 4), figsize=(13, 15), engine="constrained")
draw_weighting(axes, summary, floor, title=f"Paper 1, weighting sensitivity ({note})", dilution=dilution)
save_figure(
    fig,
    "fatigue_learning_app02_weighting_sensitivity",
    {"summary": summary, "floor": floor, "dilution": dilution, "claims": claims},
    p.output_dir,
)

# %% [markdown]
# The claims and the learner's floor per K (median over seeds):

# %%
print(floor.groupby("n_components")[["pen_rmse_m", "joint_rmse_rad"]].median().to_string())
claims
