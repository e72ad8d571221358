"""MYO-like synthetic sEMG of a paper 1 teaching session, with the fatigue truth beside it.

Signal model (ours; paper 1 gives none).  Trial i of a :class:`repro.synthetic.session.TeachingSession`
has latent fatigue F_i in [0, 1], duration T_i and N_i = round(T_i fs) samples at fs (MYO: 200 Hz).

* Spectrum.  The unfatigued power spectral density is a motor-unit-action-potential shape
  (Shwedyk et al. 1977) plus a small low-frequency component (movement and firing-rate modulation):

      S0(f) = (1 - lam) M(f) / Z1 + lam L(f) / Z2,
      M(f) = f_h^4 f^2 / ((f^2 + f_l^2)(f^2 + f_h^2)^2),   L(f) = 1 / (1 + (f / f_lo)^4),

  each part normalised (Z1, Z2) to unit power on [0, fs/2].  Defaults f_l = 45 Hz, f_h = 250 Hz, lam = 0.025,
  f_lo = 4 Hz put about 3 % / 25 % / 72 % of the power below 10 Hz / in 10-50 Hz / above 50 Hz at
  200 Hz, like the real MYO recording in ``data/myo-readings-12345-1`` (fist contractions).
* Fatigue (i) compresses the spectrum (conduction velocity falls; Lindstrom & Magnusson 1977,
  De Luca 1984): the MUAP part becomes M(f / c_i), c_i = 1 - kappa F_i, renormalised on [0, fs/2],
  so median and mean frequency fall; (ii) raises the amplitude (recruitment; Petrofsky): rms gain
  G_i = (1 + rho F_i) exp(s_g z_i), z_i ~ N(0, 1); (iii) raises the low-frequency share (motor-unit
  synchronisation): lam_i = lam (1 + eta F_i), L itself not compressed.  All three raise the
  amplitude of the [0, 10) Hz band, the paper's fatigue feature.  Defaults kappa = 0.3, rho = 0.4,
  eta = 2, s_g = 0.05: from F = 0 to F = 1 the median frequency falls 65.4 -> 57.3 Hz (-12 %) and
  the low-band rms rises x2.35.
* Channels.  Eight unit-variance Gaussian processes with PSD S_i (white noise shaped in the
  frequency domain), mixed with the fixed ring cross-talk matrix of the armband (each channel plus
  ``crosstalk`` times its two neighbours, rows normalised: same PSD on every channel), scaled by the
  fixed channel gains (column 1 -- the MYO's *second* channel, the biceps in paper 1 -- is the
  largest), by ``amplitude`` (counts), by G_i and by the demonstration's activation envelope
  e(s) = base + (1 - base) sum_k exp(-((s - s_k) / 0.07)^2) over normalised time s = t / T_i, bursts
  s_k = 0.17, 0.5, 0.83 (poking A, B and C).  Then the device's DC offset is added and, optionally,
  the signal is rounded and clipped to int8 [-128, 127] like the MYO.

Randomness: every draw of trial i comes from ``session.rng("semg", i)`` (z_i first, then the noise),
so one seed gives a trial's sEMG and -- through ``repro.synthetic.demonstrations`` -- its joints.

Channel convention: arrays are (samples, 8); column 1 (0-based, :data:`BICEPS_CHANNEL`) is the paper's
"second channel" and is labelled "channel 2" in figures.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int, check_sampling_rate
from repro._constraints import (
    EDGES_HZ,
    PATH,
    RATE_HZ,
    SEED,
    Array,
    Boolean,
    Instance,
    Interval,
    Vector,
    check_ordered,
    validate_params,
    validated_fields,
)
from repro.synthetic.session import TeachingSession, make_session

__all__ = [
    "BICEPS_CHANNEL",
    "N_CHANNELS",
    "MYO_RATE_HZ",
    "SemgParams",
    "SemgSession",
    "model_psd",
    "spectral_truth",
    "semg_trial",
    "semg_session",
    "write_cache",
]

#: 0-based column of the biceps channel (the MYO's second channel, "channel 2" in figures).
BICEPS_CHANNEL = 1
#: channels of the MYO armband.
N_CHANNELS = 8
#: the MYO's sEMG sampling rate, Hz.
MYO_RATE_HZ = 200.0


@validated_fields(
    {
        "f_l": Interval(float, 0.0, 1e4, closed="right"),
        "f_h": Interval(float, 0.0, 1e4, closed="right"),
        "low_fraction": Interval(float, 0.0, 1.0, closed="left"),
        "f_lo": Interval(float, 0.0, 1e4, closed="right"),
        "eta": Interval(float, 0.0, 100.0),
        "kappa": Interval(float, 0.0, 1.0, closed="left"),
        "rho": Interval(float, 0.0, 100.0),
        "gain_jitter": Interval(float, 0.0, 10.0),
        "amplitude": Interval(float, 0.0, 1e6, closed="right"),
        "envelope_base": Interval(float, 0.0, 1.0),
        "bursts": Vector(None, 0.0, 1.0),
        "channel_gains": Vector(N_CHANNELS, 0.0, 100.0),
        "crosstalk": Interval(float, 0.0, 1.0),
        "dc_offset": Interval(float, -1e4, 1e4),
    }
)
@dataclass(frozen=True)
class SemgParams:
    """Parameters of the synthetic sEMG model (see the module docstring; frequencies in Hz).

    Every field is checked on construction (finite, within its range, ``f_l < f_h``), so a bad
    set of parameters never reaches the generator.

    Examples
    --------
    >>> from repro.synthetic.semg import SemgParams, model_psd
    >>> p = SemgParams(amplitude=30.0)
    >>> p.f_l, p.f_h, p.amplitude
    (45.0, 250.0, 30.0)
    """

    f_l: float = 45.0
    f_h: float = 250.0
    low_fraction: float = 0.025
    f_lo: float = 4.0
    eta: float = 2.0  # relative rise of the low-frequency share at full fatigue
    kappa: float = 0.3  # spectral compression at full fatigue: c = 1 - kappa F
    rho: float = 0.4  # relative rms rise at full fatigue
    gain_jitter: float = 0.05  # log-normal trial-to-trial rms spread
    amplitude: float = 22.0  # rms of the biceps channel at full activation, counts
    envelope_base: float = 0.35
    bursts: tuple[float, ...] = (0.17, 0.5, 0.83)
    channel_gains: tuple[float, ...] = (0.45, 1.0, 0.55, 0.3, 0.25, 0.3, 0.4, 0.5)
    crosstalk: float = 0.15
    dc_offset: float = -0.7  # counts, as in the real MYO recording

    def __post_init__(self):
        check_ordered("SemgParams", "f_l", self.f_l, "f_h", self.f_h)


_FATIGUE = Interval(float, 0.0, 1.0)
_PARAMS = [Instance(SemgParams), None]
_SESSION = Instance(TeachingSession, example=make_session)


def _components(f, p: SemgParams):
    f = np.asarray(f, dtype=float)
    muap = p.f_h**4 * f**2 / ((f**2 + p.f_l**2) * (f**2 + p.f_h**2) ** 2)
    low = 1.0 / (1.0 + (f / p.f_lo) ** 4)
    return muap, low


def _grid(fs: float, n: int = 4001) -> np.ndarray:
    return np.linspace(0.0, fs / 2.0, n)


@validate_params(
    {
        "f": [Array((0, 1, 2)), Interval(float, 0.0, limits.MAX_RATE_HZ)],
        "fatigue": _FATIGUE,
        "fs": RATE_HZ,
        "params": _PARAMS,
    }
)
def model_psd(f, fatigue: float, fs: float = MYO_RATE_HZ, params: SemgParams | None = None) -> np.ndarray:
    """Model PSD S_i(f) at frequencies ``f`` (Hz) for fatigue level ``fatigue`` in [0, 1].

    Normalised so that it integrates to 1 over [0, fs/2] (unit variance per Hz of one-sided
    spectrum); multiply by the rms^2 for the spectrum of a channel.

    Parameters
    ----------
    f : frequencies, Hz (any shape).
    fatigue : latent fatigue F in [0, 1].
    fs : sampling rate, Hz (the normalisation band is [0, fs/2]).
    params : model parameters (default :class:`SemgParams`).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.semg import model_psd
    >>> f = np.linspace(0.0, 100.0, 2001)
    >>> rested, tired = model_psd(f, 0.0), model_psd(f, 1.0)
    >>> def median(psd):
    ...     c = np.cumsum(psd)
    ...     return f[np.searchsorted(c, c[-1] / 2)]
    ...
    >>> print(f"median frequency {median(rested):.1f} Hz rested, {median(tired):.1f} Hz fatigued")
    median frequency 65.4 Hz rested, 57.3 Hz fatigued
    """
    p = params or SemgParams()
    fs = check_sampling_rate(fs)
    F = float(fatigue)
    if not 0 <= F <= 1:
        raise ValueError(f"fatigue must lie in [0, 1], got {fatigue!r}")
    c = 1.0 - p.kappa * F
    lam = min(p.low_fraction * (1.0 + p.eta * F), 0.9)
    g = _grid(fs)
    f = np.asarray(f, dtype=float)
    # only the MUAP part compresses (conduction velocity); each part has unit power on [0, fs/2]
    muap_c, _ = _components(g / c, p)
    _, low_g = _components(g, p)
    muap_f, _ = _components(f / c, p)
    _, low_f = _components(f, p)
    return (1 - lam) * muap_f / np.trapezoid(muap_c, g) + lam * low_f / np.trapezoid(low_g, g)


@validate_params({"session": _SESSION, "fs": RATE_HZ, "params": _PARAMS, "edges": EDGES_HZ})
def spectral_truth(
    session: TeachingSession, fs: float = MYO_RATE_HZ, params: SemgParams | None = None, edges=(10.0, 50.0)
) -> pd.DataFrame:
    """The truth per trial: fatigue, compression, expected median/mean frequency, band power fractions.

    Columns: ``trial``, ``fatigue``, ``duration_s``, ``compression`` (c_i), ``median_frequency_hz``
    and ``mean_frequency_hz`` of the model PSD on [0, fs/2], ``band_fraction_<b>`` (share of the
    power in band b of :func:`repro.emg.subbands` with ``edges``) and ``band_rms_<b>`` (expected
    rms of band b of the biceps channel at full activation, counts, before the trial's gain jitter,
    i.e. with G = 1 + rho F).

    Examples
    --------
    >>> from repro.synthetic.semg import spectral_truth
    >>> from repro.synthetic.session import make_session
    >>> truth = spectral_truth(make_session(0))
    >>> truth.shape[0]
    30
    >>> print(truth[["trial", "fatigue"]].iloc[[0, -1]].round(3).to_string(index=False))
     trial  fatigue
         1    0.001
        30    0.999
    """
    p = params or SemgParams()
    fs = check_sampling_rate(fs)
    g = _grid(fs)
    bounds = (0.0, *[float(e) for e in edges], fs / 2.0)
    rows = []
    for trial, fat, dur in zip(session.trials, session.fatigue, session.durations_s):
        s = model_psd(g, fat, fs, p)
        cum = np.concatenate([[0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(g))])
        row = {
            "trial": int(trial),
            "fatigue": float(fat),
            "duration_s": float(dur),
            "compression": 1.0 - p.kappa * float(fat),
            "median_frequency_hz": float(np.interp(0.5 * cum[-1], cum, g)),
            "mean_frequency_hz": float(np.trapezoid(g * s, g) / cum[-1]),
        }
        rms = p.amplitude * p.channel_gains[BICEPS_CHANNEL] * (1 + p.rho * float(fat))
        for b in range(len(bounds) - 1):
            frac = float(np.interp(bounds[b + 1], g, cum) - np.interp(bounds[b], g, cum)) / cum[-1]
            row[f"band_fraction_{b}"] = frac
            row[f"band_rms_{b}"] = rms * np.sqrt(frac)
        rows.append(row)
    return pd.DataFrame(rows)


def _mixing(p: SemgParams) -> np.ndarray:
    m = np.eye(N_CHANNELS)
    for c in range(N_CHANNELS):
        m[c, (c - 1) % N_CHANNELS] = m[c, (c + 1) % N_CHANNELS] = p.crosstalk
    return m / np.linalg.norm(m, axis=1, keepdims=True)


def _envelope(n: int, p: SemgParams) -> np.ndarray:
    s = (np.arange(n) + 0.5) / n
    bursts = sum(np.exp(-(((s - sk) / 0.07) ** 2)) for sk in p.bursts)
    return p.envelope_base + (1.0 - p.envelope_base) * bursts


@validate_params(
    {
        "session": _SESSION,
        "trial": Interval(int, 1, limits.MAX_TRIALS),
        "fs": RATE_HZ,
        "quantize": Boolean(),
        "params": _PARAMS,
    }
)
def semg_trial(
    session: TeachingSession,
    trial: int,
    fs: float = MYO_RATE_HZ,
    *,
    quantize: bool = True,
    params: SemgParams | None = None,
) -> np.ndarray:
    """Synthetic sEMG of one trial (1-based), shaped (samples, 8).

    Parameters
    ----------
    session : the teaching session (fatigue, duration and random stream of each trial).
    trial : 1-based trial number.
    fs : sampling rate, Hz (MYO: 200).
    quantize : round and clip to int8 like the MYO (returns int8); else float64 counts.
    params : model parameters (default :class:`SemgParams`).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.synthetic.semg import semg_trial
    >>> from repro.synthetic.session import make_session
    >>> s = make_session(0)
    >>> x = semg_trial(s, 1)
    >>> x.shape == (int(round(s.durations_s[0] * 200)), 8), x.dtype, int(np.abs(x).max()) <= 128
    (True, dtype('int8'), True)
    >>> bool(np.array_equal(x, semg_trial(s, 1)))
    True
    """
    if not isinstance(session, TeachingSession):
        raise TypeError(f"session must be a TeachingSession (make_session), got {type(session).__name__}")
    p = params or SemgParams()
    fs = check_sampling_rate(fs)
    i = session.trial_index(trial)
    n = int(round(float(session.durations_s[i]) * fs))
    if n < 16:
        raise ValueError(f"trial {trial} lasts {session.durations_s[i]:.3g} s: too short at fs={fs:g} Hz")
    fat = float(session.fatigue[i])
    rng = session.rng("semg", trial)
    gain = (1.0 + p.rho * fat) * np.exp(p.gain_jitter * rng.standard_normal())
    white = rng.standard_normal((n, N_CHANNELS))
    freqs = np.fft.rfftfreq(n, d=1.0 / fs)
    h = np.sqrt(model_psd(freqs, fat, fs, p))
    # scale the shaping filter to unit output variance: Parseval over the two-sided spectrum
    weights = np.full(freqs.size, 2.0)
    weights[0] = 1.0
    if n % 2 == 0:
        weights[-1] = 1.0
    h /= np.sqrt(np.sum(weights * h**2) / n)
    coloured = np.fft.irfft(np.fft.rfft(white, axis=0) * h[:, None], n=n, axis=0)
    x = coloured @ _mixing(p).T
    x *= (_envelope(n, p) * p.amplitude * gain)[:, None] * np.asarray(p.channel_gains)[None, :]
    x += p.dc_offset
    if quantize:
        return np.clip(np.round(x), -128, 127).astype(np.int8)
    return x


@dataclass(frozen=True)
class SemgSession:
    """Synthetic sEMG of a whole teaching session and its truth.

    Attributes
    ----------
    recordings : tuple of (samples_i, 8) arrays, one per trial (int8 if quantised).
    fs : sampling rate, Hz.
    truth : :func:`spectral_truth` of the session (one row per trial).
    onset_trial : the true onset of fatigue, trials.
    session : the :class:`TeachingSession`.
    params : the model parameters.
    biceps_channel : 0-based column of the biceps (:data:`BICEPS_CHANNEL`).

    Examples
    --------
    >>> from repro.synthetic.semg import semg_session
    >>> ses = semg_session(0, max_duration_s=2.0)
    >>> len(ses.recordings), ses.fs, ses.biceps_channel, ses.recordings[0].shape[1]
    (30, 200.0, 1, 8)
    >>> ses.truth.columns[:4].tolist()
    ['trial', 'fatigue', 'duration_s', 'compression']
    """

    recordings: tuple
    fs: float
    truth: pd.DataFrame
    onset_trial: float
    session: TeachingSession
    params: SemgParams = field(default_factory=SemgParams)
    biceps_channel: int = BICEPS_CHANNEL

    @property
    def trials(self) -> np.ndarray:
        """(n_trials,) 1-based trial numbers of the session."""
        return self.session.trials


@validate_params(
    {
        "session": [_SESSION, SEED],
        "fs": RATE_HZ,
        "quantize": Boolean(),
        "params": _PARAMS,
        "max_duration_s": [Interval(float, 0.0, limits.MAX_DURATION_S, closed="right"), None],
    }
)
def semg_session(
    session: TeachingSession | int,
    fs: float = MYO_RATE_HZ,
    *,
    quantize: bool = True,
    params: SemgParams | None = None,
    max_duration_s: float | None = None,
) -> SemgSession:
    """Synthetic sEMG of every trial of ``session`` (a TeachingSession, or a seed for make_session).

    The signal model of the module docstring, trial by trial (:func:`semg_trial`).

    Parameters
    ----------
    session : TeachingSession or int
        A :class:`TeachingSession`, or a seed (int >= 0) for :func:`make_session`.
    fs : float, default 200.0
        Sampling rate, Hz (MYO: 200).
    quantize : bool, default True
        Round and clip to int8 like the MYO.
    params : SemgParams or None, default None
        Model parameters (None: :class:`SemgParams`).
    max_duration_s : float or None, default None
        Keep only the first ``max_duration_s`` s of each trial (quick notebook runs); the truth is
        unchanged.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.emg import aie_aif
    >>> from repro.synthetic.semg import semg_session
    >>> ses = semg_session(0, max_duration_s=4.0)  # each trial cut to 4 s for the example
    >>> low = [aie_aif(x[:, [1]], 200.0).query("band == 0").aie.mean() for x in ses.recordings]
    >>> print(f"AIE of the < 10 Hz band, biceps: trial 1 {low[0]:.2f}, trial 30 {low[-1]:.2f}")
    AIE of the < 10 Hz band, biceps: trial 1 2.76, trial 30 4.64
    """
    if not isinstance(session, TeachingSession):
        session = make_session(as_int(session, "session", minimum=0))
    p = params or SemgParams()
    fs = check_sampling_rate(fs)
    recs = []
    for t in session.trials:
        x = semg_trial(session, int(t), fs, quantize=quantize, params=p)
        if max_duration_s is not None:
            keep = int(round(float(max_duration_s) * fs))
            if keep < 16:
                raise ValueError(f"max_duration_s={max_duration_s!r} keeps fewer than 16 samples")
            x = x[:keep]
        recs.append(x)
    return SemgSession(
        recordings=tuple(recs),
        fs=fs,
        truth=spectral_truth(session, fs, p),
        onset_trial=session.onset_trial,
        session=session,
        params=p,
    )


@validate_params({"data_dir": PATH, "seed": SEED})
def write_cache(data_dir: Path, seed: int = 0) -> list[Path]:
    """Write the seed's session as ``semg_session_seed<seed>.npy`` and its truth as ``..._truth.csv``.

    The .npy holds an int8 array (samples, 9): the 8 quantised channels at 200 Hz and the 1-based
    trial number, trials concatenated in order (about 1.2 MB for 30 trials).  ``.npy`` has no
    timestamp, so the files are byte-identical for a seed.

    Examples
    --------
    >>> import tempfile
    >>> from repro.synthetic.semg import write_cache
    >>> d = tempfile.TemporaryDirectory()
    >>> [p.name for p in write_cache(d.name, seed=0)]
    ['semg_session_seed0.npy', 'semg_session_seed0_truth.csv']
    >>> d.cleanup()
    """
    seed = as_int(seed, "seed", minimum=0)
    data = semg_session(seed)
    stacked = np.concatenate(
        [
            np.column_stack([rec, np.full(len(rec), t, dtype=np.int8)])
            for t, rec in zip(data.trials, data.recordings)
        ]
    )
    out = Path(data_dir)
    out.mkdir(parents=True, exist_ok=True)
    arr_path = out / f"semg_session_seed{seed}.npy"
    np.save(arr_path, stacked.astype(np.int8))
    truth = data.truth.assign(onset_trial=data.onset_trial)
    truth_path = out / f"semg_session_seed{seed}_truth.csv"
    truth.to_csv(truth_path, index=False, float_format="%.10g")
    return [arr_path, truth_path]
