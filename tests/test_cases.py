"""Every claim kind on true and false examples: tests/cases/*.yaml."""

import pytest
from conftest import CASES, load_case_file

from harness.runner import run_claims
from harness.settings import Settings

CASE_FILES = sorted(CASES.glob("*.yaml"))


def _results(path):
    problem, expectations = load_case_file(path)
    results = run_claims(problem.claims, Settings(samples=60, seed=0, timeout=60.0), jobs=2)
    return list(zip(results, (expectations[c.id] for c in problem.claims)))


@pytest.mark.parametrize("path", CASE_FILES, ids=[p.stem for p in CASE_FILES])
def test_case_file(path):
    failures = []
    for result, expected in _results(path):
        problems = []
        if result["verdict"] != expected["verdict"]:
            problems.append(f"verdict {result['verdict']}, expected {expected['verdict']} ({result['detail']})")
        if result["verdict"] == "refuted":
            example = result["counterexample"]
            if not example:
                problems.append("a refutation without a counterexample")
            else:
                missing = [s for s in expected.get("counterexample", []) if s not in example.get("point", {})]
                if missing:
                    problems.append(f"counterexample {example} does not name {missing}")
                if expected.get("functions") and not example.get("functions"):
                    problems.append("counterexample does not show the concrete functions")
        if "failing_step" in expected and result["failing_step"] != expected["failing_step"]:
            problems.append(f"failing step {result['failing_step']}, expected {expected['failing_step']}")
        if problems:
            failures.append(f"{result['id']}: " + "; ".join(problems))
    assert not failures, "\n".join(failures)


def test_every_kind_has_a_true_and_a_false_case():
    from harness.language.kinds import all_kinds
    seen = {}
    for path in CASE_FILES:
        problem, expectations = load_case_file(path)
        for claim in problem.claims:
            seen.setdefault(claim.kind, set()).add(expectations[claim.id]["verdict"] == "refuted")
    for name in all_kinds():
        assert seen.get(name) == {True, False}, f"kind {name} needs a true and a false test case"
