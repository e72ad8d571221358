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
# # Paper 2, Fig. 3 — the arbitration finite state machine
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. II-A).
# The diagram is **drawn from the code**: every box and every condition comes from
# `repro.arbitration.state_conditions()`, which reduces the `Arbiter`'s own transition table, so
# the figure cannot drift from what the FSM does. As in the paper, arrows leave the initial state
# (a = 0, no metric) towards each state; conditions on m are red, on f green, on both black.
#
# **Where we differ from the paper.** The paper draws the fatigue hysteresis only in the text
# (Discussion D); we draw it as its own loop on the maximum-assistance state. "One metric is 0"
# in the paper means *not measured* here (`None`/NaN), so a measured value of exactly 0 is a
# valid low value, not a missing sensor.

# %% tags=["parameters"]
seed = 0  # the diagram is deterministic; kept for a uniform interface
quick = False
output_dir = "../figures"
data_source = "synthetic"  # nothing is loaded: the diagram comes from repro.arbitration

# %%
import matplotlib.pyplot as plt
from matplotlib.patches import FancyBboxPatch

from repro.arbitration import STATES, state_conditions
from repro.plotting import save_figure, use_style

use_style()
conditions = state_conditions()
conditions

# %%
COLOURS = {"m": "tab:red", "f": "tab:green", "mf": "black", "": "black"}
levels = sorted((lv for lv in STATES.values() if lv > 0), reverse=True)
xs = {lv: 0.1 + 0.8 * i / (len(levels) - 1) for i, lv in enumerate(levels)}
fig, ax = plt.subplots(figsize=(11, 4.6))
ax.set_axis_off()
ax.set_xlim(-0.02, 1.02)
ax.set_ylim(0.12, 1)
ax.grid(False)


def box(x, y, text, colour="white"):
    ax.add_patch(
        FancyBboxPatch(
            (x - 0.088, y - 0.05), 0.176, 0.1, boxstyle="round,pad=0.01", fc=colour, ec="black", lw=1.2
        )
    )
    ax.text(x, y, text, ha="center", va="center", fontsize=9)


top = conditions[conditions["mode"] == "none"].iloc[0]
box(0.5, 0.88, f"initial\na = {top.level:g}", "0.9")
ax.text(0.5, 0.96, top.condition, ha="center", fontsize=8)
for level in levels:
    x, y = xs[level], 0.55
    state = conditions[conditions.level == level].state.iloc[0]
    label = state.replace(" (", "\n(")  # long names on two lines
    box(x, y, f"a = {level:g}\n{label}", "#fde9d9" if level >= 0.6 else "#e2efda")
    ax.annotate(
        "",
        xy=(x, y + 0.055),
        xytext=(0.5, 0.83),
        arrowprops=dict(arrowstyle="->", lw=1, color="0.3", shrinkA=0, shrinkB=0),
    )
    rows = conditions[(conditions.level == level) & (conditions["mode"] != "hysteresis")]
    for i, row in enumerate(rows.itertuples()):
        ax.text(
            x,
            y - 0.09 - 0.045 * i,
            row.condition,
            ha="center",
            va="top",
            fontsize=7.5,
            color=COLOURS[row.metrics],
        )
hyst = conditions[conditions["mode"] == "hysteresis"].iloc[0]
x9 = xs[0.9]
ax.annotate(
    "",
    xy=(x9 - 0.085, 0.58),
    xytext=(x9 - 0.085, 0.52),
    arrowprops=dict(arrowstyle="->", lw=1.2, color="tab:green", connectionstyle="arc3,rad=-1.6"),
)
ax.text(
    x9,
    0.25,
    "hysteresis loop: " + hyst.condition.replace(": ", ":\n"),
    ha="center",
    va="top",
    fontsize=7.5,
    color="tab:green",
)
ax.text(
    0.99,
    0.99,
    "intervals (m and f)\nlow [0, 0.3)\nmiddle [0.3, 0.7)\nhigh [0.7, 1]",
    ha="right",
    va="top",
    fontsize=8,
    bbox=dict(fc="white", ec="0.6"),
)
ax.text(
    0.01,
    0.99,
    "multi-metric: 0.9, 0.6, 0.3, 0.1\nsingle-metric: 0.9, 0.5, 0.1",
    ha="left",
    va="top",
    fontsize=8,
)
save_figure(fig, "arbitration_fig03_fsm", conditions, output_dir)
