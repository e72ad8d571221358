"""Readers of real recordings, one :class:`Recording` type for all of them.

``read_recording(path, fs=None, channels=None, stream=None)`` reads every supported format, chosen
by the file's content and extension (:func:`detect_format`, :data:`FORMATS`):

- EDF / EDF+ / BDF (most amplifiers, OpenBCI) through ``edfio``  (``repro.io.binary``);
- XDF (LabRecorder, several streams) through ``pyxdf``            (``repro.io.xdf``);
- C3D analog channels (motion capture with EMG) through ``ezc3d`` (``repro.io.binary``);
- WAV (Backyard Brains and other hobby recorders) through ``scipy.io.wavfile``;
- CSV/TSV exports and the MYO armband's text files                (``repro.io.text``).

Every reader checks the file's structure first and raises ``ValueError`` naming the file and what
is wrong.  A :class:`Recording` selects channels (``select``) and resamples (``resample``,
``scipy.signal.resample_poly``); every feature function accepts it in place of (samples, fs).
"""

from repro.io.binary import read_c3d, read_edf, read_wav
from repro.io.read import EXTENSIONS, FORMATS, detect_format, read_recording
from repro.io.recording import (
    MAX_RESAMPLE_FACTOR,
    ChannelError,
    MyoRecording,
    Recording,
    RecordingWarning,
    SkippedFileWarning,
)
from repro.io.text import MAX_CSV_COLUMNS, MYO_GESTURES, csv_columns, read_emg_csv, read_myo, read_myo_session
from repro.io.xdf import read_xdf, xdf_streams

__all__ = [
    "ChannelError",
    "EXTENSIONS",
    "FORMATS",
    "MAX_CSV_COLUMNS",
    "MAX_RESAMPLE_FACTOR",
    "MYO_GESTURES",
    "MyoRecording",
    "Recording",
    "RecordingWarning",
    "SkippedFileWarning",
    "csv_columns",
    "detect_format",
    "read_c3d",
    "read_edf",
    "read_emg_csv",
    "read_myo",
    "read_myo_session",
    "read_recording",
    "read_wav",
    "read_xdf",
    "xdf_streams",
]
