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
# # Paper 1, appendix figure (not in the paper) — the 30 synthetic demonstrations, coloured by fatigue
#
# Sec. 5.2 of *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG
# Signals* records Baxter's seven right-arm joint angles in 30 demonstrations of A → O → B → O →
# C → O.  We have no recording, so `repro.synthetic.demonstrations.make_demonstrations` generates
# them from one teaching session (`repro.synthetic.session.make_session(seed)`, the same latent
# fatigue that drives the synthetic sEMG): a clean reference pen path solved by IK on Baxter, then
# per trial a fatigue-dependent time warp (slower, more uneven), a smooth path deviation and an
# 8-12 Hz tremor, mapped to joint space and checked by replaying the joints on the robot.
#
# Top: the seven joint angles of every trial (colour = latent fatigue) and the clean reference
# (black).  Bottom: the pen paths seen from above and from the side, and what the truth says
# fatigue does: 8-12 Hz tremor power of the pen tip and mean distance from the reference path,
# per trial.
#
# **Where we differ from the paper.** Everything here is synthetic (the paper's raw demonstrations
# are not published); the fatigue model is ours (see the module docstring).  Traces are drawn at
# 10 Hz (every 5th sample of the 50 Hz recording) to keep the sidecar small; the tremor and
# deviation panels are computed at the full rate.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
fs: float = 50.0  # joint-recording rate, Hz
n_trials: int = 30  # trials of the session

# %%
import matplotlib.pyplot as plt
import numpy as np
from matplotlib import cm, colors

from repro.experiments.fatigue_learning import demonstration_summary, demonstration_traces
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.synthetic.demonstrations import make_demonstrations
from repro.synthetic.session import make_session

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir, fs=fs, n_trials=n_trials)
use_style()
session = make_session(p.seed, n_trials=8 if p.quick else p.n_trials)  # quick: fewer trials, same generator
demos = make_demonstrations(session, fs=p.fs)
step = int(round(p.fs / 10))  # draw at 10 Hz
summary = demonstration_summary(demos)

# %%
norm = colors.Normalize(0, 1)
cmap = plt.get_cmap("plasma")
fig = plt.figure(figsize=(12, 9))
grid = fig.add_gridspec(3, 4, height_ratios=[1, 1, 1.1])
joint_axes = [fig.add_subplot(grid[k // 4, k % 4]) for k in range(7)]
for q, t, f in zip(demos.joints, demos.times, demos.fatigue):
    for k, ax in enumerate(joint_axes):
        ax.plot(t[::step], q[::step, k], color=cmap(norm(f)), lw=0.7, alpha=0.8)
for k, ax in enumerate(joint_axes):
    ax.plot(demos.reference_times[::step], demos.reference_joints[::step, k], "k", lw=1.4)
    ax.set_title(f"{demos.paper_joint_names[k]} ({demos.joint_names[k]})")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("angle (rad)")
ax_top = fig.add_subplot(grid[1, 3])
ax_side = fig.add_subplot(grid[2, 0:2])
ax_tremor = fig.add_subplot(grid[2, 2])
ax_dev = fig.add_subplot(grid[2, 3])
for tip, f in zip(demos.tip, demos.fatigue):
    ax_top.plot(tip[::step, 1], tip[::step, 0], color=cmap(norm(f)), lw=0.6, alpha=0.8)
    ax_side.plot(tip[::step, 1], tip[::step, 2], color=cmap(norm(f)), lw=0.6, alpha=0.8)
for ax, (a, b) in ((ax_top, (1, 0)), (ax_side, (1, 2))):
    ax.plot(demos.reference_tip[:, a], demos.reference_tip[:, b], "k", lw=1.2)
    ax.invert_xaxis()  # seen from the robot: its right (y < 0) to the right
scene = demos.scene
for name, c in scene.circle_centers.items():
    ax_top.add_patch(plt.Circle((c[1], c[0]), scene.circle_radius, fill=False, color="tab:red"))
    ax_top.annotate(name, (c[1], c[0]), xytext=(0, 10), textcoords="offset points", ha="center")
ax_top.add_patch(plt.Circle(scene.obstacle_xy[::-1], scene.obstacle_radii[0], color="tab:blue", alpha=0.4))
ax_top.set_aspect("equal")
ax_top.set_xlabel("y (m)")
ax_top.set_ylabel("x (m)")
ax_top.set_title("pen paths from above")
for r, z0, z1 in scene.cylinders():
    ax_side.add_patch(
        plt.Rectangle((scene.obstacle_xy[1] - r, z0), 2 * r, z1 - z0, color="tab:blue", alpha=0.4)
    )
ax_side.axhline(scene.table_top_z, color="0.5", lw=1)
ax_side.set_aspect("equal")
ax_side.set_xlabel("y (m)")
ax_side.set_ylabel("z (m)")
ax_side.set_title("pen paths from the front (table and O)")

trials = np.arange(1, demos.n_trials + 1)
ax_tremor.scatter(trials, summary.tremor_rms_mm, c=demos.fatigue, cmap=cmap, norm=norm, s=14)
ax_tremor.plot(trials, demos.tremor_rms_m * 1e3, "k--", lw=1, label="truth")
ax_tremor.set_xlabel("trial")
ax_tremor.set_ylabel("8-12 Hz tip tremor, RMS (mm)")
ax_tremor.legend()
ax_dev.scatter(trials, summary.mean_distance_mm, c=demos.fatigue, cmap=cmap, norm=norm, s=14)
ax_dev.set_xlabel("trial")
ax_dev.set_ylabel("mean distance to reference path (mm)")
fig.subplots_adjust(hspace=0.55, wspace=0.45, right=0.9)
fig.colorbar(
    cm.ScalarMappable(norm=norm, cmap=cmap),
    cax=fig.add_axes([0.925, 0.11, 0.012, 0.77]),
    label="latent fatigue of the trial",
)
# One table: every 10 Hz sample of every trial with its trial's summary repeated alongside.
data = demonstration_traces(demos, step).merge(summary.table, on="trial", how="left", validate="many_to_one")
save_figure(fig, "fatigue_learning_app01_demonstrations", data, p.output_dir)

# %% [markdown]
# Trial 0 in the sidecar is the clean reference; each row also carries its trial's summary.  Every trial pokes
# A, B and C within a few millimetres (the circles have a 3 cm radius), while tremor and path
# deviation grow with the latent fatigue, as the generator's truth says.

# %%
summary.table.round(4)
