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
# # Paper 1, Fig. 8 — learning joint S0 with the fatigue-weighted GMM
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 4
# and 5.3.  Six trials of a synthetic session, three before the onset of fatigue and three after
# (`repro.fatigue.trial_weights`), weighted 0.9, 0.8, 0.7, 0.4, 0.3, 0.2, DTW-aligned; per joint the
# DMP forcing-term targets {s, f} (Eq. 2-3) train a 16-component weighted GMM (Eq. 6-10,
# `repro.mixture.WeightedGMM`), GMR gives f(s) (Eq. 11-13) and the DMP rolls it out.
# (a) the aligned training data of S0 in joint space; (b) the 16 Gaussian components (2-sigma
# ellipses, shade = prior) over the {s, f} samples; (c) the regenerated S0 with the training
# samples dotted, beside the same pipeline with equal weights and the clean reference.
#
# **Where we differ from the paper.** Eq. (9) multiplies numerator and denominator of the
# responsibility by the same MF_j, so the weight cancels, and Eq. (10) then divides by N: read
# literally, the fatigue factors change nothing (checked in the last cell). We implement
# *weighted-likelihood EM*: the E-step is the ordinary one, the weights enter the M-step,
# N_k = sum_j w_j g_jk, alpha_k = N_k / sum_j w_j, mu_k = sum_j w_j g_jk x_j / N_k, Sigma_k likewise
# (+ 1e-6 I). With equal weights it equals scikit-learn's GaussianMixture (tests, to 1e-8).
# Other choices of ours: the demonstrations return to their start (g = theta0), so the forcing term
# is scaled by the joint's range instead of g - theta0 (which is ~0, see `repro.dmp`); a stiff
# critically damped spring (k = 1e4) so that f stays close to a scaled copy of the angle that 16
# Gaussians can follow; a 3 Hz zero-phase low-pass before the DTW (f is a second derivative, and the
# fatigued trials tremble at 8-12 Hz); the components start from 16 equal-weight time slices.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
fs: float = 50.0  # joint-recording rate, Hz
joint: str = "S0"  # the joint drawn
n_components: int = 16  # Gaussian components per joint, K (paper 1: 16)
scheme: str = "paper"  # trial weights: "paper" 0.9 ... 0.2, "factor" (our fatigue factors), "equal"
channel: int = 1  # onset of fatigue: sEMG channel, 0-based (1: biceps)
band: str = "low"  # onset: subband of the AIE ("low": [0, 10) Hz, the paper's)
window_s: float = 2.0  # onset: feature window, s

# %%

from repro.experiments.claims import claims_frame
from repro.experiments.fatigue_learning import (
    joint_errors,
    learn_session,
    literal_eq9_change,
    panels_with_claims,
    wgmm_claims,
)
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_wgmm

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    fs=fs,
    joint=joint,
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
fig, axes = figure_grid((1, 3), figsize=(13, 3.8))
data = draw_wgmm(axes, learning, p.joint, p.scheme)
claims = claims_frame(wgmm_claims(learning, p.joint))
save_figure(
    fig,
    "fatigue_learning_fig08_wgmm",
    panels_with_claims(data, claims),
    p.output_dir,
    allow_nan=["weight", "var_phase", "var_f", "cov_phase_f"],
)

# %% [markdown]
# Error of the regenerated joints to the clean reference, after one seven-joint DTW onto the
# reference's time base (rad; last row: the Euclidean norm over the joints):

# %%
joint_errors(learning)

# %% [markdown]
# Eq. (9) read literally: multiplying numerator and denominator by MF_j leaves the responsibilities
# (and so Eq. 10's means) unchanged -- the largest change over all samples and components:

# %%
literal_eq9_change(learning, p.joint)

# %% [markdown]
# The claims rows: the literal Eq. (9) and the equal-weight W-GMM against sklearn are `consistency`
# checks of the formula and of our EM; whether the weighted model ends nearer the three highest-weight
# trials than the equal one (the paper's "counts more") is `measured`.

# %%
claims
