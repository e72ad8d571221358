"""Plot helpers of paper 1's figures; each draws on axes it is given and returns the plotted numbers."""

from __future__ import annotations

# --- sEMG features and the onset of fatigue (Figs. 1, 2, 6) -------------------------------------
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib import cm, colors
from matplotlib.patches import Ellipse

from repro.emg.features import band_limits
from repro.experiments.fatigue_learning import (
    DemonstrationSummary,
    DTWExample,
    OnsetAnalysis,
    OnsetTrials,
    RenderedViews,
    SessionClaim,
    SessionLearning,
    demonstration_traces,
    joints_figure_data,
    pen_path_figure_data,
    wgmm_figure_data,
)
from repro.sim.scene import CIRCLES

_BAND_TITLES = {-1: "raw sEMG (mean removed)", 0: "band 0-10 Hz", 1: "band 10-50 Hz", 2: "band 50-100 Hz"}


def subbands_figure(bands: pd.DataFrame):
    """Paper 1, Fig. 1: raw segment, subbands, DESA-1 envelope and the segment's AIE, one column per source.

    Parameters
    ----------
    bands : :func:`repro.experiments.fatigue_learning.example_bands` (one or more sources).

    Returns
    -------
    The matplotlib Figure (4 rows: raw, bands 0-2).
    """
    sources = list(dict.fromkeys(bands.source))
    fig, axes = plt.subplots(4, len(sources), figsize=(4.5 * len(sources), 8), sharex=True, squeeze=False)
    for col, source in enumerate(sources):
        panel = bands[bands.source == source]
        for row, band in enumerate([-1, 0, 1, 2]):
            ax = axes[row, col]
            p = panel[panel.band == band]
            ax.plot(p.t_s, p.x_counts, color="tab:blue", lw=0.8)
            if band >= 0:
                aie = p.aie_counts.iloc[0]
                ax.plot(p.t_s, p.envelope_counts, color="m", ls="--", lw=1, label="envelope (DESA-1)")
                ax.axhline(aie, color="g", ls="-.", lw=1.4, label=f"AIE of this 2 s = {aie:.2f}")
                ax.legend(loc="upper right", ncol=2)
                # y range from the signal and the envelope's 99th percentile: rare DESA spikes run off-axis
                top = 1.35 * max(p.x_counts.abs().max(), np.nanpercentile(p.envelope_counts, 99))
                ax.set_ylim(-top, top)
            ax.set_title(f"{source}: {_BAND_TITLES[band]}")
            ax.set_ylabel("counts")
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    fig.tight_layout()
    return fig


def frequency_figure(freqs: pd.DataFrame, fs: float = 200.0):
    """Paper 1, Fig. 2: instantaneous frequency (DESA-1, Hilbert) and the segment's AIF per subband.

    Parameters
    ----------
    freqs : :func:`repro.experiments.fatigue_learning.example_frequencies`.
    fs : sampling rate, Hz (the shaded band limits and the y range).
    """
    limits = band_limits(fs)
    sources = list(dict.fromkeys(freqs.source))
    fig, axes = plt.subplots(3, len(sources), figsize=(4.5 * len(sources), 7), sharex=True, squeeze=False)
    for col, source in enumerate(sources):
        panel = freqs[freqs.source == source]
        for b in range(3):
            ax = axes[b, col]
            p = panel[panel.band == b]
            lo, hi = limits[b]
            aif = p.aif_hz.iloc[0]
            ax.axhspan(lo, hi, color="0.93", lw=0)
            ax.plot(p.t_s, p.f_hilbert_hz, color="0.6", lw=0.7, label="Hilbert")
            ax.plot(p.t_s, p.f_desa1_hz, color="tab:blue", lw=0.9, label="DESA-1")
            ax.axhline(aif, color="g", ls="-.", lw=1.4, label=f"AIF of this 2 s = {aif:.2f} Hz")
            ax.set_ylim(-5, fs / 2 + 5)
            ax.set_title(f"{source}: band {lo:g}-{hi:g} Hz ({100 * p.invalid_fraction.iloc[0]:.0f} % masked)")
            ax.set_ylabel("frequency (Hz)")
            ax.legend(loc="upper right", ncol=3)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    fig.tight_layout()
    return fig


