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
# # Paper 2, Appendix Fig. 3 — long results of the high-manipulability experiment
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Appendix A,
# Sec. III-E).  The high-manipulability multi-metric experiment (triceps, MVC 0.17 mV,
# T_end 94.6 s, the person keeps the high manipulability pose and presses with the simulated
# KUKA iiwa 7 R800 on the surface) run for five minutes, for R = 0.5 (the paper's choice) and
# R = 0.1.  Rows: (0) f, m, a for R = 0.5; (1) the same for R = 0.1; (2) measured combined force
# and calculated robot force for both; (3) raw EMG, envelope and f (R = 0.5).
#
# **Where we differ from the paper.** Simulated person, EMG and skeleton; impedance law with −D v,
# K_z = 250 N/m.  The paper's subject reached the high fatigue state only in the first two loops;
# the episode table at the end says what our model does over the longer run.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # simulated person, EMG, skeleton and robot
recovery_rates = (0.5, 0.1)
duration_s = 300.0
quick_duration_s = 10.0

# %%
import matplotlib.pyplot as plt
import pandas as pd

from repro.experiments.arbitration import (
    claims,
    control_frame,
    emg_frame,
    fatigue_episodes,
    plot_emg,
    plot_metrics,
)
from repro.experiments.closed_loop import experiment, run_experiment
from repro.plotting import save_figure, use_style

use_style()
if quick:
    duration_s = quick_duration_s
results = {
    r: run_experiment(experiment("high_manipulability", recovery_rate=r, duration_s=duration_s), seed=seed)
    for r in recovery_rates
}

# %%
fig, axes = plt.subplots(len(recovery_rates) + 2, 1, figsize=(12, 9), sharex=True)
for ax, (r_rate, res) in zip(axes, results.items()):
    plot_metrics(ax, res)
    ax.set_title(f"fatigue f, manipulability m, arbitration a, R = {r_rate:g}")
ax = axes[len(recovery_rates)]
ax.axhline(50.0, color="tab:pink", lw=1.2, label="desired")
for r_rate, res in results.items():
    c = res.control
    ax.plot(c["t"], c["robot_force"], lw=1.2, label=f"robot (calculated), R = {r_rate:g}")
    ax.plot(c["t"], c["measured_force"], lw=0.7, label=f"measured combined, R = {r_rate:g}")
ax.set_ylabel("force (N)")
ax.legend(loc="upper right", ncol=3)
ax.set_title("calculated robot force and measured combined force")
first = next(iter(results))
plot_emg(axes[-1], results[first])
axes[-1].set_title(f"triceps: raw EMG, normalised linear envelope, fatigue f (R = {first:g})")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
data = {}
for r_rate, res in results.items():
    data[f"control R={r_rate:g}"] = control_frame(res)
    data[f"claims R={r_rate:g}"] = claims(res)
data["emg"] = emg_frame(results[first])
save_figure(fig, "arbitration_app03_high_manipulability_long", data, output_dir, allow_nan=["m", "f"])

# %% [markdown]
# High-fatigue episodes per recovery rate (start, peak f, when f fell below 0.3, whether a = 0.9
# was held throughout):

# %%
pd.concat({f"R={k:g}": fatigue_episodes(v) for k, v in results.items()})
