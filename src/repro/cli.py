"""The ``repro`` command line: the library's pipelines on your own recordings.

    repro features FILE... [--fs HZ] [--channel N] [--band low|mid|high] [--window 2] [--resample HZ]
    repro onset SESSION_DIR [--channel 2] [--band low] [--window 2] [-o OUT_DIR]
    repro fatigue EMG.csv --fs HZ --mvc MV --t-end S [--recovery-rate R] [--activation-threshold A] [-o out.csv]
    repro arbitrate METRICS.csv [--rate 200] [-o out.csv]
    repro live | replay | calibrate ...   (paper 2 online: repro.live.cli)

Each subcommand is a thin layer over public library functions (``repro.io`` readers,
``repro.emg.aie_aif``, the onset chain of paper 1's Fig. 6
(``repro.experiments.fatigue_learning.onset_analysis``/``onset_sidecar``, drawn by
``repro.plotting.fatigue_learning.draw_onset``), ``repro.fatigue.FatigueModel``,
``repro.emg.linear_envelope``/``activation``, ``repro.arbitration.Arbiter``).  Bad input exits with
code 2 and one line on stderr (``repro <command>: error: ...``), never a traceback.  Channels are
numbered from 1 on the command line (the MYO's "channel 2" is the biceps), from 0 in the library.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from repro._constraints import Collection, validate_params

__all__ = ["main", "build_parser", "BANDS"]

#: Band names of the command line -> subband index of :func:`repro.emg.subbands` (default edges).
BANDS = {"low": 0, "mid": 1, "high": 2}


class UsageError(Exception):
    """Bad command-line input: reported as one line with exit code 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line instead of argparse's usage block
        raise UsageError(f"{message} (see {self.prog} --help)")


def _progress(iterable, **kwargs):
    from tqdm import tqdm  # noqa: PLC0415 (only the long loops need it)

    # disable=None: a bar on a terminal, nothing when stderr is a file or a pipe (tests, scripts).
    return tqdm(iterable, disable=None, leave=False, file=sys.stderr, **kwargs)


def _note(args, text: str) -> None:
    print(f"repro {args.command}: {text}", file=sys.stderr)


# --------------------------------------------------------------------------------------------
# reading
# --------------------------------------------------------------------------------------------


def _read(path: Path, fs, fmt: str, channels=None, stream=None, resample=None):
    """One recording of any format (``repro.io.read_recording``); CSV/TSV need ``--fs``."""
    from repro.io import ChannelError, detect_format, read_recording  # noqa: PLC0415

    kind = detect_format(path) if fmt == "auto" else fmt
    if kind == "csv" and fs is None:
        raise UsageError(f"{path}: --fs is required for CSV/TSV files (the sampling rate is never guessed)")
    try:
        rec = read_recording(path, fs=fs, channels=channels, stream=stream, format=kind)
    except ChannelError as exc:
        if not all(isinstance(c, int) for c in channels):
            raise
        asked = ", ".join(str(c + 1) for c in channels)
        raise UsageError(f"--channel {asked}: {path} has channels 1..{exc.n_channels}") from None
    return rec if resample is None else rec.resample(resample)


def _session_files(directory: Path) -> list[Path]:
    from repro.io import EXTENSIONS  # noqa: PLC0415

    files = [f for f in directory.iterdir() if f.suffix.lower() in EXTENSIONS and f.stem.isascii()]
    return sorted((f for f in files if f.stem.isdigit()), key=lambda f: int(f.stem))


