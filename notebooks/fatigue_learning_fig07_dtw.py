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
# # Paper 1, Fig. 7 — three demonstrations of joint S0, before and after DTW
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 5.3.
# Three of the six trials selected around the onset of fatigue (drawn at random from the seed, at
# least one on each side of the onset) of a
# synthetic 30-trial session (`repro.synthetic.demonstrations`: Baxter's right arm, the fatigued
# trials slower, unevenly paced, deviating and trembling).  (a) the raw joint angle S0 against each
# trial's own clock: different durations, misaligned in time; (b) after exact multivariate DTW
# (`repro.align.align_demonstrations`: all seven joints share one warping; dtaidistance's C code)
# onto the time base of the first of them (`repro.experiments.fatigue_learning.dtw_example`).
#
# **Where we differ from the paper.** The demonstrations are synthetic (the paper's recordings are
# not available); the DTW is exact (no band), and we report its distances and that no band was used.
# Aligned samples are the mean of the samples DTW matches to each reference sample.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
fs: float = 50.0  # joint-recording rate of the demonstrations, Hz
channel: int = 1  # onset of fatigue: sEMG channel, 0-based (1: biceps)
band: str = "low"  # onset: subband of the AIE ("low": [0, 10) Hz, the paper's)
window_s: float = 2.0  # onset: feature window, s

# %%

from repro.experiments.claims import claims_frame
from repro.experiments.fatigue_learning import dtw_claims, dtw_example, panels_with_claims, timing_errors
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_dtw_example

p = check_parameters(
    seed=seed, quick=quick, output_dir=output_dir, fs=fs, channel=channel, band=band, window_s=window_s
)
use_style()
# quick: fewer samples (still above the 24 Hz the 8-12 Hz tremor needs)
example = dtw_example(
    p.seed, fs=25.0 if p.quick else p.fs, channel=p.channel, band=p.band, window_s=p.window_s
)

# %%
fig, axes = figure_grid((1, 2), figsize=(10, 3.6), sharey=True)
data = draw_dtw_example(axes, example)
claims = claims_frame(dtw_claims(example))
save_figure(fig, "fatigue_learning_fig07_dtw", panels_with_claims(data, claims), p.output_dir)

# %% [markdown]
# DTW distances (sqrt of the summed squared joint-space distances along the path, rad) and whether
# a band constrained the path (no band here, so never):

# %%
example.table

# %% [markdown]
# Against the generator's truth (each sample's time on the reference clock, `phase_s`): the mean
# timing error of each trial to the first on the raw clock, after stretching both to one length and
# along the DTW path, in seconds of reference time.  Goal, stated before the numbers: DTW removes
# at least half of the timing error (ratio <= 0.5); and DTW aligns better than stretching the trials
# to one length (ratio < 1).

# %%
timing_errors(example)

# %%
claims
