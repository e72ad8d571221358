"""A recorded live session written as XDF, the format LabRecorder writes (``repro.live.xdf``).

:func:`write_xdf` writes the streams of a recording (:mod:`repro.live.record`) into one XDF 1.0
file as the specification describes it (https://github.com/sccn/xdf/wiki/Specifications): the
magic ``XDF:``, then chunks of ``[length bytes (1, 4 or 8)][length][tag (uint16)][content]``, all
little-endian: a FileHeader (tag 1), per stream a StreamHeader (tag 2: stream id, XML with name,
type, channel_count, nominal_srate, channel_format, channel labels and units), Samples chunks
(tag 3: stream id, sample count, then per sample an 8-byte timestamp and the values), a
ClockOffset chunk (tag 4) at the start and the end of each stream (offset 0: one clock, this
machine's), a Boundary chunk (tag 5) between sample blocks and a StreamFooter (tag 6: first and
last timestamp, sample count).  Text streams (``repro-events``) store each value as a
length-prefixed UTF-8 string.  It is read back by ``pyxdf`` (:func:`repro.io.read_recording`)
and by any XDF reader (EEGLAB, MNE, SigViewer); ``repro live --source FILE.xdf`` replays it.
"""

from __future__ import annotations

import math
import struct
from datetime import UTC, datetime
from pathlib import Path
from xml.sax.saxutils import escape

import numpy as np

from repro._constraints import DURATION_S, PATH, Collection, HasAttributes, validate_params
from repro.live.streams import STREAMS

__all__ = ["write_xdf", "BOUNDARY"]

#: the Boundary chunk's fixed UUID (XDF specification).
BOUNDARY = bytes.fromhex("43A546DCCBF5410FB30ED5467383CBE4")
_BLOCK = 1024  # samples per Samples chunk


def _chunk(tag: int, content: bytes) -> bytes:
    length = len(content) + 2
    if length < 256:
        head = struct.pack("<BB", 1, length)
    elif length < 2**32:
        head = struct.pack("<BI", 4, length)
    else:
        head = struct.pack("<BQ", 8, length)
    return head + struct.pack("<H", tag) + content


def _varlen(n: int) -> bytes:
    if n < 256:
        return struct.pack("<BB", 1, n)
    if n < 2**32:
        return struct.pack("<BI", 4, n)
    return struct.pack("<BQ", 8, n)


def _header_xml(key: str) -> bytes:
    s = STREAMS[key]
    chans = "".join(
        f"<channel><label>{escape(c)}</label><unit>{escape(u)}</unit></channel>"
        for c, u in zip(s.channels, s.units)
    )
    xml = (
        '<?xml version="1.0"?><info>'
        f"<name>{escape(s.name)}</name><type>{escape(s.type)}</type>"
        f"<channel_count>{s.n_channels}</channel_count><nominal_srate>{s.rate_hz:g}</nominal_srate>"
        f"<channel_format>{s.fmt}</channel_format><source_id>repro-{key}</source_id>"
        f"<desc><channels>{chans}</channels><producer>repro.live {s.producer}</producer></desc>"
        "</info>"
    )
    return xml.encode()


def _samples(stream_id: int, key: str, stamps: np.ndarray, values) -> bytes:
    out = [struct.pack("<I", stream_id), _varlen(len(stamps))]
    if STREAMS[key].fmt == "string":
        for t, row in zip(stamps, values):
            out.append(struct.pack("<Bd", 8, float(t)))
            for v in row:
                text = str(v).encode()
                out.append(_varlen(len(text)) + text)
    else:
        n_ch = STREAMS[key].n_channels
        rec = np.empty(len(stamps), dtype=[("n", "u1"), ("t", "<f8"), ("x", "<f8", (n_ch,))])
        rec["n"], rec["t"], rec["x"] = 8, stamps, np.asarray(values, dtype=float).reshape(-1, n_ch)
        out.append(rec.tobytes())
    return b"".join(out)


