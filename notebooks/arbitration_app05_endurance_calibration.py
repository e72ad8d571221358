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
# # Paper 2, Appendix Fig. 5 — the endurance-time (T_end) calibration exercise
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration*, Appendix C.3:
# after the MVC, the person holds 0.3 MVC as long as possible while watching the envelope between
# a low and a high threshold (target ± 0.1); the time until the envelope leaves the band is saved
# and three takes are averaged into T_end (`repro.fatigue.calibrate_endurance`), which gives the
# capacity C_F of Eq. (12).  Data: `repro.synthetic.human.endurance_session` (triceps, the muscle
# the paper calibrated to T_end = 94.6 s), whose true hold times are known.
#
# **Where we differ from the paper.** The paper shows a screenshot of its pyqtgraph live plot
# (target green, thresholds blue/yellow, envelope red); we plot the same lines offline for the
# three takes, with the detected hold marked.  Quick mode uses a 30 s endurance time instead of
# 94.6 s (same code path).

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
muscle: str = "triceps"  # a muscle of repro.synthetic.human.MUSCLES
fs: float = 1500.0  # EMG sampling rate, Hz
target: float = 0.3  # the held activation, fraction of MVC
hold_band: float = 0.1  # half-width of the band around the target, fraction of MVC

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.emg import activation, linear_envelope
from repro.experiments.calibration_claims import endurance_claims
from repro.experiments.claims import claims_frame
from repro.fatigue import calibrate_endurance, fatigue_capacity
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.synthetic.human import endurance_session, muscle_preset

p = check_parameters(
    seed=seed, quick=quick, output_dir=output_dir, muscle=muscle, fs=fs, target=target, hold_band=hold_band
)
use_style()
t_end = 30.0 if p.quick else muscle_preset(p.muscle).t_end_s
session = endurance_session(p.muscle, p.fs, t_end_s=t_end, target=p.target, band=p.hold_band, seed=p.seed)
envelopes = [linear_envelope(x, p.fs) for x in session.takes]
cal = calibrate_endurance(envelopes, p.fs, session.mvc, target=p.target, band=p.hold_band)
step = 15  # plot every 15th sample (100 Hz); the calibration used every sample
frames = []
for i, env in enumerate(envelopes):
    t = np.arange(env.size) / p.fs
    frames.append(
        pd.DataFrame(
            dict(
                take=i + 1,
                t_s=t[::step],
                activation=activation(env, session.mvc)[::step],
                activation_true=session.activation[i][::step],
            )
        )
    )
data = pd.concat(frames, ignore_index=True)
summary = pd.DataFrame(
    dict(
        take=np.arange(1, len(cal.durations_s) + 1),
        hold_estimate_s=cal.durations_s,
        hold_true_s=session.hold_s,
        start_s=cal.start_s,
        stop_s=cal.stop_s,
    )
)

# %%
fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True, sharey=True)
for i, ax in enumerate(axes):
    d = data[data["take"] == i + 1]
    ax.axhline(p.target, color="tab:green", lw=1.5, label=f"target {p.target} MVC")
    ax.axhline(p.target + p.hold_band, color="tab:blue", lw=1, label="high threshold")
    ax.axhline(p.target - p.hold_band, color="gold", lw=1, label="low threshold")
    ax.plot(d.t_s, d.activation, color="tab:red", lw=1, label="normalised linear envelope")
    ax.axvspan(cal.start_s[i], cal.stop_s[i], color="0.9", lw=0)
    ax.set_title(f"take {i + 1}: held {cal.durations_s[i]:.1f} s (truth {session.hold_s[i]:.1f} s)")
    ax.set_ylabel("activation (EMG / MVC)")
    ax.set_ylim(0, 0.6)
axes[0].legend(loc="upper right", ncol=2, fontsize=7)
axes[-1].set_xlabel("time (s)")
fig.suptitle(
    f"T_end calibration ({p.muscle}): T_end = {cal.t_end_s:.1f} s (truth {session.t_end_s:.1f} s), "
    f"C_F = {fatigue_capacity(cal.t_end_s):.2f} s"
)
fig.tight_layout()
claims = claims_frame(endurance_claims(cal, session.t_end_s, p.muscle))
save_figure(
    fig,
    "arbitration_app05_endurance_calibration",
    {"signals": data, "summary": summary, "claims": claims},
    p.output_dir,
)

# %% [markdown]
# Goal, stated before the run: the protocol recovers the synthetic T_end within 10% (relative error <= 0.1).

# %%
summary

# %%
claims
