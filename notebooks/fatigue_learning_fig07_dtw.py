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
# onto the time base of the first of them.
#
# **Where we differ from the paper.** The demonstrations are synthetic (the paper's recordings are
# not available); the DTW is exact (no band), and we report its distances and that no band was used.
# Aligned samples are the mean of the samples DTW matches to each reference sample.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # repro.synthetic.demonstrations.make_demonstrations(make_session(seed))
rate_hz = 50.0  # joint-recording rate of the demonstrations, Hz

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.align import align_demonstrations
from repro.learning import select_trials
from repro.plotting import save_figure, use_style
from repro.synthetic.demonstrations import make_demonstrations
from repro.synthetic.session import make_session

use_style()
if quick:
    rate_hz = 25.0  # fewer samples (still above the 24 Hz the 8-12 Hz tremor needs)
session = make_session(seed)
demos = make_demonstrations(session, rate_hz=rate_hz)
selection = select_trials(session)  # onset from the session's sEMG (paper 1, Sec. 5.3)
rng = np.random.default_rng(seed)
chosen = selection.trials.astype(int)
# At random, but one before the onset, one after it and one more, so both conditions show.
first = [rng.choice(chosen[:3]), rng.choice(chosen[3:])]
shown = np.sort([*first, rng.choice([t for t in chosen if t not in first])])
raw = [demos.joints[t - 1] for t in shown]
alignment = align_demonstrations(raw, reference=0)
s0 = demos.paper_joint_names.index("S0")

# %%
rows = []
for k, trial in enumerate(shown):
    t_raw = demos.times[trial - 1]
    rows.append(pd.DataFrame({"panel": "a_raw", "trial": trial, "t_s": t_raw, "S0_rad": raw[k][:, s0]}))
    t_ref = np.arange(alignment.aligned.shape[1]) / rate_hz
    rows.append(
        pd.DataFrame({"panel": "b_dtw", "trial": trial, "t_s": t_ref, "S0_rad": alignment.aligned[k, :, s0]})
    )
data = pd.concat(rows, ignore_index=True)

fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), sharey=True)
for (panel, trial), part in data.groupby(["panel", "trial"]):
    ax = axes[0 if panel == "a_raw" else 1]
    f = session.fatigue[trial - 1]
    label = f"trial {trial} (F = {f:.2f}, {part.t_s.max():.1f} s)" if panel == "a_raw" else f"trial {trial}"
    ax.plot(part.t_s, part.S0_rad, lw=1.2, label=label)
axes[0].set_title("(a) raw demonstrations, joint S0")
axes[1].set_title(f"(b) after DTW onto trial {shown[0]}'s time base")
for ax in axes:
    ax.set_xlabel("time (s)")
    ax.legend(loc="best")
axes[0].set_ylabel("S0 (rad)")
fig.tight_layout()
save_figure(fig, "fatigue_learning_fig07_dtw", data, output_dir)

# %% [markdown]
# DTW distances (sqrt of the summed squared joint-space distances along the path, rad) and whether
# a band constrained the path (no band here, so never):

# %%
pd.DataFrame(
    {
        "trial": shown,
        "fatigue": session.fatigue[shown - 1],
        "samples": [len(r) for r in raw],
        "dtw_distance_rad": alignment.distances,
        "touches_band": [r.touches_band for r in alignment.results],
    }
)
