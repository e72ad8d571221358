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
# # Paper 1, Fig. 2 — instantaneous and dominant frequencies of the subband sEMG (AIF)
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 2.
# For each subband (< 10, 10–50, > 50 Hz) of a 2 s segment of MYO channel 2 at 200 Hz, the
# instantaneous frequency is tracked by energy separation (DESA-1, `repro.emg.energy_separation`;
# the Hilbert estimate `repro.emg.hilbert_am_fm` in grey for comparison), and its mean over this 2 s
# segment is the green dash-dot line (`repro.experiments.fatigue_learning.frequency_segment`). The
# shaded strip is the band.
#
# `data_source = "real"` (default): left, the fist gesture (`7.txt`) of the MYO session folder
# `session_dir` (`""` = the shipped `data/myo-readings-12345-1`), first contraction; right, our
# **synthetic** session (trial 1, biceps channel) for comparison. `"synthetic"`: the synthetic column only.
# The table at the end averages over every 2 s window of every contraction (whole-contraction values),
# not the one segment drawn.
#
# **Where we differ from the paper.** Different subject and task (the paper's recording is not
# public; goal of the rows, not comparable: AIF within 20% of the paper's); masked DESA samples
# (non-positive energy or arccos argument outside (−1, 1)) are gaps in
# the trace, never clipped to 0 or fs/2. DESA-2 is not used: it aliases above fs/4 = 50 Hz (a 70 Hz
# tone reads 30 Hz), so it cannot track the > 50 Hz band at the MYO's rate; DESA-1 is exact to fs/2.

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
    aif_comparison,
    example_frequencies,
    example_signals,
    frequency_claims,
)
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_frequency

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

# %%
data = example_frequencies(signals)
summary = aif_comparison(signals[0])
claims = claims_frame(frequency_claims(summary, signals[0].label))
fig, axes = figure_grid((3, len(signals)), figsize=(4.5 * len(signals), 7), sharex=True)
drawn = draw_frequency(axes, data, signals[0].fs)
save_figure(
    fig,
    "fatigue_learning_fig02_instantaneous_frequency",
    {"frequencies": drawn, "claims": claims},
    p.output_dir,
    allow_nan=["f_desa1_hz"],
)

# %% [markdown]
# Dominant frequencies of the first column's recording over all 2 s windows of its contractions
# (channel 2), beside the paper's 4.57 / 31.36 / 62.95 Hz. The claims rows are `not comparable` (the
# paper's recording is not public); each tests ours within 20 % of the paper's value.

# %%
print(f"{signals[0].label}, whole contractions (mean over every 2 s window):")
print(summary.to_string(index=False))
claims
