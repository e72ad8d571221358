"""Plot helpers of paper 1's figures; each draws on axes it is given and returns the plotted numbers."""

from __future__ import annotations

# --- sEMG features and the onset of fatigue (Figs. 1, 2, 6) -------------------------------------


# --- robot learning (Figs. 3, 5, 7-10, App. 1) --------------------------------------------------
