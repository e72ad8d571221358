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
# # Paper 1, Fig. 5 — a scene of the teaching experiment
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 5.2:
# a pen is fixed to Baxter's end effector; its rest place is on top of the obstacle O (stacked
# cylinders); dragged by the demonstrator, the pen pokes circle A, bypasses O, pokes B, bypasses O
# again, pokes C and returns to its rest place (A → O → B → O → C → O).
#
# Rendered headless in PyBullet (TinyRenderer): Baxter with the pen at rest on O (joints from our
# IK, tip error < 0.1 mm), the table, O and the circles of `repro.sim.scene.TaskScene`.  Right: a
# close-up with the clean reference pen path (`repro.synthetic.demonstrations.reference_path`)
# projected into the image.
#
# **Where we differ from the paper.** The paper's Fig. 5 is a photograph and gives no dimensions;
# ours are chosen in one place (`TaskScene`: table top 0.18 m below Baxter's base frame, O 0.15 m
# tall of three cylinders, circles of 3 cm radius on a 0.18 m ring around O) to lie inside the
# right arm's workspace with the pen held vertically.  The "bypass" is a detour around O at 5 cm
# above the table.

# %% tags=["parameters"]
seed: int = 0  # rendering is deterministic; kept for a uniform interface
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
width: int = 800  # image size, px
height: int = 600

# %%

from repro.experiments.fatigue_learning import scene_views
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_scene_views

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir, width=width, height=height)
use_style()
# quick: same renderer, fewer pixels
views = scene_views(*((360, 270) if p.quick else (p.width, p.height)))

# %%
fig, axes = figure_grid((1, 2), figsize=(11, 4.4))
data = draw_scene_views(axes, views)
save_figure(fig, "fatigue_learning_fig05_scene", data, p.output_dir)

# %% [markdown]
# The sidecar (long format: panel, item, quantity, value) holds the camera of each view with image
# statistics, the scene's points (O's top = the rest place, A, B, C) in metres and in pixels, the
# cylinders of O, the pen tip at rest with its IK error and joint angles, and the reference path
# with its pixel coordinates.

# %%
data[data.panel == "scene"].pivot_table(index="item", columns="quantity", values="value")
