"""The repository's folders, resolved from this package's own location (never the working directory).

A notebook run from any directory, by Jupyter or by papermill with or without ``--cwd``, finds the
shipped data and writes where its parameters say, because every default comes from here.  With an
editable install (``make setup``) the root is two levels above ``src/repro``; set ``REPRO_ROOT`` to
point elsewhere (e.g. a non-editable install next to a checkout).
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = [
    "repo_root",
    "ROOT",
    "FIGURES",
    "DATA",
    "BUILD",
    "BUILD_FIGURES",
    "CACHE",
    "NOTEBOOKS",
    "MYO_SESSION",
]


def repo_root() -> Path:
    """The repository root: ``$REPRO_ROOT`` if set, else the checkout this package lives in.

    Raises ``FileNotFoundError`` when neither holds a ``pyproject.toml`` (an installed copy of the
    package without its repository and no ``REPRO_ROOT``).

    Examples
    --------
    >>> from repro import paths
    >>> root = paths.repo_root()
    >>> (root / "pyproject.toml").is_file(), paths.CACHE.relative_to(root).as_posix()
    (True, 'build/cache')
    """
    candidates = []
    if os.environ.get("REPRO_ROOT"):
        candidates.append(Path(os.environ["REPRO_ROOT"]).expanduser())
    candidates.append(Path(__file__).resolve().parents[2])
    for root in candidates:
        if (root / "pyproject.toml").is_file():
            return root.resolve()
    raise FileNotFoundError(
        f"no repository root found (looked in {[str(c) for c in candidates]}); "
        "set REPRO_ROOT to the checkout of this repository"
    )


ROOT = repo_root()
#: What ``make figures`` writes (committed PNGs); nothing else writes here.
FIGURES = ROOT / "figures"
#: Small cached or real datasets shipped with the repository.
DATA = ROOT / "data"
#: Git-ignored build output.
BUILD = ROOT / "build"
#: Default output folder of interactive and ad-hoc notebook runs (git-ignored).
BUILD_FIGURES = BUILD / "figures"
#: Cached experiment results (git-ignored).
CACHE = BUILD / "cache"
NOTEBOOKS = ROOT / "notebooks"
#: The real MYO armband session shipped with the repository (8 files, 200 Hz; see its README).
MYO_SESSION = DATA / "myo-readings-12345-1"
