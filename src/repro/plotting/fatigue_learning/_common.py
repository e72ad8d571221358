"""What paper 1's plot modules share: the check of the axes a ``draw_*`` helper is given."""

from __future__ import annotations

import numpy as np


def _check_axes(axes, n: int, name: str = "axes") -> list:
    """``axes`` (one matplotlib Axes or any nesting of them) as a flat list of exactly ``n`` axes."""
    flat = list(np.ravel(np.asarray(axes, dtype=object))) if not hasattr(axes, "plot") else [axes]
    if len(flat) != n or not all(hasattr(ax, "plot") for ax in flat):
        raise TypeError(f"{name} must be {n} matplotlib axes, got {axes!r}")
    return flat
