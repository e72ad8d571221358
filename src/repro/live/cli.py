"""The live commands of ``repro``: ``live``, ``replay``, ``calibrate`` (added to :mod:`repro.cli`).

repro live [--source synthetic|lsl|DIR|FILE] [--channel C] [--fs HZ] [--duration S] [--record DIR]
           [--calibration JSON]
           [--views [--port N]] [--fault T:ACTION:MODULE] [--realtime [PRIO]] [--netns]
repro replay DIR [-o OUT.csv]
repro calibrate mvc|tend [--source synthetic] [--muscle NAME] [-o calibration.json]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from repro._constraints import HasAttributes, Instance, IsCallable, validate_params

__all__ = ["add_commands", "cmd_live", "cmd_replay", "cmd_calibrate", "summary_lines"]

#: The parsed command line of one command (``repro live|replay|calibrate ...``).
_ARGS = {"args": Instance(argparse.Namespace, example=argparse.Namespace)}


def _fault(text: str) -> tuple:
    parts = text.split(":")
    if len(parts) != 3:  # the action and the module: checked by LiveConfig
        raise ValueError(f"--fault {text!r}: expected T:ACTION:MODULE, e.g. 3:kill:robot")
    try:
        t = float(parts[0])
    except ValueError:
        raise ValueError(f"--fault {text!r}: T must be seconds, got {parts[0]!r}") from None
    return (t, parts[1], parts[2])


@validate_params(
    {
        "sub": HasAttributes(
            "add_parser",
            what="argparse subparsers",
            example=lambda: argparse.ArgumentParser().add_subparsers(),
        ),
        "positive": IsCallable(),
    }
)
def add_commands(sub, positive) -> None:
    """Add ``live``, ``replay`` and ``calibrate`` to the subparsers ``sub``; ``positive`` parses
    a positive number (``--fs``, ``--duration``, ``--person-t-end``).

    Examples
    --------
    >>> import argparse
    >>> from repro.live.cli import add_commands
    >>> parser = argparse.ArgumentParser(prog="repro")
    >>> add_commands(parser.add_subparsers(dest="command"), float)
    >>> args = parser.parse_args(["live", "--duration", "20", "--fault", "3:kill:robot"])
    >>> args.duration, args.fault, args.source
    (20.0, ['3:kill:robot'], 'synthetic')
    """
    from repro.experiments.closed_loop import EXPERIMENTS  # noqa: PLC0415

    p = sub.add_parser("live", help="paper 2's modules as processes on LSL streams, in real time (Fig. 2)")
    p.add_argument(
        "--source",
        default="synthetic",
        help="synthetic (the simulated person), lsl (your own outlets), a recorded DIR, or a file to "
        "replay at its pace: LabRecorder XDF, MYO text, CSV (with --fs), EDF, ...",
    )
    p.add_argument("--channel", default=None, help="a replayed file's EMG channel (name or 0-based index)")
    p.add_argument("--fs", type=positive, default=None, help="a replayed CSV's sampling rate, Hz")
    p.add_argument(
        "--duration", type=positive, default=None,
        help="seconds of source time (default 60; a replay: the recording's length)",
    )  # fmt: skip
    p.add_argument("--record", default=None, metavar="DIR", help="keep the recording in DIR")
    p.add_argument("--experiment", choices=sorted(EXPERIMENTS), default="multi_metric", help="the person's")
    p.add_argument("--seed", type=int, default=0, help="the simulated person's seed")
    p.add_argument("--calibration", default=None, metavar="JSON", help="MVC / T_end from repro calibrate")
    p.add_argument("--views", action="store_true", help="serve the live views on 127.0.0.1")
    p.add_argument("--port", type=int, default=0, help="the views' port (default: any free one)")
    p.add_argument("--fault", action="append", default=[], metavar="T:ACTION:MODULE", help="kill/stop/cont")
    p.add_argument("--netns", action="store_true", help="in a network namespace of its own (unshare -n)")
    p.add_argument(
        "--realtime", type=int, nargs="?", const=50, default=None, metavar="PRIO",
        help="SCHED_FIFO priority (default 50) for the source and modules; needs root/CAP_SYS_NICE",
    )  # fmt: skip
    p.set_defaults(run=cmd_live)
    p = sub.add_parser("replay", help="the offline chain on a session recorded by repro live --record")
    p.add_argument("dir", metavar="DIR", help="the recording's folder")
    p.add_argument("-o", "--output", default=None, help="CSV of a(t) live / replayed / offline")
    p.set_defaults(run=cmd_replay)
    p = sub.add_parser("calibrate", help="App. C.3's live exercises: MVC, then T_end at 0.3 MVC")
    p.add_argument("exercise", choices=("mvc", "tend"), help="mvc: 3 maximal 3 s pushes; tend: 3 holds")
    p.add_argument("--source", default="synthetic", help="synthetic, or lsl (a repro-emg stream of yours)")
    p.add_argument("--muscle", default="latissimus_dorsi", help="the synthetic person's muscle")
    p.add_argument("--takes", type=int, default=3, help="trials / takes (paper: 3)")
    p.add_argument("--person-t-end", type=positive, default=None, help="the synthetic person's true T_end, s")
    p.add_argument("--views", action="store_true", help="serve the T_end view on 127.0.0.1")
    p.add_argument("-o", "--output", default="calibration.json", help="the calibration JSON (updated)")
    p.set_defaults(run=cmd_calibrate)


#: What :func:`summary_lines` reads of :func:`repro.live.analysis.session_metrics`.
_METRICS = {
    "latency_emg_ms",
    "latency_skeleton_ms",
    "dropped",
    "cpu_share",
    "robot_overruns",
    "robot_periods",
}


def _example_metrics() -> dict:
    from repro.live.analysis import session_metrics  # noqa: PLC0415
    from repro.live.record import example_recording  # noqa: PLC0415

    return session_metrics(example_recording(1.0))


@validate_params(
    {"metrics": Instance(dict, example=_example_metrics), "replay_summary": [Instance(dict), None]}
)
def summary_lines(metrics: dict, replay_summary: dict | None = None) -> list:
    """What ``repro live`` prints at the end (one line per measurement), from
    :func:`repro.live.analysis.session_metrics` and :func:`repro.live.replay.replay`'s summary.

    Examples
    --------
    >>> from repro.live.analysis import session_metrics
    >>> from repro.live.cli import summary_lines
    >>> from repro.live.record import example_recording
    >>> summary_lines(session_metrics(example_recording(duration_s=1.0)))[-1]
    'robot: -1 of 0 control periods overran'
    """
    missing = sorted(_METRICS - set(metrics))
    if missing:
        raise ValueError(f"summary_lines: metrics lacks {missing}; it must be what session_metrics returns")
    out = []
    for key, label in (("latency_emg_ms", "EMG sample"), ("latency_skeleton_ms", "skeleton frame")):
        q = metrics[key]
        if q.get("n"):
            out.append(
                f"latency {label} -> a(t): p50 {q['p50']:.2f} ms, p99 {q['p99']:.2f} ms, "
                f"max {q['max']:.2f} ms (n={q['n']})"
            )
    out.append("samples dropped: " + ", ".join(f"{k} {v}" for k, v in metrics["dropped"].items()))
    out.append(
        "CPU share: " + ", ".join(f"{k} {100 * v:.1f} %" for k, v in sorted(metrics["cpu_share"].items()))
    )
    out.append(f"robot: {metrics['robot_overruns']} of {metrics['robot_periods']} control periods overran")
    if replay_summary and "max_abs_a_replay" in replay_summary:
        r = replay_summary
        out.append(
            f"replay: a(t) equals the live one to {r['max_abs_a_replay']:.3g}; with ideal offline timing "
            f"|diff| <= {r['max_abs_a_offline']:.3g} "
            f"(states differ in {100 * r['state_differs_offline']:.2f} % of periods)"
        )
    return out


def _replay_length(source: str, channel, fs) -> float | None:
    """A replayed recording's length plus 1 s (the pipeline drains), s; None for a live source."""
    from repro.live.source import replay_streams  # noqa: PLC0415

    if source in ("synthetic", "lsl"):
        return None
    data = replay_streams(source, channel=channel, fs=fs)
    return max(t[-1] for t, _ in data.values()) - min(t[0] for t, _ in data.values()) + 1.0


