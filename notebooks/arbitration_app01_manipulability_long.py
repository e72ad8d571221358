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
# # Paper 2, Appendix Fig. 1 — long results of the manipulability experiment
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Appendix A,
# Sec. III-B).  The extended version of Fig. 8: the pose sequence HMP, MMP, LMP, MMP, HMP, LMP,
# HMP (2 min) repeated twice without a break, manipulability-only arbitration, the simulated
# KUKA iiwa 7 R800 pressing with a(t) · 50 N (closed loop, `repro.experiments.closed_loop.run_experiment`).
# Rows: (0) m, f (not measured) and a; (1) calculated robot force (dashed) and measured force.
#
# **Where we differ from the paper.** Simulated person and skeleton (`repro.synthetic.human`);
# the paper's long plot is one longer recording of a subject, ours two consecutive repetitions of
# the schedule.  Eq. (3)'s `+D v` is read as damping on the velocity error, implemented as `−D ẋ`;
# K_z = 250 N/m.  The FSM's dwell is counted from the start of a transition.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
repetitions: int = 2  # of the 2-minute schedule
quick_duration_s: float = 16.0  # quick: the whole schedule compressed into this time
low: float = 0.3  # FSM interval thresholds (both metrics)
high: float = 0.7
dwell_s: float = 5.0  # minimum time in a state, from the start of the transition into it
transition_s: float = 5.0  # duration of the sigmoid transition (Eq. 1-2)

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import figure_run
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.plotting.arbitration import draw_forces, draw_metrics

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    repetitions=repetitions,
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
fig, axes = plt.subplots(2, 1, figsize=(12, 5.5), sharex=True)
draw_metrics(axes[0], run.result)
axes[0].set_title("(0,0) manipulability m, fatigue f (not measured), arbitration a")
draw_forces(axes[1], run.result, desired=False)
axes[1].set_title("(1,0) calculated robot force and measured force")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
table = run.claims_frame("App. Fig. 1")
data = {"control": run.control_frame(), "claims": table}
save_figure(fig, "arbitration_app01_manipulability_long", data, p.output_dir, allow_nan=["m", "f"])

# %%
table
