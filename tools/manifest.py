"""The figures' manifest: SHA-256 of every sidecar CSV (the numbers) and PNG (the picture).

Usage:
    python tools/manifest.py write figures                     # write figures/MANIFEST.sha256
    python tools/manifest.py verify NEW_DIR [--reference figures]

The manifest is in ``sha256sum`` format (``sha256sum -c MANIFEST.sha256`` works in figures/ after
``make figures``).  It is committed; the CSVs it lists are not (they are rebuilt), so the manifest
is how a fresh clone knows what the numbers must be.  ``verify`` compares a fresh build with it: a
sidecar that differs, is missing or is not listed fails; a PNG that differs only warns, with the
largest pixel difference against the committed PNG (the numbers decide, the rendering may vary).
"""

from __future__ import annotations

import argparse
import hashlib
from pathlib import Path

NAME = "MANIFEST.sha256"
KINDS = ("*.csv", "*.png")


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def entries(folder: Path) -> dict[str, str]:
    """{file name: SHA-256} of every CSV and PNG in ``folder``."""
    files = sorted(p for kind in KINDS for p in Path(folder).glob(kind))
    return {p.name: sha256(p) for p in files}


def write(folder: Path) -> Path:
    found = entries(folder)
    if not any(n.endswith(".csv") for n in found):
        raise SystemExit(f"{folder} holds no sidecar CSV: run `make figures` first")
    path = Path(folder) / NAME
    path.write_text("".join(f"{digest}  {name}\n" for name, digest in sorted(found.items())))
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


def verify(new: Path, reference: Path) -> int:
    """0 if every listed sidecar matches; 1 if a sidecar differs, is missing or is unlisted."""
    want = read(Path(reference) / NAME)
    have = entries(new)
    errors, warnings = [], []
    for name, digest in sorted(want.items()):
        if name not in have:
            errors.append(f"MISSING  {name}: listed in the manifest, not built")
        elif have[name] != digest and name.endswith(".csv"):
            errors.append(f"DIFF     {name}: the numbers differ from the manifest")
        elif have[name] != digest:
            ref = Path(reference) / name
            if ref.is_file() and sha256(ref) == digest:
                detail = pixel_difference(ref, Path(new) / name)
            else:
                detail = f"no committed copy of {name} matching the manifest to compare pixels with"
            warnings.append(f"PNG      {name}: bytes differ ({detail})")
    for name in sorted(set(have) - set(want)):
        errors.append(f"UNLISTED {name}: built but not in the manifest (run `make figures`)")
    for line in warnings:
        print(f"warning: {line}")
    for line in errors:
        print(f"error:   {line}")
    matched = sum(have.get(n) == d for n, d in want.items())
    print(
        f"verify: {matched}/{len(want)} files match, {len(warnings)} PNG warning(s), {len(errors)} error(s)"
    )
    return 1 if errors else 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="command", required=True)
    w = sub.add_parser("write")
    w.add_argument("folder", type=Path)
    v = sub.add_parser("verify")
    v.add_argument("new", type=Path)
    v.add_argument("--reference", type=Path, default=Path(__file__).resolve().parents[1] / "figures")
    args = parser.parse_args(argv)
    if args.command == "write":
        print(f"wrote {write(args.folder)}")
        return 0
    return verify(args.new, args.reference)


if __name__ == "__main__":
    raise SystemExit(main())
