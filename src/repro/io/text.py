"""Readers for sEMG recordings: the MYO text files in ``data/`` and CSV/TSV exports of other amplifiers.

``read_myo`` reads one file of the MYO armband dataset of A. Frančič (myo-readings-dataset, MIT;
see ``data/README.md``): one line per sample, eight EMG channels as signed bytes and the gesture label,
comma-separated, no header, no timestamps, nominally 200 Hz.  ``read_myo_session`` reads a folder of
such files and skips (with a warning naming each) the ones that cannot be read.

``read_emg_csv`` reads a delimited text export (Delsys, Noraxon, OpenBCI and the like): one row per
sample, one column per channel, an optional header row and time columns.  Its sampling rate is always
stated by the caller; a time column, if present, is only used to check it.  Exports of several
sensors (Delsys Trigno) have a time column per sensor and sensors at different rates, so their
columns end at different rows: each channel ends at its last non-empty cell, and only the chosen
channels are parsed and checked.

All three return a :class:`Recording`, the type the feature functions accept.
"""

from __future__ import annotations

import re
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from repro import limits
from repro._checks import as_int, check_sampling_rate
from repro._constraints import CHANNELS, PATH, RATE_HZ, Boolean, Instance, validate_params
from repro.io.recording import Recording, SkippedFileWarning, existing_file

_COLUMN = [Instance(str, int), None]
_DELIMITER = [Instance(str), None]

__all__ = ["MYO_GESTURES", "MAX_CSV_COLUMNS", "read_myo", "read_myo_session", "read_emg_csv", "csv_columns"]

#: gesture labels of the myo-readings dataset.
MYO_GESTURES = {
    0: "rest",
    1: "wrist flexion",
    2: "wrist extension",
    3: "radial deviation",
    4: "ulnar deviation",
    5: "pronation",
    6: "supination",
    7: "fist",
}

_N_CHANNELS = 8
# ASCII digits only: Python's int() would also take "1_0" (as 10), " 1", "١" (Arabic-Indic one).
_INT = re.compile(r"[+-]?[0-9]+", re.ASCII)
_MYO_LINE = re.compile(r"[+-]?[0-9]+(?:[ \t]*,[ \t]*[+-]?[0-9]+){8}", re.ASCII)
#: Widest CSV/TSV accepted (columns): wider files are refused before they are split.
MAX_CSV_COLUMNS = limits.MAX_CSV_COLUMNS
_TIME_NAMES = {"t", "time", "times", "timestamp", "time_s", "t_s", "x[s]", "time[s]", "time (s)", "seconds"}


def _text_lines(p: Path) -> list[str]:
    """The file's lines, UTF-8 with or without a byte-order mark (Windows exports add one)."""
    try:
        return p.read_text(encoding="utf-8-sig").splitlines()
    except UnicodeDecodeError as exc:
        raise ValueError(f"{p} is not a text file (byte {exc.start} is not UTF-8)") from None


def _myo_line_error(p: Path, number: int, text: str) -> ValueError:
    """The most specific message for a MYO line that failed the fast pattern."""
    fields = text.split(",")
    if len(fields) != _N_CHANNELS + 1:
        return ValueError(
            f"{p}, line {number}: expected {_N_CHANNELS + 1} comma-separated "
            f"fields (8 EMG + label), got {len(fields)}: {text[:60]!r}"
        )
    return ValueError(f"{p}, line {number}: fields must be integers (ASCII digits), got {text[:60]!r}")


def _myo_rows(p: Path) -> list[str]:
    lines = _text_lines(p)
    while lines and not lines[-1].strip():
        lines.pop()
    if not lines:
        raise ValueError(f"{p} holds no samples (empty file)")
    for number, line in enumerate(lines, start=1):
        text = line.strip()
        if not _MYO_LINE.fullmatch(text):
            if not text:
                raise ValueError(f"{p}, line {number}: empty line inside the data")
            raise _myo_line_error(p, number, text)
    return lines


@validate_params({"path": PATH, "fs": RATE_HZ})
def read_myo(path, fs: float = 200.0) -> Recording:
    """Read one myo-readings file: 8 int8 EMG channels and a gesture label (0-7) per line.

    Parameters
    ----------
    path : str or pathlib.Path
        The ``.txt`` file (ASCII or UTF-8, a byte-order mark is accepted).
    fs : float, default 200.0
        Nominal sampling rate to attach, Hz (the MYO streams sEMG at 200 Hz).

    Raises
    ------
    FileNotFoundError : no such file.
    ValueError : an empty file, or a malformed line (wrong number of fields, a field that is not a
        plain integer, an EMG value outside [-128, 127], a label outside 0-7), naming the file and
        the 1-based line number.

    Examples
    --------
    >>> from repro.io import read_myo
    >>> from repro.paths import MYO_SESSION
    >>> rec = read_myo(MYO_SESSION / "0.txt")
    >>> rec.fs, rec.n_channels, rec.emg.dtype, rec.units[0]
    (200.0, 8, dtype('int8'), 'counts')
    """
    fs = check_sampling_rate(fs)
    p = existing_file(path)
    lines = _myo_rows(p)
    # Every field is a short run of ASCII digits by now; parsing as Python ints first keeps a
    # 40-digit label from overflowing int64 before the range check can name its line.
    values = [[int(v) for v in line.strip().split(",")] for line in lines]
    for number, row in enumerate(values, start=1):
        if any(v < -128 or v > 127 for v in row[:_N_CHANNELS]):
            raise ValueError(
                f"{p}, line {number}: EMG values must lie in [-128, 127] (int8), got {row[:_N_CHANNELS]}"
            )
        if row[-1] not in MYO_GESTURES:
            label = str(row[-1]) if abs(row[-1]) < 10**12 else f"{float(row[-1]):.3g}"
            raise ValueError(f"{p}, line {number}: the label must be a MYO gesture 0-7, got {label}")
    arr = np.asarray(values, dtype=np.int64)
    return Recording(
        emg=arr[:, :_N_CHANNELS].astype(np.int8),
        labels=arr[:, -1],
        fs=fs,
        path=p,
        channels=tuple(str(c + 1) for c in range(_N_CHANNELS)),
        units=("counts",) * _N_CHANNELS,
        source_format="myo",
    )


def _session_files(d: Path) -> list[Path]:
    files = [f for f in d.glob("*.txt") if _INT.fullmatch(f.stem) and not f.stem.startswith(("+", "-"))]
    if not files:
        raise ValueError(f"directory {d} holds no <number>.txt files")
    return sorted(files, key=lambda f: int(f.stem))


@validate_params({"directory": PATH, "fs": RATE_HZ, "strict": Boolean()})
def read_myo_session(directory, fs: float = 200.0, *, strict: bool = False) -> dict[int, Recording]:
    """Read every ``<number>.txt`` of a myo-readings session folder: {file number: recording}.

    A file that is empty or cannot be read (malformed line, not text, no permission) is skipped
    with a :class:`SkippedFileWarning` naming it and the reason; ``strict=True`` raises instead.

    Parameters
    ----------
    directory : the session folder (myo-readings: one file per gesture, ``0.txt``..``7.txt``).
    fs : nominal sampling rate to attach, Hz.
    strict : raise on the first file that cannot be read instead of skipping it.

    Raises
    ------
    FileNotFoundError : the folder does not exist.
    ValueError : no ``<number>.txt`` file, or none of them could be read (or, with ``strict``,
        any of them).

    Examples
    --------
    >>> import shutil
    >>> import tempfile
    >>> from pathlib import Path
    >>> from repro.io import read_myo_session
    >>> from repro.paths import MYO_SESSION
    >>> d = tempfile.TemporaryDirectory()  # two gestures of the shipped session (it has eight)
    >>> for name in ("0.txt", "3.txt", "README.md"):  # the README is not a <number>.txt: not read
    ...     _ = shutil.copy(MYO_SESSION / name, d.name)
    >>> session = read_myo_session(d.name)
    >>> sorted(session), session[3].fs, session[3].n_channels
    ([0, 3], 200.0, 8)
    >>> d.cleanup()
    """
    fs = check_sampling_rate(fs)
    if not isinstance(strict, (bool, np.bool_)):
        raise TypeError(f"strict must be a bool, got {type(strict).__name__}")
    if isinstance(directory, bool) or not isinstance(directory, (str, Path)) or not str(directory):
        raise TypeError(f"directory must be a folder path (str or Path), got {type(directory).__name__}")
    d = Path(directory)
    if not d.is_dir():
        raise FileNotFoundError(f"directory {d} is not a folder")
    out: dict[int, Recording] = {}
    for f in _session_files(d):
        try:
            out[int(f.stem)] = read_myo(f, fs)
        except (ValueError, OSError) as exc:
            if strict:
                raise
            warnings.warn(f"skipped {f}: {exc}", SkippedFileWarning, stacklevel=2)
    if not out:
        raise ValueError(f"directory {d}: none of its <number>.txt files could be read")
    return out


