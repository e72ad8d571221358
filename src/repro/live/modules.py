"""The three modules of paper 2's Fig. 2, each the body of one process.

* :class:`FatigueModule` (green in Fig. 2): ``repro-emg`` -> :class:`repro.fatigue.chain.EmgFatigueChain`
  in blocks of 50 samples ("one every 50 samples", App. C) -> ``repro-fatigue`` at 30 Hz.
* :class:`ManipulabilityModule` (blue): ``repro-skeleton`` -> the streaming estimator
  :class:`repro.manipulability.streaming.ManipulabilityEstimator` -> ``repro-manipulability``.
* :class:`ArbitrationModule` (yellow): the latest m and f -> :class:`repro.arbitration.Arbiter`
  at 200 Hz -> ``repro-arbitration``.  A metric whose stream has sent nothing for ``stale_s`` is
  "not measured" (the FSM's single-metric states, Sec. II-A) until it comes back; both changes are
  said on stderr and on ``repro-events``.

A module is built from a configuration mapping, opens its outlets (:meth:`open`), connects its
inlets (:meth:`connect`) and runs until its ``stop`` event is set (:meth:`run`); ``stats()`` is what
it reports at the end.  :mod:`repro.live.worker` runs one as a process.
"""

from __future__ import annotations

import collections
import math
import sys
import threading
import time

import numpy as np

from repro import limits
from repro._constraints import (
    DURATION_S,
    Array,
    Boolean,
    HasAttributes,
    Instance,
    Interval,
    check_declared,
    declare_params,
    validate_params,
)
from repro.live.streams import STATE_NAMES, STOP, Ticker, check_settings, check_stop, connect, make_outlet

__all__ = ["FatigueModule", "ManipulabilityModule", "ArbitrationModule", "pull_all", "say"]

_STATE_CODE = {name: float(i) for i, name in enumerate(STATE_NAMES)}


@validate_params({"module": Instance(str), "text": Instance(str)})
def say(module: str, text: str) -> None:
    """One line on stderr, prefixed with the module's name.

    Examples
    --------
    >>> import contextlib, io
    >>> from repro.live.modules import say
    >>> with contextlib.redirect_stderr(io.StringIO()) as err:
    ...     say("fatigue", "EMG lost")
    >>> err.getvalue()
    'repro live fatigue: EMG lost\\n'
    """
    print(f"repro live {module}: {text}", file=sys.stderr, flush=True)


class _Silent:
    """An inlet with nothing waiting (the common parameter test's and the examples' inlet)."""

    def pull_sample(self, timeout=0.0):
        return None, None

    def pull_chunk(self, timeout=0.0):
        return [], []


_PULL = {
    "inlet": HasAttributes("pull_sample", "pull_chunk", what="an LSL inlet", example=_Silent),
    "timeout_s": Interval(float, 0.0, limits.MAX_DURATION_S),
}


@declare_params(_PULL)
def pull_all(inlet, timeout_s: float = 0.0):
    """Every sample waiting in ``inlet`` as (samples list, timestamps list); with ``timeout_s`` > 0
    wait up to that long for the first one.

    It runs in every module's loop, so it is not wrapped: a float ``timeout_s`` in range and an
    inlet with the two pull methods pass two cheap tests; anything else is refused as the
    declaration (:func:`repro._constraints.declare_params`) says.

    Examples
    --------
    >>> from repro.live.modules import pull_all
    >>> from repro.live.streams import connect
    >>> samples, stamps = pull_all(connect("emg"), timeout_s=0.05)  # doctest: +SKIP
    >>> pull_all(None)
    Traceback (most recent call last):
    ...
    TypeError: pull_all: inlet=None is not allowed; it must be an LSL inlet (with .pull_sample, .pull_chunk)
    """
    if not (type(timeout_s) is float and 0.0 <= timeout_s <= limits.MAX_DURATION_S):
        check_declared(pull_all, timeout_s=timeout_s)
    if not (hasattr(inlet, "pull_chunk") and hasattr(inlet, "pull_sample")):
        check_declared(pull_all, inlet=inlet)
    if timeout_s > 0:
        first, ts = inlet.pull_sample(timeout=timeout_s)
        if first is None:
            return [], []
        rest, rest_ts = inlet.pull_chunk(timeout=0.0)
        return [first, *rest], [ts, *rest_ts]
    return inlet.pull_chunk(timeout=0.0)


