"""App. C.3's calibration exercises, live: ``repro calibrate mvc`` then ``repro calibrate tend``.

* MVC: three maximal contractions of 3 s each ("push now" on ``repro-prompt`` and stderr), 3 s of
  rest between them; each trial's EMG (3 s from the prompt plus 0.5 s for a slow start) goes
  through :func:`repro.fatigue.calibration.calibrate_mvc` (envelope maxima, averaged).
* T_end: holds at 0.3 MVC; the envelope of the live EMG is watched (the streaming envelope of
  :class:`repro.emg.envelope.StreamingEnvelope`) and a take ends when it leaves the +-0.1 band after
  entering it (the paper's online rule); the takes go through
  :func:`repro.fatigue.calibration.calibrate_endurance` and are averaged.

With ``source="synthetic"`` the calibration person (:class:`repro.live.source.CalibrationPerson`)
is started as a process and performs each prompt; with ``source="lsl"`` a ``repro-emg`` stream of
the user's (the session's LSL configuration must be the one in ``LSLAPICFG``) is read.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

import numpy as np

from repro import limits
from repro._constraints import DURATION_S, Boolean, Instance, Interval, Options, validate_params

__all__ = ["run_calibration"]

_FS = 1500.0


def _collect(inlet, seconds: float) -> np.ndarray:
    from repro.live.modules import pull_all  # noqa: PLC0415

    out, end = [], time.monotonic() + seconds
    while time.monotonic() < end:
        samples, _ = pull_all(inlet, 0.05)
        out.extend(s[0] for s in samples)
    return np.array(out)


def _prompt(outlet, text: str) -> None:
    outlet.push_sample([text])
    print(f"repro calibrate: {text}", file=sys.stderr, flush=True)


def _mvc(inlet, outlet, takes: int) -> dict:
    from repro.fatigue.calibration import calibrate_mvc  # noqa: PLC0415

    trials = []
    for i in range(takes):
        _prompt(outlet, f"mvc {i + 1}/{takes}: push as hard as you can for 3 s, now")
        trials.append(_collect(inlet, 3.5))
        _prompt(outlet, "rest")
        _collect(inlet, 3.0)
    cal = calibrate_mvc(trials, _FS)
    return {"mvc": cal.mvc, "mvc_peaks": cal.peaks.tolist()}


def _hold(inlet, envelope, low: float, high: float, limit_s: float) -> np.ndarray:
    """One take's envelope from the prompt until it leaves [low, high] after entering it."""
    from repro.live.modules import pull_all  # noqa: PLC0415

    env, entered, end = [], False, time.monotonic() + limit_s
    while time.monotonic() < end:
        samples, _ = pull_all(inlet, 0.05)
        if not samples:
            continue
        e = np.ravel(envelope.process(np.array([s[0] for s in samples])))
        env.extend(e.tolist())
        inside = (e >= low) & (e <= high)
        entered = entered or bool(inside.any())
        if entered and not inside[-1]:
            break
    return np.array(env)


def _tend(inlet, outlet, takes: int, mvc: float, limit_s: float) -> dict:
    from repro.emg.envelope import StreamingEnvelope  # noqa: PLC0415
    from repro.fatigue.calibration import calibrate_endurance  # noqa: PLC0415

    envelope = StreamingEnvelope(_FS)
    envs = []
    for i in range(takes):
        _prompt(outlet, f"tend {i + 1}/{takes}: hold the line at 0.3 MVC for as long as you can")
        envs.append(_hold(inlet, envelope, 0.2 * mvc, 0.4 * mvc, limit_s))
        _prompt(outlet, "rest")
        envelope.process(_collect(inlet, 4.0))
    cal = calibrate_endurance(envs, _FS, mvc)
    print(f"repro calibrate: takes held {', '.join(f'{d:.1f}' for d in cal.durations_s)} s", file=sys.stderr)
    return {"t_end_s": cal.t_end_s, "t_end_takes_s": cal.durations_s.tolist()}


@validate_params(
    {
        "exercise": Options(("mvc", "tend")),
        "source": Options(("synthetic", "lsl")),
        "muscle": Instance(str),
        "takes": Interval(int, 1, limits.MAX_TRIALS),
        "mvc": [Interval(float, 0.0, limits.MAX_MAGNITUDE, closed="neither"), None],
        "person_t_end_s": [DURATION_S, None],
        "views": Boolean(),
        "limit_s": DURATION_S,
    }
)
def run_calibration(exercise: str, *, source="synthetic", muscle="latissimus_dorsi", takes=3, mvc=None,
                    person_t_end_s=None, views=False, limit_s=600.0) -> dict:  # fmt: skip
    """Run one exercise (``"mvc"`` or ``"tend"``) live; returns what it calibrated.

    ``mvc`` (mV) is needed for ``"tend"``.  ``person_t_end_s``: the synthetic person's true T_end
    (default the muscle's preset).  ``takes``: trials or holds (the paper's 3); ``limit_s``: the
    longest a hold is watched.  ``views``: not served by this command yet (the T_end view is
    :func:`repro.live.views.render_view` ``("tend", ...)``).

    Examples
    --------
    The MVC exercise takes 3 x (3.5 s + 3 s of rest) of live EMG (``repro calibrate mvc``):

    >>> from repro.live.calibrate import run_calibration
    >>> run_calibration("mvc")["mvc"]  # doctest: +SKIP
    0.0893
    >>> run_calibration("tend")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: run_calibration: mvc=None is not allowed for exercise='tend'; run `repro calibrate mvc` first ...
    """
    from repro.live.streams import connect, lsl_environment, make_outlet, write_lsl_config  # noqa: PLC0415

    if exercise == "tend" and mvc is None:
        raise ValueError(
            "run_calibration: mvc=None is not allowed for exercise='tend'; run `repro calibrate mvc` first "
            "(it writes the MVC to the JSON)"
        )
    if source == "synthetic":  # the person's muscle, checked here rather than in its process
        from repro.synthetic.human import muscle_preset  # noqa: PLC0415

        muscle_preset(muscle)
    work = Path(tempfile.mkdtemp(prefix="repro-calibrate-"))
    child = None
    if source == "synthetic":
        session = f"repro-{uuid.uuid4().hex[:12]}"
        os.environ.update(lsl_environment(write_lsl_config(work, session)))
        conf = {"session": session, "muscle": muscle, "t_end_s": person_t_end_s, "stats_dir": str(work)}
        (work / "person.json").write_text(json.dumps(conf))
        cmd = [sys.executable, "-m", "repro.live.worker", "calibration-person", str(work / "person.json")]
        child = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        outlet = make_outlet("prompt", f"{work.name}-prompt")
        if child is not None:
            child.stdout.readline()  # READY
            child.stdin.write("go\n")
            child.stdin.flush()
        inlet = connect("emg", 30.0)
        _collect(inlet, 1.0)
        if exercise == "mvc":
            return {"muscle": muscle, **_mvc(inlet, outlet, takes)}
        return {"muscle": muscle, **_tend(inlet, outlet, takes, float(mvc), limit_s)}
    finally:
        if child is not None:
            child.terminate()
            child.wait(10)
            child.stdin.close()
            child.stdout.close()
