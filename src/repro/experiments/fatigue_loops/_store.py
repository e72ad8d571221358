"""The stored grids of App. Fig. 8 (``data/sweeps/``, ``make sweeps``): their settings, the
noise-free grid, and :func:`save_loops` / :func:`load_loops` with the :func:`code_hash` that marks
them stale.
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from repro import paths
from repro.experiments.fatigue_loops.loops import LOOP_DURATION_S, loop_outcome, loop_point, noise_free_loops

__all__: list = []  # the stored grids' helpers, not entry points (as before the package's split)

#: The stored grids' settings (``make sweeps``): A_th x effort factor for Fig. 11, R for Fig. 10.
LOOP_THRESHOLDS = (0.03, 0.05, 0.07, 0.09)
LOOP_FACTORS = (0.6, 0.65, 0.7, 0.8, 1.0)
REST_RATES = (0.1, 0.2, 0.3, 0.4, 0.5)
NOISE_FREE_THRESHOLDS = (0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11)
NOISE_FREE_FACTORS = (0.5, 0.55, 0.6, 0.64, 0.68, 0.72, 0.76, 0.8, 0.9, 1.0)


def noise_free_grid(
    thresholds=NOISE_FREE_THRESHOLDS, factors=NOISE_FREE_FACTORS, *, duration_s=LOOP_DURATION_S
):
    """:func:`loop_outcome` of :func:`noise_free_loops` on every threshold x factor (one row each)."""
    rows = []
    for a in thresholds:
        for k in factors:
            out = loop_outcome(noise_free_loops(float(a), float(k), duration_s=duration_s))
            rows.append(dict(activation_threshold=float(a), effort_adaptation=float(k), **out))
    return pd.DataFrame(rows)


def code_hash() -> str:
    """SHA-256 of the code that computes a swept point: :func:`loop_point` and its imports (every
    module of this package, through its ``__init__``, and :func:`run_ideal_loop` with its imports),
    comments and docstrings left out (:func:`repro.runner.code_hash`)."""
    from repro.runner import code_hash as runner_code_hash  # noqa: PLC0415

    return runner_code_hash(loop_point, skip=("runner.py", "paths.py"))


_FILES = {"loops": "fig11_loops.csv", "noise_free": "fig11_noise_free.csv", "rest": "fig10_rest.csv"}


def save_loops(tables: dict, params: dict, folder) -> Path:
    """Write the grids ``tables`` (keys ``loops``, ``noise_free``, ``rest``) and ``loops.json``
    (``params``, the code hash) into ``folder``; returns the JSON's path."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for key, name in _FILES.items():
        tables[key].to_csv(folder / name, index=False, float_format="%.6g")
    meta = dict(params=params, code_sha256=code_hash(), rows={k: len(v) for k, v in tables.items()})
    (folder / "loops.json").write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    return folder / "loops.json"


def load_loops(folder=None) -> tuple[dict, dict, bool]:
    """(tables, metadata, stale) of the stored grids (default ``data/sweeps``)."""
    folder = paths.DATA / "sweeps" if folder is None else Path(folder)
    meta_path = folder / "loops.json"
    if not meta_path.is_file():
        raise ValueError(f"folder {folder} holds no loops.json (run make sweeps)")
    meta = json.loads(meta_path.read_text())
    tables = {key: pd.read_csv(folder / name) for key, name in _FILES.items()}
    return tables, meta, meta.get("code_sha256") != code_hash()
