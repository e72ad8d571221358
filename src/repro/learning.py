"""Paper 1's robot learning method (Sec. 4-5.3): DTW, DMP targets, W-GMM, GMR, DMP rollout.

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
forward kinematics -- along the pen path (m).  Paper 1's experiment (trial selection, the synthetic
session, Baxter) is in :mod:`repro.experiments.fatigue_learning`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.signal import butter, sosfiltfilt
from sklearn.base import clone

from repro import limits
from repro._checks import as_float_array, as_int, as_positive_float, check_sampling_rate
from repro._constraints import (
    FREQUENCY_HZ,
    RATE_HZ,
    Array,
    Boolean,
    Instance,
    Interval,
    IsCallable,
    Vector,
    validate_params,
)
from repro.align import Alignment, DTWResult, align_demonstrations, dtw, warp_to_reference
from repro.dmp import DMP
from repro.fatigue.onset import PAPER_WEIGHTS
from repro.mixture import WeightedGMM, gmr

_WEIGHTS = Vector(None, 0.0, limits.MAX_MAGNITUDE, max_length=limits.MAX_TRIALS)
_DEMONSTRATIONS = Instance(
    list, tuple, example=lambda: [np.linspace(0.0, 1.0, 40)[:, None] * k for k in (1.0, 2.0, 3.0)]
)

__all__ = [
    "PAPER_WEIGHTS",
    "LearnedTrajectory",
    "learn_trajectory",
    "aligned_rmse",
    "aligned_errors",
    "WeightingComparison",
    "compare_weighting",
]


@dataclass(frozen=True)
class LearnedTrajectory:
    """Result of :func:`learn_trajectory`.

    Attributes
    ----------
    t : ndarray, shape (n,)
        Time of the reproduction, s (the reference demonstration's duration).
    joints : ndarray, shape (n, d)
        Learned joint angles (DMP rollout driven by the GMR forcing term), rad.
    alignment : Alignment
        The DTW alignment of the demonstrations onto the reference time base.
    weights : ndarray, shape (n_demos,)
        The weights used.
    s : ndarray, shape (n,)
        Canonical phase on the reference time base.
    forcing_targets : ndarray, shape (n_demos, n, d)
        ``f`` targets of every aligned demonstration and joint.
    forcing : ndarray, shape (n, d)
        GMR estimate of ``f(s)`` (Eq. 13) used in the rollout.
    models : tuple of WeightedGMM
        One fitted mixture per joint.
    theta0 : ndarray, shape (d,)
        DMP start per joint, rad.
    goal : ndarray, shape (d,)
        DMP goal per joint, rad.
    amplitude : ndarray, shape (d,)
        Forcing scale per joint.
    fs : float
        Sampling rate, Hz.
    dmp : DMP
        The gains used.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.learning import learn_trajectory
    >>> t = np.linspace(0.0, 1.0, 101)
    >>> demos = [np.column_stack([np.sin(np.pi * t) * a, t * a]) for a in (1.0, 0.9, 1.1)]
    >>> lt = learn_trajectory(demos, [1.0, 0.5, 0.5], fs=100.0, n_components=4)
    >>> lt.t.shape, lt.joints.shape, lt.aligned.shape, lt.forcing.shape, len(lt.models)
    ((101,), (101, 2), (3, 101, 2), (101, 2), 2)
    >>> lt.weights, lt.fs
    (array([1. , 0.5, 0.5]), 100.0)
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
    fs: float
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


def _aligned(demos, fs, reference, window, lowpass_hz, align) -> Alignment:
    """Steps 1 of the pipeline: low-pass, DTW onto the reference, low-pass again."""
    if lowpass_hz is not None:
        lowpass_hz = as_positive_float(lowpass_hz, "lowpass_hz")
        if lowpass_hz >= 0.5 * fs:
            raise ValueError(
                f"lowpass_hz={lowpass_hz:g} Hz must be below the Nyquist frequency {0.5 * fs:g} Hz"
            )
        sos = butter(4, lowpass_hz, btype="low", fs=fs, output="sos")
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
    if lowpass_hz is None:
        return alignment
    aligned = np.stack([_lowpass(sos, x) for x in alignment.aligned])
    return Alignment(aligned=aligned, reference=alignment.reference, results=alignment.results)


def _targets(dmp: DMP, aligned: np.ndarray, w: np.ndarray, fs: float):
    """Step 2: one start, goal and amplitude per joint (weighted means) and the forcing targets."""
    m, n, d = aligned.shape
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
                aligned[i, :, j], fs, theta0=theta0[j], goal=goal[j], amplitude=amplitude[j]
            )
            targets[i, :, j] = tg.f
            s = tg.s
    return theta0, goal, amplitude, targets, s


