"""Figure rows and measured claims of paper 2's experiments (Sec. III, Figs. 1, 6, 8-11, App. Figs. 1-3, 7).

Shared by the notebooks: the configuration each figure runs (full and quick), downsampled data
sidecars with units in their column names, summaries (levels visited, fatigue episodes) and the
claims we measure on a :class:`repro.experiments.closed_loop.ClosedLoopResult`.  The plots
themselves are in :mod:`repro.plotting.arbitration`.
"""

from __future__ import annotations

import dataclasses
import json
import os

import numpy as np
import pandas as pd

from repro._checks import as_positive_float
from repro.arbitration import Arbiter
from repro.experiments.claims import Claim
from repro.experiments.closed_loop import (
    HIGH_ASSISTANCE,
    SHARED_FROM_S,
    ClosedLoopResult,
    ExperimentConfig,
    experiment,
    run_experiment,
    steady_states,
)

__all__ = [
    "figure_config",
    "figure_run",
    "run_summary",
    "levels_visited",
    "pre_experiment_frame",
    "control_frame",
    "emg_frame",
    "claims",
    "fatigue_episodes",
    "high_state_entries",
    "loops_from_levels",
    "loop_claims",
    "adaptation_configs",
    "loops_frame",
    "loop_verdicts",
    "loops_from_levels",
    "run_label",
    "transition_count",
    "recovery_transitions_claim",
    "FIGURES",
]

#: The paper-2 figure each experiment of Sec. III is shown in (the ``figure`` of its claims).
FIGURES = {
    "manipulability": "Fig. 8",
    "fatigue": "Fig. 9",
    "multi_metric": "Fig. 10",
    "high_manipulability": "Fig. 11",
}
#: The FSM's minimum-assistance level (m high, f low): a fatigue loop starts when a leaves it.
MIN_ASSISTANCE = 0.1

#: The control log's columns in the figures' sidecars (:func:`control_frame`), in order.
CONTROL_COLUMNS = (
    "t_s",
    "pose",
    "a",
    "level",
    "m",
    "f",
    "desired_force_N",
    "robot_force_N",
    "measured_force_N",
    "human_force_N",
    "activation_true",
)
#: The EMG log's columns in the figures' sidecars (:func:`emg_frame`), in order.
EMG_COLUMNS = ("t_s", "emg_mV", "activation", "fatigue")


def _check(result) -> ClosedLoopResult:
    if not isinstance(result, ClosedLoopResult):
        raise TypeError(f"result must be a ClosedLoopResult, got {type(result).__name__}")
    return result


def figure_config(
    name: str,
    *,
    quick: bool = False,
    quick_duration_s: float = 20.0,
    repetitions: int = 1,
    quick_lift: tuple = (2.0, 10.0),
    recovery_rate: float | None = None,
    activation_threshold: float | None = None,
    mvc: float | None = None,
    t_end_s: float | None = None,
    **changes,
) -> ExperimentConfig:
    """The configuration a figure runs: the named experiment of Sec. III, full or quick.

    Parameters
    ----------
    name : a key of :data:`repro.experiments.closed_loop.EXPERIMENTS`.
    quick : a short run of ``quick_duration_s`` s that still shows the figure's features: the
        manipulability schedule is compressed so every pose appears once; the fatigue experiment
        gets one lift ``quick_lift`` = (start s, duration s) early on; the others are cut short.
    repetitions : how many times the experiment's duration (and pose schedule) is run in a row.
    recovery_rate, activation_threshold, mvc, t_end_s : R and A_th of Eq. (10), the MVC (mV, Eq. 11)
        and T_end (s, Eq. 12); None keeps the experiment's value.
    changes : other :class:`ExperimentConfig` fields (e.g. ``duration_s``).
    """
    knobs = dict(
        recovery_rate=recovery_rate, activation_threshold=activation_threshold, mvc=mvc, t_end_s=t_end_s
    )
    config = experiment(name, **changes, **{k: v for k, v in knobs.items() if v is not None})
    reps = int(repetitions)
    if reps != repetitions or reps < 1:
        raise ValueError(f"repetitions must be a positive integer, got {repetitions!r}")
    if reps != 1:
        config = config.replace(duration_s=config.duration_s * reps)
    if not quick:
        return config
    quick_duration_s = as_positive_float(quick_duration_s, "quick_duration_s")
    if name == "manipulability":
        scale = quick_duration_s / config.duration_s
        poses = tuple((pose, d * scale * reps) for pose, d in config.poses)
        return config.replace(duration_s=quick_duration_s, poses=poses)
    if name == "fatigue":
        return config.replace(duration_s=quick_duration_s, lifts=(tuple(quick_lift),), lift_period_s=0.0)
    return config.replace(duration_s=quick_duration_s)


