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
# # Paper 1, App. 4 — the subband AIF on real sustained contractions that no one here recorded
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 2 and
# Figs. 1–2, splits the sEMG into three subbands (< 10, 10–50, > 50 Hz at the MYO's 200 Hz) and takes
# the mean instantaneous amplitude (AIE) and frequency (AIF) of each over 2 s windows as fatigue
# features; only the low band is used afterwards, because "lower frequency sEMG signals have been
# found more prominent in identifying muscle fatigue". The paper shows these features on one 2 s
# segment and never over a sustained contraction. Here they are computed over three real ones.
#
# **The recordings** (`data/real/`, `data/real/README.md`): Backyard Brains recordings from E. C.
# McKiernan's *electrophys* practicals (data CC0): `S10_EMG_bicep_sustainedMax.wav` (44.1 kHz,
# 26 s), `S10_EMG_calf_sustainedMax.wav` (44.1 kHz, 32 s), `S6_EMG_calf_sustained.wav` (10 kHz,
# 102 s). **What they are not**: a hobby amplifier with an unstated analogue filter and gain (the
# samples are audio counts, not mV), one or two subjects, one contraction each, and **no force
# measured**, so nothing says how strong the contraction was or when the subject could no longer
# hold it. They are real sEMG of a contraction held to fatigue, read through
# `repro.io.read_recording` like any user's file.
#
# **What is done** (`repro.experiments.real_recordings`): the hold is where the 0.25 s RMS envelope
# exceeds 20 % of its 95th percentile, less 0.5 s at each end; paper 1's AIE/AIF (DESA-1, 2 s windows)
# are computed over the hold at the native rate and after `Recording.resample(200)`
# (`scipy.signal.resample_poly`, its Kaiser-window FIR as anti-alias filter); the low band's AIF is
# fitted with a straight line over the hold (slope, 95 % interval from Student's t, windows taken as
# independent). Beside it, the classic fatigue index: the median frequency of the whole signal
# (Welch, 2 s windows), which falls as a muscle fatigues (De Luca 1984; paper 1, Sec. 1).
#
# **Where the reading is ours.** The paper states no expected direction for the low band's AIF (its
# Sec. 1 cites a falling median frequency); "does the low band's AIF fall over a sustained contraction"
# is our question, so the low band's rows are of kind `finding`, with the goal, stated before the
# numbers: the low band's AIF falls over a sustained contraction (upper 95 % bound < 0).  The median
# frequency's rows are `measured`: Sec. 1 cites its fall as the fatigue index.

# %% tags=["parameters"]
seed: int = 0  # unused: nothing is random here
quick: bool = False  # quick: the first recording only
output_dir: str = ""  # empty: build/figures (git-ignored), make figures passes figures/

# %%
from repro.experiments.claims import claims_frame
from repro.experiments.real_recordings import finding_sentence, real_recordings_claims, real_recordings_study
from repro.notebook import check_parameters
from repro.plotting import figure_grid, save_figure, use_style
from repro.plotting.real_recordings import draw_real_recordings

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir)
use_style()
study = real_recordings_study(quick=p.quick)
claims = claims_frame(real_recordings_claims(study.trends))
print(finding_sentence(study.trends))

# %%
n_recordings = study.windows.recording.nunique()
fig, axes = figure_grid((n_recordings, 2), figsize=(10, 2.6 * n_recordings + 0.6))
draw_real_recordings(axes, study)  # draws the study's tables, saved below with the claims
save_figure(
    fig,
    "fatigue_learning_app04_real_recordings",
    {
        "windows": study.windows,
        "median_frequency": study.median_frequency,
        "trends": study.trends,
        "claims": claims,
    },
    p.output_dir,
    allow_nan=["mean_hz"],
)

# %% [markdown]
# The slopes of every band at both rates, and of the median frequency (`falls`: the whole 95 %
# interval lies below 0). `mean_hz` is the band's mean AIF over the hold. Between the native rate and
# 200 Hz the low band's moves by 0.15–0.6 Hz and the mid band's by 3.5–4.9 Hz (lower at 200 Hz: the
# energy separation's estimate depends on the phase step per sample); the high band is a different
# band at 44.1 kHz (50 Hz to 22 kHz instead of 50–100 Hz), so its AIF is not comparable across rates.

# %%
study.trends[
    [
        "recording",
        "rate",
        "band",
        "mean_hz",
        "slope_hz_per_s",
        "ci_low_hz_per_s",
        "ci_high_hz_per_s",
        "windows",
        "falls",
    ]
]

# %% [markdown]
# **Reading it** (the numbers are in the sentence printed above, written from the slopes by
# `finding_sentence`, and in the table): where the median frequency's intervals lie below zero the
# muscles show the classic spectral sign of fatigue; where the low band's intervals contain zero its
# AIF does not follow.  Its mean value (in the table) sits close to the band's upper edge at 10 Hz:
# the sEMG spectrum rises through the whole low band, so its dominant frequency is set by the filter
# edge rather than by the muscle.  The low band's amplitude (AIE), the feature paper 1 uses for the
# onset (Fig. 6), is in the sidecar's `windows` panel.

# %%
claims
