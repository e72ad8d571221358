"""The figures' manifest: SHA-256 of every sidecar CSV (the numbers) and PNG (the picture).

Usage:
    python tools/manifest.py write figures [--stems STEM ...]   # MANIFEST.sha256 and MANIFEST.numbers.json
    python tools/manifest.py verify NEW_DIR [--reference figures] [--stems STEM ...]

``MANIFEST.sha256`` is in ``sha256sum`` format (``sha256sum -c MANIFEST.sha256`` works in figures/
after ``make figures``).  Both files are committed; the CSVs they describe are not (they are
rebuilt), so the manifest is how a fresh clone knows what the numbers must be.

``verify`` compares a fresh build with it.  A sidecar whose bytes match passes.  One whose bytes
differ is compared by its numbers with ``MANIFEST.numbers.json`` (per column: row and NaN counts,
minimum, maximum and the means of 8 consecutive blocks of rows; text columns by SHA-256): within a
relative 1e-6 of the column's scale it warns (the last digits moved, e.g. another OpenBLAS kernel on
another CPU: see below), beyond that, or missing, or not listed, it fails.  A PNG that differs only
warns, with the largest pixel difference against the committed PNG.

Why bytes alone cannot decide: numpy's OpenBLAS picks a kernel for the CPU it runs on (SandyBridge,
Haswell, SkylakeX, ...) and numpy dispatches some of its own loops on the CPU's features; they can
round differently in the last bit.  The closed loop, which would feed such bits back through the
physics, computes its products without BLAS (tested under another kernel), so on one machine a
rebuild is byte-identical; another CPU may still move a last digit of the vectorised steps.
"""

from __future__ import annotations

import argparse
import hashlib
import json
from pathlib import Path

NAME = "MANIFEST.sha256"
NUMBERS = "MANIFEST.numbers.json"
KINDS = ("*.csv", "*.png")
BLOCKS = 8
RTOL = 1e-6
#: Sidecar panels left out of the numeric comparison: what a figure measured on this machine in
#: this run (the live session's latencies and CPU shares, arbitration_fig02_network), which no
#: rebuild reproduces.  The rows of such a panel are dropped before fingerprinting; the figure's
#: other panels (its deterministic structure) are compared as usual.  The PNG of such a figure
#: differs on every rebuild, which `verify` reports as a warning only.
EXCLUDED_PANELS = ("timing",)


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def entries(folder: Path) -> dict[str, str]:
    """{file name: SHA-256} of every CSV and PNG in ``folder``."""
    files = sorted(p for kind in KINDS for p in Path(folder).glob(kind))
    return {p.name: sha256(p) for p in files}


def _number(x) -> float | None:
    import math

    return None if x is None or not math.isfinite(x) else float(f"{x:.12g}")


def fingerprint(csv: Path) -> dict:
    """Per column of a sidecar: numbers summarised (counts, range, block means), text hashed."""
    import numpy as np
    import pandas as pd

    frame = pd.read_csv(csv, low_memory=False)
    if "panel" in frame.columns:
        frame = frame[~frame["panel"].isin(EXCLUDED_PANELS)].dropna(axis=1, how="all")
    out = {"rows": len(frame), "columns": {}}
    for name in frame.columns:
        column = frame[name]
        numeric = pd.to_numeric(column, errors="coerce")
        if numeric.isna().sum() > column.isna().sum():  # some entry is text
            text = "\x1f".join(str(v) for v in column.tolist())
            out["columns"][name] = {"sha256": hashlib.sha256(text.encode()).hexdigest()}
            continue
        values = numeric.to_numpy(float)
        finite = values[np.isfinite(values)]
        blocks = []
        for chunk in np.array_split(values, BLOCKS) if len(values) else []:
            chunk = chunk[np.isfinite(chunk)]
            blocks.append(_number(chunk.mean()) if len(chunk) else None)
        out["columns"][name] = {
            "nan": int(np.isnan(values).sum()),
            "min": _number(finite.min()) if len(finite) else None,
            "max": _number(finite.max()) if len(finite) else None,
            "blocks": blocks,
        }
    return out


