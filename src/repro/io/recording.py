"""The one type every reader returns: :class:`Recording`, samples (n, channels) at one rate.

It carries what a feature needs (samples, rate) and what a person needs to trust them (channel names
and units, start time, the file and its format).  Selecting channels and resampling return new
recordings; nothing is changed in place.
"""

from __future__ import annotations

import datetime
from dataclasses import dataclass, replace
from fractions import Fraction
from pathlib import Path

import numpy as np

from repro import limits
from repro._checks import as_int, check_sampling_rate
from repro._constraints import (
    CHANNELS,
    PATH,
    RATE_HZ,
    Array,
    Collection,
    Instance,
    Interval,
    validate_params,
    validated_fields,
)

__all__ = [
    "Recording",
    "MyoRecording",
    "ChannelError",
    "SkippedFileWarning",
    "RecordingWarning",
    "MAX_RESAMPLE_FACTOR",
]

#: Largest up or down factor of :meth:`Recording.resample` (the polyphase filter has
#: 20 * max(up, down) + 1 taps, so larger factors cost memory and time without purpose).
MAX_RESAMPLE_FACTOR = 100_000


class SkippedFileWarning(UserWarning):
    """A file of a session folder was skipped because it is empty or cannot be read.

    Examples
    --------
    >>> import tempfile
    >>> import warnings
    >>> from pathlib import Path
    >>> from repro.io import SkippedFileWarning, read_myo_session
    >>> from repro.paths import MYO_SESSION
    >>> d = tempfile.TemporaryDirectory()
    >>> _ = (Path(d.name) / "0.txt").write_text((MYO_SESSION / "0.txt").read_text())
    >>> _ = (Path(d.name) / "1.txt").write_text("")
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     session = read_myo_session(d.name)
    ...
    >>> sorted(session), [w.category is SkippedFileWarning for w in caught]
    ([0], [True])
    >>> d.cleanup()
    """


class ChannelError(ValueError):
    """A channel asked for that the file does not have; ``n_channels`` says how many it has.

    Examples
    --------
    >>> from repro.io import ChannelError, read_recording
    >>> from repro.paths import DATA
    >>> try:
    ...     read_recording(DATA / "real" / "S10_EMG_bicep_sustainedMax.wav", channels=[3])
    ... except ChannelError as err:
    ...     print(err.n_channels, isinstance(err, ValueError))
    ...
    1 True
    """

    def __init__(self, message: str, n_channels: int):
        super().__init__(message)
        self.n_channels = n_channels


class RecordingWarning(UserWarning):
    """A file was read, but something about it deserves a look (a gap, a truncated end, a rate).

    Examples
    --------
    >>> import tempfile
    >>> import warnings
    >>> from pathlib import Path
    >>> from repro.io import RecordingWarning, read_recording
    >>> from repro.paths import ROOT
    >>> d = tempfile.TemporaryDirectory()
    >>> cut = Path(d.name) / "cut.xdf"  # an XDF file whose recorder stopped mid-chunk
    >>> _ = cut.write_bytes((ROOT / "tests" / "data" / "xdf" / "minimal.xdf").read_bytes()[:-30])
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     rec = read_recording(cut, stream="SendDataC")
    ...
    >>> [w.category.__name__ for w in caught], rec.emg.shape
    (['RecordingWarning'], (9, 3))
    >>> d.cleanup()
    """


