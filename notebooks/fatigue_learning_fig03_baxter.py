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

from repro.experiments.fatigue_learning import baxter_views
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_baxter_views

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir, width=width, height=height)
use_style()
# quick: same renderer, fewer pixels
views = baxter_views(*((320, 320) if p.quick else (p.width, p.height)))

# %%
fig, axes = figure_grid((1, 2), figsize=(10, 5.2))
data = draw_baxter_views(axes, views)
save_figure(fig, "fatigue_learning_fig03_baxter", data, p.output_dir)

# %% [markdown]
# The sidecar holds what describes the image: camera parameters and image statistics per view, and
# per joint its angle, the world position of its link frame and its pixel position in the right view
# (long format: panel, item, quantity, value).

# %%
data[data.panel == "joints"].pivot_table(index="item", columns="quantity", values="value")
