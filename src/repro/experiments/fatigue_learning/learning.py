"""Paper 1, Figs. 7-9: a synthetic session learned with its selected trials' weights (DTW,
W-GMM/GMR, DMP), the DTW example, the W-GMM and joint figure rows, and their claims rows."""

from __future__ import annotations

import functools
import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int, check_sampling_rate
from repro._constraints import RATE_HZ, SEED, Boolean, Instance, Interval, Options, validate_params
from repro.align import align_demonstrations, dtw, warp_to_reference
from repro.experiments.fatigue_learning._common import _BUILT_IN, _GOAL_SEED, _claim
from repro.experiments.selection import BAND, CHANNEL, SCHEMES, WINDOW_S, _flag, _session, select_trials
from repro.fatigue.onset import TrialWeights
from repro.learning import LearnedTrajectory, aligned_errors, aligned_rmse, learn_trajectory
from repro.mixture import literal_responsibilities
from repro.sim.baxter import PAPER_JOINT_NAMES
from repro.synthetic.demonstrations import Demonstrations, make_demonstrations
from repro.synthetic.semg import BICEPS_CHANNEL
from repro.synthetic.session import TeachingSession, make_session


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


@dataclass(frozen=True)
class DTWExample:
    """Three selected demonstrations before and after DTW (Fig. 7).

    Attributes
    ----------
    trials : numpy.ndarray
        (3,) trial numbers, the reference first.
    raw : list of numpy.ndarray
        Their (n_i, 7) joints, rad.
    alignment : object
        The multivariate DTW onto the first (:func:`repro.align.dtw`).
    data : pandas.DataFrame
        The figure's rows.
    table : pandas.DataFrame
        ``trial``, ``fatigue``, ``samples``, ``dtw_distance_rad``, ``touches_band`` (whether a
        band constrained the path).
    phase_s : tuple of numpy.ndarray
        The generator's truth: each shown trial's reference time per sample, s.

    Examples
    --------
    >>> example = dtw_example(0, fs=25.0)  # doctest: +SKIP
    >>> example.trials.tolist(), example.table.columns.tolist()[:3]  # doctest: +SKIP
    ([15, 16, 23], ['trial', 'fatigue', 'samples'])
    >>> import dataclasses
    >>> [f.name for f in dataclasses.fields(DTWExample)]
    ['trials', 'raw', 'alignment', 'data', 'table', 'phase_s']
    """

    trials: np.ndarray
    raw: list
    alignment: object
    data: pd.DataFrame
    table: pd.DataFrame
    phase_s: tuple = ()  # the generator's truth: each shown trial's reference time per sample, s


@validate_params(
    {"seed": SEED, "fs": RATE_HZ, "joint": JOINT, "channel": CHANNEL, "band": BAND, "window_s": WINDOW_S}
)
def dtw_example(
    seed: int = 0,
    *,
    fs: float = 50.0,
    joint: str = "S0",
    channel: int = BICEPS_CHANNEL,
    band: str = "low",
    window_s: float = 2.0,
) -> DTWExample:
    """Three of the six selected trials, exact multivariate DTW onto the first (paper 1 Sec. 5.3, Fig. 7).

    The three are drawn at random from the seed, at least one on each side of the onset.

    Parameters
    ----------
    seed : int, default 0
        Session seed.
    fs : float, default 50.0
        Joint-recording rate, Hz.
    joint : str, default "S0"
        The paper's name of the joint drawn (``"S0"`` ... ``"W3"``).
    channel : int, default 1
        0-based sEMG channel of the onset.
    band : str or int, default "low"
        Subband of the onset's AIE.
    window_s : float, default 2.0
        Feature window of the onset, s.

    Returns
    -------
    DTWExample

    Examples
    --------
    >>> example = dtw_example(0, fs=25.0)  # doctest: +SKIP
    >>> example.trials.tolist()  # doctest: +SKIP
    [15, 16, 23]
    >>> from repro.experiments.selection import select_trials
    >>> from repro.synthetic.session import make_session
    >>> select_trials(make_session(0), onset_from="truth").trials.tolist()   # the six it learns from
    [1, 8, 15, 16, 23, 30]
    """
    session = make_session(as_int(seed, "seed", minimum=0))
    demos = make_demonstrations(session, fs=check_sampling_rate(fs))
    selection = select_trials(session, channel=channel, band=band, window_s=window_s)
    if joint not in demos.paper_joint_names:
        raise ValueError(f"joint must be one of {list(demos.paper_joint_names)}, got {joint!r}")
    rng = np.random.default_rng(seed)
    chosen = selection.trials.astype(int)
    first = [rng.choice(chosen[:3]), rng.choice(chosen[3:])]
    shown = np.sort([*first, rng.choice([t for t in chosen if t not in first])])
    raw = [demos.joints[t - 1] for t in shown]
    alignment = align_demonstrations(raw, reference=0)
    j = demos.paper_joint_names.index(joint)
    rows = []
    for k, trial in enumerate(shown):
        t_raw = demos.times[trial - 1]
        rows.append(
            pd.DataFrame({"panel": "a_raw", "trial": trial, "t_s": t_raw, f"{joint}_rad": raw[k][:, j]})
        )
        t_ref = np.arange(alignment.aligned.shape[1]) / fs
        rows.append(
            pd.DataFrame(
                {"panel": "b_dtw", "trial": trial, "t_s": t_ref, f"{joint}_rad": alignment.aligned[k, :, j]}
            )
        )
    table = pd.DataFrame(
        {
            "trial": shown,
            "fatigue": session.fatigue[shown - 1],
            "samples": [len(r) for r in raw],
            "dtw_distance_rad": alignment.distances,
            "touches_band": [r.touches_band for r in alignment.results],
        }
    )
    phase = tuple(np.asarray(demos.phase_s[t - 1], dtype=float) for t in shown)
    return DTWExample(shown, raw, alignment, pd.concat(rows, ignore_index=True), table, phase)


