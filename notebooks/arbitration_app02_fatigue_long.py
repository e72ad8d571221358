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
# # Paper 2, Appendix Fig. 2 — long results of the fatigue experiment, both recovery rates
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Appendix A,
# Sec. III-C).  The fatigue experiment (anterior deltoid, a 5 s and a 10 s lift every 80 s, five
# minutes, fatigue-only arbitration) run in closed loop for both recovery rates the paper tried,
# R = 0.1 and R = 0.5.  Rows: (0) f and a for R = 0.1; (1) the same for R = 0.5; (2) calculated
# robot force and measured force for both; (3) raw EMG, normalised envelope and f (R = 0.1).
#
# **Where we differ from the paper.** The paper gives no anterior-deltoid MVC/T_end or lifting
# schedule: ours are `repro.synthetic.human.MUSCLES["anterior_deltoid"]` (0.25 mV, 60 s) and the
# schedule above.  The person does not press on the robot.  Impedance law with −D v, K_z = 250 N/m.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # simulated person, EMG and robot
recovery_rates = (0.1, 0.5)
duration_s = 300.0
quick_duration_s = 10.0

# %%
import matplotlib.pyplot as plt
import pandas as pd

from repro.experiments.arbitration import claims, control_frame, emg_frame, plot_emg, plot_metrics
from repro.experiments.closed_loop import experiment, run_experiment
from repro.plotting import save_figure, use_style

use_style()
results = {}
for r_rate in recovery_rates:
    config = experiment("fatigue", recovery_rate=r_rate, duration_s=duration_s)
    if quick:
        config = config.replace(duration_s=quick_duration_s, lifts=((1.0, 7.0),), lift_period_s=0.0)
    results[r_rate] = run_experiment(config, seed=seed)

# %%
fig, axes = plt.subplots(len(recovery_rates) + 2, 1, figsize=(12, 9), sharex=True)
for ax, (r_rate, res) in zip(axes, results.items()):
    plot_metrics(ax, res)
    ax.set_title(f"fatigue f and arbitration a, R = {r_rate:g}")
ax = axes[len(recovery_rates)]
for r_rate, res in results.items():
    c = res.control
    ax.plot(c["t"], c["robot_force"], lw=1.2, label=f"robot (calculated), R = {r_rate:g}")
    ax.plot(c["t"], c["measured_force"], lw=0.8, ls="--", label=f"measured, R = {r_rate:g}")
ax.set_ylabel("force (N)")
ax.legend(loc="upper right", ncol=2)
ax.set_title("calculated robot force and measured exerted force")
first = next(iter(results))
plot_emg(axes[-1], results[first])
axes[-1].set_title(f"raw EMG, normalised linear envelope, fatigue f (R = {first:g})")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
data = {}
for r_rate, res in results.items():
    data[f"control R={r_rate:g}"] = control_frame(res)
    data[f"claims R={r_rate:g}"] = claims(res)
data["emg"] = emg_frame(results[first])
save_figure(fig, "arbitration_app02_fatigue_long", data, output_dir, allow_nan=["m", "f"])

# %% [markdown]
# With R = 0.5 the muscle recovers five times faster (recovery time constant C_F / R), so the
# robot hands the task back sooner after each lift; with R = 0.1 the maximum-assistance state
# lasts longer (the paper's subject preferred R = 0.1 for the anterior deltoid).

# %%
pd.concat({f"R={k:g}": claims(v) for k, v in results.items()})