def _example(**settings):
    return lambda: {"session": "example", **settings}


class FatigueModule:
    """EMG -> fatigue, in blocks of ``emg_hz / skeleton_hz`` samples (50 at the paper's rates).

    Configuration: ``mvc`` (mV), ``t_end_s``, ``recovery_rate``, ``activation_threshold`` (Eq. 10-12;
    checked by :class:`repro.fatigue.chain.EmgFatigueChain`), ``session`` (source-id prefix),
    ``timeout_s`` (resolving); checked when the module is built.

    Examples
    --------
    >>> from repro.live.modules import FatigueModule
    >>> module = FatigueModule({"session": "doc", "mvc": 0.09, "t_end_s": 40.0})
    >>> module.block, module.chain.fatigue
    (50, 0.0)
    >>> FatigueModule({"session": "doc", "mvc": 0.09, "t_end_s": -1.0})
    Traceback (most recent call last):
    ...
    ValueError: EmgFatigueChain: t_end_s=-1.0 is not allowed; it must be a finite real number in (0, 3600]
    """

    name = "fatigue"

    @validate_params({"config": Instance(dict, example=_example(mvc=0.09, t_end_s=40.0))})
    def __init__(self, config: dict):
        from repro.fatigue.chain import EmgFatigueChain  # noqa: PLC0415

        passed = ("mvc", "t_end_s", "recovery_rate", "activation_threshold")
        check_settings("FatigueModule", config, {}, required=("mvc", "t_end_s"), passed=passed)
        self.config = config
        self.block = int(round(1500.0 / 30.0))
        self.chain = EmgFatigueChain(
            1500.0,
            config["mvc"],
            config["t_end_s"],
            config.get("recovery_rate", 0.1),
            config.get("activation_threshold", 0.05),
        )
        self.buffer: list = []
        self.stamps: list = []
        self.n_samples = 0
        self.n_blocks = 0

    def open(self) -> None:
        # the chain's recursion is compiled (or loaded from numba's cache) at its first block:
        # done here, before any stream, so the first live block is not 0.1-1 s late
        self.chain.process(np.zeros(self.block))
        self.chain.reset()
        self.outlet = make_outlet("fatigue", f"{self.config['session']}-fatigue")

    def connect(self) -> None:
        self.inlet = connect("emg", self.config.get("timeout_s", 30.0))

    @declare_params({"stop": STOP})
    def run(self, stop) -> None:
        check_stop(type(self).run, stop)
        while not stop.is_set():
            samples, stamps = pull_all(self.inlet, 0.05)
            if samples:
                self.buffer.extend(s[0] for s in samples)
                self.stamps.extend(stamps)
                self.n_samples += len(samples)
                self._blocks()

    def _blocks(self) -> None:
        n = self.block
        while len(self.buffer) >= n:
            out = self.chain.process(np.array(self.buffer[:n]))
            self.n_blocks += 1
            sample = [float(out.fatigue[-1]), float(out.activation[-1]), float(self.n_blocks)]
            self.outlet.push_sample(sample, self.stamps[n - 1])
            del self.buffer[:n], self.stamps[:n]

    def stats(self) -> dict:
        return {"emg_samples": self.n_samples, "blocks": self.n_blocks, "f_last": self.chain.fatigue}