@functools.cache
def _example_dtw() -> DTWExample:
    """:func:`dtw_example` at 25 Hz (about 2 s, once per process) for the parameter test."""
    return dtw_example(fs=25.0)


@functools.cache
def _example_learning() -> SessionLearning:
    """:func:`learn_session` of seed 0 (about 2 s, once per process) for the parameter test."""
    return learn_session(cache=False)


#: The learned session of Figs. 8-9 and the DTW example of Fig. 7, as parameters.
LEARNING = Instance(SessionLearning, example=_example_learning)
EXAMPLE = Instance(DTWExample, example=_example_dtw)


@validate_params({"example": EXAMPLE})
def timing_errors(example: DTWExample) -> pd.DataFrame:
    """How far the shown trials are from the reference trial in the generator's true time.

    True time is the generator's reference clock ``phase_s`` (s).  Per trial: on the raw clock
    (same sample index, over the shorter trial), after linear time normalisation (both stretched
    to the reference's length) and along the DTW path (mean ``abs(tau_ref(i) - tau_k(j))`` over
    the path's pairs).

    Parameters
    ----------
    example : DTWExample
        As :func:`dtw_example` returns.

    Returns
    -------
    pandas.DataFrame
        ``trial``, ``raw_s``, ``linear_s``, ``dtw_s`` (s), one row per trial after the first.

    Examples
    --------
    >>> example = dtw_example(0, fs=25.0)  # doctest: +SKIP
    >>> timing_errors(example).round(2).to_dict("list")  # doctest: +SKIP
    {'trial': [16, 23], 'raw_s': [0.97, 5.28], 'linear_s': [1.41, 0.6], 'dtw_s': [0.14, 0.26]}
    >>> from repro.experiments.fatigue_learning import DTW_GOAL
    >>> DTW_GOAL   # Fig. 7's goal: DTW removes at least half of the raw timing error
    0.5
    """
    if not isinstance(example, DTWExample) or len(example.phase_s) != len(example.trials):
        raise TypeError("example must be a DTWExample of dtw_example (with its phase_s truth)")
    ref = example.phase_s[0]
    rows = []
    for k in range(1, len(example.trials)):
        tau = example.phase_s[k]
        n = min(len(ref), len(tau))
        linear = np.interp(np.linspace(0, 1, len(ref)), np.linspace(0, 1, len(tau)), tau)
        path = example.alignment.results[k].path
        rows.append(
            dict(
                trial=int(example.trials[k]),
                raw_s=float(np.mean(np.abs(ref[:n] - tau[:n]))),
                linear_s=float(np.mean(np.abs(ref - linear))),
                dtw_s=float(np.mean(np.abs(ref[path[:, 0]] - tau[path[:, 1]]))),
            )
        )
    return pd.DataFrame(rows, columns=["trial", "raw_s", "linear_s", "dtw_s"])


