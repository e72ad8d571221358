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
# # Paper 1, Fig. 10 — the pen path of Baxter executing the learned task, and the paper's claim
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 5.3.
# The seven joint trajectories learned with the fatigue-weighted GMM (Figs. 8-9,
# `repro.learning`) are replayed on Baxter in PyBullet (`repro.sim.baxter`, kinematic replay) and
# the pen tip is recorded: rest on O -> A -> around O -> B -> around O -> C -> back onto O.
# (a) the path in 3-D with the circles A, B, C on the table and the stacked-cylinder obstacle O;
# (b) the top view, with the same pipeline learned with equal weights and the clean reference.
#
# **The claim, measured.** The paper says the weighted model's trajectory is "much closer to that
# of the desirable condition where little fatigue exists". Our synthetic sessions know that
# condition (the clean reference), so we measure the RMSE of the reproduction to it (after DTW onto
# the reference's clock) in joint space and along the pen path, weighted vs equal weights, on the
# default seed and (full mode) on 20 seeds. The goal was a ratio <= 0.8 on the default seed
# and < 1 on at least 18 of 20 seeds; the tables below give what we measure, met or not.
#
# **Where we differ from the paper.** Synthetic demonstrations and a kinematic replay in
# simulation (no real Baxter); the paper reports no numbers for its claim.  The trials are selected
# around the onset of fatigue estimated from the session's synthetic sEMG as in Fig. 6 (AIE of band
# [0, 10) Hz on the biceps channel, cubic inflection: `repro.learning.select_trials`); the weights
# are the paper's 0.9 ... 0.2.  "Does not hit the obstacle": no link penetrates O, and the
# pen penetrates it by less than 1 mm while the tip is more than 2 cm from the rest place (the pen
# starts and ends resting on O's top by design; how far it presses into it there is reported apart).

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # repro.synthetic.demonstrations.make_demonstrations(make_session(seed))
rate_hz = 50.0  # joint-recording rate, Hz
n_seeds = 20  # seeds of the claim's sweep (0 .. n_seeds - 1)
sweep_rate_hz = 25.0  # recording rate in the sweep, Hz (halves its ~4 min at 50 Hz; same pipeline)
n_components = 16  # Gaussian components per joint (paper 1: 16)

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.learning import claim_over_seeds, session_claim
from repro.plotting import save_figure, use_style
from repro.sim.scene import CIRCLES

use_style()
if quick:
    rate_hz = 25.0  # fewer samples, same pipeline
    n_seeds = 0  # no sweep: its table is the default seed's row (claim_over_seeds loops session_claim)
claim = session_claim(seed, rate_hz=rate_hz, n_components=n_components)
scene = claim.demonstrations.scene

# %%
frames = [
    pd.DataFrame(
        {"model": name, "sample": np.arange(len(tip)), "x_m": tip[:, 0], "y_m": tip[:, 1], "z_m": tip[:, 2]}
    )
    for name, tip in claim.tips.items()
]
frames.append(
    pd.DataFrame(
        {
            "model": [f"circle_{c}" for c in CIRCLES],
            "sample": 0,
            "x_m": [scene.circle_centers[c][0] for c in CIRCLES],
            "y_m": [scene.circle_centers[c][1] for c in CIRCLES],
            "z_m": [scene.circle_centers[c][2] for c in CIRCLES],
        }
    )
)
data = pd.concat(frames, ignore_index=True)

fig = plt.figure(figsize=(11, 4.8))
ax3 = fig.add_subplot(1, 2, 1, projection="3d")
ax2 = fig.add_subplot(1, 2, 2)
angle = np.linspace(0, 2 * np.pi, 60)
ox, oy = scene.obstacle_xy
for r, z0, z1 in scene.cylinders():  # the obstacle O
    for z in (z0, z1):
        ax3.plot(ox + r * np.cos(angle), oy + r * np.sin(angle), np.full_like(angle, z), color="0.4", lw=0.8)
    for a in angle[::10]:
        ax3.plot([ox + r * np.cos(a)] * 2, [oy + r * np.sin(a)] * 2, [z0, z1], color="0.6", lw=0.5)
ax2.add_patch(plt.Circle((ox, oy), scene.obstacle_radii[0], color="0.6", alpha=0.5, label="obstacle O"))
for c in CIRCLES:
    cx, cy, cz = scene.circle_centers[c]
    ax3.plot(
        cx + scene.circle_radius * np.cos(angle),
        cy + scene.circle_radius * np.sin(angle),
        np.full_like(angle, cz),
        color="tab:green",
        lw=1.2,
    )
    ax3.text(cx, cy, cz + 0.01, c, color="tab:green")
    ax2.add_patch(plt.Circle((cx, cy), scene.circle_radius, fill=False, color="tab:green", lw=1.2))
    ax2.text(cx + 0.035, cy, c, color="tab:green", va="center")
