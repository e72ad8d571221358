"""XDF (LabRecorder, the Lab Streaming Layer's multi-stream format) through ``pyxdf``.

One XDF file holds several streams (EMG, a skeleton, markers), each with its own clock offsets.
``pyxdf`` synchronises the clocks (the offsets LabRecorder measured), handles clock resets
(a restarted computer) and removes jitter from the timestamps (a linear fit per segment).  What it
does not do is refuse a damaged file: on a broken chunk it logs an error, scans forward to the next
boundary chunk and drops what lay between.  So the chunk structure is walked here first: a broken
chunk inside the file is an error naming the byte; a last chunk cut short (a recording stopped by
a crash) is read up to it, with a :class:`~repro.io.RecordingWarning`.
"""

from __future__ import annotations

import datetime
import logging
import warnings
from pathlib import Path

import numpy as np

from repro._constraints import CHANNELS, PATH, RATE_HZ, Instance, validate_params
from repro.io.recording import Recording, RecordingWarning, agree_rate, choose_channels

__all__ = ["XDF_MAGIC", "read_xdf", "xdf_streams"]

XDF_MAGIC = b"XDF:"
_TAGS = range(1, 7)  # FileHeader, StreamHeader, Samples, ClockOffset, Boundary, StreamFooter
_TEXT_FORMATS = ("string",)


def _walk(p: Path) -> int | None:
    """Check every chunk's length field and tag; the byte where a truncated last chunk starts, or None."""
    raw = p.read_bytes()
    if raw[:4] != XDF_MAGIC:
        raise ValueError(f"{p}: not an XDF file (it does not start with 'XDF:')")
    pos, size = 4, len(raw)
    while pos < size:
        nbytes = raw[pos]
        if nbytes not in (1, 4, 8):
            raise ValueError(
                f"{p}: broken chunk at byte {pos}: its length field has {nbytes} bytes (1, 4 or 8)"
            )
        if pos + 1 + nbytes + 2 > size:
            return pos
        length = int.from_bytes(raw[pos + 1 : pos + 1 + nbytes], "little")
        tag = int.from_bytes(raw[pos + 1 + nbytes : pos + 3 + nbytes], "little")
        if tag not in _TAGS or length < 2:
            raise ValueError(f"{p}: broken chunk at byte {pos}: tag {tag}, length {length}")
        end = pos + 1 + nbytes + length
        if end > size:
            return pos
        pos = end
    return None


def _load(p: Path, **kwargs):
    import pyxdf  # noqa: PLC0415

    logger = logging.getLogger("pyxdf")
    level, propagate = logger.level, logger.propagate
    logger.setLevel(logging.CRITICAL + 1)  # its notes on repaired chunks are replaced by our checks
    logger.propagate = False
    try:
        return pyxdf.load_xdf(str(p), **kwargs)
    except Exception as exc:  # pyxdf raises bare Exception/RuntimeError/struct.error on bad content
        raise ValueError(f"{p}: not a readable XDF file: {type(exc).__name__}: {exc}") from None
    finally:
        logger.setLevel(level)
        logger.propagate = propagate


def _first(info: dict, key: str, default=""):
    value = info.get(key, [default])
    return value[0] if isinstance(value, list) and value else value


def _stream_row(s: dict) -> dict:
    info = s["info"]
    return {
        "stream_id": info.get("stream_id"),
        "name": str(_first(info, "name")),
        "type": str(_first(info, "type")),
        "channel_format": str(_first(info, "channel_format")),
        "nominal_srate": float(_first(info, "nominal_srate", 0) or 0),
        "samples": len(s["time_stamps"]),
    }


@validate_params({"path": PATH})
def xdf_streams(path) -> list[dict]:
    """One dict per stream of an XDF file: stream_id, name, type, channel_format, nominal_srate, samples.

    Examples
    --------
    >>> from repro.io import xdf_streams
    >>> from repro.paths import ROOT
    >>> path = ROOT / "tests" / "data" / "xdf" / "minimal.xdf"  # xdf-modules' example file (MIT)
    >>> [(s["name"], s["type"], s["nominal_srate"], s["samples"]) for s in xdf_streams(path)]
    [('SendDataC', 'EEG', 10.0, 9), ('SendDataString', 'StringMarker', 10.0, 9)]
    """
    p = Path(path)
    _walk(p)
    streams, _ = _load(p, synchronize_clocks=False, dejitter_timestamps=False, handle_clock_resets=False)
    return [_stream_row(s) for s in streams]


def _pick(streams: list[dict], stream, p: Path) -> dict:
    rows = [_stream_row(s) for s in streams]
    listing = "; ".join(
        f"{r['name']!r} (type {r['type']!r}, {r['channel_format']}, {r['samples']} samples)" for r in rows
    )
    if stream is None:
        usable = [
            s
            for s, r in zip(streams, rows)
            if r["samples"] and r["channel_format"] not in _TEXT_FORMATS and r["nominal_srate"] > 0
        ]
        if len(usable) == 1:
            return usable[0]
        raise ValueError(f"{p} holds {len(usable)} streams of samples; choose one by name or type: {listing}")
    if isinstance(stream, (int, np.integer)) and not isinstance(stream, bool):
        hits = [s for s, r in zip(streams, rows) if r["stream_id"] == int(stream)]
    elif isinstance(stream, str):
        hits = [s for s, r in zip(streams, rows) if r["name"] == stream]
        hits = hits or [s for s, r in zip(streams, rows) if r["type"].lower() == stream.lower()]
    else:
        raise TypeError(
            f"stream must be a stream name or type (str) or a stream id (int), got {type(stream).__name__}"
        )
    if len(hits) != 1:
        what = "no stream" if not hits else f"{len(hits)} streams"
        raise ValueError(f"stream={stream!r}: {p} has {what} of that name, type or id: {listing}")
    return hits[0]