@validate_params(_ARGS)
def cmd_live(args) -> int:
    """``repro live``: run a session (:func:`repro.live.session.run_session`) from the parsed
    command line, print what it measured and where its recording is; returns the exit code.

    Examples
    --------
    >>> from repro.cli import main
    >>> main(["live", "--duration", "20", "--record", "build/live"])  # doctest: +SKIP
    0
    """
    import subprocess  # noqa: PLC0415

    from repro.live.analysis import session_metrics  # noqa: PLC0415
    from repro.live.replay import replay  # noqa: PLC0415
    from repro.live.session import LiveConfig, netns_command, run_session  # noqa: PLC0415

    if args.netns:
        argv = [a for a in sys.argv[1:] if a != "--netns"]
        return subprocess.run(netns_command([sys.executable, "-m", "repro", *argv])).returncode
    faults = tuple(_fault(f) for f in args.fault)
    calibration = json.loads(Path(args.calibration).read_text()) if args.calibration else None
    source = args.source if args.source in ("synthetic", "lsl") else str(Path(args.source))
    channel = int(args.channel) if args.channel is not None and args.channel.isdigit() else args.channel
    duration = args.duration or _replay_length(source, channel, args.fs) or 60.0
    cfg = LiveConfig(
        source=source, duration_s=duration, record_dir=args.record, experiment=args.experiment,
        seed=args.seed, calibration=calibration, views=args.views, views_port=args.port, faults=faults,
        realtime=args.realtime, channel=channel, fs=args.fs,
    )  # fmt: skip
    result = run_session(cfg)
    rec = result.recording
    counts = ", ".join(f"{k} {len(d)}" for k, d in rec.streams.items())
    print(f"repro live: {duration:g} s; samples recorded: {counts}", file=sys.stderr)
    restarts = {k: v for k, v in result.restarts.items() if v}
    if restarts:
        print(f"repro live: modules restarted: {restarts}", file=sys.stderr)
    for line in summary_lines(session_metrics(rec), replay(rec).summary):
        print(f"repro live: {line}", file=sys.stderr)
    if result.path is not None:
        print(f"repro live: recording in {result.path} (repro replay {result.path})", file=sys.stderr)
    return 0