def _training_samples(n: int, w: np.ndarray, train_stride, n_components: int) -> np.ndarray:
    """Indices of the aligned samples that train the mixtures (about 400 by default)."""
    stride = max(1, n // 400) if train_stride is None else as_int(train_stride, "train_stride", minimum=1)
    keep = np.arange(0, n, stride)
    if keep.size * np.count_nonzero(w) < n_components:
        raise ValueError(
            f"{keep.size} training samples per demonstration are fewer than n_components={n_components}"
        )
    return keep


@validate_params(
    {
        "demonstrations": _DEMONSTRATIONS,
        "weights": _WEIGHTS,
        "fs": RATE_HZ,
        "reference": [Interval(int, 0, limits.MAX_TRIALS), None],
        "n_components": Interval(int, 1, limits.MAX_COMPONENTS),
        "dmp": [Instance(DMP), None],
        "train_stride": [Interval(int, 1, limits.MAX_SAMPLES), None],
        "window": [Interval(int, 0, limits.MAX_SAMPLES), None],
        "max_iter": Interval(int, 1, limits.MAX_ITERATIONS),
        "tol": Interval(float, 0.0, 1.0),
        "reg_covar": Interval(float, 0.0, 1e3),
        "lowpass_hz": [FREQUENCY_HZ, None],
        "align": Boolean(),
    }
)
def learn_trajectory(
    demonstrations,
    weights,
    fs: float,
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
    demonstrations : sequence of (n_i, d) joint-angle arrays (rad), sampled at ``fs``.
    weights : (n_demos,) fatigue factors (>= 0, not all zero), e.g. :data:`PAPER_WEIGHTS`; only
        their ratios matter.
    fs : sampling rate of the demonstrations, Hz.
    reference : index of the demonstration whose time base is used (default: largest weight).
    n_components : Gaussian components per joint (paper 1: 16).
    dmp : gains of Eq. (2)-(3) (default ``DMP(k=1e4, alpha_s=1)``, critically damped: a stiff spring
        keeps f close to a scaled copy of the angle, which 16 Gaussians can follow; k = 100: ~5x error).
    train_stride : use every ``train_stride``-th aligned sample to fit the mixtures (default: about
        400 samples per demonstration); the rollout keeps the full rate.
    window : Sakoe-Chiba half-width for the DTW, samples (``None``: exact).
    max_iter, tol, reg_covar : passed to :class:`WeightedGMM` (Eq. 6-10).
    lowpass_hz : cut-off (Hz) of a zero-phase 4th-order Butterworth low-pass of every demonstration
        before the DTW and of the aligned ones (DTW's repeated samples make steps): the targets are
        second derivatives, which tremor (8-12 Hz) would dominate; ``None`` disables it.
    align : DTW-align the demonstrations (the paper's step); ``False`` takes them as they are (equal
        lengths; DTW also absorbs amplitude offsets, which a test on offset copies must avoid).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.learning import learn_trajectory
    >>> t = np.linspace(0.0, 1.0, 101)  # 1 s at 100 Hz, two joints (rad)
    >>> clean = np.column_stack([0.5 * np.sin(np.pi * t), 0.3 * t])
    >>> rng = np.random.default_rng(0)
    >>> demos = [clean + rng.normal(0.0, 0.01, clean.shape) for _ in range(3)]
    >>> lt = learn_trajectory(demos, weights=[1.0, 0.6, 0.3], fs=100.0, n_components=4)
    >>> print(f"RMSE to the clean path {np.sqrt(np.mean((lt.joints - clean) ** 2)):.3f} rad")
    RMSE to the clean path 0.007 rad
    >>> learn_trajectory(demos, weights=[0.0, 0.0, 0.0], fs=100.0)
    Traceback (most recent call last):
        ...
    ValueError: weights must not be all zero
    """
    demos = _check_demos(demonstrations)
    w = _check_weights(weights, len(demos))
    fs = check_sampling_rate(fs)
    n_components = as_int(n_components, "n_components", minimum=1)
    dmp = DMP(k=1e4, alpha_s=1.0) if dmp is None else dmp
    if not isinstance(dmp, DMP):
        raise TypeError(f"dmp must be a repro.dmp.DMP, got {type(dmp).__name__}")
    reference = int(np.argmax(w)) if reference is None else as_int(reference, "reference", minimum=0)
    alignment = _aligned(demos, fs, reference, window, lowpass_hz, align)
    m, n, d = alignment.aligned.shape
    keep = _training_samples(n, w, train_stride, n_components)
    theta0, goal, amplitude, targets, s = _targets(dmp, alignment.aligned, w, fs)
    tau = (n - 1) * (1.0 / fs)  # the duration exactly as DMP.forcing_targets computes it
    gmm = WeightedGMM(n_components, reg_covar=reg_covar, max_iter=max_iter, tol=tol, init="quantile")
    sample_weight = np.repeat(w, keep.size)
    models, forcing, joints = [], np.empty((n, d)), np.empty((n, d))
    for j in range(d):  # Steps 3-4: W-GMM on {s, f}, GMR f(s), DMP rollout
        X = np.column_stack([np.tile(s[keep], m), targets[:, keep, j].reshape(-1)])
        models.append(clone(gmm).fit(X, sample_weight=sample_weight))
        forcing[:, j] = gmr(models[-1], s, [0], [1])[0][:, 0]
        joints[:, j] = dmp.rollout(
            forcing[:, j], theta0=theta0[j], goal=goal[j], tau=tau, fs=fs, amplitude=amplitude[j], n_steps=n
        ).theta
    return LearnedTrajectory(
        t=np.arange(n) * (1.0 / fs),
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
        fs=fs,
        dmp=dmp,
    )


@validate_params({"trajectory": Array((1, 2)), "reference": Array((1, 2))})
def aligned_errors(trajectory, reference) -> np.ndarray:
    """Per-channel RMSE of ``trajectory`` to ``reference`` after one multivariate DTW onto the
    reference's time base (all channels share the warping, as in :func:`aligned_rmse`).

    Both (n, d); returns (d,), with ``sqrt(sum(aligned_errors**2)) == aligned_rmse``.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.learning import aligned_errors
    >>> t = np.linspace(0.0, 1.0, 50)
    >>> ref = np.column_stack([np.sin(np.pi * t), t])
    >>> late = np.column_stack([np.sin(np.pi * t**1.3), t**1.3 + 0.1])  # warped, second joint offset
    >>> np.round(aligned_errors(late, ref), 2)
    array([0.04, 0.07])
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


@validate_params({"trajectory": Array((1, 2)), "reference": Array((1, 2))})
def aligned_rmse(trajectory, reference) -> float:
    """RMSE of ``trajectory`` to ``reference`` after DTW-aligning it onto the reference's time base.

    Both (n, d) (or (n,)); the error is ``sqrt(mean_i ||x_aligned(i) - r(i)||^2)`` over the
    reference's samples, i.e. the Euclidean error per sample (over all d channels), root-mean-squared.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.learning import aligned_rmse
    >>> t = np.linspace(0.0, 1.0, 50)
    >>> ref = np.sin(np.pi * t)
    >>> round(aligned_rmse(np.sin(np.pi * t**1.3), ref), 3), round(aligned_rmse(ref + 0.1, ref), 3)
    (0.013, 0.028)
    """
    return float(np.sqrt(np.sum(aligned_errors(trajectory, reference) ** 2)))


@dataclass(frozen=True)
class WeightingComparison:
    """The claim on one set of demonstrations: fatigue-weighted vs equally weighted learning.

    ``weighted`` and ``equal`` are the two :class:`LearnedTrajectory`; ``errors`` a DataFrame with
    one row per model (``model``: "weighted"/"equal") and columns ``joint_rmse_rad`` and (when a
    forward-kinematics function was given) ``pen_rmse_m``; ``ratio_joint`` and ``ratio_pen`` are
    weighted / equal (``< 1``: the weights help; ``ratio_pen`` is NaN without kinematics).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.learning import compare_weighting
    >>> t = np.linspace(0.0, 1.0, 81)[:, None]  # one joint at 80 Hz; the third demonstration is off
    >>> demos = [np.sin(np.pi * t), np.sin(np.pi * t), np.sin(np.pi * t) + 0.2]
    >>> cmp = compare_weighting(demos, [1.0, 1.0, 0.2], 80.0, np.sin(np.pi * t), n_components=3, align=False)
    >>> list(cmp.errors.columns), cmp.errors.model.tolist(), round(cmp.ratio_joint, 2)
    (['model', 'joint_rmse_rad'], ['weighted', 'equal'], 0.61)
    >>> bool(np.isnan(cmp.ratio_pen))  # no tip_path given
    True
    """

    weighted: LearnedTrajectory
    equal: LearnedTrajectory
    errors: pd.DataFrame
    ratio_joint: float
    ratio_pen: float


@validate_params(
    {
        "demonstrations": _DEMONSTRATIONS,
        "weights": _WEIGHTS,
        "fs": RATE_HZ,
        "clean_reference": Array(2),
        "tip_path": [IsCallable(), None],
    }
)
def compare_weighting(
    demonstrations, weights, fs: float, clean_reference, *, tip_path=None, **learn_kwargs
) -> WeightingComparison:
    """Learn with ``weights`` and with equal weights, and measure both against ``clean_reference``.

    Parameters
    ----------
    demonstrations, weights, fs : as for :func:`learn_trajectory` (fs in Hz).
    clean_reference : (n_ref, d) the desirable (unfatigued) joint trajectory, rad.
    tip_path : optional callable mapping (n, d) joints to an (n, 3) pen-tip path (m), e.g.
        ``repro.sim.baxter.Baxter.tip_path``; adds the pen-path RMSE.
    learn_kwargs : passed to :func:`learn_trajectory` (both runs use the same reference
        demonstration: the one with the largest fatigue weight).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.learning import compare_weighting
    >>> t = np.linspace(0.0, 1.0, 101)
    >>> clean = np.column_stack([0.5 * np.sin(np.pi * t), 0.3 * t])
    >>> rng = np.random.default_rng(1)
    >>> demos = [clean + rng.normal(0.0, 0.005, clean.shape) for _ in range(2)] + [clean + [0.1, 0.0]]
    >>> cmp = compare_weighting(demos, [1.0, 1.0, 0.1], 100.0, clean, n_components=4, align=False)
    >>> print(cmp.errors.round(3).to_string(index=False))
       model  joint_rmse_rad
    weighted           0.009
       equal           0.021
    >>> print(f"weighted / equal = {cmp.ratio_joint:.2f}")
    weighted / equal = 0.45
    """
    demos = _check_demos(demonstrations)
    w = _check_weights(weights, len(demos))
    clean = as_float_array(clean_reference, "clean_reference", ndim=2, min_samples=3)
    if clean.shape[1] != demos[0].shape[1]:
        raise ValueError(
            f"clean_reference has {clean.shape[1]} joints, the demonstrations {demos[0].shape[1]}"
        )
    learn_kwargs.setdefault("reference", int(np.argmax(w)))
    weighted = learn_trajectory(demos, w, fs, **learn_kwargs)
    equal = learn_trajectory(demos, np.ones(len(demos)), fs, **learn_kwargs)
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
