"""Readers for the real recordings in ``data/``.

``read_myo`` reads one file of the MYO armband dataset of A. Frančič (myo-readings-dataset, MIT;
see ``data/README.md``): one line per sample, eight EMG channels as signed bytes and the gesture label,
comma-separated, no header, no timestamps, nominally 200 Hz.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["MYO_GESTURES", "MyoRecording", "read_myo", "read_myo_session"]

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


@dataclass(frozen=True)
class MyoRecording:
    """One MYO recording.

    Attributes
    ----------
    emg : (samples, 8) int8 sEMG, device counts (column 1 is the MYO's second channel).
    labels : (samples,) int gesture label of each sample (:data:`MYO_GESTURES`).
    fs : nominal sampling rate, Hz (200; the files carry no timestamps).
    path : the file read.
    """

    emg: np.ndarray
    labels: np.ndarray
    fs: float
    path: Path

    @property
    def duration_s(self) -> float:
        return self.emg.shape[0] / self.fs

    def segments(self, label: int) -> list[slice]:
        """Contiguous runs of samples carrying ``label``, as slices, in order."""
        hit = np.concatenate([[False], self.labels == label, [False]])
        edges = np.flatnonzero(np.diff(hit.astype(np.int8)))
        return [slice(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2])]


def read_myo(path, fs: float = 200.0) -> MyoRecording:
    """Read one myo-readings file: 8 int8 EMG channels and a gesture label per line.

    Parameters
    ----------
    path : the ``.txt`` file.
    fs : nominal sampling rate to attach, Hz (the MYO streams sEMG at 200 Hz).

    Raises
    ------
    FileNotFoundError : no such file.
    ValueError : an empty file, or a malformed line (wrong number of fields, a non-integer, an EMG
        value outside [-128, 127], a negative label), naming the file and the 1-based line number.
    """
    from repro._checks import check_sampling_rate  # noqa: PLC0415

    fs = check_sampling_rate(fs)
    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"path {p} is not a file")
    rows = []
    with p.open("r", encoding="ascii", errors="replace") as fh:
        for number, line in enumerate(fh, start=1):
            text = line.strip()
            if not text:
                if fh.read().strip():
                    raise ValueError(f"{p}, line {number}: empty line inside the data")
                break
            fields = text.split(",")
            if len(fields) != _N_CHANNELS + 1:
                raise ValueError(
                    f"{p}, line {number}: expected {_N_CHANNELS + 1} comma-separated "
                    f"fields (8 EMG + label), got {len(fields)}: {text[:60]!r}"
                )
            try:
                values = [int(v) for v in fields]
            except ValueError:
                raise ValueError(f"{p}, line {number}: fields must be integers, got {text[:60]!r}") from None
            if any(v < -128 or v > 127 for v in values[:_N_CHANNELS]):
                raise ValueError(
                    f"{p}, line {number}: EMG values must lie in [-128, 127] (int8), "
                    f"got {values[:_N_CHANNELS]}"
                )
            if values[-1] < 0:
                raise ValueError(f"{p}, line {number}: the label must be >= 0, got {values[-1]}")
            rows.append(values)
    if not rows:
        raise ValueError(f"{p} holds no samples")
    arr = np.asarray(rows, dtype=np.int64)
    return MyoRecording(emg=arr[:, :_N_CHANNELS].astype(np.int8), labels=arr[:, -1], fs=fs, path=p)


def read_myo_session(directory, fs: float = 200.0) -> dict[int, MyoRecording]:
    """Read every ``<gesture>.txt`` of a myo-readings session folder: {gesture number: recording}."""
    d = Path(directory)
    if not d.is_dir():
        raise FileNotFoundError(f"directory {d} is not a folder")
    files = sorted((f for f in d.glob("*.txt") if f.stem.isdigit()), key=lambda f: int(f.stem))
    if not files:
        raise ValueError(f"{d} holds no <gesture>.txt files")
    return {int(f.stem): read_myo(f, fs) for f in files}
