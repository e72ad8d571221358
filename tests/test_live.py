"""A short live session (synthetic person -> modules -> recorder, with views and faults) in a
network namespace of its own; its streams, faults, replay and confinement checked afterwards.

The session runs once for the module (tests/live_driver.py inside ``unshare -n``): about 16 s of
source time, the manipulability module killed at 3 s (and restarted by the supervisor), the source
stalled (SIGSTOP) for 1.5 s near the end; then its first 6 s, written as a LabRecorder XDF file and
as an EMG CSV, replayed through the modules by two more sessions.  Skipped, with the reason, where
network namespaces are refused.
"""

from __future__ import annotations

import ipaddress
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from repro.arbitration import Arbiter
from repro.live.analysis import session_metrics
from repro.live.record import read_session
from repro.live.replay import replay
from repro.live.session import netns_command
from repro.live.streams import STREAMS

ROOT = Path(__file__).resolve().parents[1]
DURATION_S = 16.0


def _netns_refused() -> str | None:
    if shutil.which("unshare") is None or shutil.which("ip") is None:
        return "unshare or ip (util-linux, iproute2) is not installed"
    run = subprocess.run(netns_command(["true"]), capture_output=True, text=True)
    return None if run.returncode == 0 else f"unshare -n refused: {run.stderr.strip()}"


@pytest.fixture(scope="module")
def live(tmp_path_factory):
    why = _netns_refused()
    if why:
        pytest.skip(why)
    out = tmp_path_factory.mktemp("live")
    cmd = netns_command([sys.executable, str(ROOT / "tests" / "live_driver.py"), str(out), str(DURATION_S)])
    subprocess.run(cmd, check=True, timeout=300, stdin=subprocess.DEVNULL)
    report = json.loads((out / "driver.json").read_text())
    return {"out": out, "report": report, "rec": read_session(out / "rec")}


def test_session_ran_and_said_where_the_views_are(live):
    report = live["report"]["live"]
    assert report["code"] == 0, "\n".join(report["stderr"])
    assert any("views at http://127.0.0.1:" in line for line in report["stderr"])
    assert any("latency EMG sample -> a(t)" in line for line in report["stderr"])


def test_streams_have_their_documented_channels_and_rates(live):
    rec = live["rec"]
    for key in ("emg", "skeleton", "push", "fatigue", "manipulability", "arbitration", "robot"):
        frame = rec.streams[key]
        assert list(frame.columns) == ["timestamp", *STREAMS[key].channels]
        t = frame["timestamp"].to_numpy()
        if key in ("arbitration", "robot"):
            # loops stamped when their period's work ends: on a loaded machine a late period is
            # followed by one that starts at once (Ticker's catch-up; CI saw a median step of
            # 4.6 ms at 200 Hz), and a loop more than 10 periods behind skips them (counted): the
            # periods run and skipped over the session keep the rate
            step = np.ptp(t) / (len(t) - 1 + rec.stats[key]["skipped"])
        else:
            step = np.median(np.diff(t))  # stamped at their sample times
        assert step == pytest.approx(1.0 / STREAMS[key].rate_hz, rel=0.05), key
    emg_t = rec.streams["emg"]["timestamp"].to_numpy()
    assert np.all(np.diff(emg_t) > 0)
    # 16 s of EMG at 1500 Hz less the 1.5 s stall (skipped, not sent late)
    assert 1500 * (DURATION_S - 2.5) < len(emg_t) <= 1500 * DURATION_S + 1


def test_nothing_was_dropped(live):
    m = session_metrics(live["rec"])
    assert m["dropped"] and all(v == 0 for v in m["dropped"].values()), m["dropped"]
    assert m["source_gap_samples"] > 1500  # the stall: samples the stopped source never sent
    assert m["latency_emg_ms"]["n"] > 300 and m["latency_skeleton_ms"]["n"] > 150


def test_replay_gives_the_live_arbitration(live):
    replay_result = replay(live["rec"])
    s = replay_result.summary
    # the processes computed what the offline chain computes, number for number (the killed
    # manipulability module's restart from rest included)
    assert s["max_abs_f"] == 0.0 and s["max_abs_m"] == 0.0
    assert s["f_matched"] == s["f_live_samples"] and s["m_matched"] == s["m_live_samples"]
    assert s["max_abs_a_replay"] == 0.0
    # ideal offline timing (zero latency): a state change moves by the modules' latency (a few
    # control periods), except where a metric sits at a threshold as a dwell ends: then that
    # latency decides whether the state changes now or one dwell later (CI: 4.99 s once).  So every
    # stretch of differing states is at most one dwell long, and at most one is longer than 0.5 s.
    stretches = _differing_stretches_s(replay_result.control)
    dwell_s = Arbiter().dwell_s
    assert max(stretches, default=0.0) <= dwell_s + 0.5, stretches
    assert sum(d > 0.5 for d in stretches) <= 1, stretches


def _differing_stretches_s(control) -> list[float]:
    differs = np.r_[False, control["state_live"].to_numpy() != control["state_offline"].to_numpy(), False]
    edges = np.flatnonzero(np.diff(differs.astype(np.int8)))
    stamps = control["timestamp"].to_numpy()
    t = np.r_[stamps, stamps[-1] + np.median(np.diff(stamps))]  # a stretch may run to the end
    return [float(t[e] - t[b]) for b, e in zip(edges[::2], edges[1::2])]


