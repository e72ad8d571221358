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
# # Paper 2, Fig. 4 — from arm positions to the manipulability along z
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Sec. II-C,
# Eq. 5-9, Fig. 4).  For the three poses of the manipulability experiment (Sec. III-B: high,
# medium, low) we run the library's chain (`repro.manipulability.pose_chain`): wrist/elbow/shoulder
# positions → arm triangle → joint angles → Jacobian → force manipulability ellipsoid
# (J Jᵀ)⁻¹ = U Σ V* from the floored SVD of J (`directional_terms`) → its projection on z,
# m = Σ |u_i,z| √σ_i (Eq. 9) → sigmoid.
#
# **Where we differ from the paper.** The paper's Fig. 4 is a scheme; we draw the actual numbers
# of our arm model (3 shoulder DOF + elbow, 0.30 m / 0.25 m segments; the paper gives no model).
# Eq. (9) sums *magnitudes* |u_i,z| (singular vectors have arbitrary signs).  Straight-elbow poses
# are singular: √σ_i of the force ellipsoid is 1/s_i with s_i the singular values of J (largest
# s first, so the order is the reverse of the paper's σ_1 ≥ σ_2 ≥ σ_3); the s_i are floored at
# 0.1 m/rad, so the drawn ellipsoid axis along the arm is 1/0.1 = 10 (not infinite).
#
# **The sigmoid is a calibration of our arm model, not a result.** The paper's centre 1.0283
# belongs to its unpublished model.  Ours is centred on the medium pose's raw m (2.56 rad/m), so
# the medium pose normalises to 0.5 *by construction*; the slope (4 per rad/m, the calibrated 3.97
# rounded) is chosen so that the low pose lands at 0.05; the high pose's raw m is 1/floor = 10
# exactly.  That these three poses fall in the FSM's three intervals therefore shows nothing; the
# poses *not* used for the calibration and the calibration's sensitivity to the floor and the slope
# are in `arbitration_app09_manipulability_calibration`.
# With the elbow straight the humeral rotation cannot be read from three positions (the arm
# triangle is degenerate); the chain holds the last observed value (here: the true one).

# %% tags=["parameters"]
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
poses: list = ["HMP", "MMP", "LMP"]  # names of repro.synthetic.human.POSES

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.manipulability import pose_chain
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style
from repro.synthetic.human import POSES

p = check_parameters(quick=quick, output_dir=output_dir, poses=poses)
use_style()
chain = {name: pose_chain(POSES[name].q, name=name) for name in p.poses}
data = pd.concat([c.frame() for c in chain.values()], ignore_index=True)

# %%
fig = plt.figure(figsize=(14, 3.2 * len(p.poses)))
sphere_u, sphere_v = np.meshgrid(np.linspace(0, 2 * np.pi, 30), np.linspace(0, np.pi, 16))
unit = np.stack([np.cos(sphere_u) * np.sin(sphere_v), np.sin(sphere_u) * np.sin(sphere_v), np.cos(sphere_v)])
for row, name in enumerate(p.poses):
    c = chain[name]
    ax = fig.add_subplot(len(p.poses), 4, 4 * row + 1, projection="3d")
    pts = np.stack([np.zeros(3), c.elbow, c.wrist])
    ax.plot(*pts.T, "-o", color="k", lw=2)
    ax.text(*c.elbow, " elbow", fontsize=7)
    ax.set_title(f"{name}: positions, arm triangle (m)")
    ax.plot([0, c.wrist[0]], [0, c.wrist[1]], [0, c.wrist[2]], "--", color="0.5", lw=1)
    ax.set_xlim(-0.1, 0.6)
    ax.set_ylim(-0.35, 0.35)
    ax.set_zlim(-0.6, 0.1)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")

    ax = fig.add_subplot(len(p.poses), 4, 4 * row + 2)
    ax.bar(["flexion", "abduction", "rotation", "elbow"], np.rad2deg(c.q), color="tab:blue")
    ax.set_ylabel("joint angle (deg)")
    ax.set_ylim(-10, 100)
    ax.set_title(f"{name}: joint space")

    ax = fig.add_subplot(len(p.poses), 4, 4 * row + 3, projection="3d")
    # ellipsoid with semi-axes sqrt(sigma_i) along u_i, drawn at the wrist (scaled 0.04 m per rad/m)
    scale = 0.04
    ell = np.einsum("ij,j...->i...", c.terms.axes * (scale * c.terms.sqrt_sigma), unit)
    ax.plot_surface(*(ell + c.wrist[:, None, None]), color="tab:orange", alpha=0.35, lw=0)
    ax.plot(*pts.T, "-o", color="k", lw=1)
    z_extent = scale * c.m_raw
    ax.plot(
        [c.wrist[0]] * 2,
        [c.wrist[1]] * 2,
        [c.wrist[2] - z_extent, c.wrist[2] + z_extent],
        color="tab:red",
        lw=2.5,
        label="m along z",
    )
    ax.set_title(f"{name}: force ellipsoid, m = {c.m_raw:.2f} rad/m, normalised {c.m_norm:.2f}")
    lim = 0.45
    ax.set_xlim(c.wrist[0] - lim, c.wrist[0] + lim)
    ax.set_ylim(c.wrist[1] - lim, c.wrist[1] + lim)
    ax.set_zlim(c.wrist[2] - lim, c.wrist[2] + lim)
    ax.legend(loc="upper left")

    ax = fig.add_subplot(len(p.poses), 4, 4 * row + 4)
    ax.bar([f"|u{i + 1},z| / s{i + 1}(J)" for i in range(3)], c.terms.terms, color="tab:red")
    ax.set_title(f"{name}: projection on z (Eq. 9), sum m = {c.m_raw:.2f}")
    ax.set_ylabel("rad/m")
    ax.tick_params(axis="x", labelsize=7)
fig.tight_layout()
save_figure(fig, "arbitration_fig04_transformations", data, p.output_dir)

# %% [markdown]
# The high pose (arm hanging straight) has its long, floored axis along z: m is large and the
# sigmoid gives ≈ 1.  The medium pose's ellipsoid is rounder; the low pose (arm horizontal,
# straight) has its long axis horizontal, so only the short axes project on z.  (That the three
# land in the three intervals is the calibration's doing, see above.)

# %%
data.pivot_table(index="pose", values=["m_raw_rad_per_m", "m_norm"]).loc[p.poses]