def figure_run(
    config: ExperimentConfig, seed: int = 0, fsm: dict | None = None, *, cache: bool = True
) -> ClosedLoopResult:
    """Run a figure's configuration in closed loop; ``fsm`` holds the FSM's ``low``, ``high``,
    ``dwell_s`` and ``transition_s`` (:class:`repro.arbitration.Arbiter`; None: the paper's).

    With ``cache`` (the default) the run is computed once per configuration, seed and FSM setting
    and stored under ``build/cache/`` (:func:`repro.runner.cached`, keyed also by the source of
    the library code it runs), so figures drawing the same run (Fig. 10 and App. Fig. 7; Fig. 9
    and App. Fig. 2's R = 0.1) share it.  A run of at least
    :data:`~repro.experiments.closed_loop.SHARED_FROM_S` s is also read from a stored *longer* run
    of the same experiment, seed and FSM setting, as its first ``duration_s`` s (the same numbers:
    :meth:`ClosedLoopResult.first`): Fig. 11 (180 s) and App. Fig. 3's R = 0.5 (300 s) are the
    start of App. Fig. 8's 360 s run.  The stored ``timing`` is the one of the run that made it
    (scaled to the part read).
    """
    if not isinstance(config, ExperimentConfig):
        raise TypeError(f"config must be an ExperimentConfig, got {type(config).__name__}")
    arbiter_kwargs = _fsm_settings(fsm)
    if not cache:
        return run_experiment(config, seed=seed, arbiter_kwargs=arbiter_kwargs)
    from repro.runner import cached, is_cached  # noqa: PLC0415 (joblib only when a figure runs)

    run = dict(seed=seed, arbiter_kwargs=arbiter_kwargs)
    if config.duration_s < SHARED_FROM_S:
        return cached(run_experiment, config, **run)
    family = _RunFamily(config, run)
    for longer in family.durations():  # the shortest stored run that covers this one
        if longer >= config.duration_s and is_cached(
            run_experiment, config.replace(duration_s=longer), **run
        ):
            result = cached(run_experiment, config.replace(duration_s=longer), **run)
            return result if longer == config.duration_s else result.first(config.duration_s)
    result = cached(run_experiment, config, **run)
    family.add(config.duration_s)
    return result


def _fsm_settings(fsm) -> dict:
    """The FSM's ``low``, ``high``, ``dwell_s``, ``transition_s`` with the paper's defaults filled
    in, so that ``fsm=None`` and the defaults spelled out are the same run (one cache entry)."""
    import inspect  # noqa: PLC0415

    if fsm is not None and not isinstance(fsm, dict):
        raise TypeError(f"fsm must be a dict of Arbiter settings or None, got {type(fsm).__name__}")
    defaults = {
        name: par.default
        for name, par in inspect.signature(Arbiter).parameters.items()
        if name in ("low", "high", "dwell_s", "transition_s")
    }
    return {**defaults, **(fsm or {})}


class _RunFamily:
    """The durations stored in the cache for one experiment, seed and FSM setting (everything but
    the duration): a small JSON index beside the joblib entries, so that a shorter run is read as
    the start of a longer one (:meth:`ClosedLoopResult.first`).  A lost or stale index only costs
    a recomputation: every entry it names is checked with :func:`repro.runner.is_cached`."""

    def __init__(self, config: ExperimentConfig, run: dict):
        import joblib  # noqa: PLC0415

        from repro.runner import cache_dir, source_hash  # noqa: PLC0415

        fields = dataclasses.asdict(config)
        fields.pop("duration_s")
        key = joblib.hash((fields, run, source_hash(run_experiment)))
        self.path = cache_dir() / "run_families" / f"{key}.json"

    def durations(self) -> list[float]:
        try:
            return sorted(float(d) for d in json.loads(self.path.read_text())["durations_s"])
        except (OSError, ValueError, KeyError, TypeError):
            return []

    def add(self, duration_s: float) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps({"durations_s": sorted({*self.durations(), float(duration_s)})}))
        os.replace(tmp, self.path)  # atomic: a reader sees the old or the new index, never half


