"""The robot module: the PyBullet iiwa under the impedance law, in real time (paper 2, Sec. II-B).

Every 5 ms (200 Hz, the offline loop's control rate) it reads the latest a(t) from
``repro-arbitration`` (0 until the first one arrives) and the simulated person's latest push from
``repro-push`` (when there is one), commands :class:`repro.arbitration.control.CartesianImpedanceController`
on :class:`repro.sim.iiwa.IiwaScene`, steps the physics ``physics_hz / 200`` times (1200 Hz: 6
steps, as offline) with the push on the tool, and publishes the load cell, the calculated robot
force, the tool tip and the running count of overrun periods on ``repro-robot``.  A period overruns
when its work ends after the next period should have begun (:class:`repro.live.streams.Ticker`).
"""

from __future__ import annotations

import math

from repro._constraints import Boolean, Instance, declare_params, validate_params
from repro.live.modules import pull_all
from repro.live.streams import STOP, Ticker, check_settings, check_stop, connect, make_outlet

__all__ = ["RobotModule"]


class RobotModule:
    """Configuration: ``physics_hz`` (default 1200; checked by :class:`repro.sim.iiwa.IiwaScene`),
    ``push`` (read ``repro-push``; default True), ``session``, ``timeout_s``; checked when the
    module is built.

    Examples
    --------
    >>> from repro.live.robot import RobotModule
    >>> RobotModule({"session": "doc", "push": "yes"})
    Traceback (most recent call last):
    ...
    TypeError: RobotModule: config['push']='yes' is not allowed; it must be a bool (True or False)
    >>> module = RobotModule({"session": "doc"})  # doctest: +SKIP
    >>> module.substeps  # doctest: +SKIP
    6
    """

    name = "robot"

    @validate_params({"config": Instance(dict, example=lambda: {"session": "example"})})
    def __init__(self, config: dict):
        from repro.arbitration.control import CartesianImpedanceController  # noqa: PLC0415
        from repro.sim.iiwa import IiwaScene  # noqa: PLC0415

        check_settings("RobotModule", config, {"push": Boolean()}, passed=("physics_hz",))
        self.config = config
        self.scene = IiwaScene(physics_hz=config.get("physics_hz", 1200.0))
        self.physics_hz = self.scene.physics_hz
        self.substeps = int(round(self.physics_hz / 200.0))
        if self.substeps < 1:
            self.scene.close()
            raise ValueError(
                f"RobotModule: config['physics_hz']={self.physics_hz!r} is not allowed; it must be above "
                "100 Hz (at least one physics step per 200 Hz control period)"
            )
        self.ctrl = CartesianImpedanceController(self.scene)
        self.ticker = Ticker(200.0)
        self.a = 0.0
        self.push = 0.0
        self.n_ticks = 0
        self.inlets: dict = {}

    def open(self) -> None:
        self.outlet = make_outlet("robot", f"{self.config['session']}-robot")

    def connect(self) -> None:
        timeout = self.config.get("timeout_s", 30.0)
        self.inlets["arbitration"] = connect("arbitration", timeout)
        if self.config.get("push", True):
            self.inlets["push"] = connect("push", timeout)

    @declare_params({"stop": STOP})
    def run(self, stop) -> None:
        check_stop(type(self).run, stop)
        import pylsl  # noqa: PLC0415

        self.ticker.start()
        try:
            while not stop.is_set():
                self._listen()
                tau = self.ctrl.command(self.a)
                tcp = self.ctrl.last["x"]
                self.scene.advance(tau, self.substeps, tool_force=(0.0, 0.0, -self.push), at=tcp)
                force = self.scene.contact_force()
                x, _ = self.scene.tcp_pose()
                sample = [force, self.ctrl.robot_force(self.a), *x, self.a, float(self.ticker.overruns)]
                self.outlet.push_sample(sample, pylsl.local_clock())
                self.n_ticks += 1
                self.ticker.wait()
        finally:
            self.scene.close()

    def _listen(self) -> None:
        samples, _ = pull_all(self.inlets["arbitration"])
        if samples:
            a = float(samples[-1][0])
            self.a = min(1.0, max(0.0, a)) if math.isfinite(a) else self.a
        if "push" in self.inlets:
            pushes, _ = pull_all(self.inlets["push"])
            if pushes:
                self.push = max(0.0, float(pushes[-1][0]))

    def stats(self) -> dict:
        t = self.ticker
        return {
            "ticks": self.n_ticks,
            "overruns": t.overruns,
            "skipped": t.skipped,
            "sim_time_s": self.scene_time,
        }

    @property
    def scene_time(self) -> float:
        return self.n_ticks / 200.0
