"""Plot helpers of paper 1's figures; each draws on axes it is given and returns the plotted numbers."""

from __future__ import annotations

# --- sEMG features and the onset of fatigue (Figs. 1, 2, 6) -------------------------------------
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from repro.emg.features import band_limits
from repro.experiments.fatigue_learning import OnsetAnalysis, OnsetTrials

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
