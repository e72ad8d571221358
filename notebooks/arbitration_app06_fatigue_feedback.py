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
# # Paper 2, Appendix Fig. 6 — online feedback of the fatigue model
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration*, Appendix C.4 and
# Sec. III-C: the fatigue experiment lifts a load intermittently for 5 s and 10 s; the live plot
# shows the normalised envelope (activation), the activation threshold and the fatigue value.
# Everything here runs **online**: 1500 Hz synthetic anterior-deltoid EMG is fed to
# `repro.emg.StreamingEnvelope` in chunks of one 200 Hz control period (7-8 samples), turned into
# activation (Eq. 11) and integrated by `repro.fatigue.FatigueModel.update` (Eq. 10, exact step over
# each period; a period of 7 or 8 samples is passed as its rate, 1500/7 or 1500/8 Hz),
# for the two recovery rates the paper tried (R = 0.1 and 0.5).
#
# **Where we differ from the paper.** The paper's figure is a pyqtgraph screenshot of a real
# session; ours is synthetic (the lifting schedule is ours: 5 s and 10 s lifts at 0.5 MVC with 10 s
# rests).  The activation threshold is not given in the paper: we use 0.05.  The anterior-deltoid
# calibration values are ours (the paper does not report them).  Quick mode runs 60 s instead of
# the experiment's 5 minutes.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
muscle: str = "anterior_deltoid"  # a muscle of repro.synthetic.human.MUSCLES
duration_s: float = 300.0  # quick mode: 60 s
fs: float = 1500.0  # EMG sampling rate, Hz
rate_hz: float = 200.0  # the online loop's update rate, Hz

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.emg import StreamingEnvelope
from repro.fatigue import DEFAULT_THRESHOLD, FatigueModel
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.synthetic.human import RECOVERY_RATES, hold_profile, muscle_preset, synthesize_emg

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    muscle=muscle,
    duration_s=duration_s,
    fs=fs,
    rate_hz=rate_hz,
)
use_style()
duration = 60.0 if p.quick else p.duration_s
preset = muscle_preset(p.muscle)
cycle = [(10.0, 0.03), (5.0, 0.5), (10.0, 0.03), (10.0, 0.5)]  # rest, 5 s lift, rest, 10 s lift
segments = cycle * int(np.ceil(duration / 35.0))
a_true = hold_profile(segments, p.fs)[: int(duration * p.fs)]
rec = synthesize_emg(a_true, p.fs, p.muscle, seed=p.seed)

# online loop: one call per control period (7 or 8 EMG samples at 200 Hz)
edges = np.round(np.arange(0, a_true.size + 1, p.fs / p.rate_hz)).astype(int)
rows = []
for R in RECOVERY_RATES:
    env = StreamingEnvelope(p.fs, mvc=preset.mvc)
    model = FatigueModel(preset.capacity, R)
    for k0, k1 in zip(edges[:-1], edges[1:]):
        act = env.process_activation(rec.emg[k0:k1])
        v = model.update(float(act[-1]), rate_hz=p.fs / (k1 - k0))
        rows.append((R, k1 / p.fs, float(act[-1]), v, a_true[k1 - 1]))
data = pd.DataFrame(rows, columns=["recovery_rate", "t_s", "activation", "fatigue", "activation_true"])
# plot and keep every 5th control period (40 Hz): the online loop above ran at 200 Hz
data = data[data.groupby("recovery_rate").cumcount() % 5 == 4].reset_index(drop=True)

# %%
fig, axes = plt.subplots(len(RECOVERY_RATES), 1, figsize=(10, 5.5), sharex=True, sharey=True)
for ax, (R, d) in zip(axes, data.groupby("recovery_rate")):
    ax.plot(d.t_s, d.activation, color="gold", lw=0.8, label="normalised activation")
    ax.axhline(DEFAULT_THRESHOLD, color="tab:red", lw=1, label=f"activation threshold {DEFAULT_THRESHOLD}")
    ax.plot(d.t_s, d.fatigue, color="tab:green", lw=1.8, label="fatigue V")
    ax.set_title(
        f"{p.muscle.replace('_', ' ')}: C_F = {preset.capacity:.2f} s (T_end {preset.t_end_s:g} s), R = {R}"
    )
    ax.set_ylabel("value")
    ax.set_ylim(-0.02, 1.02)
axes[0].legend(loc="upper right", ncol=3)
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
save_figure(fig, "arbitration_app06_fatigue_feedback", data, p.output_dir)

# %%
data.groupby("recovery_rate").fatigue.agg(["max", "mean"])