def _read_session(directory: Path, args, channel: int) -> dict:
    """{trial number: recording of ``channel`` (0-based)} of a folder of ``<number>.<ext>`` files.

    A folder of MYO ``<number>.txt`` files only is read by ``read_myo_session``; any other folder
    file by file through ``read_recording`` (unreadable files are skipped with a warning).
    """
    from repro.io import ChannelError, SkippedFileWarning, read_myo_session  # noqa: PLC0415

    if not directory.is_dir():
        raise FileNotFoundError(f"SESSION_DIR {directory} is not a folder")
    files = _session_files(directory)
    fs, fmt = args.fs, args.format
    if fmt == "myo" or (fmt == "auto" and all(f.suffix.lower() == ".txt" for f in files)):
        session = read_myo_session(directory, 200.0 if fs is None else fs)
        try:
            chosen = {k: r.select([channel]) for k, r in session.items()}
        except ChannelError as exc:
            raise UsageError(
                f"--channel {channel + 1}: {directory} has channels 1..{exc.n_channels}"
            ) from None
        return {k: (r if args.resample is None else r.resample(args.resample)) for k, r in chosen.items()}
    if fmt == "auto" and any(f.suffix.lower() in (".csv", ".tsv") for f in files) and fs is None:
        raise UsageError(
            f"{directory}: --fs is required for CSV/TSV files (the sampling rate is never guessed)"
        )
    out = {}
    for f in files:
        try:
            out[int(f.stem)] = _read(
                f, fs, fmt, channels=[channel], stream=args.stream, resample=args.resample
            )
        except (ValueError, OSError) as exc:
            warnings.warn(f"skipped {f}: {exc}", SkippedFileWarning, stacklevel=2)
    if not out:
        raise ValueError(f"SESSION_DIR {directory}: none of its <number>.<ext> recordings could be read")
    return out


def _channel_index(channel: int) -> int:
    """The 0-based index of a 1-based ``--channel`` (its upper bound is the file's, checked on reading)."""
    if channel < 1:
        raise UsageError(f"--channel {channel}: channels are numbered from 1")
    return channel - 1


def _write_table(frame: pd.DataFrame, output, args, what: str) -> None:
    if output is None:
        frame.to_csv(sys.stdout, index=False, float_format="%.10g")
        return
    out = Path(output)
    out.parent.mkdir(parents=True, exist_ok=True)
    frame.to_csv(out, index=False, float_format="%.10g")
    _note(args, f"wrote {len(frame)} rows ({what}) to {out}")


# --------------------------------------------------------------------------------------------
# repro features
# --------------------------------------------------------------------------------------------


def cmd_features(args) -> int:
    """AIE/AIF per window, band and channel of each file (paper 1, Eq. 1), one tidy CSV."""
    from repro.emg import aie_aif, band_limits  # noqa: PLC0415

    frames = []
    for path in _progress(args.files, desc="features", unit="file"):
        chosen = None if args.channel is None else [_channel_index(args.channel)]
        rec = _read(Path(path), args.fs, args.format, chosen, args.stream, args.resample)
        numbers = list(range(1, rec.n_channels + 1)) if chosen is None else [args.channel]
        try:
            table = aie_aif(rec, window_s=args.window, method=args.method)
        except ValueError as exc:
            raise ValueError(f"{path}: {exc}") from None
        if args.band is not None:
            table = table[table.band == BANDS[args.band]]
        limits = band_limits(rec.fs)
        names = rec.channels or tuple(str(n) for n in numbers)
        frames.append(
            pd.DataFrame(
                {
                    "file": str(path),
                    "channel": [numbers[c] for c in table.channel],
                    "channel_name": [names[c] for c in table.channel],
                    "band": [list(BANDS)[b] for b in table.band],
                    "band_low_hz": [limits[b][0] for b in table.band],
                    "band_high_hz": [limits[b][1] for b in table.band],
                    "t_start_s": table.t_start.to_numpy(),
                    "aie": table.aie.to_numpy(),
                    "aif_hz": table.aif.to_numpy(),
                    "invalid_fraction": table.invalid_fraction.to_numpy(),
                }
            )
        )
    out = pd.concat(frames, ignore_index=True)
    _write_table(out, args.output, args, f"{len(args.files)} file(s), {args.window:g} s windows")
    return 0


# --------------------------------------------------------------------------------------------
# repro onset
# --------------------------------------------------------------------------------------------


def trust_flags(onset) -> dict[str, bool]:
    """Every boolean field and property of an onset result, by name (fields first, then properties)."""
    flags = {}
    for f in dataclasses.fields(onset):
        value = getattr(onset, f.name)
        if isinstance(value, (bool, np.bool_)):
            flags[f.name] = bool(value)
    for name in sorted(vars(type(onset))):
        if isinstance(getattr(type(onset), name), property) and not name.startswith("_"):
            value = getattr(onset, name)
            if isinstance(value, (bool, np.bool_)):
                flags[name] = bool(value)
    return flags


