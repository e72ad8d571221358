"""The common test of declared parameter constraints (as scikit-learn's
``test_check_param_validation``): every public entry point declares a constraint for every
parameter, and every invalid value generated from a declaration is refused with a ``TypeError`` or
``ValueError`` naming the parameter, quickly, huge counts and sizes included.

The invalid calls run in one child process with a 3 GiB address-space cap and a per-case alarm
(``tests/param_cases.py``), so a declaration that lets a huge size through fails its own case.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import param_cases

from repro._constraints import constraints_of

#: Entry points whose parameters are not declared yet (issue 22): this list only shrinks.  A new
#: public entry point without a declaration fails the census below, and so does a name left here
#: after it was declared.
UNDECLARED_FILE = Path(__file__).with_name("data") / "undeclared_entry_points.txt"


def _undeclared_list() -> set:
    lines = UNDECLARED_FILE.read_text(encoding="utf-8").splitlines()
    return {line.strip() for line in lines if line.strip() and not line.startswith("#")}


ENTRIES = param_cases.entry_points()
CASES = param_cases.cases()


def test_every_public_entry_point_declares_its_parameters():
    results = param_cases.result_types()
    assert results <= set(ENTRIES), f"result types that are gone: {sorted(results - set(ENTRIES))}"
    undeclared = set(param_cases.undeclared())
    listed = _undeclared_list()
    new = sorted(undeclared - listed)
    assert not new, f"public entry points without declared constraints (declare them): {new}"
    done = sorted(listed - undeclared)
    assert not done, f"declared now or gone: remove them from {UNDECLARED_FILE.name}: {done}"


def test_every_declared_parameter_generates_invalid_values():
    entries = {**ENTRIES, **param_cases.method_entries()}
    declared = {key: constraints_of(obj) for key, obj in entries.items() if constraints_of(obj)}
    assert declared, "no entry point declares its parameters"
    with_cases = {(c[1], c[2]) for c in CASES}
    from repro._constraints import Ignored

    empty = sorted(
        f"{key}({p})"
        for key, d in declared.items()
        for p, cs in d.items()
        if (key, p) not in with_cases and not all(isinstance(c, Ignored) for c in cs)
    )
    assert not empty, f"declarations that accept every generated value (nothing to test): {empty}"


def test_the_cases_leave_no_temporary_folder(tmp_path):
    # the ReplaySource cases read a CSV written to a temporary folder: once per process, removed at exit
    build = "import param_cases as p; [p.INSTANCES['repro.live.source:ReplaySource']() for _ in range(3)]"
    env = {**os.environ, "TMPDIR": str(tmp_path)}
    subprocess.run([sys.executable, "-c", build], cwd=Path(param_cases.__file__).parent, env=env, check=True)
    assert list(tmp_path.iterdir()) == []


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    out = tmp_path_factory.mktemp("params") / "outcomes.jsonl"
    run = subprocess.run(
        [sys.executable, str(Path(param_cases.__file__)), str(out)],
        capture_output=True,
        text=True,
        timeout=900,
    )
    results = {}
    for line in out.read_text(encoding="utf-8").splitlines():
        row = json.loads(line)
        results[row["id"]] = row
    crashed = [k for k, v in results.items() if v["outcome"] == "running"]
    for key in crashed:
        results[key] = dict(outcome="crash", message=f"child died (rc {run.returncode}): {run.stderr[-400:]}")
    return results


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_invalid_value_is_refused_naming_its_parameter(case, outcomes):
    case_id = case[0]
    assert case_id in outcomes, f"{case_id} did not run (an earlier case killed the child)"
    row = outcomes[case_id]
    if row["outcome"] == "no example":
        pytest.fail(f"{case_id}: {row['message']} (give its Instance constraint an example=)")
    assert row["outcome"] == "refused", f"{case_id}: {row['outcome']}: {row['message']}"