@validate_params(_ARGS)
def cmd_replay(args) -> int:
    """``repro replay DIR [-o OUT.csv]``: the offline chain on a recorded session
    (:func:`repro.live.replay.replay`), its comparison with the live run on stderr.

    Examples
    --------
    >>> from repro.cli import main
    >>> main(["replay", "build/live", "-o", "build/live/a.csv"])  # doctest: +SKIP
    0
    """
    from repro.live.replay import replay  # noqa: PLC0415

    result = replay(args.dir)
    s = result.summary
    print(
        f"repro replay: {s['n_periods']} control periods, {s['fatigue_blocks']} EMG blocks, "
        f"{s['skeleton_frames']} frames",
        file=sys.stderr,
    )
    for key in (
        "max_abs_f",
        "max_abs_m",
        "max_abs_a_replay",
        "max_abs_a_offline",
        "state_differs_offline",
        "state_lag_offline_s",
    ):
        if key in s:
            print(f"repro replay: {key} = {s[key]:.6g}", file=sys.stderr)
    if args.output:
        result.control.to_csv(args.output, index=False)
        print(f"repro replay: wrote {len(result.control)} rows to {args.output}", file=sys.stderr)
    return 0


@validate_params(_ARGS)
def cmd_calibrate(args) -> int:
    """``repro calibrate mvc|tend``: run the live exercise (:func:`repro.live.calibrate.run_calibration`)
    and update the calibration JSON (``-o``) that ``repro live --calibration`` reads.

    Examples
    --------
    >>> from repro.cli import main
    >>> main(["calibrate", "mvc", "-o", "build/calibration.json"])  # doctest: +SKIP
    0
    """
    from repro.live.calibrate import run_calibration  # noqa: PLC0415

    out = Path(args.output)
    current = json.loads(out.read_text()) if out.is_file() else {}
    result = run_calibration(
        args.exercise, source=args.source, muscle=args.muscle, takes=args.takes,
        mvc=current.get("mvc"), person_t_end_s=args.person_t_end, views=args.views,
    )  # fmt: skip
    current.update(result)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(current, indent=1) + "\n")
    print(
        f"repro calibrate: wrote {out} ({', '.join(f'{k}={v}' for k, v in result.items() if not isinstance(v, list))})",
        file=sys.stderr,
    )
    return 0