#: Fig. 7's goal, stated before the numbers: DTW removes at least half of the timing error.
DTW_GOAL = 0.5


@validate_params({"example": EXAMPLE})
def dtw_claims(example: DTWExample) -> list:
    """Fig. 7: DTW aligns trials of different durations, measured against the generator's true warp.

    From :func:`timing_errors`: the worst DTW / raw-clock error ratio (``measured``, against
    :data:`DTW_GOAL`) and DTW against linear time normalisation (``finding``).

    Parameters
    ----------
    example : DTWExample
        As :func:`dtw_example` returns.

    Returns
    -------
    list of Claim
        Two rows.

    Examples
    --------
    >>> example = dtw_example(0, fs=25.0)  # doctest: +SKIP
    >>> [(c.kind, c.status) for c in dtw_claims(example)]  # doctest: +SKIP
    [('measured', 'holds'), ('finding', 'holds')]
    >>> from repro.experiments.fatigue_learning import DTW_GOAL
    >>> f"<= {DTW_GOAL:g}"   # the first row's tolerance
    '<= 0.5'
    """
    errors = timing_errors(example)
    trials = ", ".join(str(int(t)) for t in example.trials)
    return [
        _claim(
            "Fig. 7",
            f"worst timing error after DTW / on the raw clock, trials {trials} onto the first",
            "DTW is applied to align the data along the timeline (Sec. 5.3)",
            float((errors.dtw_s / errors.raw_s).max()),
            f"<= {DTW_GOAL:g}",
            "measured",
            "could fail: a joint-space DTW can match samples that are close in angle but not in time",
            f"goal: DTW removes at least half of the timing error (ratio <= {DTW_GOAL:g})",
        ),
        _claim(
            "Fig. 7",
            f"worst timing error after DTW / after linear time normalisation, trials {trials}",
            "",
            float((errors.dtw_s / errors.linear_s).max()),
            "< 1",
            "finding",
            "could fail: the trials' warps are smooth, so stretching them linearly may already align them",
            "goal: DTW aligns better than stretching the trials to one length (ratio < 1)",
        ),
    ]


def _joint_index(learning: SessionLearning, joint: str) -> int:
    names = learning.demonstrations.paper_joint_names
    if joint not in names:
        raise ValueError(f"joint must be one of {list(names)}, got {joint!r}")
    return names.index(joint)


@validate_params({"learning": LEARNING, "joint": JOINT})
def wgmm_figure_data(learning: SessionLearning, joint: str = "S0") -> pd.DataFrame:
    """Fig. 8's rows for one joint.

    (a) aligned training data (``x_t_s_or_phase`` = time, s; ``y_rad_or_f`` = angle, rad), (b) the
    {s, f} samples (phase, forcing term f, dimensionless) and the components (prior, mean,
    variances of phase and f, covariance), (c) the regenerated joint with the scheme's and with
    equal weights, and the clean reference on the learned clock (rad).

    Parameters
    ----------
    learning : SessionLearning
        As :func:`learn_session` returns.
    joint : str, default "S0"
        The paper's joint name.

    Returns
    -------
    pandas.DataFrame
        Long format: ``panel`` (which of (a), (b), (c)), ``trial``, ``weight``, ``x``, ``y`` ...

    Examples
    --------
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> wgmm_figure_data(learning, "S1").shape[1]  # doctest: +SKIP
    8
    >>> from repro.sim.baxter import PAPER_JOINT_NAMES
    >>> PAPER_JOINT_NAMES   # the joints, as the paper names them
    ('S0', 'S1', 'E0', 'E1', 'W1', 'W2', 'W3')
    """
    j = _joint_index(learning, joint)
    w, t, model = learning.weighted, learning.weighted.t, learning.weighted.models[j]
    weights = learning.selection.weights
    frames = []
    for i, trial in enumerate(learning.trials):
        for panel, x, y in (
            ("a_training", t, w.aligned[i, :, j]),
            ("b_samples", w.s, w.forcing_targets[i, :, j]),
        ):
            frames.append(
                pd.DataFrame({"panel": panel, "trial": trial, "weight": weights[i], "x": x, "y": y})
            )
    frames.append(
        pd.DataFrame(
            {
                "panel": "b_components",
                "trial": 0,
                "weight": model.weights_,
                "x": model.means_[:, 0],
                "y": model.means_[:, 1],
                "var_s": model.covariances_[:, 0, 0],
                "var_f": model.covariances_[:, 1, 1],
                "cov_sf": model.covariances_[:, 0, 1],
            }
        )
    )
    for name, traj in (
        ("c_weighted", w.joints[:, j]),
        ("c_equal", learning.equal.joints[:, j]),
        ("c_clean_reference_dtw", learning.clean_on_learned[:, j]),
    ):
        frames.append(pd.DataFrame({"panel": name, "trial": 0, "weight": np.nan, "x": t, "y": traj}))
    data = pd.concat(frames, ignore_index=True)
    return data.rename(
        columns={
            "x": "x_t_s_or_phase",
            "y": "y_rad_or_f",
            "var_s": "var_phase",
            "var_f": "var_f",
            "cov_sf": "cov_phase_f",
        }
    )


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


