"""Paper 1 onset of fatigue (cubic fit over trials) and fatigue-factor trial weights (Sec. 5.3).

The fatigue feature (AIE of the [0, 10] Hz band of the biceps channel in 2 s windows) is fitted
over the trials by a cubic; the onset of fatigue (OF) is the cubic's inflection ("flex point").
Three trials before and three after the onset train the W-GMM with their fatigue factors as
weights (the paper's values: 0.9, 0.8, 0.7, 0.4, 0.3, 0.2).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from numpy.polynomial import Polynomial

from repro._checks import as_float_array, as_int, as_positive_float

__all__ = [
    "PAPER_WEIGHTS",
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
    """

    coefficients: np.ndarray
    trials: np.ndarray
    fitted: np.ndarray
    onset: float
    in_range: bool
    degenerate: bool
    rising: bool

    @property
    def ok(self) -> bool:
        """True when the onset is usable: not degenerate and inside the observed trials."""
        return self.in_range and not self.degenerate

    @property
    def polynomial(self) -> Polynomial:
        """The fitted cubic as a ``numpy.polynomial.Polynomial`` (call it on trial numbers)."""
        return Polynomial(self.coefficients)


def fatigue_onset(trial, value) -> OnsetResult:
    """Fit a cubic to a fatigue feature over trials and return its inflection (paper 1, Sec. 5.3).

    Least squares with ``numpy.polynomial.Polynomial.fit`` (in its scaled [-1, 1] window, for
    conditioning); the inflection is computed in that window and mapped back to trials.

    Parameters
    ----------
    trial : (n,) trial number of each sample (1-based; repeats allowed, e.g. one per 2 s window).
    value : (n,) the feature (e.g. AIE of the [0, 10] Hz band), same length.

    Raises
    ------
    ValueError : lengths differ, NaN/inf, fewer than 4 distinct trials (a cubic needs 4).
    """
    t = as_float_array(trial, "trial", ndim=1, min_samples=1)
    v = as_float_array(value, "value", ndim=1, min_samples=1)
    if t.shape != v.shape:
        raise ValueError(f"trial and value must have the same length, got {t.size} and {v.size}")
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
    return OnsetResult(
        coefficients=coefficients,
        trials=trials,
        fitted=poly(trials),
        onset=onset,
        in_range=in_range,
        degenerate=degenerate,
        rising=rising,
    )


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
    """

    trials: np.ndarray
    weights: np.ndarray
    factors: np.ndarray
    all_trials: np.ndarray
    onset: float
    preset: str | None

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


def trial_weights(
    onset: OnsetResult,
    *,
    n_before: int = 3,
    n_after: int = 3,
    preset=None,
    floor: float = 0.1,
    increasing: bool = True,
    monotone: bool = True,
) -> TrialWeights:
    """Per-trial fatigue factors from the fitted feature, and the trials selected around the onset.

    The paper gives neither the mapping nor the selection rule; ours:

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

    Parameters
    ----------
    onset : result of :func:`fatigue_onset`; must be ``ok`` (inside the trials, not degenerate).
    n_before, n_after : trials to select on each side of the onset (>= 1).
    preset : None, "paper" or a sequence of weights.
    floor : factor of the most fatigued trial, in (0, 1].
    increasing : the feature rises with fatigue (AIE of the low band does).
    monotone : make the (oriented) fitted feature non-decreasing over trials before mapping.
    """
    if not isinstance(onset, OnsetResult):
        raise TypeError(f"onset must be an OnsetResult from fatigue_onset, got {type(onset).__name__}")
    if not onset.ok:
        why = (
            "degenerate (no cubic term)"
            if onset.degenerate
            else f"outside the observed trials {onset.trials[0]:g}..{onset.trials[-1]:g} (onset {onset.onset:.3g})"
        )
        raise ValueError(f"onset is {why}: no trials can be selected around it")
    n_before = as_int(n_before, "n_before", minimum=1)
    n_after = as_int(n_after, "n_after", minimum=1)
    floor = as_positive_float(floor, "floor")
    if floor > 1:
        raise ValueError(f"floor must lie in (0, 1], got {floor!r}")
    if not isinstance(increasing, (bool, np.bool_)):
        raise TypeError(f"increasing must be a bool, got {type(increasing).__name__}")
    if not isinstance(monotone, (bool, np.bool_)):
        raise TypeError(f"monotone must be a bool, got {type(monotone).__name__}")
    g = onset.fitted if increasing else -onset.fitted
    if monotone:
        g = np.maximum.accumulate(g)
    span = g.max() - g.min()
    factors = np.ones_like(g) if span == 0 else 1.0 - (1.0 - floor) * (g - g.min()) / span
    before = onset.trials[onset.trials < onset.onset]
    after = onset.trials[onset.trials > onset.onset]
    if before.size < n_before or after.size < n_after:
        raise ValueError(
            f"onset {onset.onset:.3g} leaves {before.size} trial(s) before and {after.size} "
            f"after it; n_before={n_before} and n_after={n_after} requested"
        )
    chosen = np.concatenate([_spread(before, n_before), _spread(after, n_after)])
    if np.all(chosen == np.round(chosen)):
        chosen = chosen.astype(int)
    factor_of = dict(zip(onset.trials.tolist(), factors.tolist()))
    if preset is None:
        weights, name = np.array([factor_of[t] for t in chosen.tolist()]), None
    else:
        if isinstance(preset, str):
            if preset != "paper":
                raise ValueError(f"preset must be None, 'paper' or a sequence of weights, got {preset!r}")
            if (n_before, n_after) != (3, 3):
                raise ValueError("preset='paper' holds 3 + 3 weights; use n_before=3 and n_after=3")
            weights, name = np.array(PAPER_WEIGHTS), "paper"
        else:
            weights = as_float_array(preset, "preset", ndim=1)
            if weights.size != chosen.size:
                raise ValueError(f"preset must hold {chosen.size} weights, got {weights.size}")
            if np.any(weights <= 0) or np.any(weights > 1):
                raise ValueError(f"preset weights must lie in (0, 1], got {weights.tolist()}")
            name = "custom"
    return TrialWeights(
        trials=chosen,
        weights=weights,
        factors=factors,
        all_trials=onset.trials,
        onset=onset.onset,
        preset=name,
    )


def feature_by_trial(
    recordings: Sequence,
    fs,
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
    recordings : sequence of (samples, channels) sEMG arrays, one per trial.
    fs : sampling rate, Hz.
    channel : 0-based column (paper 1: the MYO's second channel, the biceps -> 1).
    band : subband index (0: [0, 10) Hz).
    window_s : window length, s (paper 1: 2 s).
    feature : "aie" or "aif".
    method : estimator of :func:`repro.emg.aie_aif`.
    trials : trial numbers of ``recordings`` (default 1, 2, ...).

    Returns
    -------
    DataFrame ``trial``, ``t_start`` (s within the trial), ``value``, ``invalid_fraction``; windows
    without a valid sample are dropped.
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
        x = as_float_array(rec, f"recordings[{number}]", ndim=2)
        if channel >= x.shape[1]:
            raise ValueError(f"channel={channel} but recordings have {x.shape[1]} channels")
        table = aie_aif(x[:, [channel]], fs, window_s=window_s, method=method)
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
