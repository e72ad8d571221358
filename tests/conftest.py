"""Shared test configuration: headless matplotlib, repository paths."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def shared_dir() -> Path:
    """The read-only ``shared/`` folder beside the repository (papers, real recordings)."""
    return ROOT.parent / "shared"


@pytest.fixture(scope="session")
def claim():
    """Paper 1's claim on seed 0 (``session_claim``), shared by its pen-path and plotting tests; the
    25 Hz recording of the notebooks' quick mode keeps it under ~10 s (same pipeline as 50 Hz)."""
    from repro.experiments.fatigue_learning import session_claim

    return session_claim(0, fs=25.0)


@pytest.fixture(scope="session")
def learning():
    """Paper 1's pipeline on seed 0 at 25 Hz (``learn_session``), shared by its learning, claims and
    plotting tests."""
    from repro.experiments.fatigue_learning import learn_session

    return learn_session(0, fs=25.0)
