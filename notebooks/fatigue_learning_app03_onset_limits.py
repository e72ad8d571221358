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
# # Paper 1, App. 3 — where the cubic-inflection onset of fatigue fails
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 5.3,
# takes the onset of fatigue (OF) as the inflection of a cubic fitted to the fatigue feature over the
# trials (our Fig. 6). A cubic has one inflection and it is pulled toward the middle of the fitted
# range, so the method cannot find an onset near either end of the session. This notebook measures
# how far: for a grid of **true onset position** (over the whole 30-trial session), **transition width**
# (logistic width of the fatigue rise, trials) and **noise** (spread of one 2 s window's feature in
# units of the whole fatigue rise), each cell runs 20 seeds (full mode; quick mode a tiny grid) and
# records the estimated onset and `fatigue_onset`'s trust flags
# (`repro.experiments.fatigue_learning.onset_error_grid`).
#
# The feature model is the session's logistic latent fatigue plus Gaussian window noise (10 windows
# per trial), not the full synthetic sEMG chain: that keeps 3,360 fits to a few seconds, and the
# noise axis is calibrated against the chain — the default synthetic session's window spread over its
# fatigue rise (`feature_noise_ratio`) is printed below and named in the first panel.
#
# **Trust flags** (`repro.fatigue.fatigue_onset`): the inflection lies inside the trials, the cubic
# rises through it, and the cubic explains the per-trial means better than a constant (F-test,
# p < 0.01). The bottom row shows how wrong the *trusted* answers still are.
#
# **The synthetic session draws its true onset from [0.4, 0.65] of the session**
# (`repro.synthetic.session.make_session`), meant to be an onset the paper's method can find; the
# range of true onsets where it does (median |error| ≤ 1.5 trials and ≥ 90 % of runs trusted, at the
# generator's width of 2 trials and its measured noise) is printed below beside the draw range, and
# the claims rows say whether the draw range lies inside it. Outside it the method, not the data, is
# the limit — which is what this notebook shows instead of avoiding it.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored), make figures passes figures/

# %%
from repro.experiments.claims import claims_frame
from repro.experiments.fatigue_learning import (
    feature_noise_ratio,
    onset_analysis,
    onset_error_grid,
    onset_error_summary,
    onset_grid_axes,
    onset_limits_claims,
    onset_trials,
    reliable_onsets,
)
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_onset_limits
from repro.synthetic.session import make_session

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir)
use_style()
grid = onset_grid_axes(p.quick)
runs = onset_error_grid(grid["onsets"], grid["widths"], grid["noises"], n_seeds=grid["n_seeds"], seed=p.seed)
summary = onset_error_summary(runs)
default = onset_trials(seed=p.seed, quick=p.quick)
noise_ratio = feature_noise_ratio(onset_analysis(default), default)
print(f"{len(runs)} fits over {len(summary)} cells; default synthetic session: noise ratio {noise_ratio:.2f}")
session = make_session(p.seed)
claims = claims_frame(
    onset_limits_claims(
        summary, width=session.width, noise=noise_ratio, n_trials=session.n_trials, quick=p.quick
    )
)

# %%
n_noises = summary.noise.nunique()
fig, axes = figure_grid(
    (3, n_noises), figsize=(3.6 * n_noises + 1, 9), sharex=True, sharey=True, engine="constrained"
)
cells = draw_onset_limits(axes, summary, noise_mark=noise_ratio)
save_figure(
    fig,
    "fatigue_learning_app03_onset_limits",
    {"cells": cells, "claims": claims},
    p.output_dir,
    allow_nan=["median_abs_error_trials", "median_abs_error_trusted_trials"],
)

# %% [markdown]
# The reliable true onsets at the generator's width (2 trials), for each noise level of the grid,
# against the generator's default draw range:

# %%
n = session.n_trials
width = session.width if session.width in grid["widths"] else grid["widths"][0]
print(f"default draw range: {0.4 * n:.1f}..{0.65 * n:.1f} of {n} trials (0.40..0.65 of the session)")
for noise in grid["noises"]:
    ok = reliable_onsets(summary, width=width, noise=noise)
    span = f"{ok.min():g}..{ok.max():g} ({ok.min() / n:.2f}..{ok.max() / n:.2f})" if ok.size else "none"
    print(f"width {width:g}, noise {noise:g}: reliable true onsets {span}")
summary

# %% [markdown]
# **Reading the maps.** The cubic's inflection recovers the onset only in the middle of the session;
# toward either end it returns an inflection pulled toward the middle or outside the trials. The trust
# flags catch most of those failures when the transition is sharp (width 1–2 trials: share trusted near
# 0 at the ends) but not when it is wide (width 4–6), where trusted answers near the ends are still
# many trials off (bottom row): a trusted flag is necessary, not sufficient.

# %% [markdown]
# The claims rows (findings of ours: the paper states no range): the reliable range of true onsets at
# the grid cell nearest the default session's width and noise.  Goal, stated before the grid:
# reliable over the generator's draw range [0.4, 0.65].  Where the rows fail, the generator draws
# onsets the method cannot find reliably (printed above).

# %%
claims