def run_summary(result: ClosedLoopResult) -> str:
    """One line: simulated seconds, wall seconds and the real-time factor of a run."""
    r = _check(result)
    return (
        f"simulated {r.config.duration_s:g} s in {r.timing['total']:.1f} s "
        f"(real-time factor {r.real_time_factor:.1f})"
    )


def levels_visited(levels) -> list:
    """The FSM levels in the order they were visited (consecutive repeats merged), rounded to 0.01.

    ``levels`` : a ClosedLoopResult (its control log's ``level``) or a 1-D sequence of levels.
    """
    values = _check(levels).control["level"] if isinstance(levels, ClosedLoopResult) else levels
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1 or not np.all(np.isfinite(arr)):
        raise ValueError(f"levels must be a 1-D sequence of finite values, got shape {arr.shape}")
    arr = np.round(arr, 2)
    keep = np.r_[True, arr[1:] != arr[:-1]] if arr.size else np.zeros(0, dtype=bool)
    return arr[keep].tolist()


def pre_experiment_frame(data: pd.DataFrame, every: int = 10) -> pd.DataFrame:
    """Every ``every``-th sample of each panel of :func:`repro.arbitration.pre_experiment` (Fig. 6's
    plotted rows and sidecar; 20 Hz at the paper's 200 Hz keeps the 5 s transitions smooth), with
    the time column named with its unit (``t_s``)."""
    if not isinstance(data, pd.DataFrame) or not {"panel", "t", "m", "f", "a"} <= set(data.columns):
        raise TypeError("data must be the DataFrame of repro.arbitration.pre_experiment")
    every = int(every)
    if every < 1:
        raise ValueError(f"every must be >= 1, got {every}")
    shown = data[data.groupby("panel").cumcount() % every == 0]
    return shown.rename(columns={"t": "t_s"})


def control_frame(result: ClosedLoopResult, every_s: float = 0.05) -> pd.DataFrame:
    """The control log sampled every ``every_s`` s (the figures' sidecar), columns with units:
    t_s, pose, a, level, m, f (NaN where not measured), desired, robot (calculated), measured
    (load cell) and human force (N), the person's true activation."""
    r = _check(result)
    step = max(1, int(round(as_positive_float(every_s, "every_s") * r.config.control_hz)))
    c = r.control.iloc[::step]
    return c[list(CONTROL_COLUMNS)].reset_index(drop=True)


def emg_frame(result: ClosedLoopResult, every_s: float = 0.01) -> pd.DataFrame:
    """The EMG log sampled every ``every_s`` s: t_s, raw EMG (emg_mV), normalised envelope, fatigue."""
    r = _check(result)
    if r.emg.empty:
        raise ValueError("this run has no EMG (no muscle configured)")
    step = max(1, int(round(as_positive_float(every_s, "every_s") * r.config.emg_hz)))
    return r.emg.iloc[::step][list(EMG_COLUMNS)].reset_index(drop=True)


def fatigue_episodes(result: ClosedLoopResult, high: float = 0.7, low: float = 0.3) -> pd.DataFrame:
    """Each time f enters the high interval: start, peak f, and when it next falls below ``low``.

    ``held_max`` is True when a stayed at the maximum-assistance level 0.9 from the first 0.9 after
    the start until f fell below ``low`` (fatigue hysteresis, Discussion D).
    """
    c = _check(result).control
    f = c["f"].to_numpy()
    t = c["t_s"].to_numpy()
    level = c["level"].to_numpy()
    rows = []
    i, n = 0, len(f)
    while i < n:
        if np.isfinite(f[i]) and f[i] >= high:
            j = i
            while j < n and not (np.isfinite(f[j]) and f[j] < low):
                j += 1
            seg = level[i:j]
            first = np.flatnonzero(seg == 0.9)
            held = bool(first.size) and bool(np.all(seg[first[0] :] == 0.9))
            rows.append(
                {
                    "start_s": float(t[i]),
                    "peak_f": float(np.nanmax(f[i:j])) if j > i else float(f[i]),
                    "recovered_at_s": float(t[j]) if j < n else np.nan,
                    "held_max": held,
                }
            )
            i = j
        i += 1
    return pd.DataFrame(rows, columns=["start_s", "peak_f", "recovered_at_s", "held_max"])


