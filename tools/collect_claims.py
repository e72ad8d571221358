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


START, END = "<!-- claims:start -->", "<!-- claims:end -->"


def claims_markdown(table) -> str:
    """The claims table as markdown rows (the section of figures/README.md between the markers)."""
    lines = [
        "| figure | claim | paper | ours | tolerance | kind | status | why | source |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for row in table.itertuples():
        paper = "1" if row.paper == "fatigue_learning" else "2"
        cells = [
            f"P{paper} {row.figure}",
            row.claim,
            str(row.paper_value),
            f"{float(row.ours):.4g}",
            row.tolerance,
            row.kind,
            f"**{row.status}**" if row.status == "fails" else row.status,
            row.because,
            row.tolerance_from,
        ]
        lines.append("| " + " | ".join(c.replace("|", "\\|").replace("`", "'") for c in cells) + " |")
    return "\n".join(lines)


def write_readme_section(readme: Path, table) -> bool:
    """Replace the text between the claims markers of ``readme``; False if it has no markers."""
    from repro.experiments.findings import replace_section

    return replace_section(readme, START, END, claims_markdown(table))


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    folder = Path(argv[0]) if argv else ROOT / "figures"
    table = collect_claims(folder)
    out = folder / "claims.csv"
    table.to_csv(out, index=False, float_format="%.10g")
    print(f"wrote {out}: {len(table)} claim(s) from {table['stem'].nunique()} figure(s)")
    if folder.resolve() == (ROOT / "figures").resolve() and write_readme_section(folder / "README.md", table):
        print(f"updated the claims section of {folder / 'README.md'}")
    if folder.resolve() == (ROOT / "figures").resolve():
        from repro.experiments.findings import write_findings

        if write_findings(ROOT / "README.md", table):
            print("updated the findings section of README.md")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