def _draw_feature(ax, analysis: OnsetAnalysis, trials: OnsetTrials) -> None:
    feature, onset = analysis.feature, analysis.onset
    means = feature.groupby("trial").value.mean()
    fine = np.linspace(onset.trials[0], onset.trials[-1], 300)
    jitter = feature.t_start / feature.groupby("trial").t_start.transform("max").clip(lower=1) * 0.6 - 0.3
    ax.scatter(
        feature.trial + jitter, feature.value, s=5, color="0.7", label=f"AIE, {analysis.window_s:g} s windows"
    )
    ax.plot(means.index, means.values, "o", color="tab:blue", ms=4, label="per-trial mean")
    ax.plot(fine, onset.polynomial(fine), color="k", lw=1.8, label="cubic fit")
    if np.isfinite(onset.onset):
        trust = "" if onset.trusted else ", NOT trusted"
        ax.axvline(
            onset.onset, color="tab:red", lw=1.4, label=f"OF (cubic inflection) = {onset.onset:.1f}{trust}"
        )
    if np.isfinite(trials.true_onset):
        ax.axvline(
            trials.true_onset, color="tab:red", ls=":", lw=1.4, label=f"true onset = {trials.true_onset:.1f}"
        )


def _draw_selection(ax, analysis: OnsetAnalysis) -> pd.DataFrame | None:
    if analysis.weights is None:
        return None
    selected = analysis.weights.as_frame().assign(paper_weight=analysis.paper.weights)
    for i, r in selected.reset_index(drop=True).iterrows():
        y = analysis.onset.polynomial(r.trial)
        ax.plot(r.trial, y, "D", color="tab:orange", ms=7, zorder=5)
        ax.annotate(
            f"{r.weight:.2f}\n({r.paper_weight:.1f})",
            (r.trial, y),
            textcoords="offset points",
            xytext=(0, 10) if i % 2 == 0 else (0, -30),
            ha="center",
            fontsize=7,
        )
    return selected


def onset_figure(analysis: OnsetAnalysis, trials: OnsetTrials):
    """Paper 1, Fig. 6: windowed AIE over trials, its cubic, the onset, the selected trials and weights.

    Parameters
    ----------
    analysis : :func:`repro.experiments.fatigue_learning.onset_analysis`.
    trials : the :func:`repro.experiments.fatigue_learning.onset_trials` it was computed from
        (the truth is drawn when it has one).
    """
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    _draw_feature(ax, analysis, trials)
    _draw_selection(ax, analysis)
    band = ("0-10", "10-50", "50-100")[analysis.band] if analysis.band < 3 else str(analysis.band)
    ax.set_ylabel(f"AIE band {band} Hz, channel {analysis.channel + 1} (counts)")
    top = np.percentile(analysis.feature.value, 99.5)
    ax.set_ylim(0, 1.25 * top)
    ax.legend(loc="upper left", ncol=2)
    ax.set_title("selected trials (diamonds): our factor (paper's preset weight)")
    if analysis.weights is not None:
        bx.plot(
            analysis.onset.trials,
            analysis.weights.factors,
            "o-",
            color="tab:green",
            ms=3,
            label="fatigue factor (ours)",
        )
    if trials.truth is not None:
        bx.plot(
            trials.truth.trial,
            1 - trials.truth.fatigue,
            color="k",
            ls="--",
            lw=1,
            label="1 - latent fatigue (truth)",
        )
    if analysis.paper is not None:
        bx.plot(
            analysis.paper.trials,
            analysis.paper.weights,
            "D",
            color="tab:orange",
            label="paper preset weights",
        )
    if np.isfinite(analysis.onset.onset):
        bx.axvline(analysis.onset.onset, color="tab:red", lw=1.4)
    bx.set_xlabel("trial")
    bx.set_ylabel("weight")
    bx.set_ylim(0, 1.1)
    if bx.get_legend_handles_labels()[0]:
        bx.legend(loc="lower left")
    fig.tight_layout()
    return fig


