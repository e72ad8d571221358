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
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # repro.synthetic.demonstrations.make_demonstrations(make_session(seed))
rate_hz = 50.0  # joint-recording rate, Hz
joint = "S0"

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.patches import Ellipse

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
j = demos.paper_joint_names.index(joint)

# %%
t = weighted.t
model = weighted.models[j]
frames = []
for i, trial in enumerate(trials):
    frames.append(
        pd.DataFrame(
            {
                "panel": "a_training",
                "trial": trial,
                "weight": selection.weights[i],
                "x": t,
                "y": weighted.aligned[i, :, j],
            }
        )
    )
    frames.append(
        pd.DataFrame(
            {
                "panel": "b_samples",
                "trial": trial,
                "weight": selection.weights[i],
                "x": weighted.s,
                "y": weighted.forcing_targets[i, :, j],
            }
        )
    )
comp = pd.DataFrame(
    {
        "panel": "b_components",
        "trial": 0,
        "weight": model.weights_,
        "x": model.means_[:, 0],
        "y": model.means_[:, 1],
        "var_s": model.covariances_[:, 0, 0],
        "var_f": model.covariances_[:, 1, 1],
        "cov_sf": model.covariances_[:, 0, 1],
    }
)
frames.append(comp)
clean_t = demos.reference_times
# The clean reference has its own clock; show it warped onto the learned time base.
clean_on_t = warp_to_reference(
    demos.reference_joints, dtw(weighted.joints, demos.reference_joints).path, len(t)
)
for name, traj in (("c_weighted", weighted.joints[:, j]), ("c_equal", equal.joints[:, j])):
    frames.append(pd.DataFrame({"panel": name, "trial": 0, "weight": np.nan, "x": t, "y": traj}))
frames.append(
    pd.DataFrame(
        {"panel": "c_clean_reference_dtw", "trial": 0, "weight": np.nan, "x": t, "y": clean_on_t[:, j]}
    )
)
data = pd.concat(frames, ignore_index=True)

fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
cmap = plt.get_cmap("viridis")
for i, trial in enumerate(trials):
    colour = cmap(1 - selection.weights[i])
    axes[0].plot(
        t,
        weighted.aligned[i, :, j],
        color=colour,
        lw=1,
        label=f"trial {trial}, w = {selection.weights[i]:.1f}",
    )
    axes[1].plot(weighted.s, weighted.forcing_targets[i, :, j], ".", ms=1.2, color=colour, alpha=0.5)
    axes[2].plot(t, weighted.aligned[i, :, j], ":", color=colour, lw=0.9)
for k in range(model.n_components):
    vals, vecs = np.linalg.eigh(model.covariances_[k])
    angle = np.degrees(np.arctan2(vecs[1, -1], vecs[0, -1]))
    axes[1].add_patch(
        Ellipse(
            model.means_[k],
            4 * np.sqrt(vals[-1]),
            4 * np.sqrt(vals[0]),
            angle=angle,
            facecolor="tab:red",
            alpha=0.15 + 2 * model.weights_[k],
            edgecolor="tab:red",
        )
    )
axes[1].plot(weighted.s, weighted.forcing[:, j], color="k", lw=1.2, label="GMR f(s)")
axes[2].plot(
    t, clean_on_t[:, j], color="0.5", lw=2.5, alpha=0.6, label="clean reference (DTW onto this clock)"
)
axes[2].plot(t, equal.joints[:, j], color="tab:blue", lw=1.2, label="equal weights")
axes[2].plot(t, weighted.joints[:, j], color="tab:red", lw=1.6, label="fatigue-weighted")
axes[0].set_title(f"(a) training data, joint {joint} (DTW-aligned)")
axes[1].set_title(f"(b) {model.n_components} weighted Gaussian components")
axes[2].set_title("(c) regenerated trajectory, training samples dotted")
axes[0].set_xlabel("time (s)")
axes[0].set_ylabel(f"{joint} (rad)")
axes[1].set_xlabel("phase s")
axes[1].set_ylabel("forcing term f")
axes[2].set_xlabel("time (s)")
axes[2].set_ylabel(f"{joint} (rad)")
axes[0].legend(loc="best", fontsize=7)
axes[1].legend(loc="best")
axes[2].legend(loc="best", fontsize=7)
fig.tight_layout()
save_figure(
    fig, "fatigue_learning_fig08_wgmm", data, output_dir, allow_nan=["weight", "var_s", "var_f", "cov_sf"]
)

# %% [markdown]
# Error of the regenerated S0 (and of all seven joints) to the clean reference, after one
# seven-joint DTW onto the reference's time base (rad):

# %%
ref = demos.reference_joints
pd.DataFrame(
    {
        "model": ["fatigue-weighted", "equal weights"],
        f"{joint}_rmse_rad": [aligned_errors(weighted.joints, ref)[j], aligned_errors(equal.joints, ref)[j]],
        "all_joints_rmse_rad": [aligned_rmse(weighted.joints, ref), aligned_rmse(equal.joints, ref)],
    }
)

# %% [markdown]
# Eq. (9) read literally: multiplying numerator and denominator by MF_j leaves the responsibilities
# (and so Eq. 10's means) unchanged -- the largest change over all samples and components:

# %%
X = np.column_stack([np.tile(weighted.s, len(trials)), weighted.forcing_targets[:, :, j].reshape(-1)])
gamma = model.predict_proba(X)
mf = np.repeat(selection.weights, len(weighted.s))[:, None]
literal = (mf * gamma) / (mf * gamma).sum(axis=1, keepdims=True)
float(np.max(np.abs(literal - gamma)))
