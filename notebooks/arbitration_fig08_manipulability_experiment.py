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
# # Paper 2, Fig. 8 — the manipulability experiment
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. III-B).
# The person goes through the high, medium, low, medium, high, low and high manipulability poses
# (HMP, MMP, LMP, MMP, HMP, LMP, HMP) in two minutes in front of the (simulated) Kinect; only the
# manipulability module feeds the FSM (single-metric arbitration: m high → 0.1, middle → 0.5,
# low → 0.9) and the simulated KUKA iiwa 7 R800 (PyBullet, Cartesian impedance control) presses
# on the surface with a(t) · 50 N.  Skeleton 30 Hz → joint angles → Jacobian → Eq. (9) →
# sigmoid → 300-frame moving average (`repro.manipulability`); FSM and control at 200 Hz.
#
# Rows: (0) pose schedule (the paper shows photographs); (1) m, f (not measured) and a;
# (2) calculated robot force (dashed) and measured (load-cell) force (pale band).
#
# **Where we differ from the paper.** Person and skeleton are simulated (`repro.synthetic.human`).
# As in the paper's set-up the person stands in front of the camera and does not press on the
# robot, so the load cell measures the robot alone.  Eq. (3)'s `+D v` is read as damping on the
# velocity error, implemented as `−D ẋ` (a sign convention, not an unstable law); K_z = 250 N/m
# (a = 1 would give 50 N).  The FSM's dwell is counted from the start of a transition.  The
# sigmoid of Eq. (9) is centred on our arm model's medium pose, not on the paper's 1.0283
# (`repro.manipulability.MODEL_CENTER`).

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 120.0
quick_duration_s: float = 24.0  # quick: the same schedule compressed, every pose once
low: float = 0.3  # FSM interval thresholds (both metrics)
high: float = 0.7
dwell_s: float = 5.0  # minimum time in a state, from the start of the transition into it
transition_s: float = 5.0  # duration of the sigmoid transition (Eq. 1-2)

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import (
    figure_run,
    levels_visited,
)
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.plotting.arbitration import POSE_NAMES, draw_forces, draw_metrics, draw_poses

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
run = figure_run("manipulability", p)
print(run.summary)

# %%
fig, axes = plt.subplots(3, 1, figsize=(10, 7), sharex=True, gridspec_kw={"height_ratios": [0.5, 1.3, 1.3]})
draw_poses(axes[0], run.result)
axes[0].set_title(f"(0,0) HMP, MMP, LMP, MMP, HMP, LMP, HMP ({POSE_NAMES})")
draw_metrics(axes[1], run.result)
axes[1].set_title("(1,0) manipulability m, fatigue f (not measured), arbitration a")
draw_forces(axes[2], run.result, desired=False)
axes[2].set_title("(2,0) calculated robot force and measured force")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
table = run.claims_frame()
data = {"control": run.control_frame(), "claims": table}
save_figure(fig, "arbitration_fig08_manipulability_experiment", data, p.output_dir, allow_nan=["m", "f"])

# %% [markdown]
# Levels visited in order, and the measured claims: in the steady states the measured (load
# cell) force matches the calculated robot force.  The 300-frame (10 s) moving average of m
# delays every change of state by several seconds after the pose changes, as in the paper.

# %%
print("levels visited:", levels_visited(run.result))
table
