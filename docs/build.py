"""``make book``: render the executed notebooks of build/notebooks/ into a static site in build/book/.

Nothing is executed here (myst-nb runs with ``nb_execution_mode = "off"``): the pages show what
``make figures`` computed.  The Sphinx sources are generated into ``build/book-src/``:

- ``index.md``: the two papers and a gallery of every figure's thumbnail, linked to its page;
- one section page per paper and one for the explorers, each with its figure pages in reading order
  (:func:`page_key`: paper 1's Figs., its extra figures, paper 2's Figs., its App. Figs., the
  explorers; derived from the stems ``<paper>_fig<NN>_*``, ``<paper>_app<NN>_*``,
  ``<paper>_explore_*``, so a new notebook finds its place without a list to edit);
- one page per figure: the figure itself at the top, then the paper's figure number, caption and
  "where we differ" from the figures/README.md row, the claims of the figure's sidecar (its
  ``claims`` panel, as collected into figures/claims.csv), a link to the notebook source, and the
  executed notebook (its markdown, code, printed numbers and figure);
- ``claims.md`` (every claim in one table), ``status.md`` (figures/README.md itself, included, not
  copied), ``api.md`` (the library's reference, generated from its docstrings by autosummary and
  numpydoc), and the hand-written pages of docs/ (building the figures, the command line).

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


def header_cell(
    stem: str, row: dict | None, source_link: str, claims=None, image: str | None = None
) -> nbformat.NotebookNode:
    lines = [f"![{stem}]({image})", ""] if image else []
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


#: The papers in reading order: stem prefix -> (section page, title, what its appendix is called)
PAPERS = {
    "fatigue_learning": ("paper1", "Paper 1: robot learning", "Extra figures"),
    "arbitration": ("paper2", "Paper 2: arbitration", "Appendix figures"),
}
STEM = re.compile(
    r"(?P<paper>[a-z]+(?:_[a-z]+)*?)_(?:(?P<kind>fig|app)(?P<number>\d+)|(?P<explore>explore))_"
)
KINDS = ("fig", "app")


def page_key(stem: str) -> tuple:
    """Where a figure page goes: paper 1's Figs. by number, its extras (``app``), paper 2's Figs.,
    its App. Figs., then the explorers (``explore``), then any other stem, by name."""
    m = STEM.match(stem)
    papers = list(PAPERS)
    if not m or m["paper"] not in PAPERS:
        return (len(papers) + 1, 0, 0, stem)
    if m["explore"]:
        return (len(papers), papers.index(m["paper"]), 0, stem)
    return (papers.index(m["paper"]), KINDS.index(m["kind"]), int(m["number"]), stem)


def sections(stems) -> list[tuple[str, str, list[tuple[str, list[str]]]]]:
    """[(page, title, [(caption, stems)])] in reading order: a page per paper, then the explorers."""
    out = {page: (title, {}) for page, title, _ in PAPERS.values()}
    out["explorers"] = ("Explorers", {})
    for stem in sorted(stems, key=page_key):
        m = STEM.match(stem)
        if m and m["paper"] in PAPERS and not m["explore"]:
            page, _, extra = PAPERS[m["paper"]]
            caption = "Figures" if m["kind"] == "fig" else extra
        else:
            page, caption = "explorers", "Explorer notebooks" if m and m["explore"] else "Other notebooks"
        out[page][1].setdefault(caption, []).append(stem)
    return [(page, title, list(groups.items())) for page, (title, groups) in out.items() if groups]


def _thumbnail(png: Path, out: Path, width: int = 360) -> None:
    from PIL import Image  # noqa: PLC0415 (pillow comes with matplotlib)

    with Image.open(png) as image:
        image.thumbnail((width, width * 4))
        image.convert("RGB").save(out, optimize=True)


def gallery(sections_, rows: dict, figures: Path, static: Path) -> list[str]:
    """The landing page's gallery: a thumbnail per figure with a PNG, linked to its page."""
    (static / "gallery").mkdir(parents=True, exist_ok=True)
    lines = []
    for _, title, groups in sections_:
        lines += [f"### {title}", "", '<div class="gallery">']
        for caption, stems in groups:
            for stem in stems:
                png = figures / f"{stem}.png"
                if not png.is_file():
                    continue
                _thumbnail(png, static / "gallery" / f"{stem}.png")
                label = rows.get(stem, {}).get("figure", "") or caption
                topic = STEM.sub("", stem).replace("_", " ")
                lines.append(
                    f'<a class="gallery-item" href="figures/{stem}.html">'
                    f'<img src="_static/gallery/{stem}.png" alt="{stem}">'
                    f"<span><b>{label}</b> {topic}</span></a>"
                )
        lines += ["</div>", ""]
    return lines


#: What each section page says above its list of figures.
INTROS = {
    "paper1": "N. Wang, Y. Xu, H. Ma, X. Liu, *Exploration of Muscle Fatigue Effects in Bioinspired "
    "Robot Learning from sEMG Signals*: MYO sEMG, AIE/AIF, onset of fatigue, DTW, DMP and a "
    "fatigue-weighted GMM/GMR on a simulated Baxter.",
    "paper2": "*Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration of "
    "Physical Human-Robot Collaboration*: an FSM on EMG fatigue and arm manipulability sharing a 50 N "
    "pressing task with a simulated KUKA iiwa.",
    "explorers": "Notebooks to move the knobs of both papers' models in JupyterLab (`make lab`); "
    "here, as `make figures` ran them, without widgets.",
}


