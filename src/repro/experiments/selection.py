"""The onset of fatigue of a teaching session and its six weighted trials (paper 1, Sec. 5.3).

Kept apart from the figure code of :mod:`repro.experiments.fatigue_learning`: the weighting grid
(:mod:`repro.experiments.weighting`) depends on it, and its stored dataset is stale when any module
it imports changes.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from repro import limits
from repro._checks import as_int
from repro._constraints import DURATION_S, Instance, Interval, Options, validate_params
from repro.fatigue.onset import TrialWeights, fatigue_onset, feature_by_trial, trial_weights
from repro.synthetic.semg import BICEPS_CHANNEL, semg_session
from repro.synthetic.session import TeachingSession, make_session

__all__ = ["BAND_INDEX", "SCHEMES", "band_index", "select_trials"]

#: Band names of the notebooks' ``band`` parameter -> index of :func:`repro.emg.subbands`.
BAND_INDEX = {"low": 0, "mid": 1, "high": 2}

#: A 0-based sEMG channel (the MYO has 8; the bound is the library's channel limit).
CHANNEL = Interval(int, 0, limits.MAX_CHANNELS - 1)
#: A subband of :func:`repro.emg.subbands`: its name or its index.
BAND = [Options(tuple(BAND_INDEX)), Interval(int, 0, len(BAND_INDEX) - 1)]
#: A feature window, s.
WINDOW_S = DURATION_S
#: Largest scale of the synthetic fatigue effects (1 = the generator's defaults): beyond it the
#: scaled tremor and drift amplitudes leave any physical range.
MAX_SEVERITY = 100.0
#: A scale of the synthetic fatigue effects (0: none, 1: the generator's defaults).
SEVERITY = Interval(float, 0.0, MAX_SEVERITY)
#: Parallel workers of a sweep (as :func:`repro.runner.sweep`; None: ``$REPRO_JOBS`` or all cores).
JOBS = [Interval(int, 1, 4096), None]


def _flag(value, name: str) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {type(value).__name__}")
    return bool(value)


def _count(owner: str, name: str, values, most: int) -> list:
    """``values`` as a list of 1 to ``most`` items (a sweep's seeds, severities, K values)."""
    values = list(values)
    if not 1 <= len(values) <= most:
        raise ValueError(
            f"{owner}: {name} with {len(values)} items is not allowed; it must hold 1 to {most} items"
        )
    return values


def _choice(value, name: str, allowed) -> str:
    if not isinstance(value, str) or value not in allowed:
        raise ValueError(f"{name} must be one of {list(allowed)}, got {value!r}")
    return value


@validate_params({"band": BAND})
def band_index(band) -> int:
    """Index of a band of :func:`repro.emg.subbands` given by name or index.

    Parameters
    ----------
    band : str or int
        ``"low"``, ``"mid"``, ``"high"`` or 0, 1, 2.

    Returns
    -------
    int
        0, 1 or 2.

    Examples
    --------
    >>> band_index("mid"), band_index(2)
    (1, 2)
    """
    if isinstance(band, str):
        return BAND_INDEX[_choice(band, "band", tuple(BAND_INDEX))]
    return as_int(band, "band", minimum=0)


#: Weighting schemes of the six selected trials: the paper's preset 0.9 ... 0.2, the fatigue
#: factors computed from the cubic, or equal weights.
SCHEMES = ("paper", "factor", "equal")


def _session(seed, session) -> TeachingSession:
    """``session`` if given (it must be a TeachingSession), else ``make_session(seed)``."""
    if session is None:
        return make_session(as_int(seed, "seed", minimum=0))
    if not isinstance(session, TeachingSession):
        raise TypeError(f"session must be a TeachingSession, got {type(session).__name__}")
    return session


def _example_session():
    return make_session(0)


@validate_params(
    {
        "session": Instance(TeachingSession, example=_example_session),
        "onset_from": Options(("semg", "truth")),
        "scheme": Options(SCHEMES),
        "channel": CHANNEL,
        "band": BAND,
        "window_s": WINDOW_S,
    }
)
def select_trials(
    session,
    *,
    onset_from: str = "semg",
    scheme: str = "paper",
    channel: int = BICEPS_CHANNEL,
    band: str = "low",
    window_s: float = 2.0,
) -> TrialWeights:
    """The onset of fatigue of a teaching session and its six weighted trials (paper 1, Sec. 5.3).

    Parameters
    ----------
    session : TeachingSession
        A :func:`repro.synthetic.session.make_session` session.
    onset_from : {"semg", "truth"}, default "semg"
        ``"semg"``: the paper's chain on the session's synthetic sEMG
        (:func:`repro.synthetic.semg.semg_session`): AIE of ``band`` on ``channel`` in
        ``window_s`` windows (Eq. 1), a cubic over the trials, its inflection; ``"truth"``: the
        cubic fitted to the session's latent fatigue (what the sEMG estimates).
    scheme : {"paper", "factor", "equal"}, default "paper"
        ``"paper"``: 0.9, 0.8, 0.7, 0.4, 0.3, 0.2; ``"factor"``: the fatigue factors mapped from
        the fitted cubic (:func:`repro.fatigue.trial_weights`); ``"equal"``: all 1.
    channel : int, default 1
        0-based sEMG column (the biceps).
    band : str or int, default "low"
        ``"low"`` ([0, 10) Hz, the paper's), ``"mid"`` or ``"high"`` (or its index, :func:`band_index`).
    window_s : float, default 2.0
        Feature window, s (paper 1: 2 s).

    Returns
    -------
    TrialWeights
        ``.trials`` (1-based), ``.weights``, ``.onset`` (:class:`repro.fatigue.onset.TrialWeights`).

    Examples
    --------
    >>> from repro.synthetic.session import make_session
    >>> sel = select_trials(make_session(0), onset_from="truth")
    >>> sel.trials.tolist(), sel.weights.tolist()
    ([1, 8, 15, 16, 23, 30], [0.9, 0.8, 0.7, 0.4, 0.3, 0.2])
    """
    scheme = _choice(scheme, "scheme", SCHEMES)
    band = band_index(band)
    channel = as_int(channel, "channel", minimum=0)
    if onset_from == "semg":
        semg = semg_session(session)
        feature = feature_by_trial(semg.recordings, semg.fs, channel=channel, band=band, window_s=window_s)
        onset = fatigue_onset(feature.trial, feature.value)
    elif onset_from == "truth":
        onset = fatigue_onset(session.trials, session.fatigue)
    else:
        raise ValueError(f"onset_from must be 'semg' or 'truth', got {onset_from!r}")
    selection = trial_weights(onset, preset="paper" if scheme == "paper" else None)
    if scheme == "equal":
        selection = replace(selection, weights=np.ones(len(selection.trials)), preset="custom")
    return selection