def onset_limits_figure(summary: pd.DataFrame, *, noise_mark: float | None = None):
    """Where the cubic-inflection onset fails: heat maps of median |error| and share trusted.

    Rows: median |error| of all runs (trials), share of runs flagged trusted, median |error| of the
    trusted runs only (blank where none is); columns: one per noise level; axes: true onset (x) by
    transition width (y).

    Parameters
    ----------
    summary : :func:`repro.experiments.fatigue_learning.onset_error_summary`.
    noise_mark : the noise ratio of the default synthetic session, named in the title if given.
    """
    noises = np.sort(summary.noise.unique())
    fig, axes = plt.subplots(
        3,
        noises.size,
        figsize=(3.6 * noises.size + 1, 9),
        squeeze=False,
        sharex=True,
        sharey=True,
        layout="constrained",
    )
    specs = (
        ("median_abs_error_trials", "median |error| (trials)", "magma_r", 0, 10),
        ("share_trusted", "share trusted", "viridis", 0, 1),
        ("median_abs_error_trusted_trials", "median |error|, trusted runs", "magma_r", 0, 10),
    )
    for row, (column, label, cmap, vmin, vmax) in enumerate(specs):
        for col, noise in enumerate(noises):
            ax = axes[row, col]
            table = summary[summary.noise == noise].pivot(
                index="width_trials", columns="true_onset_trial", values=column
            )
            x, y = table.columns.to_numpy(float), table.index.to_numpy(float)
            mesh = ax.pcolormesh(
                np.arange(x.size + 1),
                np.arange(y.size + 1),
                table.to_numpy(float),
                cmap=cmap,
                vmin=vmin,
                vmax=vmax,
            )
            ax.set_xticks(np.arange(x.size) + 0.5, [f"{v:g}" for v in x], fontsize=7)
            ax.set_yticks(np.arange(y.size) + 0.5, [f"{v:g}" for v in y])
            ax.grid(False)
            ax.set_title(f"{label}, noise {noise:g}")
            if row == len(specs) - 1:
                ax.set_xlabel("true onset (trial)")
            if col == 0:
                ax.set_ylabel("width (trials)")
        fig.colorbar(mesh, ax=axes[row].tolist(), label=label)
    if noise_mark is not None:
        fig.suptitle(f"noise: window spread / fatigue rise (the default synthetic session: {noise_mark:.2f})")
    return fig


# --- robot learning (Figs. 3, 5, 7-10, App. 1) --------------------------------------------------


def _check_axes(axes, n: int, name: str = "axes") -> list:
    flat = list(np.ravel(axes)) if not hasattr(axes, "plot") else [axes]
    if len(flat) != n or not all(hasattr(ax, "plot") for ax in flat):
        raise TypeError(f"{name} must be {n} matplotlib axes, got {axes!r}")
    return flat


def draw_dtw_example(axes, example: DTWExample, joint: str = "S0") -> pd.DataFrame:
    """Fig. 7 on two axes: (a) the raw joint of three trials on their own clocks, (b) after DTW onto
    the first one's time base.  Returns the plotted rows (``example.data``)."""
    axes = _check_axes(axes, 2)
    if not isinstance(example, DTWExample):
        raise TypeError(f"example must be a DTWExample, got {type(example).__name__}")
    column = f"{joint}_rad"
    if column not in example.data.columns:
        raise ValueError(f"joint {joint!r} is not in the example (columns {list(example.data.columns)})")
    fatigue = dict(zip(example.table.trial, example.table.fatigue))
    for (panel, trial), part in example.data.groupby(["panel", "trial"]):
        raw = panel == "a_raw"
        label = (
            f"trial {trial} (F = {fatigue[trial]:.2f}, {part.t_s.max():.1f} s)" if raw else f"trial {trial}"
        )
        axes[0 if raw else 1].plot(part.t_s, part[column], lw=1.2, label=label)
    axes[0].set_title(f"(a) raw demonstrations, joint {joint}")
    axes[1].set_title(f"(b) after DTW onto trial {example.trials[0]}'s time base")
    for ax in axes:
        ax.set_xlabel("time (s)")
        ax.legend(loc="best")
    axes[0].set_ylabel(f"{joint} (rad)")
    return example.data