def section_page(title: str, groups, intro: str = "") -> str:
    lines = [f"# {title}", ""] + ([intro, ""] if intro else [])
    for caption, stems in groups:
        lines += ["```{toctree}", f":caption: {caption}", ":maxdepth: 1", ""]
        lines += [f"figures/{s}" for s in stems] + ["```", ""]
    return "\n".join(lines)


def claims_page(sidecars: Path | None) -> str:
    """Every claim of every figure in one table (figures/claims.csv, or collected from the sidecars)."""
    import pandas as pd  # noqa: PLC0415

    lines = [
        "# Claims",
        "",
        "Each row is one statement of a paper and the number we measure for it, collected from the",
        "figures' sidecars into `figures/claims.csv` by `make figures`.  `kind` says whether the check",
        "could have failed (`measured`) or holds by construction (`consistency`).",
        "",
    ]
    csv = Path(sidecars) / "claims.csv" if sidecars else None
    if csv is not None and csv.is_file():
        table = pd.read_csv(csv)
    else:
        table = collect_claims(sidecars) if sidecars and Path(sidecars).is_dir() else None
    if table is None or not len(table):
        return "\n".join(lines + ["No claims were found: run `make figures` first."])
    table = table.sort_values("stem", key=lambda col: col.map(page_key), kind="stable")
    table["stem"] = [f"[{s}](figures/{s}.ipynb)" for s in table["stem"]]
    return "\n".join(lines + markdown_table(table))


def _after_title(cells: list, header) -> list:
    """The cells with ``header`` right below the page title (the first ``# `` line), so the figure
    comes before the notebook's own introduction."""
    for i, cell in enumerate(cells):
        if cell.cell_type == "markdown" and cell.source.lstrip().startswith("# "):
            title, _, rest = cell.source.lstrip().partition("\n")
            below = [nbformat.v4.new_markdown_cell(rest)] if rest.strip() else []
            return [*cells[:i], nbformat.v4.new_markdown_cell(title), header, *below, *cells[i + 1 :]]
    return [header, *cells]


def write_sources(notebooks: Path, src: Path, sidecars: Path | None = None) -> list[str]:
    """Write the Sphinx source tree into ``src``; return the stems that have a page, in reading order.

    ``sidecars``: the folder of the sidecar CSVs and PNGs the notebooks wrote (their claims go on the
    pages, their PNGs at the top of the pages and in the gallery).
    """
    if src.exists():
        shutil.rmtree(src)
    (src / "figures").mkdir(parents=True)
    shutil.copy(DOCS / "conf.py", src / "conf.py")
    shutil.copytree(DOCS / "_static", src / "_static")
    shutil.copytree(DOCS / "_templates", src / "_templates")
    for page in DOCS.glob("*.md"):
        if page.name != "index.md":
            shutil.copy(page, src / page.name)
    rows = figure_rows()
    claims = claims_by_stem(sidecars) if sidecars else {}
    figures = Path(sidecars) if sidecars else ROOT / "figures"
    stems = sorted((p.stem for p in Path(notebooks).glob("*.ipynb")), key=page_key)
    for stem in stems:
        nb = nbformat.read(Path(notebooks) / f"{stem}.ipynb", as_version=4)
        # relative to the page's source: MyST turns a link to a repository file into a download
        link = os.path.relpath(NOTEBOOKS / f"{stem}.py", src / "figures")
        image = None
        if (figures / f"{stem}.png").is_file():
            shutil.copy(figures / f"{stem}.png", src / "figures" / f"{stem}.png")
            image = f"{stem}.png"
        header = header_cell(stem, rows.get(stem), Path(link).as_posix(), claims.get(stem), image)
        nb.cells = _after_title(nb.cells, header)
        nbformat.write(nb, src / "figures" / f"{stem}.ipynb")
    readme = Path(os.path.relpath(README, src))
    (src / "status.md").write_text(
        f"# Figure status\n\n```{{include}} {readme.as_posix()}\n:heading-offset: 1\n```\n"
    )
    (src / "claims.md").write_text(claims_page(sidecars))
    parts = sections(stems)
    for page, title, groups in parts:
        (src / f"{page}.md").write_text(section_page(title, groups, INTROS.get(page, "")))
    missing = sorted(s for s, r in rows.items() if r["status"] == "reproduced" and s not in stems)
    index = (DOCS / "index.md").read_text()
    index = index.replace("{{MISSING}}", ", ".join(f"`{s}`" for s in missing) or "none")
    index = index.replace("{{GALLERY}}", "\n".join(gallery(parts, rows, figures, src / "_static")))
    index = index.replace("{{SECTIONS}}", "\n".join(page for page, _, _ in parts))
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
        print(f"book: {len(stems)} figure page(s), the claims and the API reference in {args.out}/index.html")
    return status


if __name__ == "__main__":
    raise SystemExit(main())