def _onset_analysis(session: dict, args):
    """The experiments' onset chain (:func:`repro.experiments.fatigue_learning.onset_analysis`) on a
    session read from a folder: one trial per recording, channel 0 (the one ``--channel`` chose)."""
    from repro.experiments.fatigue_learning import OnsetTrials, onset_analysis  # noqa: PLC0415

    numbers = sorted(session)
    rates = {session[n].fs for n in numbers}
    if len(rates) > 1:
        raise ValueError(f"the trials have different rates ({sorted(rates)} Hz); use --resample HZ")
    recordings = tuple(session[n].emg for n in numbers)
    trials = OnsetTrials(recordings, rates.pop(), np.array(numbers), "real", None, float("nan"))
    analysis = onset_analysis(trials, channel=0, band=BANDS[args.band], window_s=args.window)
    # the recordings hold --channel alone; the analysis names the file's channel (its figure's label)
    return dataclasses.replace(analysis, channel=_channel_index(args.channel)), trials


def _no_selection_reason(onset) -> str:
    if not onset.ok:
        return "the onset is not usable (" + ("; ".join(onset.reasons) or "no inflection") + ")"
    return "the onset leaves fewer than 3 trials on a side"


def cmd_onset(args) -> int:
    """Per-trial feature, cubic, onset of fatigue, selected trials and weights (paper 1, Sec. 5.3)."""
    from repro.experiments.fatigue_learning import onset_sidecar  # noqa: PLC0415
    from repro.plotting import figure_grid, save_figure, use_style  # noqa: PLC0415
    from repro.plotting.fatigue_learning import draw_onset  # noqa: PLC0415

    session = _read_session(Path(args.session_dir), args, _channel_index(args.channel))
    analysis, trials = _onset_analysis(session, args)
    onset, weights = analysis.onset, analysis.weights
    what = f"channel {args.channel}, band {args.band}, {args.window:g} s windows"
    use_style()
    fig, axes = figure_grid((2, 1), figsize=(8, 7), sharex=True, height_ratios=[3, 2])
    draw_onset(axes, analysis, trials)
    fig.suptitle(f"{Path(args.session_dir).name}: {what}")
    nan = ("factor", "truth_fatigue", "true_onset_trial", "onset_trial")
    files = save_figure(fig, "onset", onset_sidecar(analysis, trials), args.output, allow_nan=nan, show=False)
    t = onset.trials
    print(
        f"session {args.session_dir}: {t.size} trials ({t[0]:g}..{t[-1]:g}), "
        f"{len(analysis.feature)} windows; {what}"
    )
    print("cubic c0..c3 (trial units): " + ", ".join(f"{c:.6g}" for c in onset.coefficients))
    print(f"onset of fatigue: trial {onset.onset:.3f}")
    print("trust flags: " + ", ".join(f"{k}={v}" for k, v in trust_flags(onset).items()))
    if weights is None:
        print(f"no trials selected: {_no_selection_reason(onset)}")
    else:
        pairs = ", ".join(f"{tr:g} ({w:.3f})" for tr, w in zip(weights.trials, weights.weights))
        print(f"selected trials (weight): {pairs}")
    print(f"wrote {files.png}, {files.pdf}, {files.data}")
    return 0


# --------------------------------------------------------------------------------------------
# repro fatigue
# --------------------------------------------------------------------------------------------


def _mvc(text: str, n_channels: int) -> np.ndarray:
    try:
        values = np.array([float(v) for v in str(text).split(",")])
    except ValueError:
        raise UsageError(
            f"--mvc must be a number or one comma-separated number per channel, got {text!r}"
        ) from None
    if values.size not in (1, n_channels):
        raise UsageError(f"--mvc has {values.size} values for {n_channels} channel(s)")
    return values