def _draw_components(ax, model) -> None:
    """2-sigma ellipses of a 2-D mixture's components, shaded by prior."""
    for k in range(len(model.weights_)):
        vals, vecs = np.linalg.eigh(model.covariances_[k])
        angle = np.degrees(np.arctan2(vecs[1, -1], vecs[0, -1]))
        ax.add_patch(
            Ellipse(
                model.means_[k],
                4 * np.sqrt(vals[-1]),
                4 * np.sqrt(vals[0]),
                angle=angle,
                facecolor="tab:red",
                alpha=min(1.0, 0.15 + 2 * model.weights_[k]),
                edgecolor="tab:red",
            )
        )


def draw_wgmm(axes, learning: SessionLearning, joint: str = "S0", scheme: str = "paper") -> pd.DataFrame:
    """Fig. 8 on three axes: (a) aligned training data of ``joint``, (b) the weighted Gaussian
    components over the {s, f} samples with the GMR f(s), (c) the regenerated joint beside equal
    weights and the clean reference.  ``scheme`` only labels the weighted curve.  Returns the rows
    of :func:`repro.experiments.fatigue_learning.wgmm_figure_data`."""
    axes = _check_axes(axes, 3)
    data = wgmm_figure_data(learning, joint)  # checks learning and joint
    j = learning.demonstrations.paper_joint_names.index(joint)
    w, t, weights = learning.weighted, learning.weighted.t, learning.selection.weights
    cmap = plt.get_cmap("viridis")
    for i, trial in enumerate(learning.trials):
        colour = cmap(1 - weights[i] / max(weights.max(), 1.0))
        axes[0].plot(t, w.aligned[i, :, j], color=colour, lw=1, label=f"trial {trial}, w = {weights[i]:.1f}")
        axes[1].plot(w.s, w.forcing_targets[i, :, j], ".", ms=1.2, color=colour, alpha=0.5)
        axes[2].plot(t, w.aligned[i, :, j], ":", color=colour, lw=0.9)
    _draw_components(axes[1], w.models[j])
    axes[1].plot(w.s, w.forcing[:, j], color="k", lw=1.2, label="GMR f(s)")
    clean = learning.clean_on_learned[:, j]
    axes[2].plot(t, clean, color="0.5", lw=2.5, alpha=0.6, label="clean reference (DTW onto this clock)")
    axes[2].plot(t, learning.equal.joints[:, j], color="tab:blue", lw=1.2, label="equal weights")
    axes[2].plot(t, w.joints[:, j], color="tab:red", lw=1.6, label=f"weighted ({scheme})")
    axes[0].set_title(f"(a) training data, joint {joint} (DTW-aligned)")
    axes[1].set_title(f"(b) {len(w.models[j].weights_)} weighted Gaussian components")
    axes[2].set_title("(c) regenerated trajectory, training samples dotted")
    for ax, xlabel, ylabel in zip(
        axes,
        ("time (s)", "phase s (dimensionless)", "time (s)"),
        (f"{joint} (rad)", "forcing term f (dimensionless)", f"{joint} (rad)"),
    ):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
    axes[0].legend(loc="best", fontsize=7)
    axes[1].legend(loc="best")
    # Below the axes: inside, the legend covered the curves.
    axes[2].legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), fontsize=7, ncol=2, frameon=False)
    return data