@validate_params({"learning": LEARNING, "joint": JOINT})
def literal_eq9_change(learning: SessionLearning, joint: str = "S0") -> float:
    """Largest change of any responsibility when Eq. (9) is read literally.

    Literally: MF_j multiplies its numerator and its denominator, on one joint's {s, f} training
    samples; the weights cancel, so the change is about 1e-16.

    Parameters
    ----------
    learning : SessionLearning
        As :func:`learn_session` returns.
    joint : str, default "S0"
        The paper's joint name.

    Returns
    -------
    float
        Dimensionless (a difference of probabilities).

    Examples
    --------
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> literal_eq9_change(learning) < 1e-12  # doctest: +SKIP
    True
    >>> from repro.sim.baxter import PAPER_JOINT_NAMES
    >>> PAPER_JOINT_NAMES   # the joints, as the paper names them
    ('S0', 'S1', 'E0', 'E1', 'W1', 'W2', 'W3')
    """
    j = _joint_index(learning, joint)
    w = learning.weighted
    X = np.column_stack([np.tile(w.s, len(learning.trials)), w.forcing_targets[:, :, j].reshape(-1)])
    model = w.models[j]
    sample_weight = np.repeat(learning.selection.weights, len(w.s))
    literal = literal_responsibilities(model, X, sample_weight)
    return float(np.max(np.abs(literal - model.predict_proba(X))))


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


def _sklearn_gap(learning: SessionLearning, joint: str, max_iter: int) -> float:
    """Largest relative parameter difference between our W-GMM with equal weights and sklearn's
    GaussianMixture, both run ``max_iter`` EM steps from the fitted model of ``joint``."""
    from sklearn.exceptions import ConvergenceWarning  # noqa: PLC0415
    from sklearn.mixture import GaussianMixture  # noqa: PLC0415

    from repro.mixture import WeightedGMM  # noqa: PLC0415

    j = _joint_index(learning, joint)
    w = learning.weighted
    X = np.column_stack([np.tile(w.s, len(learning.trials)), w.forcing_targets[:, :, j].reshape(-1)])
    start = w.models[j]
    init = {"weights": start.weights_, "means": start.means_, "covariances": start.covariances_}
    ours = WeightedGMM(len(start.weights_), init=init, max_iter=max_iter, tol=0.0).fit(
        X, sample_weight=np.ones(len(X))
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ConvergenceWarning)
        sk = GaussianMixture(
            len(start.weights_),
            covariance_type="full",
            reg_covar=ours.reg_covar,
            tol=0.0,
            max_iter=max_iter,
            weights_init=init["weights"],
            means_init=init["means"],
            precisions_init=np.linalg.inv(init["covariances"]),
        ).fit(X)
    pairs = ((ours.weights_, sk.weights_), (ours.means_, sk.means_), (ours.covariances_, sk.covariances_))
    # relative to each parameter's scale: the forcing targets' covariances reach ~1e7
    return float(max(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300) for a, b in pairs))


