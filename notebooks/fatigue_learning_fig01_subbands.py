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
# # Paper 1, Fig. 1 — subband sEMG, its envelope and the dominant amplitude (AIE)
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 2.
# A 2 s segment of MYO sEMG (channel 2, 200 Hz) is split into the bands < 10 Hz, 10–50 Hz and
# > 50 Hz (`repro.emg.subbands`: zero-phase 4th-order Butterworth); in each band the instantaneous
# amplitude (the envelope, magenta dashes) is estimated by energy separation (`repro.emg.energy_separation`,
# DESA-1) and its mean over the window — the dominant amplitude AIE — is the green dash-dot line
# (`repro.emg.aie_aif`).
#
# Left: a **real** MYO recording (`data/myo-readings-12345-1/7.txt`, the first 5 s fist contraction
# of A. Frančič's MIT-licensed dataset); right: our **synthetic** MYO session (trial 1, the biceps channel).
#
# **Where we differ from the paper.** The paper's recording (biceps, a drawing task) is not public; the real
# data here are forearm gestures, so the AIE values differ (printed below beside the paper's).
# DESA samples where the energy is not positive or the arccos argument leaves (−1, 1) are masked
# (gaps in the envelope), not clipped; their share is printed. Each channel's mean (the MYO's DC
# offset) is removed before filtering. DESA-1 is ill-conditioned where the band's instantaneous
# frequency is near 0 (1 − G² → 0), which shows as short spikes of the envelope; we keep them (they
# are valid by the masking rule) and report AIE as the plain mean, as the paper does.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "real+synthetic"  # left column: data/myo-readings-12345-1; right: repro.synthetic.semg
myo_file = "../data/myo-readings-12345-1/7.txt"
channel = 1  # 0-based column: the MYO's second channel ("channel 2")
segment_s = 2.0
method = "desa1"

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.emg import aie_aif, band_limits, energy_separation, subbands
from repro.io import read_myo
from repro.plotting import save_figure, use_style
from repro.synthetic.semg import semg_session

use_style()
rec = read_myo(myo_file)
fs = rec.fs
contractions = rec.segments(7)
if quick:
    contractions = contractions[:1]
synthetic = semg_session(seed, max_duration_s=8.0 if quick else None)

# %% [markdown]
# The real recording's AIE and AIF per band, averaged over the 2 s windows of every fist contraction,
# on channel 2 and over all eight channels, beside the paper's values for its subject (DESA-1;
# the Hilbert estimate for comparison).


# %%
def band_means(segments, ch=None, est="desa1"):
    tables = [aie_aif(rec.emg[s].astype(float), fs, window_s=2.0, method=est) for s in segments]
    t = pd.concat(tables, ignore_index=True)
    if ch is not None:
        t = t[t.channel == ch]
    return t.groupby("band")[["aie", "aif", "invalid_fraction"]].mean()


paper = pd.DataFrame({"aie": [39.55, 22.29, 16.81], "aif": [4.57, 31.36, 62.95]})
ch2 = band_means(contractions, channel)
allch = band_means(contractions)
hil = band_means(contractions, channel, "hilbert")
comparison = pd.DataFrame(
    {
        "band (Hz)": [f"{lo:g}-{hi:g}" for lo, hi in band_limits(fs)],
        "paper AIE": paper.aie,
        "ours AIE ch2": ch2.aie.round(2),
        "ours AIE all ch": allch.aie.round(2),
        "paper AIF (Hz)": paper.aif,
        "ours AIF ch2 (Hz)": ch2.aif.round(2),
        "ours AIF Hilbert ch2 (Hz)": hil.aif.round(2),
        "invalid share ch2": ch2.invalid_fraction.round(3),
    }
)
print(comparison.to_string(index=False))


# %%
def segment_panel(x, start_s, label):
    """Subbands, DESA envelope and AIE of the ``segment_s`` window at ``start_s`` (one channel).

    The whole recording is filtered first and the window cut afterwards (no filter transients in it).
    """
    bands = subbands(x - x.mean(), fs)
    i0, n = int(round(start_s * fs)), int(round(segment_s * fs))
    cut = slice(i0, i0 + n)
    t = np.arange(n) / fs
    rows = [
        pd.DataFrame(
            {"source": label, "band": -1, "t": t, "x": (x - x.mean())[cut], "envelope": np.nan, "aie": np.nan}
        )
    ]
    for b, xb in enumerate(bands):
        env = energy_separation(xb, fs, method).amplitude[cut]
        rows.append(
            pd.DataFrame(
                {"source": label, "band": b, "t": t, "x": xb[cut], "envelope": env, "aie": np.nanmean(env)}
            )
        )
    return pd.concat(rows, ignore_index=True)


# real: 1 s into the first fist contraction (the label leads the muscle by about 0.3 s);
# synthetic: the 2 s around the middle activation burst of trial 1
real_x = rec.emg[contractions[0], channel].astype(float)
synth_x = synthetic.recordings[0][:, synthetic.biceps_channel].astype(float)
synth_start = max(0.0, len(synth_x) / fs / 2 - segment_s / 2)
data = pd.concat(
    [
        segment_panel(real_x, 1.0, "real MYO (fist)"),
        segment_panel(synth_x, synth_start, "synthetic (trial 1)"),
    ],
    ignore_index=True,
)

titles = {-1: "raw sEMG (mean removed)", 0: "band 0-10 Hz", 1: "band 10-50 Hz", 2: "band 50-100 Hz"}
fig, axes = plt.subplots(4, 2, figsize=(9, 8), sharex=True)
for col, (source, panel) in enumerate(data.groupby("source", sort=False)):
    for row, band in enumerate([-1, 0, 1, 2]):
        ax = axes[row, col]
        p = panel[panel.band == band]
        ax.plot(p.t, p.x, color="tab:blue", lw=0.8)
        if band >= 0:
            ax.plot(p.t, p.envelope, color="m", ls="--", lw=1, label="envelope (DESA-1)")
            ax.axhline(p.aie.iloc[0], color="g", ls="-.", lw=1.4, label=f"AIE = {p.aie.iloc[0]:.2f}")
            ax.legend(loc="upper right", ncol=2)
            # y range from the signal and the envelope's 99th percentile: rare DESA spikes run off-axis
            top = 1.35 * max(p.x.abs().max(), np.nanpercentile(p.envelope, 99))
            ax.set_ylim(-top, top)
        ax.set_title(f"{source}: {titles[band]}")
        ax.set_ylabel("counts")
for ax in axes[-1]:
    ax.set_xlabel("time (s)")
fig.tight_layout()
save_figure(fig, "fatigue_learning_fig01_subbands", data, output_dir, allow_nan=["envelope", "aie"])

# %% [markdown]
# The real forearm recording puts most of its amplitude in the > 50 Hz band, the paper's biceps recording
# in the < 10 Hz band (39.55 against 16.81): the paper's low band likely also carries movement artefact
# of the drawing task, which a gesture recording at rest posture does not have. The dominant
# frequencies agree better (within each band), and the Hilbert estimate sits closer to the paper's
# 4.57 / 31.36 / 62.95 Hz than DESA-1, whose energy weighting favours the upper part of each band.

# %%
comparison
