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
# (2) calculated robot force and measured (load-cell) force.
#
# **Where we differ from the paper.** Person and skeleton are simulated (`repro.synthetic.human`).
# As in the paper's set-up the person stands in front of the camera and does not press on the
# robot, so the load cell measures the robot alone.  The impedance law uses −D v (the paper's
# +D v is unstable); K_z = 250 N/m (a = 1 would give 50 N).  The sigmoid of Eq. (9) is centred on
# our arm model's medium pose, not on the paper's 1.0283 (`repro.manipulability.MODEL_CENTER`).

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # simulated person, skeleton and robot
duration_s = 120.0
quick_duration_s = 24.0

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import claims, control_frame, plot_forces, plot_metrics, plot_poses
from repro.experiments.closed_loop import experiment, run_experiment
from repro.plotting import save_figure, use_style

use_style()
config = experiment("manipulability", duration_s=duration_s)
if quick:
    # the same schedule compressed to quick_duration_s, so every pose still appears once
    scale = quick_duration_s / duration_s
    config = config.replace(duration_s=quick_duration_s, poses=tuple((p, d * scale) for p, d in config.poses))
result = run_experiment(config, seed=seed)
print(
    f"simulated {config.duration_s:g} s in {result.timing['total']:.1f} s "
    f"(real-time factor {result.real_time_factor:.1f})"
)

# %%
fig, axes = plt.subplots(3, 1, figsize=(10, 7), sharex=True, gridspec_kw={"height_ratios": [0.5, 1.3, 1.3]})
plot_poses(axes[0], result)
axes[0].set_title("(0,0) HMP, MMP, LMP, MMP, HMP, LMP, HMP")
plot_metrics(axes[1], result)
axes[1].set_title("(1,0) manipulability m, fatigue f (not measured), arbitration a")
plot_forces(axes[2], result, desired=False)
axes[2].set_title("(2,0) calculated robot force and measured force")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
table = claims(result)
data = {"control": control_frame(result), "claims": table}
save_figure(fig, "arbitration_fig08_manipulability_experiment", data, output_dir, allow_nan=["m", "f"])

# %% [markdown]
# Levels visited in order, and the measured claims: in the steady states the measured (load
# cell) force matches the calculated robot force.  The 300-frame (10 s) moving average of m
# delays every change of state by several seconds after the pose changes, as in the paper.

# %%
levels = list(dict.fromkeys(result.control["level"].round(2)))
print("levels visited:", levels)
table