def draw_learned_joints(axes, learning: SessionLearning, scheme: str = "paper") -> pd.DataFrame:
    """Fig. 9 on a 4 x 2 grid of axes: every learned joint with the scheme's and equal weights, the
    six aligned trials (thin) and the clean reference (the eighth axes is switched off).  Returns
    the rows of :func:`repro.experiments.fatigue_learning.joints_figure_data`."""
    grid = _check_axes(axes, 8)
    data = joints_figure_data(learning)
    w, t = learning.weighted, learning.weighted.t
    for j, name in enumerate(learning.demonstrations.paper_joint_names):
        ax = grid[j]
        for i in range(len(learning.trials)):
            ax.plot(t, w.aligned[i, :, j], color="0.75", lw=0.6)
        ax.plot(t, learning.clean_on_learned[:, j], color="0.35", lw=2.2, alpha=0.6, label="clean reference")
        ax.plot(t, learning.equal.joints[:, j], color="tab:blue", lw=1.0, label="equal weights")
        ax.plot(t, w.joints[:, j], color="tab:red", lw=1.4, label=f"weighted ({scheme})")
        ax.set_title(name)
        ax.set_ylabel("rad")
    grid[-1].axis("off")
    grid[0].legend(loc="best", fontsize=7)
    for ax in grid[-3:-1]:
        ax.set_xlabel("time (s)")
        ax.xaxis.set_tick_params(labelbottom=True)
    return data


def _draw_obstacle_and_circles(ax3, ax2, scene) -> None:
    angle = np.linspace(0, 2 * np.pi, 60)
    ox, oy = scene.obstacle_xy
    for r, z0, z1 in scene.cylinders():  # the obstacle O
        for z in (z0, z1):
            ax3.plot(
                ox + r * np.cos(angle), oy + r * np.sin(angle), np.full_like(angle, z), color="0.4", lw=0.8
            )
        for a in angle[::10]:
            ax3.plot([ox + r * np.cos(a)] * 2, [oy + r * np.sin(a)] * 2, [z0, z1], color="0.6", lw=0.5)
    ax2.add_patch(plt.Circle((ox, oy), scene.obstacle_radii[0], color="0.6", alpha=0.5, label="obstacle O"))
    for c in CIRCLES:
        cx, cy, cz = scene.circle_centers[c]
        ring = scene.circle_radius * np.column_stack([np.cos(angle), np.sin(angle)])
        ax3.plot(cx + ring[:, 0], cy + ring[:, 1], np.full_like(angle, cz), color="tab:green", lw=1.2)
        ax3.text(cx, cy, cz + 0.01, c, color="tab:green")
        ax2.add_patch(plt.Circle((cx, cy), scene.circle_radius, fill=False, color="tab:green", lw=1.2))
        ax2.text(cx + 0.035, cy, c, color="tab:green", va="center")
    ax2.text(ox, oy, "O", ha="center", va="center")


def draw_pen_path(ax3, ax2, claim: SessionClaim, scheme: str = "paper") -> pd.DataFrame:
    """Fig. 10: (a) on the 3-D axes ``ax3`` the pen tip of the learned task with the obstacle O and
    the circles, (b) on ``ax2`` its top view beside equal weights and the clean reference.  Returns
    the rows of :func:`repro.experiments.fatigue_learning.pen_path_figure_data`."""
    if not isinstance(claim, SessionClaim):
        raise TypeError(f"claim must be a SessionClaim, got {type(claim).__name__}")
    if not hasattr(ax3, "plot3D"):
        raise TypeError("ax3 must be 3-D axes (projection='3d')")
    _check_axes(ax2, 1, "ax2")
    _draw_obstacle_and_circles(ax3, ax2, claim.demonstrations.scene)
    styles = {
        "reference": dict(color="0.3", lw=2.4, alpha=0.5, label="clean reference"),
        "equal": dict(color="tab:blue", lw=0.9, label="equal weights"),
        "weighted": dict(color="tab:red", lw=1.3, label=f"weighted ({scheme}, learned)"),
    }
    for name, style in styles.items():
        tip = claim.tips[name]
        if name != "equal":
            ax3.plot(tip[:, 0], tip[:, 1], tip[:, 2], **style)
        ax2.plot(tip[:, 0], tip[:, 1], **style)
    ax3.set_xlabel("x (m)")
    ax3.set_ylabel("y (m)")
    ax3.set_zlabel("z (m)")
    ax3.set_title("(a) pen tip executing the learned task")
    ax3.view_init(elev=28, azim=-125)
    ax2.set_aspect("equal")
    ax2.set_xlabel("x (m)")
    ax2.set_ylabel("y (m)")
    ax2.set_title("(b) top view")
    ax2.legend(loc="upper left", fontsize=7)
    return pen_path_figure_data(claim)


