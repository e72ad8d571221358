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
# # Paper 2, Fig. 9 — the fatigue experiment
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. III-C).
# The person lifts a load intermittently, for 5 s and for 10 s (our schedule: a 5 s lift at 10 s
# and a 10 s lift at 40 s of every 80 s), with the EMG sensor on the anterior deltoid; only the
# fatigue module feeds the FSM (single-metric: f low → 0.1, middle → 0.5, high → 0.9, with
# fatigue hysteresis) and the simulated KUKA iiwa 7 R800 presses on the surface with a(t) · 50 N.
# Five minutes, R = 0.1.  EMG 1500 Hz → 20 Hz high-pass, rectification, 2 Hz low-pass, / MVC
# (Eq. 11, `repro.emg.envelope`) → Eq. (10) (`repro.fatigue.model`) → f at 30 Hz.
#
# Rows: (0) f and a; (1) calculated robot force and measured force; (2) raw EMG, normalised
# linear envelope and f.
#
# **Where we differ from the paper.** The paper reports no MVC, T_end or lifting schedule for the
# anterior deltoid; we use `repro.synthetic.human.MUSCLES["anterior_deltoid"]` (ours: 0.25 mV,
# 60 s) and the schedule above, with an activation of 0.45 MVC while lifting.  The person lifts
# the load and does not press on the robot, so the load cell measures the robot alone.  Impedance
# law with −D v (the paper's +D v is unstable), K_z = 250 N/m.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # simulated person, EMG and robot
recovery_rate = 0.1
duration_s = 300.0
quick_duration_s = 20.0

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import (
    claims,
    control_frame,
    emg_frame,
    fatigue_episodes,
    plot_emg,
    plot_forces,
    plot_metrics,
)
from repro.experiments.closed_loop import experiment, run_experiment
from repro.plotting import save_figure, use_style

use_style()
config = experiment("fatigue", recovery_rate=recovery_rate, duration_s=duration_s)
if quick:
    # one 10 s lift early on, so the high state and the hysteresis appear in a short run
    config = config.replace(duration_s=quick_duration_s, lifts=((2.0, 10.0),), lift_period_s=0.0)
result = run_experiment(config, seed=seed)
print(
    f"simulated {config.duration_s:g} s in {result.timing['total']:.1f} s "
    f"(real-time factor {result.real_time_factor:.1f})"
)

# %%
fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True)
plot_metrics(axes[0], result)
axes[0].set_title(f"(0,0) fatigue f and arbitration a (anterior deltoid, R = {recovery_rate:g})")
plot_forces(axes[1], result, desired=False)
axes[1].set_title("(1,0) calculated robot force and measured exerted force")
plot_emg(axes[2], result)
axes[2].set_title("(2,0) raw EMG, normalised linear envelope, fatigue f")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
table = claims(result)
data = {"control": control_frame(result), "emg": emg_frame(result), "claims": table}
save_figure(fig, "arbitration_fig09_fatigue_experiment", data, output_dir, allow_nan=["m", "f"])

# %% [markdown]
# Fatigue hysteresis: each time f enters the high interval, a goes to 0.9 and stays there until
# f falls below 0.3 (the intermediate state 0.5 is skipped on the way down); the 5 s lifts only
# reach the middle interval (0.5).

# %%
print(fatigue_episodes(result).to_string())
table
