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
# # Paper 1 explorer — the onset of fatigue and the fatigue weights
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 5.3.
# Two controls, each a library function that returns a figure and the numbers it drew
# (`repro.explore.fatigue_learning`):
#
# 1. **Onset of fatigue** (`onset_view`): session seed, sEMG fatigue severity (0: no fatigue in the
#    signal, 1: the generator's defaults), channel (0-based; 1 is the biceps), band (`low` < 10 Hz,
#    `mid` 10–50 Hz, `high` > 50 Hz) and window (s) → the windowed AIE over the 30 trials, its cubic,
#    the onset (labelled *NOT trusted* when `fatigue_onset`'s flags say so) and the six selected trials
#    (our Fig. 6).
# 2. **Weighting** (`weighting_view`, press *Run*: one learning takes a few seconds): K (Gaussians per
#    joint), weighting scheme (`paper` preset weights 0.9 … 0.2, `factor` our fatigue factors, `equal`)
#    and the severity of the demonstrations' fatigue effects → the learned pen paths (weighted and
#    equal) against the clean reference and the weighted / equal pen-path RMSE ratio (our Fig. 10 at
#    one seed; < 1: the weights help).
#
# Run top to bottom in JupyterLab (`make lab`) to get the widgets (`repro.explore.explorer` builds and
# shows each panel: the same widget layer as paper 2's explorer). Under papermill (no front end)
# the notebook draws the onset view at its parameters and saves that one figure.
#
# With `interactive=False` (what `make figures` and the tests pass, and what to pass to papermill:
# `-p interactive False`) the widgets are not created: nbclient, which papermill runs on, can
# block for ever on a cell that creates widgets, with no front end to answer them.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored), make figures passes figures/
severity: float = 1.0  # scale of the synthetic fatigue effects (0: none, 1: the generator's)
channel: int = 1  # 0-based MYO channel: 1 is the biceps
band: str = "low"  # "low" (< 10 Hz), "mid" (10-50 Hz), "high" (> 50 Hz)
window_s: float = 2.0  # feature window, s
n_components: int = 16  # K, Gaussians per joint (paper: 16)
scheme: str = "paper"  # "paper", "factor" or "equal"
interactive: bool = True  # False: no widgets (make figures and the tests run it so, see below)

# %%
from repro.explore import explorer
from repro.explore.fatigue_learning import ONSET_KNOBS, WEIGHTING_KNOBS, onset_view, weighting_view
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    severity=severity,
    channel=channel,
    band=band,
    window_s=window_s,
    n_components=n_components,
    scheme=scheme,
    interactive=interactive,
)
use_style()

# %% [markdown]
# The onset view at the parameters above, saved (this is what papermill and `make figures` produce):

# %%
view = onset_view(
    seed=p.seed, severity=p.severity, channel=p.channel, band=p.band, window_s=p.window_s, quick=p.quick
)
print(view.summary)
files = save_figure(
    view.figure,
    "fatigue_learning_explore_onset_and_weights",
    view.data,
    p.output_dir,
    allow_nan=["factor", "truth_fatigue", "onset_trial", "true_onset_trial"],
)

# %% [markdown]
# ## 1. Onset of fatigue

# %%
if p.interactive:
    onset_panel = explorer(
        onset_view,
        ONSET_KNOBS,
        seed=p.seed,
        severity=p.severity,
        channel=p.channel,
        band=p.band,
        window_s=p.window_s,
        quick=p.quick,
    )

# %% [markdown]
# ## 2. Weighting: K, scheme and severity → learned vs reference pen path

# %%
if p.interactive:
    weighting_panel = explorer(
        weighting_view,
        WEIGHTING_KNOBS,
        manual=True,
        seed=p.seed,
        severity=p.severity,
        n_components=p.n_components,
        scheme=p.scheme,
    )
