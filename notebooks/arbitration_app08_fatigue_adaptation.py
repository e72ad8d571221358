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
# # Paper 2, App. Fig. 8 — why does fatigue reach the high state only in the first loops? Two hypotheses
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration*, Sec. III-E and
# Discussion A.  In Fig. 11 (high manipulability pose, triceps, R = 0.5) the paper observed that
# "the fatigue level only reaches the maximum state in two loops.  Afterward, it only gets to the
# intermediate state in every loop."  Our unchanging simulated person cannot show this: Eq. (10)
# has no equilibrium below 1 while the activation stays above A_th (tested in
# `tests/test_fatigue_equilibrium.py`), and the person's activation is above A_th = 0.05 at the
# robot's 10 % and 30 % shares, so f climbs to the high state in every loop.
#
# Here the same closed loop (`repro.experiments.arbitration.adaptation_configs`) runs for three
# person models:
# - the **unchanging person** of Fig. 11 and App. Fig. 3;
# - **(a)** a person whose activation per newton is scaled by `effort_adaptation` after each
#   high-assistance episode (they learn to press with less effort after each rest;
#   `PersonConfig.effort_adaptation`);
# - **(b)** the unchanging person with A_th of Eq. (10) calibrated between their activations at
#   70 % and 90 % of the force, i.e. at the robot's 30 % and 10 % levels
#   (`repro.experiments.closed_loop.calibrated_threshold`): the muscle rests while the robot
#   takes 30 %.
#
# Rows: a(t) and f(t) per variant; entries into the high state per fatigue loop (a loop: a leaves
# the minimum-assistance level 0.1 and returns to it; `high_state_entries`).  The paper's
# observation is checked as `measured` claims for each variant.  **These are hypotheses about
# the paper's subject, not findings**: the paper reports neither the person's effort nor an
# adaptation, and either mechanism (or another) could be at work.
#
# **Where we differ from the paper.** Simulated person, EMG and skeleton as in Fig. 11; we run
# six minutes (the paper: 3-minute repetitions) so that loops after the second can be judged.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 360.0
quick_duration_s: float = 70.0  # quick: the first loop of the unchanging person
recovery: float = 0.5  # R of Eq. (10) (the paper's choice in Fig. 11)
effort_adaptation: float = 0.6  # (a): factor on the effort per newton after each rest episode
threshold_weight: float = 0.5  # (b): where A_th lies between the activations at 70 % and 90 %

# %%
import matplotlib.pyplot as plt
import pandas as pd

from repro.experiments.arbitration import (
    adaptation_configs,
    control_frame,
    figure_run,
    loop_claims,
    loop_verdicts,
    loops_frame,
)
from repro.experiments.claims import claims_frame
from repro.experiments.closed_loop import calibrated_threshold, share_activation
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.plotting.arbitration import plot_loop_entries, plot_metrics

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    duration_s=duration_s,
    quick_duration_s=quick_duration_s,
    recovery=recovery,
    effort_adaptation=effort_adaptation,
    threshold_weight=threshold_weight,
)
use_style()
configs = adaptation_configs(
    quick=p.quick,
    duration_s=p.duration_s,
    quick_duration_s=p.quick_duration_s,
    effort_adaptation=p.effort_adaptation,
    threshold_weight=p.threshold_weight,
    recovery=p.recovery,
)
results = {label: figure_run(config, seed=p.seed) for label, config in configs.items()}
base = next(iter(configs.values()))
print(
    "person's activation at 90 / 70 / 10 % of the force:",
    ", ".join(f"{share_activation(base, s):.4f}" for s in (0.9, 0.7, 0.1)),
)
print(f"A_th between the robot's 70 % and 90 % shares instead: {calibrated_threshold(base, (0.1, 0.3)):.4f}")

# %%
fig, axes = plt.subplots(len(results) + 1, 1, figsize=(11, 9), sharex=False)
for ax, (label, res) in zip(axes, results.items()):
    plot_metrics(ax, res)
    ax.set_title(f"f, m and a: {label}")
    ax.set_xlabel("time (s)")
loops = loops_frame(results)
plot_loop_entries(axes[-1], loops)
axes[-1].set_title("entries into the high state per fatigue loop (hatched: cut by the end of the run)")
fig.tight_layout()
table = claims_frame(
    [claim for label, res in results.items() for claim in loop_claims(res, label, "App. Fig. 8")]
)
data = {f"control {label}": control_frame(res, every_s=0.1) for label, res in results.items()}
data["loops"] = loops
data["claims"] = table
save_figure(fig, "arbitration_app08_fatigue_adaptation", data, p.output_dir, allow_nan=["m", "f", "end_s"])

# %% [markdown]
# The loops per variant, and the paper's observation as three `measured` claims per variant: the
# high state in the first two loops (`== 2`), none after them (`== 0`), and at least one loop after
# the second to judge (`>= 1`).  `matches_paper` is True only when all three hold.
#
# **Which variant matches the paper's account** (with the default parameters; the table below is
# the evidence and is recomputed on every run):
# - the unchanging person reaches the high state in every loop: it does not match;
# - (a), the adapting person, reaches the high state in the first two loops and never after, the
#   first half of the paper's account; but after two rests the person's activation at the robot's
#   10 % share is about A_th, so with the envelope's noise rise and recovery of Eq. (10) balance, f
#   settles in the low interval and no later loop starts: the "intermediate state in every loop"
#   part is not seen;
# - (b), the calibrated threshold, cycles between 10 % and 30 % assistance from the first loop on
#   and never reaches the high state: the second half of the account without the first.
#
# So neither hypothesis alone reproduces the whole observation; (a) comes closest to "high state
# only in the first two loops".  Both are hypotheses about the paper's subject, not findings: the
# paper reports neither the subject's effort over time nor their activation at each share.

# %%
print(loops.to_string())
print(loop_verdicts(results).to_string())
pd.DataFrame(table)