def high_state_entries(
    result: ClosedLoopResult, *, base: float = MIN_ASSISTANCE, high: float = HIGH_ASSISTANCE
) -> pd.DataFrame:
    """The fatigue loops of a run and how often the FSM entered the high state in each (Fig. 11).

    A loop is a stretch of control periods in which the FSM's level is above the minimum-assistance
    level ``base`` (0.1: m high and f low): f has left the low interval, the robot assists, and the
    loop ends when f is low again and the level is back at ``base``.  One row per loop: ``loop``
    (1, 2, ...), ``start_s``, ``end_s`` (s; NaN when the run ends inside the loop), ``complete``,
    ``peak_level``, ``high_entries`` (times the level rose to ``high``, 0.9) and ``judged``: the
    loop is complete or reached the high state (a loop cut short by the end of the run before
    reaching it says nothing about whether it would have).
    """
    c = _check(result).control
    return loops_from_levels(
        c["t_s"].to_numpy(dtype=float), c["level"].to_numpy(dtype=float), base=base, high=high
    )


def loops_from_levels(
    t, level, *, base: float = MIN_ASSISTANCE, high: float = HIGH_ASSISTANCE
) -> pd.DataFrame:
    """:func:`high_state_entries` on a time axis ``t`` (s) and the FSM's ``level`` per period."""
    base = float(base)
    high = float(high)
    if not 0.0 <= base < high <= 1.0:
        raise ValueError(f"need 0 <= base < high <= 1, got base={base!r}, high={high!r}")
    t = np.asarray(t, dtype=float)
    level = np.asarray(level, dtype=float)
    if t.shape != level.shape or t.ndim != 1:
        raise ValueError(f"t and level must be 1-D of one length, got shapes {t.shape} and {level.shape}")
    above = level > base + 1e-9
    edges = np.diff(np.r_[0, above.astype(np.int8), 0])
    rows = []
    for k, (i, j) in enumerate(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)), start=1):
        seg = level[i:j]
        at_high = seg >= high - 1e-9
        entries = int(at_high[0]) + int(np.count_nonzero(at_high[1:] & ~at_high[:-1]))
        complete = bool(j < len(level))
        rows.append(
            {
                "loop": k,
                "start_s": float(t[i]),
                "end_s": float(t[j]) if complete else np.nan,
                "complete": complete,
                "peak_level": float(seg.max()),
                "high_entries": entries,
                "judged": complete or entries > 0,
            }
        )
    columns = ["loop", "start_s", "end_s", "complete", "peak_level", "high_entries", "judged"]
    return pd.DataFrame(rows, columns=columns)


