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
# # Paper 2, Appendix Fig. 3 — long results of the high-manipulability experiment
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Appendix A,
# Sec. III-E).  The high-manipulability multi-metric experiment (triceps, MVC 0.17 mV,
# T_end 94.6 s, the person keeps the high manipulability pose and presses with the simulated
# KUKA iiwa 7 R800 on the surface) run for five minutes, for R = 0.5 (the paper's choice) and
# R = 0.1.  Rows: (0) f, m, a for R = 0.5; (1) the same for R = 0.1; (2) calculated robot force
# (solid) and measured combined force (dashed) for both; (3) raw EMG, envelope and f (R = 0.5).
#
# **Where we differ from the paper.** Simulated person, EMG and skeleton; Eq. (3)'s `+D v` is read
# as damping on the velocity error, implemented as `−D ẋ`; K_z = 250 N/m.  The FSM's dwell is
# counted from the start of a transition.  The paper's subject reached the high fatigue state
# only in the first two loops; the episode table at the end says what our model does over the
# longer run.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 300.0
quick_duration_s: float = 10.0
recovery_rates: list = [0.5, 0.1]  # R of Eq. (10), one run each
activation_threshold: float = 0.05  # A_th of Eq. (10)
mvc: float = 0.17  # MVC of Eq. (11), mV (Sec. III-E)
t_end_s: float = 94.6  # T_end of Eq. (12), s (Sec. III-E)
low: float = 0.3  # FSM interval thresholds (both metrics)
high: float = 0.7
dwell_s: float = 5.0  # minimum time in a state, from the start of the transition into it
transition_s: float = 5.0  # duration of the sigmoid transition (Eq. 1-2)

# %%
import matplotlib.pyplot as plt
import pandas as pd

from repro.experiments.arbitration import (
    claims,
    control_frame,
    emg_frame,
    fatigue_episodes,
    figure_run,
    recovery_transitions_claim,
)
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
    f"R = {r:g}": figure_run("high_manipulability", p, recovery_rate=r).result for r in p.recovery_rates
}

# %%
fig, axes = plt.subplots(len(results) + 2, 1, figsize=(12, 9), sharex=True)
for ax, (label, res) in zip(axes, results.items()):
    draw_metrics(ax, res)
    ax.set_title(f"fatigue f, manipulability m, arbitration a, {label}")
first = next(iter(results))
draw_forces_compare(axes[len(results)], results, desired=results[first].config.desired_force_n)
axes[len(results)].set_title("calculated robot force and measured combined force")
draw_emg(axes[-1], results[first])
axes[-1].set_title(f"triceps: raw EMG, normalised linear envelope, fatigue f ({first})")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
data = {f"control R={r:g}": control_frame(res) for r, res in zip(p.recovery_rates, results.values())}
data["emg"] = emg_frame(results[first])
# The R = 0.5 run is the start of App. Fig. 8's (its loops are there); this figure's own rows:
# the R = 0.1 run and the paper's reason for preferring R = 0.5 here (more transitions).
table = claims_frame(
    [
        *[
            claim
            for r, res in zip(p.recovery_rates, results.values())
            if r != 0.5
            for claim in claims(res, f"App. Fig. 3 (R = {r:g})")
        ],
        *(
            [recovery_transitions_claim(dict(zip(p.recovery_rates, results.values())))]
            if {0.1, 0.5} <= set(p.recovery_rates)
            else []
        ),
    ]
)
data["claims"] = table
save_figure(fig, "arbitration_app03_high_manipulability_long", data, p.output_dir, allow_nan=["m", "f"])

# %% [markdown]
# High-fatigue episodes per recovery rate (start, peak f, when f fell below 0.3, whether a = 0.9
# was held throughout):

# %%
pd.concat({label: fatigue_episodes(res) for label, res in results.items()})
