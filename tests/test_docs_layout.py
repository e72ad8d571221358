"""docs/developing.md's layout names the experiments' public modules as they are, and a private one
only with its underscore, so a reader looking for one finds it."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXPERIMENTS = ROOT / "src" / "repro" / "experiments"
PACKAGES = sorted(p.name for p in EXPERIMENTS.iterdir() if (p / "__init__.py").exists())


def _descriptions() -> dict[str, str]:
    """``{package: the text in the parentheses after "package/"}`` in the experiments' entry of the
    layout block."""
    layout = (ROOT / "docs" / "developing.md").read_text().split("```")[1]
    entry = layout.split("\n  experiments/", 1)[1].split("\n  plotting/", 1)[0]
    return dict(re.findall(r"(\w+)/ \(([^()]*)\)", " ".join(entry.split())))


def _modules(package: str) -> set[str]:
    return {p.stem for p in (EXPERIMENTS / package).glob("*.py") if p.stem != "__init__"}


def test_every_experiments_package_is_in_the_layout():
    assert set(_descriptions()) == set(PACKAGES)


@pytest.mark.parametrize("package", PACKAGES)
def test_the_layout_names_each_module_as_it_is(package):
    text, modules = _descriptions()[package], _modules(package)
    public = {m for m in modules if not m.startswith("_")}  # private ones may go unnamed
    missing = sorted(m for m in public if not re.search(rf"(?<![\w.]){m}\b", text))
    assert not missing, f"docs/developing.md: experiments/{package}/ does not name {missing}"
    # a one-word item of the list names a module of the package, exactly (private: with its _)
    items = [re.sub(r"^(and|private) ", "", i.rsplit(":", 1)[-1].strip()) for i in re.split(r"[,;]", text)]
    words = [i for i in items if re.fullmatch(r"_?[a-z]\w*", i)]
    stale = sorted(set(words) - modules)
    assert not stale, (
        f"docs/developing.md: experiments/{package}/ has no module {stale} (it holds {sorted(modules)})"
    )
