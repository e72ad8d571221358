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
# impedance law, the combined force the sum of the contact normal forces.  We read Eq. (3)'s
# `+D v` as damping on the velocity error (reference at rest), i.e. `−D ẋ`: a sign convention,
# not an unstable law.  The FSM's dwell is counted from the start of a transition.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 80.0
quick_duration_s: float = 20.0
low: float = 0.3  # FSM interval thresholds (both metrics)
high: float = 0.7
dwell_s: float = 5.0  # minimum time in a state, from the start of the transition into it
transition_s: float = 5.0  # duration of the sigmoid transition (Eq. 1-2)

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import figure_run
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.sim.iiwa import IiwaScene

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    duration_s=duration_s,
    quick_duration_s=quick_duration_s,
    low=low,
    high=high,
    dwell_s=dwell_s,
    transition_s=transition_s,
)
use_style()
run = figure_run("multi_metric", p)
with IiwaScene() as scene:
    image = scene.render(240, 180) if p.quick else scene.render(480, 360)

# %%
c = run.result.control
fig, (ax_img, ax) = plt.subplots(1, 2, figsize=(11, 3.8), gridspec_kw={"width_ratios": [1, 1.6]})
ax_img.imshow(image)
ax_img.set_axis_off()
ax_img.set_title("simulated scene: iiwa 7 R800, tool, table")
ax.axhline(run.config.desired_force_n, color="tab:pink", lw=1.5, label="desired force")
ax.plot(c["t_s"], c["robot_force_N"], color="tab:orange", lw=1.3, label="robot end-point force")
ax.plot(c["t_s"], c["measured_force_N"], color="tab:red", lw=1.0, label="combined force (measured)")
ax.set_xlabel("time (s)")
ax.set_ylabel("force (N)")
ax.set_ylim(-2, 90)
ax.legend(loc="upper right")
ax.set_title("desired, robot and combined force")
fig.tight_layout()
columns = ["t_s", "desired_force_N", "robot_force_N", "measured_force_N", "human_force_N", "a"]
# This run is Fig. 10's: its claims are Fig. 10's rows (listed there as "Fig. 1, Fig. 10").
data = {"control": run.control_frame()[columns]}
save_figure(fig, "arbitration_fig01_task", data, p.output_dir)