def compare(want: dict, have: dict, rtol: float = RTOL) -> tuple[bool, str]:
    """(agree, detail): do two fingerprints agree to ``rtol`` of each column's scale?"""
    # by position, as the sidecars are compared elsewhere: a column renamed (a unit added) is the same data
    if want["rows"] != have["rows"] or len(want["columns"]) != len(have["columns"]):
        return (
            False,
            f"shape: {want['rows']} x {len(want['columns'])} -> {have['rows']} x {len(have['columns'])}",
        )
    worst, where = 0.0, ""
    for (name, a), b in zip(want["columns"].items(), have["columns"].values()):
        if "sha256" in a or "sha256" in b:
            if a != b:
                return False, f"text column {name!r} differs"
            continue
        if a["nan"] != b["nan"]:
            return False, f"column {name!r}: {a['nan']} -> {b['nan']} NaN"
        x, y = [a["min"], a["max"], *a["blocks"]], [b["min"], b["max"], *b["blocks"]]
        if [v is None for v in x] != [v is None for v in y]:
            return False, f"column {name!r}: finite values appear or vanish"
        scale = max([abs(v) for v in x if v is not None] + [1e-300])
        for u, v in zip(x, y):
            if u is not None and abs(u - v) / scale > worst:
                worst, where = abs(u - v) / scale, name
    detail = f"largest relative difference {worst:.1e}" + (f" (column {where!r})" if where else "")
    renamed = [f"{a}->{b}" for a, b in zip(want["columns"], have["columns"]) if a != b]
    if renamed:
        detail += f"; renamed {', '.join(renamed)}"
    return worst <= rtol, detail


def write(folder: Path, stems: list[str] | None = None) -> Path:
    """Write the manifest of ``folder``; ``stems``: only these figures (and claims.csv), so the
    files of a notebook that no longer exists are not listed."""
    found = entries(folder)
    if stems:
        keep = {*stems, "claims"}
        found = {n: d for n, d in found.items() if Path(n).stem in keep}
    if not any(n.endswith(".csv") for n in found):
        raise SystemExit(f"{folder} holds no sidecar CSV: run `make figures` first")
    path = Path(folder) / NAME
    path.write_text("".join(f"{digest}  {name}\n" for name, digest in sorted(found.items())))
    numbers = {n: fingerprint(Path(folder) / n) for n in sorted(found) if n.endswith(".csv")}
    (Path(folder) / NUMBERS).write_text(json.dumps(numbers, indent=0) + "\n")
    return path


def read(path: Path) -> dict[str, str]:
    out = {}
    for number, line in enumerate(Path(path).read_text().splitlines(), 1):
        if not line.strip():
            continue
        digest, sep, name = line.partition("  ")
        if not sep or len(digest) != 64:
            raise ValueError(f"{path}:{number}: expected '<sha256>  <file>', got {line!r}")
        out[name.strip()] = digest
    return out


def pixel_difference(a: Path, b: Path) -> str:
    """Largest per-channel difference (0-255) and share of pixels that differ, as text."""
    import numpy as np
    from PIL import Image

    x = np.asarray(Image.open(a).convert("RGBA"), dtype=np.int16)
    y = np.asarray(Image.open(b).convert("RGBA"), dtype=np.int16)
    if x.shape != y.shape:
        return f"size {x.shape[1]}x{x.shape[0]} -> {y.shape[1]}x{y.shape[0]}"
    diff = np.abs(x - y).max(axis=2)
    return f"largest pixel difference {int(diff.max())}/255, {100 * np.mean(diff > 0):.2f} % of pixels differ"


