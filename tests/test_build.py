"""The build tooling: per-figure make targets, the manifest check, run_notebooks' options, the book check."""

from __future__ import annotations

import json
import os
import posixpath
import shutil
import subprocess
import sys
import time
from pathlib import Path

import book_check
import manifest
import numpy as np
import pandas as pd
import pytest
import run_notebooks
from PIL import Image

from repro.experiments.claims import Claim, claims_frame

ROOT = Path(__file__).resolve().parents[1]
STEMS = run_notebooks.notebook_stems()


def _make(*args, **env):
    return subprocess.run(
        ["make", "--no-print-directory", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        # an outer `make test` exports its own flags (jobserver, level); this make is a fresh one
        env={k: v for k, v in {**os.environ, **env}.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")},
        timeout=60,
    )


@pytest.fixture
def fresh_outputs(tmp_path):
    """A figure folder whose outputs are all newer than every source: the no-change state."""
    figs, nbs = tmp_path / "figures", tmp_path / "notebooks"
    figs.mkdir()
    nbs.mkdir()
    future = time.time() + 3600
    # the setup stamp too: a .venv older than environment.toml is its own (separate) staleness
    stamp = tmp_path / "setup-stamp"
    stamp.write_text("")
    os.utime(stamp, (future, future))
    outputs = [figs / "claims.csv"]
    for stem in STEMS:
        outputs += [figs / f"{stem}.png", figs / f"{stem}.pdf", figs / f"{stem}.csv", nbs / f"{stem}.ipynb"]
    for path in outputs:
        path.write_text("x")
        os.utime(path, (future, future))
    return figs, nbs, stamp


@pytest.mark.skipif(shutil.which("make") is None, reason="needs GNU make")
def test_no_change_build_runs_nothing_and_is_fast(fresh_outputs):
    figs, nbs, stamp = fresh_outputs
    t0 = time.perf_counter()
    run = _make("-q", "figure-files", f"FIGDIR={figs}", f"NBDIR={nbs}", f"STAMP={stamp}")
    assert run.returncode == 0, f"make thinks something is stale:\n{run.stdout}{run.stderr}"
    assert time.perf_counter() - t0 < 5


@pytest.mark.skipif(shutil.which("make") is None, reason="needs GNU make")
def test_a_touched_notebook_rebuilds_only_its_figure(fresh_outputs):
    figs, nbs, stamp = fresh_outputs
    stem = STEMS[0]
    run = _make(
        "-n", "figure-files", f"FIGDIR={figs}", f"NBDIR={nbs}", f"STAMP={stamp}", f"-Wnotebooks/{stem}.py"
    )
    commands = [line for line in run.stdout.splitlines() if "run_notebooks.py" in line]
    assert len(commands) == 1 and commands[0].endswith(f" {stem}"), run.stdout


@pytest.mark.skipif(shutil.which("make") is None, reason="needs GNU make")
def test_a_library_change_rebuilds_every_figure(fresh_outputs):
    figs, nbs, stamp = fresh_outputs
    run = _make(
        "-n", "figure-files", f"FIGDIR={figs}", f"NBDIR={nbs}", f"STAMP={stamp}", "-Wsrc/repro/paths.py"
    )
    commands = [line for line in run.stdout.splitlines() if "run_notebooks.py" in line]
    assert sorted(c.rsplit(" ", 1)[-1] for c in commands) == STEMS


@pytest.mark.skipif(shutil.which("make") is None, reason="needs GNU make")
def test_one_figure_is_a_target(fresh_outputs):
    figs, nbs, stamp = fresh_outputs
    stem = STEMS[-1]
    (figs / f"{stem}.csv").unlink()  # e.g. a fresh clone: the PNG is committed, the sidecar is not
    run = _make("-n", f"{figs}/{stem}.png", f"FIGDIR={figs}", f"NBDIR={nbs}", f"STAMP={stamp}")
    commands = [line for line in run.stdout.splitlines() if "run_notebooks.py" in line]
    assert len(commands) == 1, run.stdout
    assert f"--output-dir {figs} --build-dir {nbs}" in commands[0] and commands[0].endswith(f" {stem}")
    assert not [line for line in run.stdout.splitlines() if line.startswith("rm ")], (
        "make must keep the sidecar"
    )


def _png(path: Path, value: int) -> None:
    pixels = np.full((8, 8, 3), 255, np.uint8)
    pixels[2, 3] = value
    Image.fromarray(pixels).save(path)


def _figures(folder: Path, number: float, pixel: int) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "demo_fig01_x.csv").write_text(f"t,value\n0,{number}\n")
    _png(folder / "demo_fig01_x.png", pixel)
    return folder


def test_manifest_round_trip(tmp_path, capsys):
    ref = _figures(tmp_path / "ref", 1.5, 0)
    manifest.write(ref)
    text = (ref / manifest.NAME).read_text()
    assert text.count("\n") == 2 and "demo_fig01_x.csv" in text and "demo_fig01_x.png" in text
    assert manifest.verify(_figures(tmp_path / "same", 1.5, 0), ref) == 0


def test_manifest_lists_only_current_figures(tmp_path):
    ref = _figures(tmp_path / "ref", 1.5, 0)
    (ref / "old_fig09_gone.csv").write_text("t\n0\n")
    (ref / "claims.csv").write_text("stem\n")
    manifest.write(ref, stems=["demo_fig01_x"])
    assert sorted(manifest.read(ref / manifest.NAME)) == [
        "claims.csv",
        "demo_fig01_x.csv",
        "demo_fig01_x.png",
    ]


def test_manifest_fails_on_numbers_and_warns_on_pixels(tmp_path, capsys):
    ref = _figures(tmp_path / "ref", 1.5, 0)
    manifest.write(ref)
    assert manifest.verify(_figures(tmp_path / "pixels", 1.5, 40), ref) == 0
    out = capsys.readouterr().out
    assert "warning" in out and "largest pixel difference 40/255" in out
    assert manifest.verify(_figures(tmp_path / "numbers", 1.6, 0), ref) == 1
    assert "DIFF" in capsys.readouterr().out
    # another CPU's BLAS kernel moves the 10th digit: the bytes differ, the numbers agree
    assert manifest.verify(_figures(tmp_path / "last_digit", 1.5000000001, 0), ref) == 0
    assert "numbers agree" in capsys.readouterr().out
    missing = _figures(tmp_path / "missing", 1.5, 0)
    (missing / "demo_fig01_x.csv").unlink()
    assert manifest.verify(missing, ref) == 1
    extra = _figures(tmp_path / "extra", 1.5, 0)
    (extra / "demo_fig02_y.csv").write_text("t\n0\n")
    assert manifest.verify(extra, ref) == 1


def test_fingerprint_sees_one_value_moved_in_a_long_column(tmp_path):
    values = np.linspace(0.0, 50.0, 20_000)
    (tmp_path / "a.csv").write_text("t,force\n" + "".join(f"{i},{v:.10g}\n" for i, v in enumerate(values)))
    values[12_345] *= 1.01
    (tmp_path / "b.csv").write_text("t,force\n" + "".join(f"{i},{v:.10g}\n" for i, v in enumerate(values)))
    agree, detail = manifest.compare(
        manifest.fingerprint(tmp_path / "a.csv"), manifest.fingerprint(tmp_path / "b.csv")
    )
    assert not agree and "force" in detail


def test_committed_manifest_is_consistent():
    """Parses; every sidecar it lists has its numbers; it lists no figure whose notebook is gone.
    (A new notebook is missing until the next full `make figures`; `make verify` reports it.)"""
    listed = manifest.read(ROOT / "figures" / manifest.NAME)
    numbers = json.loads((ROOT / "figures" / manifest.NUMBERS).read_text())
    assert {n for n in listed if n.endswith(".csv")} == set(numbers)
    stale = {Path(n).stem for n in listed} - set(STEMS) - {"claims"}
    assert not stale, f"MANIFEST.sha256 lists figures of no notebook: {sorted(stale)}"


def test_parameters_are_read_like_papermill():
    assert run_notebooks.parse_parameter("duration_s=30") == ("duration_s", 30)
    assert run_notebooks.parse_parameter("duration_s=30.5") == ("duration_s", 30.5)
    assert run_notebooks.parse_parameter("scheme=weighted") == ("scheme", "weighted")
    assert run_notebooks.parse_parameter("flag=true") == ("flag", True)
    with pytest.raises(ValueError, match="KEY=VALUE"):
        run_notebooks.parse_parameter("novalue")


def test_unknown_stem_lists_the_valid_ones():
    run = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "run_notebooks.py"), "no_such_notebook"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 2
    assert "no_such_notebook" in run.stderr and STEMS[0] in run.stderr


