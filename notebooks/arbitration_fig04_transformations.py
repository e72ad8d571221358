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
# medium, low) we run the library's chain: wrist/elbow/shoulder positions → arm triangle →
# joint angles (`repro.manipulability.arm_joint_angles`) → Jacobian → force manipulability
# ellipsoid (J Jᵀ)⁻¹ = U Σ V* → its projection on z, m = Σ |u_i,z| √σ_i (Eq. 9) → sigmoid.
#
# **Where we differ from the paper.** The paper's Fig. 4 is a scheme; we draw the actual numbers
# of our arm model (3 shoulder DOF + elbow, 0.30 m / 0.25 m segments; the paper gives no model).
# Eq. (9) sums *magnitudes* |u_i,z| (singular vectors have arbitrary signs).  Straight-elbow poses
# are singular: √σ_i of the force ellipsoid is 1/s_i with s_i the singular values of J (largest
# s first, so the order is the reverse of the paper's σ_1 ≥ σ_2 ≥ σ_3); the s_i are floored at
# 0.1 m/rad, so the drawn ellipsoid axis along the arm is 1/0.1 = 10 (not infinite).  The sigmoid
# is centred on our model's medium-pose
# value (2.56 rad/m) instead of the paper's 1.0283, which belongs to the paper's (unpublished) model.
# With the elbow straight the humeral rotation cannot be read from three positions (the arm
# triangle is degenerate); the chain holds the last observed value.

# %% tags=["parameters"]
seed = 0  # the poses are deterministic; kept for a uniform interface
quick = False
output_dir = "../figures"
data_source = "synthetic"  # the paper's poses as joint angles (repro.synthetic.human.POSES)
poses = ["HMP", "MMP", "LMP"]

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.manipulability import (
    DEFAULT_FLOOR,
    MODEL_CENTER,
    arm_jacobian,
    arm_joint_angles,
    arm_positions,
    directional_manipulability,
    normalize_manipulability,
)
from repro.plotting import save_figure, use_style
from repro.synthetic.human import POSES

use_style()
rows = []
chain = {}
for name in poses:
    q_true = np.array(POSES[name].q)
    elbow, wrist = arm_positions(q_true)
    # positions -> arm triangle -> joint angles; with a straight elbow the humeral rotation is not
    # visible in three positions: the skeleton chain holds it from the previous pose (the paper's
    # LMP follows the MMP with the same 90 deg internal rotation), here we pass it in.
    q = arm_joint_angles(np.zeros(3), elbow, wrist, rotation_if_straight=q_true[2])
    J = arm_jacobian(q)
    u, s, _ = np.linalg.svd(J)
    sqrt_sigma = 1.0 / np.maximum(s, DEFAULT_FLOOR)  # sqrt of the force ellipsoid's singular values
    m = directional_manipulability(J)
    chain[name] = dict(elbow=elbow, wrist=wrist, q=q, u=u, r=sqrt_sigma, m=m)
    for i in range(3):
        rows.append(
            dict(
                pose=name,
                axis=i + 1,
                q1=q[0],
                q2=q[1],
                q3=q[2],
                q4=q[3],
                sqrt_sigma=sqrt_sigma[i],
                u_x=u[0, i],
                u_y=u[1, i],
                u_z=u[2, i],
                term=abs(u[2, i]) * sqrt_sigma[i],
                m_raw=m,
                m_norm=normalize_manipulability(m, MODEL_CENTER),
            )
        )
data = pd.DataFrame(rows)

# %%
fig = plt.figure(figsize=(14, 3.2 * len(poses)))
sphere_u, sphere_v = np.meshgrid(np.linspace(0, 2 * np.pi, 30), np.linspace(0, np.pi, 16))
unit = np.stack([np.cos(sphere_u) * np.sin(sphere_v), np.sin(sphere_u) * np.sin(sphere_v), np.cos(sphere_v)])
for row, name in enumerate(poses):
    c = chain[name]
    ax = fig.add_subplot(len(poses), 4, 4 * row + 1, projection="3d")
    pts = np.stack([np.zeros(3), c["elbow"], c["wrist"]])
    ax.plot(*pts.T, "-o", color="k", lw=2)
    ax.text(*c["elbow"], " elbow", fontsize=7)
    ax.set_title(f"{name}: positions, arm triangle (m)")
    ax.plot([0, c["wrist"][0]], [0, c["wrist"][1]], [0, c["wrist"][2]], "--", color="0.5", lw=1)
    ax.set_xlim(-0.1, 0.6)
    ax.set_ylim(-0.35, 0.35)
    ax.set_zlim(-0.6, 0.1)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")

    ax = fig.add_subplot(len(poses), 4, 4 * row + 2)
    ax.bar(["flexion", "abduction", "rotation", "elbow"], np.rad2deg(c["q"]), color="tab:blue")
    ax.set_ylabel("joint angle (deg)")
    ax.set_ylim(-10, 100)
    ax.set_title(f"{name}: joint space")

    ax = fig.add_subplot(len(poses), 4, 4 * row + 3, projection="3d")
    # ellipsoid with semi-axes sqrt(sigma_i) along u_i, drawn at the wrist (scaled 0.04 m per rad/m)
    scale = 0.04
    ell = np.einsum("ij,j...->i...", c["u"] * (scale * c["r"]), unit)
    ax.plot_surface(*(ell + c["wrist"][:, None, None]), color="tab:orange", alpha=0.35, lw=0)
    ax.plot(*pts.T, "-o", color="k", lw=1)
    z_extent = scale * c["m"]
    ax.plot(
        [c["wrist"][0]] * 2,
        [c["wrist"][1]] * 2,
        [c["wrist"][2] - z_extent, c["wrist"][2] + z_extent],
        color="tab:red",
        lw=2.5,
        label="m along z",
    )
    ax.set_title(
        f"{name}: force ellipsoid, m = {c['m']:.2f} rad/m, "
        f"normalised {normalize_manipulability(c['m'], MODEL_CENTER):.2f}"
    )
    lim = 0.45
    ax.set_xlim(c["wrist"][0] - lim, c["wrist"][0] + lim)
    ax.set_ylim(c["wrist"][1] - lim, c["wrist"][1] + lim)
    ax.set_zlim(c["wrist"][2] - lim, c["wrist"][2] + lim)
    ax.legend(loc="upper left")

    ax = fig.add_subplot(len(poses), 4, 4 * row + 4)
    terms = np.abs(c["u"][2]) * c["r"]
    ax.bar([f"|u{i + 1},z| / s{i + 1}(J)" for i in range(3)], terms, color="tab:red")
    ax.set_title(f"{name}: projection on z (Eq. 9), sum m = {terms.sum():.2f}")
    ax.set_ylabel("rad/m")
    ax.tick_params(axis="x", labelsize=7)
fig.tight_layout()
save_figure(fig, "arbitration_fig04_transformations", data, output_dir)

# %% [markdown]
# The high pose (arm hanging straight) has its long, floored axis along z: m is large and the
# sigmoid gives ≈ 1.  The medium pose's ellipsoid is rounder; the low pose (arm horizontal,
# straight) has its long axis horizontal, so only the short axes project on z.

# %%
data.pivot_table(index="pose", values=["m_raw", "m_norm"]).loc[poses]
