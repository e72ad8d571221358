"""Read environment.toml (the pinned reproduction environment) and turn it into pip inputs.

Usage (run with any Python >= 3.11; only the standard library is used):

    python tools/env.py check-python            # exit 1 unless this interpreter matches [environment].python
    python tools/env.py requirements GROUP...   # pinned requirement lines of the groups, one per line
    python tools/env.py constraints             # pinned transitive dependencies, one per line
    python tools/env.py kernel                  # the Jupyter kernel name
    python tools/env.py sync-pyproject          # rewrite pyproject.toml's dependency lists from it
    python tools/env.py check-pyproject         # exit 1 if pyproject.toml has drifted from it
"""

from __future__ import annotations

import re
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ENV_FILE = ROOT / "environment.toml"
PYPROJECT = ROOT / "pyproject.toml"
GROUPS = ("runtime", "test", "bench", "interactive", "docs")
_BEGIN = "# BEGIN generated from environment.toml (python tools/env.py sync-pyproject)"
_END = "# END generated from environment.toml"
_VERSION = re.compile(r"^[0-9][0-9A-Za-z.+!-]*$")


def load(path: Path = ENV_FILE) -> dict:
    """Parse and validate environment.toml; return {'python', 'kernel', 'packages', 'constraints'}."""
    with open(path, "rb") as fh:
        raw = tomllib.load(fh)
    env = raw.get("environment", {})
    python = env.get("python")
    if not isinstance(python, str) or not re.fullmatch(r"3\.\d+", python):
        raise ValueError(f"{path}: [environment].python must be 'major.minor', got {python!r}")
    packages = raw.get("packages", {})
    unknown = set(packages) - set(GROUPS)
    if unknown:
        raise ValueError(f"{path}: unknown package groups {sorted(unknown)}; allowed {GROUPS}")
    for group in GROUPS[:3]:
        if group not in packages:
            raise ValueError(f"{path}: missing [packages.{group}]")
    for group in GROUPS[3:]:  # groups with a target of their own may be absent
        packages.setdefault(group, {})
    constraints = raw.get("constraints", {})
    for table_name, table in [
        *((f"packages.{g}", packages[g]) for g in GROUPS),
        ("constraints", constraints),
    ]:
        for name, version in table.items():
            if not isinstance(version, str) or not _VERSION.match(version):
                raise ValueError(f"{path}: [{table_name}] {name} must be an exact version, got {version!r}")
    return {
        "python": python,
        "kernel": env.get("kernel", "repro"),
        "packages": {g: dict(packages[g]) for g in GROUPS},
        "constraints": dict(constraints),
    }


def requirement_lines(env: dict, groups) -> list[str]:
    seen: dict[str, str] = {}
    for group in groups:
        for name, version in env["packages"][group].items():
            if name in seen and seen[name] != version:
                raise ValueError(f"{name} pinned to both {seen[name]} and {version}")
            seen[name] = version
    return [f"{n}=={v}" for n, v in seen.items()]


def pyproject_block(env: dict) -> str:
    lines = [_BEGIN, "dependencies = ["]
    lines += [f'    "{r}",' for r in requirement_lines(env, ["runtime"])]
    lines += ["]", "", "[project.optional-dependencies]"]
    for group in GROUPS[1:]:
        lines.append(f"{group} = [")
        lines += [f'    "{r}",' for r in requirement_lines(env, [group])]
        lines.append("]")
    lines.append(_END)
    return "\n".join(lines)


def _current_block(text: str) -> str:
    start, end = text.index(_BEGIN), text.index(_END) + len(_END)
    return text[start:end]


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__)
        return 2
    cmd, args = argv[0], argv[1:]
    env = load()
    if cmd == "check-python":
        have = f"{sys.version_info.major}.{sys.version_info.minor}"
        if have != env["python"]:
            print(
                f"environment.toml asks for Python {env['python']}, this is {have} ({sys.executable})",
                file=sys.stderr,
            )
            return 1
        return 0
    if cmd == "requirements":
        print("\n".join(requirement_lines(env, args or ["runtime"])))
        return 0
    if cmd == "constraints":
        print("\n".join(f"{n}=={v}" for n, v in env["constraints"].items()))
        return 0
    if cmd == "kernel":
        print(env["kernel"])
        return 0
    if cmd in ("sync-pyproject", "check-pyproject"):
        text = PYPROJECT.read_text()
        want = pyproject_block(env)
        if cmd == "check-pyproject":
            if _current_block(text) != want:
                print(
                    "pyproject.toml dependencies drifted from environment.toml; "
                    "run: python tools/env.py sync-pyproject",
                    file=sys.stderr,
                )
                return 1
            return 0
        PYPROJECT.write_text(text.replace(_current_block(text), want))
        return 0
    print(f"unknown command {cmd!r}\n{__doc__}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
