"""Readers of the binary formats amplifiers and motion-capture systems write: EDF/EDF+/BDF, WAV, C3D.

Each goes through the library made for it (``edfio``, ``scipy.io.wavfile``, ``ezc3d``) after a check
of the file's own structure, so a damaged file gets an error naming it and what is wrong instead of
a silently shortened recording: an EDF/BDF header is validated field by field and its record count
against the file's size before ``edfio`` reads it.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from repro._constraints import CHANNELS, PATH, RATE_HZ, Boolean, validate_params
from repro.io.recording import Recording, agree_rate, choose_channels

__all__ = ["read_edf", "read_wav", "read_c3d", "EDF_MAGIC", "BDF_MAGIC"]

EDF_MAGIC = b"0       "
BDF_MAGIC = b"\xffBIOSEMI"
_FIELDS = (16, 80, 8, 8, 8, 8, 8, 80)  # label .. prefiltering: bytes per signal before samples/record


def _int_field(raw: bytes, start: int, stop: int, what: str, p: Path) -> int:
    text = raw[start:stop].decode("ascii", errors="replace").strip()
    try:
        return int(text)
    except ValueError:
        raise ValueError(
            f"{p}: broken EDF/BDF header: {what} (bytes {start}-{stop}) reads {text!r}"
        ) from None


def _check_edf_layout(p: Path, bdf: bool) -> None:
    """Header size, signal count and the record count against the file size (edfio trusts them)."""
    size = p.stat().st_size
    with open(p, "rb") as fh:
        head = fh.read(256)
        if len(head) < 256:
            raise ValueError(f"{p}: truncated header ({len(head)} bytes; an EDF/BDF header has at least 256)")
        header_bytes = _int_field(head, 184, 192, "header size", p)
        ns = _int_field(head, 252, 256, "number of signals", p)
        if ns < 1 or header_bytes != 256 * (ns + 1):
            raise ValueError(f"{p}: broken header: {ns} signals but a header of {header_bytes} bytes")
        if size < header_bytes:
            raise ValueError(f"{p}: truncated header ({size} bytes; the header states {header_bytes})")
        fh.seek(256 + ns * sum(_FIELDS))
        spr_raw = fh.read(8 * ns)
    spr = [
        _int_field(spr_raw, 8 * i, 8 * i + 8, f"samples per record of signal {i + 1}", p) for i in range(ns)
    ]
    if min(spr) < 1:
        raise ValueError(f"{p}: broken header: a signal has {min(spr)} samples per data record")
    record = sum(spr) * (3 if bdf else 2)
    n_records = _int_field(head, 236, 244, "number of data records", p)
    data = size - header_bytes
    if n_records == -1:  # allowed while recording: the size decides
        if data % record:
            raise ValueError(f"{p}: {data} bytes of data are not a whole number of {record}-byte records")
        return
    if n_records < 1 or data != n_records * record:
        kind = "BDF" if bdf else "EDF"
        raise ValueError(
            f"{p}: the {kind} header states {n_records} data records ({n_records * record} bytes) but "
            f"the file holds {data} bytes after the header ({data / record:.2f} records)"
        )


@validate_params({"path": PATH, "fs": [RATE_HZ, None], "channels": CHANNELS, "bdf": [Boolean(), None]})
def read_edf(path: Path, *, fs=None, channels=None, bdf: bool | None = None) -> Recording:
    """EDF, EDF+ (continuous) or BDF through ``edfio``: the chosen signals in physical units.

    ``channels`` are signal labels or 0-based indices (annotation signals excluded); they must share
    one sampling rate (EDF files often mix rates: choose the signals of one).  The start date and
    time of the header become ``start_time`` (None for an anonymised date).

    Examples
    --------
    >>> import datetime
    >>> import tempfile
    >>> from pathlib import Path
    >>> import edfio
    >>> import numpy as np
    >>> from repro.io import read_recording
    >>> d = tempfile.TemporaryDirectory()
    >>> path = Path(d.name) / "emg.edf"
    >>> x = np.random.default_rng(0).normal(0.0, 100.0, 2000).clip(-900, 900)
    >>> sig = edfio.EdfSignal(x, 1000, label="EMG1", physical_dimension="uV", physical_range=(-1000, 1000))
    >>> edf = edfio.Edf([sig])
    >>> edf.write(path)
    >>> rec = read_recording(path)
    >>> rec.source_format, rec.fs, rec.channels, rec.units
    ('edf', 1000.0, ('EMG1',), ('uV',))
    >>> print(f"largest error {np.abs(rec.emg[:, 0] - x).max():.3f} uV (16-bit step {2000 / 65535:.3f})")
    largest error 0.015 uV (16-bit step 0.031)
    >>> d.cleanup()
    """
    import edfio  # noqa: PLC0415 (only files of this format need it)

    p = Path(path)
    if bdf is None:
        with open(p, "rb") as fh:
            bdf = fh.read(8) == BDF_MAGIC
    _check_edf_layout(p, bdf)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the layout is checked above; edfio only repeats it
            edf = edfio.read_bdf(p) if bdf else edfio.read_edf(p)
    except (ValueError, IndexError, UnicodeDecodeError) as exc:
        raise ValueError(f"{p}: not a readable {'BDF' if bdf else 'EDF'} file: {exc}") from None
    if not edf.is_continuous:
        raise ValueError(
            f"{p}: a discontinuous EDF+D/BDF+D file (its records have gaps); export it continuous"
        )
    signals = list(edf.signals)
    if not signals:
        raise ValueError(f"{p} holds annotations only, no signal")
    names = [s.label for s in signals]
    chosen = choose_channels(names, channels, p)
    rates = sorted({signals[i].sampling_frequency for i in chosen})
    if len(rates) > 1:
        parts = ", ".join(f"{names[i]!r} {signals[i].sampling_frequency:g} Hz" for i in chosen)
        raise ValueError(
            f"{p}: the chosen signals have different rates ({parts}); choose signals of one rate"
        )
    fs = agree_rate(fs, rates[0], p)
    try:
        start = edf.startdatetime
    except edfio.AnonymizedDateError:
        start = None
    emg = np.column_stack([np.asarray(signals[i].data, dtype=float) for i in chosen])
    return Recording(
        emg=emg,
        labels=np.zeros(emg.shape[0], dtype=np.int64),
        fs=fs,
        path=p,
        channels=tuple(names[i] for i in chosen),
        units=tuple(signals[i].physical_dimension for i in chosen),
        start_time=start,
        source_format="bdf" if bdf else "edf",
    )


@validate_params({"path": PATH, "fs": [RATE_HZ, None], "channels": CHANNELS})
def read_wav(path: Path, *, fs=None, channels=None) -> Recording:
    """WAV (PCM 8/16/24/32-bit integer or 32/64-bit float) through ``scipy.io.wavfile``.

    Integer samples are kept as the integers the file holds (unit "counts"; 8-bit WAV is unsigned
    and is centred on 0 by subtracting 128; 24-bit samples come left-aligned in int32, as scipy
    reads them); float samples keep their value (unit "full scale").  Channels are named "1".."n".

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> import numpy as np
    >>> from scipy.io import wavfile
    >>> from repro.io import read_recording
    >>> d = tempfile.TemporaryDirectory()
    >>> path = Path(d.name) / "emg.wav"
    >>> wavfile.write(path, 10000, (np.arange(300).reshape(150, 2) - 150).astype(np.int16))
    >>> rec = read_recording(path)
    >>> rec.fs, rec.emg.shape, rec.units, rec.emg[0].tolist()
    (10000.0, (150, 2), ('counts', 'counts'), [-150.0, -149.0])
    >>> d.cleanup()
    """
    from scipy.io import wavfile  # noqa: PLC0415

    p = Path(path)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", wavfile.WavFileWarning)  # unknown extra chunks are skipped
            rate, data = wavfile.read(p)
    except (ValueError, EOFError, OSError, TypeError) as exc:
        if isinstance(exc, FileNotFoundError):
            raise
        raise ValueError(f"{p}: not a readable WAV file: {' '.join(str(exc).split())}") from None
    data = np.asarray(data)
    data = data[:, None] if data.ndim == 1 else data
    if data.shape[0] == 0 or data.shape[1] == 0:
        raise ValueError(f"{p}: the WAV file holds no frames")
    unit = "full scale" if data.dtype.kind == "f" else "counts"
    emg = data.astype(float) - (128.0 if data.dtype == np.uint8 else 0.0)
    names = [str(c + 1) for c in range(emg.shape[1])]
    chosen = choose_channels(names, channels, p)
    return Recording(
        emg=emg[:, chosen],
        labels=np.zeros(emg.shape[0], dtype=np.int64),
        fs=agree_rate(fs, float(rate), p),
        path=p,
        channels=tuple(names[i] for i in chosen),
        units=(unit,) * len(chosen),
        source_format="wav",
    )


def _c3d_values(param: dict, key: str) -> list:
    entry = param.get(key)
    return [] if entry is None else list(np.ravel(entry["value"]))


@validate_params({"path": PATH, "fs": [RATE_HZ, None], "channels": CHANNELS})
def read_c3d(path: Path, *, fs=None, channels=None) -> Recording:
    """The analog channels of a C3D file (force plates, EMG) through ``ezc3d``, scaled to their units.

    The values are those ``ezc3d`` returns (it applies the file's analog scale factors; how it treats
    ANALOG:OFFSET and GEN_SCALE has changed between its versions, so the pinned version matters: the
    round-trip test covers unit scale only).  Names and units come from ANALOG:LABELS and
    ANALOG:UNITS, the rate from ANALOG:RATE.  The marker points are not read.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> import ezc3d
    >>> import numpy as np
    >>> from repro.io import read_recording
    >>> c = ezc3d.c3d()
    >>> c["parameters"]["POINT"]["RATE"]["value"] = [100]
    >>> c["parameters"]["POINT"]["LABELS"]["value"] = ["marker"]
    >>> c["data"]["points"] = np.ones((4, 1, 10))
    >>> c["parameters"]["ANALOG"]["RATE"]["value"] = [2000]
    >>> c["parameters"]["ANALOG"]["LABELS"]["value"] = ["EMG1"]
    >>> c["parameters"]["ANALOG"]["UNITS"]["value"] = ["V"]
    >>> c["data"]["analogs"] = np.linspace(-1.0, 1.0, 200)[None, None, :]  # 20 analog samples a frame
    >>> d = tempfile.TemporaryDirectory()
    >>> path = Path(d.name) / "trial.c3d"
    >>> c.write(str(path))
    >>> rec = read_recording(path)
    >>> rec.source_format, rec.fs, rec.channels, rec.units, rec.emg.shape
    ('c3d', 2000.0, ('EMG1',), ('V',), (200, 1))
    >>> d.cleanup()
    """
    import ezc3d  # noqa: PLC0415

    p = Path(path)
    with open(p, "rb") as fh:
        head = fh.read(512)
    if len(head) < 512 or head[1] != 0x50:
        raise ValueError(f"{p}: not a C3D file (its second byte must be 0x50 and its header 512 bytes)")
    try:
        c3d = ezc3d.c3d(str(p))
    except (RuntimeError, ValueError, IndexError) as exc:
        raise ValueError(f"{p}: not a readable C3D file: {' '.join(str(exc).split())}") from None
    analog = c3d["parameters"].get("ANALOG", {})
    data = np.asarray(c3d["data"]["analogs"], dtype=float)
    if data.ndim != 3 or data.shape[1] == 0 or data.shape[2] == 0:
        raise ValueError(f"{p}: the C3D file has no analog channels (only marker points)")
    emg = data[0].T
    names = [str(v).strip() for v in _c3d_values(analog, "LABELS")]
    names = names if len(names) == emg.shape[1] else [str(c + 1) for c in range(emg.shape[1])]
    units = [str(v).strip() for v in _c3d_values(analog, "UNITS")]
    units = units if len(units) == emg.shape[1] else [""] * emg.shape[1]
    rates = _c3d_values(analog, "RATE")
    if not rates:
        raise ValueError(f"{p}: the C3D file states no ANALOG:RATE")
    chosen = choose_channels(names, channels, p)
    return Recording(
        emg=emg[:, chosen],
        labels=np.zeros(emg.shape[0], dtype=np.int64),
        fs=agree_rate(fs, float(rates[0]), p),
        path=p,
        channels=tuple(names[i] for i in chosen),
        units=tuple(units[i] for i in chosen),
        start_time=None,
        source_format="c3d",
    )
