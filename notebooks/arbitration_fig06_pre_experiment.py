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
# # Paper 2, Fig. 6 — the pre-experiment: arbitration value for every combination of the metrics
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. III-A).
# Eight simulated runs of the arbitration FSM (`repro.arbitration.Arbiter`, 200 Hz).
# Left column: manipulability m held in the low, middle and high interval, and m not measured,
# while fatigue f rises uniformly 0 → 1 in 50 s and falls back; right column: the mirror.
#
# **Where we differ from the paper.** Eq. (1) read literally feeds a(t) back into E(t) (Eq. 2) and
# a never leaves its initial value (a 0.1 → 0.9 step is still at 0.1000000017 after 2000 steps).
# We advance a linear ramp over 5 s (1000 steps at 200 Hz) and pass it through the paper's sigmoid
# (denominator 0.02), rescaled so every transition starts at a₀ and ends exactly at a_t after 5 s;
# falling steps mirror rising ones. "m = 0" in the paper's caption (panel (0,3)) means *not
# measured*: the FSM runs single-metric arbitration on f alone.

# %% tags=["parameters"]
seed = 0  # the FSM is deterministic; kept for a uniform interface
quick = False
output_dir = "../figures"
data_source = "synthetic"  # the metric profiles are generated (repro.arbitration.pre_experiment)
rate_hz = 200.0
ramp_s = 50.0

# %%
import itertools

import matplotlib.pyplot as plt

from repro.arbitration import pre_experiment
from repro.plotting import save_figure, use_style

use_style()
if quick:
    ramp_s = min(ramp_s, 20.0)  # shorter sweeps; every transition still completes (5 s each)
data = pre_experiment(rate_hz=rate_hz, ramp_s=ramp_s)
# Plot (and store in the sidecar) every 10th sample, 20 Hz: the 5 s transitions stay smooth.
shown = data[data.groupby("panel").cumcount() % 10 == 0]

# %%
labels = {
    (0, 0): "m low (0.15), f swept",
    (0, 1): "m middle (0.5), f swept",
    (0, 2): "m high (0.85), f swept",
    (0, 3): "m not measured, f swept",
    (1, 0): "f low (0.15), m swept",
    (1, 1): "f middle (0.5), m swept",
    (1, 2): "f high (0.85), m swept",
    (1, 3): "f not measured, m swept",
}
fig, axes = plt.subplots(4, 2, figsize=(9, 9), sharex=True, sharey=True)
for (column, row), panel in shown.groupby(["column", "row"]):
    ax = axes[row, column]
    ax.axhspan(0.3, 0.7, color="0.92", lw=0)
    ax.plot(panel.t, panel.m, color="tab:red", lw=1, label="m")
    ax.plot(panel.t, panel.f, color="tab:green", lw=1, label="f")
    ax.plot(panel.t, panel.a, color="k", lw=1.6, label="a")
    ax.set_title(f"({column},{row}) {labels[(column, row)]}")
    ax.set_ylim(-0.05, 1.05)
for ax in axes[-1]:
    ax.set_xlabel("time (s)")
for ax in axes[:, 0]:
    ax.set_ylabel("value")
axes[0, 0].legend(loc="upper right", ncol=3)
fig.tight_layout()
save_figure(fig, "arbitration_fig06_pre_experiment", shown, output_dir, allow_nan=["m", "f"])

# %% [markdown]
# Read the panels against the paper's functionalities: **fatigue hysteresis** — in every left
# panel a stays at 0.9 on the way down until f falls below 0.3, skipping 0.6/0.3;
# **conservative behaviour** — (0,0): with m low a is 0.9 whatever f does; **modularity** —
# (0,3) and (1,3): single-metric levels 0.1 / 0.5 / 0.9.

# %%
summary = (
    data.groupby("panel")["level"]
    .apply(lambda s: [k for k, _ in itertools.groupby(s.round(2))])
    .rename("levels visited, in order")
)
summary