def cmd_fatigue(args) -> int:
    """EMG -> linear envelope -> activation (Eq. 11) -> fatigue f(t) (paper 2, Eq. 10-12)."""
    from repro.emg import activation, linear_envelope  # noqa: PLC0415
    from repro.fatigue import FatigueModel  # noqa: PLC0415

    rec = _read(Path(args.emg), args.fs, args.format, args.column, args.stream, args.resample)
    x = rec.emg.astype(float)
    mvc = _mvc(args.mvc, x.shape[1])
    model = FatigueModel.from_endurance(
        args.t_end, recovery_rate=args.recovery_rate, activation_threshold=args.activation_threshold
    )
    env = linear_envelope(x, rec.fs)
    act = activation(env, mvc if mvc.size > 1 else float(mvc[0]))
    model.reset(np.zeros(x.shape[1]))
    chunk = max(1, int(round(10.0 * rec.fs)))  # 10 s per progress step
    v = np.concatenate(
        [
            model.update_chunk(act[i : i + chunk], rec.fs)
            for i in _progress(range(0, act.shape[0], chunk), desc="fatigue", unit="chunk")
        ]
    )
    t = np.arange(1, x.shape[0] + 1) / rec.fs  # V[k] is the fatigue at the end of sample k
    names = rec.channels or tuple(str(c + 1) for c in range(x.shape[1]))
    out = pd.concat(
        [
            pd.DataFrame(
                {
                    "t_s": t,
                    "channel": names[c],
                    "envelope": env[:, c],
                    "activation": act[:, c],
                    "fatigue": v[:, c],
                }
            )
            for c in range(x.shape[1])
        ],
        ignore_index=True,
    )
    for c, name in enumerate(names):
        busy = np.count_nonzero(act[:, c] >= model.activation_threshold) / rec.fs
        _note(
            args,
            f"channel {name}: {t[-1]:.1f} s, C_F = {model.capacity:.3g} s, fatigue at the end "
            f"{v[-1, c]:.4f}, max {v[:, c].max():.4f}, {busy:.1f} s at or above A_th = {model.activation_threshold:g}",
        )
    _write_table(out, args.output, args, "fatigue per sample")
    return 0


# --------------------------------------------------------------------------------------------
# repro arbitrate
# --------------------------------------------------------------------------------------------


_METRIC_ALIASES = {"manipulability": "m", "fatigue": "f"}


def _metrics(path: Path) -> pd.DataFrame:
    if not path.is_file():
        raise FileNotFoundError(f"METRICS {path} is not a file")
    sep = "\t" if path.suffix.lower() == ".tsv" else ","
    try:
        frame = pd.read_csv(path, sep=sep, encoding="utf-8-sig", dtype=str, keep_default_na=False)
    except pd.errors.EmptyDataError:
        raise ValueError(f"METRICS {path} is empty") from None
    frame.columns = [str(c).strip() for c in frame.columns]
    # The output of `repro fatigue` can be fed straight in: its column "fatigue" is f.
    frame = frame.rename(columns={k: v for k, v in _METRIC_ALIASES.items() if v not in frame.columns})
    if "m" not in frame.columns and "f" not in frame.columns:
        raise ValueError(f"METRICS {path} needs a column m and/or f (has {list(frame.columns)})")
    if "channel" in frame.columns and frame["channel"].nunique() > 1:
        raise ValueError(
            f"METRICS {path} holds {frame['channel'].nunique()} channels; keep one (repro fatigue --column)"
        )
    if frame.empty:
        raise ValueError(f"METRICS {path} has a header but no rows")
    out = {}
    for name in ("m", "f"):
        raw = frame[name].str.strip() if name in frame.columns else pd.Series([""] * len(frame))
        values = pd.to_numeric(raw.where(raw != "", "nan"), errors="coerce")
        bad = values.isna() & ~raw.str.lower().isin(["", "nan", "na"])
        if bad.any():
            i = int(np.flatnonzero(bad.to_numpy())[0])
            raise ValueError(
                f"METRICS {path}, line {i + 2}: column {name} must be a number or empty, got {raw.iloc[i]!r}"
            )
        values = values.to_numpy(dtype=float)
        outside = ~np.isnan(values) & ~((values >= 0) & (values <= 1))
        if outside.any():
            i = int(np.flatnonzero(outside)[0])
            raise ValueError(
                f"METRICS {path}, line {i + 2}: column {name} must lie in [0, 1], got {raw.iloc[i]!r}"
            )
        out[name] = values
    return pd.DataFrame(out)