def _draw_pen_views(ax_top, ax_side, demos, step: int, colour) -> None:
    """Pen paths of every trial from above and from the front, with the circles, O and the table."""
    for tip, f in zip(demos.tip, demos.fatigue):
        ax_top.plot(tip[::step, 1], tip[::step, 0], color=colour(f), lw=0.6, alpha=0.8)
        ax_side.plot(tip[::step, 1], tip[::step, 2], color=colour(f), lw=0.6, alpha=0.8)
    for ax, (a, b) in ((ax_top, (1, 0)), (ax_side, (1, 2))):
        ax.plot(demos.reference_tip[:, a], demos.reference_tip[:, b], "k", lw=1.2)
        ax.invert_xaxis()  # seen from the robot: its right (y < 0) to the right
    scene = demos.scene
    for name, c in scene.circle_centers.items():
        ax_top.add_patch(plt.Circle((c[1], c[0]), scene.circle_radius, fill=False, color="tab:red"))
        ax_top.annotate(name, (c[1], c[0]), xytext=(0, 10), textcoords="offset points", ha="center")
    ax_top.add_patch(
        plt.Circle(scene.obstacle_xy[::-1], scene.obstacle_radii[0], color="tab:blue", alpha=0.4)
    )
    ax_top.set_aspect("equal")
    ax_top.set_xlabel("y (m)")
    ax_top.set_ylabel("x (m)")
    ax_top.set_title("pen paths from above")
    for r, z0, z1 in scene.cylinders():
        ax_side.add_patch(
            plt.Rectangle((scene.obstacle_xy[1] - r, z0), 2 * r, z1 - z0, color="tab:blue", alpha=0.4)
        )
    ax_side.axhline(scene.table_top_z, color="0.5", lw=1)
    ax_side.set_aspect("equal")
    ax_side.set_xlabel("y (m)")
    ax_side.set_ylabel("z (m)")
    ax_side.set_title("pen paths from the front (table and O)")


