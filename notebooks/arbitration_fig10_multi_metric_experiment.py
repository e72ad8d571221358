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
# # Paper 2, Fig. 10 — the multi-metric experiment: exerting a constant force together
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. III-D).
# A simulated person and a simulated KUKA iiwa 7 R800 (PyBullet, Cartesian impedance control,
# `repro.sim.iiwa`, `repro.arbitration.control`) press on a horizontal surface with 50 N together while the
# person cycles through the low, medium, sideways-medium and high manipulability poses
# (20 s each, four minutes).  Latissimus dorsi, MVC 0.09 mV, T_end 40 s, R = 0.1 (the paper's
# preferred value).  One closed loop at the paper's rates (`repro.experiments.closed_loop.run_experiment`):
# EMG 1500 Hz → envelope → fatigue (sent at 30 Hz), skeleton 30 Hz → manipulability, FSM and
# impedance control 200 Hz, physics 1200 Hz.
#
# Rows: (0) pose schedule (the paper shows photographs; LMP / MMP / HMP: low / medium / high
# manipulability pose, "sideways" the medium pose with the arm to the side); (1) f, m and a;
# (2) calculated robot force (dashed), measured (load-cell) force and the person's push;
# (3) raw EMG, normalised envelope, f.
#
# **Where we differ from the paper.** The person, their poses, EMG and skeleton are simulated
# (`repro.synthetic.human`, `repro.experiments.closed_loop.SimulatedPerson`: delayed first-order force
# tracking of the force display; activation = push / what the pose allows).  Eq. (3)'s `+D v` is
# read as damping on the velocity error, implemented as `−D ẋ` (a sign convention, not an
# unstable law).  K_z = 250 N/m so that a = 1 would be the full 50 N with the surface at the
# reference height of Eq. (4).  The FSM's dwell is counted from the start of a transition.  The
# paper shows one loop of one repetition; we show the whole four-minute run.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 240.0
quick_duration_s: float = 20.0  # quick: the same loop, shorter
recovery_rate: float = 0.1  # R of Eq. (10)
activation_threshold: float = 0.05  # A_th of Eq. (10)
mvc: float = 0.09  # MVC of Eq. (11), mV (Sec. III-D)
t_end_s: float = 40.0  # T_end of Eq. (12), s (Sec. III-D)
low: float = 0.3  # FSM interval thresholds (both metrics)
high: float = 0.7
dwell_s: float = 5.0  # minimum time in a state, from the start of the transition into it
transition_s: float = 5.0  # duration of the sigmoid transition (Eq. 1-2)

# %%
import matplotlib.pyplot as plt

from repro.experiments.arbitration import (
    figure_run,
)
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.plotting.arbitration import POSE_CAPTION, draw_emg, draw_forces, draw_metrics, draw_poses

p = check_parameters(
    seed=seed,
    quick=quick,
    output_dir=output_dir,
    duration_s=duration_s,
    quick_duration_s=quick_duration_s,
    recovery_rate=recovery_rate,
    activation_threshold=activation_threshold,
    mvc=mvc,
    t_end_s=t_end_s,
    low=low,
    high=high,
    dwell_s=dwell_s,
    transition_s=transition_s,
)
use_style()
run = figure_run("multi_metric", p)
print(run.summary)

# %%
fig, axes = plt.subplots(
    4, 1, figsize=(10, 9.4), sharex=True, gridspec_kw={"height_ratios": [0.6, 1.3, 1.3, 1.3]}
)
draw_poses(axes[0], run.result)
axes[0].set_title(f"(0,0) pose schedule. {POSE_CAPTION}", fontsize=9)
draw_metrics(axes[1], run.result)
axes[1].set_title(f"(1,0) fatigue f, manipulability m, arbitration a (R = {p.recovery_rate:g})")
draw_forces(axes[2], run.result)
axes[2].set_title("(2,0) calculated robot force, measured combined force (load cell), the person's push")
draw_emg(axes[3], run.result)
axes[3].set_title("(3,0) latissimus dorsi: raw EMG, normalised linear envelope, fatigue f")
axes[-1].set_xlabel("time (s)")
fig.tight_layout()
table = run.claims_frame("Fig. 1, Fig. 10")
data = {"control": run.control_frame(), "emg": run.emg_frame(), "claims": table}
save_figure(fig, "arbitration_fig10_multi_metric_experiment", data, p.output_dir, allow_nan=["m", "f"])

# %% [markdown]
# Measured claims.  Combined force in the steady states against 50 N; the load cell minus the
# person's push against the calculated robot force; fatigue hysteresis (a stays at 0.9 from the
# high state until f < 0.3, skipping 0.6/0.3); conservative behaviour (m low → 0.9).

# %%
table