ax2.text(ox, oy, "O", ha="center", va="center")
styles = {
    "reference": dict(color="0.3", lw=2.4, alpha=0.5, label="clean reference"),
    "equal": dict(color="tab:blue", lw=0.9, label="equal weights"),
    "weighted": dict(color="tab:red", lw=1.3, label="fatigue-weighted (learned)"),
}
for name, style in styles.items():
    tip = claim.tips[name]
    if name != "equal":
        ax3.plot(tip[:, 0], tip[:, 1], tip[:, 2], **style)
    ax2.plot(tip[:, 0], tip[:, 1], **style)
ax3.set_xlabel("x (m)")
ax3.set_ylabel("y (m)")
ax3.set_zlabel("z (m)")
ax3.set_title("(a) pen tip executing the learned task")
ax3.view_init(elev=28, azim=-125)
ax2.set_aspect("equal")
ax2.set_xlabel("x (m)")
ax2.set_ylabel("y (m)")
ax2.set_title("(b) top view")
ax2.legend(loc="upper left", fontsize=7)
fig.tight_layout()
save_figure(fig, "fatigue_learning_fig10_pen_path", data, output_dir)

# %% [markdown]
# Pokes (closest approach of the pen tip to each circle's centre, m) and obstacle clearance (m):

# %%
claim.pokes.pivot(index="circle", columns="model", values="distance_m")

# %%
claim.clearance

# %% [markdown]
# The claim on the default seed: RMSE to the clean reference, weighted vs equal weights
# (ratio < 1: the fatigue weights bring the reproduction closer to the desirable condition).

# %%
pd.Series(claim.summary())

# %% [markdown]
# The claim over seeds (full mode: 20 seeds at the recording rate of the parameters; each row a
# different session: onset, trials, demonstrations).

# %%
if n_seeds:
    sweep = claim_over_seeds(
        range(n_seeds), rate_hz=sweep_rate_hz, check_obstacle=False, n_components=n_components
    )
else:
    sweep = pd.DataFrame([claim.summary()])
cols = [
    "seed",
    "onset",
    "joint_rmse_weighted_rad",
    "joint_rmse_equal_rad",
    "ratio_joint",
    "pen_rmse_weighted_m",
    "pen_rmse_equal_m",
    "ratio_pen",
    "worst_poke_weighted_m",
]
sweep[cols]

# %%
pd.Series(
    {
        "seeds": len(sweep),
        "joint ratio < 1": int((sweep.ratio_joint < 1).sum()),
        "pen ratio < 1": int((sweep.ratio_pen < 1).sum()),
        "median joint ratio": float(sweep.ratio_joint.median()),
        "median pen ratio": float(sweep.ratio_pen.median()),
        "worst poke, weighted (m)": float(sweep.worst_poke_weighted_m.max()),
    }
)

# %% [markdown]
# **Why the pen-path ratio is close to 1 with 16 components.** The same pipeline learned from six
# copies of the *clean* reference already misses it (the GMR of 16 Gaussians cannot follow every
# turn of a 20 s, four-move task): that floor is of the size of the fatigue effect on the pen path,
# while a plain weighted average of the aligned demonstrations (no model) shows what the weights
# alone would buy.  Full mode also repeats the default seed with 32 components (not the paper's).

# %%
from repro.learning import aligned_rmse, learn_trajectory
from repro.sim.baxter import Baxter

demos = claim.demonstrations
dt = 1.0 / demos.rate_hz
floor = learn_trajectory([demos.reference_joints] * 6, np.ones(6), dt, n_components=n_components)
rows = []
with Baxter(pen_offset=demos.pen_offset) as robot:
    rows.append(
        dict(
            what=f"GMR-{n_components} floor (learned from 6 x clean reference)",
            joint_rmse_rad=aligned_rmse(floor.joints, demos.reference_joints),
            pen_rmse_m=aligned_rmse(robot.tip_path(floor.joints), demos.reference_tip),
        )
    )
    for name, learned in (("weighted", claim.comparison.weighted), ("equal", claim.comparison.equal)):
        w = learned.weights / learned.weights.sum()
        avg = np.einsum("i,inj->nj", w, learned.aligned)
        rows.append(
            dict(
                what=f"plain {name} average of the aligned trials (no model)",
                joint_rmse_rad=aligned_rmse(avg, demos.reference_joints),
                pen_rmse_m=aligned_rmse(robot.tip_path(avg), demos.reference_tip),
            )
        )
if not quick:
    more = session_claim(seed, rate_hz=rate_hz, n_components=32, check_obstacle=False).summary()
    rows.append(
        dict(
            what="32 components: weighted",
            joint_rmse_rad=more["joint_rmse_weighted_rad"],
            pen_rmse_m=more["pen_rmse_weighted_m"],
        )
    )
    rows.append(
        dict(
            what="32 components: equal",
            joint_rmse_rad=more["joint_rmse_equal_rad"],
            pen_rmse_m=more["pen_rmse_equal_m"],
        )
    )
pd.DataFrame(rows)