def test_the_kernel_log_stays_quiet(tmp_path, capfd):
    """The kernel's TCP warning and its shutdown interrupt never reach the build's stderr."""
    run_notebooks.execute("arbitration_fig03_fsm", tmp_path / "figures", tmp_path / "notebooks", quick=True)
    err = capfd.readouterr().err
    assert "IPKernelApp" not in err and "KeyboardInterrupt" not in err, err


@pytest.mark.skipif(book_check.browser() is None, reason="needs Chromium (apt-get install -y chromium)")
def test_book_check_sees_a_broken_image(tmp_path):
    shutil.copy(ROOT / "docs" / "_static" / "book_check.js", tmp_path)
    _png(tmp_path / "good.png", 0)
    page = '<html><head><script src="book_check.js"></script></head><body><img src="{}"></body></html>'
    (tmp_path / "good.html").write_text(page.format("good.png"))
    (tmp_path / "bad.html").write_text(page.format("missing.png"))
    chrome = book_check.browser()
    assert book_check.check_page(chrome, tmp_path / "good.html") == []
    assert "broken image" in book_check.check_page(chrome, tmp_path / "bad.html")[0]


@pytest.mark.skipif(shutil.which("make") is None, reason="needs GNU make")
def test_make_list_prints_every_stem():
    assert _make("list").stdout.split() == STEMS


