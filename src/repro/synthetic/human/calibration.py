"""Calibration sessions of paper 2's synthetic person (App. C.3), with their truth.

Three 3 s maximal contractions (:func:`mvc_session`) and 0.3 MVC holds that end at the person's
endurance time (:func:`endurance_session`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal

from repro._checks import as_int, as_positive_float, as_unit_interval, check_sampling_rate
from repro.synthetic.human._common import _rng
from repro.synthetic.human.emg import _BAND_HZ, hold_profile, synthesize_emg
from repro.synthetic.human.muscles import muscle_preset

__all__ = ["MvcSession", "mvc_session", "EnduranceSession", "endurance_session"]


@dataclass(frozen=True)
class MvcSession:
    """Three maximal contractions and their truth.

    Attributes
    ----------
    fs : float
        Sampling rate, Hz.
    trials : tuple of ndarray, each shape (samples,)
        Raw EMG of each contraction, mV.
    activation : tuple of ndarray, each shape (samples,)
        True activation of each contraction, in [0, 1].
    mvc : float
        The true MVC (expected envelope at activation 1), mV.
    muscle : str
        The muscle preset's name.

    Examples
    --------
    >>> from repro.synthetic.human import mvc_session
    >>> ses = mvc_session("triceps", n_trials=2, trial_s=1.0, seed=0)
    >>> len(ses.trials), ses.trials[0].shape, ses.mvc, ses.muscle
    (2, (1500,), 0.17, 'triceps')
    """

    fs: float
    trials: tuple
    activation: tuple
    mvc: float
    muscle: str


def mvc_session(
    muscle="anterior_deltoid", fs=1500.0, *, n_trials=3, trial_s=3.0, seed=0, effort=(0.97, 1.0), mvc=None
) -> MvcSession:
    """MVC calibration: ``n_trials`` maximal contractions of ``trial_s`` seconds each (App. C.3).

    Each trial ramps from rest to a peak effort drawn uniformly in ``effort`` (fractions of the
    true maximum) within 0.4 s, holds it, and relaxes in the last 0.3 s.

    Parameters
    ----------
    muscle : str, default "anterior_deltoid"
        Muscle preset name (:data:`MUSCLES`).
    fs : float, default 1500.0
        Sampling rate, Hz (Nyquist above 450 Hz).
    n_trials : int, default 3
        Number of contractions.
    trial_s : float, default 3.0
        Duration of each contraction, s (>= 1).
    seed : int, default 0
        Random seed.
    effort : (float, float), default (0.97, 1.0)
        Range of the peak effort, fractions of the true maximum.
    mvc : float, optional
        The true MVC, mV (default the preset's).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import linear_envelope
    >>> from repro.synthetic.human import mvc_session
    >>> ses = mvc_session("triceps", seed=0)
    >>> peaks = [linear_envelope(x, ses.fs)[int(ses.fs) :].max() for x in ses.trials]
    >>> print(f"true MVC {ses.mvc} mV; envelope peaks " + ", ".join(f"{p:.3f}" for p in peaks))
    true MVC 0.17 mV; envelope peaks 0.183, 0.184, 0.185
    """
    fs = check_sampling_rate(fs, "fs", above_hz=_BAND_HZ[1])
    n_trials = as_int(n_trials, "n_trials", minimum=1)
    trial_s = as_positive_float(trial_s, "trial_s")
    if trial_s < 1.0:
        raise ValueError(f"trial_s must be at least 1 s (ramp, hold, release), got {trial_s}")
    preset = muscle_preset(muscle)
    mvc = preset.mvc if mvc is None else as_positive_float(mvc, "mvc")
    rng = _rng(seed, "mvc", preset.name)
    lo, hi = (as_unit_interval(e, "effort") for e in effort)
    trials, acts = [], []
    for _ in range(n_trials):
        peak = float(rng.uniform(lo, hi))
        a = hold_profile([(0.05, 0.02), (trial_s - 0.35, peak), (0.3, 0.05)], fs, ramp_s=0.4)
        rec = synthesize_emg(a, fs, preset.name, mvc=mvc, seed=int(rng.integers(2**31)))
        trials.append(rec.emg)
        acts.append(a)
    return MvcSession(fs, tuple(trials), tuple(acts), float(mvc), preset.name)


@dataclass(frozen=True)
class EnduranceSession:
    """Endurance holds at the target and their truth.

    Attributes
    ----------
    fs : float
        Sampling rate, Hz.
    takes : tuple of ndarray, each shape (samples,)
        Raw EMG of each hold, mV.
    activation : tuple of ndarray, each shape (samples,)
        True activation of each hold, in [0, 1].
    hold_s : ndarray, shape (takes,)
        True time the activation stays within target +- band, s.
    t_end_s : float
        Their mean (the person's endurance time), s.
    target : float
        Held activation, fraction of MVC.
    band : float
        Half-width of the band, fraction of MVC.
    mvc : float
        The true MVC, mV.
    muscle : str
        The muscle preset's name.

    Examples
    --------
    >>> from repro.synthetic.human import endurance_session
    >>> ses = endurance_session("latissimus_dorsi", n_takes=2, t_end_s=5.0, seed=0)
    >>> len(ses.takes), ses.hold_s.round(2), round(ses.t_end_s, 2), ses.target, ses.band
    (2, array([4.91, 4.73]), 4.82, 0.3, 0.1)
    """

    fs: float
    takes: tuple
    activation: tuple
    hold_s: np.ndarray
    t_end_s: float
    target: float
    band: float
    mvc: float
    muscle: str


def endurance_session(
    muscle="anterior_deltoid",
    fs=1500.0,
    *,
    n_takes=3,
    t_end_s=None,
    target=0.3,
    band=0.1,
    spread=0.08,
    seed=0,
    mvc=None,
) -> EnduranceSession:
    """T_end calibration: holds at ``target`` MVC that end when the person gives up (App. C.3).

    Each take: 2 s rest, a 1 s ramp to the target, a hold with a slow wander (SD 0.02 activation)
    and, ``take_s = t_end_s * (1 + spread * z)`` after the ramp started, a collapse to rest within
    1 s, then 3 s of rest (``z`` centred over the takes, so the ``take_s`` average to ``t_end_s``).
    The truth ``hold_s`` is measured on the true activation (time within target +- band, as the
    paper's rule does on the envelope); the session's ``t_end_s`` is their mean, within about a
    second of the requested one.

    Parameters
    ----------
    muscle : str, default "anterior_deltoid"
        Muscle preset name (:data:`MUSCLES`).
    fs : float, default 1500.0
        Sampling rate, Hz (Nyquist above 450 Hz).
    n_takes : int, default 3
        Number of holds.
    t_end_s : float, optional
        The person's endurance time, s (default the preset's).
    target : float, default 0.3
        Held activation, fraction of MVC.
    band : float, default 0.1
        Half-width of the band, fraction of MVC.
    spread : float, default 0.08
        Relative spread of the takes' durations.
    seed : int, default 0
        Random seed.
    mvc : float, optional
        The true MVC, mV (default the preset's).

    Examples
    --------
    >>> from repro.synthetic.human import endurance_session
    >>> ses = endurance_session("triceps", n_takes=3, t_end_s=20.0, seed=0)
    >>> print(f"requested 20 s, held {ses.t_end_s:.1f} s on average over {len(ses.takes)} takes")
    requested 20 s, held 19.8 s on average over 3 takes
    """
    fs = check_sampling_rate(fs, "fs", above_hz=_BAND_HZ[1])
    n_takes = as_int(n_takes, "n_takes", minimum=1)
    preset = muscle_preset(muscle)
    t_end = preset.t_end_s if t_end_s is None else as_positive_float(t_end_s, "t_end_s")
    mvc = preset.mvc if mvc is None else as_positive_float(mvc, "mvc")
    target = as_unit_interval(target, "target")
    band = as_positive_float(band, "band")
    spread = as_positive_float(spread, "spread", allow_zero=True)
    rng = _rng(seed, "endurance", preset.name)
    z = rng.standard_normal(n_takes)
    z = z - z.mean() if n_takes > 1 else np.zeros(1)
    takes, acts, holds = [], [], []
    for i in range(n_takes):
        dur = t_end * (1.0 + spread * z[i])
        a = hold_profile([(2.0, 0.02), (dur, target), (3.0, 0.02)], fs, ramp_s=1.0)
        n = a.size
        wander_sos = signal.butter(2, 0.3, fs=fs, output="sos")
        w = signal.sosfiltfilt(wander_sos, rng.standard_normal(n))
        w *= 0.02 / max(w.std(), 1e-12)
        hold = a > target - 0.5 * band
        a = np.clip(np.where(hold, a + w * (a / target), a), 0.0, 1.0)
        inside = (a >= target - band) & (a <= target + band)
        start = int(np.argmax(inside))
        after = np.flatnonzero(~inside[start:])
        stop = start + int(after[0]) if after.size else n
        holds.append((stop - start) / fs)
        rec = synthesize_emg(a, fs, preset.name, mvc=mvc, seed=int(rng.integers(2**31)))
        takes.append(rec.emg)
        acts.append(a)
    h = np.array(holds)
    return EnduranceSession(fs, tuple(takes), tuple(acts), h, float(h.mean()), target, band, mvc, preset.name)
