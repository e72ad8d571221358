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
# # Paper 2, Fig. 5 — the body-segment skeleton
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. II-C,
# Fig. 5: the Kinect Studio view of the skeleton).  We draw the skeleton from our synthetic
# Kinect stream (`repro.synthetic.human.skeleton_stream`, 30 Hz, 3 mm noise) in the camera's
# frame, front view (camera x, y) and top view (camera x, depth z), one frame per pose: the three
# poses of the manipulability experiment (III-B) and the four of the multi-metric experiment (III-D).
#
# **Where we differ from the paper.** The paper shows a screenshot of a real person; ours is a
# synthetic 21-joint stick figure whose right arm follows the poses' joint angles.  The person
# stands 1.7 m from the camera with the shoulder line at 45° (Sec. III-B), the geometry App. B's
# Eq. (1) assumes; the sideways medium pose turns the torso 90° more.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
poses: list = ["HMP", "MMP", "LMP", "D_LMP", "D_MMP", "D_MMP_SIDEWAYS", "D_HMP"]
seconds_per_pose: float = 4.0  # quick mode holds each pose 2 s

# %%
import matplotlib.pyplot as plt
import numpy as np

from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.synthetic.human import BONES, POSES, skeleton_stream

p = check_parameters(
    seed=seed, quick=quick, output_dir=output_dir, poses=poses, seconds_per_pose=seconds_per_pose
)
use_style()
hold_s = 2.0 if p.quick else p.seconds_per_pose  # same stream and frames, shorter holds
stream = skeleton_stream([(name, hold_s) for name in p.poses], seed=p.seed, dropout_rate=0.0)
data = stream.pose_snapshot(p.poses)
frames = data.groupby("pose", sort=False)["frame"].first()

# %%
fig, axes = plt.subplots(2, len(p.poses), figsize=(2.0 * len(p.poses), 6), sharey="row")
for col, name in enumerate(p.poses):
    f = stream.frame(frames[name])
    for row, (i, j, label) in enumerate([(0, 1, "camera y (m)"), (0, 2, "camera depth z (m)")]):
        ax = axes[row, col]
        for a, b in BONES:
            right_arm = {a, b} <= {"shoulder_right", "elbow_right", "wrist_right"}
            ax.plot(
                [f[a][i], f[b][i]],
                [f[a][j], f[b][j]],
                color="tab:red" if right_arm else "0.35",
                lw=2.2 if right_arm else 1.3,
            )
        pts = np.array(list(f.values()))
        ax.plot(pts[:, i], pts[:, j], "o", ms=2.5, color="k")
        ax.set_aspect("equal")
        ax.xaxis.set_major_locator(plt.MaxNLocator(3))
        ax.set_xlabel("camera x (m)")
        if col == 0:
            ax.set_ylabel(label)
        if row == 0:
            ax.set_title(f"{name}\n{POSES[name].description.split(':')[0]}", fontsize=7)
        if row == 1:
            ax.invert_yaxis()  # the camera looks along +z: nearer is up
fig.suptitle("Synthetic Kinect skeleton, one frame per pose (right arm in red)")
fig.tight_layout()
save_figure(fig, "arbitration_fig05_skeleton", data, p.output_dir)

# %%
data.pivot_table(index="pose", columns="joint", values="y_m").loc[
    p.poses, ["shoulder_right", "elbow_right", "wrist_right"]
]
