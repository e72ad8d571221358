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
# # Paper 2, App. Fig. 8 — Fig. 11's loops and Fig. 10's rest as mechanisms
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration*, Sec. III-E and
# Discussion A: in Fig. 11 (high manipulability pose, triceps, R = 0.5) "the fatigue level only
# reaches the maximum state in two loops.  Afterward, it only gets to the intermediate state in
# every loop".  Discussion D: after Fig. 10's sideways pose the robot keeps maximum assistance in
# the high pose, "providing additional 5 seconds of rest".
#
# **The structural result** (`repro.experiments.fatigue_loops`): for a time-invariant person every
# loop from f = 0.3 on starts from the same state (f at the threshold, the FSM at 0.1), so it is
# the same loop; "two high loops, then intermediate ones" needs a change over time.  The first
# claim row checks it without noise (Eq. (10) on the true activation, with the FSM).
#
# **The regions.** Stored grids (`make sweeps`, `data/sweeps/fig11_*.csv`, `fig10_rest.csv`): Fig. 11's
# experiment over the activation threshold A_th (the paper does not state it) x an effort factor
# (the person's activation per newton scaled after each rest, `PersonConfig.effort_adaptation`;
# 1 = the unchanging person), 20 seeds each, with the EMG noise, the envelope and recovery; the
# same without noise on a finer grid; and the rest carried into Fig. 10's high pose over R in
# [0.1, 0.5].  A cell "matches" when the first two loops reach the high state, no later loop does,
# and at least one later loop is seen (240 s runs).  Goals, stated before the sweep: the account
# holds on at least 50% of seeds for some A_th and effort factor (>= 1 cell); no A_th reproduces the
# account without a change over time (share <= 0.1); hypothesis (a) holds on at least 90% of seeds
# (share >= 0.9); a band
# of effort factors at least 0.05 wide reproduces the account at A_th = 0.05; 5 s +/- 50 % is
# reached for some R in [0.1, 0.5].
#
# **Where we differ from the paper.** The sweeps run the closed loop with the robot replaced by an
# ideal force split (`repro.experiments.ideal_loop`; it gives Fig. 10's 14.835 s rest at R = 0.1
# exactly as the PyBullet run does, tested); the three example runs below are the full closed loop
# with PyBullet (six minutes).  The person models are hypotheses about the paper's subject: the
# paper reports neither the effort over time nor A_th.  Quick mode draws the stored grids and runs
# the example for 70 s.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 360.0
quick_duration_s: float = 70.0  # quick: the first loop of the unchanging person
recovery_rate: float = 0.5  # R of Eq. (10) (the paper's choice in Fig. 11)
effort_adaptation: float = 0.6  # (a): factor on the effort per newton after each rest episode
threshold_weight: float = 0.5  # (b): where A_th lies between the activations at 70 % and 90 %

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import (
    adaptation_configs,
    control_frame,
    figure_run,
    loop_claims,
    loops_frame,
)
from repro.experiments.claims import claims_frame
from repro.experiments.fatigue_loops import (
    load_loops,
    loop_regions,
    loop_sentences,
    region_claims,
    rest_claims,
    rest_summary,
    structural_claim,
)
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.plotting.arbitration import draw_loop_entries, draw_loop_regions, draw_metrics, draw_rest_vs_rate

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    duration_s=duration_s,
    quick_duration_s=quick_duration_s,
    recovery_rate=recovery_rate,
    effort_adaptation=effort_adaptation,
    threshold_weight=threshold_weight,
)
use_style()
grids, meta, stale = load_loops()
print(
    "STALE: the stored grids were made by other library code (run make sweeps)"
    if stale
    else "stored grids, current code"
)
regions = loop_regions(grids["loops"])
rest = rest_summary(grids["rest"])
configs = adaptation_configs(
    quick=p.quick,
    duration_s=p.duration_s,
    quick_duration_s=p.quick_duration_s,
    effort_adaptation=p.effort_adaptation,
    threshold_weight=p.threshold_weight,
    recovery_rate=p.recovery_rate,
)
results = {label: figure_run(config, p).result for label, config in configs.items()}
for sentence in loop_sentences(regions, grids["noise_free"], rest):
    print("-", sentence)

# %%
fig = plt.figure(figsize=(12, 11))
grid = fig.add_gridspec(3, 3)
draw_loop_regions(fig.add_subplot(grid[0, 0]), regions, title="share of 20 seeds matching (EMG noise)")
draw_loop_regions(
    fig.add_subplot(grid[0, 1]),
    grids["noise_free"],
    value="matches_paper",
    title="matches without noise (1 = yes)",
)
draw_rest_vs_rate(fig.add_subplot(grid[0, 2]), grids["rest"], rest)
for k, (label, res) in enumerate(results.items()):
    ax = fig.add_subplot(grid[1, k])
    draw_metrics(ax, res)
    ax.set_title(label, fontsize=7)
    ax.set_xlabel("time (s)")
loops = loops_frame(results)
draw_loop_entries(fig.add_subplot(grid[2, :]), loops)
fig.tight_layout()
table = claims_frame(
    [
        structural_claim(),
        *region_claims(regions, grids["noise_free"]),
        *rest_claims(rest),
        *[claim for label, res in results.items() for claim in loop_claims(res, label, "App. Fig. 8")],
    ]
)
data = {f"control {label}": control_frame(res, every_s=0.1) for label, res in results.items()}
data |= {"loops": loops, "regions": regions, "noise_free": grids["noise_free"], "rest": rest, "claims": table}
save_figure(fig, "arbitration_app08_fatigue_adaptation", data, p.output_dir, allow_nan=["m", "f", "end_s"])

# %% [markdown]
# The claims (the sentences printed above are written from the same grids by
# `repro.experiments.fatigue_loops.loop_sentences`, tested against them):

# %%
table