@validate_params({"learning": LEARNING})
def high_weight_ratio(learning: SessionLearning) -> float:
    """How much nearer the weighted model is to the three highest-weight trials than the equal one.

    RMSE (after DTW) of the weighted model's joints to the three highest-weight trials, over the
    same RMSE of the equal-weight model: below 1 when those trials "count more" (Sec. 5.3).

    Parameters
    ----------
    learning : SessionLearning
        As :func:`learn_session` returns.

    Returns
    -------
    float
        rad / rad.

    Examples
    --------
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> round(high_weight_ratio(learning), 2)  # doctest: +SKIP
    0.97
    >>> from repro.experiments.selection import select_trials
    >>> from repro.synthetic.session import make_session
    >>> select_trials(make_session(0), onset_from="truth").trials.tolist()   # the six it learns from
    [1, 8, 15, 16, 23, 30]
    """
    order = np.argsort(-np.asarray(learning.selection.weights, dtype=float), kind="stable")[:3]
    aligned = learning.weighted.aligned

    def distance(model: LearnedTrajectory) -> float:
        return float(np.mean([aligned_rmse(model.joints, aligned[i]) for i in order]))

    return distance(learning.weighted) / distance(learning.equal)


@validate_params({"learning": LEARNING, "joint": JOINT, "max_iter": Interval(int, 1, limits.MAX_ITERATIONS)})
def wgmm_claims(learning: SessionLearning, joint: str = "S0", *, max_iter: int = 20) -> list:
    """Fig. 8: Eq. (9) read literally, W-GMM with equal weights against sklearn, larger weights count more.

    The first two rows are ``consistency`` (a property of the formula; two implementations of one
    EM); the third is ``measured``: DTW, the DMP and a 16-component GMR stand between the weights
    and the learned joints, so the weighted model need not end nearer the high-weight trials.

    Parameters
    ----------
    learning : SessionLearning
        As :func:`learn_session` returns.
    joint : str, default "S0"
        The joint checked (``"S0"`` ... ``"W3"``).
    max_iter : int, default 20
        EM steps of the sklearn comparison, both from the same start.

    Returns
    -------
    list of Claim

    Examples
    --------
    >>> learning = learn_session(0, fs=25.0, cache=False)  # doctest: +SKIP
    >>> [c.kind for c in wgmm_claims(learning, max_iter=5)][:2]  # doctest: +SKIP
    ['consistency', 'consistency']
    >>> from repro.sim.baxter import PAPER_JOINT_NAMES
    >>> PAPER_JOINT_NAMES   # the joints, as the paper names them
    ('S0', 'S1', 'E0', 'E1', 'W1', 'W2', 'W3')
    """
    if not isinstance(learning, SessionLearning):
        raise TypeError(f"learning must be SessionLearning (learn_session), got {type(learning).__name__}")
    max_iter = as_int(max_iter, "max_iter", minimum=1)
    weights = ", ".join(f"{w:.2g}" for w in learning.selection.weights)
    return [
        _claim(
            "Fig. 8",
            f"largest change of a responsibility when Eq. (9) is read literally (MF_j in its numerator "
            f"and denominator), joint {joint}",
            "Eq. (9)",
            literal_eq9_change(learning, joint),
            "<= 1e-12",
            "consistency",
            "holds by: algebra: MF_j multiplies the numerator and every term of the denominator",
            "model: float rounding",
        ),
        _claim(
            "Fig. 8",
            f"largest parameter difference relative to its scale, our W-GMM with equal weights vs sklearn "
            f"GaussianMixture, "
            f"{max_iter} EM steps from one start, joint {joint}",
            "W-GMM reduces to the GMM with equal weights",
            _sklearn_gap(learning, joint, max_iter),
            "<= 1e-9",
            "consistency",
            "holds by: two implementations of one EM (ours and scikit-learn's) from one start",
            "model: float rounding over the EM steps",
        ),
        _claim(
            "Fig. 8",
            f"RMSE to the three highest-weight trials, weighted / equal model, all joints after DTW, "
            f"weights {weights}, seed {learning.session.seed}",
            "the training data with larger weights counts more in the training results",
            high_weight_ratio(learning),
            "< 1",
            "consistency",
            "holds by: any weighted fit is pulled toward its heavy data; it holds without fatigue too "
            "(App. 2's literal rows at severity 0)",
            "paper: 'the training data with larger weights counts more in the training results'",
        ),
        _claim(
            "Fig. 8",
            f"Gaussian components of the W-GMM of joint {joint}",
            "sixteen Gaussian components (Fig. 8(b))",
            float(len(learning.weighted.models[_joint_index(learning, joint)].weights_)),
            "== 16",
            "consistency",
            "holds by: our K parameter, set to the paper's 16 (learn_session's n_components)",
            "paper: 'encodes the joint distribution with sixteen Gaussian components'",
        ),
    ]
