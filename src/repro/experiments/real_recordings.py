"""Paper 1's subband features on real sustained contractions that no one here recorded.

Three Backyard Brains (hobby amplifier, audio WAV) recordings of one sustained contraction each,
from E. C. McKiernan's *electrophys* practicals (data CC0; ``data/real/README.md``).  Each is read
through :func:`repro.io.read_recording`; its hold (the sustained contraction) is found from the
envelope; paper 1's subband AIE/AIF (Sec. 2, Figs. 1-2: bands < 10, 10-50, > 50 Hz, 2 s windows,
DESA-1) are computed over the hold at the native rate and after resampling to the MYO's 200 Hz;
and the low band's AIF is fitted with a straight line over the hold: its slope, with a 95 %
confidence interval (ordinary least squares, Student t with n - 2 degrees of freedom; the
windows are treated as independent, which the interval assumes).  The median frequency of the
whole signal (Welch, 2 s windows) is fitted the same way as the classic fatigue index beside it.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from repro import limits
from repro._checks import as_positive_float
from repro._constraints import DURATION_S, PATH, RATE_HZ, Array, Boolean, Instance, Interval, validate_params
from repro.emg.features import aie_aif
from repro.emg.spectral import median_frequency
from repro.experiments.claims import Claim
from repro.io import Recording, read_recording
from repro.paths import DATA

__all__ = [
    "REAL_RECORDINGS",
    "HOLD_THRESHOLD",
    "Trend",
    "find_hold",
    "trend",
    "hold_features",
    "RealStudy",
    "real_recordings_study",
    "real_recordings_claims",
    "finding_sentence",
]

#: The recordings of ``data/real/``: file -> (subject, muscle, task as the source names it).
REAL_RECORDINGS = {
    "S10_EMG_bicep_sustainedMax.wav": ("S10", "biceps", "sustained maximal contraction"),
    "S10_EMG_calf_sustainedMax.wav": ("S10", "calf", "sustained maximal contraction"),
    "S6_EMG_calf_sustained.wav": ("S6", "calf", "sustained contraction"),
}

#: The hold is where the 0.25 s RMS envelope exceeds this share of its 95th percentile.
HOLD_THRESHOLD = 0.2
_ENVELOPE_S = 0.25
_MARGIN_S = 0.5  # trimmed at each end of the hold: the rise and the release are not the hold
BANDS = ("low", "mid", "high")


@dataclass(frozen=True)
class Trend:
    """A straight-line fit ``y = intercept + slope * t`` with the slope's 95 % confidence interval.

    Parameters
    ----------
    slope : float
        Slope, unit of y per unit of t (Hz/s for an AIF over time in s).
    low, high : float
        The slope's 95 % confidence interval.
    intercept : float
        Value at t = 0, unit of y.
    n : int
        Finite points fitted.

    Examples
    --------
    >>> fit = trend([0, 1, 2, 3, 4], [1.0, 0.9, 0.8, 0.75, 0.6])
    >>> round(fit.slope, 3), fit.n, fit.falls
    (-0.095, 5, True)
    """

    slope: float
    low: float
    high: float
    intercept: float
    n: int

    @property
    def falls(self) -> bool:
        """The whole 95 % interval lies below zero."""
        return self.high < 0


@validate_params({"t": Array(1, allow_nan=True), "y": Array(1, allow_nan=True)})
def trend(t, y) -> Trend:
    """OLS slope of ``y`` on ``t`` with its 95 % interval (Student t, n - 2 degrees of freedom).

    Parameters
    ----------
    t, y : array_like
        1-D, the same shape; points where either is NaN are left out (at least 3 must remain).

    Returns
    -------
    Trend
        Slope, interval, intercept and the number of points.

    Examples
    --------
    >>> fit = trend([0.0, 1.0, 2.0, 3.0], [2.0, 2.5, 3.0, 3.5])
    >>> fit.slope, fit.intercept, fit.falls
    (0.5, 2.0, False)
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if t.shape != y.shape:
        raise ValueError(f"trend: y of shape {y.shape} is not allowed; it must have the shape of t {t.shape}")
    keep = np.isfinite(t) & np.isfinite(y)
    if keep.sum() < 3:
        raise ValueError(f"a trend needs at least 3 finite points, got {int(keep.sum())}")
    fit = stats.linregress(t[keep], y[keep])
    half = stats.t.ppf(0.975, keep.sum() - 2) * fit.stderr
    return Trend(
        float(fit.slope),
        float(fit.slope - half),
        float(fit.slope + half),
        float(fit.intercept),
        int(keep.sum()),
    )