def blas_note() -> str:
    """Which OpenBLAS kernel numpy runs here: last-digit differences between machines come from it."""
    try:
        import numpy  # noqa: F401  (loads the BLAS that threadpoolctl then reports)
        from threadpoolctl import threadpool_info
    except ImportError:
        return "BLAS kernel unknown"
    blas = [i for i in threadpool_info() if i.get("user_api") == "blas"]
    cores = {f"{i.get('internal_api')} {i.get('architecture')}" for i in blas}
    return "BLAS here: " + (", ".join(sorted(cores)) or "unknown")


def _check_csv(name: str, new: Path, reference: Path, numbers: dict) -> tuple[str, str]:
    """('warning' | 'error', message) for a sidecar whose bytes differ from the manifest."""
    if name not in numbers:
        return "error", f"DIFF     {name}: bytes differ and {NUMBERS} has no numbers to compare"
    agree, detail = compare(numbers[name], fingerprint(new / name))
    if agree:
        return "warning", f"CSV      {name}: bytes differ, numbers agree ({detail})"
    return "error", f"DIFF     {name}: the numbers differ from the manifest ({detail})"


def _check_png(name: str, new: Path, reference: Path, digest: str) -> str:
    ref = reference / name
    if ref.is_file() and sha256(ref) == digest:
        detail = pixel_difference(ref, new / name)
    else:
        detail = f"no committed copy of {name} matching the manifest to compare pixels with"
    return f"PNG      {name}: bytes differ ({detail})"


def verify(new: Path, reference: Path, stems: list[str] | None = None) -> int:
    """0 if every listed sidecar matches or agrees in its numbers; 1 otherwise.

    ``stems``: check only these figures (a partial rebuild); default every file of the manifest.
    """
    new, reference = Path(new), Path(reference)
    want = read(reference / NAME)
    numbers_file = reference / NUMBERS
    numbers = json.loads(numbers_file.read_text()) if numbers_file.is_file() else {}
    have = entries(new)
    if stems:
        unknown = sorted({s for s in stems if f"{s}.csv" not in want})
        if unknown:
            print(f"error:   not in the manifest: {unknown}")
            return 1
        want = {n: d for n, d in want.items() if Path(n).stem in stems}
    errors, warnings = [], []
    for name, digest in sorted(want.items()):
        if name not in have:
            errors.append(f"MISSING  {name}: listed in the manifest, not built")
        elif have[name] == digest:
            continue
        elif name.endswith(".csv"):
            level, message = _check_csv(name, new, reference, numbers)
            (warnings if level == "warning" else errors).append(message)
        else:
            warnings.append(_check_png(name, new, reference, digest))
    for name in sorted(set(have) - set(want)):
        errors.append(f"UNLISTED {name}: built but not in the manifest (run `make figures`)")
    for line in warnings:
        print(f"warning: {line}")
    if warnings:
        print(
            "warning: last-digit and rendering differences come from the CPU (BLAS kernel, numpy's "
            f"dispatched loops); {blas_note()}"
        )
    for line in errors:
        print(f"error:   {line}")
    matched = sum(have.get(n) == d for n, d in want.items())
    print(
        f"verify: {matched}/{len(want)} files identical, {len(warnings)} warning(s), {len(errors)} error(s)"
    )
    return 1 if errors else 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="command", required=True)
    w = sub.add_parser("write")
    w.add_argument("folder", type=Path)
    w.add_argument("--stems", nargs="*", default=None, help="list only these figures (and claims.csv)")
    v = sub.add_parser("verify")
    v.add_argument("new", type=Path)
    v.add_argument("--reference", type=Path, default=Path(__file__).resolve().parents[1] / "figures")
    v.add_argument("--stems", nargs="*", default=None, help="check only these figures")
    args = parser.parse_args(argv)
    if args.command == "write":
        print(f"wrote {write(args.folder, args.stems)} and {NUMBERS}")
        return 0
    return verify(args.new, args.reference, args.stems)


if __name__ == "__main__":
    raise SystemExit(main())
