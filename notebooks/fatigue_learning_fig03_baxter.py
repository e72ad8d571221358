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
# # Paper 1, Fig. 3 — the Baxter robot
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 5.1.
# Baxter (the `baxter_description` URDF of the `example-robot-data` package) rendered headless in
# PyBullet (DIRECT mode, TinyRenderer via `getCameraImage`), right arm in the IK rest pose with a
# pen on its gripper.  Right: the same robot with the seven right-arm joints labelled with the
# paper's names (S0, S1, E0, E1, W1, W2, W3 = the URDF's s0, s1, e0, e1, w0, w1, w2).
#
# **Where we differ from the paper.** The paper's Fig. 3 is a photograph; this is a render of the
# URDF model (its meshes and colours).  The pen is our addition (a 5 cm black cylinder beyond the
# gripper's end point, Sec. 5.2's "pen fixed at the end effector").

# %% tags=["parameters"]
seed: int = 0  # rendering is deterministic; kept for a uniform interface
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
width: int = 720  # image size, px
height: int = 720

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.experiments.fatigue_learning import image_stats
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.sim.baxter import Baxter

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir, width=width, height=height)
use_style()
width, height = (320, 320) if p.quick else (p.width, p.height)  # quick: same renderer, fewer pixels
with Baxter(visual=True) as robot:
    robot.set_joints(robot.rest_pose)
    # PyBullet's yaw: 0 looks from the robot's right side (-y), 90 from its front (+x).
    full = robot.render(
        width=width, height=height, target=(0.15, -0.05, -0.30), distance=2.9, yaw=70, pitch=-12
    )
    arm = robot.render(
        width=width, height=height, target=(0.35, -0.40, 0.10), distance=1.5, yaw=20, pitch=-12
    )
    links = robot.link_positions()
    q = robot.joints()
    names = robot.paper_joint_names

# %%
fig, axes = plt.subplots(1, 2, figsize=(10, 5.2))
for ax, r, title in zip(
    axes, (full, arm), ("Baxter (rest pose, pen on the right gripper)", "right arm: the seven joints")
):
    ax.imshow(r.image)
    ax.set_title(title)
    ax.set_axis_off()
px = arm.pixels(np.array([links[n] for n in (*names, "tip")]))
for (u, v), name in zip(px, (*names, "pen tip")):
    axes[1].plot(u, v, "o", ms=4, color="yellow", mec="k")
    axes[1].annotate(
        name,
        (u, v),
        xytext=(6, -6),
        textcoords="offset points",
        color="w",
        fontsize=8,
        bbox=dict(fc="k", alpha=0.5, lw=0, pad=1),
    )
fig.tight_layout()


# One long table (panel, item, quantity, value): the panels describe different things.
rows = [
    ("camera", view, key, float(val))
    for view, r in (("robot", full), ("arm", arm))
    for key, val in image_stats(r).items()
]
for k, name in enumerate(names):
    rows += [
        ("joints", name, "angle_rad", float(q[k])),
        ("joints", name, "u_px", float(px[k, 0])),
        ("joints", name, "v_px", float(px[k, 1])),
    ]
    rows += [("joints", name, f"{axis}_m", float(links[name][i])) for i, axis in enumerate("xyz")]
rows += [("joints", "pen tip", f"{axis}_m", float(links["tip"][i])) for i, axis in enumerate("xyz")]
data = pd.DataFrame(rows, columns=["panel", "item", "quantity", "value"])
save_figure(fig, "fatigue_learning_fig03_baxter", data, p.output_dir)

# %% [markdown]
# The sidecar holds what describes the image: camera parameters and image statistics per view, and
# per joint its angle, the world position of its link frame and its pixel position in the right view
# (long format: panel, item, quantity, value).

# %%
data.pivot_table(index="item", columns="quantity", values="value").loc[list(names)]
