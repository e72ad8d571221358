"""PyBullet simulations (DIRECT mode, headless): ``repro.sim.baxter`` (paper 1) and
``repro.sim.iiwa`` (paper 2).  Import the submodule you need; ``import repro.sim`` loads no physics.
"""

from __future__ import annotations

import contextlib
import os
import sys


@contextlib.contextmanager
def quiet_native_output():
    """Silence what native code (Bullet's URDF importer) prints to the process's stdout/stderr.

    Baxter's URDF has links without inertia; Bullet warns about each of them on the C stdout at
    every load, which would bury a notebook run's log.  Python-level errors still propagate.
    """
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    saved = []
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
    except OSError:
        yield
        return
    try:
        for fd in (1, 2):
            try:
                saved.append((fd, os.dup(fd)))
                os.dup2(devnull, fd)
            except OSError:
                pass
        yield
    finally:
        for fd, copy in saved:
            os.dup2(copy, fd)
            os.close(copy)
        os.close(devnull)


class OwnsClient:
    """Mixin for objects that own one PyBullet DIRECT client (``self.client``, ``self._closed``).

    Gives an idempotent :meth:`close`, context-manager use and a best-effort close on garbage
    collection, so a forgotten object never leaks a physics server.
    """

    client: int
    _closed: bool = True

    def close(self) -> None:
        """Disconnect this object's PyBullet client (idempotent)."""
        if not getattr(self, "_closed", True):
            self._closed = True
            import pybullet  # noqa: PLC0415 (import repro.sim must stay free of physics)

            pybullet.disconnect(physicsClientId=self.client)

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass
