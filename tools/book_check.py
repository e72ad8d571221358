"""``make book-check``: open every page of build/book/ in headless Chromium and fail on a bad page.

A page fails when Chromium cannot load it, when an image on it did not decode, when it shows an
error output of a notebook cell (a traceback), or when a table runs off the page without a scroll
bar.  The book as a whole fails when the landing page's gallery lacks a figure page's thumbnail,
when the pages do not come in reading order (following each page's "next" link from the landing
page: paper 1's Figs., its extras, paper 2's Figs., its App. Figs., the explorers, as
``docs/build.py``'s ``page_key`` derives it from the stems), when a figure page's figure is not at
its top (within the first screen), or when the API reference lacks a page for a public module of
``src/repro`` or a module's page documents nothing.  The checks run in the browser itself: the
book's ``_static/book_check.js`` (see docs/conf.py) records what it finds on ``<body>`` after the
load event, and we read Chromium's DOM dump.  Saves a screenshot of the landing page to
``build/book/screenshot.png``.

Needs Debian's ``chromium`` (``apt-get install -y chromium``, as root).
Usage: ``python tools/book_check.py [build/book]``; exit 0 all pages fine, 1 a page failed,
2 Chromium or the book is missing.
"""

from __future__ import annotations

import importlib.util
import posixpath
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BROWSERS = ("chromium", "chromium-browser", "google-chrome", "chrome")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--hide-scrollbars"]
SKIP = {"genindex.html", "search.html", "py-modindex.html"}
WINDOW = (1280, 1000)
#: the first image of a figure page must start within the first screen (px from the top)
TOP_PX = WINDOW[1]


def browser() -> str | None:
    return next((path for name in BROWSERS if (path := shutil.which(name))), None)


def read_page(chrome: str, page: Path) -> tuple[dict, list[str]]:
    """(the ``data-*`` marks book_check.js left on ``<body>``, problems found on the page)."""
    cmd = [
        chrome,
        *FLAGS,
        f"--window-size={WINDOW[0]},{WINDOW[1]}",
        "--virtual-time-budget=10000",
        "--dump-dom",
        page.resolve().as_uri(),
    ]
    try:
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return {}, ["did not load within 120 s"]
    dom = run.stdout
    if run.returncode != 0 or "<body" not in dom:
        return {}, [f"did not load (exit {run.returncode}): {run.stderr.strip()[-300:]}"]
    body = re.search(r"<body[^>]*>", dom).group(0)
    marks = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', body))
    if "book-check" not in marks:
        return marks, ["the load event never came (no data-book-check marker on <body>)"]
    problems = []
    if marks.get("broken-images", "").strip():
        problems.append(f"broken image(s): {marks['broken-images']}")
    if int(marks.get("error-outputs") or 0):
        problems.append(f"{marks['error-outputs']} error output(s) in its cells")
    if int(marks.get("clipped-tables") or 0):
        problems.append(f"{marks['clipped-tables']} table(s) cut off at the page's edge, no scroll bar")
    if marks["book-check"] != "ok" and not problems:
        problems.append(f"check said {marks['book-check']!r}")
    return marks, problems


def check_page(chrome: str, page: Path) -> list[str]:
    """Problems found by the browser on one page (empty: fine)."""
    return read_page(chrome, page)[1]


def _page_key():
    spec = importlib.util.spec_from_file_location("docs_build", ROOT / "docs" / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.page_key


def reading_order(marks: dict) -> list[str]:
    """The pages met following each page's "next" link from the landing page (book-relative)."""
    order, page = [], "index.html"
    while page in marks and page not in order:
        order.append(page)
        nxt = marks[page].get("next", "").split("#")[0]
        if not nxt:
            break
        page = posixpath.normpath(posixpath.join(posixpath.dirname(page), nxt))
    return order


def public_modules(src: Path = ROOT / "src" / "repro") -> dict[str, bool]:
    """The library's public modules and packages (no ``_private`` part): dotted name -> is a package."""
    names = {}
    for path in sorted(src.rglob("*.py")):
        parts = path.relative_to(src.parent).with_suffix("").parts
        package = parts[-1] == "__init__"
        parts = parts[:-1] if package else parts
        if not any(p.startswith("_") for p in parts):
            names[".".join(parts)] = package
    return names


def check_book(marks: dict) -> list[str]:
    """Problems of the book as a whole: gallery, reading order, figures on top, API reference."""
    problems = []
    figures = sorted(p for p in marks if p.startswith("figures/"))
    gallery = int(marks.get("index.html", {}).get("gallery") or 0)
    if gallery != len(figures):
        problems.append(f"the gallery shows {gallery} thumbnail(s) for {len(figures)} figure page(s)")
    key = _page_key()
    expected = sorted(figures, key=lambda p: key(Path(p).stem))
    met = [p for p in reading_order(marks) if p.startswith("figures/")]
    if met != expected:
        first = next(
            (i for i, (a, b) in enumerate(zip(met, expected)) if a != b), min(len(met), len(expected))
        )
        problems.append(
            f"pages out of reading order from position {first + 1}: met {met[first : first + 3]},"
            f" expected {expected[first : first + 3]} ({len(met)} of {len(expected)} met)"
        )
    for page in figures:
        top = marks[page].get("first-image-top", "")
        if not top or int(top) > TOP_PX:
            problems.append(f"{page}: its figure is not at the top (first image at {top or 'none'} px)")
    for name, package in public_modules().items():
        page = f"api/{name}.html"
        if page not in marks:
            problems.append(f"API reference: no page for {name}")
        elif not package and not int(marks[page].get("api-entries") or 0):
            problems.append(f"API reference: {page} documents nothing")
    return problems


def screenshot(chrome: str, page: Path, out: Path) -> bool:
    cmd = [
        chrome,
        *FLAGS,
        "--window-size=1280,1600",
        f"--screenshot={out.resolve()}",
        page.resolve().as_uri(),
    ]
    subprocess.run(cmd, capture_output=True, timeout=120)
    return out.is_file() and out.stat().st_size > 0


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    book = Path(argv[0]) if argv else ROOT / "build" / "book"
    chrome = browser()
    if chrome is None:
        print(
            "book-check needs Chromium: install it with `apt-get install -y chromium` (Debian, as root)",
            file=sys.stderr,
        )
        return 2
    if not (book / "index.html").is_file():
        print(f"no book in {book}: run `make figures` and `make book` first", file=sys.stderr)
        return 2
    pages = sorted(p for p in book.rglob("*.html") if p.name not in SKIP and "_static" not in p.parts)
    failed, marks = 0, {}
    for page in pages:
        found, problems = read_page(chrome, page)
        marks[page.relative_to(book).as_posix()] = found
        failed += bool(problems)
        print(
            f"{'FAIL' if problems else 'ok  '}  {page.relative_to(book)}"
            + (f": {'; '.join(problems)}" if problems else "")
        )
    whole = check_book(marks)
    for problem in whole:
        print(f"FAIL  book: {problem}")
    print(
        f"book: gallery of {marks.get('index.html', {}).get('gallery', 0)} thumbnails,"
        f" {sum(p.startswith('figures/') for p in marks)} figure pages,"
        f" {sum(p.startswith('api/') for p in marks)} API pages"
    )
    shot = book / "screenshot.png"
    if not screenshot(chrome, book / "index.html", shot):
        print(f"FAIL  could not save {shot}")
        failed += 1
    print(f"pages of {book} checked; landing page screenshot in {shot}")
    failed += bool(whole)  # the book's own checks (gallery, order, figures on top, API) count as one
    print(f"book-check: {len(pages) + 2 - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
