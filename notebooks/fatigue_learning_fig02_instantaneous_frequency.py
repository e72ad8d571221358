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
# # Paper 1, Fig. 2 — instantaneous and dominant frequencies of the subband sEMG (AIF)
#
# *Exploration of Muscle Fatigue Effects in Bioinspired Robot Learning from sEMG Signals*, Sec. 2.
# For each subband (< 10, 10–50, > 50 Hz) of a 2 s segment of MYO channel 2 at 200 Hz, the
# instantaneous frequency is tracked by energy separation (DESA-1, `repro.emg.energy_separation`;
# the Hilbert estimate `repro.emg.hilbert_am_fm` in grey for comparison), and its mean over the
# window — the dominant frequency AIF — is the green dash-dot line (`repro.emg.aie_aif`). The shaded
# strip is the band.
#
# Left: the **real** MYO recording (`data/myo-readings-12345-1/7.txt`, first fist contraction);
# right: our **synthetic** session (trial 1, biceps channel).
#
# **Where we differ from the paper.** Different subject and task (the paper's recording is not
# public); masked DESA samples (non-positive energy or arccos argument outside (−1, 1)) are gaps in
# the trace, never clipped to 0 or fs/2. DESA-2 is not used: it aliases above fs/4 = 50 Hz (a 70 Hz
# tone reads 30 Hz), so it cannot track the > 50 Hz band at the MYO's rate; DESA-1 is exact to fs/2.

# %% tags=["parameters"]
seed = 0
quick = False
output_dir = "../figures"
data_source = "real+synthetic"  # left column: data/myo-readings-12345-1; right: repro.synthetic.semg
myo_file = "../data/myo-readings-12345-1/7.txt"
channel = 1  # 0-based column: the MYO's second channel ("channel 2")
segment_s = 2.0

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.emg import aie_aif, band_limits, energy_separation, hilbert_am_fm, subbands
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
limits = band_limits(fs)


# %%
def frequency_panel(x, start_s, label):
    """Instantaneous (DESA-1, Hilbert) and dominant frequency of each subband in one window."""
    bands = subbands(x - x.mean(), fs)
    i0, n = int(round(start_s * fs)), int(round(segment_s * fs))
    cut = slice(i0, i0 + n)
    t = np.arange(n) / fs
    rows = []
    for b, xb in enumerate(bands):
        desa = energy_separation(xb, fs, "desa1")
        hil = hilbert_am_fm(xb, fs)
        f = desa.frequency[cut]
        rows.append(
            pd.DataFrame(
                {
                    "source": label,
                    "band": b,
                    "t": t,
                    "f_desa1": f,
                    "f_hilbert": hil.frequency[cut],
                    "aif": np.nanmean(f),
                    "invalid_fraction": 1 - desa.valid[cut].mean(),
                }
            )
        )
    return pd.concat(rows, ignore_index=True)


real_x = rec.emg[contractions[0], channel].astype(float)
synth_x = synthetic.recordings[0][:, synthetic.biceps_channel].astype(float)
synth_start = max(0.0, len(synth_x) / fs / 2 - segment_s / 2)
data = pd.concat(
    [
        frequency_panel(real_x, 1.0, "real MYO (fist)"),
        frequency_panel(synth_x, synth_start, "synthetic (trial 1)"),
    ],
    ignore_index=True,
)

fig, axes = plt.subplots(3, 2, figsize=(9, 7), sharex=True)
for col, (source, panel) in enumerate(data.groupby("source", sort=False)):
    for b in range(3):
        ax = axes[b, col]
        p = panel[panel.band == b]
        lo, hi = limits[b]
        ax.axhspan(lo, hi, color="0.93", lw=0)
        ax.plot(p.t, p.f_hilbert, color="0.6", lw=0.7, label="Hilbert")
        ax.plot(p.t, p.f_desa1, color="tab:blue", lw=0.9, label="DESA-1")
        ax.axhline(p.aif.iloc[0], color="g", ls="-.", lw=1.4, label=f"AIF = {p.aif.iloc[0]:.2f} Hz")
        ax.set_ylim(-5, fs / 2 + 5)
        ax.set_title(f"{source}: band {lo:g}-{hi:g} Hz ({100 * p.invalid_fraction.iloc[0]:.0f} % masked)")
        ax.set_ylabel("frequency (Hz)")
        ax.legend(loc="upper right", ncol=3)
for ax in axes[-1]:
    ax.set_xlabel("time (s)")
fig.tight_layout()
save_figure(fig, "fatigue_learning_fig02_instantaneous_frequency", data, output_dir, allow_nan=["f_desa1"])

# %% [markdown]
# Dominant frequencies of the real recording over all 2 s windows of the fist contractions (channel 2),
# beside the paper's 4.57 / 31.36 / 62.95 Hz.

# %%
tables = {
    m: pd.concat([aie_aif(rec.emg[s].astype(float), fs, 2.0, method=m) for s in contractions])
    for m in ("desa1", "hilbert")
}
summary = pd.DataFrame(
    {
        "band (Hz)": [f"{lo:g}-{hi:g}" for lo, hi in limits],
        "paper AIF (Hz)": [4.57, 31.36, 62.95],
        "ours DESA-1 (Hz)": tables["desa1"]
        .query("channel == @channel")
        .groupby("band")
        .aif.mean()
        .round(2)
        .to_numpy(),
        "ours Hilbert (Hz)": tables["hilbert"]
        .query("channel == @channel")
        .groupby("band")
        .aif.mean()
        .round(2)
        .to_numpy(),
        "DESA-1 masked share": tables["desa1"]
        .query("channel == @channel")
        .groupby("band")
        .invalid_fraction.mean()
        .round(3)
        .to_numpy(),
    }
)
print(summary.to_string(index=False))
summary
