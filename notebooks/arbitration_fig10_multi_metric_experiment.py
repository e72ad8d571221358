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
# # Paper 2, Fig. 10 — the multi-metric experiment: exerting a constant force together
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. III-D).
# A simulated person and a simulated KUKA iiwa 7 R800 (PyBullet, Cartesian impedance control,
# `repro.sim.iiwa`, `repro.arbitration.control`) press on a horizontal surface with 50 N together while the
# person cycles through the low, medium, sideways-medium and high manipulability poses
# (20 s each, four minutes).  Latissimus dorsi, MVC 0.09 mV, T_end 40 s, R = 0.1 (the paper's
# preferred value).  One closed loop at the paper's rates (`repro.experiments.closed_loop.run_experiment`):
# EMG 1500 Hz → envelope → fatigue (sent at 30 Hz), skeleton 30 Hz → manipulability, FSM and
# impedance control 200 Hz, physics 1200 Hz.
#
# Rows: (0) pose schedule (the paper shows photographs); (1) f, m and a; (2) calculated robot
# force, measured (load-cell) force and the person's push; (3) raw EMG, normalised envelope, f.
#
# **Where we differ from the paper.** The person, their poses, EMG and skeleton are simulated
# (`repro.synthetic.human`, `repro.experiments.closed_loop.SimulatedPerson`: delayed first-order force
# tracking of the force display; activation = push / what the pose allows).  The impedance law
# uses −D v (the paper's +D v is unstable).  K_z = 250 N/m so that a = 1 would be the full 50 N
# with the surface at the reference height of Eq. (4).  The paper shows one loop of one
# repetition; we show the whole four-minute run.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # simulated person, EMG, skeleton and robot
recovery_rate = 0.1
duration_s = 240.0
quick_duration_s = 20.0

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import (
    claims,
    control_frame,
    emg_frame,
    plot_emg,
    plot_forces,
    plot_metrics,
    plot_poses,
)
from repro.experiments.closed_loop import experiment, run_experiment
from repro.plotting import save_figure, use_style

use_style()
if quick:
    duration_s = quick_duration_s  # same loop, shorter run
config = experiment("multi_metric", recovery_rate=recovery_rate, duration_s=duration_s)
result = run_experiment(config, seed=seed)
print(
    f"simulated {duration_s:g} s in {result.timing['total']:.1f} s (real-time factor {result.real_time_factor:.1f})"
)

# %%
fig, axes = plt.subplots(
    4, 1, figsize=(10, 9), sharex=True, gridspec_kw={"height_ratios": [0.5, 1.3, 1.3, 1.3]}
)
plot_poses(axes[0], result)
axes[0].set_title("(0,0) pose schedule: low, medium, sideways-medium, high manipulability")
plot_metrics(axes[1], result)
axes[1].set_title(f"(1,0) fatigue f, manipulability m, arbitration a (R = {recovery_rate:g})")
plot_forces(axes[2], result)
axes[2].set_title("(2,0) calculated robot force, measured combined force (load cell)")
plot_emg(axes[3], result)
axes[3].set_title("(3,0) latissimus dorsi: raw EMG, normalised linear envelope, fatigue f")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
table = claims(result)
data = {"control": control_frame(result), "emg": emg_frame(result), "claims": table}
save_figure(fig, "arbitration_fig10_multi_metric_experiment", data, output_dir, allow_nan=["m", "f"])

# %% [markdown]
# Measured claims (issue 7, item 6).  Combined force in the steady states against 50 N; the load
# cell minus the person's push against the calculated robot force; fatigue hysteresis (a stays
# at 0.9 from the high state until f < 0.3, skipping 0.6/0.3); conservative behaviour (m low → 0.9).

# %%
table