def _example_recording() -> Recording:
    """8 s of seeded noise at 200 Hz with a 6 s hold in the middle (for the parameter test)."""
    rng = np.random.default_rng(0)
    scale = np.r_[np.full(200, 0.05), np.ones(1200), np.full(200, 0.05)]
    return Recording(
        rng.standard_normal((1600, 1)) * scale[:, None], np.zeros(1600, dtype=int), 200.0, Path("hold")
    )


_RECORDING = Instance(Recording, example=_example_recording)
_CHANNEL = Interval(int, 0, limits.MAX_CHANNELS - 1)


@validate_params({"rec": _RECORDING, "channel": _CHANNEL})
def find_hold(rec: Recording, channel: int = 0) -> slice:
    """The sustained contraction: the span where the envelope exceeds :data:`HOLD_THRESHOLD` of its peak.

    The envelope is the RMS of 0.25 s blocks (mean removed per block); its "peak" is its 95th
    percentile (robust to a spike).  The hold runs from the first to the last block above the
    threshold, less 0.5 s at each end.

    Parameters
    ----------
    rec : Recording
        A recording (:func:`repro.io.read_recording`).
    channel : int, default 0
        0-based channel to look at.

    Returns
    -------
    slice
        Sample indices of the hold (``ValueError`` if shorter than 4 s).

    Examples
    --------
    >>> import numpy as np
    >>> from pathlib import Path
    >>> from repro.io import Recording
    >>> scale = np.r_[np.full(200, 0.05), np.ones(1200), np.full(200, 0.05)]   # 6 s hold at 200 Hz
    >>> x = np.random.default_rng(0).standard_normal((1600, 1)) * scale[:, None]
    >>> find_hold(Recording(x, np.zeros(1600, dtype=int), 200.0, Path("hold")))
    slice(300, 1300, None)
    """
    if channel >= rec.emg.shape[1]:
        raise ValueError(
            f"find_hold: channel={channel} is not allowed; it must be below the recording's "
            f"{rec.emg.shape[1]} channel(s)"
        )
    x = np.asarray(rec.emg[:, channel], dtype=float)
    n = max(1, int(round(_ENVELOPE_S * rec.fs)))
    blocks = x[: x.size // n * n].reshape(-1, n)
    rms = np.sqrt(np.mean((blocks - blocks.mean(axis=1, keepdims=True)) ** 2, axis=1))
    above = np.flatnonzero(rms > HOLD_THRESHOLD * np.percentile(rms, 95))
    margin = int(round(_MARGIN_S * rec.fs))
    start, stop = (above[0] * n + margin, (above[-1] + 1) * n - margin) if above.size else (0, 0)
    if stop - start < 4 * rec.fs:
        raise ValueError(
            f"{rec.path}: no hold of at least 4 s above {HOLD_THRESHOLD:g} of the envelope's peak"
        )
    return slice(int(start), int(stop))


@validate_params(
    {
        "rec": _RECORDING,
        "hold": Instance(slice, example=lambda: slice(0, 1600)),
        "fs": [RATE_HZ, None],
        "window_s": DURATION_S,
    }
)
def hold_features(rec: Recording, hold: slice, *, fs=None, window_s: float = 2.0) -> pd.DataFrame:
    """Paper 1's AIE/AIF per window and band over ``hold``.

    Parameters
    ----------
    rec : Recording
        The recording; its first channel is analysed.
    hold : slice
        Samples of the hold (:func:`find_hold`).
    fs : float, optional
        Resample the hold to this rate first, Hz (None: the native rate).
    window_s : float, default 2.0
        Feature window, s.

    Returns
    -------
    pandas.DataFrame
        Columns ``band`` (low/mid/high), ``band_low_hz``, ``band_high_hz``, ``t_mid_s`` (window
        centre within the hold, s), ``aie``, ``aif_hz``, ``invalid_fraction``, ``fs_hz``.

    Examples
    --------
    >>> from repro.io import read_recording
    >>> from repro.paths import DATA
    >>> rec = read_recording(DATA / "real" / "S10_EMG_bicep_sustainedMax.wav")   # 44.1 kHz WAV
    >>> table = hold_features(rec, find_hold(rec), fs=200.0)
    >>> table.shape, table.band.iloc[:3].tolist()
    ((27, 8), ['low', 'mid', 'high'])
    """
    window_s = as_positive_float(window_s, "window_s")
    part = rec.select([0])
    part = Recording(part.emg[hold], part.labels[hold], part.fs, part.path, part.channels, part.units)
    if fs is not None:
        part = part.resample(fs)
    table = aie_aif(part, window_s=window_s)
    edges = (0.0, 10.0, 50.0, part.fs / 2)
    return pd.DataFrame(
        {
            "band": [BANDS[b] for b in table.band],
            "band_low_hz": [edges[b] for b in table.band],
            "band_high_hz": [edges[b + 1] for b in table.band],
            "t_mid_s": table.t_start.to_numpy() + window_s / 2,
            "aie": table.aie.to_numpy(),
            "aif_hz": table.aif.to_numpy(),
            "invalid_fraction": table.invalid_fraction.to_numpy(),
            "fs_hz": part.fs,
        }
    )


@dataclass(frozen=True)
class RealStudy:
    """What :func:`real_recordings_study` found: the windows, the median frequencies and the trends.

    Parameters
    ----------
    windows : pandas.DataFrame
        :func:`hold_features` of each recording at its native rate and at 200 Hz (with
        ``recording`` and ``rate`` columns).
    median_frequency : pandas.DataFrame
        ``recording``, ``t_mid_s`` (s), ``mdf_hz``: the median frequency per window of the hold.
    trends : pandas.DataFrame
        One row per recording, rate and band (and the median frequency): ``slope_hz_per_s``,
        ``ci_low_hz_per_s``, ``ci_high_hz_per_s``, ``windows``, ``falls`` ...

    Examples
    --------
    >>> study = real_recordings_study(quick=True)  # doctest: +SKIP
    >>> study.trends.band.unique().tolist()  # doctest: +SKIP
    ['low', 'mid', 'high', 'median frequency']
    >>> import pandas as pd
    >>> empty = RealStudy(pd.DataFrame(), pd.DataFrame(), pd.DataFrame())
    >>> sorted(vars(empty))
    ['median_frequency', 'trends', 'windows']
    """

    windows: pd.DataFrame
    median_frequency: pd.DataFrame
    trends: pd.DataFrame


def _one(name: str, rates, window_s: float, folder):
    rec = read_recording(folder / name)
    hold = find_hold(rec)
    subject, muscle, task = REAL_RECORDINGS[name]
    frames, rows = [], []
    for rate in rates:
        label = "native" if rate is None else f"{rate:g} Hz"
        table = hold_features(rec, hold, fs=rate, window_s=window_s).assign(recording=name, rate=label)
        frames.append(table)
        for band in BANDS:
            b = table[table.band == band]
            fit = trend(b.t_mid_s, b.aif_hz)
            rows.append(_row(name, subject, muscle, task, rec, hold, b, fit, band, table.rate.iloc[0]))
    mdf = median_frequency(rec.emg[hold, 0].astype(float), rec.fs, window_s=window_s)
    fit = trend(mdf.t_start + window_s / 2, mdf.frequency)
    rows.append(_row(name, subject, muscle, task, rec, hold, None, fit, "median frequency", "native"))
    mdf_frame = pd.DataFrame(
        {"recording": name, "t_mid_s": mdf.t_start + window_s / 2, "mdf_hz": mdf.frequency}
    )
    return pd.concat(frames, ignore_index=True), mdf_frame, rows


def _row(name, subject, muscle, task, rec, hold, b, fit: Trend, band: str, rate: str) -> dict:
    return {
        "recording": name,
        "subject": subject,
        "muscle": muscle,
        "task": task,
        "fs_file_hz": rec.fs,
        "hold_start_s": hold.start / rec.fs,
        "hold_stop_s": hold.stop / rec.fs,
        "rate": rate,
        "band": band,
        "mean_hz": float("nan") if b is None else float(b.aif_hz.mean()),
        "slope_hz_per_s": fit.slope,
        "ci_low_hz_per_s": fit.low,
        "ci_high_hz_per_s": fit.high,
        "windows": fit.n,
        "falls": fit.falls,
    }


@validate_params({"quick": Boolean(), "window_s": DURATION_S, "folder": [PATH, None]})
def real_recordings_study(*, quick: bool = False, window_s: float = 2.0, folder=None) -> RealStudy:
    """Every recording of :data:`REAL_RECORDINGS`, read, cut to its hold and analysed.

    ``windows`` holds :func:`hold_features` of each recording at its native rate and at 200 Hz
    (``recording``, ``rate`` columns); ``median_frequency`` the median frequency per 2 s window of
    the hold at the native rate; ``trends`` one row per recording, rate and band (and the median
    frequency) with the slope, its 95 % interval and whether it falls.  ``quick`` reads the first
    recording only.

    Examples
    --------
    >>> from repro.experiments.real_recordings import real_recordings_study, finding_sentence
    >>> study = real_recordings_study(quick=True)  # doctest: +SKIP
    >>> finding_sentence(study.trends)  # doctest: +SKIP
    """
    folder = DATA / "real" if folder is None else Path(folder)
    names = list(REAL_RECORDINGS)[:1] if quick else list(REAL_RECORDINGS)
    parts = [_one(name, (None, 200.0), window_s, folder) for name in names]
    return RealStudy(
        windows=pd.concat([w for w, _, _ in parts], ignore_index=True),
        median_frequency=pd.concat([m for _, m, _ in parts], ignore_index=True),
        trends=pd.DataFrame([r for _, _, rows in parts for r in rows]),
    )


def _low(trends: pd.DataFrame, rate: str, band: str = "low") -> pd.DataFrame:
    return trends[(trends.band == band) & (trends.rate == rate)]


def _verdict(rows: pd.DataFrame) -> str:
    n = int(rows.falls.sum())
    return "falls in all" if n == len(rows) else ("falls in none" if n == 0 else f"falls in {n}")


def _slopes(rows: pd.DataFrame) -> str:
    return "; ".join(
        f"{r.muscle} {r.subject} {r.slope_hz_per_s:+.3f} [{r.ci_low_hz_per_s:+.3f}, {r.ci_high_hz_per_s:+.3f}]"
        for r in rows.itertuples()
    )


@functools.cache
def _example_trends() -> pd.DataFrame:
    """The quick study's trends (one recording, about 1 s) for the parameter test."""
    return real_recordings_study(quick=True).trends


_TRENDS = Instance(pd.DataFrame, example=_example_trends)


@validate_params({"trends": _TRENDS})
def finding_sentence(trends: pd.DataFrame) -> str:
    """The finding in words, with its numbers (a test holds the sentence to them).

    Parameters
    ----------
    trends : pandas.DataFrame
        :attr:`RealStudy.trends`.

    Returns
    -------
    str
        Whether the low band's AIF and the median frequency fall, with the slopes and intervals
        (Hz/s, native rate).

    Examples
    --------
    >>> import pandas as pd
    >>> study = real_recordings_study(quick=True)  # doctest: +SKIP
    >>> trends = pd.DataFrame({   # two rows shaped like study.trends (its numbers, rounded)
    ...     "recording": ["S10_EMG_bicep_sustainedMax.wav"] * 2, "subject": "S10", "muscle": "biceps",
    ...     "rate": "native", "band": ["low", "median frequency"], "slope_hz_per_s": [-0.008, -0.944],
    ...     "ci_low_hz_per_s": [-0.125, -1.735], "ci_high_hz_per_s": [0.108, -0.153], "falls": [False, True]})
    >>> finding_sentence(trends)[:58]
    "The low band's AIF falls in none of the 1 sustained contra"
    """
    low, mdf = _low(trends, "native"), _low(trends, "native", "median frequency")
    return (
        f"The low band's AIF {_verdict(low)} of the {len(low)} sustained contraction(s) "
        f"(slope over the hold, Hz/s, with its 95 % interval, native rate: {_slopes(low)}), "
        f"while the median frequency {_verdict(mdf)} of them ({_slopes(mdf)})."
    )


@validate_params({"trends": _TRENDS})
def real_recordings_claims(trends: pd.DataFrame) -> list[Claim]:
    """Rows per recording: the upper end of the slope's 95 % interval (< 0: it falls).

    The median frequency (``measured``: paper 1's Sec. 1 cites its fall as the fatigue index) and
    the low band's AIF (``finding``: the paper states no trend of it), both at the native rate.

    Parameters
    ----------
    trends : pandas.DataFrame
        :attr:`RealStudy.trends`.

    Returns
    -------
    list of Claim
        One ``measured`` row per recording, then one ``finding`` row per recording.

    Examples
    --------
    >>> import pandas as pd
    >>> study = real_recordings_study(quick=True)  # doctest: +SKIP
    >>> trends = pd.DataFrame({   # two rows shaped like study.trends (its numbers, rounded)
    ...     "recording": ["S10_EMG_bicep_sustainedMax.wav"] * 2, "subject": "S10", "muscle": "biceps",
    ...     "rate": "native", "band": ["low", "median frequency"], "slope_hz_per_s": [-0.008, -0.944],
    ...     "ci_low_hz_per_s": [-0.125, -1.735], "ci_high_hz_per_s": [0.108, -0.153], "falls": [False, True]})
    >>> [(c.kind, c.status) for c in real_recordings_claims(trends)]
    [('measured', 'holds'), ('finding', 'fails')]
    """
    out = []
    for r in _low(trends, "native", "median frequency").itertuples():
        out.append(
            Claim(
                paper="fatigue_learning",
                figure="Sec. 1 (MDF falls with fatigue; real WAV)",
                claim=f"{r.recording}: upper 95 % bound of the median-frequency slope over the hold, Hz/s",
                paper_value="a decreasing MDF over time indicates fatigue (cited, Hollman et al.)",
                ours=float(r.ci_high_hz_per_s),
                tolerance="< 0",
                kind="measured",
                because="could fail: a hobby amplifier's noise or a hold too short to fatigue leaves no trend",
                tolerance_from="paper: 'It has been found that a decreasing MDF over time indicates fatigue'",
            )
        )
    for r in _low(trends, "native").itertuples():
        out.append(
            Claim(
                paper="fatigue_learning",
                figure="Sec. 2, Figs. 1-2 (real WAV)",
                claim=(
                    f"{r.recording}: upper 95 % bound of the low band AIF slope over the hold, Hz/s "
                    f"(slope {r.slope_hz_per_s:+.4f}, interval [{r.ci_low_hz_per_s:+.4f}, {r.ci_high_hz_per_s:+.4f}])"
                ),
                paper_value="",
                ours=float(r.ci_high_hz_per_s),
                tolerance="< 0",
                kind="finding",
                because="could fail: the low band's AIF may sit at the band's edge and carry no fatigue trend",
                tolerance_from="goal: the low band's AIF falls over a sustained contraction (upper 95 % bound < 0)",
            )
        )
    return out
