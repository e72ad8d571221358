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

# %%

# %% [markdown]
# # Paper 2, Fig. 1 — the task: human and robot exert a constant force on a horizontal surface
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Fig. 1, Sec. III).
# Left: our simulated scene — a KUKA iiwa 7 R800 (URDF written by `repro.sim.iiwa` from KUKA's
# published dimensions, 0.34/0.40/0.40/0.126 m) with a tool pressing on a table (PyBullet,
# TinyRenderer, headless).  Right: the graph of the figure — the desired force (pink), the
# robot's end-point force (orange) and the combined force (red) — from the multi-metric
# experiment run in closed loop (`repro.experiments.closed_loop.run_experiment("multi_metric")`: simulated
# person, EMG, skeleton, FSM and impedance control), one loop of the four poses (80 s).
#
# **Where we differ from the paper.** The paper's Fig. 1 is a drawing with a schematic graph; ours
# is a simulation with a simulated person (`repro.experiments.closed_loop.SimulatedPerson`) instead of a
# subject and a render instead of the drawing.  The robot's force is the z component of the
# impedance law (stable form −D v), the combined force the sum of the contact normal forces.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # simulated person and robot
duration_s = 80.0
quick_duration_s = 20.0

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import claims, control_frame
from repro.experiments.closed_loop import experiment, run_experiment
from repro.plotting import save_figure, use_style
from repro.sim.iiwa import IiwaScene

use_style()
if quick:
    duration_s = quick_duration_s
result = run_experiment(experiment("multi_metric", duration_s=duration_s), seed=seed)
with IiwaScene() as scene:
    image = scene.render(480 if not quick else 240, 360 if not quick else 180)

# %%
c = result.control
fig, (ax_img, ax) = plt.subplots(1, 2, figsize=(11, 3.8), gridspec_kw={"width_ratios": [1, 1.6]})
ax_img.imshow(image)
ax_img.set_axis_off()
ax_img.set_title("simulated scene: iiwa 7 R800, tool, table")
ax.axhline(result.config.desired_force_n, color="tab:pink", lw=1.5, label="desired force")
ax.plot(c["t"], c["robot_force"], color="tab:orange", lw=1.3, label="robot end-point force")
ax.plot(c["t"], c["measured_force"], color="tab:red", lw=1.0, label="combined force (measured)")
ax.set_xlabel("time (s)")
ax.set_ylabel("force (N)")
ax.set_ylim(-2, 90)
ax.legend(loc="upper right")
ax.set_title("desired, robot and combined force")
fig.tight_layout()
frame = control_frame(result)[["t", "desired_force", "robot_force", "measured_force", "human_force", "a"]]
save_figure(fig, "arbitration_fig01_task", frame, output_dir)

# %%
claims(result)
