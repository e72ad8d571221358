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
# # Paper 2, our Appendix 9 — the manipulability sigmoid is a calibration of our arm model
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. II-C).  The
# paper normalises raw m with a sigmoid that is 0.5 at m = 1.0283 for its own (unpublished) arm
# model.  For our arm model (`repro.manipulability.arm`) the centre and the slope are a
# **calibration** (`repro.manipulability.sigmoid_calibration`): centre = the raw m of the medium
# pose (so it normalises to 0.5 by construction), slope = the one that puts the low pose at 0.05;
# the high pose's raw m is 1/floor, the floored singular value along the hanging arm.  The three
# poses of Sec. III-B landing in the three intervals of the FSM is therefore no evidence; this
# notebook shows what can move: the seven poses of both experiments (four of them not used for
# the calibration) as the singular-value floor moves over 0.05-0.2 m/rad, re-calibrated at each
# floor or with the calibration held, and as the slope moves at the default floor
# (`repro.manipulability.calibration_sweep`, tested in `tests/test_manipulability.py`).
#
# **Where we differ from the paper.** The paper has no such study; its sigmoid's slope is not
# given.  All poses are those of `repro.synthetic.human.POSES` (our reading of Sec. III-B/D).

# %% tags=["parameters"]
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
low_value: float = 0.05  # the low pose's normalised value in the calibration

# %%
import matplotlib.pyplot as plt
import numpy as np

from repro.experiments.calibration_claims import sigmoid_centre_claim
from repro.experiments.claims import claims_frame
from repro.manipulability import DEFAULT_FLOOR, DEFAULT_SLOPE, calibration_sweep, sigmoid_calibration
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.synthetic.human import POSES

p = check_parameters(quick=quick, output_dir=output_dir, low_value=low_value)
use_style()
floors = np.linspace(0.05, 0.2, 4 if p.quick else 16)
slopes = np.linspace(0.5, 10.0, 6 if p.quick else 39)
recalibrated = calibration_sweep(POSES, floors, recalibrate=True, low_value=p.low_value)
held = calibration_sweep(POSES, floors, recalibrate=False)
by_slope = calibration_sweep(POSES, [DEFAULT_FLOOR], slopes, recalibrate=False)
calibration = sigmoid_calibration(low_value=p.low_value)
data = {"floor_recalibrated": recalibrated, "floor_held": held, "slope": by_slope}

# %%
fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
colors = dict(zip(POSES, plt.cm.tab10.colors))
for name in POSES:
    r = recalibrated[recalibrated.pose == name]
    h = held[held.pose == name]
    s = by_slope[by_slope.pose == name]
    axes[0].plot(r.floor, r.m_raw, "-o", ms=3, color=colors[name], label=name)
    axes[1].plot(r.floor, r.m_norm, "-", color=colors[name], label=name)
    axes[1].plot(h.floor, h.m_norm, "--", color=colors[name])
    axes[2].plot(s.slope, s.m_norm, "-", color=colors[name], label=name)
axes[0].set_yscale("log")
axes[0].set_xlabel("singular-value floor (m/rad)")
axes[0].set_ylabel("raw m (rad/m)")
axes[0].set_title("raw m (Eq. 9): only the straight-arm poses see the floor")
axes[1].set_xlabel("singular-value floor (m/rad)")
axes[1].set_ylabel("normalised m")
axes[1].set_title("normalised m: re-calibrated per floor (solid), held (dashed)")
axes[2].axvline(DEFAULT_SLOPE, color="k", lw=1, ls=":", label=f"default slope {DEFAULT_SLOPE:g}")
axes[2].set_xlabel("sigmoid slope (per rad/m)")
axes[2].set_ylabel("normalised m")
axes[2].set_title(f"normalised m vs slope (floor {DEFAULT_FLOOR:g} m/rad)")
for ax in axes[1:]:
    ax.axhspan(0.3, 0.7, color="0.92", lw=0, zorder=0)
    ax.set_ylim(-0.02, 1.02)
axes[2].legend(loc="center right", fontsize=7)
fig.suptitle(
    f"Calibration: centre {calibration.center:.3f} rad/m (medium pose), slope {calibration.slope:.3f} "
    f"per rad/m puts the low pose at {calibration.low_value:g} (default slope {DEFAULT_SLOPE:g})"
)
fig.tight_layout()
claims = claims_frame([sigmoid_centre_claim()])
save_figure(fig, "arbitration_app09_manipulability_calibration", {**data, "claims": claims}, p.output_dir)

# %% [markdown]
# Over 0.05-0.2 m/rad the floor moves only the raw m of the straight, vertical arms (HMP:
# 1/floor, D_HMP nearly so); their normalised m stays at 1, and the other poses do not see the
# floor at all (their small singular values lie above it, or, for the horizontal straight arm,
# belong to an axis without a z component).  The slope is what matters: below about 1.2 per rad/m
# the low poses leave the low interval.  The table gives the numbers of the slope panel.

# %%
by_slope.pivot_table(index="slope", columns="pose", values="m_norm")[list(POSES)].round(3)