def _docs_build():
    import importlib.util

    spec = importlib.util.spec_from_file_location("docs_build", ROOT / "docs" / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_book_reads_every_figure_row_from_the_one_status_table():
    rows = _docs_build().figure_rows()
    for stem in STEMS:
        assert stem in rows and rows[stem]["caption"], f"{stem}: no caption row in figures/README.md"


def test_book_page_header_carries_caption_claims_and_source(tmp_path):
    build = _docs_build()
    claims = claims_frame(
        [
            Claim(
                "arbitration",
                "Fig. 10",
                "RMS force error (N)",
                "< 5",
                0.92,
                "<= 5",
                "measured",
                "could fail: the force may drift",
                "paper: 'a constant force'",
            )
        ]
    )
    claims.insert(0, "panel", "claims")
    pd.concat([pd.DataFrame({"panel": ["control"], "t_s": [0.0]}), claims]).to_csv(
        tmp_path / "demo.csv", index=False
    )
    found = build.claims_by_stem(tmp_path)
    row = {"paper": "Paper 2", "figure": "Fig. 10", "caption": "A caption.", "differ": "We differ."}
    text = build.header_cell("demo", row, "../notebooks/demo.py", found["demo"]).source
    for needed in ("A caption.", "We differ.", "RMS force error (N)", "| 0.92 |", "(../notebooks/demo.py)"):
        assert needed in text, f"{needed!r} missing from the page header"
    assert build.claims_by_stem(tmp_path / "absent") == {}


def test_book_pages_come_in_reading_order_derived_from_the_stems():
    build = _docs_build()
    stems = [
        "arbitration_explore_fsm_and_fatigue",
        "arbitration_app09_manipulability_calibration",
        "arbitration_fig02_network",  # a stem that does not exist yet finds its place
        "fatigue_learning_app04_real_recordings",
        "arbitration_app01_manipulability_long",
        "fatigue_learning_fig10_pen_path",
        "fatigue_learning_explore_onset_and_weights",
        "arbitration_fig11_high_manipulability",
        "fatigue_learning_fig02_instantaneous_frequency",
        "arbitration_fig01_task",
        "fatigue_learning_app01_demonstrations",
    ]
    assert sorted(stems, key=build.page_key) == [
        "fatigue_learning_fig02_instantaneous_frequency",
        "fatigue_learning_fig10_pen_path",
        "fatigue_learning_app01_demonstrations",
        "fatigue_learning_app04_real_recordings",
        "arbitration_fig01_task",
        "arbitration_fig02_network",
        "arbitration_fig11_high_manipulability",
        "arbitration_app01_manipulability_long",
        "arbitration_app09_manipulability_calibration",
        "fatigue_learning_explore_onset_and_weights",
        "arbitration_explore_fsm_and_fatigue",
    ]
    pages = [page for page, _, _ in build.sections(stems)]
    assert pages == ["paper1", "paper2", "explorers"]
    paper2 = dict(build.sections(stems)[1][2])
    assert (
        list(paper2) == ["Figures", "Appendix figures"]
        and paper2["Figures"][1] == "arbitration_fig02_network"
    )


def _marks(order, gallery=None, top="300"):
    """Fake per-page marks of a book whose pages link to each other in ``order``."""
    pages = ["index.html", *[f"figures/{s}.html" for s in order]]
    marks = {p: {"next": "", "first-image-top": top} for p in pages}
    for here, there in zip(pages, pages[1:]):
        marks[here]["next"] = posixpath.relpath(there, posixpath.dirname(here) or ".")
    marks["index.html"]["gallery"] = str(len(order) if gallery is None else gallery)
    for name, package in book_check.public_modules().items():
        marks[f"api/{name}.html"] = {"api-entries": "0" if package else "3"}
    return marks


def test_book_check_sees_order_gallery_top_figure_and_api():
    order = [
        "fatigue_learning_fig01_subbands",
        "fatigue_learning_app01_demonstrations",
        "arbitration_fig01_task",
    ]
    assert book_check.check_book(_marks(order)) == []
    swapped = book_check.check_book(_marks([order[1], order[0], order[2]]))
    assert len(swapped) == 1 and "reading order" in swapped[0]
    assert "gallery shows 2" in book_check.check_book(_marks(order, gallery=2))[0]
    assert "not at the top" in book_check.check_book(_marks(order, top="2400"))[0]
    marks = _marks(order)
    del marks["api/repro.runner.html"]
    marks["api/repro.align.html"]["api-entries"] = "0"
    assert sorted(book_check.check_book(marks)) == [
        "API reference: api/repro.align.html documents nothing",
        "API reference: no page for repro.runner",
    ]


@pytest.mark.skipif(book_check.browser() is None, reason="needs Chromium (apt-get install -y chromium)")
def test_book_check_sees_a_clipped_table(tmp_path):
    shutil.copy(ROOT / "docs" / "_static" / "book_check.js", tmp_path)
    row = "<tr>" + "<td>a_rather_long_unbreakable_cell_value_here</td>" * 12 + "</tr>"
    page = (
        '<html><head><script src="book_check.js"></script></head><body><article style="width: 600px">'
        '<div style="overflow-x: {}"><table>{}</table></div></article></body></html>'
    )
    (tmp_path / "clipped.html").write_text(page.format("visible", row))
    (tmp_path / "scrolls.html").write_text(page.format("auto", row))
    chrome = book_check.browser()
    assert "cut off" in book_check.check_page(chrome, tmp_path / "clipped.html")[0]
    assert book_check.check_page(chrome, tmp_path / "scrolls.html") == []
