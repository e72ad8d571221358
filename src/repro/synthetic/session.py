"""The latent fatigue of one teaching session of paper 1 (30 demonstrations), shared by all signals.

One :class:`TeachingSession` (one seed) fixes, for every trial, the latent fatigue level, the trial
duration and an independent random stream per signal kind, so that the synthetic sEMG of a trial and
its joint trajectory come from the same person in the same state.  The truth (fatigue per trial,
onset trial) lives on the session object.

Model (paper 1 gives none; this is ours, documented here once):

* fatigue of trial ``i`` (1-based): ``F_i = 1 / (1 + exp(-(i - onset) / width))`` -- a logistic in
  [0, 1] whose inflection (the onset of fatigue, OF) is at ``onset``; ``F`` rises monotonically.
* duration of trial ``i``: ``T_i = base_duration_s * (1 + slowing * F_i) * exp(sigma_i * z_i)``,
  ``z_i ~ N(0, 1)``, ``sigma_i = jitter * (1 + F_i)``: fatigued demonstrations are slower and more
  variable in length (paper 1, Sec. 5.2: duration and data amount differ between trials).
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field

import numpy as np

from repro import limits
from repro._checks import as_float_array, as_int, as_positive_float
from repro._constraints import Array, Interval, validate_params

__all__ = ["TeachingSession", "make_session", "latent_fatigue"]


@validate_params(
    {
        "trials": [Array((0, 1, 2)), Interval(float, -1e150, 1e150)],
        "onset": Interval(float, 0.0, limits.MAX_TRIALS),
        "width": Interval(float, 0.0, limits.MAX_TRIALS, closed="right"),
    }
)
def latent_fatigue(trials, onset: float, width: float) -> np.ndarray:
    """Logistic fatigue level in [0, 1] at 1-based ``trials``, inflecting at ``onset`` (trials).

    F_i = 1 / (1 + exp(-(i - onset) / width)) (our model; paper 1 gives none).

    Parameters
    ----------
    trials : trial numbers (any shape).
    onset : the inflection, trials.
    width : logistic width, trials (> 0).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.session import latent_fatigue
    >>> latent_fatigue(np.array([1, 10, 15, 20, 30]), onset=15.0, width=2.0).round(3)
    array([0.001, 0.076, 0.5  , 0.924, 0.999])
    """
    trials = as_float_array(trials, "trials", min_samples=0)
    onset = as_positive_float(onset, "onset", allow_zero=True)
    width = as_positive_float(width, "width")
    with np.errstate(over="ignore"):  # exp overflow far before the onset is F = 0, as it should be
        return 1.0 / (1.0 + np.exp(-(trials - onset) / width))


@dataclass(frozen=True)
class TeachingSession:
    """Ground truth of a synthetic teaching session; build it with :func:`make_session`.

    Attributes
    ----------
    seed : the session's seed; every random draw of every signal derives from it.
    trials : (n_trials,) int, 1-based trial numbers.
    fatigue : (n_trials,) latent fatigue level in [0, 1] (truth).
    onset_trial : the true onset of fatigue (inflection of the latent curve), in trials.
    durations_s : (n_trials,) demonstration durations, s.

    Examples
    --------
    >>> from repro.synthetic.session import make_session
    >>> s = make_session(seed=0)
    >>> s.n_trials, s.trials[:3], round(s.onset_trial, 2), s.durations_s.shape
    (30, array([1, 2, 3]), 15.9, (30,))
    >>> s.trial_index(5)
    4
    >>> s.rng("semg", 5).standard_normal() == s.rng("semg", 5).standard_normal()  # one stream per signal and trial
    True
    """

    seed: int
    trials: np.ndarray
    fatigue: np.ndarray
    onset_trial: float
    width: float
    durations_s: np.ndarray
    params: dict = field(default_factory=dict)

    @property
    def n_trials(self) -> int:
        """Number of demonstrations in the session."""
        return int(self.trials.size)

    def rng(self, stream: str, trial: int | None = None) -> np.random.Generator:
        """An independent generator for one signal kind (``stream``) and one trial (1-based).

        The same (seed, stream, trial) always gives the same numbers, whatever else was drawn.
        """
        if not isinstance(stream, str) or not stream:
            raise ValueError(f"stream must be a non-empty string, got {stream!r}")
        key = [zlib.crc32(stream.encode())]
        if trial is not None:
            t = as_int(trial, "trial", minimum=1)
            if t > self.n_trials:
                raise ValueError(f"trial must be in 1..{self.n_trials}, got {t}")
            key.append(t)
        return np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=key))

    def trial_index(self, trial: int) -> int:
        """0-based index of the 1-based ``trial``."""
        t = as_int(trial, "trial", minimum=1)
        if t > self.n_trials:
            raise ValueError(f"trial must be in 1..{self.n_trials}, got {t}")
        return t - 1


@validate_params(
    {
        "seed": Interval(int, 0, 2**63 - 1),
        "n_trials": Interval(int, 4, limits.MAX_TRIALS),
        "onset_trial": [Interval(float, 0.0, limits.MAX_TRIALS), None],
        "width": Interval(float, 0.0, limits.MAX_TRIALS, closed="right"),
        "base_duration_s": Interval(float, 0.0, limits.MAX_DURATION_S, closed="right"),
        "slowing": Interval(float, 0.0, 100.0),
        "jitter": Interval(float, 0.0, 10.0),
    }
)
def make_session(
    seed: int = 0,
    n_trials: int = 30,
    onset_trial: float | None = None,
    width: float = 2.0,
    base_duration_s: float = 20.0,
    slowing: float = 0.3,
    jitter: float = 0.06,
) -> TeachingSession:
    """Draw a teaching session: latent fatigue per trial, its onset and the trial durations.

    Parameters
    ----------
    seed : int, default 0
        Session seed.
    n_trials : int, default 30
        Number of demonstrations (paper 1: 30); at least 4 (a cubic needs 4 points).
    onset_trial : float or None, default None
        True onset of fatigue in trials; None draws it uniformly in [0.4, 0.65] x n_trials (12..19.5
        of 30) from the seed: the cubic of paper 1 recovers an inflection well only away from the ends
        (measured on ``repro.synthetic.semg`` sessions: within 1.2 trials on 20 of 20 seeds; over the
        whole session, true onset x width x noise, in ``notebooks/fatigue_learning_app03_onset_limits``).
    width : float, default 2.0
        Logistic width of the fatigue rise, trials (F is 0.12 at onset - 2 width, 0.88 at onset + 2
        width).
    base_duration_s : float, default 20.0
        Duration of an unfatigued demonstration, s.
    slowing : float, default 0.3
        Relative slowdown at full fatigue.
    jitter : float, default 0.06
        Log-normal spread of durations without fatigue (doubles at full fatigue).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.session import make_session
    >>> s = make_session(seed=3, n_trials=30, onset_trial=15.0, width=2.0)
    >>> print(f"fatigue {s.fatigue[0]:.3f} -> {s.fatigue[14]:.3f} -> {s.fatigue[-1]:.3f}")
    fatigue 0.001 -> 0.500 -> 0.999
    >>> print(f"durations {s.durations_s[0]:.1f} s -> {s.durations_s[-1]:.1f} s")
    durations 18.6 s -> 31.6 s
    >>> bool(np.array_equal(make_session(3).durations_s, make_session(3).durations_s))
    True
    """
    seed = as_int(seed, "seed", minimum=0)
    n_trials = as_int(n_trials, "n_trials", minimum=4)
    width = as_positive_float(width, "width")
    base_duration_s = as_positive_float(base_duration_s, "base_duration_s")
    slowing = as_positive_float(slowing, "slowing", allow_zero=True)
    jitter = as_positive_float(jitter, "jitter", allow_zero=True)
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=[zlib.crc32(b"session")]))
    if onset_trial is None:
        onset_trial = float(rng.uniform(0.4 * n_trials, 0.65 * n_trials))
    else:
        onset_trial = float(as_positive_float(onset_trial, "onset_trial"))
        if not 1 <= onset_trial <= n_trials:
            raise ValueError(f"onset_trial must lie within 1..{n_trials}, got {onset_trial}")
    trials = np.arange(1, n_trials + 1)
    fatigue = latent_fatigue(trials, onset_trial, width)
    z = rng.standard_normal(n_trials)
    durations = base_duration_s * (1 + slowing * fatigue) * np.exp(jitter * (1 + fatigue) * z)
    return TeachingSession(
        seed=seed,
        trials=trials,
        fatigue=fatigue,
        onset_trial=onset_trial,
        width=width,
        durations_s=durations,
        params=dict(base_duration_s=base_duration_s, slowing=slowing, jitter=jitter),
    )
