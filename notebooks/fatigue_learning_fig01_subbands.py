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
# # Paper 1, Fig. 1 — subband sEMG, its envelope and the dominant amplitude (AIE)
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 2.
# A 2 s segment of MYO sEMG (channel 2, 200 Hz) is split into the bands < 10 Hz, 10–50 Hz and
# > 50 Hz (`repro.emg.subbands`: zero-phase 4th-order Butterworth); in each band the instantaneous
# amplitude (the envelope, magenta dashes) is estimated by energy separation (`repro.emg.energy_separation`,
# DESA-1) and its mean over *this 2 s segment* is the green dash-dot line
# (`repro.experiments.fatigue_learning.band_segment`).
#
# `data_source = "real"` (default): left, a **real** MYO recording — the fist gesture (`7.txt`) of the
# session folder `session_dir` (`""` = the shipped `data/myo-readings-12345-1`, A. Frančič's
# MIT-licensed dataset; any folder of `<gesture>.txt` files of the same format otherwise), 1 s into its
# first 5 s contraction; right, our **synthetic** MYO session (trial 1, the biceps channel) for
# comparison. `data_source = "synthetic"` draws the synthetic column only.
#
# **Two kinds of AIE values.** The legends show the AIE of the one 2 s segment drawn. The table
# below averages the AIE over *every* 2 s window of *every* fist contraction (the whole-contraction
# values, which `figures/README.md` quotes); the two differ because one segment is one draw of a
# noisy feature.
#
# **Where we differ from the paper.** The paper's recording (biceps, a drawing task) is not public; the real
# data here are forearm gestures, so the AIE values differ (printed below beside the paper's).
# Goal of the rows (not comparable: the recordings differ): AIE within a factor 2 of the paper's.
# DESA samples where the energy is not positive or the arccos argument leaves (−1, 1) are masked
# (gaps in the envelope), not clipped; their share is printed. Each channel's mean (the MYO's DC
# offset) is removed before filtering. DESA-1 is ill-conditioned where the band's instantaneous
# frequency is near 0 (1 − G² → 0), which shows as short spikes of the envelope; we keep them (they
# are valid by the masking rule) and report AIE as the plain mean, as the paper does.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored), make figures passes figures/
data_source: str = "real"  # real: the fist recording of session_dir beside the model; synthetic: model only
session_dir: str = ""  # empty: the shipped data/myo-readings-12345-1
channel: int = 1  # 0-based column of the real recording: the MYO's second channel ("channel 2")

# %%
from repro.experiments.claims import claims_frame
from repro.experiments.fatigue_learning import (
    aie_comparison,
    example_bands,
    example_signals,
    segment_aie,
    subband_claims,
)
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_subbands

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    data_source=data_source,
    session_dir=session_dir,
    channel=channel,
)
use_style()
signals = example_signals(
    p.data_source, session_dir=p.session_dir, seed=p.seed, channel=p.channel, quick=p.quick
)

# %% [markdown]
# Whole-contraction values: AIE and AIF per band, averaged over the 2 s windows of every contraction
# of the first column's recording (fist contractions for the real data), on channel 2 and over all eight
# channels, beside the paper's values for its subject (DESA-1; the Hilbert estimate for comparison).

# %%
comparison = aie_comparison(signals[0])
print(f"{signals[0].label}, whole contractions (mean over every 2 s window):")
print(comparison.to_string(index=False))

# %% [markdown]
# The figure: one 2 s segment per column. Its AIE per band (the legends) is the mean envelope of
# that segment only:

# %%
data = example_bands(signals)
print("AIE of the drawn 2 s segment (counts), per band:")
print(segment_aie(data).round(2).to_string())
fig, axes = figure_grid((4, len(signals)), figsize=(4.5 * len(signals), 8), sharex=True)
drawn = draw_subbands(axes, data)
claims = claims_frame(subband_claims(comparison, signals[0].label))
save_figure(
    fig,
    "fatigue_learning_fig01_subbands",
    {"bands": drawn, "claims": claims},
    p.output_dir,
    allow_nan=["envelope_counts", "aie_counts"],
)

# %% [markdown]
# On the shipped session, the real forearm recording puts most of its amplitude in the > 50 Hz band, the
# paper's biceps recording in the < 10 Hz band (39.55 against 16.81): the paper's low band likely also
# carries movement artefact of the drawing task, which a gesture recording at rest posture does not have.
# The dominant frequencies agree better (within each band), and the Hilbert estimate sits closer to the
# paper's 4.57 / 31.36 / 62.95 Hz than DESA-1, whose energy weighting favours the upper part of each band.
# The claims rows below are `not comparable`: the paper's recording is not public; each tests only
# whether our AIE is of the paper's size (within a factor 2).

# %%
claims
