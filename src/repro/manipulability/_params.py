"""Declared constraints of the parameters the manipulability functions share (one place each)."""

from __future__ import annotations

from repro import limits
from repro._constraints import LENGTH_M, POSITIONS, Array, Interval, NotANumber, Vector

#: Declared constraints of the parameters this package's functions share.
P = {
    "upper_arm_m": [LENGTH_M, None],
    "forearm_m": [LENGTH_M, None],
    "direction": Vector(3, -1e6, 1e6),
    "floor": Interval(float, 0.0, 1e6),
    "rotation_if_straight": [Interval(float, -10.0, 10.0), NotANumber()],
    "window": Interval(int, 1, limits.MAX_SAMPLES),
    "center": [Interval(float, 0.0, 1e150, closed="right"), None],
    "slope": Interval(float, 0.0, 1e6, closed="right"),
    "q": Array((1, 2)),
    "J": Array((2, 3)),
    "positions": POSITIONS,
    "positions_or_none": [POSITIONS, None],
}
