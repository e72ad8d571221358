"""Readers for sEMG recordings: the MYO text files in ``data/`` and CSV/TSV exports of other amplifiers.

``read_myo`` reads one file of the MYO armband dataset of A. Frančič (myo-readings-dataset, MIT;
see ``data/README.md``): one line per sample, eight EMG channels as signed bytes and the gesture label,
comma-separated, no header, no timestamps, nominally 200 Hz.  ``read_myo_session`` reads a folder of
such files and skips (with a warning naming each) the ones that cannot be read.

``read_emg_csv`` reads a delimited text export (Delsys, Noraxon, OpenBCI and the like): one row per
sample, one column per channel, an optional header row and time column.  Its sampling rate is always
stated by the caller; a time column, if present, is only used to check it.

All three return a :class:`Recording`, the type the feature functions accept.
"""

from __future__ import annotations

import re
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from repro._checks import as_int, check_sampling_rate

__all__ = [
    "MYO_GESTURES",
    "Recording",
    "MyoRecording",
    "SkippedFileWarning",
    "read_myo",
    "read_myo_session",
    "read_emg_csv",
]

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
_TIME_NAMES = {"t", "time", "times", "timestamp", "time_s", "t_s", "x[s]", "time[s]", "time (s)", "seconds"}


class SkippedFileWarning(UserWarning):
    """A file of a session folder was skipped because it is empty or cannot be read."""


@dataclass(frozen=True)
class Recording:
    """One sEMG recording, (samples, channels), with its per-sample labels.

    Attributes
    ----------
    emg : (samples, channels) sEMG: int8 device counts from :func:`read_myo` (column 1 is the MYO's
        second channel), float64 in the file's unit from :func:`read_emg_csv`.
    labels : (samples,) int label of each sample (:data:`MYO_GESTURES` for MYO files; the label
        column of a CSV, or zeros).
    fs : sampling rate, Hz (MYO: nominal 200; the files carry no timestamps).
    path : the file read.
    channels : name of each column of ``emg`` (MYO: "1".."8"; CSV: the header, or "1".."n").
    """

    emg: np.ndarray
    labels: np.ndarray
    fs: float
    path: Path
    channels: tuple[str, ...] = ()

    @property
    def duration_s(self) -> float:
        return self.emg.shape[0] / self.fs

    @property
    def n_channels(self) -> int:
        return self.emg.shape[1]

    def segments(self, label: int) -> list[slice]:
        """Contiguous runs of samples carrying ``label``, as slices, in order."""
        label = as_int(label, "label")
        hit = np.concatenate([[False], self.labels == label, [False]])
        edges = np.flatnonzero(np.diff(hit.astype(np.int8)))
        return [slice(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2])]


#: The name the MYO reader has always returned; the same class as :class:`Recording`.
MyoRecording = Recording


def _existing_file(path, name: str = "path") -> Path:
    if isinstance(path, bool) or not isinstance(path, (str, Path)) or not str(path):
        raise TypeError(f"{name} must be a file path (str or Path), got {type(path).__name__}")
    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"{name} {p} is not a file")
    return p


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


def read_myo(path, fs: float = 200.0) -> Recording:
    """Read one myo-readings file: 8 int8 EMG channels and a gesture label (0-7) per line.

    Parameters
    ----------
    path : the ``.txt`` file (ASCII or UTF-8, a byte-order mark is accepted).
    fs : nominal sampling rate to attach, Hz (the MYO streams sEMG at 200 Hz).

    Raises
    ------
    FileNotFoundError : no such file.
    ValueError : an empty file, or a malformed line (wrong number of fields, a field that is not a
        plain integer, an EMG value outside [-128, 127], a label outside 0-7), naming the file and
        the 1-based line number.
    """
    fs = check_sampling_rate(fs)
    p = _existing_file(path)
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
    )


def _session_files(d: Path) -> list[Path]:
    files = [f for f in d.glob("*.txt") if _INT.fullmatch(f.stem) and not f.stem.startswith(("+", "-"))]
    if not files:
        raise ValueError(f"directory {d} holds no <number>.txt files")
    return sorted(files, key=lambda f: int(f.stem))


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


def _table(p: Path, delimiter) -> tuple[list[str], list[list[str]], int]:
    """(column names, rows of fields, line number of the first row) of a delimited text file.

    Without a header row the names are "1".."n".  Blank lines are dropped (line numbers in messages
    then count non-blank lines).
    """
    lines = [line for line in _text_lines(p) if line.strip()]
    if not lines:
        raise ValueError(f"{p} holds no samples (empty file)")
    sep = _delimiter(p, lines[0], delimiter)
    first = [f.strip() for f in lines[0].split(sep)]
    has_header = not all(_is_number(f) for f in first)
    names = first if has_header else [str(i + 1) for i in range(len(first))]
    rows = [[f.strip() for f in line.split(sep)] for line in lines[1 if has_header else 0 :]]
    if not rows:
        raise ValueError(f"{p} has a header but no samples")
    for number, row in enumerate(rows, start=2 if has_header else 1):
        if len(row) != len(names):
            raise ValueError(
                f"{p}, line {number}: expected {len(names)} {sep!r}-separated fields, got {len(row)}"
            )
    return names, rows, 2 if has_header else 1


