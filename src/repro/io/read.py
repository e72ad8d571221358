"""One entry point for every format: :func:`read_recording`, choosing the reader by content and name.

The format is decided by the file's first bytes where the format has a signature (XDF ``XDF:``,
BDF ``\\xffBIOSEMI``, EDF ``0`` and seven spaces, WAV ``RIFF....WAVE``, C3D ``0x50`` as its second
byte together with the ``.c3d`` extension), else by the extension (``.csv``/``.tsv``: CSV; ``.txt``:
MYO text).  A recognised signature always wins over a misleading extension.
"""

from __future__ import annotations

from repro._constraints import CHANNELS, PATH, RATE_HZ, Instance, Options, validate_params
from repro.io.binary import BDF_MAGIC, EDF_MAGIC, read_c3d, read_edf, read_wav
from repro.io.recording import Recording, choose_channels, existing_file
from repro.io.text import csv_layout, read_emg_csv, read_myo
from repro.io.xdf import XDF_MAGIC, read_xdf

__all__ = ["FORMATS", "EXTENSIONS", "detect_format", "read_recording"]

#: The formats :func:`read_recording` reads, and the library that reads each.
FORMATS = {
    "edf": "edfio",
    "bdf": "edfio",
    "xdf": "pyxdf",
    "c3d": "ezc3d",
    "wav": "scipy.io.wavfile",
    "csv": "repro.io.read_emg_csv (numpy/pandas)",
    "myo": "repro.io.read_myo",
}

#: File extensions of each format (used when the content has no signature: text formats).
EXTENSIONS = {
    ".edf": "edf",
    ".rec": "edf",
    ".bdf": "bdf",
    ".xdf": "xdf",
    ".xdfz": "xdf",
    ".c3d": "c3d",
    ".wav": "wav",
    ".csv": "csv",
    ".tsv": "csv",
    ".txt": "myo",
}


@validate_params({"path": PATH})
def detect_format(path) -> str:
    """The format of ``path`` (a key of :data:`FORMATS`), from its first bytes, else its extension.

    Raises ``ValueError`` for a binary file of no known format or an unknown extension.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from repro.io import detect_format
    >>> from repro.paths import DATA, MYO_SESSION
    >>> detect_format(DATA / "real" / "S10_EMG_bicep_sustainedMax.wav"), detect_format(MYO_SESSION / "0.txt")
    ('wav', 'myo')
    >>> d = tempfile.TemporaryDirectory()
    >>> _ = (Path(d.name) / "x.bin").write_bytes(bytes([0, 1, 2]))
    >>> detect_format(Path(d.name) / "x.bin")
    Traceback (most recent call last):
        ...
    ValueError: .../x.bin: format not recognised from its content or its extension '...
    >>> d.cleanup()
    """
    p = existing_file(path)
    with open(p, "rb") as fh:
        head = fh.read(12)
    suffix = p.suffix.lower()
    if head.startswith(XDF_MAGIC):
        return "xdf"
    if head.startswith(BDF_MAGIC):
        return "bdf"
    if head.startswith(EDF_MAGIC) and suffix not in (".csv", ".tsv", ".txt"):
        return "edf"
    if head[:4] in (b"RIFF", b"RIFX", b"RF64") and head[8:12] == b"WAVE":
        return "wav"
    if len(head) > 1 and head[1] == 0x50 and suffix == ".c3d":
        return "c3d"
    if suffix in EXTENSIONS and EXTENSIONS[suffix] in ("csv", "myo"):
        return EXTENSIONS[suffix]
    if suffix in EXTENSIONS:  # a binary extension whose signature is missing: let its reader say why
        return EXTENSIONS[suffix]
    raise ValueError(
        f"{p}: format not recognised from its content or its extension {suffix!r}; "
        f"name it with format= (one of {', '.join(FORMATS)})"
    )


