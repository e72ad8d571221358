"""Paper 2's calibration of the fatigue model (App. C.3): the MVC from maximal pushes and the
endurance time T_end at 0.3 MVC, from their recordings.

The MVC (Eq. 11's divisor) is the mean of the per-trial maxima of the linear envelope of three
maximal contractions; T_end (Eq. 12) is how long a contraction is held inside a band around the
0.3 MVC target, averaged over the official takes.  :mod:`repro.fatigue.model` uses both.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro import limits
from repro._checks import as_float_array, as_positive_float, as_unit_interval, check_sampling_rate
from repro._constraints import (
    RATE_HZ,
    Array,
    Boolean,
    Collection,
    Interval,
    check_ordered,
    validate_params,
)
from repro.fatigue.model import fatigue_capacity

__all__ = ["MvcCalibration", "EnduranceCalibration", "calibrate_mvc", "calibrate_endurance"]

#: A positive finite amount (an MVC), below the library's magnitude bound.
_POSITIVE = Interval(float, 0.0, limits.MAX_MAGNITUDE, closed="neither")


@dataclass(frozen=True)
class MvcCalibration:
    """Result of :func:`calibrate_mvc`.

    Attributes
    ----------
    mvc : float
        The MVC, mean of the per-trial envelope maxima (unit of the recordings, e.g. mV).
    peaks : ndarray, shape (trials,)
        Envelope maximum of each trial.
    peak_times_s : ndarray, shape (trials,)
        Time of each maximum from the trial's start, s.
    envelopes : tuple of ndarray, each shape (samples,)
        The trials' envelopes.

    Examples
    --------
    >>> from repro.fatigue import calibrate_mvc
    >>> from repro.synthetic.human import mvc_session
    >>> ses = mvc_session("latissimus_dorsi", n_trials=2, trial_s=1.0, seed=0)
    >>> cal = calibrate_mvc(ses.trials, ses.fs)
    >>> round(cal.mvc, 3), len(cal.envelopes), cal.envelopes[0].shape
    (0.089, 2, (1500,))
    """

    mvc: float
    peaks: np.ndarray
    peak_times_s: np.ndarray
    envelopes: tuple


def _trials(recordings, name: str) -> list[np.ndarray]:
    if isinstance(recordings, np.ndarray) and recordings.ndim == 1:
        recordings = [recordings]
    elif isinstance(recordings, np.ndarray) and recordings.ndim == 2:
        recordings = list(recordings)
    scalar = isinstance(recordings, np.ndarray) and recordings.ndim == 0
    if scalar or isinstance(recordings, (str, bytes)) or not hasattr(recordings, "__iter__"):
        raise TypeError(f"{name} must be a sequence of 1-D recordings")
    trials = [as_float_array(r, f"{name}[{i}]", ndim=1, min_samples=2) for i, r in enumerate(recordings)]
    if not trials:
        raise ValueError(f"{name} must hold at least one recording")
    return trials


@validate_params({"recordings": [Collection(), Array((1, 2))], "fs": RATE_HZ, "remove_offset": Boolean()})
def calibrate_mvc(recordings, fs, *, remove_offset=True, **envelope_kwargs) -> MvcCalibration:
    """MVC from maximal-contraction trials (paper 2, App. C.3): envelope, per-trial max, mean.

    Parameters
    ----------
    recordings : sequence of ndarray, each shape (samples,), or ndarray, shape (trials, samples)
        Raw EMG trials (paper: three 3 s maximal contractions), any unit (paper: mV).
    fs : float
        Sampling rate, Hz.
    remove_offset : bool, default True
        Subtract each trial's mean first (:func:`repro.emg.remove_offset`): a DC offset would
        otherwise enter the causal high-pass as a step whose transient reads as contraction
        (a +5 offset on 0.09 mV trials gave 0.214 instead of 0.096).
    **envelope_kwargs
        Passed to :func:`repro.emg.linear_envelope` (``highpass_hz``, ``lowpass_hz``, ``order``).

    Returns
    -------
    MvcCalibration
        ``mvc`` in the recordings' unit.

    Examples
    --------
    Three synthetic maximal contractions of a triceps whose true MVC is 0.17 mV:

    >>> from repro.fatigue import calibrate_mvc
    >>> from repro.synthetic.human import mvc_session
    >>> ses = mvc_session("triceps", seed=0)
    >>> cal = calibrate_mvc(ses.trials, ses.fs)
    >>> round(cal.mvc, 3), cal.peaks.round(3), cal.peak_times_s.round(1)
    (0.184, array([0.183, 0.184, 0.185]), array([2.3, 2.3, 1.3]))
    """
    from repro.emg.envelope import linear_envelope  # lazy: keeps repro.fatigue importable alone  # noqa: PLC0415
    from repro.emg.envelope import remove_offset as _remove_offset  # noqa: PLC0415

    if not isinstance(remove_offset, bool):
        raise TypeError(f"remove_offset must be True or False, got {remove_offset!r}")
    fs = check_sampling_rate(fs, "fs")
    trials = _trials(recordings, "recordings")
    if remove_offset:
        trials = [_remove_offset(r) for r in trials]
    envs = tuple(linear_envelope(r, fs, **envelope_kwargs) for r in trials)
    peaks = np.array([e.max() for e in envs])
    if np.any(peaks <= 0):
        raise ValueError("a recording has a zero envelope (flat signal): no contraction to calibrate on")
    times = np.array([np.argmax(e) / fs for e in envs])
    return MvcCalibration(float(peaks.mean()), peaks, times, envs)


@dataclass(frozen=True)
class EnduranceCalibration:
    """Result of :func:`calibrate_endurance`.

    Attributes
    ----------
    t_end_s : float
        Endurance time, mean of the takes' durations, s.
    durations_s : ndarray, shape (takes,)
        Time each take's envelope stayed in the band, s.
    start_s : ndarray, shape (takes,)
        Entry into the band, s from the take's start.
    stop_s : ndarray, shape (takes,)
        First exit from the band after the entry, s from the take's start.
    censored : ndarray of bool, shape (takes,)
        True where the envelope never left the band (duration to the end).
    low : float
        Lower band limit in the envelope's unit, ``(target - band) * mvc``.
    high : float
        Upper band limit in the envelope's unit, ``(target + band) * mvc``.

    Examples
    --------
    A noise-free envelope that holds 0.3 MVC from 1 s to 11 s:

    >>> import numpy as np
    >>> from repro.fatigue import calibrate_endurance
    >>> env = np.r_[np.zeros(100), np.full(1000, 0.3), np.zeros(100)]  # 12 s at 100 Hz, MVC 1
    >>> cal = calibrate_endurance(env, fs=100.0, mvc=1.0)
    >>> cal.t_end_s, cal.start_s, cal.stop_s, round(cal.low, 3), round(cal.high, 3)
    (10.0, array([1.]), array([11.]), 0.2, 0.4)
    >>> round(cal.capacity, 4)  # C_F of Eq. (12) for T_end = 10 s
    0.6046
    """

    t_end_s: float
    durations_s: np.ndarray
    start_s: np.ndarray
    stop_s: np.ndarray
    censored: np.ndarray
    low: float
    high: float

    @property
    def capacity(self) -> float:
        """C_F of Eq. (12) for this endurance time (G_ref = 0.3)."""
        return fatigue_capacity(self.t_end_s)


@validate_params(
    {
        "envelope": [Array(1), Collection()],
        "fs": RATE_HZ,
        "mvc": _POSITIVE,
        "target": Interval(float, 0.0, 1.0, closed="neither"),
        "band": Interval(float, 0.0, 1.0, closed="neither"),
    }
)
def calibrate_endurance(envelope, fs, mvc, target=0.3, band=0.1) -> EnduranceCalibration:
    """Endurance time T_end: how long the envelope stays within (target +- band) MVC (App. C.3).

    The hold starts when the envelope first enters the band and ends when it first leaves it
    afterwards (the paper's online rule: "when the linear envelope goes below the low or high
    threshold, the system saves the time"); the takes' durations are averaged.

    Parameters
    ----------
    envelope : ndarray, shape (samples,), or sequence of them
        One take's linear envelope or a sequence of takes (paper: three).
    fs : float
        Sampling rate, Hz.
    mvc : float
        The muscle's MVC (> 0), unit of the envelope.
    target : float, default 0.3
        Target activation (paper: 0.3 of MVC).
    band : float, default 0.1
        Half-width of the band in activation units (paper: +-0.1).

    Returns
    -------
    EnduranceCalibration

    Examples
    --------
    Synthetic 0.3 MVC holds of a person whose endurance time is 20 s (truth: 19.8 s held on
    average), measured on their envelopes:

    >>> from repro.emg import linear_envelope
    >>> from repro.fatigue import calibrate_endurance
    >>> from repro.synthetic.human import endurance_session
    >>> ses = endurance_session("triceps", t_end_s=20.0, seed=0)
    >>> envelopes = [linear_envelope(x, ses.fs) for x in ses.takes]
    >>> cal = calibrate_endurance(envelopes, ses.fs, mvc=ses.mvc)
    >>> round(ses.t_end_s, 1), round(cal.t_end_s, 1), cal.censored.tolist()
    (19.8, 19.8, [False, False, False])
    """
    fs = check_sampling_rate(fs, "fs")
    mvc = as_positive_float(mvc, "mvc")
    target = as_unit_interval(target, "target")
    band = as_positive_float(band, "band")
    # the band (target -+ band) must stay within [0, 1] MVC: one rule for ordered ranges
    check_ordered("calibrate_endurance", "band", band, "target", target, strict=False)
    check_ordered("calibrate_endurance", "target + band", target + band, "1", 1.0, strict=False)
    takes = _trials(envelope, "envelope")
    low, high = (target - band) * mvc, (target + band) * mvc
    durations, starts, stops, censored = [], [], [], []
    for i, env in enumerate(takes):
        inside = (env >= low) & (env <= high)
        if not inside.any():
            raise ValueError(f"envelope take {i} never enters the band [{low:g}, {high:g}]")
        start = int(np.argmax(inside))
        outside_after = np.flatnonzero(~inside[start:])
        if outside_after.size:
            stop, cens = start + int(outside_after[0]), False
        else:
            stop, cens = env.size, True
        starts.append(start / fs)
        stops.append(stop / fs)
        durations.append((stop - start) / fs)
        censored.append(cens)
    d = np.array(durations)
    return EnduranceCalibration(
        float(d.mean()), d, np.array(starts), np.array(stops), np.array(censored), float(low), float(high)
    )
