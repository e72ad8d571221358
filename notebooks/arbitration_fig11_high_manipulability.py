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
# # Paper 2, Fig. 11 — the high-manipulability multi-metric experiment
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. III-E,
# Discussion A).  The person keeps the high manipulability pose (standing on the chair, leaning
# forward, straight arm) and presses on the surface together with the simulated KUKA iiwa 7 R800
# for three minutes: m stays high, so only fatigue moves the FSM (m high: f low → 0.1, middle →
# 0.3, high → 0.9 with hysteresis).  Triceps, MVC 0.17 mV, T_end 94.6 s, R = 0.5 (the paper's
# choice here).  The paper's claim: *even while keeping a good posture, exerting a force induces
# fatigue*; and it observed that fatigue reached the high state in the first two loops and only
# the intermediate state afterwards.
#
# Rows: (0) f, m and a; (1) calculated robot force, measured combined force, the person's push;
# (2) raw EMG, normalised envelope and f.
#
# **Where we differ from the paper.** Simulated person (`repro.experiments.closed_loop.SimulatedPerson`), EMG
# and skeleton (`repro.synthetic.human`, pose `D_HMP`).  Impedance law with −D v (the paper's
# +D v is unstable), K_z = 250 N/m.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # simulated person, EMG, skeleton and robot
recovery_rate = 0.5
duration_s = 180.0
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
if quick:
    duration_s = quick_duration_s
config = experiment("high_manipulability", recovery_rate=recovery_rate, duration_s=duration_s)
result = run_experiment(config, seed=seed)
print(
    f"simulated {duration_s:g} s in {result.timing['total']:.1f} s (real-time factor {result.real_time_factor:.1f})"
)

# %%
fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True)
plot_metrics(axes[0], result)
axes[0].set_title(f"(0,0) fatigue f, manipulability m, arbitration a (triceps, R = {recovery_rate:g})")
plot_forces(axes[1], result)
axes[1].set_title("(1,0) calculated robot force and measured combined force")
plot_emg(axes[2], result)
axes[2].set_title("(2,0) raw EMG, normalised linear envelope, fatigue f")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
table = claims(result)
data = {"control": control_frame(result), "emg": emg_frame(result), "claims": table}
save_figure(fig, "arbitration_fig11_high_manipulability", data, output_dir, allow_nan=["m", "f"])

# %% [markdown]
# Does fatigue reach the high state only in the first loops and the intermediate state later, as
# the paper observed?  The episodes below say what our simulation does.  In three minutes it
# reaches the high state twice (about 60 s and 125 s) and is climbing again when the run ends, so
# this run alone looks like the paper's "two loops"; but the five-minute run of App. Fig. 3 shows
# that every loop is the same: with Eq. (10) and a person whose strength and strategy do not
# change, f climbs through the middle interval at a = 0.3 until it reaches 0.7, the robot takes
# 90 % until f < 0.3, and the loop repeats.  The paper's observation is not produced by the model
# alone; it would need a person who adapts (e.g. relaxes sooner) after the first loops.

# %%
episodes = fatigue_episodes(result)
print(episodes.to_string())
table
