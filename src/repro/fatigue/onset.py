"""Paper 1 onset of fatigue (cubic fit over trials) and fatigue-factor trial weights (Sec. 5.3).

The fatigue feature (AIE of the [0, 10] Hz band of the biceps channel in 2 s windows) is fitted
over the trials by a cubic; the onset of fatigue (OF) is the cubic's inflection ("flex point").
Three trials before and three after the onset train the W-GMM with their fatigue factors as
weights (the paper's values: 0.9, 0.8, 0.7, 0.4, 0.3, 0.2).
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from numpy.polynomial import Polynomial

from repro import limits
from repro._checks import as_float_array, as_int, as_positive_float, signal_and_rate
from repro._constraints import (
    DURATION_S,
    RATE_HZ,
    Array,
    Boolean,
    Collection,
    Instance,
    Interval,
    Options,
    Vector,
    validate_params,
)

__all__ = [
    "PAPER_WEIGHTS",
    "TREND_ALPHA",
    "COLLAPSE_SHARE",
    "OnsetWarning",
    "OnsetResult",
    "TrialWeights",
    "fatigue_onset",
    "trial_weights",
    "feature_by_trial",
]

#: The paper's weights of its six selected trials, chronological: three before the onset, three after.
PAPER_WEIGHTS: tuple[float, ...] = (0.9, 0.8, 0.7, 0.4, 0.3, 0.2)

# |c3| below this fraction of the largest coefficient c0..c3 (in numpy's [-1, 1] fitting window) is
# treated as "no cubic term" (constant, linear or quadratic data): no inflection exists.
_DEGENERATE_RTOL = 1e-8


class OnsetWarning(UserWarning):
    """The onset of fatigue, or the weights derived from it, cannot be trusted (see the flags).

    Examples
    --------
    >>> import warnings
    >>> import numpy as np
    >>> from repro.fatigue.onset import OnsetWarning, fatigue_onset
    >>> trial = np.arange(1, 31)
    >>> flat = np.random.default_rng(0).normal(1.0, 0.1, trial.size)  # no trend over the session
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     result = fatigue_onset(trial, flat)
    ...
    >>> [w.category.__name__ for w in caught], result.trusted
    (['OnsetWarning'], False)
    """


#: Significance level of the trend test of :func:`fatigue_onset` (cubic against a constant).
TREND_ALPHA = 0.01


@dataclass(frozen=True)
class OnsetResult:
    """Cubic fit of a fatigue feature over trials and its inflection (the onset of fatigue).

    Attributes
    ----------
    coefficients : (4,) c0..c3 of value ~ c0 + c1 t + c2 t^2 + c3 t^3 in trial units (numpy.polynomial
        order, lowest degree first); the paper's a t^3 + b t^2 + ... has a = c3, b = c2.
    trials : (n_trials,) the distinct trial numbers observed, sorted.
    fitted : (n_trials,) the cubic at each of ``trials``.
    onset : the inflection -b / (3 a) = -c2 / (3 c3), in trials (float); NaN when ``degenerate``.
    in_range : the onset lies within [trials.min(), trials.max()].
    degenerate : the cubic term vanishes (no inflection).
    rising : the cubic increases through the onset (slope > 0 there).
    r_squared : share of the variance of the per-trial means that the cubic explains, in [0, 1].
    p_value : F-test of the cubic against a constant on the per-trial means (NaN with 4 trials,
        where no residual degree of freedom is left); small = a trend stands out of the spread.
    significant : ``p_value < TREND_ALPHA``.
    increasing : the feature is expected to rise with fatigue (else to fall through the onset).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.fatigue.onset import fatigue_onset
    >>> trial = np.arange(1, 31)
    >>> value = 0.002 * (trial - 12.0) ** 3 + 0.1 * trial  # inflection at trial 12, rising through it
    >>> r = fatigue_onset(trial, value)
    >>> print(f"onset {r.onset:.2f}, R^2 {r.r_squared:.3f}, trusted {r.trusted}, reasons {r.reasons}")
    onset 12.00, R^2 1.000, trusted True, reasons ()
    >>> print(np.round(r.polynomial(np.array([1.0, 12.0, 30.0])), 3))
    [-2.562  1.2   14.664]
    """

    coefficients: np.ndarray
    trials: np.ndarray
    fitted: np.ndarray
    onset: float
    in_range: bool
    degenerate: bool
    rising: bool
    r_squared: float = float("nan")
    p_value: float = float("nan")
    significant: bool = False
    increasing: bool = True

    @property
    def ok(self) -> bool:
        """True when the onset is usable: not degenerate and inside the observed trials."""
        return self.in_range and not self.degenerate

    @property
    def reasons(self) -> tuple[str, ...]:
        """Why the onset cannot be trusted (empty when it can)."""
        out = []
        if self.degenerate:
            out.append("the cubic term vanishes: no inflection")
        elif not self.in_range:
            out.append(
                f"the inflection {self.onset:.3g} lies outside the trials "
                f"{self.trials[0]:g}..{self.trials[-1]:g}"
            )
        if not self.degenerate and self.rising != self.increasing:
            out.append(f"the cubic does not {'rise' if self.increasing else 'fall'} through the inflection")
        if not self.significant:
            out.append(
                f"the trend is too weak against the spread (F-test p = {self.p_value:.3g}, "
                f"R^2 = {self.r_squared:.2f}, threshold p < {TREND_ALPHA:g})"
            )
        return tuple(out)

    @property
    def trusted(self) -> bool:
        """True when the onset is usable, the cubic rises (falls) through it and the trend is significant."""
        return not self.reasons

    @property
    def polynomial(self) -> Polynomial:
        """The fitted cubic as a ``numpy.polynomial.Polynomial`` (call it on trial numbers)."""
        return Polynomial(self.coefficients)


def _trend_test(poly: Polynomial, t: np.ndarray, v: np.ndarray, trials: np.ndarray) -> tuple[float, float]:
    """R^2 and F-test p-value of the cubic against a constant on the per-trial means.

    Windows of one trial are not independent draws (they share the trial's state), so the test
    counts trials, not windows: n = number of trials, 3 and n - 4 degrees of freedom.
    """
    from scipy import stats  # noqa: PLC0415 (only needed here)

    idx = np.searchsorted(trials, t)
    means = np.bincount(idx, weights=v) / np.bincount(idx)
    resid = float(np.sum((means - poly(trials)) ** 2))
    total = float(np.sum((means - means.mean()) ** 2))
    if total == 0.0:
        return 0.0, 1.0
    r2 = float(np.clip(1.0 - resid / total, 0.0, 1.0))
    dof = trials.size - 4
    if dof < 1:
        return r2, float("nan")
    if resid == 0.0:
        return r2, 0.0
    f_stat = max((total - resid) / 3.0, 0.0) / (resid / dof)
    return r2, float(stats.f.sf(f_stat, 3, dof))


@validate_params({"trial": Array(1), "value": Array(1), "increasing": Boolean(), "warn": Boolean()})
def fatigue_onset(trial, value, *, increasing: bool = True, warn: bool = True) -> OnsetResult:
    """Fit a cubic to a fatigue feature over trials and return its inflection (paper 1, Sec. 5.3).

    Least squares with ``numpy.polynomial.Polynomial.fit`` (in its scaled [-1, 1] window, for
    conditioning); the inflection is computed in that window and mapped back to trials.

    When the answer cannot be trusted -- the inflection lies outside the trials (or none exists),
    the cubic does not rise through it (fall, with ``increasing=False``), or the trend is too weak
    against the spread (F-test of the cubic against a constant on the per-trial means,
    p >= :data:`TREND_ALPHA`) -- the result says
    so (``trusted``, ``reasons``) and an :class:`OnsetWarning` is issued (``warn=False`` silences it).

    Parameters
    ----------
    trial : array_like, shape (n,)
        Trial number of each sample (1-based; repeats allowed, e.g. one per 2 s window).
    value : array_like, shape (n,)
        The feature (e.g. AIE of the [0, 10] Hz band), same length.
    increasing : bool, default True
        The feature rises with fatigue (AIE of the low band does); False for one that falls (e.g.
        median frequency).
    warn : bool, default True
        Issue an :class:`OnsetWarning` when the onset is not trusted.

    Raises
    ------
    ValueError : lengths differ, NaN/inf, fewer than 4 distinct trials (a cubic needs 4).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.fatigue.onset import fatigue_onset
    >>> rng = np.random.default_rng(0)
    >>> trial = np.repeat(np.arange(1, 31), 5)  # five 2 s windows per trial
    >>> value = 0.002 * (trial - 18.0) ** 3 + 0.1 * trial + rng.normal(0.0, 0.2, trial.size)
    >>> r = fatigue_onset(trial, value)
    >>> print(f"onset {r.onset:.1f} (true 18), in range {r.in_range}, significant {r.significant}")
    onset 18.0 (true 18), in range True, significant True
    >>> fatigue_onset([1, 2, 3], [0.1, 0.2, 0.3])
    Traceback (most recent call last):
        ...
    ValueError: trial must hold at least 4 distinct trials for a cubic fit, got 3
    """
    t = as_float_array(trial, "trial", ndim=1, min_samples=1)
    v = as_float_array(value, "value", ndim=1, min_samples=1)
    if t.shape != v.shape:
        raise ValueError(f"trial and value must have the same length, got {t.size} and {v.size}")
    for name, flag in (("increasing", increasing), ("warn", warn)):
        if not isinstance(flag, (bool, np.bool_)):
            raise TypeError(f"{name} must be a bool, got {type(flag).__name__}")
    trials = np.unique(t)
    if trials.size < 4:
        raise ValueError(f"trial must hold at least 4 distinct trials for a cubic fit, got {trials.size}")
    poly = Polynomial.fit(t, v, 3)
    c = np.zeros(4)
    c[: poly.coef.size] = poly.coef
    scale = np.max(np.abs(c))
    degenerate = bool(scale == 0.0 or abs(c[3]) <= _DEGENERATE_RTOL * scale)
    if degenerate:
        onset, rising = float("nan"), False
    else:
        u = -c[2] / (3.0 * c[3])  # inflection in the fitting window
        off, scl = poly.mapparms()  # window u = off + scl * t
        onset = float((u - off) / scl)
        rising = bool(poly.deriv()(onset) > 0)
    in_range = bool(not degenerate and trials[0] <= onset <= trials[-1])
    coefficients = np.zeros(4)
    conv = poly.convert().coef
    coefficients[: conv.size] = conv
    if not np.all(np.isfinite(coefficients)):
        # the fit is done in [-1, 1]; mapped back, a tiny spread of trials scales by (2 / spread)^3
        raise ValueError(
            f"trial spans only {trials[-1] - trials[0]:.3g}: the cubic's coefficients in trial "
            "units overflow (trial must hold trial numbers, e.g. 1..30)"
        )
    r2, p_value = _trend_test(poly, t, v, trials)
    result = OnsetResult(
        coefficients=coefficients,
        trials=trials,
        fitted=poly(trials),
        onset=onset,
        in_range=in_range,
        degenerate=degenerate,
        rising=rising,
        r_squared=r2,
        p_value=p_value,
        significant=bool(p_value < TREND_ALPHA),
        increasing=bool(increasing),
    )
    if warn and not result.trusted:
        warnings.warn(
            "onset of fatigue not trusted: " + "; ".join(result.reasons), OnsetWarning, stacklevel=2
        )
    return result


#: The computed weights "collapse" when one step between consecutive selected trials carries at
#: least this share of their whole fall (e.g. 1.0 then 0.1 everywhere after): they no longer grade.
COLLAPSE_SHARE = 0.8


@dataclass(frozen=True)
class TrialWeights:
    """Fatigue factors of every trial and the six (by default) trials selected for W-GMM training.

    Attributes
    ----------
    trials : (n_before + n_after,) selected trial numbers, chronological (int when the trials are).
    weights : weights of ``trials``: the computed fatigue factors, or the preset's values.
    factors : (n_trials,) fatigue factor of every observed trial (``all_trials``), in (0, 1].
    all_trials : (n_trials,) the observed trials.
    onset : onset of fatigue used for the selection, trials.
    preset : "paper", "custom" or None (computed weights).
    collapsed : the factors of the selected trials fall in one step (see :data:`COLLAPSE_SHARE`).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.fatigue.onset import fatigue_onset, trial_weights
    >>> trial = np.arange(1, 31)
    >>> w = trial_weights(fatigue_onset(trial, 0.002 * (trial - 15.0) ** 3 + 0.1 * trial))
    >>> print(w.as_frame().round(3).to_string(index=False))
     trial  weight  factor  before_onset
         1   1.000   1.000          True
         7   0.699   0.699          True
        14   0.597   0.597          True
        15   0.590   0.590         False
        23   0.482   0.482         False
        30   0.100   0.100         False
    """

    trials: np.ndarray
    weights: np.ndarray
    factors: np.ndarray
    all_trials: np.ndarray
    onset: float
    preset: str | None
    collapsed: bool = False

    def as_frame(self) -> pd.DataFrame:
        """The selection as a DataFrame: ``trial``, ``weight``, ``factor``, ``before_onset``."""
        idx = np.searchsorted(self.all_trials, self.trials)
        return pd.DataFrame(
            {
                "trial": self.trials,
                "weight": self.weights,
                "factor": self.factors[idx],
                "before_onset": self.trials < self.onset,
            }
        )


def _spread(candidates: np.ndarray, k: int) -> np.ndarray:
    """``k`` trials evenly spread over ``candidates`` (sorted), first and last included."""
    idx = np.unique(np.round(np.linspace(0, candidates.size - 1, k)).astype(int))
    return candidates[idx]


def _check_onset_usable(onset) -> None:
    if not isinstance(onset, OnsetResult):
        raise TypeError(f"onset must be an OnsetResult from fatigue_onset, got {type(onset).__name__}")
    if not onset.ok:
        why = (
            "degenerate (no cubic term)"
            if onset.degenerate
            else f"outside the observed trials {onset.trials[0]:g}..{onset.trials[-1]:g} (onset {onset.onset:.3g})"
        )
        raise ValueError(f"onset is {why}: no trials can be selected around it")


def _factors(fitted: np.ndarray, floor: float, increasing: bool, monotone: bool) -> np.ndarray:
    g = fitted if increasing else -fitted
    if monotone:
        g = np.maximum.accumulate(g)
    span = g.max() - g.min()
    return np.ones_like(g) if span == 0 else 1.0 - (1.0 - floor) * (g - g.min()) / span


def _select(onset: OnsetResult, n_before: int, n_after: int) -> np.ndarray:
    before = onset.trials[onset.trials < onset.onset]
    after = onset.trials[onset.trials > onset.onset]
    if before.size < n_before or after.size < n_after:
        raise ValueError(
            f"onset {onset.onset:.3g} leaves {before.size} trial(s) before and {after.size} "
            f"after it; n_before={n_before} and n_after={n_after} requested"
        )
    chosen = np.concatenate([_spread(before, n_before), _spread(after, n_after)])
    return chosen.astype(int) if np.all(chosen == np.round(chosen)) else chosen


def _preset_weights(preset, n_before: int, n_after: int, n: int) -> tuple[np.ndarray, str]:
    if isinstance(preset, str):
        if preset != "paper":
            raise ValueError(f"preset must be None, 'paper' or a sequence of weights, got {preset!r}")
        if (n_before, n_after) != (3, 3):
            raise ValueError("preset='paper' holds 3 + 3 weights; use n_before=3 and n_after=3")
        return np.array(PAPER_WEIGHTS), "paper"
    weights = as_float_array(preset, "preset", ndim=1)
    if weights.size != n:
        raise ValueError(f"preset must hold {n} weights, got {weights.size}")
    if np.any(weights <= 0) or np.any(weights > 1):
        raise ValueError(f"preset weights must lie in (0, 1], got {weights.tolist()}")
    return weights, "custom"


def _collapsed(weights: np.ndarray) -> bool:
    fall = float(weights.max() - weights.min())
    steps = -np.diff(weights)
    return bool(fall > 0 and steps.size and steps.max() >= COLLAPSE_SHARE * fall)


def _example_onset() -> OnsetResult:
    # only the common parameter test's example: a real fit of a rising feature over 12 trials
    trial = np.arange(1, 13, dtype=float)
    return fatigue_onset(trial, np.tanh(trial - 6.5), warn=False)


@validate_params(
    {
        "onset": Instance(OnsetResult, example=_example_onset),
        "n_before": Interval(int, 1, limits.MAX_TRIALS),
        "n_after": Interval(int, 1, limits.MAX_TRIALS),
        "preset": [Options(("paper",)), Vector(None, max_length=limits.MAX_TRIALS), None],
        "floor": Interval(float, 0.0, 1.0, closed="right"),
        "increasing": [Boolean(), None],
        "monotone": Boolean(),
        "warn": Boolean(),
    }
)
def trial_weights(
    onset: OnsetResult,
    *,
    n_before: int = 3,
    n_after: int = 3,
    preset=None,
    floor: float = 0.1,
    increasing: bool | None = None,
    monotone: bool = True,
    warn: bool = True,
) -> TrialWeights:
    """Per-trial fatigue factors from the fitted feature, and the trials selected around the onset.

    Paper 1, Sec. 5.3; the paper gives neither the mapping nor the selection rule; ours:

    * fatigue factor of trial i: ``w_i = 1 - (1 - floor) * (g_i - g_min) / (g_max - g_min)``, with
      g the fitted cubic at the observed trials (``onset.fitted``) and g_min, g_max its extremes
      over them: the least fatigued trial gets 1, the most fatigued ``floor``; all lie in (0, 1].
      ``increasing=False`` flips the feature (for one that falls with fatigue, e.g. median frequency).
    * ``monotone=True`` (default) first replaces g by its running maximum over the trials: fatigue
      accumulates over a session without rest, so the dip or turn-down a cubic can show near the
      ends is not read as recovery, and the factors never increase from one trial to the next.
    * selection: ``n_before`` trials spread evenly (first and last included) over the trials before
      the onset and ``n_after`` over those after it, chronological.
    * ``preset="paper"`` replaces the computed weights by :data:`PAPER_WEIGHTS` (needs 3 + 3);
      a sequence of ``n_before + n_after`` numbers in (0, 1] is used as given ("custom").

    An :class:`OnsetWarning` is issued (unless ``warn=False``) when the onset is not ``trusted``
    or the computed weights collapse (``collapsed``: one step carries at least
    :data:`COLLAPSE_SHARE` of their fall, as on data without a fatigue trend).

    Parameters
    ----------
    onset : OnsetResult
        Result of :func:`fatigue_onset`; must be ``ok`` (inside the trials, not degenerate).
    n_before : int, default 3
        Trials to select before the onset (>= 1).
    n_after : int, default 3
        Trials to select after the onset (>= 1).
    preset : None, "paper" or sequence of float, default None
        None computes the weights; "paper" takes :data:`PAPER_WEIGHTS`; a sequence of
        ``n_before + n_after`` numbers in (0, 1] is used as given.
    floor : float, default 0.1
        Factor of the most fatigued trial, in (0, 1].
    increasing : bool or None, default None
        The feature rises with fatigue (AIE of the low band does); None takes
        ``onset.increasing``, as given to :func:`fatigue_onset`.
    monotone : bool, default True
        Make the (oriented) fitted feature non-decreasing over trials before mapping.
    warn : bool, default True
        Issue the warnings above.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.fatigue.onset import fatigue_onset, trial_weights
    >>> trial = np.arange(1, 31)
    >>> onset = fatigue_onset(trial, 0.002 * (trial - 15.0) ** 3 + 0.1 * trial)
    >>> w = trial_weights(onset, n_before=3, n_after=3, floor=0.1)
    >>> w.trials, np.round(w.weights, 3)
    (array([ 1,  7, 14, 15, 23, 30]), array([1.   , 0.699, 0.597, 0.59 , 0.482, 0.1  ]))
    >>> print(f"{w.factors.max():.1f} {w.factors.min():.1f}")
    1.0 0.1
    >>> trial_weights(onset, preset="paper").weights
    array([0.9, 0.8, 0.7, 0.4, 0.3, 0.2])
    """
    _check_onset_usable(onset)
    n_before = as_int(n_before, "n_before", minimum=1)
    n_after = as_int(n_after, "n_after", minimum=1)
    floor = as_positive_float(floor, "floor")
    if floor > 1:
        raise ValueError(f"floor must lie in (0, 1], got {floor!r}")
    increasing = onset.increasing if increasing is None else increasing
    for name, flag in (("increasing", increasing), ("monotone", monotone), ("warn", warn)):
        if not isinstance(flag, (bool, np.bool_)):
            raise TypeError(f"{name} must be a bool, got {type(flag).__name__}")
    factors = _factors(onset.fitted, floor, bool(increasing), bool(monotone))
    chosen = _select(onset, n_before, n_after)
    computed = factors[np.searchsorted(onset.trials, chosen)]
    collapsed = _collapsed(computed)
    if preset is None:
        weights, name = computed, None
    else:
        weights, name = _preset_weights(preset, n_before, n_after, chosen.size)
    # a preset does not use the computed factors, so their collapse does not concern it
    problems = [
        *onset.reasons,
        *(["the computed weights collapse in one step"] if collapsed and name is None else []),
    ]
    if warn and problems:
        warnings.warn("trial weights not trusted: " + "; ".join(problems), OnsetWarning, stacklevel=2)
    return TrialWeights(
        trials=chosen,
        weights=weights,
        factors=factors,
        all_trials=onset.trials,
        onset=onset.onset,
        preset=name,
        collapsed=collapsed,
    )


@validate_params(
    {
        "recordings": Collection(),
        "fs": [RATE_HZ, None],
        "channel": Interval(int, 0, limits.MAX_CHANNELS - 1),
        "band": Interval(int, 0, 64),
        "window_s": DURATION_S,
        "feature": Options(("aie", "aif")),
        "method": Options(("desa1", "desa2", "hilbert")),
        "trials": [Collection(), None],
    }
)
def feature_by_trial(
    recordings: Sequence,
    fs=None,
    *,
    channel: int = 1,
    band: int = 0,
    window_s: float = 2.0,
    feature: str = "aie",
    method: str = "desa1",
    trials: Sequence[int] | None = None,
) -> pd.DataFrame:
    """The windowed fatigue feature of one channel and band for every trial (input to the cubic).

    Parameters
    ----------
    recordings : sequence of array_like or Recording
        (samples, channels) sEMG arrays, or recordings (objects with ``.emg`` and ``.fs``, e.g.
        ``repro.io.MyoRecording``), one per trial.
    fs : float, optional
        Sampling rate, Hz (taken from the recordings when omitted).
    channel : int, default 1
        0-based column (paper 1: the MYO's second channel, the biceps).
    band : int, default 0
        Subband index (0: [0, 10) Hz).
    window_s : float, default 2.0
        Window length, s (paper 1: 2 s).
    feature : {"aie", "aif"}, default "aie"
        The feature.
    method : {"desa1", "desa2", "hilbert"}, default "desa1"
        Estimator of :func:`repro.emg.aie_aif`.
    trials : sequence of int, optional
        Trial numbers of ``recordings`` (default 1, 2, ...).

    Returns
    -------
    DataFrame ``trial``, ``t_start`` (s within the trial), ``value``, ``invalid_fraction``; windows
    without a valid sample are dropped.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.fatigue.onset import feature_by_trial
    >>> rng = np.random.default_rng(0)
    >>> recordings = [rng.normal(0.0, 5.0 + k, (800, 8)) for k in range(4)]  # four 4 s trials, 200 Hz
    >>> df = feature_by_trial(recordings, fs=200.0, channel=1, band=0, window_s=2.0)
    >>> df.shape
    (8, 4)
    >>> list(df.columns)
    ['trial', 't_start', 'value', 'invalid_fraction']
    """
    from repro.emg.features import aie_aif  # noqa: PLC0415 (keeps repro.fatigue light to import)

    if feature not in ("aie", "aif"):
        raise ValueError(f"feature must be 'aie' or 'aif', got {feature!r}")
    if len(recordings) == 0:
        raise ValueError("recordings must hold at least one trial")
    channel = as_int(channel, "channel", minimum=0)
    band = as_int(band, "band", minimum=0)
    numbers = list(range(1, len(recordings) + 1)) if trials is None else [as_int(t, "trials") for t in trials]
    if len(numbers) != len(recordings):
        raise ValueError(f"trials has {len(numbers)} entries for {len(recordings)} recordings")
    frames = []
    for number, rec in zip(numbers, recordings):
        rec, rate = signal_and_rate(rec, fs, f"recordings[{number}]")
        x = as_float_array(rec, f"recordings[{number}]", ndim=2)
        if channel >= x.shape[1]:
            raise ValueError(f"channel={channel} but recordings have {x.shape[1]} channels")
        table = aie_aif(x[:, [channel]], rate, window_s=window_s, method=method)
        if band > table.band.max():
            raise ValueError(f"band={band} but only bands 0..{table.band.max()} exist")
        sel = table[table.band == band]
        frames.append(
            pd.DataFrame(
                {
                    "trial": number,
                    "t_start": sel.t_start.to_numpy(),
                    "value": sel[feature].to_numpy(),
                    "invalid_fraction": sel.invalid_fraction.to_numpy(),
                }
            )
        )
    out = pd.concat(frames, ignore_index=True)
    return out[np.isfinite(out.value)].reset_index(drop=True)
