"""Paper 1's robot learning pipeline (Sec. 4-5.3, Figs. 7-10) and the measurement of its claim.

Pipeline (:func:`learn_trajectory`), for demonstrations given as plain arrays:

1. DTW-align the selected demonstrations (all joints share one warping) onto the time base of a
   reference demonstration (default: the one with the largest weight, i.e. the least fatigued);
2. per joint, forcing-term targets ``{s, f}`` of the DMP, Eq. (2)-(3), for every aligned
   demonstration, with one start, goal and safe amplitude per joint (weighted means; the task
   returns to its start, see :mod:`repro.dmp`);
3. per joint, a :class:`repro.mixture.WeightedGMM` (K = 16, time-slice initialisation) on the
   ``{s, f}`` samples, each sample weighted by its demonstration's fatigue factor, Eq. (6)-(10);
4. GMR ``f(s)`` (Eq. 11-13) and a DMP rollout of every joint over the reference duration.

The claim (:func:`compare_weighting`): the same pipeline with the fatigue weights and with equal
weights, each compared with the clean (unfatigued) reference trajectory that the synthetic session
knows; the error is the RMSE after DTW-aligning the reproduction onto the reference's time base
(shape error, with the timing of the reference), in joint space (rad) and -- through the Baxter
forward kinematics -- along the pen path (m).  :func:`session_claim` runs it on a synthetic session.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.signal import butter, sosfiltfilt

from repro._checks import as_float_array, as_int, as_positive_float
from repro.align import Alignment, DTWResult, align_demonstrations, dtw, warp_to_reference
from repro.dmp import DMP
from repro.fatigue.onset import PAPER_WEIGHTS
from repro.mixture import WeightedGMM, gmr

__all__ = [
    "PAPER_WEIGHTS",
    "LearnedTrajectory",
    "learn_trajectory",
    "aligned_rmse",
    "aligned_errors",
    "WeightingComparison",
    "compare_weighting",
    "SessionClaim",
    "select_trials",
    "session_claim",
    "claim_over_seeds",
    "CONTACT_TOLERANCE_M",
    "REST_ZONE_M",
]


@dataclass(frozen=True)
class LearnedTrajectory:
    """Result of :func:`learn_trajectory`.

    Attributes
    ----------
    t : (n,) time of the reproduction, s (the reference demonstration's duration).
    joints : (n, d) learned joint angles (DMP rollout driven by the GMR forcing term), rad.
    alignment : the DTW alignment of the demonstrations onto the reference time base.
    weights : (n_demos,) the weights used.
    s : (n,) canonical phase on the reference time base.
    forcing_targets : (n_demos, n, d) ``f`` targets of every aligned demonstration and joint.
    forcing : (n, d) GMR estimate of ``f(s)`` (Eq. 13) used in the rollout.
    models : one fitted :class:`WeightedGMM` per joint.
    theta0, goal, amplitude : (d,) DMP start, goal and forcing scale per joint.
    dt : sampling interval, s.    dmp : the :class:`DMP` (gains) used.
    """

    t: np.ndarray
    joints: np.ndarray
    alignment: Alignment
    weights: np.ndarray
    s: np.ndarray
    forcing_targets: np.ndarray
    forcing: np.ndarray
    models: tuple
    theta0: np.ndarray
    goal: np.ndarray
    amplitude: np.ndarray
    dt: float
    dmp: DMP

    @property
    def aligned(self) -> np.ndarray:
        """(n_demos, n, d) demonstrations on the reference time base."""
        return self.alignment.aligned


def _check_demos(demonstrations):
    if isinstance(demonstrations, np.ndarray) and demonstrations.ndim == 3:
        demonstrations = list(demonstrations)
    if not isinstance(demonstrations, (list, tuple)) or len(demonstrations) == 0:
        raise ValueError("demonstrations must be a non-empty sequence of (samples, joints) arrays")
    demos = [
        as_float_array(d, f"demonstrations[{i}]", ndim=2, min_samples=3) for i, d in enumerate(demonstrations)
    ]
    for i, d in enumerate(demos):
        if d.shape[1] != demos[0].shape[1]:
            raise ValueError(
                f"demonstrations[{i}] has {d.shape[1]} joints, demonstrations[0] has {demos[0].shape[1]}"
            )
    return demos


def _check_weights(weights, n: int) -> np.ndarray:
    w = as_float_array(weights, "weights", ndim=1)
    if w.size != n:
        raise ValueError(f"weights has {w.size} entries for {n} demonstrations")
    if np.any(w < 0):
        raise ValueError("weights must be >= 0")
    if not w.sum() > 0:
        raise ValueError("weights must not be all zero")
    return w


def _lowpass(sos, x: np.ndarray) -> np.ndarray:
    """Zero-phase low-pass along time; the ends are padded with the end values (the task starts
    and ends at rest), so the start and goal are kept."""
    pad = min(3 * 50, 4 * x.shape[0])
    padded = np.concatenate([np.repeat(x[:1], pad, axis=0), x, np.repeat(x[-1:], pad, axis=0)])
    return sosfiltfilt(sos, padded, axis=0)[pad : pad + x.shape[0]]


def learn_trajectory(
    demonstrations,
    weights,
    dt: float,
    *,
    reference: int | None = None,
    n_components: int = 16,
    dmp: DMP | None = None,
    train_stride: int | None = None,
    window: int | None = None,
    max_iter: int = 300,
    tol: float = 1e-5,
    reg_covar: float = 1e-6,
    lowpass_hz: float | None = 3.0,
    align: bool = True,
) -> LearnedTrajectory:
    """Learn one trajectory from weighted demonstrations: DTW -> DMP targets -> W-GMM -> GMR -> DMP.

    Parameters
    ----------
    demonstrations : sequence of (n_i, d) joint-angle arrays (rad), sampled every ``dt`` s.
    weights : (n_demos,) fatigue factors (>= 0, not all zero), e.g. :data:`PAPER_WEIGHTS`.
    dt : sampling interval, s.
    reference : index of the demonstration whose time base is used (default: largest weight).
    n_components : Gaussian components per joint (paper 1: 16).
    dmp : gains of the DMP (default ``DMP(k=1e4, alpha_s=1)``, critically damped: a stiff spring
        keeps the forcing term close to a scaled copy of the angle, which 16 Gaussians can follow;
        with k = 100 it is dominated by the acceleration and the reproduction error is ~5x larger).
    train_stride : use every ``train_stride``-th aligned sample to fit the mixtures (default: about
        400 samples per demonstration); the rollout keeps the full rate.
    window : Sakoe-Chiba half-width for the DTW (``None``: exact).
    max_iter, tol, reg_covar : passed to :class:`WeightedGMM`.
    lowpass_hz : cut-off (Hz) of a zero-phase 4th-order Butterworth low-pass applied to every
        demonstration before the DTW and again to the aligned ones (DTW's repeated samples make
        steps), because the forcing targets are second derivatives and tremor (8-12 Hz) would
        dominate them; ``None`` disables it.
    align : DTW-align the demonstrations (the paper's step); ``False`` uses them as they are
        (they must then have equal lengths) -- DTW also absorbs amplitude offsets by warping,
        which a test of the weighting on offset copies must avoid.
    """
    demos = _check_demos(demonstrations)
    w = _check_weights(weights, len(demos))
    dt = as_positive_float(dt, "dt")
    n_components = as_int(n_components, "n_components", minimum=1)
    dmp = DMP(k=1e4, alpha_s=1.0) if dmp is None else dmp
    if not isinstance(dmp, DMP):
        raise TypeError(f"dmp must be a repro.dmp.DMP, got {type(dmp).__name__}")
    reference = int(np.argmax(w)) if reference is None else as_int(reference, "reference", minimum=0)
    if lowpass_hz is not None:
        lowpass_hz = as_positive_float(lowpass_hz, "lowpass_hz")
        if lowpass_hz >= 0.5 / dt:
            raise ValueError(
                f"lowpass_hz={lowpass_hz:g} Hz must be below the Nyquist frequency {0.5 / dt:g} Hz"
            )
        sos = butter(4, lowpass_hz, btype="low", fs=1.0 / dt, output="sos")
        demos = [_lowpass(sos, x) for x in demos]
    if align:
        alignment = align_demonstrations(demos, reference=reference, window=window)
    else:
        if len({x.shape[0] for x in demos}) != 1:
            raise ValueError("align=False needs demonstrations of equal length")
        if reference >= len(demos):
            raise ValueError(f"reference must be < {len(demos)}, got {reference}")
        ident = np.column_stack([np.arange(demos[0].shape[0])] * 2)
        results = tuple(
            DTWResult(
                distance=float(np.sqrt(np.sum((x - demos[reference]) ** 2))),
                path=ident,
                window=None,
                touches_band=False,
            )
            for x in demos
        )
        alignment = Alignment(aligned=np.stack(demos), reference=reference, results=results)
    aligned = alignment.aligned  # (m, n, d)
    if lowpass_hz is not None:
        aligned = np.stack([_lowpass(sos, x) for x in aligned])
        alignment = Alignment(aligned=aligned, reference=alignment.reference, results=alignment.results)
    m, n, d = aligned.shape
    if train_stride is None:
        train_stride = max(1, n // 400)
    train_stride = as_int(train_stride, "train_stride", minimum=1)
    keep = np.arange(0, n, train_stride)
    if keep.size * np.count_nonzero(w) < n_components:
        raise ValueError(
            f"{keep.size} training samples per demonstration are fewer than n_components={n_components}"
        )
    wn = w / w.sum()
    theta0 = wn @ aligned[:, 0, :]
    goal = wn @ aligned[:, -1, :]
    mean_curve = np.einsum("i,inj->nj", wn, aligned)
    amplitude = np.array([dmp.amplitude_for(mean_curve[:, j], theta0[j], goal[j]) for j in range(d)])
    targets = np.empty((m, n, d))
    s = None
    for j in range(d):
        for i in range(m):
            tg = dmp.forcing_targets(
                aligned[i, :, j], dt, theta0=theta0[j], goal=goal[j], amplitude=amplitude[j]
            )
            targets[i, :, j] = tg.f
            s = tg.s
    tau = (n - 1) * dt
    sample_weight = np.repeat(w, keep.size)
    models, forcing, joints = [], np.empty((n, d)), np.empty((n, d))
    for j in range(d):
        X = np.column_stack([np.tile(s[keep], m), targets[:, keep, j].reshape(-1)])
        model = WeightedGMM(
            n_components, reg_covar=reg_covar, max_iter=max_iter, tol=tol, init="quantile"
        ).fit(X, sample_weight=sample_weight)
        forcing[:, j] = gmr(model, s, [0], [1])[0][:, 0]
        roll = dmp.rollout(
            forcing[:, j], theta0=theta0[j], goal=goal[j], tau=tau, dt=dt, amplitude=amplitude[j], n_steps=n
        )
        joints[:, j] = roll.theta
        models.append(model)
    return LearnedTrajectory(
        t=np.arange(n) * dt,
        joints=joints,
        alignment=alignment,
        weights=w,
        s=s,
        forcing_targets=targets,
        forcing=forcing,
        models=tuple(models),
        theta0=theta0,
        goal=goal,
        amplitude=amplitude,
        dt=dt,
        dmp=dmp,
    )


def aligned_errors(trajectory, reference) -> np.ndarray:
    """Per-channel RMSE of ``trajectory`` to ``reference`` after one multivariate DTW onto the
    reference's time base (all channels share the warping, as in :func:`aligned_rmse`).

    Both (n, d); returns (d,), with ``sqrt(sum(aligned_errors**2)) == aligned_rmse``.
    """
    x = as_float_array(trajectory, "trajectory", ndim=(1, 2), min_samples=2)
    r = as_float_array(reference, "reference", ndim=(1, 2), min_samples=2)
    x = x[:, None] if x.ndim == 1 else x
    r = r[:, None] if r.ndim == 1 else r
    if x.shape[1] != r.shape[1]:
        raise ValueError(f"trajectory has {x.shape[1]} channels, reference {r.shape[1]}")
    res = dtw(r, x)
    warped = warp_to_reference(x, res.path, r.shape[0])
    return np.sqrt(np.mean((warped - r) ** 2, axis=0))


def aligned_rmse(trajectory, reference) -> float:
    """RMSE of ``trajectory`` to ``reference`` after DTW-aligning it onto the reference's time base.

    Both (n, d) (or (n,)); the error is ``sqrt(mean_i ||x_aligned(i) - r(i)||^2)`` over the
    reference's samples, i.e. the Euclidean error per sample (over all d channels), root-mean-squared.
    """
    return float(np.sqrt(np.sum(aligned_errors(trajectory, reference) ** 2)))


@dataclass(frozen=True)
class WeightingComparison:
    """The claim on one set of demonstrations: fatigue-weighted vs equally weighted learning.

    ``weighted`` and ``equal`` are the two :class:`LearnedTrajectory`; ``errors`` a DataFrame with
    one row per model (``model``: "weighted"/"equal") and columns ``joint_rmse_rad`` and (when a
    forward-kinematics function was given) ``pen_rmse_m``; ``ratio_joint`` and ``ratio_pen`` are
    weighted / equal (``< 1``: the weights help; ``ratio_pen`` is NaN without kinematics).
    """

    weighted: LearnedTrajectory
    equal: LearnedTrajectory
    errors: pd.DataFrame
    ratio_joint: float
    ratio_pen: float


def compare_weighting(
    demonstrations, weights, dt: float, clean_reference, *, tip_path=None, **learn_kwargs
) -> WeightingComparison:
    """Learn with ``weights`` and with equal weights, and measure both against ``clean_reference``.

    Parameters
    ----------
    demonstrations, weights, dt : as for :func:`learn_trajectory`.
    clean_reference : (n_ref, d) the desirable (unfatigued) joint trajectory, rad.
    tip_path : optional callable mapping (n, d) joints to an (n, 3) pen-tip path (m), e.g.
        ``repro.sim.baxter.Baxter.tip_path``; adds the pen-path RMSE.
    learn_kwargs : passed to :func:`learn_trajectory` (both runs use the same reference
        demonstration: the one with the largest fatigue weight).
    """
    demos = _check_demos(demonstrations)
    w = _check_weights(weights, len(demos))
    clean = as_float_array(clean_reference, "clean_reference", ndim=2, min_samples=3)
    if clean.shape[1] != demos[0].shape[1]:
        raise ValueError(
            f"clean_reference has {clean.shape[1]} joints, the demonstrations {demos[0].shape[1]}"
        )
    learn_kwargs.setdefault("reference", int(np.argmax(w)))
    weighted = learn_trajectory(demos, w, dt, **learn_kwargs)
    equal = learn_trajectory(demos, np.ones(len(demos)), dt, **learn_kwargs)
    rows = []
    clean_tip = tip_path(clean) if tip_path is not None else None
    for name, learned in (("weighted", weighted), ("equal", equal)):
        row = {"model": name, "joint_rmse_rad": aligned_rmse(learned.joints, clean)}
        if tip_path is not None:
            row["pen_rmse_m"] = aligned_rmse(tip_path(learned.joints), clean_tip)
        rows.append(row)
    errors = pd.DataFrame(rows)
    ratio_joint = float(errors.joint_rmse_rad[0] / errors.joint_rmse_rad[1])
    ratio_pen = float(errors.pen_rmse_m[0] / errors.pen_rmse_m[1]) if tip_path is not None else float("nan")
    return WeightingComparison(
        weighted=weighted, equal=equal, errors=errors, ratio_joint=ratio_joint, ratio_pen=ratio_pen
    )


@dataclass(frozen=True)
class SessionClaim:
    """The learning pipeline and its claim on one synthetic teaching session (:func:`session_claim`).

    Attributes
    ----------
    seed : session seed.    onset : onset of fatigue used to select the trials (trials).
    trials : (6,) selected trial numbers (1-based).    weights : (6,) their weights.
    demonstrations : the session's :class:`repro.synthetic.demonstrations.Demonstrations`.
    comparison : :class:`WeightingComparison` (weighted vs equal weights, joint and pen errors).
    tips : dict "weighted", "equal", "reference" -> (n, 3) pen-tip path (m) from Baxter's kinematics.
    pokes : DataFrame ``model``, ``circle``, ``distance_m`` (closest approach of the pen tip to
        the centre of A, B, C, from ``repro.sim.scene.poke_errors``), ...
    clearance : DataFrame ``model``, ``arm_min_m`` (smallest signed distance of any link to the
        obstacle), ``pen_min_m`` (of the pen, while the tip is more than :data:`REST_ZONE_M` from the
        rest place), ``rest_penetration_m`` (deepest pen penetration into O's top at the rest place,
        where the pen starts and ends by design: contact, not a collision) and ``hits_obstacle``
        (``arm_min_m < 0`` or ``pen_min_m < -CONTACT_TOLERANCE_M``).
    """

    seed: int
    onset: float
    trials: np.ndarray
    weights: np.ndarray
    demonstrations: object
    comparison: WeightingComparison
    tips: dict
    pokes: pd.DataFrame
    clearance: pd.DataFrame

    def summary(self) -> dict:
        """One row of numbers: errors, ratios, worst poke, obstacle clearance of the weighted model."""
        e = self.comparison.errors.set_index("model")
        p = self.pokes.groupby("model").distance_m.max()
        cl = self.clearance.set_index("model")
        return dict(
            seed=self.seed,
            onset=self.onset,
            joint_rmse_weighted_rad=e.joint_rmse_rad["weighted"],
            joint_rmse_equal_rad=e.joint_rmse_rad["equal"],
            pen_rmse_weighted_m=e.pen_rmse_m["weighted"],
            pen_rmse_equal_m=e.pen_rmse_m["equal"],
            ratio_joint=self.comparison.ratio_joint,
            ratio_pen=self.comparison.ratio_pen,
            worst_poke_weighted_m=p.get("weighted", np.nan),
            worst_poke_equal_m=p.get("equal", np.nan),
            pen_clearance_weighted_m=cl.pen_min_m.get("weighted", np.nan),
            rest_penetration_weighted_m=cl.rest_penetration_m.get("weighted", np.nan),
            arm_clearance_weighted_m=cl.arm_min_m.get("weighted", np.nan),
            hits_obstacle_weighted=bool(cl.hits_obstacle.get("weighted", False)),
        )


#: Pen penetration (m) into the obstacle tolerated away from the rest place (contact noise).
CONTACT_TOLERANCE_M = 0.001
#: Radius (m) around the rest place (centre of O's top) inside which the pen touching O is the task.
REST_ZONE_M = 0.02


def select_trials(session, *, onset_from: str = "semg", weights="paper"):
    """The onset of fatigue of a teaching session and its six weighted trials (paper 1, Sec. 5.3).

    Parameters
    ----------
    session : a :class:`repro.synthetic.session.TeachingSession`.
    onset_from : "semg" -- the paper's chain on the session's synthetic sEMG
        (:func:`repro.synthetic.semg.semg_session`): AIE of band [0, 10) Hz on the biceps channel
        in 2 s windows, a cubic over the trials, its inflection; "truth" -- the cubic fitted to the
        session's latent fatigue (what the sEMG estimates).
    weights : "paper" (0.9, 0.8, 0.7, 0.4, 0.3, 0.2) or "factors" (fatigue factors mapped from the
        fitted cubic, see :func:`repro.fatigue.trial_weights`).

    Returns
    -------
    :class:`repro.fatigue.onset.TrialWeights` (``.trials``, ``.weights``, ``.onset``).
    """
    from repro.fatigue.onset import fatigue_onset, feature_by_trial, trial_weights  # noqa: PLC0415
    from repro.synthetic.semg import BICEPS_CHANNEL, semg_session  # noqa: PLC0415

    if weights not in ("paper", "factors"):
        raise ValueError(f"weights must be 'paper' or 'factors', got {weights!r}")
    if onset_from == "semg":
        semg = semg_session(session)
        feature = feature_by_trial(semg.recordings, semg.fs, channel=BICEPS_CHANNEL)
        onset = fatigue_onset(feature.trial, feature.value)
    elif onset_from == "truth":
        onset = fatigue_onset(session.trials, session.fatigue)
    else:
        raise ValueError(f"onset_from must be 'semg' or 'truth', got {onset_from!r}")
    return trial_weights(onset, preset="paper" if weights == "paper" else None)


def session_claim(
    seed: int = 0,
    *,
    rate_hz: float = 50.0,
    weights="paper",
    demonstrations=None,
    check_obstacle: bool = True,
    onset_from: str = "semg",
    **learn_kwargs,
) -> SessionClaim:
    """Run the pipeline on synthetic session ``seed`` and measure the paper's claim.

    Trials are selected around the onset of fatigue by :func:`select_trials` (three before, three
    after, spread evenly); by default the onset is estimated from the session's synthetic sEMG as
    in paper 1 (AIE of band [0, 10) Hz on the biceps channel, 2 s windows, cubic inflection).

    Parameters
    ----------
    seed : session seed (``repro.synthetic.session.make_session``).
    rate_hz : joint-recording rate of the demonstrations, Hz.
    weights : "paper" (0.9, 0.8, 0.7, 0.4, 0.3, 0.2) or "factors" (the fatigue factors computed
        from the cubic by ``trial_weights``).
    demonstrations : an already generated ``Demonstrations`` of this session (skips generation).
    check_obstacle : also query the obstacle clearance along both learned trajectories.
    onset_from : "semg" (estimated from the synthetic sEMG, the paper's chain) or "truth" (the
        cubic fitted to the session's latent fatigue).
    learn_kwargs : passed to :func:`learn_trajectory`.
    """
    from repro.sim.baxter import Baxter  # noqa: PLC0415
    from repro.sim.scene import poke_errors  # noqa: PLC0415
    from repro.synthetic.demonstrations import make_demonstrations  # noqa: PLC0415
    from repro.synthetic.session import make_session  # noqa: PLC0415

    session = make_session(as_int(seed, "seed", minimum=0))
    selection = select_trials(session, onset_from=onset_from, weights=weights)
    demos = make_demonstrations(session, rate_hz=rate_hz) if demonstrations is None else demonstrations
    trials = selection.trials.astype(int)
    chosen = [demos.joints[t - 1] for t in trials]
    with Baxter(pen_offset=demos.pen_offset, scene=demos.scene if check_obstacle else None) as robot:
        comparison = compare_weighting(
            chosen,
            selection.weights,
            1.0 / demos.rate_hz,
            demos.reference_joints,
            tip_path=robot.tip_path,
            **learn_kwargs,
        )
        tips = {
            "weighted": robot.replay(comparison.weighted.joints),
            "equal": robot.replay(comparison.equal.joints),
            "reference": demos.reference_tip,
        }
        pokes = pd.concat(
            [poke_errors(tips[m], demos.scene).assign(model=m) for m in tips], ignore_index=True
        )
        rows = []
        if check_obstacle:
            for name in ("weighted", "equal"):
                cl = robot.obstacle_clearance(getattr(comparison, name).joints)
                at_rest = np.linalg.norm(tips[name] - demos.scene.rest_position, axis=1) < REST_ZONE_M
                pen_away = float(cl.pen_m[~at_rest].min()) if np.any(~at_rest) else np.inf
                rest_pen = float(max(0.0, -cl.pen_m[at_rest].min())) if np.any(at_rest) else 0.0
                rows.append(
                    dict(
                        model=name,
                        arm_min_m=float(cl.arm_m.min()),
                        pen_min_m=pen_away,
                        rest_penetration_m=rest_pen,
                        hits_obstacle=bool(cl.arm_m.min() < 0 or pen_away < -CONTACT_TOLERANCE_M),
                    )
                )
        clearance = pd.DataFrame(
            rows, columns=["model", "arm_min_m", "pen_min_m", "rest_penetration_m", "hits_obstacle"]
        )
    return SessionClaim(
        seed=session.seed,
        onset=float(selection.onset),
        trials=trials,
        weights=np.asarray(selection.weights, dtype=float),
        demonstrations=demos,
        comparison=comparison,
        tips=tips,
        pokes=pokes[["model", *pokes.columns[:-1]]],
        clearance=clearance,
    )


def claim_over_seeds(seeds, **kwargs) -> pd.DataFrame:
    """:func:`session_claim` on every seed; one :meth:`SessionClaim.summary` row per seed."""
    seeds = [as_int(s, "seeds", minimum=0) for s in seeds]
    if not seeds:
        raise ValueError("seeds must not be empty")
    return pd.DataFrame([session_claim(s, **kwargs).summary() for s in seeds])