def _column_index(names: list[str], key, p: Path, arg: str) -> int:
    """0-based index of column ``key`` (a header name or an index) given as argument ``arg``."""
    if isinstance(key, str):
        if key not in names:
            raise ValueError(f"{arg}: {p} has no column {key!r} (it has {names})")
        return names.index(key)
    i = as_int(key, arg, minimum=0)
    if i >= len(names):
        raise ValueError(f"{arg}: index {i} but {p} has {len(names)} columns (0-based)")
    return i


def _numeric(rows: list[list[str]], idx: list[int], names: list[str], p: Path, offset: int) -> np.ndarray:
    frame = pd.DataFrame([[row[i] for i in idx] for row in rows], columns=[names[i] for i in idx])
    values = frame.apply(pd.to_numeric, errors="coerce").to_numpy(dtype=float)
    bad = ~np.isfinite(values) | frame.apply(lambda c: c.str.contains("_", regex=False)).to_numpy()
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise ValueError(
            f"{p}, line {r + offset}: column {names[idx[c]]!r} must be a finite number, got {rows[r][idx[c]]!r}"
        )
    return values


def _check_time(t: np.ndarray, fs: float, p: Path, name: str) -> None:
    if t.size < 2:
        return
    step = np.median(np.diff(t))
    if not step > 0 or abs(1.0 / step - fs) > 0.01 * fs:
        raise ValueError(
            f"fs={fs:g} Hz does not match the time column {name!r} of {p} "
            f"(median step {step:.6g} s, i.e. {1 / step if step > 0 else float('nan'):.6g} Hz)"
        )


def read_emg_csv(path, fs, columns=None, *, label_column=None, time_column=None, delimiter=None) -> Recording:
    """Read a CSV/TSV export of any amplifier: one row per sample, one column per channel.

    The sampling rate is stated, never guessed.  A header row is recognised by a non-numeric field;
    a column named like time ("t", "time", "time_s", "Time (s)", "X[s]", ...) is not a channel,
    and its median step must agree with ``fs`` within 1 %.

    Parameters
    ----------
    path : the file; UTF-8 (a byte-order mark is accepted); delimiter ``','``, ``';'`` or tab
        (``.tsv`` or a tab in the first line), or ``delimiter``.
    fs : sampling rate of the rows, Hz (required).
    columns : the channel columns, in order: header names or 0-based indices (default: every column
        but the time and label columns).
    label_column : name or index of an integer label column (default: none, labels are 0).
    time_column : name or index of the time column in s (default: found by its name, if any).
    delimiter : one character, overriding the detection.

    Returns
    -------
    :class:`Recording` with float64 ``emg`` (samples, channels) and ``channels`` the column names.

    Raises
    ------
    FileNotFoundError : no such file.
    ValueError : empty file, ragged rows, a cell that is not a finite number (naming line and
        column), an unknown column, or ``fs`` disagreeing with the time column.
    """
    fs = check_sampling_rate(fs)
    p = _existing_file(path)
    names, rows, offset = _table(p, delimiter)
    t_idx = None if time_column is None else _column_index(names, time_column, p, "time_column")
    if t_idx is None:
        t_idx = next((i for i, n in enumerate(names) if n.strip().lower() in _TIME_NAMES), None)
    l_idx = None if label_column is None else _column_index(names, label_column, p, "label_column")
    if columns is None:
        idx = [i for i in range(len(names)) if i not in (t_idx, l_idx)]
    else:
        keys = [columns] if isinstance(columns, (str, int, np.integer)) else list(columns)
        idx = [_column_index(names, k, p, "columns") for k in keys]
    if not idx:
        raise ValueError(f"columns: {p} has no channel column left")
    emg = _numeric(rows, idx, names, p, offset)
    if t_idx is not None:
        _check_time(_numeric(rows, [t_idx], names, p, offset)[:, 0], fs, p, names[t_idx])
    labels = np.zeros(emg.shape[0], dtype=np.int64)
    if l_idx is not None:
        raw = _numeric(rows, [l_idx], names, p, offset)[:, 0]
        if np.any(raw != np.round(raw)) or np.any(np.abs(raw) > 2**31):
            raise ValueError(f"label_column {names[l_idx]!r} of {p} must hold integers")
        labels = raw.astype(np.int64)
    return Recording(emg=emg, labels=labels, fs=fs, path=p, channels=tuple(names[i] for i in idx))
