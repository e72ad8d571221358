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
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.experiments.fatigue_learning import image_stats
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.sim.baxter import Baxter
from repro.sim.scene import TaskScene
from repro.synthetic.demonstrations import reference_path

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir, width=width, height=height)
use_style()
width, height = (360, 270) if p.quick else (p.width, p.height)  # quick: same renderer, fewer pixels
scene = TaskScene()
path = reference_path(scene, duration_s=20.0, fs=50.0)
with Baxter(visual=True, scene=scene) as robot:
    rest = robot.inverse_kinematics(scene.rest_position)
    robot.set_joints(rest.joints)
    wide = robot.render(
        width=width, height=height, target=(0.45, -0.30, -0.20), distance=2.3, yaw=110, pitch=-25
    )
    close = robot.render(
        width=width, height=height, target=(0.66, -0.38, -0.12), distance=0.95, yaw=110, pitch=-38
    )
    tip = robot.tip_position()
points = {"O": scene.rest_position, **scene.circle_centers}

# %%
fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
for ax, r, title in zip(
    axes,
    (wide, close),
    ("Baxter, the table and the obstacle O", "pen at rest on O; the task path A → O → B → O → C → O"),
):
    ax.imshow(r.image)
    ax.set_title(title)
    ax.set_axis_off()
px_path = close.pixels(path.tip)
axes[1].plot(px_path[:, 0], px_path[:, 1], color="cyan", lw=1.2, alpha=0.9)
px_points = close.pixels(np.array(list(points.values())))
for (u, v), name in zip(px_points, points):
    axes[1].annotate(
        name,
        (u, v),
        xytext=(8, 8 if name != "O" else -14),
        textcoords="offset points",
        color="w",
        fontsize=10,
        weight="bold",
        bbox=dict(fc="k", alpha=0.55, lw=0, pad=1.5),
    )
axes[1].set_xlim(0, close.image.shape[1])
axes[1].set_ylim(close.image.shape[0], 0)
fig.tight_layout()


rows = [
    ("camera", view, key, float(val))
    for view, r in (("wide", wide), ("close", close))
    for key, val in image_stats(r, foreground=False).items()
]
for (name, xyz), (u, v) in zip(points.items(), px_points):
    rows += [("scene", name, f"{axis}_m", float(xyz[i])) for i, axis in enumerate("xyz")]
    rows += [("scene", name, "u_px", float(u)), ("scene", name, "v_px", float(v))]
for i, (radius, z0, z1) in enumerate(scene.cylinders()):
    rows += [
        ("scene", f"cylinder {i + 1}", "radius_m", radius),
        ("scene", f"cylinder {i + 1}", "z_bottom_m", z0),
        ("scene", f"cylinder {i + 1}", "z_top_m", z1),
    ]
rows += [("pen", "tip", f"{axis}_m", float(tip[i])) for i, axis in enumerate("xyz")]
rows += [("pen", "tip", "ik_error_m", rest.error_m)]
rows += [("pen", name, "angle_rad", float(a)) for name, a in zip(robot.paper_joint_names, rest.joints)]
data = pd.DataFrame(rows, columns=["panel", "item", "quantity", "value"])
path_frame = pd.DataFrame(
    {
        "t_s": path.times,
        "x_m": path.tip[:, 0],
        "y_m": path.tip[:, 1],
        "z_m": path.tip[:, 2],
        "u_px": px_path[:, 0],
        "v_px": px_path[:, 1],
    }
)
long_path = path_frame.melt(id_vars="t_s", var_name="quantity", value_name="value")
long_path = long_path.assign(panel="path", item="t=" + long_path.t_s.map("{:.2f}".format) + "s")
data = pd.concat([data, long_path[["panel", "item", "quantity", "value"]]], ignore_index=True)
save_figure(fig, "fatigue_learning_fig05_scene", data, p.output_dir)

# %% [markdown]
# The sidecar (long format: panel, item, quantity, value) holds the camera of each view with image
# statistics, the scene's points (O's top = the rest place, A, B, C) in metres and in pixels, the
# cylinders of O, the pen tip at rest with its IK error and joint angles, and the reference path
# with its pixel coordinates.

# %%
data[data.panel == "scene"].pivot_table(index="item", columns="quantity", values="value")