def _channel_meta(info: dict, n: int) -> tuple[list[str], list[str]]:
    desc = _first(info, "desc", None) or {}
    try:
        chans = desc["channels"][0]["channel"]
        labels = [str(_first(c, "label", "")) for c in chans]
        units = [str(_first(c, "unit", "")) for c in chans]
    except (KeyError, IndexError, TypeError):
        labels, units = [], []
    if len(labels) != n or len(set(labels)) != n or not all(labels):
        labels = [str(c + 1) for c in range(n)]
    if len(units) != n:
        units = [""] * n
    return labels, units


def _start_time(header: dict) -> datetime.datetime | None:
    text = _first(header.get("info", {}), "datetime", None)
    if not text:
        return None
    try:
        return datetime.datetime.fromisoformat(str(text).strip())
    except ValueError:
        return None


def _rate(info: dict, fs, p: Path, name: str) -> float:
    nominal = float(_first(info, "nominal_srate", 0) or 0)
    if nominal <= 0:
        raise ValueError(
            f"{p}: stream {name!r} has an irregular rate (nominal_srate 0): markers, not a signal"
        )
    effective = float(info.get("effective_srate") or 0)
    if fs is not None and effective > 0 and abs(fs - effective) <= 0.01 * effective:
        return agree_rate(None, fs, p)
    rate = agree_rate(fs, nominal, p)
    if effective > 0 and abs(effective - nominal) > 0.01 * nominal:
        warnings.warn(
            f"{p}: stream {name!r}: its timestamps give {effective:.6g} Hz, {100 * (effective / nominal - 1):+.1f} % "
            f"from its nominal {nominal:g} Hz; fs is the nominal rate (pass fs={effective:.6g} to use the other)",
            RecordingWarning,
            stacklevel=3,
        )
    return rate


def _warn_gaps(t: np.ndarray, fs: float, p: Path, name: str) -> None:
    step = np.diff(t)
    gaps = np.flatnonzero(step > 2.0 / fs)
    if gaps.size:
        longest = int(gaps[np.argmax(step[gaps])])
        warnings.warn(
            f"{p}: stream {name!r} has {gaps.size} gap(s) in its timestamps (longest {step[longest]:.3g} s "
            f"after sample {longest}); the samples are joined end to end (Recording.timestamps keeps the times)",
            RecordingWarning,
            stacklevel=3,
        )


@validate_params(
    {"path": PATH, "fs": [RATE_HZ, None], "channels": CHANNELS, "stream": [Instance(str, int), None]}
)
def read_xdf(path: Path, *, fs=None, channels=None, stream=None) -> Recording:
    """The samples of one stream of an XDF file, chosen by name, type or stream id.

    ``stream=None`` takes the only stream of regular-rate numeric samples (an error lists the
    streams when there are several, or none).  Clocks are synchronised, clock resets handled and
    jitter removed by ``pyxdf``; the result's ``timestamps`` are those times, ``fs`` is the stream's
    nominal rate (a :class:`RecordingWarning` when its timestamps disagree by more than 1 %; an
    ``fs`` given within 1 % of the timestamps' rate is taken instead).  Gaps in the timestamps
    are reported by a warning; empty and marker streams are never chosen by default, and refused
    when named.  ``start_time`` is the file header's date, when LabRecorder wrote one.

    Examples
    --------
    >>> from repro.io import read_recording
    >>> from repro.paths import ROOT
    >>> path = ROOT / "tests" / "data" / "xdf" / "minimal.xdf"  # xdf-modules' example file (MIT)
    >>> rec = read_recording(path, stream="SendDataC")
    >>> rec.source_format, rec.fs, rec.emg.shape, rec.timestamps.shape
    ('xdf', 10.0, (9, 3), (9,))
    """
    p = Path(path)
    truncated_at = _walk(p)
    streams, header = _load(p)
    s = _pick(streams, stream, p)
    row = _stream_row(s)
    if row["channel_format"] in _TEXT_FORMATS:
        raise ValueError(f"{p}: stream {row['name']!r} holds text markers, not samples")
    data = np.asarray(s["time_series"])
    if row["samples"] == 0 or data.size == 0:
        raise ValueError(f"{p}: stream {row['name']!r} holds no samples (an empty stream)")
    if truncated_at is not None:
        warnings.warn(
            f"{p}: the last chunk (from byte {truncated_at}) is cut short; the samples of the complete chunks are read",
            RecordingWarning,
            stacklevel=2,
        )
    data = data.reshape(data.shape[0], -1).astype(float)
    rate = _rate(s["info"], fs, p, row["name"])
    t = np.asarray(s["time_stamps"], dtype=float)
    _warn_gaps(t, rate, p, row["name"])
    names, units = _channel_meta(s["info"], data.shape[1])
    chosen = choose_channels(names, channels, p)
    return Recording(
        emg=data[:, chosen],
        labels=np.zeros(data.shape[0], dtype=np.int64),
        fs=rate,
        path=p,
        channels=tuple(names[i] for i in chosen),
        units=tuple(units[i] for i in chosen),
        start_time=_start_time(header),
        source_format="xdf",
        timestamps=t,
    )
