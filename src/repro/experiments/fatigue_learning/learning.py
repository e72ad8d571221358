"""Paper 1, Figs. 8-9: a synthetic session learned with its selected trials' weights and with equal
weights (DTW, W-GMM/GMR, DMP), the learned joints against the clean reference (Fig. 9's rows), and
their claims rows.  Fig. 7's DTW example is :mod:`~repro.experiments.fatigue_learning.dtw`, Fig. 8's
W-GMM is :mod:`~repro.experiments.fatigue_learning.wgmm`."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import check_sampling_rate
from repro._constraints import RATE_HZ, SEED, Boolean, Instance, Interval, Options, validate_params
from repro.align import dtw, warp_to_reference
from repro.experiments.fatigue_learning._common import _BUILT_IN, _GOAL_SEED, _claim
from repro.experiments.selection import BAND, CHANNEL, SCHEMES, WINDOW_S, _flag, _session, select_trials
from repro.fatigue.onset import TrialWeights
from repro.learning import LearnedTrajectory, aligned_errors, aligned_rmse, learn_trajectory
from repro.sim.baxter import PAPER_JOINT_NAMES
from repro.synthetic.demonstrations import Demonstrations, make_demonstrations
from repro.synthetic.semg import BICEPS_CHANNEL
from repro.synthetic.session import TeachingSession


@dataclass(frozen=True)
class SessionLearning:
    """One synthetic session learned with its selected trials' weights and with equal weights.

    Attributes
    ----------
    session : TeachingSession
        The teaching session.
    demonstrations : Demonstrations
        Its demonstrations.
    selection : TrialWeights
        :func:`repro.experiments.selection.select_trials` of the session.
    trials : numpy.ndarray
        (6,) selected trial numbers (1-based).
    weighted, equal : LearnedTrajectory
        :class:`repro.learning.LearnedTrajectory` with the scheme's and with equal weights (same
        reference demonstration).
    clean_on_learned : numpy.ndarray
        (n, 7) the clean reference joints (rad) DTW-warped onto the learned clock.

    Examples
    --------
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> learning.trials.tolist(), learning.weighted.joints.shape[1]  # doctest: +SKIP
    ([1, 8, 15, 16, 23, 30], 7)
    >>> import dataclasses
    >>> [f.name for f in dataclasses.fields(SessionLearning)][-3:]
    ['weighted', 'equal', 'clean_on_learned']
    """

    session: object
    demonstrations: Demonstrations
    selection: TrialWeights
    trials: np.ndarray
    weighted: LearnedTrajectory
    equal: LearnedTrajectory
    clean_on_learned: np.ndarray


#: One of the paper's joint names (S0 ... W3).
JOINT = Options(PAPER_JOINT_NAMES)
#: A number of Gaussian components (the GMM's K, Eq. 6).
COMPONENTS = Interval(int, 1, limits.MAX_COMPONENTS)


@validate_params(
    {
        "seed": SEED,
        "fs": RATE_HZ,
        "scheme": Options(SCHEMES),
        "n_components": COMPONENTS,
        "channel": CHANNEL,
        "band": BAND,
        "window_s": WINDOW_S,
        "session": [Instance(TeachingSession), None],
        "cache": Boolean(),
    }
)
def learn_session(
    seed: int = 0,
    *,
    fs: float = 50.0,
    scheme: str = "paper",
    n_components: int = 16,
    channel: int = BICEPS_CHANNEL,
    band: str = "low",
    window_s: float = 2.0,
    session: TeachingSession | None = None,
    cache: bool = True,
) -> SessionLearning:
    """Paper 1's pipeline on synthetic session ``seed`` (Figs. 8, 9): select, DTW, W-GMM/GMR, DMP.

    Parameters
    ----------
    seed : int, default 0
        Session seed (:func:`repro.synthetic.session.make_session`).
    fs : float, default 50.0
        Joint-recording rate, Hz.
    scheme : {"paper", "factor", "equal"}, default "paper"
        Weights of the six trials (:func:`repro.experiments.selection.select_trials`).
    n_components : int, default 16
        The GMM's K (Eq. 6).
    channel : int, default 1
        0-based sEMG channel of the onset (the biceps).
    band : str or int, default "low"
        Subband of the onset's AIE.
    window_s : float, default 2.0
        Feature window of the onset, s.
    session : TeachingSession, optional
        Replaces ``make_session(seed)`` (e.g. a session of another fatigue severity).
    cache : bool, default True
        Compute once per arguments and library source and keep the result under ``build/cache/``
        (:func:`repro.runner.cached`), so Figs. 8 and 9 share one run.

    Returns
    -------
    SessionLearning

    Examples
    --------
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> learning.trials.tolist()  # doctest: +SKIP
    [1, 8, 15, 16, 23, 30]
    >>> from repro.experiments.selection import select_trials
    >>> from repro.synthetic.session import make_session
    >>> select_trials(make_session(0), onset_from="truth").trials.tolist()   # the six it learns from
    [1, 8, 15, 16, 23, 30]
    """
    kwargs = dict(
        fs=fs, scheme=scheme, n_components=n_components, channel=channel, band=band, window_s=window_s
    )
    if not _flag(cache, "cache"):
        return _learn_session(seed, session=session, **kwargs)
    from repro.runner import cached  # noqa: PLC0415 (joblib only when a session is learned)

    return cached(_learn_session, seed, session=session, **kwargs)


def _learn_session(seed, *, fs, scheme, n_components, channel, band, window_s, session) -> SessionLearning:
    session = _session(seed, session)
    fs = check_sampling_rate(fs)
    demos = make_demonstrations(session, fs=fs)
    selection = select_trials(session, scheme=scheme, channel=channel, band=band, window_s=window_s)
    trials = selection.trials.astype(int)
    chosen = [demos.joints[t - 1] for t in trials]
    weighted = learn_trajectory(chosen, selection.weights, fs, n_components=n_components)
    equal = learn_trajectory(
        chosen, np.ones(len(trials)), fs, reference=weighted.alignment.reference, n_components=n_components
    )
    path = dtw(weighted.joints, demos.reference_joints).path
    clean = warp_to_reference(demos.reference_joints, path, len(weighted.t))
    return SessionLearning(session, demos, selection, trials, weighted, equal, clean)


@functools.cache
def _example_learning() -> SessionLearning:
    """:func:`learn_session` of seed 0 (about 2 s, once per process) for the parameter test."""
    return learn_session(cache=False)


#: The learned session of Figs. 8-9 as a parameter.
LEARNING = Instance(SessionLearning, example=_example_learning)


@validate_params({"learning": LEARNING})
def joint_errors(learning: SessionLearning) -> pd.DataFrame:
    """RMSE of each learned joint to the clean reference, scheme's weights against equal (Figs. 8, 9).

    After one seven-joint DTW onto the reference's clock.

    Parameters
    ----------
    learning : SessionLearning
        As :func:`learn_session` returns.

    Returns
    -------
    pandas.DataFrame
        ``joint``, ``weighted_rad``, ``equal_rad``, ``ratio`` (weighted / equal); the last row
        ``all (Euclidean)`` is the norm over the joints (the claim's number).

    Examples
    --------
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> joint_errors(learning).joint.tolist()[-2:]  # doctest: +SKIP
    ['W3', 'all (Euclidean)']
    >>> from repro.sim.baxter import PAPER_JOINT_NAMES
    >>> PAPER_JOINT_NAMES   # the joints, as the paper names them
    ('S0', 'S1', 'E0', 'E1', 'W1', 'W2', 'W3')
    """
    ref = learning.demonstrations.reference_joints
    err_w = aligned_errors(learning.weighted.joints, ref)
    err_e = aligned_errors(learning.equal.joints, ref)
    table = pd.DataFrame(
        {
            "joint": [*learning.demonstrations.paper_joint_names, "all (Euclidean)"],
            "weighted_rad": [*err_w, aligned_rmse(learning.weighted.joints, ref)],
            "equal_rad": [*err_e, aligned_rmse(learning.equal.joints, ref)],
        }
    )
    return table.assign(ratio=table.weighted_rad / table.equal_rad)


@validate_params({"learning": LEARNING})
def joints_figure_data(learning: SessionLearning) -> pd.DataFrame:
    """Fig. 9's rows: per joint and sample, the learned angles and the clean reference.

    Parameters
    ----------
    learning : SessionLearning
        As :func:`learn_session` returns.

    Returns
    -------
    pandas.DataFrame
        ``joint``, ``t_s`` (s), ``weighted_rad`` and ``equal_rad`` (the learned angle with the
        scheme's and with equal weights) and ``clean_reference_rad`` (on the learned clock).

    Examples
    --------
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> joints_figure_data(learning).shape[1]  # doctest: +SKIP
    5
    >>> from repro.sim.baxter import PAPER_JOINT_NAMES
    >>> PAPER_JOINT_NAMES   # the joints, as the paper names them
    ('S0', 'S1', 'E0', 'E1', 'W1', 'W2', 'W3')
    """
    w = learning.weighted
    return pd.concat(
        [
            pd.DataFrame(
                {
                    "joint": name,
                    "t_s": w.t,
                    "weighted_rad": w.joints[:, j],
                    "equal_rad": learning.equal.joints[:, j],
                    "clean_reference_rad": learning.clean_on_learned[:, j],
                }
            )
            for j, name in enumerate(learning.demonstrations.paper_joint_names)
        ],
        ignore_index=True,
    )


@validate_params({"learning": LEARNING})
def joint_claims(learning: SessionLearning) -> list:
    """Fig. 9: per joint, the weighted model's RMSE to the clean reference over the equal model's.

    ``finding``: the paper shows the seven learned joints, it states no error.

    Parameters
    ----------
    learning : SessionLearning
        As :func:`learn_session` returns.

    Returns
    -------
    list of Claim
        One row per joint.

    Examples
    --------
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> len(joint_claims(learning))  # doctest: +SKIP
    7
    >>> from repro.sim.baxter import PAPER_JOINT_NAMES
    >>> PAPER_JOINT_NAMES   # the joints, as the paper names them
    ('S0', 'S1', 'E0', 'E1', 'W1', 'W2', 'W3')
    """
    table = joint_errors(learning)
    rows = []
    for r in table.itertuples():
        if r.joint.startswith("all"):
            continue
        rows.append(
            _claim(
                "Fig. 9",
                f"joint {r.joint}: RMSE to the clean reference, weighted / equal model, seed {learning.session.seed}",
                "",
                float(r.ratio),
                "< 1",
                "finding",
                _BUILT_IN,
                _GOAL_SEED,
            )
        )
    return rows