def loop_claims(result: ClosedLoopResult, variant: str = "", figure: str | None = None) -> list:
    """Fig. 11's observation on one run, as :class:`repro.experiments.claims.Claim` rows (``finding``:
    they describe our person model at one setting; the paper's A_th is not stated).

    Discussion A: "the fatigue level only reaches the maximum state in two loops.  Afterward, it
    only gets to the intermediate state in every loop."  Rows, over the judged loops of
    :func:`high_state_entries`: loops reaching the high state among the first two (``== 2``), loops
    after the second reaching it (``== 0``), and how many loops after the second were judged
    (``>= 1``: without one the second row says nothing).  ``variant`` labels the claims (e.g.
    the person model); ``figure`` defaults to the experiment's figure.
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


def run_label(result: ClosedLoopResult) -> str:
    """The run a claim is measured on, as written into its text: experiment, duration, R, A_th, seed
    (two notebooks drawing the same run write the same label, so :func:`collect_claims` sees the
    row twice and refuses it)."""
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


def _targets(result: ClosedLoopResult) -> np.ndarray:
    """The pose each control period is in or moving to (labels ``"A->B"`` count as B)."""
    return np.array([str(p).split("->")[-1] for p in result.control["pose"]], dtype=object)


def _stretches(mask: np.ndarray) -> list:
    """(start, stop) index pairs of the runs of True in ``mask``."""
    edges = np.diff(np.r_[0, np.asarray(mask, dtype=np.int8), 0])
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)))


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


def _rest_into_next_pose(targets, level, t, before: str, after: str) -> float | None:
    """Seconds the level stays at 0.9 after the first change ``before`` -> ``after`` that finds it
    at 0.9; None when no such change happens."""
    change = np.flatnonzero((targets[1:] == after) & (targets[:-1] == before)) + 1
    for i in change:
        if np.isclose(level[i], HIGH_ASSISTANCE):
            left = np.flatnonzero(~np.isclose(level[i:], HIGH_ASSISTANCE))
            if left.size:
                return float(t[i + left[0]] - t[i])
    return None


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


def claims(result: ClosedLoopResult, figure: str | None = None) -> list:
    """Paper 2's quantitative statements checked on one run, as
    :class:`repro.experiments.claims.Claim` rows (``claims_frame`` makes the sidecar panel).

    Every run: the combined force against the goal (``consistency``: it restates the simulated
    person's tracking), the measured robot share against the calculated force (``measured``: the
    physics engine's contact forces against the impedance law), fatigue hysteresis and
    conservative behaviour (``consistency``: the FSM's own logic).  Then the experiment's own
    statements (by ``config.name``): Fig. 8 pose levels, Fig. 9 lift peaks, Fig. 10 pose m and the
    rest carried into the high pose, Fig. 11 fatigue at high m and its loops
    (:func:`loop_claims`).  ``figure`` labels the rows (default: the experiment's figure).
    """
    r = _check(result)
    fig = _figure(r, figure)
    extra = _EXPERIMENT_CLAIMS.get(r.config.name)
    return _common_claims(r, fig) + (extra(r, fig) if extra else [])


def adaptation_configs(
    *,
    quick: bool = False,
    duration_s: float = 360.0,
    quick_duration_s: float = 80.0,
    effort_adaptation: float = 0.6,
    threshold_weight: float = 0.5,
    recovery_rate: float | None = None,
) -> dict:
    """App. Fig. 8: Fig. 11's closed loop (high manipulability pose) for three person models.

    Returns ``{label: ExperimentConfig}``: the unchanging person of the figures; hypothesis (a), a
    person whose effort per newton is scaled by ``effort_adaptation`` after each high-assistance
    episode (:class:`repro.experiments.closed_loop.PersonConfig`); hypothesis (b), A_th of Eq. (10)
    from :func:`repro.experiments.closed_loop.calibrated_threshold` at ``threshold_weight`` between
    the person's activations at 70 % and 90 % of the force.  ``duration_s`` (s) or, with ``quick``,
    ``quick_duration_s``; ``recovery_rate`` is R (None: the experiment's 0.5).
    """
    from repro.experiments.closed_loop import calibrated_threshold  # noqa: PLC0415

    base = figure_config(
        "high_manipulability",
        quick=quick,
        quick_duration_s=quick_duration_s,
        duration_s=duration_s,
        recovery_rate=recovery_rate,
    )
    adapting = base.replace(person=dataclasses.replace(base.person, effort_adaptation=effort_adaptation))
    threshold = calibrated_threshold(base, weight=threshold_weight)
    return {
        f"unchanging person, A_th = {base.activation_threshold:g}": base,
        f"(a) effort x{effort_adaptation:g} after each rest, A_th = {base.activation_threshold:g}": adapting,
        f"(b) A_th = {threshold:.3f}, between the activations at 70 % and 90 % of the force": base.replace(
            activation_threshold=threshold
        ),
    }


def loops_frame(results: dict) -> pd.DataFrame:
    """:func:`high_state_entries` of each run of ``{label: ClosedLoopResult}``, with a ``variant`` column."""
    if not isinstance(results, dict) or not results:
        raise TypeError("results must be a non-empty dict label -> ClosedLoopResult")
    frames = [high_state_entries(r).assign(variant=str(label)) for label, r in results.items()]
    out = pd.concat(frames, ignore_index=True)
    return out[["variant", *[c for c in out.columns if c != "variant"]]]


def loop_verdicts(results: dict) -> pd.DataFrame:
    """Per run of ``{label: ClosedLoopResult}``, the three numbers of :func:`loop_claims` and
    whether the run matches the paper's account of Fig. 11 (all three rows hold).

    Columns: ``variant``, ``high_in_first_two``, ``high_after_second``, ``judged_after_second``,
    ``matches_paper``.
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


def transition_count(result: ClosedLoopResult) -> int:
    """How many times the FSM's target level changed during a run."""
    level = _check(result).control["level"].to_numpy(dtype=float)
    return int(np.count_nonzero(np.diff(level) != 0))


def recovery_transitions_claim(results: dict, figure: str = "Sec. III-E") -> Claim:
    """Sec. III-E, "we selected R = 0.5 since it allowed us to see more transitions": the FSM's
    transitions in the run at R = 0.5 over those at R = 0.1 (``consistency``: Eq. (10)'s recovery
    takes C_F / R, so a faster R shortens every rest and a run of one length holds more loops; it
    could only fail if the person never fatigued, which our person's parameters exclude).

    ``results`` : ``{R: ClosedLoopResult}`` holding R = 0.1 and R = 0.5, runs of one duration.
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
