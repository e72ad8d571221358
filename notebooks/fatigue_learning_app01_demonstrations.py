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
# # Paper 1, appendix figure (not in the paper) — the 30 synthetic demonstrations, coloured by fatigue
#
# Sec. 5.2 of *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG
# Signals* records Baxter's seven right-arm joint angles in 30 demonstrations of A → O → B → O →
# C → O.  We have no recording, so `repro.synthetic.demonstrations.make_demonstrations` generates
# them from one teaching session (`repro.synthetic.session.make_session(seed)`, the same latent
# fatigue that drives the synthetic sEMG): a clean reference pen path solved by IK on Baxter, then
# per trial a fatigue-dependent time warp (slower, more uneven), a smooth path deviation and an
# 8-12 Hz tremor, mapped to joint space and checked by replaying the joints on the robot.
#
# Top: the seven joint angles of every trial (colour = latent fatigue) and the clean reference
# (black).  Bottom: the pen paths seen from above and from the side, and what the truth says
# fatigue does: 8-12 Hz tremor power of the pen tip and mean distance from the reference path,
# per trial.
#
# **Where we differ from the paper.** Everything here is synthetic (the paper's raw demonstrations
# are not published); the fatigue model is ours (see the module docstring).  Traces are drawn at
# 10 Hz (every 5th sample of the 50 Hz recording) to keep the sidecar small; the tremor and
# deviation panels are computed at the full rate.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
fs: float = 50.0  # joint-recording rate, Hz
n_trials: int = 30  # trials of the session

# %%

from repro.experiments.fatigue_learning import demonstration_summary
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_demonstrations
from repro.synthetic.demonstrations import make_demonstrations
from repro.synthetic.session import make_session

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir, fs=fs, n_trials=n_trials)
use_style()
session = make_session(p.seed, n_trials=8 if p.quick else p.n_trials)  # quick: fewer trials, same generator
demos = make_demonstrations(session, fs=p.fs)
step = int(round(p.fs / 10))  # draw at 10 Hz
summary = demonstration_summary(demos)

# %%
joints = list(demos.paper_joint_names)
layout = [joints[:4], [*joints[4:], "top"], ["front", "front", "tremor", "distance"]]
fig, axes = figure_grid(layout, figsize=(12, 9), height_ratios=[1, 1, 1.1], engine="constrained")
# One table: every 10 Hz sample of every trial with its trial's summary repeated alongside.
data = draw_demonstrations(axes, demos, summary, step)
save_figure(fig, "fatigue_learning_app01_demonstrations", data, p.output_dir)

# %% [markdown]
# Trial 0 in the sidecar is the clean reference; each row also carries its trial's summary.  Every trial pokes
# A, B and C within a few millimetres (the circles have a 3 cm radius), while tremor and path
# deviation grow with the latent fatigue, as the generator's truth says.

# %%
summary.table.round(4)