@validated_fields(
    {
        "emg": Array(2, allow_nan=True, max_size=limits.MEMORY_BUDGET_BYTES // 8),
        "labels": Array(1, min_samples=0, max_size=limits.MEMORY_BUDGET_BYTES // 8),
        "fs": RATE_HZ,
        "path": PATH,
        "channels": Collection(),
        "units": Collection(),
        "start_time": [Instance(datetime.datetime), None],
        "source_format": Instance(str),
        "timestamps": [Array(1, allow_nan=True, max_size=limits.MEMORY_BUDGET_BYTES // 8), None],
    }
)
@dataclass(frozen=True)
class Recording:
    """One recording, (samples, channels) at one sampling rate, with its per-sample labels.

    Attributes
    ----------
    emg : (samples, channels) samples in the file's physical unit (``units``): int8 device counts
        from a MYO text file, float64 from every other format (also available as ``samples``).
    labels : (samples,) int label of each sample (:data:`repro.io.MYO_GESTURES` for MYO files; a
        CSV's label column; otherwise zeros).
    fs : sampling rate, Hz.
    path : the file read.
    channels : the name of each column of ``emg``.
    units : the physical unit of each column ("" where the file states none; "counts" for
        integer samples without a scale, such as WAV or MYO).
    start_time : wall-clock start of the recording when the file states one (EDF, XDF header),
        else None.
    source_format : "myo", "csv", "edf", "bdf", "xdf", "c3d" or "wav" ("" when built by hand).
    timestamps : (samples,) time of each sample on the file's own clock, s, when the file carries
        timestamps (XDF: after clock synchronisation and jitter removal), else None.

    Examples
    --------
    >>> from pathlib import Path
    >>> import numpy as np
    >>> from repro.io import Recording
    >>> emg = np.arange(12.0).reshape(6, 2)
    >>> rec = Recording(emg, np.array([0, 1, 1, 0, 1, 1]), 100.0, Path("hand.csv"), channels=("a", "b"))
    >>> rec.duration_s, rec.n_channels, rec.segments(1)
    (0.06, 2, [slice(1, 3, None), slice(4, 6, None)])
    >>> rec.select(["b"]).emg[:, 0].tolist()
    [1.0, 3.0, 5.0, 7.0, 9.0, 11.0]
    >>> rec.resample(200).emg.shape
    (12, 2)
    """

    emg: np.ndarray
    labels: np.ndarray
    fs: float
    path: Path
    channels: tuple[str, ...] = ()
    units: tuple[str, ...] = ()
    start_time: datetime.datetime | None = None
    source_format: str = ""
    timestamps: np.ndarray | None = None

    @property
    def samples(self) -> np.ndarray:
        """The (samples, channels) array (the same object as ``emg``)."""
        return self.emg

    @property
    def duration_s(self) -> float:
        return self.emg.shape[0] / self.fs

    @property
    def n_channels(self) -> int:
        return self.emg.shape[1]

    @validate_params({"label": Interval(int, -(2**31), 2**31 - 1)})
    def segments(self, label: int) -> list[slice]:
        """Contiguous runs of samples carrying ``label``, as slices, in order."""
        label = as_int(label, "label")
        hit = np.concatenate([[False], self.labels == label, [False]])
        edges = np.flatnonzero(np.diff(hit.astype(np.int8)))
        return [slice(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2])]

    @validate_params({"channels": CHANNELS})
    def select(self, channels) -> Recording:
        """A recording of the chosen ``channels`` only (names or 0-based indices, in that order)."""
        names = list(self.channels) or [str(c + 1) for c in range(self.n_channels)]
        idx = choose_channels(names, channels, self.path)
        units = tuple(self.units[i] for i in idx) if self.units else ()
        return replace(self, emg=self.emg[:, idx], channels=tuple(names[i] for i in idx), units=units)

    @validate_params({"fs": RATE_HZ})
    def resample(self, fs) -> Recording:
        """The recording at the rate ``fs`` (Hz), by polyphase filtering (``scipy.signal.resample_poly``).

        The rate ratio ``fs / self.fs`` is written as a fraction up / down (both at most
        :data:`MAX_RESAMPLE_FACTOR`; a ratio that needs more is refused, the message names the
        nearest rate that works).  The samples are upsampled by ``up``, filtered and downsampled by
        ``down``.  Anti-alias filter: scipy's default, a linear-phase FIR low-pass with
        ``20 * max(up, down) + 1`` taps, designed by ``firwin`` with a Kaiser window (beta = 5.0)
        and its cut-off at the lower of the two Nyquist frequencies (``min(fs, self.fs) / 2``), so
        content above the new Nyquist frequency is removed before decimation (about -45 dB in the
        stop band; the transition band lies just below the cut-off, so the top few per cent of the
        new band are attenuated too).  The filter is applied with its delay compensated (no shift
        of the samples in time); the signal is treated as zero beyond its ends, so the first and
        last ``10 * max(up, down) / up`` output samples feel the edges.

        Labels are taken from the nearest earlier input sample; ``timestamps`` are interpolated.

        Examples
        --------
        >>> import numpy as np
        >>> from pathlib import Path
        >>> rec = Recording(np.zeros((44100, 1)), np.zeros(44100, int), 44100.0, Path("x.wav"))
        >>> rec.resample(200).emg.shape
        (200, 1)
        """
        fs = check_sampling_rate(fs)
        up, down = _ratio(self.fs, fs)
        if up == down:
            return self
        from scipy.signal import resample_poly  # noqa: PLC0415 (scipy.signal is slow to import)

        x = np.asarray(self.emg, dtype=float)
        if x.shape[0] * up < down:
            raise ValueError(f"fs={fs:g} Hz leaves no sample of the {self.duration_s:.3g} s of {self.path}")
        y = resample_poly(x, up, down, axis=0)
        src = np.minimum(np.arange(y.shape[0]) * down // up, x.shape[0] - 1)
        times = None
        if self.timestamps is not None:
            at = np.arange(y.shape[0]) * down / up  # output sample positions in input samples
            times = np.interp(at, np.arange(x.shape[0]), self.timestamps)
        labels = np.asarray(self.labels)[src]
        return replace(self, emg=y, labels=labels, fs=float(self.fs * up / down), timestamps=times)


def _ratio(old: float, new: float) -> tuple[int, int]:
    """(up, down) with new / old == up / down exactly (to 1e-12), both at most MAX_RESAMPLE_FACTOR."""
    ratio = Fraction(new).limit_denominator(10**9) / Fraction(old).limit_denominator(10**9)
    near = ratio.limit_denominator(MAX_RESAMPLE_FACTOR)
    if near.numerator > MAX_RESAMPLE_FACTOR or abs(float(near) - new / old) > 1e-12 * (new / old):
        best = old * float(near)
        raise ValueError(
            f"fs={new:g} Hz: the ratio to the recording's {old:g} Hz is not a fraction with terms up to "
            f"{MAX_RESAMPLE_FACTOR}; the nearest rate that is: {best:.10g} Hz"
        )
    return near.numerator, near.denominator


#: The name the MYO reader has always returned; the same class as :class:`Recording`.
MyoRecording = Recording


def existing_file(path, name: str = "path") -> Path:
    """``path`` as a Path to an existing file (TypeError / FileNotFoundError naming ``name``)."""
    if isinstance(path, bool) or not isinstance(path, (str, Path)) or not str(path):
        raise TypeError(f"{name} must be a file path (str or Path), got {type(path).__name__}")
    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"{name} {p} is not a file")
    return p


def agree_rate(fs, file_fs: float, p: Path) -> float:
    """The file's own rate; an ``fs`` given beside it must agree within 1e-6 (relative)."""
    file_fs = check_sampling_rate(file_fs, f"the sampling rate stated in {p}")
    if fs is not None:
        fs = check_sampling_rate(fs)
        if abs(fs - file_fs) > 1e-6 * file_fs:
            raise ValueError(f"fs={fs:g} Hz disagrees with the {file_fs:g} Hz stated in {p}")
    return file_fs


def choose_channels(names: list[str], channels, p: Path) -> list[int]:
    """0-based indices of ``channels`` (names or indices) among ``names``; None: all."""
    if channels is None:
        return list(range(len(names)))
    keys = [channels] if isinstance(channels, (str, int, np.integer)) else list(channels)
    if not keys:
        raise ValueError("channels must name at least one channel")
    out = []
    for key in keys:
        if isinstance(key, str):
            if key not in names:
                raise ChannelError(f"channels: {p} has no channel {key!r} (it has {names[:20]})", len(names))
            out.append(names.index(key))
        elif isinstance(key, (int, np.integer)) and not isinstance(key, bool):
            if not 0 <= key < len(names):
                raise ChannelError(
                    f"channels: index {key} but {p} has {len(names)} channels (0-based)", len(names)
                )
            out.append(int(key))
        else:
            raise TypeError(
                f"channels must hold names (str) or 0-based indices (int), got {type(key).__name__}"
            )
    return out
