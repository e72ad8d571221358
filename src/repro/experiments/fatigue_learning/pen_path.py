"""Paper 1, Fig. 10 on one seed: the learned pen path replayed on Baxter, its pokes and obstacle
clearance, the GMR floor, and the figure rows.  The claim over seeds and Fig. 10's claims rows are
:mod:`~repro.experiments.fatigue_learning.seed_sweep`."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro._checks import as_int
from repro._constraints import RATE_HZ, SEED, Boolean, Instance, Options, validate_params
from repro.experiments.fatigue_learning.learning import COMPONENTS
from repro.experiments.selection import BAND, CHANNEL, SCHEMES, WINDOW_S, _session, select_trials
from repro.learning import WeightingComparison, aligned_rmse, compare_weighting, learn_trajectory
from repro.sim.baxter import Baxter
from repro.sim.scene import CIRCLES, poke_errors
from repro.synthetic.demonstrations import Demonstrations, make_demonstrations
from repro.synthetic.semg import BICEPS_CHANNEL
from repro.synthetic.session import TeachingSession

#: Pen penetration (m) into the obstacle tolerated away from the rest place (contact noise).
CONTACT_TOLERANCE_M = 0.001
#: Radius (m) around the rest place (centre of O's top) inside which the pen touching O is the task.
REST_ZONE_M = 0.02


@dataclass(frozen=True)
class SessionClaim:
    """The learning pipeline and its claim on one synthetic teaching session (:func:`session_claim`).

    Attributes
    ----------
    seed : int
        Session seed.
    onset : float
        Onset of fatigue used to select the trials, trials.
    trials : numpy.ndarray
        (6,) selected trial numbers (1-based).
    weights : numpy.ndarray
        (6,) their weights.
    demonstrations : Demonstrations
        The session's :class:`repro.synthetic.demonstrations.Demonstrations`.
    comparison : WeightingComparison
        Weighted against equal weights, joint and pen errors.
    tips : dict
        ``"weighted"``, ``"equal"``, ``"reference"`` -> (n, 3) pen-tip path (m) from Baxter's
        kinematics.
    pokes : pandas.DataFrame
        ``model``, ``circle``, ``distance_m`` (closest approach of the pen tip to the centre of A,
        B, C, from ``repro.sim.scene.poke_errors``), ...
    clearance : pandas.DataFrame
        ``model``, ``arm_min_m`` (smallest signed distance of any link to the obstacle),
        ``pen_min_m`` (of the pen, while the tip is more than :data:`REST_ZONE_M` from the rest
        place), ``rest_penetration_m`` (deepest pen penetration into O's top at the rest place,
        where the pen starts and ends by design: contact, not a collision) and ``hits_obstacle``
        (``arm_min_m < 0`` or ``pen_min_m < -CONTACT_TOLERANCE_M``).

    Examples
    --------
    >>> claim = session_claim(0, fs=25.0, check_obstacle=False, selected_only=True)  # doctest: +SKIP
    >>> claim.trials.tolist(), sorted(claim.tips)  # doctest: +SKIP
    ([1, 8, 15, 16, 23, 30], ['equal', 'reference', 'weighted'])
    >>> import dataclasses
    >>> [f.name for f in dataclasses.fields(SessionClaim)][:4]
    ['seed', 'onset', 'trials', 'weights']
    """

    seed: int
    onset: float
    trials: np.ndarray
    weights: np.ndarray
    demonstrations: Demonstrations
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


_CLEARANCE_COLUMNS = ["model", "arm_min_m", "pen_min_m", "rest_penetration_m", "hits_obstacle"]


def _clearance(robot: Baxter, comparison: WeightingComparison, tips: dict, rest) -> pd.DataFrame:
    """Obstacle clearance of both learned trajectories (see :class:`SessionClaim`)."""
    rows = []
    for name in ("weighted", "equal"):
        cl = robot.obstacle_clearance(getattr(comparison, name).joints)
        at_rest = np.linalg.norm(tips[name] - rest, axis=1) < REST_ZONE_M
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
    return pd.DataFrame(rows, columns=_CLEARANCE_COLUMNS)


@validate_params(
    {
        "seed": SEED,
        "fs": RATE_HZ,
        "scheme": Options(SCHEMES),
        "demonstrations": [Instance(Demonstrations), None],
        "check_obstacle": Boolean(),
        "onset_from": Options(("semg", "truth")),
        "channel": CHANNEL,
        "band": BAND,
        "window_s": WINDOW_S,
        "session": [Instance(TeachingSession), None],
        "selected_only": Boolean(),
    }
)
def session_claim(
    seed: int = 0,
    *,
    fs: float = 50.0,
    scheme: str = "paper",
    demonstrations=None,
    check_obstacle: bool = True,
    onset_from: str = "semg",
    channel: int = BICEPS_CHANNEL,
    band: str = "low",
    window_s: float = 2.0,
    session: TeachingSession | None = None,
    selected_only: bool = False,
    **learn_kwargs,
) -> SessionClaim:
    """Run the pipeline on synthetic session ``seed`` and measure the paper's claim (Sec. 5.3).

    Trials are selected around the onset of fatigue by
    :func:`repro.experiments.selection.select_trials` (three before, three after, spread evenly);
    by default the onset is estimated from the session's synthetic sEMG as in paper 1 (AIE of
    band [0, 10) Hz on the biceps channel, 2 s windows, cubic inflection).

    Parameters
    ----------
    seed : int, default 0
        Session seed (:func:`repro.synthetic.session.make_session`).
    fs : float, default 50.0
        Joint-recording rate of the demonstrations, Hz.
    scheme : {"paper", "factor", "equal"}, default "paper"
        Weights of the six trials (as for ``select_trials``).
    demonstrations : Demonstrations, optional
        Already generated demonstrations of this session (skips generation).
    check_obstacle : bool, default True
        Also query the obstacle clearance along both learned trajectories.
    onset_from : {"semg", "truth"}, default "semg"
        Where the onset comes from (as for ``select_trials``).
    channel : int, default 1
        0-based sEMG channel of the onset.
    band : str or int, default "low"
        Subband of the onset's AIE.
    window_s : float, default 2.0
        Feature window of the onset, s.
    session : TeachingSession, optional
        Replaces ``make_session(seed)`` (e.g. a session of another fatigue severity).
    selected_only : bool, default False
        Generate only the six selected trials (each the same as in the full session), all the
        pipeline uses; ``demonstrations`` of the result then holds those six, in the order of
        ``trials``.  Ignored when ``demonstrations`` is given.
    **learn_kwargs
        Passed to :func:`repro.learning.learn_trajectory` (e.g. ``n_components``).

    Returns
    -------
    SessionClaim

    Examples
    --------
    >>> claim = session_claim(0, fs=25.0, check_obstacle=False, selected_only=True)  # doctest: +SKIP
    >>> float(claim.comparison.ratio_pen) > 0  # doctest: +SKIP
    True
    >>> from repro.experiments.selection import select_trials
    >>> from repro.synthetic.session import make_session
    >>> select_trials(make_session(0), onset_from="truth").trials.tolist()   # the six it learns from
    [1, 8, 15, 16, 23, 30]
    """
    session = _session(seed, session)
    selection = select_trials(
        session, onset_from=onset_from, scheme=scheme, channel=channel, band=band, window_s=window_s
    )
    trials = selection.trials.astype(int)
    demos, chosen = _claim_demonstrations(session, trials, fs, demonstrations, bool(selected_only))
    scene = demos.scene if check_obstacle else None
    with Baxter(pen_offset=demos.pen_offset, scene=scene) as robot:
        comparison = compare_weighting(
            chosen,
            selection.weights,
            demos.fs,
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
        if check_obstacle:
            clearance = _clearance(robot, comparison, tips, demos.scene.rest_position)
        else:
            clearance = pd.DataFrame([], columns=_CLEARANCE_COLUMNS)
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


def _claim_demonstrations(session, trials, fs, demonstrations, selected_only) -> tuple:
    """The demonstrations of :func:`session_claim` and the joints of its selected ``trials``."""
    if demonstrations is None and selected_only:
        demos = make_demonstrations(session, fs=fs, trials=trials)
        return demos, list(demos.joints)
    demos = make_demonstrations(session, fs=fs) if demonstrations is None else demonstrations
    if not isinstance(demos, Demonstrations):
        raise TypeError(f"demonstrations must be a Demonstrations, got {type(demos).__name__}")
    return demos, [demos.joints[t - 1] for t in trials]


@validate_params({"seed": SEED})
def claim_summary(seed: int, **kwargs) -> dict:
    """:meth:`SessionClaim.summary` of :func:`session_claim` for one seed (one sweep point).

    Only the six selected trials are generated (``selected_only``, the default here): the summary
    is the same as from the full session.

    Parameters
    ----------
    seed : int
        Session seed.
    **kwargs
        Passed to :func:`session_claim`.

    Returns
    -------
    dict
        The :data:`SWEEP_COLUMNS` values of the seed.

    Examples
    --------
    >>> row = claim_summary(3, fs=25.0, check_obstacle=False)  # doctest: +SKIP
    >>> row["seed"]  # doctest: +SKIP
    3
    >>> from repro.experiments.fatigue_learning import SWEEP_COLUMNS
    >>> SWEEP_COLUMNS[-3:]   # what each seed's summary row holds, among others
    ['pen_rmse_equal_m', 'ratio_pen', 'worst_poke_weighted_m']
    """
    kwargs.setdefault("selected_only", True)
    return session_claim(seed, **kwargs).summary()


@functools.cache
def _example_claim() -> SessionClaim:
    """:func:`session_claim` of seed 0, its six trials only, no obstacle query (about 2 s, once
    per process) for the parameter test."""
    return session_claim(selected_only=True, check_obstacle=False)


#: The claim of Fig. 10 as a parameter.
CLAIM = Instance(SessionClaim, example=_example_claim)


@validate_params({"claim": CLAIM, "n_components": COMPONENTS, "more_components": [COMPONENTS, None]})
def gmr_floor(
    claim: SessionClaim, *, n_components: int = 16, more_components: int | None = None
) -> pd.DataFrame:
    """Why the pen-path ratio is close to 1 (Fig. 10): the errors that bound it.

    The error (joint, rad; pen, m) of the pipeline learned from six copies of the *clean*
    reference (the GMR-K floor), of the plain weighted and equal averages of the aligned trials
    (no model), and optionally of the claim repeated with ``more_components`` Gaussians (weighted
    and equal).

    Parameters
    ----------
    claim : SessionClaim
        As :func:`session_claim` returns.
    n_components : int, default 16
        The GMM's K of the floor.
    more_components : int, optional
        Also repeat the claim with this K.

    Returns
    -------
    pandas.DataFrame
        One row per model with its joint (rad) and pen (m) errors.

    Examples
    --------
    >>> claim = session_claim(0, fs=25.0, check_obstacle=False, selected_only=True)  # doctest: +SKIP
    >>> gmr_floor(claim).shape[0] >= 3  # doctest: +SKIP
    True
    >>> from repro.experiments.weighting import KS
    >>> KS   # App. 2 measures the floor per K on the grid
    (8, 16, 32, 64)
    """
    n_components = as_int(n_components, "n_components", minimum=1)
    demos = claim.demonstrations
    ref, ref_tip = demos.reference_joints, demos.reference_tip
    floor = learn_trajectory([ref] * 6, np.ones(6), demos.fs, n_components=n_components)
    rows = []
    with Baxter(pen_offset=demos.pen_offset) as robot:
        rows.append(
            dict(
                what=f"GMR-{n_components} floor (learned from 6 x clean reference)",
                joint_rmse_rad=aligned_rmse(floor.joints, ref),
                pen_rmse_m=aligned_rmse(robot.tip_path(floor.joints), ref_tip),
            )
        )
        for name, learned in (("weighted", claim.comparison.weighted), ("equal", claim.comparison.equal)):
            w = learned.weights / learned.weights.sum()
            avg = np.einsum("i,inj->nj", w, learned.aligned)
            rows.append(
                dict(
                    what=f"plain {name} average of the aligned trials (no model)",
                    joint_rmse_rad=aligned_rmse(avg, ref),
                    pen_rmse_m=aligned_rmse(robot.tip_path(avg), ref_tip),
                )
            )
    if more_components is not None:
        k = as_int(more_components, "more_components", minimum=1)
        more = claim_summary(claim.seed, fs=demos.fs, n_components=k, check_obstacle=False)
        for name in ("weighted", "equal"):
            rows.append(
                dict(
                    what=f"{k} components: {name}",
                    joint_rmse_rad=more[f"joint_rmse_{name}_rad"],
                    pen_rmse_m=more[f"pen_rmse_{name}_m"],
                )
            )
    return pd.DataFrame(rows)


@validate_params({"claim": CLAIM})
def pen_path_figure_data(claim: SessionClaim) -> pd.DataFrame:
    """Fig. 10's rows: the pen tip of every model per sample (m) and the centres of A, B, C.

    Parameters
    ----------
    claim : SessionClaim
        As :func:`session_claim` returns.

    Returns
    -------
    pandas.DataFrame
        Long format, one row per model and sample (and one per circle centre).

    Examples
    --------
    >>> claim = session_claim(0, fs=25.0, check_obstacle=False, selected_only=True)  # doctest: +SKIP
    >>> len(pen_path_figure_data(claim)) > 0  # doctest: +SKIP
    True
    >>> from repro.experiments.fatigue_learning import REST_ZONE_M, CONTACT_TOLERANCE_M
    >>> REST_ZONE_M, CONTACT_TOLERANCE_M   # m: where touching O is the task; contact noise
    (0.02, 0.001)
    """
    scene = claim.demonstrations.scene
    frames = [
        pd.DataFrame(
            {
                "model": name,
                "sample": np.arange(len(tip)),
                "x_m": tip[:, 0],
                "y_m": tip[:, 1],
                "z_m": tip[:, 2],
            }
        )
        for name, tip in claim.tips.items()
    ]
    centres = np.array([scene.circle_centers[c] for c in CIRCLES])
    frames.append(
        pd.DataFrame(
            {
                "model": [f"circle_{c}" for c in CIRCLES],
                "sample": 0,
                "x_m": centres[:, 0],
                "y_m": centres[:, 1],
                "z_m": centres[:, 2],
            }
        )
    )
    return pd.concat(frames, ignore_index=True)
