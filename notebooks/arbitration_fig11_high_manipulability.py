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
# Rows: (0) f, m and a; (1) calculated robot force (dashed), measured combined force, the
# person's push; (2) raw EMG, normalised envelope and f.
#
# **Where we differ from the paper.** Simulated person (`repro.experiments.closed_loop.SimulatedPerson`), EMG
# and skeleton (`repro.synthetic.human`, pose `D_HMP`).  Eq. (3)'s `+D v` is read as damping on
# the velocity error, implemented as `−D ẋ`; K_z = 250 N/m.  The FSM's dwell is counted from the
# start of a transition.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 180.0
quick_duration_s: float = 20.0
recovery_rate: float = 0.5  # R of Eq. (10) (the paper's choice here)
activation_threshold: float = 0.05  # A_th of Eq. (10)
mvc: float = 0.17  # MVC of Eq. (11), mV (Sec. III-E)
t_end_s: float = 94.6  # T_end of Eq. (12), s (Sec. III-E)
low: float = 0.3  # FSM interval thresholds (both metrics)
high: float = 0.7
dwell_s: float = 5.0  # minimum time in a state, from the start of the transition into it
transition_s: float = 5.0  # duration of the sigmoid transition (Eq. 1-2)

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import (
    fatigue_episodes,
    figure_run,
)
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
run = figure_run("high_manipulability", p)
print(run.summary)

# %%
fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True)
draw_metrics(axes[0], run.result)
axes[0].set_title(f"(0,0) fatigue f, manipulability m, arbitration a (triceps, R = {p.recovery_rate:g})")
draw_forces(axes[1], run.result)
axes[1].set_title("(1,0) calculated robot force and measured combined force")
draw_emg(axes[2], run.result)
axes[2].set_title("(2,0) raw EMG, normalised linear envelope, fatigue f")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
table = run.claims_frame()
data = {"control": run.control_frame(), "emg": run.emg_frame(), "claims": table}
save_figure(fig, "arbitration_fig11_high_manipulability", data, p.output_dir, allow_nan=["m", "f"])

# %% [markdown]
# Does fatigue reach the high state only in the first loops and the intermediate state later, as
# the paper observed?  The episodes below say what our simulation does; the claims restate our
# model and the FSM's logic (`consistency`), and the loops started in three minutes are `not
# comparable` (they depend on A_th, which the paper does not state).  For a person whose strength
# and strategy do not change, every loop from f = 0.3 on starts from the same state and is the same
# loop: f climbs through the middle interval at a = 0.3 until it reaches 0.7, the robot takes 90 %
# until f < 0.3, and the loop repeats.  So the paper's account needs a change over time; App. Fig. 8
# (`arbitration_app08_fatigue_adaptation`) shows this without noise and maps, over 20 seeds with
# the EMG noise, the activation thresholds and effort changes for which the account holds.

# %%
episodes = fatigue_episodes(run.result)
print(episodes.to_string())
table
