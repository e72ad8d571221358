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
# # Paper 2, Appendix Fig. 1 — long results of the manipulability experiment
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Appendix A,
# Sec. III-B).  The extended version of Fig. 8: the pose sequence HMP, MMP, LMP, MMP, HMP, LMP,
# HMP (2 min) repeated twice without a break, manipulability-only arbitration, the simulated
# KUKA iiwa 7 R800 pressing with a(t) · 50 N (closed loop, `repro.experiments.closed_loop.run_experiment`).
# Rows: (0) m, f (not measured) and a; (1) calculated robot force and measured force.
#
# **Where we differ from the paper.** Simulated person and skeleton (`repro.synthetic.human`);
# the paper's long plot is one longer recording of a subject, ours two consecutive repetitions of
# the schedule.  Impedance law with −D v (the paper's +D v is unstable), K_z = 250 N/m.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "synthetic"  # simulated person, skeleton and robot
repetitions = 2
quick_duration_s = 16.0

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import claims, control_frame, plot_forces, plot_metrics
from repro.experiments.closed_loop import experiment, run_experiment
from repro.plotting import save_figure, use_style

use_style()
config = experiment("manipulability")
config = config.replace(duration_s=config.duration_s * repetitions)
if quick:
    scale = quick_duration_s / config.duration_s
    config = config.replace(
        duration_s=quick_duration_s, poses=tuple((p, d * scale * repetitions) for p, d in config.poses)
    )
result = run_experiment(config, seed=seed)
print(f"simulated {config.duration_s:g} s in {result.timing['total']:.1f} s")

# %%
fig, axes = plt.subplots(2, 1, figsize=(12, 5.5), sharex=True)
plot_metrics(axes[0], result)
axes[0].set_title("(0,0) manipulability m, fatigue f (not measured), arbitration a")
plot_forces(axes[1], result, desired=False)
axes[1].set_title("(1,0) calculated robot force and measured force")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
table = claims(result)
save_figure(
    fig,
    "arbitration_app01_manipulability_long",
    {"control": control_frame(result), "claims": table},
    output_dir,
    allow_nan=["m", "f"],
)

# %%
table