def draw_demonstrations(fig, demos, summary: DemonstrationSummary, step: int) -> pd.DataFrame:
    """App. 1 on ``fig``: the seven joint angles of every trial (colour = latent fatigue) and the
    clean reference, the pen paths from above and from the front, the measured 8-12 Hz tremor and
    the mean path distance per trial, drawn every ``step``-th sample.  Returns every drawn sample
    with its trial's summary (:func:`repro.experiments.fatigue_learning.demonstration_traces` merged
    with ``summary.table``)."""
    if not hasattr(fig, "add_gridspec"):
        raise TypeError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    if not isinstance(summary, DemonstrationSummary):
        raise TypeError(f"summary must be a DemonstrationSummary, got {type(summary).__name__}")
    traces = demonstration_traces(demos, step)  # checks demos and step
    norm, cmap = colors.Normalize(0, 1), plt.get_cmap("plasma")
    grid = fig.add_gridspec(3, 4, height_ratios=[1, 1, 1.1])
    joint_axes = [fig.add_subplot(grid[k // 4, k % 4]) for k in range(7)]
    for q, t, f in zip(demos.joints, demos.times, demos.fatigue):
        for k, ax in enumerate(joint_axes):
            ax.plot(t[::step], q[::step, k], color=cmap(norm(f)), lw=0.7, alpha=0.8)
    for k, ax in enumerate(joint_axes):
        ax.plot(demos.reference_times[::step], demos.reference_joints[::step, k], "k", lw=1.4)
        ax.set_title(f"{demos.paper_joint_names[k]} ({demos.joint_names[k]})")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("angle (rad)")
    ax_top, ax_side = fig.add_subplot(grid[1, 3]), fig.add_subplot(grid[2, 0:2])
    ax_tremor, ax_dev = fig.add_subplot(grid[2, 2]), fig.add_subplot(grid[2, 3])
    _draw_pen_views(ax_top, ax_side, demos, step, lambda f: cmap(norm(f)))
    trials = np.arange(1, demos.n_trials + 1)
    ax_tremor.scatter(trials, summary.tremor_rms_mm, c=demos.fatigue, cmap=cmap, norm=norm, s=14)
    ax_tremor.plot(trials, demos.tremor_rms_m * 1e3, "k--", lw=1, label="truth")
    ax_tremor.set_xlabel("trial")
    ax_tremor.set_ylabel("8-12 Hz tip tremor, RMS (mm)")
    ax_tremor.legend()
    ax_dev.scatter(trials, summary.mean_distance_mm, c=demos.fatigue, cmap=cmap, norm=norm, s=14)
    ax_dev.set_xlabel("trial")
    ax_dev.set_ylabel("mean distance to reference path (mm)")
    fig.subplots_adjust(hspace=0.55, wspace=0.45, right=0.9)
    fig.colorbar(
        cm.ScalarMappable(norm=norm, cmap=cmap),
        cax=fig.add_axes([0.925, 0.11, 0.012, 0.77]),
        label="latent fatigue of the trial",
    )
    return traces.merge(summary.table, on="trial", how="left", validate="many_to_one")


def _draw_renders(axes, views: RenderedViews, titles) -> list:
    if not isinstance(views, RenderedViews):
        raise TypeError(f"views must be RenderedViews, got {type(views).__name__}")
    axes = _check_axes(axes, 2)
    for ax, r, title in zip(axes, views.renders.values(), titles):
        ax.imshow(r.image)
        ax.set_title(title)
        ax.set_axis_off()
    return axes


def draw_baxter_views(axes, views: RenderedViews) -> pd.DataFrame:
    """Fig. 3 on two axes: the whole robot and the right arm with its seven joints and the pen tip
    labelled.  Returns the rows (``views.rows``)."""
    axes = _draw_renders(
        axes, views, ("Baxter (rest pose, pen on the right gripper)", "right arm: the seven joints")
    )
    for name, (u, v) in views.labels.items():
        axes[1].plot(u, v, "o", ms=4, color="yellow", mec="k")
        label_box = dict(fc="k", alpha=0.5, lw=0, pad=1)
        axes[1].annotate(
            name, (u, v), xytext=(6, -6), textcoords="offset points", color="w", fontsize=8, bbox=label_box
        )
    return views.rows


def draw_scene_views(axes, views: RenderedViews) -> pd.DataFrame:
    """Fig. 5 on two axes: Baxter, the table and O; the close-up with the reference pen path and
    the points O, A, B, C labelled.  Returns the rows (``views.rows``)."""
    titles = ("Baxter, the table and the obstacle O", "pen at rest on O; the task path A → O → B → O → C → O")
    axes = _draw_renders(axes, views, titles)
    if views.path_px is not None:
        axes[1].plot(views.path_px[:, 0], views.path_px[:, 1], color="cyan", lw=1.2, alpha=0.9)
    for name, (u, v) in views.labels.items():
        axes[1].annotate(
            name,
            (u, v),
            xytext=(8, 8 if name != "O" else -14),
            textcoords="offset points",
            color="w",
            fontsize=10,
            weight="bold",
            bbox=dict(fc="k", alpha=0.55, lw=0, pad=1.5),
        )
    image = list(views.renders.values())[1].image
    axes[1].set_xlim(0, image.shape[1])
    axes[1].set_ylim(image.shape[0], 0)
    return views.rows
