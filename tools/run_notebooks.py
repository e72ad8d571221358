"""Execute notebooks with papermill: ``make figures`` (full, one call per figure) and the tests (quick).

Usage: ``python tools/run_notebooks.py [--quick] [--output-dir build/figures] [--build-dir build/notebooks]
[--seed 0] [-p KEY=VALUE ...] [--log-output] [STEM ...]``.  Executed copies go to the build folder (git-ignored),
never over the sources; each notebook writes its figures to ``--output-dir`` (passed as an absolute
path).  ``-p`` sets any other parameter of the notebook's ``parameters`` cell (values are read as
YAML scalars, as papermill's own ``-p`` does: ``-p duration_s=30`` is a float).  Ends with a summary
line, e.g. ``26 ok, 0 failed in 182 s``; exits 1 if any notebook failed.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
#: Longest a single cell may run (s); the longest today is the 20-seed sweep of paper 1's Fig. 10.
CELL_TIMEOUT_S = 1800

# The kernel's own log carries nothing for a one-notebook run: a warning that it listens on TCP
# without encryption (on localhost, for one notebook, shut down by us) and, at every shutdown, the
# interrupt jupyter_client sends first ("KeyboardInterrupt caught in kernel").  Its logging level
# silences both; a cell's error comes back as an output and fails the run either way.
KERNEL_ARGS = ["--IPKernelApp.log_level=CRITICAL"]


def notebook_stems() -> list[str]:
    """Stems of the paired notebooks (one ``.py`` percent file each), sorted."""
    return sorted(p.stem for p in NOTEBOOKS.glob("*.py") if not p.name.startswith("_"))


def kernel_name() -> str:
    sys.path.insert(0, str(ROOT / "tools"))
    import env

    return env.load()["kernel"]


def parse_parameter(text: str) -> tuple[str, object]:
    """``key=value`` -> (key, value), the value read as a YAML scalar (int, float, bool, null, str)."""
    import yaml

    key, sep, value = text.partition("=")
    if not sep or not key.isidentifier():
        raise ValueError(f"parameter must be KEY=VALUE with KEY a Python name, got {text!r}")
    try:
        parsed = yaml.safe_load(value) if value else ""
    except yaml.YAMLError:
        parsed = value
    if not isinstance(parsed, (int, float, bool, str, type(None))):
        parsed = value  # lists and mappings stay strings: the notebook's RULES check scalars
    return key, parsed


def execute(
    stem: str,
    output_dir: Path,
    build_dir: Path,
    *,
    quick: bool,
    seed: int = 0,
    extra: dict | None = None,
    log_output: bool = False,
) -> Path:
    """Execute ``notebooks/<stem>.ipynb`` into ``build_dir`` with the standard parameters."""
    import papermill as pm

    source = NOTEBOOKS / f"{stem}.ipynb"
    if not source.exists():
        raise FileNotFoundError(f"{source} is missing: run `make sync` to pair {stem}.py")
    build_dir = Path(build_dir)
    build_dir.mkdir(parents=True, exist_ok=True)
    target = build_dir / f"{stem}.ipynb"
    params = {"seed": seed, "quick": quick, "output_dir": str(Path(output_dir).resolve())}
    if "seed" not in pm.inspect_notebook(str(source)):
        del params["seed"]  # a deterministic notebook declares no seed
    if "_explore_" in stem:
        # No widgets under papermill: nbclient can block for ever on a cell that creates them
        # (jupyter/nbclient#312); the explorer then only saves its figure at the defaults.
        params["interactive"] = False
    params.update(extra or {})
    # quick grids have a few points: a worker pool's start (each worker imports the library)
    # costs more than it saves (App. 2's quick grid: 31.7 s with 2 workers, 12.5 s in one); the
    # kernel takes the variable at its start, the caller's environment is left as it was
    serial = quick and "REPRO_JOBS" not in os.environ
    if serial:
        os.environ["REPRO_JOBS"] = "1"
    try:
        pm.execute_notebook(
            str(source),
            str(target),
            parameters=params,
            kernel_name=kernel_name(),
            # No cwd: notebooks resolve their folders from the package (repro.paths), so the
            # build runs them from wherever make runs, as a user's papermill call would.
            progress_bar=False,
            # Written once at the end (also when a cell fails), not after every cell: each write
            # validates and serialises the whole notebook, about 0.5 s of CPU per notebook.
            request_save_on_cell_execute=False,
            # A cell that never ends fails the run instead of blocking the build for ever.
            execution_timeout=CELL_TIMEOUT_S,
            log_output=log_output,
            extra_arguments=KERNEL_ARGS,
        )
    finally:
        if serial:
            del os.environ["REPRO_JOBS"]
    return target


def _stem(arg: str) -> str:
    """Accept ``stem``, ``notebooks/stem.py`` or ``figures/stem.png`` alike."""
    return Path(arg).stem if ("/" in arg or "." in arg) else arg


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("stems", nargs="*", help="notebook stems (default: all)")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--output-dir", type=Path, default=ROOT / "build" / "figures")
    parser.add_argument("--build-dir", type=Path, default=ROOT / "build" / "notebooks")
    parser.add_argument("-p", "--parameter", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument(
        "--log-output",
        action="store_true",
        help="stream the cells' output (e.g. progress bars) while they run",
    )
    args = parser.parse_args(argv)
    if args.log_output:  # papermill logs the cells' output at INFO
        logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    valid = notebook_stems()
    stems = [_stem(s) for s in args.stems] or valid
    unknown = [s for s in stems if s not in valid]
    if unknown:
        listing = "\n  ".join(valid)
        parser.error(f"unknown notebook(s): {', '.join(unknown)}\nvalid stems:\n  {listing}")
    try:
        extra = dict(parse_parameter(p) for p in args.parameter)
    except ValueError as exc:
        parser.error(str(exc))
    clash = sorted(set(extra) & {"seed", "quick", "output_dir"})
    if clash:
        parser.error(f"set {clash} with their own options (--seed, --quick, --output-dir), not -p")
    failed = []
    start = time.perf_counter()
    for stem in stems:
        t0 = time.perf_counter()
        try:
            execute(
                stem,
                args.output_dir,
                args.build_dir,
                quick=args.quick,
                seed=args.seed,
                extra=extra,
                log_output=args.log_output,
            )
            status = "ok"
        except Exception as exc:  # report every notebook, then fail
            failed.append(stem)
            status = f"FAILED: {type(exc).__name__}: {str(exc).splitlines()[-1] if str(exc) else ''}"
        print(f"{stem:55s} {time.perf_counter() - t0:7.1f} s  {status}", flush=True)
    total = time.perf_counter() - start
    print(f"{len(stems) - len(failed)} ok, {len(failed)} failed in {total:.0f} s", flush=True)
    if failed:
        print(f"failed: {' '.join(failed)}; executed copies in {args.build_dir}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
