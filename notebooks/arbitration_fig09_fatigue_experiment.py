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
# # Paper 2, Fig. 9 — the fatigue experiment
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. III-C).
# The person lifts a load intermittently, for 5 s and for 10 s (our schedule: a 5 s lift at 10 s
# and a 10 s lift at 40 s of every 80 s), with the EMG sensor on the anterior deltoid; only the
# fatigue module feeds the FSM (single-metric: f low → 0.1, middle → 0.5, high → 0.9, with
# fatigue hysteresis) and the simulated KUKA iiwa 7 R800 presses on the surface with a(t) · 50 N.
# Five minutes, R = 0.1.  EMG 1500 Hz → 20 Hz high-pass, rectification, 2 Hz low-pass, / MVC
# (Eq. 11, `repro.emg.envelope`) → Eq. (10) (`repro.fatigue.model`) → f at 30 Hz
# (`repro.fatigue.chain.EmgFatigueChain`).
#
# Rows: (0) f and a; (1) calculated robot force (dashed) and measured force (pale band: where the
# two coincide both stay visible); (2) raw EMG, normalised linear envelope and f.
#
# **Where we differ from the paper.** The paper reports no MVC, T_end or lifting schedule for the
# anterior deltoid; we use `repro.synthetic.human.MUSCLES["anterior_deltoid"]` (ours: 0.25 mV,
# 60 s) and the schedule above, with an activation of 0.45 MVC while lifting; the activation
# threshold A_th = 0.05 is ours too.  The person lifts the load and does not press on the robot,
# so the load cell measures the robot alone.  Eq. (3)'s `+D v` is read as damping on the velocity
# error, implemented as `−D ẋ`; K_z = 250 N/m.  The FSM's dwell is counted from the start of a
# transition.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 300.0
quick_duration_s: float = 20.0  # quick: one 10 s lift early on
recovery_rate: float = 0.1  # R of Eq. (10)
activation_threshold: float = 0.05  # A_th of Eq. (10)
mvc: float = 0.25  # MVC of Eq. (11), mV (the anterior deltoid preset)
t_end_s: float = 60.0  # T_end of Eq. (12), s (the anterior deltoid preset)
low: float = 0.3  # FSM interval thresholds (both metrics)
high: float = 0.7
dwell_s: float = 5.0  # minimum time in a state, from the start of the transition into it
transition_s: float = 5.0  # duration of the sigmoid transition (Eq. 1-2)

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import fatigue_episodes, figure_run
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.plotting.arbitration import draw_emg, draw_forces, draw_metrics

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    duration_s=duration_s,
    quick_duration_s=quick_duration_s,
    recovery_rate=recovery_rate,
    activation_threshold=activation_threshold,
    mvc=mvc,
    t_end_s=t_end_s,
    low=low,
    high=high,
    dwell_s=dwell_s,
    transition_s=transition_s,
)
use_style()
run = figure_run("fatigue", p, quick_lift=(2.0, 10.0))
print(run.summary)

# %%
fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True)
draw_metrics(axes[0], run.result)
axes[0].set_title(f"(0,0) fatigue f and arbitration a (anterior deltoid, R = {p.recovery_rate:g})")
draw_forces(axes[1], run.result, desired=False)
axes[1].set_title("(1,0) calculated robot force (dashed) and measured exerted force")
draw_emg(axes[2], run.result)
axes[2].set_title("(2,0) raw EMG, normalised linear envelope, fatigue f")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
table = run.claims_frame("Fig. 9, App. Fig. 2 (R = 0.1)")
data = {"control": run.control_frame(), "emg": run.emg_frame(), "claims": table}
save_figure(fig, "arbitration_fig09_fatigue_experiment", data, p.output_dir, allow_nan=["m", "f"])

# %% [markdown]
# Fatigue hysteresis: each time f enters the high interval, a goes to 0.9 and stays there until
# f falls below 0.3 (the intermediate state 0.5 is skipped on the way down); the 5 s lifts only
# reach the middle interval (0.5).

# %%
print(fatigue_episodes(run.result).to_string())
table
