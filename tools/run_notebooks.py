"""Execute notebooks with papermill: ``make figures`` (full) and the test suite (quick).

Usage: ``python tools/run_notebooks.py [--quick] [--output-dir figures] [--build-dir build/notebooks]
[--seed 0] [STEM ...]``.  Executed copies go to the build folder (git-ignored), never over the
sources; each notebook writes its figures to ``--output-dir``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"


def notebook_stems() -> list[str]:
    """Stems of the paired notebooks (one ``.py`` percent file each), sorted."""
    return sorted(p.stem for p in NOTEBOOKS.glob("*.py") if not p.name.startswith("_"))


def kernel_name() -> str:
    sys.path.insert(0, str(ROOT / "tools"))
    import env

    return env.load()["kernel"]


def execute(
    stem: str, output_dir: Path, build_dir: Path, *, quick: bool, seed: int = 0, extra: dict | None = None
) -> Path:
    """Execute ``notebooks/<stem>.ipynb`` into ``build_dir`` with the standard parameters."""
    import papermill as pm

    source = NOTEBOOKS / f"{stem}.ipynb"
    if not source.exists():
        raise FileNotFoundError(f"{source} is missing: run `make sync` to pair {stem}.py")
    build_dir.mkdir(parents=True, exist_ok=True)
    target = build_dir / f"{stem}.ipynb"
    params = {"seed": seed, "quick": quick, "output_dir": str(Path(output_dir).resolve())}
    params.update(extra or {})
    pm.execute_notebook(
        str(source),
        str(target),
        parameters=params,
        kernel_name=kernel_name(),
        cwd=str(NOTEBOOKS),
        progress_bar=False,
    )
    return target


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("stems", nargs="*")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--output-dir", type=Path, default=ROOT / "figures")
    parser.add_argument("--build-dir", type=Path, default=ROOT / "build" / "notebooks")
    args = parser.parse_args(argv)
    stems = args.stems or notebook_stems()
    unknown = sorted(set(stems) - set(notebook_stems()))
    if unknown:
        parser.error(f"unknown notebooks: {unknown}")
    failed = []
    for stem in stems:
        t0 = time.perf_counter()
        try:
            execute(stem, args.output_dir, args.build_dir, quick=args.quick, seed=args.seed)
            status = "ok"
        except Exception as exc:  # report every notebook, then fail
            failed.append(stem)
            status = f"FAILED: {type(exc).__name__}: {str(exc).splitlines()[-1] if str(exc) else ''}"
        print(f"{stem:55s} {time.perf_counter() - t0:7.1f} s  {status}", flush=True)
    if failed:
        print(
            f"{len(failed)} notebook(s) failed: {failed}; executed copies in {args.build_dir}",
            file=sys.stderr,
        )
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
