"""App. Fig. 8's claims and conclusions, every number from the stored grids (paper 2, Discussion A
and D): :func:`structural_claim`, :func:`region_claims`, :func:`rest_claims`, :func:`loop_sentences`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro.experiments.fatigue_loops.loops import noise_free_loops

__all__: list = []  # the claims' builders, not entry points (as before the package's split)


def _claim(fig, claim, paper_value, ours, tolerance, kind, because, source):
    from repro.experiments.claims import Claim  # noqa: PLC0415 (same layer)

    return Claim("arbitration", fig, claim, paper_value, float(ours), tolerance, kind, because, source)


_ACCOUNT = "two loops reach the maximum state, then only the intermediate one (Discussion A)"
_QUOTE = (
    "paper: 'the fatigue level only reaches the maximum state in two loops. Afterward, it only gets to the "
    "intermediate state in every loop'"
)
#: App. Fig. 8's goal for a region: the account holds on at least this share of the seeds.
REGION_SHARE = 0.5


def structural_claim(duration_s: float = 600.0) -> object:
    """The structural result (``consistency``): for the unchanging person without noise, every loop
    after the first lasts as long as the second, to the control period."""
    loops = noise_free_loops(0.05, 1.0, duration_s=duration_s)
    done = loops[loops.complete]
    if len(done) < 3:
        raise ValueError(f"duration_s={duration_s:g} s holds fewer than three complete loops")
    span = (done.end_s - done.start_s).to_numpy()[1:]
    return _claim(
        "App. Fig. 8",
        f"largest difference in duration between the loops after the first (s), unchanging person, no noise, "
        f"A_th = 0.05, {len(done)} loops in {duration_s:g} s",
        "two loops reach the maximum state, then only the intermediate one: needs a change over time",
        float(span.max() - span.min()),
        "<= 0.01",
        "consistency",
        "holds by: a time-invariant person restarts every loop from the same state (f = 0.3, level 0.1)",
        "model: two control periods (0.005 s each) of discretisation at the loop's ends",
    )


def region_claims(regions: pd.DataFrame, noise_free: pd.DataFrame) -> list:
    """App. Fig. 8's regions (``finding``): where in A_th x effort factor the paper's account holds."""
    if not isinstance(regions, pd.DataFrame) or "share_matching" not in regions.columns:
        raise ValueError("regions must be a loop_regions table")
    seeds = int(regions.seeds.min())
    holds = regions[regions.share_matching >= REGION_SHARE]
    unchanging = regions[np.isclose(regions.effort_adaptation, 1.0)]
    chosen = regions[
        np.isclose(regions.activation_threshold, 0.05) & np.isclose(regions.effort_adaptation, 0.6)
    ]
    nf = noise_free[np.isclose(noise_free.activation_threshold, 0.05)]
    band = nf[nf.matches_paper].effort_adaptation
    rows = [
        (
            f"cells of A_th x effort factor ({len(regions)} cells) where the account holds on >= "
            f"{REGION_SHARE:.0%} of {seeds} seeds (EMG noise, recovery)",
            float(len(holds)),
            ">= 1",
            "could fail: the EMG envelope's noise can blur the thresholds' crossings in every cell",
            f"goal: the account holds on at least {REGION_SHARE:.0%} of seeds for some A_th and effort factor"
            " (>= 1 cell)",
        ),
        (
            f"largest share of {seeds} seeds matching the account for the unchanging person (effort factor 1), "
            "over A_th",
            float(unchanging.share_matching.max()) if len(unchanging) else np.nan,
            "<= 0.1",
            "could fail: noise could make a time-invariant person's loops differ by chance",
            "goal: no A_th reproduces the account without a change over time (share <= 0.1)",
        ),
        (
            f"share of {seeds} seeds matching the account at hypothesis (a)'s A_th = 0.05, effort x0.6 per rest",
            float(chosen.share_matching.iloc[0]) if len(chosen) else np.nan,
            ">= 0.9",
            "could fail: after two rests the activation at the 70 % share lies close to A_th (knife-edge)",
            "goal: hypothesis (a) holds on at least 90% of seeds (share >= 0.9)",
        ),
        (
            f"width of the band of effort factors reproducing the account without noise at A_th = 0.05 "
            f"(factors {', '.join(f'{k:g}' for k in band) or 'none'} of the grid; its spacing there is 0.04)",
            float(band.max() - band.min()) if len(band) else 0.0,
            ">= 0.05",
            "could fail: without noise the band could be a single value, or narrower than the grid resolves",
            "goal: a band of effort factors at least 0.05 wide reproduces the account at A_th = 0.05",
        ),
    ]
    return [_claim("App. Fig. 8", t, _ACCOUNT, o, tol, "finding", why, src) for t, o, tol, why, src in rows]


def rest_claims(summary: pd.DataFrame, *, paper_s: float = 5.0) -> list:
    """App. Fig. 8's R sweep (``finding``): the recovery rates at which the rest carried into the
    high pose is the paper's 5 s (+/- 50 %), and the rest at the paper's preferred R = 0.1."""
    need = {"recovery_rate", "median_rest_s"}
    if not isinstance(summary, pd.DataFrame) or not need <= set(summary.columns):
        raise ValueError("summary must be a rest_summary table")
    near = summary[(summary.median_rest_s >= paper_s / 2) & (summary.median_rest_s <= 1.5 * paper_s)]
    at_01 = summary[np.isclose(summary.recovery_rate, 0.1)]
    seeds = int(summary.seeds.min())
    paper = "additional 5 s of rest in the high pose (Discussion D)"
    quote = "paper: 'providing additional 5 seconds of rest' (read as 5 s +/- 50 %)"
    return [
        _claim(
            "App. Fig. 8, Fig. 10",
            f"lowest R in [0.1, 0.5] whose median rest over {seeds} seeds is 5 s +/- 50 % (rates "
            f"{', '.join(f'{r:g}' for r in summary.recovery_rate)}; 1 = none)",
            paper,
            float(near.recovery_rate.min()) if len(near) else 1.0,  # 1: no swept R
            "<= 0.5",
            "finding",
            "could fail: the rest falls as C_F / R; no R of the paper's two could give 5 s",
            "goal: 5 s +/- 50 % is reached for some R in [0.1, 0.5]",
        ),
        _claim(
            "App. Fig. 8, Fig. 10",
            f"median rest carried into the high pose at the paper's preferred R = 0.1, {seeds} seeds, s",
            paper,
            float(at_01.median_rest_s.iloc[0]) if len(at_01) else np.nan,
            f"in [{paper_s / 2:g}, {1.5 * paper_s:g}]",
            "finding",
            "could fail: the rest at R = 0.1 is about C_F / R ln(f / 0.3), 22 s from f = 0.75",
            quote,
        ),
    ]


def loop_sentences(regions: pd.DataFrame, noise_free: pd.DataFrame, rest: pd.DataFrame) -> list[str]:
    """App. Fig. 8's conclusions as sentences, every number from the grids (:func:`loop_regions`,
    :func:`noise_free_grid`, :func:`rest_summary`)."""
    seeds = int(regions.seeds.min())
    holds = regions[regions.share_matching >= REGION_SHARE]
    cells = "; ".join(
        f"A_th = {r.activation_threshold:g}, factor {r.effort_adaptation:g} ({r.share_matching:.0%})"
        for r in holds.itertuples()
    )
    unchanging = regions[np.isclose(regions.effort_adaptation, 1.0)].share_matching.max()
    chosen = regions[
        np.isclose(regions.activation_threshold, 0.05) & np.isclose(regions.effort_adaptation, 0.6)
    ]
    nf = noise_free[noise_free.matches_paper]
    nf_cells = ", ".join(f"({r.activation_threshold:g}, {r.effort_adaptation:g})" for r in nf.itertuples())
    near = rest[(rest.median_rest_s >= 2.5) & (rest.median_rest_s <= 7.5)]
    near_r = ", ".join(f"{r:g}" for r in near.recovery_rate)
    by_r = ", ".join(f"{r.median_rest_s:.1f} s at R = {r.recovery_rate:g}" for r in rest.itertuples())
    chosen_share = float(chosen.share_matching.iloc[0]) if len(chosen) else float("nan")
    return [
        "For a time-invariant person every loop from f = 0.3 on is the same loop (the structural result,"
        " tested without noise), so the paper's account of Fig. 11 (two loops reaching the maximum state,"
        " then intermediate ones) needs a change over time: the unchanging person matches it on "
        + (f"none of {seeds} seeds" if unchanging == 0 else f"at most {unchanging:.0%} of {seeds} seeds")
        + " at each A_th swept.",
        f"With the effort scaled after each rest, the account holds on at least {REGION_SHARE:.0%} of {seeds}"
        f" seeds in {len(holds)} of {len(regions)} cells of A_th x effort factor"
        + (f" ({cells})" if len(holds) else "")
        + f"; hypothesis (a) (A_th = 0.05, factor 0.6) matches on {chosen_share:.0%} of seeds.",
        "Without noise the account holds at (A_th, factor) = " + (nf_cells or "no cell of the grid") + ".",
        f"The rest carried into the high pose of Fig. 10 falls with R: median {by_r};"
        + (
            f" the paper's 5 s (+/- 50 %) is met at R = {near_r} only"
            + (", not at the preferred R = 0.1." if 0.1 not in set(near.recovery_rate) else ".")
            if len(near)
            else " no swept R gives the paper's 5 s (+/- 50 %)."
        ),
    ]
