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
#
# **Where we differ from the paper.** The data are synthetic (the paper's recordings are not public), so
# the true onset is known and drawn beside the estimate. The paper gives neither how its fatigue factors
# are computed nor how the six trials are chosen: our factor is 1 − 0.9 × (cubic − min) / (max − min)
# over the observed trials (1 for the least fatigued trial, 0.1 for the most), and the trials are spread
# evenly over each side of the OF (first and last included). The paper plots only the smoothed curve;
# we also show the 2 s window values it is fitted to and their per-trial means.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # repro.synthetic.semg (30 trials, known onset)
window_s = 2.0
band = 0
method = "desa1"

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.fatigue import fatigue_onset, feature_by_trial, trial_weights
from repro.plotting import save_figure, use_style
from repro.synthetic.semg import semg_session

use_style()
# quick: the first 10 s of each trial (5 windows), same chain
data = semg_session(seed, max_duration_s=10.0 if quick else None)
feature = feature_by_trial(
    data.recordings, data.fs, channel=data.biceps_channel, band=band, window_s=window_s, method=method
)
onset = fatigue_onset(feature.trial, feature.value)
weights = trial_weights(onset)
paper = trial_weights(onset, preset="paper")
print(
    f"onset of fatigue: estimated {onset.onset:.2f}, true {data.onset_trial:.2f} "
    f"(error {onset.onset - data.onset_trial:+.2f} trials); cubic coefficients c0..c3 = "
    f"{np.round(onset.coefficients, 5).tolist()}; mean masked share {feature.invalid_fraction.mean():.3f}"
)

# %%
means = feature.groupby("trial").value.mean()
fine = np.linspace(1, data.session.n_trials, 300)
selected = weights.as_frame().assign(paper_weight=paper.weights)

fig, (ax, bx) = plt.subplots(2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
jitter = feature.t_start / feature.groupby("trial").t_start.transform("max").clip(lower=1) * 0.6 - 0.3
ax.scatter(feature.trial + jitter, feature.value, s=5, color="0.7", label="AIE, 2 s windows")
ax.plot(means.index, means.values, "o", color="tab:blue", ms=4, label="per-trial mean")
ax.plot(fine, onset.polynomial(fine), color="k", lw=1.8, label="cubic fit")
ax.axvline(onset.onset, color="tab:red", lw=1.4, label=f"OF (cubic inflection) = {onset.onset:.1f}")
ax.axvline(data.onset_trial, color="tab:red", ls=":", lw=1.4, label=f"true onset = {data.onset_trial:.1f}")
for i, r in selected.reset_index(drop=True).iterrows():
    y = onset.polynomial(r.trial)
    ax.plot(r.trial, y, "D", color="tab:orange", ms=7, zorder=5)
    ax.annotate(
        f"{r.weight:.2f}\n({r.paper_weight:.1f})",
        (r.trial, y),
        textcoords="offset points",
        xytext=(0, 10) if i % 2 == 0 else (0, -30),
        ha="center",
        fontsize=7,
    )
ax.set_ylabel("AIE band 0-10 Hz, channel 2 (counts)")
top = np.percentile(feature.value, 99.5)
ax.set_ylim(0, 1.25 * top)
ax.legend(loc="upper left", ncol=2)
ax.set_title("selected trials (diamonds): our factor (paper's preset weight)")

bx.plot(onset.trials, weights.factors, "o-", color="tab:green", ms=3, label="fatigue factor (ours)")
bx.plot(
    data.truth.trial, 1 - data.truth.fatigue, color="k", ls="--", lw=1, label="1 - latent fatigue (truth)"
)
bx.plot(paper.trials, paper.weights, "D", color="tab:orange", label="paper preset weights")
bx.axvline(onset.onset, color="tab:red", lw=1.4)
bx.set_xlabel("trial")
bx.set_ylabel("weight")
bx.set_ylim(0, 1.1)
bx.legend(loc="lower left")
fig.tight_layout()

sidecar = {
    "windows": feature[["trial", "t_start", "value", "invalid_fraction"]],
    "fit": pd.DataFrame(
        {
            "trial": onset.trials,
            "fitted": onset.fitted,
            "factor": weights.factors,
            "truth_fatigue": data.truth.fatigue.to_numpy(),
            "onset": onset.onset,
            "true_onset": data.onset_trial,
        }
    ),
    "selected": selected.astype({"before_onset": int}),
}
save_figure(fig, "fatigue_learning_fig06_onset", sidecar, output_dir)

# %%
selected
