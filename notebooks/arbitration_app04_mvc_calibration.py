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
# # Paper 2, Appendix Fig. 4 — the MVC calibration exercise
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration*, Appendix C.3:
# three maximal contractions of 3 s each, processed by the envelope chain (high-pass 20 Hz,
# rectification, low-pass 2 Hz), the maximum of each envelope taken and the three averaged into
# the MVC (`repro.fatigue.calibrate_mvc`).  Each trial's mean (a DC offset of the electrode or
# amplifier) is removed first, as EMG practice does: the causal high-pass starts from rest and
# would read an offset's step as a contraction.  Data: `repro.synthetic.human.mvc_session` at 1500 Hz
# for the anterior deltoid (the muscle of the paper's Fig. 4), whose true MVC is known.
#
# **Where we differ from the paper.** The paper's figure is a drawing of the exercise (a person
# pressing upwards against a resistance); we plot the signals the exercise produces and the
# calibration result.  The paper reports no anterior-deltoid MVC: ours (0.25 mV) is a made-up
# preset.  The maximum of a noisy envelope over-reads the mean contraction level: the estimate
# lands a few per cent above the generator's MVC (the expected envelope at full activation).

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
muscle: str = "anterior_deltoid"  # a muscle of repro.synthetic.human.MUSCLES
fs: float = 1500.0  # EMG sampling rate, Hz

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.experiments.calibration_claims import mvc_claims
from repro.experiments.claims import claims_frame
from repro.fatigue import calibrate_mvc
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.synthetic.human import mvc_session

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir, muscle=muscle, fs=fs)
use_style()
# quick and full mode are the same 3 x 3 s session: it is already small
session = mvc_session(p.muscle, p.fs, seed=p.seed)
cal = calibrate_mvc(session.trials, p.fs)
frames = []
for i, (raw, env, act) in enumerate(zip(session.trials, cal.envelopes, session.activation)):
    t = np.arange(raw.size) / p.fs
    frames.append(pd.DataFrame(dict(trial=i + 1, t_s=t, emg_mv=raw, envelope_mv=env, activation_true=act)))
data = pd.concat(frames, ignore_index=True)
summary = pd.DataFrame(
    dict(
        trial=np.arange(1, len(cal.peaks) + 1),
        peak_mv=cal.peaks,
        peak_time_s=cal.peak_times_s,
        mvc_estimate_mv=cal.mvc,
        mvc_true_mv=session.mvc,
    )
)

# %%
fig, axes = plt.subplots(2, 3, figsize=(11, 5), sharex=True, sharey="row")
for i, ax in enumerate(axes[0]):
    d = data[data.trial == i + 1]
    ax.plot(d.t_s, d.emg_mv, color="0.6", lw=0.4)
    ax.set_title(f"trial {i + 1}: raw EMG (1500 Hz)")
    ax2 = axes[1, i]
    ax2.plot(d.t_s, d.envelope_mv, color="tab:red", label="linear envelope")
    ax2.plot(cal.peak_times_s[i], cal.peaks[i], "v", color="k", label=f"max {cal.peaks[i]:.3f} mV")
    ax2.axhline(cal.mvc, color="tab:blue", ls="--", lw=1, label=f"MVC (mean of maxima) {cal.mvc:.3f} mV")
    ax2.axhline(session.mvc, color="tab:green", ls=":", lw=1.2, label=f"true MVC {session.mvc:.3f} mV")
    ax2.set_xlabel("time (s)")
    ax2.legend(loc="lower center", fontsize=7)
axes[0, 0].set_ylabel("EMG (mV)")
axes[1, 0].set_ylabel("envelope (mV)")
fig.suptitle(f"MVC calibration, {p.muscle.replace('_', ' ')}: three 3 s maximal contractions")
fig.tight_layout()
claims = claims_frame(mvc_claims(cal, session.mvc, p.muscle))
save_figure(
    fig,
    "arbitration_app04_mvc_calibration",
    {"signals": data, "summary": summary, "claims": claims},
    p.output_dir,
)

# %% [markdown]
# Goal, stated before the run: the protocol recovers the synthetic MVC within 10% (relative error <= 0.1).

# %%
claims
