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
# # Paper 2 explorer — the FSM, the fatigue model and the arm's manipulability
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. II, Eq. 1-12,
# Figs. 3-4).  Three controls, each a library function of its knobs
# (`repro.explore.arbitration`, tested in `tests/test_explore_arbitration.py`) that returns the
# numbers it drew and the figure:
#
# 1. **FSM** (`explore_fsm`): the levels of m and f over three thirds of a 90 s run (`m1`-`m3`,
#    `f1`-`f3`; untick `measure_m`/`measure_f` for a metric that is not measured), the interval
#    thresholds `low`/`high`, `dwell_s` (minimum time in a state, counted from the start of a
#    transition) and `transition_s` → a(t) through `repro.arbitration.Arbiter`.
# 2. **Fatigue** (`explore_fatigue`): a lifting schedule (`lift_level`, `lift_s`, `rest_s`,
#    `cycles`), the MVC the chain divides the envelope by (`mvc`, mV; the synthetic person's true
#    MVC is the anterior-deltoid preset, 0.25 mV), `t_end_s` (C_F of Eq. 12), the recovery rate
#    `recovery_rate` (R) and `activation_threshold` (A_th of Eq. 10) → synthetic EMG → envelope →
#    activation → f(t), the FSM's a(t) on f alone, and the time in the high-assistance state.
# 3. **Arm** (`explore_arm`): the four joint angles of our arm model → force ellipsoid, the terms
#    of Eq. (9) and m (raw and normalised with our calibrated sigmoid, see App. 9).
#
# Run in JupyterLab (`make lab`) to move the sliders (`repro.explore.explorer` builds and shows each
# panel: the same widget layer as paper 1's explorer).  Under papermill (no front end) the
# notebook draws the three controls at their defaults into one saved figure.
#
# **Where we differ from the paper.** The paper has no explorer; the profiles, the lifting schedule
# and the arm model are ours (as in the other notebooks of paper 2).
#
# With `interactive=False` (what `make figures` and the tests pass, and what to pass to papermill:
# `-p interactive False`) the widgets are not created: nbclient, which papermill runs on, can
# block for ever on a cell that creates widgets, with no front end to answer them.

# %% tags=["parameters"]
seed: int = 0  # seed of the synthetic EMG
quick: bool = False  # the defaults are already quick: the same run in both modes
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
interactive: bool = True  # False: no widgets (make figures and the tests run it so, see below)

# %%
from repro.explore import explorer
from repro.explore.arbitration import (
    ARM_KNOBS,
    FATIGUE_KNOBS,
    FSM_KNOBS,
    explore_arm,
    explore_fatigue,
    explore_fsm,
    explorer_overview,
)
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir, interactive=interactive)
use_style()
overview = explorer_overview(seed=p.seed)
save_figure(overview.figure, "arbitration_explore_fsm_and_fatigue", overview.data, p.output_dir)

# %% [markdown]
# ## 1. FSM: m and f profiles, thresholds, dwell and transition → a(t)

# %%
if p.interactive:
    fsm_panel = explorer(explore_fsm, FSM_KNOBS)

# %% [markdown]
# ## 2. Fatigue: activation schedule, MVC, T_end, R, threshold → f(t) and time in high assistance

# %%
if p.interactive:
    fatigue_panel = explorer(explore_fatigue, FATIGUE_KNOBS)

# %% [markdown]
# ## 3. Arm: four joint angles → force ellipsoid and m

# %%
if p.interactive:
    arm_panel = explorer(explore_arm, ARM_KNOBS)
