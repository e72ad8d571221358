"""What paper 2's plots share: the Axes declaration and the colours of the quantities."""

from __future__ import annotations

import pandas as pd

from repro._constraints import HasAttributes, Instance

__all__ = ["COLOURS"]


def _example_axes():
    from matplotlib.figure import Figure  # noqa: PLC0415 (no pyplot: nothing to close)

    return Figure().add_subplot()


#: A matplotlib Axes to draw on.
AXES = HasAttributes("plot", "axhline", "set", what="a matplotlib Axes", example=_example_axes)
_FRAME = Instance(pd.DataFrame, example=pd.DataFrame)

COLOURS = {
    "m": "tab:red",
    "f": "tab:green",
    "a": "k",
    "robot": "tab:orange",
    "measured": "tab:red",
    "desired": "tab:pink",
    "human": "tab:blue",
}
