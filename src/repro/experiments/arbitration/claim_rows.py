"""The claims of paper 2 we measure on a closed-loop run (Figs. 8-11, Sec. III), as
:class:`repro.experiments.claims.Claim` rows.

Part of :mod:`repro.experiments.arbitration` (its names are re-exported there).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._constraints import Instance, validate_params
from repro.experiments.arbitration.loops import (
    _rest_into_next_pose,
    _stretches,
    _targets,
    fatigue_episodes,
    high_state_entries,
    transition_count,
)
from repro.experiments.arbitration.runs import FIGURES
from repro.experiments.arbitration.sidecars import _check
from repro.experiments.claims import Claim
from repro.experiments.closed_loop import (
    ClosedLoopResult,
    steady_states,
)
from repro.experiments.closed_loop.result import RESULT

__all__ = [
    "claims",
    "loop_claims",
    "loop_verdicts",
    "run_label",
    "recovery_transitions_claim",
]


@validate_params({"result": RESULT})
def run_label(result: ClosedLoopResult) -> str:
    """The run a claim is measured on, as written into its text: experiment, duration, R, A_th, seed.

    Two notebooks drawing the same run write the same label, so
    :func:`repro.experiments.claims.collect_claims` sees the row twice and refuses it.

    Parameters
    ----------
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.closed_loop.run_experiment`,
        :func:`repro.experiments.ideal_loop.run_ideal_loop` or :func:`cached_run`).

    Returns
    -------
    str

    Examples
    --------
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # ideal force split, 0.2 s
    >>> run_label(r)
    '[high-manipulability run, 20 s, R = 0.5, A_th = 0.05, seed 0]'
    """
    c = _check(result).config
    person = "" if c.person.effort_adaptation == 1.0 else f", effort x{c.person.effort_adaptation:g} per rest"
    return (
        f"[{c.name.replace('_', '-')} run, {c.duration_s:g} s, R = {c.recovery_rate:g}, "
        f"A_th = {c.activation_threshold:.3g}{person}, seed {result.seed}]"
    )


def _claim(fig, claim, paper_value, ours, tolerance, kind, because, source) -> Claim:
    return Claim("arbitration", fig, claim, paper_value, float(ours), tolerance, kind, because, source)


def _figure(result: ClosedLoopResult, figure: str | None) -> str:
    if figure is None:
        return FIGURES.get(result.config.name, result.config.name)
    if not isinstance(figure, str) or not figure.strip():
        raise ValueError(f"figure must be a non-empty string such as 'Fig. 10', got {figure!r}")
    return figure


def _common_claims(r: ClosedLoopResult, fig: str) -> list:
    """Force tracking, robot share, hysteresis and conservative behaviour (every closed loop)."""
    out = []
    label = run_label(r)
    ss = steady_states(r)
    if r.config.human_pushes and not ss.empty:
        worst = float(ss["combined_rms_error_N"].max())
        out.append(
            _claim(
                fig,
                f"combined force RMS error against the {r.config.desired_force_n:g} N goal in steady "
                f"states (worst), N {label}",
                "task performed: constant combined force (Discussion B)",
                worst,
                "<= 5",
                "consistency",
                "holds by: the simulated person tracks the total force it sees (SimulatedPerson)",
                "model: the person's motor noise (PersonConfig.force_noise_n) and tracking lag",
            )
        )
    if not ss.empty and ss["robot_rel_error"].notna().any():
        worst = float(ss["robot_rel_error"].max())
        out.append(
            _claim(
                fig,
                f"robot force from the load cell minus the push vs the impedance law's, steady states "
                f"(worst rel. error) {label}",
                "the load cell measures the combined exerted force (Sec. III-B, D)",
                worst,
                "<= 0.05",
                "consistency",
                "holds by: static force balance inside PyBullet: our load cell is the scene's contact "
                "force and the push is its input; the paper states no such comparison",
                "model: steady contact under the impedance law",
            )
        )
    ep = fatigue_episodes(r)
    if not ep.empty:
        out.append(
            _claim(
                fig,
                f"share of the {len(ep)} high-fatigue episodes holding a = 0.9 until f < 0.3 {label}",
                "a = 0.9 until f < 0.3 (Sec. III, fatigue hysteresis)",
                float(ep["held_max"].mean()),
                "== 1",
                "consistency",
                "holds by: the FSM's hysteresis rule (repro.arbitration.fsm)",
                "paper: 'takes over 90% of the force until muscle fatigue decreases below a lower threshold'",
            )
        )
    frac = _conservative_fraction(r)
    if frac is not None:
        out.append(
            _claim(
                fig,
                f"share of periods with m low (>= 10 s) and f measured at level 0.9 {label}",
                "m low -> robot takes 90 % (Sec. III, conservative behavior)",
                frac,
                "== 1",
                "consistency",
                "holds by: the FSM's conservative rule (repro.arbitration.fsm)",
                "paper: 'if the manipulability value is below the low threshold, the robot takes over 90%'",
            )
        )
    return out


def _conservative_fraction(r: ClosedLoopResult) -> float | None:
    """Share of the periods with m low for >= dwell + transition (10 s) and f measured at 0.9."""
    c = r.control
    low = ((c["m"] < 0.3) & c["f"].notna()).to_numpy()
    run = np.zeros(len(low), dtype=int)
    for i in range(len(low)):
        run[i] = run[i - 1] + 1 if (low[i] and i > 0) else int(low[i])
    settled = run >= int(10.0 * r.config.control_hz)
    if not settled.any():
        return None
    return float((c["level"].to_numpy()[settled] == 0.9).mean())


def _pose_level_claims(r: ClosedLoopResult, fig: str) -> list:
    """Fig. 8: the single-metric FSM's level at the end of each pose held >= 15 s."""
    expected = {"HMP": 0.1, "MMP": 0.5, "LMP": 0.9}
    targets, level = _targets(r), r.control["level"].to_numpy()
    hits = []
    for pose, want in expected.items():
        for i, j in _stretches(targets == pose):
            if (j - i) / r.config.control_hz >= 15.0:  # the 10 s average of m, then a 5 s transition
                hits.append(bool(np.isclose(level[j - 1], want)))
    if not hits:
        return []
    return [
        _claim(
            fig,
            f"share of the {len(hits)} poses held >= 15 s ending at their level (HMP 0.1, MMP 0.5, "
            f"LMP 0.9) {run_label(r)}",
            "HMP -> 10 %, MMP -> 50 %, LMP -> 90 % (Sec. II-A, III-B)",
            float(np.mean(hits)),
            "== 1",
            "consistency",
            "holds by: the sigmoid of m is calibrated on these poses of our arm model",
            "model: Fig. 3's single-metric levels",
        )
    ]


def _lift_claims(r: ClosedLoopResult, fig: str) -> list:
    """Fig. 9: the short lifts reach the middle interval of f, the long ones the high interval;
    Discussion C: the single-metric intermediate state (0.5) is visited."""
    from repro.experiments.closed_loop import lift_schedule  # noqa: PLC0415

    c = r.control
    t, f = c["t_s"].to_numpy(), c["f"].to_numpy()
    peaks: dict = {}
    for i, j in _stretches(lift_schedule(r.config, t)):
        seconds = round((j - i) / r.config.control_hz, 1)
        window = (t >= t[i]) & (t <= t[j - 1] + 3.0)  # the 1 Hz envelope lags the lift's end
        peaks.setdefault(seconds, []).append(float(np.nanmax(np.where(window, f, np.nan))))
    out = []
    label = run_label(r)
    for seconds, values in sorted(peaks.items()):
        short = seconds < 7.5
        out.append(
            _claim(
                fig,
                f"{'highest' if short else 'lowest'} peak f after the {seconds:g} s lifts {label}",
                "lifts of 5 s and 10 s 'achieve two different levels of fatigue' (Sec. III-C)",
                max(values) if short else min(values),
                "in [0.3, 0.7]" if short else ">= 0.7",
                "not comparable",
                "needs: the paper's load, lift schedule and muscle calibration (not stated); ours are set",
                "paper: 'intermittently lifting a load for 5 and 10 seconds to achieve two different levels "
                "of fatigue' (read as the FSM's middle and high intervals)",
            )
        )
    at_half = float(np.mean(np.isclose(c["level"].to_numpy(), 0.5)))
    out.append(
        _claim(
            fig,
            f"share of the run at the single-metric intermediate level 0.5 {label}",
            "an intermediate assistance state when fatigue is moderate, seen in Fig. 9 (Discussion C)",
            at_half,
            "> 0",
            "consistency",
            "holds by: the FSM's single-metric rule (f middle, m not measured -> 0.5) and our lifts, "
            "which leave f in the middle interval",
            "paper: 'by adding an intermediate assistance state when fatigue is moderate'",
        )
    )
    return out


def _posture_claims(r: ClosedLoopResult, fig: str) -> list:
    """Fig. 10 / Sec. III-D: m of the poses; high fatigue in the sideways pose and the maximum
    assistance it carries into the high manipulability pose."""
    label = run_label(r)
    frames = r.frames if "pose" in r.frames else pd.DataFrame({"pose": [], "m_norm": []})
    m_of = {pose: frames.loc[frames["pose"] == pose, "m_norm"].to_numpy() for pose in set(frames["pose"])}
    poses = (
        (
            "D_LMP",
            "the manipulability quickly drops (Sec. III-D)",
            "< 0.3",
            "the moment the user exerts force",
        ),
        ("D_MMP", "oscillates around m = 0.5 (Sec. III-D)", "in [0.4, 0.6]", "oscillates around $m = 0.5$"),
        ("D_HMP", "close to 1 (Sec. III-D)", ">= 0.9", "Thus the manipulability level is close to 1"),
    )
    out = []
    for pose, paper, tol, quote in poses:
        if pose in m_of and m_of[pose].size:
            out.append(
                _claim(
                    fig,
                    f"mean normalised m (sigmoid, before the moving average) in {pose} {label}",
                    paper,
                    float(np.mean(m_of[pose])),
                    tol,
                    "consistency",
                    "holds by: the sigmoid is calibrated on our arm model's poses (repro.manipulability)",
                    f"paper: '{quote}'",
                )
            )
    if m_of.get("D_MMP_SIDEWAYS", np.zeros(0)).size and m_of.get("D_MMP", np.zeros(0)).size:
        out.append(
            _claim(
                fig,
                f"|mean m in the sideways medium pose - mean m in D_MMP| {label}",
                "the manipulability level keeps invariable (Sec. III-D)",
                abs(float(np.mean(m_of["D_MMP_SIDEWAYS"])) - float(np.mean(m_of["D_MMP"]))),
                "<= 0.05",
                "consistency",
                "holds by: our sideways pose turns D_MMP's arm with the body (the same joint angles)",
                "paper: 'This way, the manipulability level keeps invariable'",
            )
        )
    return out + _sideways_claims(r, fig, label)


def _sideways_claims(r: ClosedLoopResult, fig: str, label: str) -> list:
    targets, c = _targets(r), r.control
    f, level, t = c["f"].to_numpy(), c["level"].to_numpy(), c["t_s"].to_numpy()
    sideways = targets == "D_MMP_SIDEWAYS"
    if not sideways.any():
        return []
    out = [
        _claim(
            fig,
            f"highest f in the sideways medium pose {label}",
            "high fatigue reached in the third posture (Discussion D)",
            float(np.nanmax(np.where(sideways, f, np.nan))),
            ">= 0.7",
            "consistency",
            "holds by: our muscle engagement in the sideways pose (x1.5) and the paper's T_end = 40 s",
            "paper: 'In the third posture, high fatigue level is reached'",
        )
    ]
    held = _rest_into_next_pose(targets, level, t, "D_MMP_SIDEWAYS", "D_HMP")
    if held is not None:
        out.append(
            _claim(
                fig,
                f"time a stays at 0.9 after the change from the sideways pose to D_HMP (first), s {label}",
                "additional 5 s of rest (Discussion D)",
                held,
                "in [2.5, 7.5]",
                "not comparable",
                "needs: the R of the repetition Fig. 10 shows (the paper ran R = 0.1 and 0.5) and when its "
                "subject changed pose; App. Fig. 8 gives the R where our person rests 5 s",
                "paper: 'providing additional 5 seconds of rest' (read as 5 s +/- 50 %)",
            )
        )
    return out


def _high_m_claims(r: ClosedLoopResult, fig: str) -> list:
    """Fig. 11 / Sec. III-E: m stays high, fatigue builds up anyway; the loops in 3 minutes (the
    loops' mechanism is App. Fig. 8's, :mod:`repro.experiments.fatigue_loops`)."""
    c = r.control
    label = run_label(r)
    out = []
    m_mean = float(c["m"].mean())  # NaN when m was never measured
    if np.isfinite(m_mean):
        out.append(
            _claim(
                fig,
                f"mean m in the high manipulability pose {label}",
                "high manipulability kept (Sec. III-E)",
                m_mean,
                ">= 0.7",
                "consistency",
                "holds by: the pose's raw m is our arm model's 1 / floor, far above the sigmoid's centre",
                "paper: 'constantly keeping a high manipulability pose'",
            )
        )
    f_max = float(c["f"].max())
    if np.isfinite(f_max):
        out.append(
            _claim(
                fig,
                f"highest f {label}",
                "even in a good posture, exerting a force induces fatigue (Sec. III-E)",
                f_max,
                ">= 0.3",
                "consistency",
                "holds by: the simulated person's activation in the pose exceeds our A_th = 0.05",
                "paper: 'even while keeping a good posture, exerting a force induces fatigue'",
            )
        )
    if r.config.duration_s >= 180.0 and r.config.recovery_rate == 0.5:  # Fig. 11's R
        loops = high_state_entries(r.first(180.0) if r.config.duration_s > 180.0 else r)
        out.append(
            _claim(
                fig,
                f"fatigue loops started in the first 3 minutes {label}",
                ">= 3: two reaching the maximum state, then intermediate ones 'in every loop' (Discussion A)",
                float(len(loops)),
                ">= 3",
                "not comparable",
                "needs: the paper's A_th (not stated) and its subject's activation; the loop period is "
                "set by both (App. Fig. 8)",
                "paper: 'the fatigue level only reaches the maximum state in two loops. Afterward, it only "
                "gets to the intermediate state in every loop'",
            )
        )
    return out


_EXPERIMENT_CLAIMS = {
    "manipulability": _pose_level_claims,
    "fatigue": _lift_claims,
    "multi_metric": _posture_claims,
    "high_manipulability": _high_m_claims,
}


@validate_params({"result": RESULT, "figure": [Instance(str), None]})
def claims(result: ClosedLoopResult, figure: str | None = None) -> list:
    """Paper 2's quantitative statements checked on one run, as :class:`repro.experiments.claims.Claim` rows.

    Every run: the combined force against the goal (``consistency``: it restates the simulated
    person's tracking), the measured robot share against the calculated force (``measured``: the
    physics engine's contact forces against the impedance law), fatigue hysteresis and
    conservative behaviour (``consistency``: the FSM's own logic).  Then the experiment's own
    statements (by ``config.name``): Fig. 8 pose levels, Fig. 9 lift peaks, Fig. 10 pose m and the
    rest carried into the high pose, Fig. 11 fatigue at high m and its loops (:func:`loop_claims`).
    ``claims_frame`` makes the sidecar panel.

    Parameters
    ----------
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.closed_loop.run_experiment`,
        :func:`repro.experiments.ideal_loop.run_ideal_loop` or :func:`cached_run`).
    figure : str, optional
        Labels the rows (default: the experiment's figure, :data:`FIGURES`).

    Returns
    -------
    list of Claim

    Examples
    --------
    >>> from repro.experiments.arbitration import cached_run, figure_config
    >>> r = cached_run(figure_config("multi_metric", quick=True, quick_duration_s=1.0), cache=False)
    >>> rows = claims(r)
    >>> rows[0].figure, sorted({c.kind for c in rows})
    ('Fig. 10', ['consistency'])
    """
    r = _check(result)
    fig = _figure(r, figure)
    extra = _EXPERIMENT_CLAIMS.get(r.config.name)
    return _common_claims(r, fig) + (extra(r, fig) if extra else [])


@validate_params({"result": RESULT, "variant": Instance(str), "figure": [Instance(str), None]})
def loop_claims(result: ClosedLoopResult, variant: str = "", figure: str | None = None) -> list:
    """Fig. 11's observation on one run, as :class:`repro.experiments.claims.Claim` rows.

    ``finding`` rows: they describe our person model at one setting; the paper's A_th is not
    stated.  Discussion A: "the fatigue level only reaches the maximum state in two loops.
    Afterward, it only gets to the intermediate state in every loop."  Rows, over the judged loops
    of :func:`high_state_entries`: loops reaching the high state among the first two (``== 2``),
    loops after the second reaching it (``== 0``), and how many loops after the second were judged
    (``>= 1``: without one the second row says nothing).

    Parameters
    ----------
    result : ClosedLoopResult
        A closed-loop run (:func:`repro.experiments.closed_loop.run_experiment`,
        :func:`repro.experiments.ideal_loop.run_ideal_loop` or :func:`cached_run`).
    variant : str, default ""
        Labels the claims (e.g. the person model).
    figure : str, optional
        Default: the experiment's figure.

    Returns
    -------
    list of Claim
        Three ``finding`` rows.

    Examples
    --------
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # ideal force split, 0.2 s
    >>> [(c.tolerance, c.status) for c in loop_claims(r)]   # 20 s: no loop judged yet
    [('== 2', 'fails'), ('== 0', 'holds'), ('>= 1', 'fails')]
    """
    r = _check(result)
    if not isinstance(variant, str):
        raise TypeError(f"variant must be a string, got {type(variant).__name__}")
    loops = high_state_entries(r)
    reached = loops.loc[loops["judged"], "high_entries"].to_numpy() > 0
    fig = _figure(r, figure)
    label = f" ({variant})" if variant else ""
    rows = [
        ("loops reaching the high state among the first two", "2", reached[:2].sum(), "== 2"),
        ("loops after the second reaching the high state", "0", reached[2:].sum(), "== 0"),
        (
            "loops after the second observed (complete or reaching the high state)",
            ">= 1",
            reached[2:].size,
            ">= 1",
        ),
    ]
    because = (
        "could fail: the loops follow from our person's activation against A_th and its change over "
        "time (App. Fig. 8's regions)"
    )
    source = (
        "paper: 'the fatigue level only reaches the maximum state in two loops. Afterward, it only gets "
        "to the intermediate state in every loop'"
    )
    return [
        _claim(
            fig,
            f"{claim}{label} {run_label(r)}",
            f"{paper} (Discussion A)",
            ours,
            tol,
            "finding",
            because,
            source,
        )
        for claim, paper, ours, tol in rows
    ]


@validate_params({"results": Instance(dict, example=dict)})
def loop_verdicts(results: dict) -> pd.DataFrame:
    """Per run, the three numbers of :func:`loop_claims` and whether the run matches Fig. 11's account.

    Parameters
    ----------
    results : dict
        ``{label: ClosedLoopResult}``.

    Returns
    -------
    pandas.DataFrame
        Columns ``variant``, ``high_in_first_two``, ``high_after_second``,
        ``judged_after_second``, ``matches_paper`` (all three rows of :func:`loop_claims` hold).

    Examples
    --------
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> r = run_ideal_loop("high_manipulability", seed=0, duration_s=20.0)   # ideal force split, 0.2 s
    >>> v = loop_verdicts({"unchanging": r})
    >>> v.variant.iloc[0], int(v.judged_after_second.iloc[0]), bool(v.matches_paper.iloc[0])
    ('unchanging', 0, False)
    """
    if not isinstance(results, dict) or not results:
        raise TypeError("results must be a non-empty dict label -> ClosedLoopResult")
    rows = []
    for label, result in results.items():
        first, later, judged = loop_claims(result, str(label))
        rows.append(
            {
                "variant": str(label),
                "high_in_first_two": int(first.ours),
                "high_after_second": int(later.ours),
                "judged_after_second": int(judged.ours),
                "matches_paper": all(c.status == "holds" for c in (first, later, judged)),
            }
        )
    return pd.DataFrame(rows)


@validate_params({"results": Instance(dict, example=dict), "figure": Instance(str)})
def recovery_transitions_claim(results: dict, figure: str = "Sec. III-E") -> Claim:
    """Sec. III-E, "we selected R = 0.5 since it allowed us to see more transitions".

    The FSM's transitions in the run at R = 0.5 over those at R = 0.1 (``consistency``: Eq.
    (10)'s recovery takes C_F / R, so a faster R shortens every rest and a run of one length holds
    more loops; it could only fail if the person never fatigued, which our person's parameters
    exclude).

    Parameters
    ----------
    results : dict
        ``{R: ClosedLoopResult}`` holding R = 0.1 and R = 0.5, runs of one duration.
    figure : str, default "Sec. III-E"
        Labels the row.

    Returns
    -------
    Claim

    Examples
    --------
    >>> from repro.experiments.arbitration import figure_config
    >>> from repro.experiments.ideal_loop import run_ideal_loop
    >>> runs = {R: run_ideal_loop(figure_config("fatigue", quick=True, recovery_rate=R)) for R in (0.1, 0.5)}
    >>> recovery_transitions_claim(runs).status
    'holds'
    """
    if not isinstance(results, dict) or not {0.1, 0.5} <= {float(k) for k in results}:
        raise ValueError("results must map R = 0.1 and R = 0.5 to their runs")
    fast, slow = (_check(results[next(k for k in results if float(k) == r)]) for r in (0.5, 0.1))
    if fast.config.duration_s != slow.config.duration_s:
        raise ValueError("the runs at R = 0.1 and R = 0.5 must last as long")
    n_fast, n_slow = transition_count(fast), transition_count(slow)
    return _claim(
        figure,
        f"FSM transitions at R = 0.5 over R = 0.1 ({n_fast} / {n_slow}) {run_label(fast)}",
        "R = 0.5 'allowed us to see more transitions in the system' (Sec. III-E)",
        n_fast / max(n_slow, 1),
        "> 1",
        "consistency",
        "holds by: Eq. (10)'s recovery time C_F / R (a faster R shortens every rest) and our person, whose "
        "activation exceeds A_th",
        "paper: 'we selected $R = 0.5$ since it allowed us to see more transitions in the system'",
    )
