"""Write ``<figures>/claims.csv``: every ``claims`` panel of the sidecars, re-checked (``make figures``).

Usage: ``python tools/collect_claims.py [figures]``.  The rows come from
``repro.experiments.claims.collect_claims``; a claim whose status disagrees with its tolerance
fails the build.
"""

from __future__ import annotations

import sys
from pathlib import Path

from repro.experiments.claims import collect_claims

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    folder = Path(argv[0]) if argv else ROOT / "figures"
    table = collect_claims(folder)
    out = folder / "claims.csv"
    table.to_csv(out, index=False, float_format="%.10g")
    print(f"wrote {out}: {len(table)} claim(s) from {table['stem'].nunique()} figure(s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
