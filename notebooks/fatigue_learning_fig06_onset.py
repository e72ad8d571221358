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
# # Paper 1, Fig. 6 — the fatigue feature (AIE of band 0–10 Hz) over 30 trials, its cubic fit and the onset of fatigue
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 5.3.
# For each of the 30 demonstrations of a synthetic teaching session (`repro.synthetic.semg`, MYO-like,
# 8 channels at 200 Hz, int8), the instantaneous amplitude of the 0–10 Hz subband of channel 2 (the
# biceps) is averaged in every 2 s window (`repro.fatigue.feature_by_trial` → `repro.emg.aie_aif`,
# DESA-1). A cubic is fitted over the trials (`repro.fatigue.fatigue_onset`); its inflection is the
# onset of fatigue (OF). Three trials before and three after the OF are selected with their fatigue
# factors (`repro.fatigue.trial_weights`; the paper's weights 0.9, 0.8, 0.7, 0.4, 0.3, 0.2 as the preset).
# The chain is `repro.experiments.fatigue_learning.onset_analysis`.
#
# Knobs: `channel` (0-based), `band` (`"low"` < 10 Hz, `"mid"` 10–50 Hz, `"high"` > 50 Hz) and `window_s`
# of the feature; `data_source = "synthetic"` (default, known onset) or `"real"`: every `<n>.txt` of the
# MYO folder `session_dir` is one trial, in numeric order (`""` = the shipped session, which is a
# gesture recording without fatigue: its cubic shows how the method behaves without a trend).
#
# **Trust flags.** `fatigue_onset` says when its answer cannot be trusted: inflection outside the
# trials, cubic not rising through it, or a trend too weak against the spread (F-test of the cubic
# against a constant on the per-trial means, p < 0.01 needed). They are printed below; an untrusted
# onset is labelled so in the figure. Where the method fails is measured in
# `fatigue_learning_app03_onset_limits`.
#
# **Where we differ from the paper.** The data are synthetic (the paper's recordings are not public), so
# the true onset is known and drawn beside the estimate. The paper gives neither how its fatigue factors
# are computed nor how the six trials are chosen: our factor is 1 − 0.9 × (cubic − min) / (max − min)
# over the observed trials (1 for the least fatigued trial, 0.1 for the most), and the trials are spread
# evenly over each side of the OF (first and last included). The paper plots only the smoothed curve;
# we also show the 2 s window values it is fitted to and their per-trial means.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored), make figures passes figures/
data_source: str = "synthetic"  # synthetic: 30 trials with a known onset; real: session_dir
session_dir: str = ""  # empty: the shipped data/myo-readings-12345-1 (one trial per file)
channel: int = 1  # 0-based: the MYO's second channel, the biceps
band: str = "low"  # "low" (< 10 Hz, the paper's), "mid" (10-50 Hz), "high" (> 50 Hz)
window_s: float = 2.0  # feature window, s (the paper's 2 s)

# %%
from repro.experiments.claims import claims_frame
from repro.experiments.fatigue_learning import (
    band_claims,
    onset_analysis,
    onset_claims,
    onset_report,
    onset_sidecar,
    onset_trials,
    selection_claims,
)
from repro.experiments.realtime import load_timing, realtime_claim
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_onset

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    data_source=data_source,
    session_dir=session_dir,
    channel=channel,
    band=band,
    window_s=window_s,
)
use_style()
# quick: the first 10 s of each trial (5 windows), same chain
trials = onset_trials(p.data_source, session_dir=p.session_dir, seed=p.seed, quick=p.quick)
analysis = onset_analysis(trials, channel=p.channel, band=p.band, window_s=p.window_s)
print(onset_report(analysis, trials))

# %%
fig, axes = figure_grid((2, 1), figsize=(8, 7), sharex=True, height_ratios=[3, 2])
draw_onset(axes, analysis, trials)  # draws the panels of onset_sidecar, saved below
sidecar = onset_sidecar(analysis, trials)
claims = claims_frame(
    onset_claims(analysis, trials, quick=p.quick)
    + selection_claims(analysis, trials)
    + band_claims(trials, channel=p.channel, window_s=p.window_s)
    + [realtime_claim(load_timing())]
)
save_figure(
    fig,
    "fatigue_learning_fig06_onset",
    {**sidecar, "claims": claims},
    p.output_dir,
    allow_nan=["factor", "truth_fatigue", "onset_trial", "true_onset_trial"],
)

# %%
sidecar.get("selected", "no trials selected: the onset leaves fewer than 3 trials on a side")

# %% [markdown]
# The claims rows. On the synthetic session they are `consistency`: its true onset was placed
# mid-session by design, where the cubic's flex point can find it (App. 3 shows where it cannot).

# %%
claims