class ManipulabilityModule:
    """Skeleton frames -> m, one frame at a time (configuration: ``session``, ``timeout_s``).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.live.modules import ManipulabilityModule
    >>> module = ManipulabilityModule({"session": "doc"})
    >>> frame = [0.0, 0.0, 0.0, 0.0, -0.3, 0.0, 0.25, -0.3, 0.0, -0.35, 0.0, 0.0]  # 4 joints, m
    >>> len(module.process(frame)), module.n_frames
    (5, 1)
    """

    name = "manipulability"

    @validate_params({"config": Instance(dict, example=_example())})
    def __init__(self, config: dict):
        from repro.manipulability.streaming import ManipulabilityEstimator  # noqa: PLC0415

        check_settings("ManipulabilityModule", config, {})
        self.config = config
        self.estimator = ManipulabilityEstimator()
        self.n_frames = 0

    def open(self) -> None:
        # the compiled frame chain is built (or loaded from numba's cache) at its first frame:
        # done here, before any stream, on a frame of the paper's medium pose
        from repro.manipulability import MMP_Q, arm_positions  # noqa: PLC0415

        elbow, wrist = arm_positions(np.array(MMP_Q))
        self.estimator.update(np.zeros(3), elbow, wrist)
        self.estimator.reset()
        self.outlet = make_outlet("manipulability", f"{self.config['session']}-manipulability")

    def connect(self) -> None:
        self.inlet = connect("skeleton", self.config.get("timeout_s", 30.0))

    @declare_params({"stop": STOP})
    def run(self, stop) -> None:
        check_stop(type(self).run, stop)
        while not stop.is_set():
            frames, stamps = pull_all(self.inlet, 0.05)
            for frame, ts in zip(frames, stamps):
                self.outlet.push_sample(self.process(frame), ts)

    @validate_params({"frame": Array(1, allow_nan=True, shape=(12,))})
    def process(self, frame) -> list:
        """One skeleton frame (12 values, STREAMS['skeleton'] order) -> the stream's 5 values."""
        j = np.asarray(frame, dtype=float).reshape(4, 3)
        s = self.estimator.update(j[0], j[1], j[2], j[3])
        self.n_frames += 1
        nan, n = math.nan, float(self.n_frames)
        if s.m is None:
            return [nan, nan, nan, 1.0, n]
        return [s.m, s.m_norm, s.m_raw, float(s.held), n]

    def stats(self) -> dict:
        return {"frames": self.n_frames}


class _Metric:
    """The latest value of one metric stream and whether it is still coming.

    A reader thread blocks on the inlet and notes each sample's arrival time (``pylsl.local_clock``)
    as it comes in, so the arrival latency is measured apart from the wait for the control period.
    """

    def __init__(self, label: str, stale_s: float):
        self.label = label
        self.stale_s = stale_s
        self.value = math.nan
        self.stamp = math.nan  # LSL timestamp of the sample the value came from
        self.arrived = -math.inf  # local time it arrived
        self.seen = False
        self.lost = False
        self.arrival_ms: list = []  # per sample: its arrival here minus its timestamp, ms
        self._queue: collections.deque = collections.deque()

    def listen(self, inlet, stop, arrived) -> None:
        """Start the reader thread on ``inlet`` (until ``stop`` is set); it sets the event
        ``arrived`` on every sample."""
        import pylsl  # noqa: PLC0415

        def read():
            while not stop.is_set():
                sample, ts = inlet.pull_sample(timeout=0.05)
                if sample is not None:
                    self._queue.append((sample[0], ts, pylsl.local_clock()))
                    arrived.set()

        threading.Thread(target=read, daemon=True, name=f"read-{self.label}").start()

    def take(self) -> None:
        """Move what the reader thread received into the current value."""
        while self._queue:
            value, stamp, arrived = self._queue.popleft()
            self.value, self.stamp, self.arrived, self.seen = value, stamp, arrived, True
            self.arrival_ms.append(1e3 * (arrived - stamp))

    def current(self, now: float):
        """(value or None, changed: None / 'lost' / 'back')."""
        stale = now - self.arrived > self.stale_s
        change = None
        if self.seen and stale != self.lost:
            change = "lost" if stale else "back"
            self.lost = stale
        ok = self.seen and not stale and not math.isnan(self.value)
        return (self.value if ok else None), change


