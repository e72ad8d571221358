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
# The pipeline of Fig. 8 (`repro.learning.learn_trajectory`: DTW, DMP targets, 16-component
# fatigue-weighted GMM and GMR, DMP rollout) for all seven joints S0, S1, E0, E1, W1, W2, W3 of a
# synthetic session; beside it the same pipeline with equal weights, the six aligned training
# trials (thin) and the clean, unfatigued reference (warped onto the learned clock by DTW).
#
# **Where we differ from the paper.** Synthetic demonstrations (the paper's are not available), so
# we can also draw the desirable trajectory and measure the errors (table below).  The modelling
# choices (weighted-likelihood EM, safe forcing scale for g = theta0, k = 1e4, 3 Hz low-pass) are
# those of Fig. 8.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # repro.synthetic.demonstrations.make_demonstrations(make_session(seed))
rate_hz = 50.0  # joint-recording rate, Hz

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.align import dtw, warp_to_reference
from repro.learning import aligned_errors, aligned_rmse, learn_trajectory, select_trials
from repro.plotting import save_figure, use_style
from repro.synthetic.demonstrations import make_demonstrations
from repro.synthetic.session import make_session

use_style()
if quick:
    rate_hz = 25.0  # fewer samples, same pipeline
session = make_session(seed)
demos = make_demonstrations(session, rate_hz=rate_hz)
selection = select_trials(session)  # onset from the session's sEMG (paper 1, Sec. 5.3)
trials = selection.trials.astype(int)
chosen = [demos.joints[t - 1] for t in trials]
dt = 1.0 / rate_hz
weighted = learn_trajectory(chosen, selection.weights, dt)
equal = learn_trajectory(chosen, np.ones(len(trials)), dt, reference=weighted.alignment.reference)
t = weighted.t
clean_on_t = warp_to_reference(
    demos.reference_joints, dtw(weighted.joints, demos.reference_joints).path, len(t)
)
names = demos.paper_joint_names

# %%
data = pd.concat(
    [
        pd.DataFrame(
            {
                "joint": name,
                "t_s": t,
                "weighted_rad": weighted.joints[:, j],
                "equal_rad": equal.joints[:, j],
                "clean_reference_rad": clean_on_t[:, j],
            }
        )
        for j, name in enumerate(names)
    ],
    ignore_index=True,
)
fig, axes = plt.subplots(4, 2, figsize=(10, 9), sharex=True)
for j, name in enumerate(names):
    ax = axes.flat[j]
    for i in range(len(trials)):
        ax.plot(t, weighted.aligned[i, :, j], color="0.75", lw=0.6)
    ax.plot(t, clean_on_t[:, j], color="0.35", lw=2.2, alpha=0.6, label="clean reference")
    ax.plot(t, equal.joints[:, j], color="tab:blue", lw=1.0, label="equal weights")
    ax.plot(t, weighted.joints[:, j], color="tab:red", lw=1.4, label="fatigue-weighted")
    ax.set_title(name)
    ax.set_ylabel("rad")
axes.flat[-1].axis("off")
axes.flat[0].legend(loc="best", fontsize=7)
for ax in axes[-1]:
    ax.set_xlabel("time (s)")
axes[2, 1].set_xlabel("time (s)")
axes[2, 1].xaxis.set_tick_params(labelbottom=True)
fig.tight_layout()
save_figure(fig, "fatigue_learning_fig09_joints", data, output_dir)

# %% [markdown]
# RMSE of each learned joint to the clean reference after one seven-joint DTW onto the reference's
# clock (rad; the last row is the Euclidean norm over the joints, the number used for the claim):

# %%
ref = demos.reference_joints
err_w, err_e = aligned_errors(weighted.joints, ref), aligned_errors(equal.joints, ref)
table = pd.DataFrame(
    {
        "joint": [*names, "all (Euclidean)"],
        "weighted_rad": [*err_w, aligned_rmse(weighted.joints, ref)],
        "equal_rad": [*err_e, aligned_rmse(equal.joints, ref)],
    }
)
table.assign(ratio=table.weighted_rad / table.equal_rad)
