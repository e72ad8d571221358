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
# # Paper 2, Appendix Fig. 7 — the online force feedback
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Appendix D).
# The person sees the desired force (red, 50 N) and the collaboratively exerted force measured by
# the load cell (yellow) during the multi-metric experiment, and adjusts their push to close the
# gap.  In our closed loop (`repro.experiments.closed_loop.run_experiment("multi_metric")`) the load cell is
# the sum of the contact normal forces between the tool and the table, and the simulated person
# (`repro.experiments.closed_loop.SimulatedPerson`) reads this display with a 0.25 s reaction delay.
# Bottom: how the person shares the task with the robot (their push and the robot's force).
#
# **Where we differ from the paper.** The paper's figure is a screenshot of a pyqtgraph window
# with a real subject; ours is the simulated display.  The FSM's dwell is counted from the start
# of a transition; Eq. (3)'s `+D v` is implemented as `−D ẋ` (damping on the velocity error).

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 240.0
quick_duration_s: float = 20.0
low: float = 0.3  # FSM interval thresholds (both metrics)
high: float = 0.7
dwell_s: float = 5.0  # minimum time in a state, from the start of the transition into it
transition_s: float = 5.0  # duration of the sigmoid transition (Eq. 1-2)

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import figure_run
from repro.experiments.closed_loop import steady_states
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style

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
c = run.result.control

# %%
fig, (ax, ax2) = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True, gridspec_kw={"height_ratios": [1.4, 1]})
ax.set_facecolor("0.12")
ax.axhline(run.config.desired_force_n, color="red", lw=1.5, label="desired force (50 N)")
ax.plot(c["t_s"], c["measured_force_N"], color="gold", lw=1.0, label="collaborative measured force")
ax.set_ylabel("force (N)")
ax.set_ylim(0, 90)
ax.legend(loc="upper right")
ax.set_title("force feedback shown to the person")
ax2.plot(c["t_s"], c["human_force_N"], color="tab:blue", lw=1, label="person's push")
ax2.plot(c["t_s"], c["robot_force_N"], color="tab:orange", lw=1.2, label="robot force (calculated)")
ax2.set_ylabel("force (N)")
ax2.set_xlabel("time (s)")
ax2.legend(loc="upper right", ncol=2)
fig.tight_layout()
columns = ["t_s", "desired_force_N", "measured_force_N", "human_force_N", "robot_force_N", "a"]
save_figure(fig, "arbitration_app07_force_feedback", run.control_frame()[columns], p.output_dir)

# %% [markdown]
# Tracking of the displayed force in the steady states of the FSM (RMS error against 50 N):

# %%
steady_states(run.result)[["start_s", "end_s", "level", "combined_mean_N", "combined_rms_error_N"]]
