"""``make data``: write every synthetic dataset that a ``repro.synthetic`` submodule caches.

Usage: ``python -m repro.synthetic.cache DATA_DIR [--seed N]``.  Each submodule with a
``write_cache(data_dir, seed) -> list[Path]`` function is called; files go under DATA_DIR/synthetic/.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
from pathlib import Path

import repro.synthetic as synthetic
from repro._constraints import PATH, SEED, Collection, validate_params


@validate_params({"data_dir": PATH, "seed": SEED})
def write_all(data_dir: Path, seed: int = 0) -> list[Path]:
    """Call every submodule's ``write_cache`` and return the written paths."""
    out = Path(data_dir) / "synthetic"
    out.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    for info in sorted(pkgutil.iter_modules(synthetic.__path__), key=lambda i: i.name):
        if info.name == "cache":
            continue
        module = importlib.import_module(f"repro.synthetic.{info.name}")
        writer = getattr(module, "write_cache", None)
        if writer is not None:
            written += list(writer(out, seed))
    return written


@validate_params({"argv": [Collection(), None]})
def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("data_dir", type=Path)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    for path in write_all(args.data_dir, args.seed):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