def _delimiter(p: Path, first: str, delimiter) -> str:
    if delimiter is not None:
        if not isinstance(delimiter, str) or len(delimiter) != 1 or delimiter in "\"'\r\n":
            raise ValueError(f"delimiter must be one character such as ',' or '\\t', got {delimiter!r}")
        return delimiter
    if p.suffix.lower() == ".tsv" or "\t" in first:
        return "\t"
    if ";" in first and "," not in first:
        return ";"
    return ","


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return "_" not in text


def _header(p: Path, lines: list[str], delimiter) -> tuple[list[str], bool, str]:
    """(column names, whether the first line is a header, delimiter) from the first non-blank line."""
    if not lines:
        raise ValueError(f"{p} holds no samples (empty file)")
    sep = _delimiter(p, lines[0], delimiter)
    width = lines[0].count(sep) + 1
    if width > MAX_CSV_COLUMNS:
        raise ValueError(f"{p} has {width} columns; at most MAX_CSV_COLUMNS = {MAX_CSV_COLUMNS} are read")
    first = [f.strip() for f in lines[0].split(sep)]
    has_header = not all(_is_number(f) for f in first)
    names = first if has_header else [str(i + 1) for i in range(len(first))]
    return names, has_header, sep


def _table(p: Path, delimiter) -> tuple[list[str], list[str], int, str]:
    """(column names, data lines, line number of the first data line, delimiter) of a delimited file.

    Without a header row the names are "1".."n".  Blank lines are dropped (line numbers in messages
    then count non-blank lines).  Every row must have as many fields as the first line; empty
    fields are kept (a sensor's column ends with empty cells).
    """
    lines = [line for line in _text_lines(p) if line.strip()]
    names, has_header, sep = _header(p, lines, delimiter)
    data = lines[1:] if has_header else lines
    if not data:
        raise ValueError(f"{p} has a header but no samples")
    offset = 2 if has_header else 1
    counts = np.fromiter((line.count(sep) for line in data), dtype=np.int64, count=len(data))
    wrong = np.flatnonzero(counts != len(names) - 1)
    if wrong.size:
        r = int(wrong[0])
        raise ValueError(
            f"{p}, line {r + offset}: expected {len(names)} {sep!r}-separated fields, got {counts[r] + 1}"
        )
    return names, data, offset, sep


def _grid(data: list[str], sep: str, width: int) -> np.ndarray:
    """(rows, columns) object array of the fields (every row has ``width`` fields by now)."""
    return np.array(sep.join(data).split(sep), dtype=object).reshape(len(data), width)


def _column_index(names: list[str], key, p: Path, arg: str) -> int:
    """0-based index of column ``key`` (a header name or an index) given as argument ``arg``."""
    if isinstance(key, str):
        if key not in names:
            raise ValueError(f"{arg}: {p} has no column {key!r} (it has {names[:20]})")
        return names.index(key)
    i = as_int(key, arg, minimum=0)
    if i >= len(names):
        raise ValueError(f"{arg}: index {i} but {p} has {len(names)} columns (0-based)")
    return i


def _lengths(cells: np.ndarray, idx: list[int], names: list[str], p: Path, offset: int) -> np.ndarray:
    """(k,) length of each column ``idx``: the row after its last non-empty cell; raises on a bad cell.

    Every cell before a column's end must be a finite number (no NaN, inf, empty cell or digit
    separator ``_``), checked in one vectorised pass over the chosen cells.
    """
    sub = cells[:, idx]
    n, k = sub.shape
    text = pd.Series(sub.ravel(order="F"), dtype=object).str.strip()
    values = pd.to_numeric(text, errors="coerce").to_numpy(dtype=float).reshape(k, n).T
    filled = (text != "").to_numpy().reshape(k, n).T
    lengths = np.where(filled.any(axis=0), n - np.argmax(filled[::-1], axis=0), 0)
    inside = np.arange(n)[:, None] < lengths[None, :]
    odd = text.str.contains("_", regex=False).to_numpy().reshape(k, n).T
    bad = inside & (~np.isfinite(values) | odd)
    if bad.any() or not lengths.all():
        c = int(np.flatnonzero(bad.any(axis=0) | (lengths == 0))[0])
        r = int(np.argmax(bad[:, c])) if bad[:, c].any() else 0
        why = "" if lengths[c] else " (the column holds no samples)"
        raise ValueError(
            f"{p}, line {r + offset}: column {names[idx[c]]!r} must be a finite number, "
            f"got {str(sub[r, c]).strip()!r}{why}"
        )
    return lengths