class ArbitrationModule:
    """The FSM at 200 Hz on the latest m and f (paper 2, Sec. II-A).

    Period k is due at ``t0 + k / 200``; it runs then, or earlier, as soon as a metric sample
    arrives, at most two periods ahead of the clock (:meth:`repro.live.streams.Ticker.wait` with
    ``early`` and ``lead=2``): a new m or f reaches a(t) at once instead of waiting up to 5 ms for
    the next period, while the FSM still takes exactly 200 steps per second.  Two periods, not
    one: the two metrics of one instant (an EMG block and a skeleton frame, 1-2 ms apart) each
    start a period of their own, where with one the second waited for the window's end (2-4 ms).

    Configuration: ``use_manipulability``, ``use_fatigue`` (which metrics the FSM reads),
    ``arbiter`` (keyword arguments of :class:`repro.arbitration.Arbiter`, which checks them),
    ``stale_s`` (a metric not heard of for this long is not measured; default 0.5 s = 15 frames),
    ``session``, ``timeout_s``; checked when the module is built.

    Examples
    --------
    >>> from repro.live.modules import ArbitrationModule
    >>> module = ArbitrationModule({"session": "doc", "use_fatigue": False})
    >>> module.use, module.arbiter.state
    ({'m': True, 'f': False}, 'initial')
    >>> ArbitrationModule({"session": "doc", "stale_s": 0})
    Traceback (most recent call last):
    ...
    ValueError: ArbitrationModule: config['stale_s']=0 is not allowed; it must be a finite real number in (0, 3600]
    """

    name = "arbitration"

    @validate_params({"config": Instance(dict, example=_example())})
    def __init__(self, config: dict):
        from repro.arbitration import Arbiter  # noqa: PLC0415

        own = {
            "use_manipulability": Boolean(),
            "use_fatigue": Boolean(),
            "arbiter": Instance(dict),
            "stale_s": DURATION_S,
        }
        check_settings("ArbitrationModule", config, own)
        self.config = config
        self.arbiter = Arbiter(rate_hz=200.0, **config.get("arbiter", {}))
        stale = float(config.get("stale_s", 0.5))
        self.metrics = {"m": _Metric("manipulability", stale), "f": _Metric("fatigue", stale)}
        self.use = {"m": config.get("use_manipulability", True), "f": config.get("use_fatigue", True)}
        self.ticker = Ticker(200.0, lead=2)
        self.arrived = threading.Event()
        self.inlets: dict = {}
        self.n_ticks = 0
        self.n_early = 0
        self.events = 0

    def open(self) -> None:
        sid = self.config["session"]
        self.outlet = make_outlet("arbitration", f"{sid}-arbitration")
        self.event_outlet = make_outlet("events", f"{sid}-events")

    def connect(self) -> None:
        timeout = self.config.get("timeout_s", 30.0)
        if self.use["m"]:
            self.inlets["m"] = connect("manipulability", timeout)
        if self.use["f"]:
            self.inlets["f"] = connect("fatigue", timeout)

    @declare_params({"stop": STOP})
    def run(self, stop) -> None:
        check_stop(type(self).run, stop)
        import pylsl  # noqa: PLC0415

        for key, inlet in self.inlets.items():
            self.metrics[key].listen(inlet, stop, self.arrived)
        self.ticker.start()
        state = None
        while not stop.is_set():
            self.n_early += time.perf_counter() < self.ticker.t0 + self.ticker.tick * self.ticker.period
            self.arrived.clear()
            now = pylsl.local_clock()
            values = self._sense(now)
            a = self.arbiter.step(values["m"], values["f"])
            m, f = self.metrics["m"], self.metrics["f"]
            sample = [a, self.arbiter.level, _STATE_CODE[self.arbiter.state]]
            sample += [math.nan if values[k] is None else values[k] for k in ("m", "f")]
            sample += [float(values[k] is not None) for k in ("m", "f")]
            self.outlet.push_sample([*sample, f.stamp, m.stamp], pylsl.local_clock())
            if self.arbiter.state != state:
                state = self.arbiter.state
                self._event(f"state {state} (a -> {self.arbiter.level:.1f})", quiet=True)
            self.n_ticks += 1
            self.ticker.wait(early=self.arrived)

    def _sense(self, now: float) -> dict:
        values = {"m": None, "f": None}
        for key in self.inlets:
            metric = self.metrics[key]
            metric.take()
            values[key], change = metric.current(now)
            if change == "lost":
                self._event(f"{metric.label} lost (nothing for {metric.stale_s:g} s): {key} not measured")
            elif change == "back":
                self._event(f"{metric.label} back: {key} measured again")
        return values

    def _event(self, text: str, quiet: bool = False) -> None:
        self.event_outlet.push_sample([text])
        self.events += 1
        if not quiet:
            say(self.name, text)

    def stats(self) -> dict:
        t = self.ticker
        out = {"ticks": self.n_ticks, "overruns": t.overruns, "skipped": t.skipped, "events": self.events}
        out["early_periods"] = self.n_early
        for key, metric in self.metrics.items():
            if metric.arrival_ms:
                q = np.percentile(metric.arrival_ms, [50, 99, 100])
                out[f"arrival_ms_{key}"] = {
                    "p50": q[0],
                    "p99": q[1],
                    "max": q[2],
                    "n": len(metric.arrival_ms),
                }
        return out
