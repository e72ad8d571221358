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
# the figure cannot drift from what the FSM does (`repro.plotting.arbitration.draw_fsm`). As in
# the paper, arrows leave the initial state (a = 0, no metric) towards each state; conditions on
# m are red, on f green, on both black.
#
# **Where we differ from the paper.** The paper draws the fatigue hysteresis only in the text
# (Discussion D); we draw it as its own loop on the maximum-assistance state. "One metric is 0"
# in the paper means *not measured* here (`None`/NaN), so a measured value of exactly 0 is a
# valid low value, not a missing sensor.  Not drawn, but part of the FSM: after a transition
# starts the state is held for the dwell time (5 s), counted from the start of the transition.

# %% tags=["parameters"]
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/

# %%
import matplotlib.pyplot as plt

from repro.arbitration import state_conditions
from repro.experiments.claims import claims_frame
from repro.experiments.fsm_claims import fsm_claims
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.plotting.arbitration import draw_fsm

p = check_parameters(quick=quick, output_dir=output_dir)
use_style()
conditions = state_conditions()
conditions

# %%
fig, ax = plt.subplots(figsize=(11, 4.6))
draw_fsm(ax, conditions)
claims = claims_frame(fsm_claims())
save_figure(fig, "arbitration_fig03_fsm", {"figure": conditions, "claims": claims}, p.output_dir)

# %% [markdown]
# The claims: Fig. 3's intervals (a consistency check of our FSM) and Eq. (1)-(2) read literally
# (a measured failure: the step never leaves a₀, which is why we use the ramp of
# `repro.arbitration.fsm`, see Fig. 6).

# %%
claims