def _numeric(data: list[str], sep: str, idx: list[int], names: list[str], p: Path, offset: int):
    """((rows, k) float64 values, (k,) lengths) of the columns ``idx`` of the data lines.

    numpy's C parser (``loadtxt``, exact decimal conversion) reads the columns at once; when it
    meets a cell that is not a number (an empty cell below a shorter sensor's end, or bad text),
    :func:`_lengths` finds each column's end or the bad cell, and the complete rows are re-read.
    """
    try:
        values = np.loadtxt(data, delimiter=sep, usecols=idx, ndmin=2, dtype=float, comments=None)
        lengths = np.full(len(idx), len(data))
    except ValueError:
        lengths = _lengths(_grid(data, sep, len(names)), idx, names, p, offset)
        n = int(lengths.min())
        values = np.loadtxt(data[:n], delimiter=sep, usecols=idx, ndmin=2, dtype=float, comments=None)
        values = np.vstack([values, np.full((len(data) - n, len(idx)), np.nan)])
    bad = ~np.isfinite(values[: int(lengths.min())])
    if bad.any():
        r, c = (int(v) for v in np.argwhere(bad)[0])
        cell = data[r].split(sep)[idx[c]].strip()
        raise ValueError(
            f"{p}, line {r + offset}: column {names[idx[c]]!r} must be a finite number, got {cell!r}"
        )
    return values, lengths


def _check_time(t: np.ndarray, fs: float, p: Path, name: str) -> None:
    if t.size < 2:
        return
    step = np.median(np.diff(t))
    if not step > 0 or abs(1.0 / step - fs) > 0.01 * fs:
        raise ValueError(
            f"fs={fs:g} Hz does not match the time column {name!r} of {p} "
            f"(median step {step:.6g} s, i.e. {1 / step if step > 0 else float('nan'):.6g} Hz)"
        )


def _time_columns(names: list[str]) -> list[int]:
    return [i for i, n in enumerate(names) if n.strip().lower() in _TIME_NAMES]


def _own_time(i: int, times: list[int]) -> int | None:
    """The time column of channel column ``i``: the nearest one on its left (a sensor's own), else the first."""
    left = [t for t in times if t < i]
    return left[-1] if left else (times[0] if times else None)


def csv_layout(path, *, delimiter=None) -> tuple[list[str], list[int]]:
    """(every column name, 0-based indices of the channel columns) of a CSV/TSV file.

    Reads the first non-blank line only.  The channel columns are all but the time columns.
    """
    p = existing_file(path)
    with open(p, encoding="utf-8-sig") as fh:
        try:
            first = next((line for line in fh if line.strip()), "")
        except UnicodeDecodeError as exc:
            raise ValueError(f"{p} is not a text file (byte {exc.start} is not UTF-8)") from None
    names, _, _ = _header(p, [first.rstrip("\r\n")] if first else [], delimiter)
    times = set(_time_columns(names))
    return names, [i for i in range(len(names)) if i not in times]


@validate_params({"path": PATH, "delimiter": _DELIMITER})
def csv_columns(path, *, delimiter=None) -> tuple[str, ...]:
    r"""The channel columns of a CSV/TSV file, in order (every column but the time columns).

    The channel numbering of :func:`repro.io.read_recording` (``channels=[0]`` is the first of
    them); reads the first non-blank line only.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from repro.io import csv_columns
    >>> d = tempfile.TemporaryDirectory()
    >>> path = Path(d.name) / "export.csv"
    >>> _ = path.write_text("time,EMG 1,EMG 2\n0.0,1,2\n0.001,3,4\n")
    >>> csv_columns(path)
    ('EMG 1', 'EMG 2')
    >>> d.cleanup()
    """
    names, idx = csv_layout(path, delimiter=delimiter)
    return tuple(names[i] for i in idx)


def _channel_columns(names, columns, t_idx, l_idx, p) -> list[int]:
    if columns is None:
        times = set(_time_columns(names)) | ({t_idx} if t_idx is not None else set())
        idx = [i for i in range(len(names)) if i not in times and i != l_idx]
    else:
        keys = [columns] if isinstance(columns, (str, int, np.integer)) else list(columns)
        idx = [_column_index(names, k, p, "columns") for k in keys]
    if not idx:
        raise ValueError(f"columns: {p} has no channel column left")
    return idx


def _one_length(lengths: np.ndarray, idx: list[int], names: list[str], p: Path) -> int:
    if np.all(lengths == lengths[0]):
        return int(lengths[0])
    parts = ", ".join(f"{names[i]!r}: {n}" for i, n in zip(idx, lengths.tolist()))
    raise ValueError(
        f"{p}: the chosen channels have different lengths ({parts} samples): sensors at different "
        "rates are read one at a time (columns=..., on the command line --channel N)"
    )


