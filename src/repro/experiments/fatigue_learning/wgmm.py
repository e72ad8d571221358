"""Paper 1, Fig. 8: the W-GMM of one joint (training data, {s, f} samples and components, the
regenerated joint), Eq. (9) read literally, the sklearn comparison, the high-weight ratio, and
their claims rows."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int
from repro._constraints import Interval, validate_params
from repro.experiments.fatigue_learning._common import _claim, _joint_index
from repro.experiments.fatigue_learning.learning import JOINT, LEARNING, SessionLearning
from repro.learning import LearnedTrajectory, aligned_rmse
from repro.mixture import literal_responsibilities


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
