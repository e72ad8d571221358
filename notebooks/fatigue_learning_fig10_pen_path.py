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
# # Paper 1, Fig. 10 — the pen path of Baxter executing the learned task, and the paper's claim
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 5.3.
# The seven joint trajectories learned with the fatigue-weighted GMM (Figs. 8-9,
# `repro.experiments.fatigue_learning.session_claim`) are replayed on Baxter in PyBullet
# (`repro.sim.baxter`, kinematic replay) and the pen tip is recorded: rest on O -> A -> around O
# -> B -> around O -> C -> back onto O.
# (a) the path in 3-D with the circles A, B, C on the table and the stacked-cylinder obstacle O;
# (b) the top view, with the same pipeline learned with equal weights and the clean reference.
#
# **The claim, measured.** The paper says the weighted model's trajectory is "much closer to that
# of the desirable condition where little fatigue exists". Our synthetic sessions know that
# condition (the clean reference), so we measure the RMSE of the reproduction to it (after DTW onto
# the reference's clock) in joint space and along the pen path, weighted vs equal weights, on the
# default seed and (full mode) on 20 seeds. Goals, stated before the numbers: ratio <= 0.8 on the
# default seed; weighted / equal below 1 (the median over seeds); at least 18 of 20 seeds below 1
# (share >= 0.9); every poke inside our scene's circle of radius 0.03 m.  The tables below give
# what we measure, met or not; these rows are findings of ours (the generator makes later trials
# worse with the same fatigue factor that lowers their weights, so the direction is built in and
# only the learner's own error can hide it).
#
# **Where we differ from the paper.** Synthetic demonstrations and a kinematic replay in
# simulation (no real Baxter); the paper reports no numbers for its claim.  The trials are selected
# around the onset of fatigue estimated from the session's synthetic sEMG as in Fig. 6 (AIE of band
# [0, 10) Hz on the biceps channel, cubic inflection:
# `repro.experiments.fatigue_learning.select_trials`); the weights
# are the paper's 0.9 ... 0.2.  "Does not hit the obstacle": no link penetrates O, and the
# pen penetrates it by less than 1 mm while the tip is more than 2 cm from the rest place (the pen
# starts and ends resting on O's top by design; how far it presses into it there is reported apart).

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
fs: float = 50.0  # joint-recording rate, Hz
n_seeds: int = 20  # seeds of the claim's sweep (0 .. n_seeds - 1)
sweep_fs: float = 25.0  # recording rate in the sweep, Hz (halves its ~4 min at 50 Hz; same pipeline)
n_components: int = 16  # Gaussian components per joint, K (paper 1: 16)
scheme: str = "paper"  # trial weights: "paper" 0.9 ... 0.2, "factor" (our fatigue factors), "equal"
channel: int = 1  # onset of fatigue: sEMG channel, 0-based (1: biceps)
band: str = "low"  # onset: subband of the AIE ("low": [0, 10) Hz, the paper's)
window_s: float = 2.0  # onset: feature window, s

# %%
import pandas as pd

from repro.experiments.claims import claims_frame
from repro.experiments.fatigue_learning import (
    SWEEP_COLUMNS,
    claim_over_seeds,
    gmr_floor,
    pen_path_claims,
    session_claim,
    sweep_summary,
)
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.fatigue_learning import draw_pen_path

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    fs=fs,
    n_seeds=n_seeds,
    sweep_fs=sweep_fs,
    n_components=n_components,
    scheme=scheme,
    channel=channel,
    band=band,
    window_s=window_s,
)
use_style()
knobs = dict(
    n_components=p.n_components, scheme=p.scheme, channel=p.channel, band=p.band, window_s=p.window_s
)
# quick: fewer samples, same pipeline, and no sweep (its table is the default seed's row)
claim = session_claim(p.seed, fs=25.0 if p.quick else p.fs, **knobs)
# the claim over seeds (full mode: n_seeds sessions at sweep_fs, cached; quick: the default seed)
if p.n_seeds and not p.quick:
    sweep = claim_over_seeds(range(p.n_seeds), fs=p.sweep_fs, check_obstacle=False, **knobs)
else:
    sweep = pd.DataFrame([claim.summary()])
claims = claims_frame(pen_path_claims(claim, sweep, quick=p.quick, sweep_fs=None if p.quick else p.sweep_fs))

# %%
fig, axes = figure_grid([["path", "top"]], figsize=(11, 4.8), projections={"path": "3d"})
data = draw_pen_path(axes, claim, p.scheme)
save_figure(fig, "fatigue_learning_fig10_pen_path", {"pen_path": data, "claims": claims}, p.output_dir)

# %% [markdown]
# Pokes (closest approach of the pen tip to each circle's centre, m) and obstacle clearance (m):

# %%
claim.pokes.pivot(index="circle", columns="model", values="distance_m")

# %%
claim.clearance

# %% [markdown]
# The claim on the default seed: RMSE to the clean reference, weighted vs equal weights
# (ratio < 1: the fatigue weights bring the reproduction closer to the desirable condition).

# %%
pd.Series(claim.summary())

# %% [markdown]
# The claim over seeds (full mode: 20 seeds at the sweep's recording rate; each row a different
# session: onset, trials, demonstrations).

# %%
sweep[SWEEP_COLUMNS]

# %%
sweep_summary(sweep)

# %% [markdown]
# **Why the pen-path ratio is close to 1 with 16 components.** The same pipeline learned from six
# copies of the *clean* reference already misses it (the GMR of 16 Gaussians cannot follow every
# turn of a 20 s, four-move task): that floor is of the size of the fatigue effect on the pen path,
# while a plain weighted average of the aligned demonstrations (no model) shows what the weights
# alone would buy.  Full mode also repeats the default seed with 32 components (not the paper's).

# %%
gmr_floor(claim, n_components=p.n_components, more_components=None if p.quick else 32)

# %% [markdown]
# The claims rows, all `measured`: on the default seed and over seeds, weighted against equal
# weights (ratio < 1 and a majority of seeds below 1), the pokes inside the circles, no collision.

# %%
claims