def test_faults_not_measured_then_back_and_restarted(live):
    rec, out = live["rec"], live["out"]
    events = rec.streams["events"]["event"].tolist()
    for text in ("manipulability lost", "manipulability back", "fatigue lost", "fatigue back"):
        assert any(e.startswith(text) for e in events), (text, events)
    sup = json.loads((out / "rec" / "supervisor.json").read_text())
    assert sup["restarts"]["manipulability"] == 1 and len(sup["pids"]["manipulability"]) == 2
    arb = rec.streams["arbitration"]
    m_lost = arb["m_measured"] == 0
    assert (m_lost & (arb["f_measured"] == 1)).sum() > 20  # m alone not measured (module down)
    assert arb.loc[m_lost, "m"].isna().all()
    assert ((arb["f_measured"] == 0) & (arb["timestamp"] > arb["timestamp"].iloc[0] + 5)).sum() > 100
    assert (arb["f_measured"].iloc[-200:-100] == 1).all()  # back after the stall


def test_traffic_stayed_on_this_machine(live):
    sup = json.loads((live["out"] / "rec" / "supervisor.json").read_text())
    assert sup["interfaces"] == ["lo"]
    established = [s for s in sup["sockets"] if s["proto"].startswith("tcp") and s["state"] == "01"]
    assert len(established) >= 10  # the modules' stream connections
    for sock in sup["sockets"]:
        for end in ("local", "remote"):
            ip = ipaddress.ip_address(sock[end].rsplit(":", 1)[0])
            assert ip.is_loopback or ip.is_unspecified, sock


def test_malformed_stream_is_refused_by_name(live):
    refused = live["report"]["refused"]
    assert refused["code"] == 2
    assert "'repro-emg' refused" in refused["stderr"] and "2 channel(s) instead of 1" in refused["stderr"]
    assert "1000 Hz instead of 1500 Hz" in refused["stderr"]


@pytest.mark.parametrize("view", ["tend", "fatigue", "force", "overview"])
def test_views_render_data_over_http(live, view):
    from PIL import Image

    views = live["out"] / "views"
    counts = json.loads((views / "data.json").read_text())
    assert min(counts[k] for k in ("envelope", "activation", "f", "force", "m", "a")) > 50
    img = np.asarray(Image.open(views / f"{view}.png").convert("RGB"), dtype=float)
    assert img.shape[:2] == (288, 576)
    lines = {
        "tend": (214, 39, 40),
        "fatigue": (44, 160, 44),
        "force": (255, 215, 0),
        "overview": (31, 119, 180),
    }
    colour = np.array(lines[view], dtype=float)  # the data line's colour (envelope, f, force, m)
    assert (np.abs(img - colour).max(axis=2) < 30).sum() > 200
    assert "<img" in (views / "index.html").read_text()


def test_views_page_in_headless_chromium(live):
    shot = live["out"] / "views" / "page.png"
    if not shot.is_file():
        pytest.skip("Debian's chromium is not installed (apt-get install -y chromium)")
    from PIL import Image

    img = np.asarray(Image.open(shot).convert("RGB"), dtype=float)
    assert img.std() > 10  # the four views, not a blank page


def _by_block(frame):
    """A fatigue stream indexed by its block count n (the block's place in the EMG stream)."""
    return frame.set_index(frame["n"].astype(int))[["f", "activation"]]


@pytest.mark.parametrize("kind", ["xdf", "csv"])
def test_replayed_files_give_the_live_fatigue_and_their_own_replay(live, kind):
    """The recording's first 6 s as LabRecorder XDF (EMG, skeleton, push) and as an EMG CSV,
    replayed at their pace through the modules: the fatigue module gives, block for block, the f
    the original session gave, and `repro replay` of the replaying session reproduces its a(t)."""
    run = live["report"]["replays"][kind]
    assert run["code"] == 0, "\n".join(run["stderr"])
    rec = read_session(live["out"] / f"rec_{kind}")
    original = live["rec"]
    n_emg = len(rec.streams["emg"])
    emg_t = original.streams["emg"]["timestamp"]
    assert n_emg == (emg_t <= emg_t.iloc[0] + 6.0).sum()  # every sample of the file, none dropped
    np.testing.assert_array_equal(rec.streams["emg"]["emg"], original.streams["emg"]["emg"].iloc[:n_emg])
    ours, theirs = _by_block(rec.streams["fatigue"]), _by_block(original.streams["fatigue"])
    assert len(ours) == n_emg // 50
    np.testing.assert_array_equal(ours, theirs.loc[ours.index])
    s = replay(rec).summary
    assert s["max_abs_a_replay"] == 0.0 and s["max_abs_f"] == 0.0 and s["f_matched"] == len(ours)
    arb = rec.streams["arbitration"]
    if kind == "csv":  # EMG only: the FSM runs on fatigue alone, m never measured
        assert "manipulability" not in rec.streams and (arb["m_measured"] == 0).all()
    else:
        sk_t = original.streams["skeleton"]["timestamp"]
        assert s["max_abs_m"] == 0.0 and len(rec.streams["skeleton"]) == (sk_t <= emg_t.iloc[0] + 6.0).sum()
        assert (arb["m_measured"] == 1).sum() > 200
    assert (arb["f_measured"] == 1).sum() > 200
