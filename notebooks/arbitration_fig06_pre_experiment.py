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
# falling steps mirror rising ones. The dwell (5 s) is counted from the start of a transition, so
# a new transition may begin as soon as the previous one has ended. "m = 0" in the paper's
# caption (panel (0,3)) means *not measured*: the FSM runs single-metric arbitration on f alone.

# %% tags=["parameters"]
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
rate_hz: float = 200.0  # the FSM's update rate
ramp_s: float = 50.0  # duration of each sweep of the swept metric, s
low: float = 0.3  # FSM interval thresholds (both metrics)
high: float = 0.7
dwell_s: float = 5.0  # minimum time in a state, from the start of the transition into it
transition_s: float = 5.0  # duration of the sigmoid transition (Eq. 1-2)

# %%
import matplotlib.pyplot as plt

from repro.arbitration import pre_experiment
from repro.experiments.arbitration import levels_visited, pre_experiment_frame
from repro.experiments.claims import claims_frame, panels_with_claims
from repro.experiments.fsm_claims import pre_experiment_claims
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.plotting.arbitration import draw_pre_experiment

p = check_parameters(
    quick=quick,
    output_dir=output_dir,
    rate_hz=rate_hz,
    ramp_s=ramp_s,
    low=low,
    high=high,
    dwell_s=dwell_s,
    transition_s=transition_s,
)
use_style()
# quick: shorter sweeps; every transition still completes (5 s each)
sweep_s = min(p.ramp_s, 20.0) if p.quick else p.ramp_s
fsm = dict(low=p.low, high=p.high, dwell_s=p.dwell_s, transition_s=p.transition_s)
data = pre_experiment(rate_hz=p.rate_hz, ramp_s=sweep_s, **fsm)
shown = pre_experiment_frame(data, every=10)  # 20 Hz at 200 Hz: the 5 s transitions stay smooth

# %%
fig, axes = plt.subplots(4, 2, figsize=(9, 9), sharex=True, sharey=True)
draw_pre_experiment(axes, shown)
fig.tight_layout()
claims = claims_frame(pre_experiment_claims(data, rate_hz=p.rate_hz, ramp_s=sweep_s))
save_figure(
    fig,
    "arbitration_fig06_pre_experiment",
    panels_with_claims(shown, claims),
    p.output_dir,
    allow_nan=["m", "f"],
)

# %% [markdown]
# Read the panels against the paper's functionalities: **fatigue hysteresis** — in every left
# panel a stays at 0.9 on the way down until f falls below 0.3, skipping 0.6/0.3;
# **conservative behaviour** — (0,0): with m low a is 0.9 whatever f does; **modularity** —
# (0,3) and (1,3): single-metric levels 0.1 / 0.5 / 0.9.

# %%
{panel: levels_visited(group["level"]) for panel, group in data.groupby("panel")}

# %% [markdown]
# The claims of this figure (consistency checks: they hold by our FSM's rules; the dwell row
# probes the FSM with f switching every second, since the slow ramps never test it):

# %%
claims
