"""``make book``: render the executed notebooks of build/notebooks/ into a static site in build/book/.

Nothing is executed here (myst-nb runs with ``nb_execution_mode = "off"``): the pages show what
``make figures`` computed.  The Sphinx sources are generated into ``build/book-src/``:

- ``index.md``: the two papers, then figures/README.md itself (included, not copied: the status
  table has one source), then the list of figure pages;
- one page per figure: the executed notebook (its markdown, code, printed claim numbers and
  figure), with a cell after its title holding the paper's figure number, the caption and "where
  we differ" from the figures/README.md row, the claims of the figure's sidecar (its ``claims``
  panel, as collected into figures/claims.csv), and a link to the notebook source (a download).

Usage: ``python docs/build.py [--notebooks build/notebooks] [--sidecars figures] [--out build/book]``.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat

from repro.experiments.claims import collect_claims

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
README = ROOT / "figures" / "README.md"
NOTEBOOKS = ROOT / "notebooks"


def figure_rows(readme: Path = README) -> dict[str, dict]:
    """{stem: {paper, figure, status, caption, differ}} from the tables of figures/README.md."""
    rows, paper = {}, ""
    for line in readme.read_text().splitlines():
        if line.startswith("## "):
            paper = line[3:].strip()
        if not line.startswith("| ") or "`" not in line:
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 5:
            continue
        for stem in re.findall(r"`([a-z0-9_]+)`", cells[1]):
            rows[stem] = {
                "paper": paper,
                "figure": cells[0],
                "status": cells[2],
                "caption": cells[3],
                "differ": cells[4],
            }
    return rows


def claims_by_stem(sidecars: Path) -> dict:
    """{stem: DataFrame} of the claims panels in ``sidecars/*.csv`` (empty when there are none)."""
    if not Path(sidecars).is_dir():
        return {}
    table = collect_claims(sidecars)
    return {stem: group.drop(columns="stem") for stem, group in table.groupby("stem")}


def markdown_table(frame) -> list[str]:
    def cell(value) -> str:
        text = f"{value:.4g}" if isinstance(value, float) else str(value)
        return text.replace("|", "\\|").replace("\n", " ")

    lines = ["| " + " | ".join(map(str, frame.columns)) + " |", "|" + " --- |" * len(frame.columns)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in frame.itertuples(index=False)]
    return lines


def header_cell(stem: str, row: dict | None, source_link: str, claims=None) -> nbformat.NotebookNode:
    lines = []
    if row:
        lines += [f"*{row['paper']}*, **{row['figure']}**", "", f"**Paper caption.** {row['caption']}", ""]
        if row["differ"]:
            lines += [f"**Where we differ.** {row['differ']}", ""]
    if claims is not None and len(claims):
        lines += [
            "**The claims we measure** (the sidecar's `claims` panel, also in `figures/claims.csv`):",
            "",
        ]
        lines += [*markdown_table(claims), ""]
    lines += [
        f"Notebook source: [`notebooks/{stem}.py`]({source_link}) (executed by `make figures`; shown as run)."
    ]
    return nbformat.v4.new_markdown_cell("\n".join(lines))


def write_sources(notebooks: Path, src: Path, sidecars: Path | None = None) -> list[str]:
    """Write the Sphinx source tree into ``src``; return the stems that have a page.

    ``sidecars``: the folder of the sidecar CSVs the notebooks wrote (their claims go on the pages).
    """
    if src.exists():
        shutil.rmtree(src)
    (src / "figures").mkdir(parents=True)
    shutil.copy(DOCS / "conf.py", src / "conf.py")
    shutil.copytree(DOCS / "_static", src / "_static")
    rows = figure_rows()
    claims = claims_by_stem(sidecars) if sidecars else {}
    stems = sorted(p.stem for p in Path(notebooks).glob("*.ipynb"))
    for stem in stems:
        nb = nbformat.read(Path(notebooks) / f"{stem}.ipynb", as_version=4)
        # relative to the page's source: MyST turns a link to a repository file into a download
        link = os.path.relpath(NOTEBOOKS / f"{stem}.py", src / "figures")
        titles = [
            i
            for i, c in enumerate(nb.cells)
            if c.cell_type == "markdown" and c.source.lstrip().startswith("# ")
        ]
        nb.cells.insert(
            titles[0] + 1 if titles else 0,
            header_cell(stem, rows.get(stem), Path(link).as_posix(), claims.get(stem)),
        )
        nbformat.write(nb, src / "figures" / f"{stem}.ipynb")
    readme = Path(os.path.relpath(README, src))
    missing = sorted(s for s, r in rows.items() if r["status"] == "reproduced" and s not in stems)
    index = (DOCS / "index.md").read_text()
    index = index.replace("{{README}}", readme.as_posix())
    index = index.replace("{{MISSING}}", ", ".join(f"`{s}`" for s in missing) or "none")
    index = index.replace("{{PAGES}}", "\n".join(f"figures/{s}" for s in stems))
    (src / "index.md").write_text(index)
    return stems


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--notebooks", type=Path, default=ROOT / "build" / "notebooks")
    parser.add_argument("--out", type=Path, default=ROOT / "build" / "book")
    parser.add_argument("--src", type=Path, default=ROOT / "build" / "book-src")
    parser.add_argument("--sidecars", type=Path, default=ROOT / "figures", help="where the sidecar CSVs are")
    args = parser.parse_args(argv)
    if not any(Path(args.notebooks).glob("*.ipynb")):
        print(f"no executed notebook in {args.notebooks}: run `make figures` first", file=sys.stderr)
        return 1
    stems = write_sources(args.notebooks, args.src.resolve(), args.sidecars)
    if args.out.exists():
        shutil.rmtree(args.out)
    cmd = [sys.executable, "-m", "sphinx", "-b", "html", "-q", "-E", str(args.src), str(args.out)]
    status = subprocess.call(cmd)
    if status == 0:
        print(f"book: {len(stems)} figure page(s) in {args.out}/index.html")
    return status


if __name__ == "__main__":
    raise SystemExit(main())