@validate_params(
    {
        "path": PATH,
        "fs": RATE_HZ,
        "columns": CHANNELS,
        "label_column": _COLUMN,
        "time_column": _COLUMN,
        "delimiter": _DELIMITER,
    }
)
def read_emg_csv(path, fs, columns=None, *, label_column=None, time_column=None, delimiter=None) -> Recording:
    r"""Read a CSV/TSV export of any amplifier: one row per sample, one column per channel.

    The sampling rate is stated, never guessed.  A header row is recognised by a non-numeric field;
    a column named like time ("t", "time", "time_s", "Time (s)", "X[s]", ...) is not a channel.
    Each channel is checked against its own time column (the nearest one on its left, as in Delsys
    exports with a time column per sensor; else the first one), whose median step must agree with
    ``fs`` within 1 %.  A channel ends at its last non-empty cell (a sensor at a lower rate leaves
    empty cells below its last sample); only the chosen channels are parsed, they must be complete
    up to their end and all of one length.  The parse is vectorised (numpy's C parser, ``loadtxt``,
    over every chosen cell): a 2-row file of 100,000 columns reads in well under a second.

    Parameters
    ----------
    path : str or pathlib.Path
        The file; UTF-8 (a byte-order mark is accepted); delimiter ``','``, ``';'`` or tab (``.tsv``
        or a tab in the first line), or ``delimiter``.  At most :data:`MAX_CSV_COLUMNS` columns.
    fs : float
        Sampling rate of the rows, Hz (required).
    columns : sequence of str or int, optional
        The channel columns, in order: header names or 0-based column indices (default: every column
        but the time and label columns).
    label_column : str or int, optional
        Name or index of an integer label column (default: none, labels are 0).
    time_column : str or int, optional
        Name or index of the time column in s for every channel (default: each channel's own, found
        by its name, if any).
    delimiter : str, optional
        One character, overriding the detection.

    Returns
    -------
    :class:`Recording` with float64 ``emg`` (samples, channels) and ``channels`` the column names.

    Raises
    ------
    FileNotFoundError : no such file.
    ValueError : empty or too wide file, rows with another number of fields than the first line, a
        cell that is not a finite number inside a chosen column (naming line and column), chosen
        channels of different lengths, an unknown column, or ``fs`` disagreeing with a time column.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> import numpy as np
    >>> from repro.io import read_emg_csv
    >>> d = tempfile.TemporaryDirectory()
    >>> path = Path(d.name) / "trigno.csv"
    >>> _ = path.write_text("X[s],EMG 1,label\n0.0000,0.5,0\n0.0005,-0.25,0\n0.0010,0.125,1\n")
    >>> rec = read_emg_csv(path, 2000, columns=["EMG 1"], label_column="label")
    >>> rec.emg[:, 0].tolist(), rec.labels.tolist(), rec.channels
    ([0.5, -0.25, 0.125], [0, 0, 1], ('EMG 1',))
    >>> read_emg_csv(path, 1000)
    Traceback (most recent call last):
        ...
    ValueError: fs=1000 Hz does not match the time column 'X[s]' of .../trigno.csv (...
    >>> d.cleanup()
    """
    fs = check_sampling_rate(fs)
    p = existing_file(path)
    names, data, offset, sep = _table(p, delimiter)
    t_fixed = None if time_column is None else _column_index(names, time_column, p, "time_column")
    l_idx = None if label_column is None else _column_index(names, label_column, p, "label_column")
    idx = _channel_columns(names, columns, t_fixed, l_idx, p)
    emg, lengths = _numeric(data, sep, idx, names, p, offset)
    n = _one_length(lengths, idx, names, p)
    data = data[:n]
    times = _time_columns(names) if t_fixed is None else [t_fixed]
    for t_idx in sorted({_own_time(i, times) for i in idx} - {None}):
        t, _ = _numeric(data, sep, [t_idx], names, p, offset)
        _check_time(t[:, 0], fs, p, names[t_idx])
    labels = np.zeros(n, dtype=np.int64)
    if l_idx is not None:
        raw = _numeric(data, sep, [l_idx], names, p, offset)[0][:, 0]
        if np.any(raw != np.round(raw)) or np.any(np.abs(raw) > 2**31):
            raise ValueError(f"label_column {names[l_idx]!r} of {p} must hold integers")
        labels = raw.astype(np.int64)
    return Recording(
        emg=emg[:n],
        labels=labels,
        fs=fs,
        path=p,
        channels=tuple(names[i] for i in idx),
        units=("",) * len(idx),
        source_format="csv",
    )