def _footer_xml(stamps: np.ndarray) -> bytes:
    first, last = (float(stamps[0]), float(stamps[-1])) if len(stamps) else (0.0, 0.0)
    offsets = "".join(f"<offset><time>{t!r}</time><value>0</value></offset>" for t in sorted({first, last}))
    xml = (
        '<?xml version="1.0"?><info>'
        f"<first_timestamp>{first!r}</first_timestamp><last_timestamp>{last!r}</last_timestamp>"
        f"<sample_count>{len(stamps)}</sample_count><clock_offsets>{offsets}</clock_offsets></info>"
    )
    return xml.encode()


@validate_params(
    {
        "recording": [PATH, HasAttributes("streams", what="a LiveRecording")],
        "path": PATH,
        "keys": [Collection(), None],
        "duration_s": [DURATION_S, None],
    }
)
def write_xdf(recording, path, *, keys=None, duration_s: float | None = None) -> Path:
    """Write the streams ``keys`` (default: all it holds) of a recorded session as an XDF file.

    Parameters
    ----------
    recording : a :class:`repro.live.record.LiveRecording` or its folder.
    path : the ``.xdf`` file to write (its folder is created).
    keys : stream keys of :data:`repro.live.streams.STREAMS` to write.
    duration_s : only the samples of the first ``duration_s`` s (from the earliest sample of the
        streams written); None: everything.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from repro.io import xdf_streams
    >>> from repro.live.record import example_recording
    >>> from repro.live.xdf import write_xdf
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = write_xdf(example_recording(duration_s=1.0), Path(tmp) / "session.xdf")
    ...     rows = xdf_streams(path)
    >>> [(r["name"], r["samples"]) for r in rows]
    [('repro-emg', 1500), ('repro-skeleton', 30)]
    """
    from repro.live.record import LiveRecording, read_session  # noqa: PLC0415

    rec = recording if isinstance(recording, LiveRecording) else read_session(recording)
    keys = [k for k in rec.streams if k in STREAMS] if keys is None else list(keys)
    unknown = [k for k in keys if k not in rec.streams]
    if unknown:
        raise ValueError(f"keys: the recording holds no stream {unknown} (it has {sorted(rec.streams)})")
    frames = {k: rec.streams[k] for k in keys}
    firsts = [float(f["timestamp"].iloc[0]) for f in frames.values() if len(f)]
    end = min(firsts) + duration_s if duration_s is not None and firsts else math.inf
    when = datetime.now(UTC).isoformat(timespec="seconds")
    parts = [
        b"XDF:",
        _chunk(
            1, f'<?xml version="1.0"?><info><version>1.0</version><datetime>{when}</datetime></info>'.encode()
        ),
    ]
    cut = {}
    for i, key in enumerate(keys, start=1):
        f = frames[key][frames[key]["timestamp"] <= end]
        cut[key] = (f["timestamp"].to_numpy(float), f.drop(columns="timestamp").to_numpy())
        parts.append(_chunk(2, struct.pack("<I", i) + _header_xml(key)))
        t = cut[key][0]
        if len(t):
            parts.append(_chunk(4, struct.pack("<Idd", i, float(t[0]), 0.0)))
    for i, key in enumerate(keys, start=1):
        t, x = cut[key]
        for lo in range(0, len(t), _BLOCK):
            parts.append(_chunk(3, _samples(i, key, t[lo : lo + _BLOCK], x[lo : lo + _BLOCK])))
        parts.append(_chunk(5, BOUNDARY))
    for i, key in enumerate(keys, start=1):
        t = cut[key][0]
        if len(t):
            parts.append(_chunk(4, struct.pack("<Idd", i, float(t[-1]), 0.0)))
        parts.append(_chunk(6, struct.pack("<I", i) + _footer_xml(t)))
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(b"".join(parts))
    return out
