"""``make book-check``: open every page of build/book/ in headless Chromium and fail on a bad page.

A page fails when Chromium cannot load it, when an image on it did not decode, or when it shows an
error output of a notebook cell (a traceback).  The check runs in the browser itself: the book's
``_static/book_check.js`` (see docs/conf.py) records what it finds on ``<body>`` after the load
event, and we read Chromium's DOM dump.  Saves a screenshot of the landing page to
``build/book/screenshot.png``.

Needs Debian's ``chromium`` (``apt-get install -y chromium``, as root).
Usage: ``python tools/book_check.py [build/book]``; exit 0 all pages fine, 1 a page failed,
2 Chromium or the book is missing.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BROWSERS = ("chromium", "chromium-browser", "google-chrome", "chrome")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--hide-scrollbars"]
SKIP = {"genindex.html", "search.html", "py-modindex.html"}


def browser() -> str | None:
    return next((path for name in BROWSERS if (path := shutil.which(name))), None)


def check_page(chrome: str, page: Path) -> list[str]:
    """Problems found by the browser on one page (empty: fine)."""
    cmd = [chrome, *FLAGS, "--virtual-time-budget=10000", "--dump-dom", page.resolve().as_uri()]
    try:
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return ["did not load within 120 s"]
    dom = run.stdout
    if run.returncode != 0 or "<body" not in dom:
        return [f"did not load (exit {run.returncode}): {run.stderr.strip()[-300:]}"]
    body = re.search(r"<body[^>]*>", dom).group(0)
    status = re.search(r'data-book-check="([^"]*)"', body)
    if not status:
        return ["the load event never came (no data-book-check marker on <body>)"]
    problems = []
    broken = re.search(r'data-broken-images="([^"]*)"', body)
    if broken and broken.group(1).strip():
        problems.append(f"broken image(s): {broken.group(1)}")
    errors = re.search(r'data-error-outputs="(\d+)"', body)
    if errors and int(errors.group(1)):
        problems.append(f"{errors.group(1)} error output(s) in its cells")
    if status.group(1) != "ok" and not problems:
        problems.append(f"check said {status.group(1)!r}")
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
    failed = 0
    for page in pages:
        problems = check_page(chrome, page)
        failed += bool(problems)
        print(
            f"{'FAIL' if problems else 'ok  '}  {page.relative_to(book)}"
            + (f": {'; '.join(problems)}" if problems else "")
        )
    shot = book / "screenshot.png"
    if not screenshot(chrome, book / "index.html", shot):
        print(f"FAIL  could not save {shot}")
        failed += 1
    print(f"pages of {book} checked; landing page screenshot in {shot}")
    print(f"book-check: {len(pages) + 1 - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
