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
# # Paper 2, Appendix Fig. 2 — long results of the fatigue experiment, both recovery rates
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Appendix A,
# Sec. III-C).  The fatigue experiment (anterior deltoid, a 5 s and a 10 s lift every 80 s, five
# minutes, fatigue-only arbitration) run in closed loop for both recovery rates the paper tried,
# R = 0.1 and R = 0.5.  Rows: (0) f and a for R = 0.1; (1) the same for R = 0.5; (2) calculated
# robot force (solid) and measured force (dashed) for both; (3) raw EMG, normalised envelope and
# f (R = 0.1).
#
# **Where we differ from the paper.** The paper gives no anterior-deltoid MVC/T_end or lifting
# schedule: ours are `repro.synthetic.human.MUSCLES["anterior_deltoid"]` (0.25 mV, 60 s) and the
# schedule above.  The person does not press on the robot.  Eq. (3)'s `+D v` is read as damping
# on the velocity error, implemented as `−D ẋ`; K_z = 250 N/m.  The FSM's dwell is counted from
# the start of a transition.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 300.0
quick_duration_s: float = 10.0  # quick: one 7 s lift early on
recovery_rates: list = [0.1, 0.5]  # R of Eq. (10), one run each
activation_threshold: float = 0.05  # A_th of Eq. (10)
mvc: float = 0.25  # MVC of Eq. (11), mV (the anterior deltoid preset)
t_end_s: float = 60.0  # T_end of Eq. (12), s (the anterior deltoid preset)
low: float = 0.3  # FSM interval thresholds (both metrics)
high: float = 0.7
dwell_s: float = 5.0  # minimum time in a state, from the start of the transition into it
transition_s: float = 5.0  # duration of the sigmoid transition (Eq. 1-2)

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import claims, control_frame, emg_frame, figure_run
from repro.experiments.claims import claims_frame
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.plotting.arbitration import draw_emg, draw_forces_compare, draw_metrics

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    duration_s=duration_s,
    quick_duration_s=quick_duration_s,
    recovery_rates=recovery_rates,
    activation_threshold=activation_threshold,
    mvc=mvc,
    t_end_s=t_end_s,
    low=low,
    high=high,
    dwell_s=dwell_s,
    transition_s=transition_s,
)
use_style()
results = {
    f"R = {r:g}": figure_run("fatigue", p, recovery_rate=r, quick_lift=(1.0, 7.0)).result
    for r in p.recovery_rates
}

# %%
fig, axes = plt.subplots(len(results) + 2, 1, figsize=(12, 9), sharex=True)
for ax, (label, res) in zip(axes, results.items()):
    draw_metrics(ax, res)
    ax.set_title(f"fatigue f and arbitration a, {label}")
draw_forces_compare(axes[len(results)], results)
axes[len(results)].set_title("calculated robot force and measured exerted force")
first = next(iter(results))
draw_emg(axes[-1], results[first])
axes[-1].set_title(f"raw EMG, normalised linear envelope, fatigue f ({first})")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
data = {f"control R={r:g}": control_frame(res) for r, res in zip(p.recovery_rates, results.values())}
data["emg"] = emg_frame(results[first])
table = claims_frame(
    [
        claim
        for r, res in zip(p.recovery_rates, results.values())
        if r != 0.1  # the R = 0.1 run is Fig. 9's: its rows are there
        for claim in claims(res, f"App. Fig. 2 (R = {r:g})")
    ]
)
data["claims"] = table
save_figure(fig, "arbitration_app02_fatigue_long", data, p.output_dir, allow_nan=["m", "f"])

# %% [markdown]
# With R = 0.5 the muscle recovers five times faster (recovery time constant C_F / R), so the
# robot hands the task back sooner after each lift; with R = 0.1 the maximum-assistance state
# lasts longer (the paper's subject preferred R = 0.1 for the anterior deltoid).

# %%
table
