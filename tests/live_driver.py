"""Run inside a network namespace by tests/test_live.py: a refused stream, a short live session,
then its first seconds replayed from files.

Usage: python tests/live_driver.py OUT_DIR DURATION_S.  Writes OUT_DIR/driver.json (what happened),
OUT_DIR/rec (the recording), OUT_DIR/views/*.png (the views fetched over HTTP while it ran),
OUT_DIR/files/session.xdf and emg.csv (the recording's first REPLAY_S s as LabRecorder XDF and as
an EMG CSV) and OUT_DIR/rec_xdf, OUT_DIR/rec_csv (the sessions that replayed them, one after the
other).
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

from repro.live.streams import lsl_environment, write_lsl_config


def refused_stream(out: Path) -> dict:
    """A repro-emg with 2 channels at 1000 Hz: the fatigue module must refuse it, naming it."""
    env = lsl_environment(write_lsl_config(out / "bad", "repro-bad-stream"))
    cfg = out / "bad" / "fatigue.json"
    cfg.write_text(json.dumps({"session": "bad", "mvc": 0.09, "t_end_s": 40.0, "timeout_s": 10.0}))
    maker = (
        "import pylsl, time, sys\n"
        "o = pylsl.StreamOutlet(pylsl.StreamInfo('repro-emg', 'EMG', 2, 1000.0, 'double64', 'bad-emg'))\n"
        "print('up', flush=True); time.sleep(30)\n"
    )
    bad = subprocess.Popen([sys.executable, "-c", maker], env=env, stdout=subprocess.PIPE, text=True)
    try:
        bad.stdout.readline()
        run = subprocess.run(
            [sys.executable, "-m", "repro.live.worker", "fatigue", str(cfg)],
            env=env, capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL,
        )  # fmt: skip
    finally:
        bad.terminate()
        bad.wait()
    return {"code": run.returncode, "stderr": run.stderr}


def fetch_views(url: str, out: Path, stop: threading.Event) -> None:
    (out / "views").mkdir(exist_ok=True)
    stop.wait(6.0)  # some data first
    for name in ("index.html", "tend.png", "fatigue.png", "force.png", "overview.png", "data.json"):
        path = "" if name == "index.html" else name
        with urllib.request.urlopen(url + path, timeout=10) as r:
            (out / "views" / name).write_bytes(r.read())
    chrome = shutil.which("chromium") or shutil.which("chromium-browser")
    if chrome:
        shot = out / "views" / "page.png"
        flags = [
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-dev-shm-usage",
            "--window-size=1400,900",
        ]
        subprocess.run([chrome, *flags, f"--screenshot={shot}", url], capture_output=True, timeout=60)


def live_session(out: Path, duration: float) -> dict:
    faults = ["3:kill:manipulability", f"{duration - 5:g}:stop:source", f"{duration - 3.5:g}:cont:source"]
    cmd = [sys.executable, "-m", "repro", "live", "--duration", str(duration), "--record", str(out / "rec")]
    cmd += ["--views", *[a for f in faults for a in ("--fault", f)]]
    t0 = time.monotonic()
    proc = subprocess.Popen(cmd, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True)
    lines, stop, fetcher = [], threading.Event(), None
    for line in proc.stderr:
        lines.append(line.rstrip("\n"))
        if "views at " in line and fetcher is None:
            url = line.split("views at ", 1)[1].strip()
            fetcher = threading.Thread(target=fetch_views, args=(url, out, stop))
            fetcher.start()
    code = proc.wait()
    if fetcher is not None:
        fetcher.join()
    return {"code": code, "stderr": lines, "seconds": time.monotonic() - t0}


REPLAY_S = 6.0


def replays(out: Path) -> dict:
    """The recording's first REPLAY_S s written as XDF and CSV, each replayed by `repro live`."""
    from repro.live.record import read_session
    from repro.live.xdf import write_xdf

    rec = read_session(out / "rec")
    files = out / "files"
    xdf = write_xdf(rec, files / "session.xdf", keys=["emg", "skeleton", "push"], duration_s=REPLAY_S)
    emg = rec.streams["emg"]
    emg = emg[emg["timestamp"] <= emg["timestamp"].iloc[0] + REPLAY_S]
    t = (emg["timestamp"] - emg["timestamp"].iloc[0]).tolist()
    (files / "emg.csv").write_text(
        "time_s,emg\n" + "".join(f"{a!r},{v!r}\n" for a, v in zip(t, emg["emg"].tolist()))
    )
    report = {}
    for name, extra in (("xdf", [str(xdf)]), ("csv", [str(files / "emg.csv"), "--fs", "1500"])):
        cmd = [sys.executable, "-m", "repro", "live", "--source", *extra]
        cmd += ["--record", str(out / f"rec_{name}")]
        run = subprocess.run(cmd, capture_output=True, stdin=subprocess.DEVNULL, text=True, timeout=240)
        report[name] = {"code": run.returncode, "stderr": run.stderr.splitlines()}
    return report


def main() -> int:
    out, duration = Path(sys.argv[1]), float(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    report = {"refused": refused_stream(out), "live": live_session(out, duration)}
    report["replays"] = replays(out)
    (out / "driver.json").write_text(json.dumps(report, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