def cmd_arbitrate(args) -> int:
    """Manipulability m and fatigue f (empty = not measured) -> a(t) through the FSM (paper 2, Sec. II-A)."""
    from repro.arbitration import Arbiter  # noqa: PLC0415

    metrics = _metrics(Path(args.metrics))
    m, f = metrics.m.to_numpy(), metrics.f.to_numpy()
    arb = Arbiter(rate_hz=args.rate)
    a, state = np.empty(m.size), []
    steps = zip(m.tolist(), f.tolist())
    for i, (mi, fi) in enumerate(_progress(steps, total=m.size, desc="arbitrate", unit="step")):
        a[i] = arb.step(mi, fi)
        state.append(arb.state)
    out = pd.DataFrame({"t_s": np.arange(m.size) / args.rate, "m": m, "f": f, "a": a, "state": state})
    _note(
        args,
        f"{m.size} steps at {args.rate:g} Hz ({m.size / args.rate:.1f} s): a ends at {a[-1]:.3f} ({state[-1]})",
    )
    _write_table(out, args.output, args, "arbitration per step")
    return 0


# --------------------------------------------------------------------------------------------
# parser and entry point
# --------------------------------------------------------------------------------------------


def _positive(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (np.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"expected a finite number > 0, got {text!r}")
    return v


def _nonnegative(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (np.isfinite(v) and v >= 0):
        raise argparse.ArgumentTypeError(f"expected a finite number >= 0, got {text!r}")
    return v


def _add_common(p, *, fs_required=False, fs_help="sampling rate, Hz"):
    from repro.io import FORMATS  # noqa: PLC0415

    p.add_argument("--fs", type=_positive, required=fs_required, default=None, help=fs_help)
    p.add_argument(
        "--format",
        choices=("auto", *FORMATS),
        default="auto",
        help="file format (auto: by the file's first bytes, else its extension; README: Your own recordings)",
    )
    p.add_argument("--stream", default=None, help="XDF: the stream to read, by name or type")
    p.add_argument(
        "--resample",
        type=_positive,
        default=None,
        metavar="HZ",
        help="resample to HZ first (scipy.signal.resample_poly; paper 1 analyses at 200 Hz)",
    )


def build_parser() -> argparse.ArgumentParser:
    """The ``repro`` argument parser (every subcommand has ``--help``).

    Returns
    -------
    argparse.ArgumentParser
        Subcommands as the module docstring lists them; ``main`` dispatches on ``command``.

    Examples
    --------
    >>> args = build_parser().parse_args(["features", "rec.csv", "--fs", "200"])
    >>> args.command, args.files, args.fs
    ('features', ['rec.csv'], 200.0)
    """
    parser = _Parser(
        prog="repro",
        description='The reproduction\'s pipelines on your own recordings (README: "Your own recordings").',
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)
    fs_myo = "sampling rate, Hz (required for CSV/TSV; MYO text: 200 by default; other formats state it)"
    p = sub.add_parser("features", help="AIE/AIF per window, band and channel (paper 1, Eq. 1)")
    p.add_argument(
        "files", nargs="+", metavar="FILE", help="recordings: EDF/BDF, XDF, C3D, WAV, CSV/TSV, MYO .txt"
    )
    _add_common(p, fs_help=fs_myo)
    p.add_argument("--channel", type=int, default=None, help="one channel, 1-based (default: all)")
    p.add_argument(
        "--band", choices=tuple(BANDS), default=None, help="one band: low <10, mid 10-50, high >50 Hz"
    )
    p.add_argument("--window", type=_positive, default=2.0, help="window length, s (paper 1: 2)")
    p.add_argument("--method", choices=("desa1", "desa2", "hilbert"), default="desa1", help="estimator")
    p.add_argument("-o", "--output", default=None, help="output CSV (default: standard output)")
    p.set_defaults(run=cmd_features)
    p = sub.add_parser("onset", help="onset of fatigue over the trials of a session (paper 1, Sec. 5.3)")
    p.add_argument(
        "session_dir",
        metavar="SESSION_DIR",
        help="folder of <trial>.<ext> recordings (MYO .txt, CSV, EDF, ...)",
    )
    _add_common(p, fs_help=fs_myo)
    p.add_argument("--channel", type=int, default=2, help="channel, 1-based (paper 1: 2, the biceps)")
    p.add_argument("--band", choices=tuple(BANDS), default="low", help="band of the feature (paper 1: low)")
    p.add_argument("--window", type=_positive, default=2.0, help="window length, s (paper 1: 2)")
    p.add_argument("-o", "--output", default=".", metavar="OUT_DIR", help="folder for onset.png/.pdf/.csv")
    p.set_defaults(run=cmd_onset)
    p = sub.add_parser("fatigue", help="EMG -> envelope -> activation -> fatigue f(t) (paper 2, Eq. 10-12)")
    p.add_argument("emg", metavar="EMG", help="a recording of any format (one channel per muscle)")
    _add_common(p, fs_help="sampling rate, Hz (required for CSV/TSV; MYO text: 200; other formats state it)")
    p.add_argument(
        "--column",
        action="append",
        default=None,
        help="a channel by name: a CSV header, an EDF/C3D label, 1..n for MYO, WAV or header-less CSV (repeatable)",
    )
    p.add_argument(
        "--mvc", required=True, help="MVC in the recording's unit: one value, or one per channel (a,b)"
    )
    p.add_argument(
        "--t-end", dest="t_end", type=_positive, required=True, help="endurance time at 0.3 MVC, s (Eq. 12)"
    )
    p.add_argument(
        "--recovery-rate", type=_nonnegative, default=0.1, help="recovery rate R (paper 2: 0.1 or 0.5)"
    )
    p.add_argument(
        "--activation-threshold", type=float, default=0.05, help="activation threshold A_th in [0, 1]"
    )
    p.add_argument("-o", "--output", default=None, help="output CSV (default: standard output)")
    p.set_defaults(run=cmd_fatigue)
    p = sub.add_parser("arbitrate", help="metrics m, f -> arbitration a(t) through the FSM (paper 2)")
    p.add_argument(
        "metrics", metavar="METRICS", help="CSV with columns m and/or f in [0, 1]; empty = not measured"
    )
    p.add_argument("--rate", type=_positive, default=200.0, help="rate of the rows (control rate), Hz")
    p.add_argument("-o", "--output", default=None, help="output CSV (default: standard output)")
    p.set_defaults(run=cmd_arbitrate)
    from repro.live.cli import add_commands  # noqa: PLC0415 (live, replay, calibrate)

    add_commands(sub, _positive)
    return parser


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__


def _command_of(argv) -> str:
    names = ("features", "onset", "fatigue", "arbitrate", "live", "replay", "calibrate")
    return next((a for a in argv if a in names), "")


@validate_params({"argv": [Collection(), None]})
def main(argv=None) -> int:
    """Run ``repro`` with ``argv`` (default: ``sys.argv[1:]``); returns the exit code.

    Examples
    --------
    >>> main(["--help"])  # doctest: +ELLIPSIS
    usage: repro ...
    0
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    prog = " ".join(filter(None, ("repro", _command_of(argv))))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            args = build_parser().parse_args(argv)
            code = args.run(args)
        except SystemExit as exc:  # --help
            code = int(exc.code or 0)
        except BrokenPipeError:  # `repro ... | head`: the reader has what it wanted
            sys.stdout = open(os.devnull, "w")  # stops the interpreter failing on its final flush
            code = 0
        except (UsageError, ValueError, TypeError, OSError) as exc:
            print(f"{prog}: error: {_one_line(exc)}", file=sys.stderr)
            code = 2
        except KeyboardInterrupt:
            print(f"{prog}: interrupted", file=sys.stderr)
            code = 130
        except Exception as exc:  # a bug, not bad input: one line unless asked for the traceback
            if os.environ.get("REPRO_DEBUG"):
                raise
            print(f"{prog}: internal error: {type(exc).__name__}: {_one_line(exc)}", file=sys.stderr)
            code = 1
    for w in caught:
        print(f"{prog}: warning: {_one_line(w.message)}", file=sys.stderr)
    return code
