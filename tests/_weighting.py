"""A hand-made table of weighting-grid rows with known ratios, shared by the weighting tests."""

from __future__ import annotations

import pandas as pd

from repro.experiments.weighting import ROW_COLUMNS


def hand_rows() -> pd.DataFrame:
    """Two seeds at one setting, K = 16: known ratios paper/equal 0.5 and 1.5, oracle 0.8 and 0.9."""
    rows = []
    for seed, (r_paper, r_oracle) in enumerate([(0.5, 0.8), (1.5, 0.9)]):
        for scheme, r in (("paper", r_paper), ("oracle", r_oracle), ("equal", 1.0), ("factor", 1.0)):
            rows.append(
                dict(
                    severity=1.0,
                    systematic=False,
                    seed=seed,
                    method="pipeline",
                    n_components=16,
                    scheme=scheme,
                    pen_rmse_m=0.01 * r,
                    joint_rmse_rad=0.02 * r * r,
                    closeness_m=0.5 * r,
                    closeness_equal_m=0.5,
                )
            )
    return pd.DataFrame(rows)[ROW_COLUMNS]
