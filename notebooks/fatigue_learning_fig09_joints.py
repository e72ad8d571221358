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
# # Paper 1, Fig. 9 — the seven learned joint angles of Baxter's right arm
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 5.3.
# The pipeline of Fig. 8 (`repro.experiments.fatigue_learning.learn_session` over
# `repro.learning.learn_trajectory`: DTW, DMP targets, 16-component
# fatigue-weighted GMM and GMR, DMP rollout) for all seven joints S0, S1, E0, E1, W1, W2, W3 of a
# synthetic session; beside it the same pipeline with equal weights, the six aligned training
# trials (thin) and the clean, unfatigued reference (warped onto the learned clock by DTW).
#
# **Where we differ from the paper.** Synthetic demonstrations (the paper's are not available), so
# we can also draw the desirable trajectory and measure the errors (table below).  The modelling
# choices (weighted-likelihood EM, safe forcing scale for g = theta0, k = 1e4, 3 Hz low-pass) are
# those of Fig. 8.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
fs: float = 50.0  # joint-recording rate, Hz
n_components: int = 16  # Gaussian components per joint, K (paper 1: 16)
scheme: str = "paper"  # trial weights: "paper" 0.9 ... 0.2, "factor" (our fatigue factors), "equal"
channel: int = 1  # onset of fatigue: sEMG channel, 0-based (1: biceps)
band: str = "low"  # onset: subband of the AIE ("low": [0, 10) Hz, the paper's)
window_s: float = 2.0  # onset: feature window, s

# %%

from repro.experiments.claims import claims_frame
from repro.experiments.fatigue_learning import joint_claims, joint_errors, learn_session, panels_with_claims
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_learned_joints

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    fs=fs,
    n_components=n_components,
    scheme=scheme,
    channel=channel,
    band=band,
    window_s=window_s,
)
use_style()
learning = learn_session(
    p.seed,
    fs=25.0 if p.quick else p.fs,  # quick: fewer samples, same pipeline
    scheme=p.scheme,
    n_components=p.n_components,
    channel=p.channel,
    band=p.band,
    window_s=p.window_s,
)

# %%
fig, axes = figure_grid((4, 2), figsize=(10, 9), sharex=True)
data = draw_learned_joints(axes, learning, p.scheme)
claims = claims_frame(joint_claims(learning))
save_figure(fig, "fatigue_learning_fig09_joints", panels_with_claims(data, claims), p.output_dir)

# %% [markdown]
# RMSE of each learned joint to the clean reference after one seven-joint DTW onto the reference's
# clock (rad; the last row is the Euclidean norm over the joints, the number used for the claim):

# %%
joint_errors(learning)

# %% [markdown]
# Per joint, weighted / equal (findings of ours: the paper shows the joints and states no error).
# Goal: weighted / equal below 1 on every joint.

# %%
claims