@validate_params(
    {
        "path": PATH,
        "fs": [RATE_HZ, None],
        "channels": CHANNELS,
        "stream": [Instance(str, int), None],
        "format": [Options(tuple(FORMATS)), None],
    }
)
def read_recording(path, *, fs=None, channels=None, stream=None, format=None) -> Recording:
    """Read a recording of any supported format into a :class:`Recording` (physical units, one rate).

    ========  ==========================  ==================================================
    format    read by                     notes
    ========  ==========================  ==================================================
    edf/bdf   ``edfio``                   EDF, EDF+ (continuous), BDF; physical units
    xdf       ``pyxdf``                   one stream (``stream=``), clocks synchronised
    c3d       ``ezc3d``                   the analog channels (EMG, force plates)
    wav       ``scipy.io.wavfile``        int16/int32/float, several channels
    csv       :func:`read_emg_csv`        ``fs`` required; a time column per sensor
    myo       :func:`read_myo`            the MYO armband's text files, 200 Hz
    ========  ==========================  ==================================================

    Parameters
    ----------
    path : str or pathlib.Path
        The file.
    fs : float, optional
        Sampling rate, Hz.  Required for CSV/TSV (never guessed); for MYO text the default is 200;
        for the other formats the file states it and an ``fs`` given must agree (XDF: with its
        nominal rate or, within 1 %, with the rate of its timestamps).
    channels : sequence of str or int, optional
        The channels to read, in order: names or 0-based indices among the file's channels (for a
        CSV, among its columns that are not time columns: the numbering :func:`repro.io.csv_columns`
        gives).  Only these are parsed and checked (a CSV's other columns may be shorter or empty).
        Default: every channel.
    stream : str or int, optional
        XDF only: the stream's name, type or stream id (default: its only stream of regular-rate
        samples).
    format : str, optional
        One of :data:`FORMATS` to override the detection (:func:`detect_format`).

    Raises
    ------
    FileNotFoundError : no such file.
    ValueError : a damaged or unsupported file (the message names it and what is wrong), an
        unknown channel or stream, or an ``fs`` that disagrees with the file.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> import numpy as np
    >>> from repro.io import read_recording
    >>> from repro.paths import DATA
    >>> rec = read_recording(DATA / "real" / "S10_EMG_bicep_sustainedMax.wav")
    >>> rec.fs, rec.emg.shape, rec.source_format, rec.units
    (44100.0, (1132444, 1), 'wav', ('counts',))
    >>> rec.resample(200).fs
    200.0
    >>> d = tempfile.TemporaryDirectory()
    >>> path = Path(d.name) / "trial.csv"
    >>> x = np.random.default_rng(0).normal(0.0, 50.0, (400, 2))
    >>> table = np.column_stack([np.arange(400) / 1000.0, x])
    >>> np.savetxt(path, table, delimiter=",", header="time_s,EMG1,EMG2", comments="")
    >>> csv = read_recording(path, fs=1000.0, channels=["EMG2"])
    >>> csv.channels, csv.emg.shape, bool(np.allclose(csv.emg[:, 0], x[:, 1]))
    (('EMG2',), (400, 1), True)
    >>> read_recording(path, fs=500.0)
    Traceback (most recent call last):
        ...
    ValueError: fs=500 Hz does not match the time column 'time_s' of .../trial.csv (...
    >>> d.cleanup()
    """
    p = existing_file(path)
    fmt = detect_format(p) if format is None else format
    if fmt not in FORMATS:
        raise ValueError(f"format must be one of {tuple(FORMATS)}, got {fmt!r}")
    if stream is not None and fmt != "xdf":
        raise ValueError(f"stream={stream!r} applies to XDF files only; {p} is read as {fmt}")
    if fmt in ("edf", "bdf"):
        return read_edf(p, fs=fs, channels=channels, bdf=fmt == "bdf")
    if fmt == "xdf":
        return read_xdf(p, fs=fs, channels=channels, stream=stream)
    if fmt == "c3d":
        return read_c3d(p, fs=fs, channels=channels)
    if fmt == "wav":
        return read_wav(p, fs=fs, channels=channels)
    if fmt == "myo":
        rec = read_myo(p, 200.0 if fs is None else fs)
        return rec if channels is None else rec.select(channels)
    if fs is None:
        raise ValueError(f"{p}: fs is required for CSV/TSV files (the sampling rate is never guessed)")
    if channels is None:
        return read_emg_csv(p, fs)
    names, idx = csv_layout(p)
    chosen = choose_channels([names[i] for i in idx], channels, p)
    return read_emg_csv(p, fs, columns=[idx[i] for i in chosen])
